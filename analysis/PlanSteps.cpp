#include "analysis/PlanSteps.h"

#include <algorithm>
#include <map>
#include <set>

#include "frontend/AstWalk.h"
#include "frontend/StandardLibrary.h"

namespace aslc::analysis {

using namespace ast;

namespace {

class Compiler {
 public:
  explicit Compiler(PlanCode& code) : code_(code) {}

  void body(const Body& b) {
    for (const Formula& f : b.formulas) formula(f);
  }

 private:
  std::uint16_t here() const { return static_cast<std::uint16_t>(code_.steps.size()); }

  Step& emit(StepKind kind, const Formula& f, std::optional<TriggerKey> event = std::nullopt) {
    code_.steps.push_back(Step{kind, f.range, std::move(event), {}, false, &f});
    return code_.steps.back();
  }

  static std::optional<TriggerKey> key(TriggerOp op, TriggerType type, const Term& literal) {
    auto signature = signatureOf(literal);
    if (!signature) return std::nullopt;
    return TriggerKey{op, type, std::move(*signature)};
  }

  // A compiled action; `.wait` suspends the intention, for a time or until
  // the event it names.
  void waitOrCall(const CompiledAction& action, const Literal& call, const Formula& f) {
    auto waited = waitedTrigger(call);
    emit(StepKind::Library, f, waited ? key(waited->op, waited->type, *waited->literal) : std::nullopt).waits = action.suspends;
  }

  void formula(const Formula& f) {
    switch (f.kind) {
      case FormulaKind::Action: {
        const auto* l = f.term->as<Literal>();
        if (l && l->isInternalAction()) {
          if (l->functor == ".fail") emit(StepKind::Fail, f);
          else if (l->functor == ".stopMAS") emit(StepKind::Halt, f);
          else if (l->functor == ".abolish" && l->args.size() == 1)
            emit(StepKind::Abolish, f, key(TriggerOp::Remove, TriggerType::Belief, *l->args[0]));
          else if (const CompiledAction* a = findCompiledAction(l->functor)) waitOrCall(*a, *l, f);
          else if (std::uint8_t drops = dropBitsOf(l->functor)) emit(StepKind::Drop, f).drops = drops;
          else emit(StepKind::Print, f);
        } else {
          emit(StepKind::Action, f);
        }
        return;
      }
      case FormulaKind::Constraint: emit(StepKind::Constraint, f); return;
      case FormulaKind::Achieve: emit(StepKind::Achieve, f, key(TriggerOp::Add, TriggerType::Achieve, *f.term)); return;
      case FormulaKind::AchieveAsync:
        emit(StepKind::AchieveAsync, f, key(TriggerOp::Add, TriggerType::Achieve, *f.term));
        return;
      case FormulaKind::Test: emit(StepKind::Test, f, key(TriggerOp::Add, TriggerType::Test, *f.term)); return;
      case FormulaKind::AddBelief: emit(StepKind::AddBelief, f, key(TriggerOp::Add, TriggerType::Belief, *f.term)); return;
      case FormulaKind::RemoveBelief:
        emit(StepKind::RemoveBelief, f, key(TriggerOp::Remove, TriggerType::Belief, *f.term));
        return;
      case FormulaKind::ReplaceBelief:
        emit(StepKind::ReplaceBelief, f, key(TriggerOp::Add, TriggerType::Belief, *f.term));
        return;
      case FormulaKind::If: {
        std::vector<std::size_t> jumpsToEnd;
        for (const ConditionalBody& branch : f.branches) {
          std::size_t test = here();
          emit(StepKind::Branch, f).range = branch.range;
          code_.steps[test].targets.push_back(here());
          body(branch.body);
          jumpsToEnd.push_back(here());
          emit(StepKind::Jump, f);
          code_.steps[test].targets.push_back(here());  // the next test, the else, or the end
        }
        if (f.elseBody) body(*f.elseBody);
        for (std::size_t j : jumpsToEnd) code_.steps[j].targets = {here()};
        return;
      }
      case FormulaKind::While:
      case FormulaKind::For: {
        std::size_t test = here();
        emit(StepKind::Branch, f);
        code_.steps[test].targets.push_back(here());
        body(f.branches.front().body);
        emit(StepKind::Jump, f).targets = {static_cast<std::uint16_t>(test)};
        code_.steps[test].targets.push_back(here());
        return;
      }
      default:
        // Rejected by the profile check before any analysis runs.
        emit(StepKind::Action, f);
        return;
    }
  }

