#include "analysis/TermFlows.h"

#include "analysis/ForLoops.h"
#include "analysis/Rules.h"
#include "frontend/AstWalk.h"
#include "frontend/StandardLibrary.h"

namespace aslc::analysis {

using namespace ast;

namespace {

// Per rule: whether each argument is ground at every call (compiled
// queries and clause bodies).
using RuleGround = std::map<Signature, std::vector<bool>>;

// The variables of the head's arguments every call passes ground.
Names headBound(const Literal& head, const RuleGround& ground) {
  Names bound;
  auto sig = signatureOf(head);
  auto always = sig ? ground.find(*sig) : ground.end();
  for (std::size_t k = 0; k < head.args.size(); ++k) {
    if (always == ground.end() || always->second[k]) {
      forEachVariable(*head.args[k], [&](const std::string& name, SourceRange) { bound.insert(name); });
    }
  }
  return bound;
}

// A clause body's literals and relations in order, each with what is
// certainly bound before it: the head's always-ground arguments, then what
// each part of a conjunction bound (it held); under `|` and `not` nothing.
template <typename Visit>
void walkClause(const Term& t, Names& bound, Visit&& visit) {
  const auto* b = t.as<Binary>();
  if (b && b->op == BinaryOp::And) {
    walkClause(*b->lhs, bound, visit);
    walkClause(*b->rhs, bound, visit);
    return;
  }
  if (b && b->op == BinaryOp::Or) {
    Names left = bound, right = bound;
    walkClause(*b->lhs, left, visit);
    walkClause(*b->rhs, right, visit);
    return;
  }
  if (const auto* u = t.as<Unary>(); u && u->op == UnaryOp::Not) {
    Names inner = bound;
    walkClause(*u->operand, inner, visit);
    return;
  }
  visit(t, bound);
  forEachVariable(t, [&](const std::string& name, SourceRange) { bound.insert(name); });
}

// Starts from the compiled queries' calls (`calls`: their RuleCall writes)
// and loses groundness through clause bodies to a fixed point.
RuleGround ruleGround(const Agent& agent, const std::vector<Use>& calls) {
  RuleGround ground;
  std::map<Signature, std::vector<std::size_t>> rules = rulesOf(agent);
  bool changed = false;
  auto post = [&](const Literal& call, const Names& bound) {
    auto sig = signatureOf(call);
    if (!sig || !rules.contains(*sig)) return;
    std::vector<bool>& args = ground.try_emplace(*sig, call.args.size(), true).first->second;
    for (std::size_t k = 0; k < call.args.size() && k < args.size(); ++k) {
      if (args[k] && !groundIn(*call.args[k], bound)) {
        args[k] = false;
        changed = true;
      }
    }
  };
  for (const Use& u : calls) {
    if (u.writes && u.channel.first == Flow::RuleCall) post(*u.literal, u.bound);
  }
  do {
    changed = false;
    for (const Rule& rule : agent.rules) {
      const auto* head = rule.head->as<Literal>();
      if (!head || !rule.body) continue;
      Names bound = headBound(*head, ground);
      walkClause(*rule.body, bound, [&](const Term& part, const Names& before) {
        if (const auto* l = part.as<Literal>()) post(*l, before);
      });
    }
  } while (changed);
  return ground;
}

// The uses and meets of every plan, each with what is bound before it.
class Collector : public BindingVisitor {
 public:
  Collector(const Agent& agent, const Interface* interface) : agent_(agent), interface_(interface), rules_(rulesOf(agent)) {}

  std::vector<Use> uses;
  std::vector<Meet> meets;
  std::vector<LibraryCall> libraryCalls;
  std::vector<std::pair<const Term*, std::size_t>> printed;  // built once, never stored
  std::map<Channel, std::vector<std::size_t>> answers;        // the plans that answer each goal

