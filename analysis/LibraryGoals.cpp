#include "analysis/LibraryGoals.h"

#include <algorithm>
#include <cstdint>
#include <optional>

namespace aslc::analysis {

using namespace ast;

namespace {

// A list of c cells has at most (c - 1) / 2 elements, and a list the
// runtime builds at most (kMaxTermCells - 1) / 2.
unsigned elementsIn(unsigned cells) { return (std::min(cells, kMaxTermCells) - 1) / 2; }

using Interval = std::pair<std::int64_t, std::int64_t>;
// What earlier `.range` goals of a conjunction bound: their variables'
// integers (`.range(A, 1, 2) & .range(B, A, 2)`).
using Intervals = std::map<std::string, Interval>;

// The integers `t` can be where it is read, Java's (int) of a float
// constant included; none where the analysis does not know them all.
std::optional<Interval> integerRange(const Term& t, std::size_t scope, std::size_t plans, const ValueDomains& domains,
                                     const Intervals& earlier) {
  const Term* at = &t;
  bool negated = false;
  if (const auto* u = t.as<Unary>(); u && u->op == UnaryOp::Negate) {
    at = u->operand.get();
    negated = true;
  }
  if (const auto* n = at->as<Number>()) {
    auto v = static_cast<std::int64_t>(negated ? -n->value : n->value);  // (int) truncates toward 0
    return Interval{v, v};
  }
  if (const auto* v = t.as<Variable>(); v && earlier.contains(v->name)) return earlier.at(v->name);
  if (scope >= plans) return std::nullopt;  // a rule's arguments: their values are not followed
  Domain d = domains.valuesOf(t, scope);
  if (!d.finite() || d.values.empty()) return std::nullopt;
  std::int64_t least = INT64_MAX, most = INT64_MIN;
  for (const Value& value : d.values) {
    if (!value.isInteger) return std::nullopt;
    least = std::min(least, value.integer);
    most = std::max(most, value.integer);
  }
  return Interval{least, most};
}

// Walks the goals of contexts, conditions and rule bodies, and bounds each.
class Bounder {
 public:
  Bounder(const Program& program, const std::vector<FrameLayout>& frames, const std::vector<FrameLayout>& clauses,
          const ValueDomains& domains, DiagnosticEngine& diags, bool& complete)
      : agent_(program.agent()), frames_(frames), clauses_(clauses), domains_(domains), diags_(diags),
        complete_(complete) {}

  LibrarySolutions run() {
    for (std::size_t i = 0; i < agent_.plans.size(); ++i) {
      const Plan& plan = agent_.plans[i];
      Intervals none;
      if (plan.context) goals(*plan.context, i, none);
      if (plan.body) conditions(*plan.body, i);
    }
    for (std::size_t k = 0; k < agent_.rules.size(); ++k) {
      Intervals none;
      if (agent_.rules[k].body) goals(*agent_.rules[k].body, agent_.plans.size() + k, none);
    }
    return std::move(solutions_);
  }

 private:
  // `earlier`: what the goals before `t` in its conjunction bound; a
  // `.range` adds its variable.
  void goals(const Term& t, std::size_t scope, Intervals& earlier) {
    if (const auto* b = t.as<Binary>(); b && b->op == BinaryOp::And) {
      goals(*b->lhs, scope, earlier);
      goals(*b->rhs, scope, earlier);
    } else if (b && b->op == BinaryOp::Or) {
      Intervals left = earlier, right = earlier;
      goals(*b->lhs, scope, left);
      goals(*b->rhs, scope, right);
    } else if (const auto* u = t.as<Unary>(); u && u->op == UnaryOp::Not) {
      Intervals inner = earlier;
      goals(*u->operand, scope, inner);
    } else if (const CompiledAction* action = libraryGoal(t)) {
      goal(*action, *t.as<Literal>(), scope, earlier);
    }
  }

