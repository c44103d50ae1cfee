#include "analysis/TermWidths.h"

#include <algorithm>
#include <set>
#include <utility>

#include "analysis/Bindings.h"
#include "analysis/Rules.h"
#include "frontend/AstWalk.h"

namespace aslc::analysis {

using namespace ast;

unsigned cellsOf(const Term& term, const VariableCells& variable) {
  switch (term.kind) {
    case TermKind::Variable: return variable(*term.as<Variable>());
    case TermKind::Literal: {
      unsigned cells = 1;
      for (const TermPtr& a : term.as<Literal>()->args) cells += cellsOf(*a, variable);
      return cells;
    }
    case TermKind::List: {
      const auto* l = term.as<List>();
      unsigned cells = 1;  // the [] at the end, or replaced by the tail
      for (const TermPtr& e : l->elements) cells += cellsOf(*e, variable) + 1;
      if (l->tail) cells += cellsOf(*l->tail, variable) - 1;
      return cells;
    }
    default: return 1;  // numbers, strings; an expression evaluates to a number
  }
}

unsigned cellsOf(const Term& term) {
  return cellsOf(term, [](const Variable&) { return 1u; });
}

unsigned TermWidths::cellsIn(const Term& term, std::optional<std::size_t> plan) const {
  return cellsOf(term, [&](const Variable& v) {
    if (!plan || v.anonymous()) return 1u;
    auto it = frames.at(*plan).variables.find(v.name);
    return it == frames[*plan].variables.end() ? 1u : it->second.cells;
  });
}

unsigned TermWidths::argumentCells(const Term& literal, std::optional<std::size_t> plan) const {
  const auto* l = literal.as<Literal>();
  if (!l) return 0;
  unsigned cells = 0;
  for (const TermPtr& a : l->args) cells += cellsIn(*a, plan);
  return cells;
}

namespace {

// Where values travel between terms of different plans: the beliefs of a
// predicate, the events of a goal, the answers of a rule, and the
// bindings a finished goal hands back to the formula that posted it.
enum class Flow : std::uint8_t { Belief, Goal, Test, Rule, GoalAnswer, TestAnswer };
using Channel = std::pair<Flow, Signature>;
constexpr std::size_t kNoPlan = static_cast<std::size_t>(-1);  // initial beliefs and goals: constants

// A literal's arguments written to a channel, or matched against what it
// carries. `bound`: the plan's variables certainly bound before the match;
// only the others can take a value there.
struct Use {
  Channel channel;
  const Literal* literal;
  std::size_t plan;
  bool writes;
  Names bound;
};

// `lhs = rhs` in a plan.
struct Meet {
  const Term* lhs;
  const Term* rhs;
  std::size_t plan;
  Names bound;
};

// The uses and meets of every plan, each with what is bound before it.
class Collector : public BindingVisitor {
 public:
  explicit Collector(const Agent& agent) : agent_(agent), rules_(rulesOf(agent)) {}

  std::vector<Use> uses;
  std::vector<Meet> meets;
  std::vector<std::pair<const Term*, std::size_t>> printed;  // built once, never stored

  void plan(std::size_t index, const GroundArguments& ground) {
    const Plan& plan = agent_.plans[index];
    const auto* trigger = plan.trigger.literal->as<Literal>();
    auto sig = trigger ? signatureOf(*trigger) : std::nullopt;
    if (!sig) return;
    plan_ = index;
    Flow flow = plan.trigger.type == TriggerType::Belief ? Flow::Belief
                : plan.trigger.type == TriggerType::Achieve ? Flow::Goal : Flow::Test;
    uses.push_back({{flow, *sig}, trigger, index, false, {}});
    if (flow != Flow::Belief) {
      // Its trigger, as the plan ends, answers the goal.
      uses.push_back({{flow == Flow::Goal ? Flow::GoalAnswer : Flow::TestAnswer, *sig}, trigger, index, true, {}});
    }
    // A finished goal counts as binding its arguments: a plan that leaves
    // one unbound lets a later formula bind it, and a larger term than its
    // room then faults TERM_TOO_LARGE (docs/bounds.md).
    walkBindings(plan, ground, GoalBindings::Bind, *this);
  }

  void condition(const Term& t, const Names& bound) override {
    if (const auto* b = t.as<Binary>()) {
      if (b->op == BinaryOp::And || b->op == BinaryOp::Or) {
        condition(*b->lhs, bound);
        condition(*b->rhs, bound);
      } else if (b->op == BinaryOp::Unify) {
        meets.push_back({b->lhs.get(), b->rhs.get(), plan_, bound});
      }
    } else if (const auto* u = t.as<Unary>()) {
      if (u->op == UnaryOp::Not) condition(*u->operand, bound);
    } else {
      use(Flow::Belief, t, false, bound);
    }
  }

  void formula(const Formula& f, const Names& bound) override {
    const Term* t = f.term.get();
    if (!t) return;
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
      case FormulaKind::Constraint: condition(*t, bound); return;
      case FormulaKind::Action:
        if (const auto* l = t->as<Literal>(); l && l->isInternalAction()) {
          for (const TermPtr& a : l->args) printed.push_back({a.get(), plan_});
        }
        return;
      default: return;
    }
  }

