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

// Internal actions that are formulas aslc compiles anyway, rewritten before
// the profile check (which would otherwise see an internal action):
// - `.my_name(X)` unifies X with the agent's name: wherever it stands as a
//   formula (a body, a context, a rule, a condition) it becomes the relation
//   `X = name`;
// - `.log(level, args...)` logs its arguments as `.print` writes them, at a
//   level (an atom): from `info` up (`warning`, `severe`, any other atom)
//   Jason's console shows the line, which is `.print(args...)`; `fine`,
//   `finer`, `finest` are below its default level: a formula that does
//   nothing and always holds (`true == true`), so that the intention still
//   takes its step there. A `.log` whose level is no atom is left for the
//   profile check to report.
// A plan body's first formula `true` goes, as Jason's parser drops it.
// And a goal trigger's `source(X)` annotations (`+!g[source(A)]`), which
// match Jason's `source(self)` of every goal event, become the relations
// `source(X) = source(self)` before the plan's context.
void rewriteSimpleActions(ast::Agent& agent, std::string_view agentName);

}  // namespace aslc
