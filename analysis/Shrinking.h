// A recursion that passes a proper part of one of its arguments at each
// call nests no deeper than that argument's cells allow: the arithmetic
// the rule and goal recursion bounds share (docs/bounds.md).
#pragma once

#include <string>

#include "frontend/Ast.h"
#include "frontend/AstWalk.h"

namespace aslc::analysis {

// Whether the variable `part` occurs inside `whole`, which is not `part`
// itself: a value that matches `whole` is larger than the one `part` takes.
inline bool properPart(const ast::Term& whole, const std::string& part) {
  if (whole.as<ast::Variable>()) return false;
  bool found = false;
  ast::forEachVariable(whole, [&](const std::string& name, SourceRange) { found = found || name == part; });
  return found;
}

// How many calls can nest from an argument of `cells` cells when a call
// recurses only with at least `smallest` cells (its pattern's) and passes
// at least `shrink` cells fewer (the pattern's cells but the part's one):
// the calls that recurse, then the last one.
inline unsigned nestedCalls(unsigned cells, unsigned smallest, unsigned shrink) {
  return cells >= smallest ? (cells - smallest) / shrink + 2 : 1;
}

}  // namespace aslc::analysis
