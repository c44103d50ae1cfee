// Which variables are certainly bound where: at a plan's start (the
// arguments of its trigger that every poster passes ground) and before each
// formula of its body. Tail calls, goal bindings and term widths use it.
#pragma once

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "frontend/Ast.h"
#include "frontend/Interface.h"
#include "frontend/Signature.h"

namespace aslc::analysis {

using Names = std::set<std::string>;

// Per goal (`+!g` and `-!g` share it) and test goal: whether each argument
// is ground whenever the goal is posted. A goal nothing posts has none.
using GroundArguments = std::map<std::pair<ast::TriggerType, Signature>, std::vector<bool>>;

// Whether a `!g` that finished counts as having bound the variables of its
// arguments. Jason binds them when the goal's plan bound its trigger's; a
// plan may leave one unbound, so only what must not be wrong says Unknown.
enum class GoalBindings { Unknown, Bind };

// `interface` (null: none given) declares the actions' `out` parameters.
GroundArguments groundArguments(const ast::Agent& agent, GoalBindings goals, const Interface* interface);

// The names of `names` that occur in `term` (its annotations included):
// what a pass that keeps a set of bound variables per formula needs to keep
// when it asks only about that formula's variables. A plan body of 20,000
// variables would otherwise keep 20,000 sets of up to 20,000 names each.
Names restrictedTo(const Names& names, const ast::Term& term);
Names restrictedTo(const Names& names, const ast::Term& first, const ast::Term& second);

// Whether `term` is ground when the variables `bound` are (`_` never is).
bool groundIn(const ast::Term& term, const Names& bound);

// Adds the variables a context that holds has certainly bound: those of the
// beliefs and relations of its top-level conjunction (beliefs are ground; a
// relation on an unbound variable is false). Under `|` and `not` nothing is certain.
void boundByContext(const ast::Term& context, Names& bound);

// What a walk over a plan sees, with the variables bound before each.
class BindingVisitor {
 public:
  virtual ~BindingVisitor() = default;
  // The context, and the condition of each if/elif/while/for, before it is tested.
  virtual void condition(const ast::Term& /*condition*/, const Names& /*bound*/) {}
  // A body formula (not if/while/for or a fork themselves), before it runs.
  virtual void formula(const ast::Formula& /*formula*/, const Names& /*bound*/) {}
};

// The variables of the trigger's arguments that are always ground (all of
// a belief trigger's).
Names boundAtStart(const ast::Plan& plan, const GroundArguments& ground);

// Visits the context and the body in order. Inside a branch, loop or fork,
// what it binds stays there.
// An action that succeeded has bound the variables of its `out` arguments.
void walkBindings(const ast::Plan& plan, const GroundArguments& ground, GoalBindings goals, BindingVisitor& visitor,
                  const Interface* interface);

// Adds the variables of the arguments a declared action writes (`out`).
void boundByAction(const ast::Literal& action, const Interface* interface, Names& bound);

}  // namespace aslc::analysis