  void plan(std::size_t index, const GroundArguments& ground) {
    const Plan& plan = agent_.plans[index];
    const auto* trigger = plan.trigger.literal->as<Literal>();
    auto sig = trigger ? signatureOf(*trigger) : std::nullopt;
    if (!sig) return;
    plan_ = index;
    Flow flow = plan.trigger.type == TriggerType::Belief ? Flow::Belief
                : plan.trigger.type == TriggerType::Achieve ? Flow::Goal : Flow::Test;
    uses.push_back({{flow, *sig}, trigger, index, false, {}, {}});
    // Its trigger, as the plan ends, answers the goal.
    if (flow != Flow::Belief) answers[{flow == Flow::Goal ? Flow::GoalAnswer : Flow::TestAnswer, *sig}].push_back(index);
    seen_.clear();
    forEachVariable(*trigger, [&](const std::string& name, SourceRange) { seen_.insert(name); });
    // A finished goal counts as binding its arguments: a plan that leaves
    // one unbound lets a later formula bind it, and a larger term than its
    // room then faults TERM_TOO_LARGE (docs/bounds.md).
    walkBindings(plan, ground, GoalBindings::Bind, *this, interface_);
  }

  // Clause `k` of the rules, in scope `scope`: its head meets the calls'
  // arguments; its body's beliefs, calls and `=` as in a context, with
  // what is bound before each (walkClause).
  void clause(std::size_t k, std::size_t scope, const RuleGround& ground) {
    const Rule& rule = agent_.rules[k];
    const auto* head = rule.head->as<Literal>();
    auto sig = head ? signatureOf(*head) : std::nullopt;
    if (!sig) return;
    plan_ = scope;
    uses.push_back({{Flow::RuleCall, *sig}, head, scope, false, {}, {}});
    answers[{Flow::Rule, *sig}].push_back(scope);
    seen_.clear();
    see(*rule.head);
    Names bound = headBound(*head, ground);
    if (rule.body) {
      walkClause(*rule.body, bound, [&](const Term& part, const Names& before) {
        conditionParts(part, before);
        see(part);
      });
    }
  }

  void condition(const Term& t, const Names& bound) override {
    conditionParts(t, bound);
    counted(t, bound);
    see(t);
  }

  void formula(const Formula& f, const Names& bound) override {
    const Term* t = f.term.get();
    if (!t) return;
    formulaUses(f, t, bound);
    counted(*t, bound);
    see(*t);
  }

 private:
  void see(const Term& t) {
    forEachVariable(t, [&](const std::string& name, SourceRange) { seen_.insert(name); });
  }

  // The queries of the function .count(Q) in `t`, solved as contexts are.
  void counted(const Term& t, const Names& bound) {
    for (const Literal* count : countCalls(t)) conditionParts(*count->args[0], bound);
  }

  void conditionParts(const Term& t, const Names& bound) {
    if (const auto* b = t.as<Binary>()) {
      if (b->op == BinaryOp::And) {
        // Left to right: what a conjunct has bound once it holds is bound
        // in the next (`item(Tags) & Tags = [T | _]`).
        std::vector<const Term*> parts;
        for (const Term* at = &t;;) {  // a conjunction nests to the left
          const auto* conj = at->as<Binary>();
          if (!conj || conj->op != BinaryOp::And) {
            parts.push_back(at);
            break;
          }
          parts.push_back(conj->rhs.get());
          at = conj->lhs.get();
        }
        Names sofar = bound;
        for (auto part = parts.rbegin(); part != parts.rend(); ++part) {
          conditionParts(**part, sofar);
          boundByContext(**part, sofar);
        }
      } else if (b->op == BinaryOp::Or) {
        conditionParts(*b->lhs, bound);
        conditionParts(*b->rhs, bound);
      } else if (b->op == BinaryOp::Unify) {
        meets.push_back({b->lhs.get(), b->rhs.get(), plan_, restrictedTo(bound, *b->lhs, *b->rhs)});
      }
    } else if (const auto* u = t.as<Unary>()) {
      if (u->op == UnaryOp::Not) conditionParts(*u->operand, bound);
    } else if (const auto* l = t.as<Literal>(); l && l->isInternalAction()) {
      libraryCall(*l, bound);
    } else {
      use(Flow::Belief, t, false, bound);
    }
  }

