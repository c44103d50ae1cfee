#include "analysis/RetryCounter.h"

#include <algorithm>
#include <cstdint>
#include <limits>

#include "analysis/Shrinking.h"

namespace aslc::analysis {

using namespace ast;

namespace {

// `b(N)`: a plain literal with one named variable. Returns N.
const Variable* counterRead(const Term& t, Signature& counter) {
  const auto* l = t.as<Literal>();
  if (!l || l->strongNegation || l->hasAnnotations || l->arity() != 1 || l->functorKind != FunctorKind::Atom ||
      l->isInternalAction()) {
    return nullptr;
  }
  const auto* v = l->args[0]->as<Variable>();
  if (!v || v->anonymous()) return nullptr;
  counter = *signatureOf(*l);
  return v;
}

// The conjuncts of a context, left to right.
void conjuncts(const Term* t, std::vector<const Term*>& out) {
  const auto* b = t ? t->as<Binary>() : nullptr;
  if (b && b->op == BinaryOp::And) {
    conjuncts(b->lhs.get(), out);
    conjuncts(b->rhs.get(), out);
  } else if (t) {
    out.push_back(t);
  }
}

// Steps that cannot fail: a print, a stop, a belief change no plan reacts
// to (a belief plan that fails fails the goal below it), control flow.
bool cannotFail(const Program& program, const PlanCode& plan) {
  for (const Step& step : plan.steps) {
    switch (step.kind) {
      case StepKind::Print:
      case StepKind::Drop:
      case StepKind::Halt:
      case StepKind::Branch:
      case StepKind::Jump: break;
      case StepKind::AddBelief:
      case StepKind::RemoveBelief:
      case StepKind::ReplaceBelief:
        if (!program.plansFor(*step.event).empty()) return false;
        break;
      default: return false;
    }
  }
  return true;
}

// Whether `step` changes a belief of `counter`.
bool changes(const Step& step, const Signature& counter) {
  bool change = step.kind == StepKind::AddBelief || step.kind == StepKind::RemoveBelief ||
                step.kind == StepKind::ReplaceBelief || step.kind == StepKind::Abolish;
  return change && step.event && step.event->signature == counter;
}

}  // namespace

std::optional<unsigned> counterRetries(const Program& program, const std::vector<PlanCode>& code,
                                       const TriggerKey& goal) {
  if (goal.op != TriggerOp::Add || goal.type != TriggerType::Achieve) return std::nullopt;
  std::vector<const PlanCode*> plans;
  for (const PlanCode& plan : code) {
    if (plan.trigger == goal) plans.push_back(&plan);
  }
  if (plans.size() < 2) return std::nullopt;
  const Agent& agent = program.agent();

  // The first plan: `b(N) & N >= L` (in either order, any relation that
  // bounds N from below), and nothing in it can fail.
  Signature counter;
  std::vector<const Term*> first;
  conjuncts(agent.plans[plans.front()->planIndex].context.get(), first);
  if (first.size() != 2) return std::nullopt;
  const Variable* n = counterRead(*first[0], counter);
  const Term* relation = first[1];
  if (!n) {
    n = counterRead(*first[1], counter);
    relation = first[0];
  }
  if (!n) return std::nullopt;
  auto stop = lowerBound(relation, n->name);
  if (!stop || !cannotFail(program, *plans.front())) return std::nullopt;

  // Every other plan reads the counter and raises it first thing; the last
  // reads nothing else, so some plan always applies.
  std::int64_t raise = std::numeric_limits<std::int64_t>::max();
  std::vector<const Step*> raises;
  for (std::size_t k = 1; k < plans.size(); ++k) {
    const PlanCode& plan = *plans[k];
    std::vector<const Term*> reads;
    conjuncts(agent.plans[plan.planIndex].context.get(), reads);
    const Variable* m = nullptr;
    for (const Term* read : reads) {
      Signature sig;
      const Variable* v = counterRead(*read, sig);
      if (v && sig == counter) m = v;
    }
    if (!m || (k + 1 == plans.size() && reads.size() != 1)) return std::nullopt;
    if (plan.steps.empty() || plan.steps.front().kind != StepKind::ReplaceBelief ||
        !changes(plan.steps.front(), counter)) {
      return std::nullopt;
    }
    const auto* written = plan.steps.front().formula->term->as<Literal>();
    const auto* sum = written && written->arity() == 1 ? written->args[0]->as<Binary>() : nullptr;
    const auto* base = sum && sum->op == BinaryOp::Add ? sum->lhs->as<Variable>() : nullptr;
    auto by = sum ? integerConstant(*sum->rhs) : std::nullopt;
    if (!base || base->name != m->name || !by || *by < 1) return std::nullopt;
    raise = std::min(raise, *by);
    raises.push_back(&plan.steps.front());
  }

  // The counter: one initial integer, no rule, no percept, and no change
  // but those raises anywhere.
  if (program.percept(counter)) return std::nullopt;
  for (const Rule& rule : agent.rules) {
    if (signatureOf(*rule.head) == counter) return std::nullopt;
  }
  std::optional<std::int64_t> initial;
  for (const Belief& belief : agent.beliefs) {
    if (signatureOf(*belief.literal) != counter) continue;
    const auto* l = belief.literal->as<Literal>();
    auto value = l && l->arity() == 1 ? integerConstant(*l->args[0]) : std::nullopt;
    if (initial || !value) return std::nullopt;
    initial = value;
  }
  if (!initial) return std::nullopt;  // no counter: no plan applies, and the retries never end
  for (const PlanCode& plan : code) {
    for (const Step& step : plan.steps) {
      if (changes(step, counter) && std::find(raises.begin(), raises.end(), &step) == raises.end()) return std::nullopt;
    }
  }

  // A retry runs only below the stop, and each raises the counter.
  if (*initial >= *stop) return 0u;
  std::int64_t retries = (*stop - *initial + raise - 1) / raise;
  if (retries > 0xFFFF) return std::nullopt;
  return static_cast<unsigned>(retries);
}

}  // namespace aslc::analysis
