#include "analysis/Bindings.h"

#include <algorithm>

#include "frontend/AstWalk.h"
#include "frontend/StandardLibrary.h"

namespace aslc::analysis {

using namespace ast;

namespace {

void addVariables(const Term& t, Names& into) {
  forEachVariable(t, [&](const std::string& name, SourceRange) { into.insert(name); });
}

// A compiled internal action that held (frontend/StandardLibrary.h) has
// bound its outputs to ground values, and a variable it read whole had a
// value (`.length(L, N)` fails for an unbound L); a term it read may still
// have unbound variables inside (`.list([X])` holds), except in .ground,
// and a pattern it matched binds nothing (.delete's first argument).
void boundByLibraryCall(const Literal& l, Names& bound) {
  const CompiledAction* a = findCompiledAction(l.functor);
  if (!a) return;
  if (auto waited = waitedTrigger(l)) {
    // The event binds the literal's variables (after a timeout that goes
    // on, with a third argument, they stay unbound: docs/language.md);
    // the third argument is the time it took.
    addVariables(*waited->literal, bound);
    if (l.args.size() > 2) addVariables(*l.args[2], bound);
    return;
  }
  std::size_t n = l.args.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Term& arg = *l.args[k];
    bool read = a->test || a->needsValue(k, n);
    if (a->isOutput(k, n) || (read && arg.as<Variable>()) || l.functor == ".ground") addVariables(arg, bound);
  }
}

class Walker {
 public:
  Walker(GoalBindings goals, BindingVisitor& visitor, const Interface* interface)
      : goals_(goals), visitor_(visitor), interface_(interface) {}

  void body(const Body& b, Names& bound) {
    for (const Formula& f : b.formulas) formula(f, bound);
  }

 private:
  void formula(const Formula& f, Names& bound) {
    switch (f.kind) {
      case FormulaKind::If:
      case FormulaKind::While:
      case FormulaKind::For:
        for (const ConditionalBody& branch : f.branches) {
          visitor_.condition(*branch.condition, bound);
          Names inner = bound;
          if (f.kind == FormulaKind::For) addVariables(*branch.condition, inner);  // each solution binds them
          else boundByContext(*branch.condition, inner);
          body(branch.body, inner);
        }
        if (f.elseBody) {
          Names inner = bound;
          body(*f.elseBody, inner);
        }
        return;
      case FormulaKind::ForkAll:
      case FormulaKind::ForkAny:
        for (const Formula& operand : f.operands) {
          Names inner = bound;
          formula(operand, inner);
        }
        return;
      default: break;
    }
    visitor_.formula(f, bound);
    if (!f.term) return;
    switch (f.kind) {
      case FormulaKind::Achieve:
        if (goals_ == GoalBindings::Bind) addVariables(*f.term, bound);
        return;
      case FormulaKind::Test:             // answered by a ground belief or a +?g plan
      case FormulaKind::Constraint:       // held: one side was ground, so both are now
        addVariables(*f.term, bound);
        return;
      case FormulaKind::Action:
        if (const auto* l = f.term->as<Literal>(); l && l->isInternalAction()) boundByLibraryCall(*l, bound);
        else if (l) boundByAction(*l, interface_, bound);
        return;
      default: return;  // .print, !!g, belief additions, and -b (which may find nothing) bind nothing
    }
  }

  GoalBindings goals_;
  BindingVisitor& visitor_;
  const Interface* interface_;
};

// Records, for each goal posted, which of its arguments are ground there.
class PostedArguments : public BindingVisitor {
 public:
  explicit PostedArguments(GroundArguments& ground) : ground_(ground) {}
  bool changed = false;

  void formula(const Formula& f, const Names& bound) override {
    if (f.kind != FormulaKind::Achieve && f.kind != FormulaKind::AchieveAsync && f.kind != FormulaKind::Test) return;
    const auto* l = f.term ? f.term->as<Literal>() : nullptr;
    auto sig = l ? signatureOf(*l) : std::nullopt;
    if (!sig) return;
    TriggerType type = f.kind == FormulaKind::Test ? TriggerType::Test : TriggerType::Achieve;
    std::vector<bool>& args = ground_.try_emplace({type, *sig}, l->args.size(), true).first->second;
    for (std::size_t k = 0; k < l->args.size(); ++k) {
      if (args[k] && !groundIn(*l->args[k], bound)) {
        args[k] = false;
        changed = true;
      }
    }
  }