  void conditions(const Body& body, std::size_t scope) {
    for (const Formula& f : body.formulas) {
      for (const ConditionalBody& branch : f.branches) {
        Intervals none;
        if (branch.condition) goals(*branch.condition, scope, none);
        conditions(branch.body, scope);
      }
      if (f.elseBody) conditions(*f.elseBody, scope);
    }
  }

  void goal(const CompiledAction& action, const Literal& call, std::size_t scope, Intervals& earlier) {
    if (!action.enumerates) return void(solutions_[&call] = 1);
    const std::size_t plans = agent_.plans.size();
    std::optional<unsigned> most;
    if (action.name == ".range") {
      most = rangeExtent(call, scope, earlier);
    } else {
      const FrameLayout& layout = scope < plans ? frames_.at(scope) : clauses_.at(scope - plans);
      unsigned cells = cellsOf(*call.args[1], [&](const Variable& v) {  // the list: .member's, .nth's, the parts'
        auto it = layout.variables.find(v.name);
        return v.anonymous() || it == layout.variables.end() ? 1u : it->second.cells;
      });
      unsigned n = elementsIn(cells);
      most = action.name == ".sublist" ? n * (n + 1) / 2 + 1 : action.name == ".member" || action.name == ".nth" ? n : n + 1;
    }
    if (!most) {
      complete_ = false;
      diags_.report(DiagId::AnalysisLimit, call.range,
                    {"the solutions of '" + call.functor + "' have no bound: the analysis does not know the integers " +
                     "its bounds can be (or a step can be 0), and each is tried again on backtracking"});
      return;
    }
    solutions_[&call] = *most;
  }

  // The most values .range(X, S, E[, Step]) enumerates with X unbound; X
  // then takes integers between S and E.
  std::optional<unsigned> rangeExtent(const Literal& call, std::size_t scope, Intervals& earlier) {
    const std::size_t plans = agent_.plans.size();
    auto start = integerRange(*call.args[1], scope, plans, domains_, earlier);
    auto end = integerRange(*call.args[2], scope, plans, domains_, earlier);
    auto step = call.args.size() > 3 ? integerRange(*call.args[3], scope, plans, domains_, earlier) : Interval{1, 1};
    if (!start || !end || !step || (step->first <= 0 && step->second >= 0)) return std::nullopt;
    std::int64_t count = 0;
    if (step->first > 0 && end->second >= start->first) count = (end->second - start->first) / step->first + 1;
    if (step->second < 0 && start->second >= end->first) count = (start->second - end->first) / -step->second + 1;
    if (count > 0xFFFF) return std::nullopt;
    if (const auto* x = call.args[0]->as<Variable>(); x && !x->anonymous()) {
      earlier[x->name] = {std::min(start->first, end->first), std::max(start->second, end->second)};
    }
    return static_cast<unsigned>(count);
  }

  const Agent& agent_;
  const std::vector<FrameLayout>& frames_;
  const std::vector<FrameLayout>& clauses_;
  const ValueDomains& domains_;
  DiagnosticEngine& diags_;
  bool& complete_;
  LibrarySolutions solutions_;
};

}  // namespace

const CompiledAction* libraryGoal(const Term& t) {
  const auto* l = t.as<Literal>();
  const CompiledAction* a = l && l->isInternalAction() ? findCompiledAction(l->functor) : nullptr;
  return a && a->query < 0 ? a : nullptr;  // a query action is a search of its own
}

const Term* searchedQuery(const Term& t) {
  const auto* l = t.as<Literal>();
  const CompiledAction* a = l && l->isInternalAction() ? findCompiledAction(l->functor) : nullptr;
  if (!a || a->query < 0 || l->args.size() <= static_cast<std::size_t>(a->query)) return nullptr;
  return l->args[argumentAt(a->query, l->args.size())].get();
}

LibrarySolutions librarySolutions(const Program& program, const std::vector<FrameLayout>& frames,
                                  const std::vector<FrameLayout>& clauses, const ValueDomains& domains,
                                  DiagnosticEngine& diags, bool& complete) {
  return Bounder(program, frames, clauses, domains, diags, complete).run();
}

}  // namespace aslc::analysis
