// Rewrites Jason itself makes of a parsed agent before it runs, so that the
// analyses and code generation see the program Jason executes.
#pragma once

#include "frontend/Ast.h"

namespace aslc {

// Jason's Agent.addInitialBelsInBB: an initial belief with variables
// (`last([X], X).`) is the rule `last([X], X) :- true.` (a query can
// answer it; it raises no +b event). The rules stay in source order.
void applyJasonRewrites(ast::Agent& agent);

}  // namespace aslc