 private:
  // A query of a predicate with rules meets its rules' answers and its
  // stored beliefs; a change (`storedOnly`: a removal) only the beliefs.
  void use(Flow flow, const Term& term, bool writes, const Names& bound, bool storedOnly = false) {
    const auto* l = term.as<Literal>();
    if (!l || l->isInternalAction()) return;
    if (auto sig = signatureOf(*l)) {
      if (flow == Flow::Belief && !writes && !storedOnly && rules_.contains(*sig)) {
        uses.push_back({{Flow::Rule, *sig}, l, plan_, false, bound});
      }
      uses.push_back({{flow, *sig}, l, plan_, writes, bound});
    }
  }

  const Agent& agent_;
  std::map<Signature, std::vector<std::size_t>> rules_;
  std::size_t plan_ = 0;
};

// Widths only grow and stop at kMaxTermCells, so the iteration ends.
class Solver {
 public:
  explicit Solver(TermWidths& widths) : widths_(widths) {}

  bool changed = false;
  std::map<const Term*, unsigned> tooLarge;  // terms that can exceed the limit, and the cells first seen

  unsigned built(const Term& t, std::size_t plan) {
    unsigned cells = widths_.cellsIn(t, plan == kNoPlan ? std::nullopt : std::optional<std::size_t>(plan));
    if (cells > kMaxTermCells) {
      tooLarge.emplace(&t, cells);
      return kMaxTermCells;
    }
    return cells;
  }

  void write(const Channel& c, std::size_t k, unsigned cells) {
    std::vector<unsigned>& args = channels_[c];
    if (args.size() <= k) args.resize(k + 1, 0);
    if (cells > args[k]) {
      args[k] = cells;
      changed = true;
    }
  }

  void run(const Use& u) {
    for (std::size_t k = 0; k < u.literal->args.size(); ++k) {
      const Term& arg = *u.literal->args[k];
      if (u.writes) {
        write(u.channel, k, built(arg, u.plan));
        continue;
      }
      auto c = channels_.find(u.channel);
      if (c != channels_.end() && k < c->second.size() && c->second[k] > 0) receive(arg, c->second[k], u.plan, u.bound);
    }
  }

  // Unification binds one side's unbound variables to the other side's
  // value: a variable takes the other side's width where that side is
  // ground before the formula; a structure's variables take what the other
  // side's value can leave for them.
  void meet(const Term& a, const Term& b, std::size_t plan, const Names& bound) {
    const auto* va = a.as<Variable>();
    const auto* vb = b.as<Variable>();
    if (va || vb) {
      const Term& var = va ? a : b;
      const Term& other = va ? b : a;
      if (groundIn(other, bound)) receive(var, built(other, plan), plan, bound);
      if (!var.as<Variable>()->anonymous()) receive(other, built(var, plan), plan, bound);
      return;
    }
    const auto* la = a.as<Literal>();
    const auto* lb = b.as<Literal>();
    if (la && lb && la->functor == lb->functor && la->args.size() == lb->args.size()) {
      for (std::size_t k = 0; k < la->args.size(); ++k) meet(*la->args[k], *lb->args[k], plan, bound);
      return;
    }
    const auto* xa = a.as<List>();
    const auto* xb = b.as<List>();
    if (xa && xb) meetLists(*xa, 0, *xb, 0, plan, bound);
  }

 private:
  void raise(std::size_t plan, const std::string& name, unsigned cells) {
    if (plan == kNoPlan) return;
    auto it = widths_.frames[plan].variables.find(name);
    if (it == widths_.frames[plan].variables.end() || cells <= it->second.cells) return;
    it->second.cells = std::min(cells, kMaxTermCells);
    changed = true;
  }

  // `pattern` matched against a value of `cells` cells.
  void receive(const Term& pattern, unsigned cells, std::size_t plan, const Names& bound) {
    if (const auto* v = pattern.as<Variable>()) {
      if (!v->anonymous() && !bound.contains(v->name)) raise(plan, v->name, cells);
      return;
    }
    // Every other variable of the pattern takes at least one cell.
    unsigned skeleton = cellsOf(pattern);
    unsigned room = cells > skeleton ? cells - skeleton + 1 : 1;
    forEachVariable(pattern, [&](const std::string& name, SourceRange) {
      if (!bound.contains(name)) raise(plan, name, room);
    });
  }

