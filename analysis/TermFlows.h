// Where terms travel in an agent, for the term-width analysis
// (TermWidths.cpp solves them): what each plan and rule clause writes to
// which channel and matches against which, with the variables certainly
// bound there. docs/bounds.md, "Variable rooms", gives the rules.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "analysis/Bindings.h"
#include "frontend/Ast.h"
#include "frontend/Signature.h"

namespace aslc::analysis {

// Where values travel between terms of different plans: the beliefs of a
// predicate, the events of a goal, the answers of a rule, and the
// bindings a finished goal hands back to the formula that posted it.
// A rule's answers are its clause heads (Rule), its calls' arguments what
// the heads meet (RuleCall).
enum class Flow : std::uint8_t { Belief, Goal, Test, Rule, RuleCall, GoalAnswer, TestAnswer };
using Channel = std::pair<Flow, Signature>;
inline constexpr std::size_t kNoPlan = static_cast<std::size_t>(-1);  // initial beliefs and goals: constants

// A literal's arguments written to a channel, or matched against what it
// carries. `bound`: the plan's variables certainly bound before the match;
// only the others can take a value there. `bound` and `seen` keep only the
// literal's own variables, the only ones asked about.
struct Use {
  Channel channel;
  const ast::Literal* literal;
  std::size_t plan;
  bool writes;
  Names bound;
  // A write: the variables that may hold a value when it is built (the
  // others are unbound there, one cell).
  std::optional<Names> seen;
};

// `lhs = rhs` in a plan or a clause; `bound` keeps only its variables.
struct Meet {
  const ast::Term* lhs;
  const ast::Term* rhs;
  std::size_t plan;
  Names bound;
};

// A compiled internal action in a plan body, a context, a condition or a
// rule body (frontend/StandardLibrary.h):
// its outputs take what its inputs can give. `bound` keeps only its variables.
struct LibraryCall {
  const ast::Literal* call;
  std::size_t plan;
  Names bound;
};

// Everything a plan or clause does with terms. Scopes are the plans'
// indices, then Agent::plans.size() + k for rule clause k.
struct TermFlows {
  std::vector<Use> uses;
  std::vector<Meet> meets;
  std::vector<LibraryCall> libraryCalls;
  std::vector<std::pair<const ast::Term*, std::size_t>> printed;  // built once, never stored
  std::map<Channel, std::vector<std::size_t>> answers;             // the scopes that answer each goal and rule
};

// `interface` (null: none given) declares what actions bind.
TermFlows collectTermFlows(const ast::Agent& agent, const Interface* interface);

}  // namespace aslc::analysis
