// Compiled internal actions used as goals: in contexts, in if/elif/while/for
// conditions and in rule bodies (frontend/StandardLibrary.h). Jason
// enumerates the solutions of some of them on backtracking
// (CompiledAction::enumerates); the most solutions of each such goal bound
// how often it is retried: the elements of the list it reads (its width,
// TermWidths) or the extent of the range (the values of its bounds,
// ValueDomains). Code generation marks each retry loop with that bound.
#pragma once

#include <cstddef>
#include <map>
#include <vector>

#include "analysis/TermWidths.h"
#include "analysis/ValueDomains.h"
#include "frontend/StandardLibrary.h"

namespace aslc::analysis {

// Per goal: its most solutions (1 for an action with one).
using LibrarySolutions = std::map<const ast::Literal*, unsigned>;

// The compiled action `t` calls as a goal, or null (a belief, a rule,
// .print, a query action).
const CompiledAction* libraryGoal(const ast::Term& t);

// The query `t` searches if it calls .findall, .setof or .count (a step,
// or a goal of a context), or null.
const ast::Term* searchedQuery(const ast::Term& t);

// The most solutions of every goal. One whose solutions cannot be bounded
// (a .range whose bounds the analysis does not know, or with a step of 0;
// it knows constants, the values of the plan's variables, and what an
// earlier .range of the same conjunction bound)
// is an error, analysis-limit, at the goal; `complete` becomes false.
LibrarySolutions librarySolutions(const Program& program, const std::vector<FrameLayout>& frames,
                                  const std::vector<FrameLayout>& clauses, const ValueDomains& domains,
                                  DiagnosticEngine& diags, bool& complete);

}  // namespace aslc::analysis