  PlanCode& code_;
};

// True if execution from `pc` reaches the end of the plan without another
// step that costs anything.
bool finishesFrom(const PlanCode& code, std::size_t pc) {
  for (std::size_t hops = 0; hops <= code.steps.size(); ++hops) {
    if (pc >= code.steps.size()) return true;
    if (code.steps[pc].kind != StepKind::Jump) return false;
    pc = code.steps[pc].targets.front();
  }
  return false;
}

// The named variables of `t` outside expressions (`open`), and those inside
// them (`valued`: an expression is evaluated, so they are certainly bound).
void collectVariables(const Term& t, std::set<std::string>& open, std::set<std::string>& valued) {
  if (const auto* v = t.as<Variable>()) {
    if (!v->anonymous()) open.insert(v->name);
  } else if (const auto* l = t.as<Literal>()) {
    for (const TermPtr& a : l->args) collectVariables(*a, open, valued);
  } else if (const auto* list = t.as<List>()) {
    for (const TermPtr& e : list->elements) collectVariables(*e, open, valued);
    if (list->tail) collectVariables(*list->tail, open, valued);
  } else {
    forEachVariable(t, [&](const std::string& name, SourceRange) { valued.insert(name); });
  }
}

// The variables of a goal's arguments that may be unbound when it is
// posted: the plan that answers the goal may bind them.
std::set<std::string> openVariables(const Term& goal, const std::set<std::string>& bound) {
  std::set<std::string> open, valued;
  collectVariables(goal, open, valued);
  std::erase_if(open, [&](const std::string& v) { return valued.contains(v) || bound.contains(v); });
  return open;
}

}  // namespace

void forEachQueried(const Term& expression, const std::function<void(const Literal&)>& visit) {
  if (const auto* b = expression.as<Binary>()) {
    if (b->op == BinaryOp::And || b->op == BinaryOp::Or) {
      forEachQueried(*b->lhs, visit);
      forEachQueried(*b->rhs, visit);
    }
  } else if (const auto* u = expression.as<Unary>()) {
    if (u->op == UnaryOp::Not) forEachQueried(*u->operand, visit);
  } else if (const auto* l = expression.as<Literal>()) {
    visit(*l);
  }
}

void collectReads(const Term& expression, std::vector<Signature>& into) {
  forEachQueried(expression, [&](const Literal& l) {
    if (l.functorKind == FunctorKind::Atom || l.functorKind == FunctorKind::QuotedAtom) into.push_back(*signatureOf(l));
  });
}

namespace {

// What is bound before each goal of the body, of the goal's own variables.
class BoundBeforeGoals : public BindingVisitor {
 public:
  std::map<const Formula*, Names> before;
  void formula(const Formula& f, const Names& bound) override {
    if ((f.kind == FormulaKind::Achieve || f.kind == FormulaKind::Test) && f.term) {
      before.emplace(&f, restrictedTo(bound, *f.term));
    }
  }
};

}  // namespace

std::uint8_t dropBitsOf(std::string_view name) {
  // Jason's drop_all_desires extends drop_all_intentions, then also clears
  // the events for goals.
  if (name == ".drop_all_intentions") return kDropIntentions;
  if (name == ".drop_all_desires") return kDropIntentions | kDropGoalEvents;
  if (name == ".drop_all_events") return kDropEvents;
  return 0;
}

bool isAtomic(const Plan& plan) {
  if (!plan.label) return false;
  return std::any_of(plan.label->annotations.begin(), plan.label->annotations.end(), [](const TermPtr& a) {
    const auto* l = a->as<Literal>();
    return l && l->functorKind == FunctorKind::Atom && l->functor == "atomic" && l->args.empty() && !l->hasAnnotations;
  });
}

PlanCode compilePlan(const Plan& plan, std::size_t index, const TriggerKey& trigger, const GroundArguments& ground,
                     const Interface* interface) {
  PlanCode code{index, trigger, {}, true, {}, 0};
  code.atomic = isAtomic(plan);
  if (plan.context) {
    const auto* l = plan.context->as<Literal>();
    code.alwaysApplies = l && l->functorKind == FunctorKind::True;
    collectReads(*plan.context, code.contextReads);
  }
  // A plan applies to every event of its trigger only if its trigger is
  // all distinct variables: `+!count(0)` does not apply to `!count(3)`.
  if (const auto* l = plan.trigger.literal->as<Literal>()) {
    std::set<std::string> seen;
    if (l->hasAnnotations) code.alwaysApplies = false;
    for (const TermPtr& arg : l->args) {
      const auto* v = arg->as<Variable>();
      if (!v || (!v->anonymous() && !seen.insert(v->name).second)) code.alwaysApplies = false;
    }
  }
  if (plan.body) Compiler(code).body(*plan.body);
  // Only what is certain counts as bound here: a tail call or a goal that
  // hands nothing back must not lose a binding Jason would make.
  BoundBeforeGoals bound;
  walkBindings(plan, ground, GoalBindings::Unknown, bound, interface);
  std::set<std::string> triggerVars;
  forEachVariable(*plan.trigger.literal, [&](const std::string& name, SourceRange) { triggerVars.insert(name); });
  for (std::size_t pc = 0; pc < code.steps.size(); ++pc) {
    Step& step = code.steps[pc];
    if (step.kind != StepKind::Achieve && step.kind != StepKind::Test) continue;
    auto before = bound.before.find(step.formula);
    std::set<std::string> open;
    if (step.formula->term) open = openVariables(*step.formula->term, before != bound.before.end() ? before->second : Names{});
    // A tail call drops this frame, so it may not when what the goal binds
    // could reach this plan's trigger, which goes back to its own caller.
    bool reachesTrigger = std::any_of(open.begin(), open.end(), [&](const std::string& v) { return triggerVars.contains(v); });
    step.tailCall = step.kind == StepKind::Achieve && step.event && step.event->signature == trigger.signature &&
                    trigger.type == TriggerType::Achieve && trigger.op == TriggerOp::Add &&
                    finishesFrom(code, pc + 1) && !reachesTrigger;
    step.bindsBack = !step.tailCall && !open.empty();
  }
  std::set<std::string> names;
  auto add = [&names](const std::string& name, SourceRange) { names.insert(name); };
  forEachVariable(*plan.trigger.literal, add);
  if (plan.context) forEachVariable(*plan.context, add);
  if (plan.body) forEachVariable(*plan.body, add);
  code.variables = names.size();
  return code;
}

}  // namespace aslc::analysis
