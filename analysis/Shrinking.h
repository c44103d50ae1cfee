// A recursion that passes a proper part of one of its arguments at each
// call nests no deeper than that argument's cells allow, and one that
// counts an argument down under a guard no deeper than the count: what the
// rule and goal recursion bounds share (docs/bounds.md).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "frontend/Ast.h"

namespace aslc::analysis {

// Whether the variable `part` is an argument or element somewhere inside
// `whole`, a structure or list (annotations do not count: they take no
// cells): a value that matches `whole` is larger than the one `part` takes.
bool properPart(const ast::Term& whole, const std::string& part);

// How many calls can nest from an argument of `cells` cells when a call
// recurses only with at least `smallest` cells (its pattern's) and passes
// at least `shrink` cells fewer (the pattern's cells but the part's one):
// the calls that recurse, then the last one.
inline unsigned nestedCalls(unsigned cells, unsigned smallest, unsigned shrink) {
  return cells >= smallest ? (cells - smallest) / shrink + 2 : 1;
}

// Whether a call that needs at least `guard` and passes `step` less goes
// down without wrapping (the runtime's integers are 32 bits).
bool countsDown(std::int64_t guard, std::int64_t step);

// How many calls nest counting down by at least `step` from at most
// `largest` when only values of at least `least` recurse (the recursing
// calls, then the last); none if that is more than anything can hold.
std::optional<unsigned> countedCalls(std::int64_t largest, std::int64_t least, std::int64_t step);

// An integer literal, negated or not.
std::optional<std::int64_t> integerConstant(const ast::Term& t);

// The least value of the variable `name` that a conjunction of relations
// with integers lets through (`N > 0` and `N >= 1` both let 1 through);
// none if no top-level relation of `context` bounds it from below.
std::optional<std::int64_t> lowerBound(const ast::Term* context, const std::string& name);

}  // namespace aslc::analysis
