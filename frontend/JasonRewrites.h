// Rewrites Jason itself makes of a parsed agent before it runs, so that the
// analyses and code generation see the program Jason executes.
#pragma once

#include <string_view>

#include "frontend/Ast.h"

namespace aslc {

// Jason's Agent.addInitialBelsInBB: an initial belief with variables
// (`last([X], X).`) is the rule `last([X], X) :- true.` (a query can
// answer it; it raises no +b event). The rules stay in source order.
void applyJasonRewrites(ast::Agent& agent);

// Jason's `.my_name(X)` unifies X with the agent's name: wherever it stands
// as a formula (a body, a context, a rule, a condition) it becomes the
// relation `X = name`, so that every analysis sees a plain unification.
// Before the profile check, which would otherwise see an internal action.
void nameTheAgent(ast::Agent& agent, std::string_view name);

}  // namespace aslc
