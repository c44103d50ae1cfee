// A goal whose plans post it again before they end stacks a frame per
// round. When an argument shrinks at every such post, its size bounds the
// rounds (docs/bounds.md, "Intention stack").
#pragma once

#include <optional>
#include <vector>

#include "analysis/PlanSteps.h"
#include "analysis/Program.h"
#include "analysis/TermWidths.h"

namespace aslc::analysis {

// The most frames of `goal` (an achievement goal) one intention can hold at
// once, if at some argument every post from the goal's own plans (tail
// calls too) passes a proper part of the ground trigger argument
// (`+!walk([_ | T]) <- !walk(T); ...`), or `N - c` for the trigger's N
// under a context `N > L` while the other posts pass integers
// (`+!down(N) : N > 0 <- !down(N - 1); ...`); none otherwise.
std::optional<unsigned> recursionFrames(const Program& program, const std::vector<PlanCode>& code,
                                        const TermWidths& widths, const TriggerKey& goal);

}  // namespace aslc::analysis