 private:
  GroundArguments& ground_;
};

}  // namespace

Names restrictedTo(const Names& names, const Term& term) {
  Names kept;
  forEachVariable(term, [&](const std::string& name, SourceRange) {
    if (names.contains(name)) kept.insert(name);
  });
  return kept;
}

Names restrictedTo(const Names& names, const Term& first, const Term& second) {
  Names kept = restrictedTo(names, first);
  kept.merge(restrictedTo(names, second));
  return kept;
}

bool groundIn(const Term& t, const Names& bound) {
  if (const auto* v = t.as<Variable>()) return !v->anonymous() && bound.contains(v->name);
  if (const auto* l = t.as<Literal>()) {
    if (l->functorKind == FunctorKind::Variable) return false;
    return std::all_of(l->args.begin(), l->args.end(), [&](const TermPtr& a) { return groundIn(*a, bound); });
  }
  if (const auto* l = t.as<List>()) {
    return std::all_of(l->elements.begin(), l->elements.end(), [&](const TermPtr& e) { return groundIn(*e, bound); }) &&
           (!l->tail || groundIn(*l->tail, bound));
  }
  if (const auto* b = t.as<Binary>()) return groundIn(*b->lhs, bound) && groundIn(*b->rhs, bound);
  if (const auto* u = t.as<Unary>()) return groundIn(*u->operand, bound);
  return true;
}

void boundByContext(const Term& context, Names& bound) {
  const auto* b = context.as<Binary>();
  if (b && b->op == BinaryOp::And) {
    boundByContext(*b->lhs, bound);
    boundByContext(*b->rhs, bound);
    return;
  }
  bool relation = b && b->op != BinaryOp::Or && b->op != BinaryOp::Unify && b->op != BinaryOp::Univ;
  const auto* l = context.as<Literal>();
  if (l && l->isInternalAction()) return boundByLibraryCall(*l, bound);
  if (relation || l) addVariables(context, bound);
}

Names boundAtStart(const Plan& plan, const GroundArguments& ground) {
  Names bound;
  const auto* trigger = plan.trigger.literal->as<Literal>();
  auto sig = trigger ? signatureOf(*trigger) : std::nullopt;
  if (!sig) return bound;
  auto always = ground.find({plan.trigger.type, *sig});
  for (std::size_t k = 0; k < trigger->args.size(); ++k) {
    // Belief events carry ground beliefs; a goal nothing posts never starts.
    if (plan.trigger.type == TriggerType::Belief || always == ground.end() || always->second[k]) addVariables(*trigger->args[k], bound);
  }
  return bound;
}

void boundByAction(const Literal& action, const Interface* interface, Names& bound) {
  if (!interface || action.functorKind != FunctorKind::Atom) return;
  const InterfaceDecl* decl = interface->action(action.functor, action.args.size());
  if (!decl) return;
  for (std::size_t k = 0; k < action.args.size(); ++k) {
    if (decl->isOutput(k)) addVariables(*action.args[k], bound);
  }
}

void walkBindings(const Plan& plan, const GroundArguments& ground, GoalBindings goals, BindingVisitor& visitor,
                  const Interface* interface) {
  Names bound = boundAtStart(plan, ground);
  if (plan.context) {
    visitor.condition(*plan.context, bound);
    boundByContext(*plan.context, bound);
  }
  if (plan.body) Walker(goals, visitor, interface).body(*plan.body, bound);
}

// Starts from "every argument ground" and only loses, so it ends. Initial
// goals are constants.
GroundArguments groundArguments(const Agent& agent, GoalBindings goals, const Interface* interface) {
  GroundArguments ground;
  for (bool changed = true; changed;) {
    PostedArguments posted(ground);
    for (const Plan& plan : agent.plans) walkBindings(plan, ground, goals, posted, interface);
    changed = posted.changed;
  }
  return ground;
}

}  // namespace aslc::analysis
