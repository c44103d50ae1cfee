// How many instances of each belief predicate the agent can hold at once
// (frontend-independent part of the bounds analysis).
#pragma once

#include <vector>

#include "analysis/Bounds.h"
#include "analysis/Declarations.h"
#include "analysis/TermWidths.h"
#include "analysis/ValueDomains.h"

namespace aslc::analysis {

// Per predicate: the distinct beliefs its initial beliefs and every `+b`
// (and `-+b` next to one) can add, from the values their arguments can
// take. Reports unbounded-beliefs for a predicate that can grow without a
// declared capacity. `percepts` hold one instance each (a percept function
// returns one value). The counts need no widths: without `widths` the
// cells per belief are left out, and without `diags` nothing is reported.
std::vector<BeliefBound> boundBeliefs(const Program& program, const Declarations& declarations,
                                      const std::vector<Signature>& percepts, const ValueDomains& domains,
                                      const TermWidths* widths, DiagnosticEngine* diags, bool& complete);

}  // namespace aslc::analysis
