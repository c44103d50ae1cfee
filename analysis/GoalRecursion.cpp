#include "analysis/GoalRecursion.h"

#include <algorithm>

#include "analysis/Shrinking.h"

namespace aslc::analysis {

using namespace ast;

namespace {

// The bound argument `k` gives, if it shrinks at every post from the goal's
// own plans.
std::optional<unsigned> framesThrough(const Program& program, const std::vector<PlanCode>& code,
                                      const TermWidths& widths, const TriggerKey& goal, std::size_t k) {
  const Agent& agent = program.agent();
  auto ground = program.groundArguments().find({goal.type, goal.signature});
  if (ground == program.groundArguments().end() || !ground->second[k]) return std::nullopt;
  unsigned shrink = kMaxTermCells, smallest = kMaxTermCells, widest = 0;
  for (const PlanCode& plan : code) {
    bool own = plan.trigger == goal;
    const auto* trigger = agent.plans[plan.planIndex].trigger.literal->as<Literal>();
    bool recurses = false;
    for (const Step& step : plan.steps) {
      if (step.kind != StepKind::Achieve && step.kind != StepKind::AchieveAsync) continue;
      if (!step.event || *step.event != goal) continue;
      const auto* posted = step.formula->term->as<Literal>();
      const Term& arg = *posted->args[k];
      if (own && step.kind == StepKind::Achieve) {
        const auto* part = arg.as<Variable>();
        if (!part || part->anonymous() || !properPart(*trigger->args[k], part->name)) return std::nullopt;
        recurses = true;
      } else {
        widest = std::max(widest, widths.cellsIn(arg, plan.planIndex));  // a new round: an outside post or `!!`
      }
    }
    if (recurses) {
      unsigned cells = cellsOf(*trigger->args[k]);
      shrink = std::min(shrink, cells - 1);
      smallest = std::min(smallest, cells);
    }
  }
  for (const InitialGoal& g : agent.initialGoals) {
    const auto* l = g.literal->as<Literal>();
    if (l && signatureOf(*l) == goal.signature) widest = std::max(widest, cellsOf(*l->args[k]));
  }
  return nestedCalls(widest, smallest, shrink);
}

}  // namespace

std::optional<unsigned> recursionFrames(const Program& program, const std::vector<PlanCode>& code,
                                        const TermWidths& widths, const TriggerKey& goal) {
  if (goal.op != TriggerOp::Add || goal.type != TriggerType::Achieve) return std::nullopt;
  std::optional<unsigned> best;
  for (std::size_t k = 0; k < goal.signature.arity; ++k) {
    auto frames = framesThrough(program, code, widths, goal, k);
    if (frames && (!best || *frames < *best)) best = frames;
  }
  return best;
}

}  // namespace aslc::analysis