  // Element by element; where one list ends in a tail, the other's
  // remaining elements (and tail) are its value.
  void meetLists(const List& a, std::size_t i, const List& b, std::size_t j, std::size_t plan, const Names& bound) {
    for (; i < a.elements.size() && j < b.elements.size(); ++i, ++j) meet(*a.elements[i], *b.elements[j], plan, bound);
    const List* longer = i < a.elements.size() ? &a : j < b.elements.size() ? &b : nullptr;
    const List* shorter = longer == &a ? &b : &a;
    if (!longer) {
      if (a.tail && b.tail) meet(*a.tail, *b.tail, plan, bound);
      return;
    }
    if (!shorter->tail) return;  // lengths differ: no match
    std::size_t from = longer == &a ? i : j;
    if (const auto* tail = shorter->tail->as<List>()) return meetLists(*longer, from, *tail, 0, plan, bound);
    // The rest of the longer list: its cells as a list of its own.
    unsigned rest = 1;
    bool ground = true;
    for (std::size_t k = from; k < longer->elements.size(); ++k) {
      rest += built(*longer->elements[k], plan) + 1;
      ground = ground && groundIn(*longer->elements[k], bound);
    }
    if (longer->tail) {
      rest += built(*longer->tail, plan) - 1;
      ground = ground && groundIn(*longer->tail, bound);
    }
    rest = std::min(rest, kMaxTermCells);
    if (ground) receive(*shorter->tail, rest, plan, bound);
    const auto* tailVar = shorter->tail->as<Variable>();
    if (tailVar && !tailVar->anonymous()) {
      unsigned tail = built(*shorter->tail, plan);
      for (std::size_t k = from; k < longer->elements.size(); ++k) receive(*longer->elements[k], tail > 2 ? tail - 2 : 1, plan, bound);
      if (longer->tail) receive(*longer->tail, tail, plan, bound);
    }
  }

  TermWidths& widths_;
  std::map<Channel, std::vector<unsigned>> channels_;
};

FrameLayout initialLayout(const Plan& plan) {
  FrameLayout layout;
  std::vector<std::string> order;
  auto add = [&](const std::string& name, SourceRange) {
    if (layout.variables.emplace(name, VariableSlot{}).second) order.push_back(name);
  };
  forEachVariable(*plan.trigger.literal, add);
  if (plan.context) forEachVariable(*plan.context, add);
  if (plan.body) forEachVariable(*plan.body, add);
  layout.cells = static_cast<unsigned>(order.size());
  return layout;
}

// Offsets in order of first occurrence, now that the widths are known.
void placeVariables(const Plan& plan, FrameLayout& layout) {
  std::set<std::string> placed;
  layout.cells = 0;
  auto place = [&](const std::string& name, SourceRange) {
    if (!placed.insert(name).second) return;
    VariableSlot& slot = layout.variables.at(name);
    slot.offset = layout.cells;
    layout.cells += slot.cells;
  };
  forEachVariable(*plan.trigger.literal, place);
  if (plan.context) forEachVariable(*plan.context, place);
  if (plan.body) forEachVariable(*plan.body, place);
}

}  // namespace

TermWidths computeTermWidths(const Program& program, const std::vector<Signature>& percepts, DiagnosticEngine& diags,
                             bool& complete) {
  const Agent& agent = program.agent();
  TermWidths widths;
  for (const Plan& plan : agent.plans) widths.frames.push_back(initialLayout(plan));

  GroundArguments ground = groundArguments(agent, GoalBindings::Bind);
  Collector collected(agent);
  for (std::size_t i = 0; i < agent.plans.size(); ++i) collected.plan(i, ground);
  const std::vector<Use>& uses = collected.uses;

  Solver solver(widths);
  // Constants and percepts write once.
  auto writeConstants = [&](Flow flow, const Term& literal) {
    const auto* l = literal.as<Literal>();
    auto sig = l ? signatureOf(*l) : std::nullopt;
    if (!sig) return;
    for (std::size_t k = 0; k < l->args.size(); ++k) solver.write({flow, *sig}, k, solver.built(*l->args[k], kNoPlan));
  };
  for (const Belief& b : agent.beliefs) writeConstants(Flow::Belief, *b.literal);
  for (const InitialGoal& g : agent.initialGoals) writeConstants(Flow::Goal, *g.literal);
  for (const Signature& p : percepts) {
    for (std::size_t k = 0; k < p.arity; ++k) solver.write({Flow::Belief, p}, k, 1);
  }
  // A rule answers with its clauses' heads; their variables hold simple values.
  for (const auto& [sig, clauses] : rulesOf(agent)) {
    for (std::size_t c : clauses) writeConstants(Flow::Rule, *agent.rules[c].head);
  }
  do {
    solver.changed = false;
    for (const Use& u : uses) solver.run(u);
    for (const Meet& m : collected.meets) solver.meet(*m.lhs, *m.rhs, m.plan, m.bound);
  } while (solver.changed);

  for (const auto& [term, plan] : collected.printed) solver.built(*term, plan);
  for (const auto& [term, cells] : solver.tooLarge) {
    complete = false;
    diags.report(DiagId::UnboundedTerm, term->range, {std::to_string(kMaxTermCells)})
        .note({}, "a variable bound to a structure or list holds a copy of it; a list that a recursion keeps extending "
                  "has no static bound");
  }
  for (std::size_t i = 0; i < agent.plans.size(); ++i) placeVariables(agent.plans[i], widths.frames[i]);
  return widths;
}

}  // namespace aslc::analysis