  void formulaUses(const Formula& f, const Term* t, const Names& bound) {
    switch (f.kind) {
      case FormulaKind::Achieve:
      case FormulaKind::AchieveAsync:
        use(Flow::Goal, *t, true, bound);
        if (f.kind == FormulaKind::Achieve) use(Flow::GoalAnswer, *t, false, bound);
        return;
      case FormulaKind::Test:
        use(Flow::Belief, *t, false, bound);
        use(Flow::TestAnswer, *t, false, bound);
        use(Flow::Test, *t, true, bound);
        return;
      case FormulaKind::AddBelief:
      case FormulaKind::AddBeliefFront:
      case FormulaKind::AddBeliefEnd:
      case FormulaKind::AddBeliefNewFocus:
      case FormulaKind::ReplaceBelief: use(Flow::Belief, *t, true, bound); return;
      case FormulaKind::RemoveBelief:
      case FormulaKind::RemoveBeliefNewFocus: use(Flow::Belief, *t, false, bound, true); return;
      case FormulaKind::Constraint: conditionParts(*t, bound); return;
      case FormulaKind::Action:
        if (const auto* l = t->as<Literal>(); l && l->isInternalAction()) libraryCall(*l, bound);
        return;
      default: return;
    }
  }

  // An internal action builds its arguments; a compiled one binds its outputs.
  void libraryCall(const Literal& l, const Names& bound) {
    const CompiledAction* a = findCompiledAction(l.functor);
    if (l.functor == ".abolish" && l.args.size() == 1) {
      use(Flow::Belief, *l.args[0], false, bound, true);  // a pattern, as -b's
      return;
    }
    if (auto waited = waitedTrigger(l)) {
      // The event's belief meets the literal, as a query's would (or the
      // removed one, as -b's pattern); a goal's, as a trigger's would.
      use(waited->type == TriggerType::Belief ? Flow::Belief : Flow::Goal, *waited->literal, false, bound, true);
      for (std::size_t k = 1; k < l.args.size(); ++k) printed.push_back({l.args[k].get(), plan_});
      return;
    }
    for (std::size_t k = 0; k < l.args.size(); ++k) {
      // A query is solved as a context is: its literals meet the beliefs.
      if (a && a->query >= 0 && argumentAt(a->query, l.args.size()) == k) conditionParts(*l.args[k], bound);
      else printed.push_back({l.args[k].get(), plan_});
    }
    if (a) libraryCalls.push_back({&l, plan_, restrictedTo(bound, l)});
  }

  // A query of a predicate with rules meets its rules' answers (and its
  // heads meet the query's arguments) and its stored beliefs; a change
  // (`storedOnly`: a removal) only the beliefs.
  void use(Flow flow, const Term& term, bool writes, const Names& bound, bool storedOnly = false) {
    const auto* l = term.as<Literal>();
    if (!l || l->isInternalAction()) return;
    if (auto sig = signatureOf(*l)) {
      Names here = restrictedTo(bound, *l);
      if (flow == Flow::Belief && !writes && !storedOnly && rules_.contains(*sig)) {
        uses.push_back({{Flow::RuleCall, *sig}, l, plan_, true, here, restrictedTo(seen_, *l)});
        uses.push_back({{Flow::Rule, *sig}, l, plan_, false, here, std::nullopt});
      }
      uses.push_back({{flow, *sig}, l, plan_, writes, std::move(here),
                      writes ? std::optional<Names>(restrictedTo(seen_, *l)) : std::nullopt});
    }
  }

  const Agent& agent_;
  const Interface* interface_;
  std::map<Signature, std::vector<std::size_t>> rules_;
  std::size_t plan_ = 0;
  Names seen_;  // the plan's variables that occurred before the formula visited
};

}  // namespace

TermFlows collectTermFlows(const Agent& agent, const Interface* interface) {
  GroundArguments ground = groundArguments(agent, GoalBindings::Bind, interface);
  Collector collected(agent, interface);
  for (std::size_t i = 0; i < agent.plans.size(); ++i) collected.plan(i, ground);
  RuleGround calls = ruleGround(agent, collected.uses);
  for (std::size_t k = 0; k < agent.rules.size(); ++k) collected.clause(k, agent.plans.size() + k, calls);
  return {std::move(collected.uses), std::move(collected.meets), std::move(collected.libraryCalls),
          std::move(collected.printed), std::move(collected.answers)};
}

}  // namespace aslc::analysis
