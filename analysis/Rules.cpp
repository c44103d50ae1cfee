#include "analysis/Rules.h"

#include <algorithm>
#include <cstdint>
#include <set>
#include <utility>

#include "analysis/ForLoops.h"
#include "analysis/LibraryGoals.h"
#include "frontend/AstWalk.h"
#include "frontend/StandardLibrary.h"
#include "support/StableSort.h"

namespace aslc::analysis {

using namespace ast;

std::map<Signature, std::vector<std::size_t>> rulesOf(const Agent& agent) {
  std::map<Signature, std::vector<std::size_t>> rules;
  for (std::size_t k = 0; k < agent.rules.size(); ++k) {
    if (auto sig = signatureOf(*agent.rules[k].head)) rules[*sig].push_back(k);
  }
  return rules;
}

BeliefOrder beliefOrder(const Agent& agent) {
  BeliefOrder order;
  order.groupOf.assign(agent.beliefs.size(), 0);
  auto rules = rulesOf(agent);
  // A predicate's beliefs and rules in program order.
  std::map<Signature, std::vector<std::pair<std::uint32_t, Candidate>>> items;
  for (const auto& [sig, clauses] : rules) {
    for (std::size_t k : clauses) items[sig].push_back({agent.rules[k].order, {false, k}});
  }
  for (std::size_t k = 0; k < agent.beliefs.size(); ++k) {
    auto sig = signatureOf(*agent.beliefs[k].literal);
    if (sig && rules.contains(*sig)) items[*sig].push_back({agent.beliefs[k].order, {true, k}});
  }
  for (auto& [sig, list] : items) {
    stableSort(list, [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<Candidate>& out = order.candidates[sig];
    out.push_back({true, 0});
    unsigned group = 0;
    bool afterRule = false;
    for (const auto& [at, item] : list) {
      if (!item.stored) {
        out.push_back(item);
        afterRule = true;
        continue;
      }
      if (afterRule) out.push_back({true, ++group});
      afterRule = false;
      order.groupOf[item.index] = group;
    }
    if (group > 0) order.groups[sig] = group;
  }
  return order;
}

namespace {

SolverSize& operator+=(SolverSize& a, const SolverSize& b) {
  a.cells += b.cells;
  a.nodes += b.nodes;
  a.choices += b.choices;
  return a;
}

SolverSize max(const SolverSize& a, const SolverSize& b) {
  return {std::max(a.cells, b.cells), std::max(a.nodes, b.nodes), std::max(a.choices, b.choices)};
}

// What solver.c pushes for each goal; all of a body's goals may be live at
// once (an over-approximation for the two sides of a `|`).
class Sizer {
 public:
  Sizer(const Agent& agent, const std::vector<unsigned>& clauseCells, const RuleDepths& depths)
      : agent_(agent), clauseCells_(clauseCells), depths_(depths), rules_(rulesOf(agent)) {}

  // A query of compiled code: each rule call in it starts at the top.
  SolverSize query(const Term& q) {
    SolverSize size;
    walk(q, 0, kNoCycle, true, size);
    return size;
  }

 private:
  const Signature* rule(const Term& t) {
    const auto* l = t.as<Literal>();
    auto sig = l ? signatureOf(*l) : std::nullopt;
    if (!sig) return nullptr;
    auto it = rules_.find(*sig);
    return it == rules_.end() ? nullptr : &it->first;
  }

  static constexpr std::size_t kNoCycle = static_cast<std::size_t>(-1);

  // `depth`: how many more activations of the rules of `cycle` (the
  // caller's) may nest; a call into another cycle starts with its depth.
  // `callee(sig, depth)` gives what a call needs.
  template <typename Callee>
  void walk(const Term& t, unsigned depth, std::size_t cycle, bool top, SolverSize& size, Callee&& callee) {
    if (const auto* b = t.as<Binary>(); b && (b->op == BinaryOp::And || b->op == BinaryOp::Or)) {
      if (!top) (b->op == BinaryOp::And ? size.nodes : size.choices) += 1;
      walk(*b->lhs, depth, cycle, top, size, callee);
      walk(*b->rhs, depth, cycle, top, size, callee);
    } else if (const auto* u = t.as<Unary>(); u && u->op == UnaryOp::Not) {
      if (!top) size.nodes += 1, size.choices += 1;
      walk(*u->operand, depth, cycle, top, size, callee);
    } else if (const Term* searched = top ? searchedQuery(t) : nullptr) {
      walk(*searched, depth, cycle, top, size, callee);  // .findall in a context: its calls live beside the others
    } else if (std::vector<const Literal*> counts = top ? countCalls(t) : std::vector<const Literal*>{}; !counts.empty()) {
      for (const Literal* count : counts) walk(*count->args[0], depth, cycle, top, size, callee);  // so do .count(Q)'s
    } else if (const Signature* called = rule(t)) {
      size.nodes += 1;                  // its exit
      size.choices += top ? 2 : 1;      // its next clause; where a top call starts
      std::size_t to = depths_.cycle.at(*called);
      size += callee(*called, to == cycle ? depth : depths_.depths[to].depth);
    } else if (const auto* l = t.as<Literal>(); l && !top && !l->args.empty() &&
                                                 l->functorKind != FunctorKind::True && l->functorKind != FunctorKind::False) {
      size.choices += 1;  // the next belief
    }
  }

  void walk(const Term& t, unsigned depth, std::size_t cycle, bool top, SolverSize& size) {
    walk(t, depth, cycle, top, size, [&](const Signature& sig, unsigned d) { return need(sig, d); });
  }

  using Activation = std::pair<Signature, unsigned>;  // a rule, and how deep its cycle may still nest

  // One activation of `a.first` and the calls it makes, from what its
  // callees need; `callee` gives that (or collects them).
  template <typename Callee>
  SolverSize activation(const Activation& a, Callee&& callee) {
    SolverSize most;
    for (std::size_t k : rules_.at(a.first)) {
      const Rule& r = agent_.rules[k];
      SolverSize clause{k < clauseCells_.size() ? clauseCells_[k] : 0, 0, 0};
      if (r.body) walk(*r.body, a.second - 1, depths_.cycle.at(a.first), false, clause, callee);
      most = max(most, clause);
    }
    return most;
  }

  // The most one activation of `sig` and the calls it makes can hold.
  // Callees first, from an explicit stack: a chain of 40,000 rules, each
  // calling the next, is as deep as it is long. The activations form no
  // cycle (a call in the same cycle of rules has one less depth left, one
  // into another cycle cannot lead back), so this ends.
  SolverSize need(const Signature& sig, unsigned depth) {
    if (depth == 0) return {};
    Activation start{sig, depth};
    if (auto it = memo_.find(start); it != memo_.end()) return it->second;
    std::vector<Activation> work{start};
    while (!work.empty()) {
      Activation a = work.back();
      if (memo_.contains(a)) {
        work.pop_back();
        continue;
      }
      std::size_t waiting = work.size();
      activation(a, [&](const Signature& s, unsigned d) {
        Activation c{s, d};
        if (d > 0 && !memo_.contains(c)) work.push_back(std::move(c));
        return SolverSize{};
      });
      if (work.size() > waiting) continue;
      memo_[a] = activation(a, [&](const Signature& s, unsigned d) { return d == 0 ? SolverSize{} : memo_.at({s, d}); });
      work.pop_back();
    }
    return memo_.at(start);
  }

  const Agent& agent_;
  const std::vector<unsigned>& clauseCells_;
  const RuleDepths& depths_;
  std::map<Signature, std::vector<std::size_t>> rules_;
  std::map<Activation, SolverSize> memo_;
};

template <typename Fn>
void forEachQuery(const Body& body, Fn&& fn) {
  for (const Formula& f : body.formulas) {
    if (f.kind == FormulaKind::Test && f.term) fn(*f.term);
    // The query of .findall, .setof, .count.
    if (f.kind == FormulaKind::Action && f.term) {
      if (const Term* searched = searchedQuery(*f.term)) fn(*searched);
    }
    // The queries of the function .count(Q), searched where the formula runs.
    auto counted = [&](const Term& t) {
      for (const Literal* count : countCalls(t)) fn(*count->args[0]);
    };
    if (f.term) counted(*f.term);
    for (const ConditionalBody& branch : f.branches) {
      if (branch.condition) counted(*branch.condition);
    }
    for (const ConditionalBody& branch : f.branches) {
      if (branch.condition) fn(*branch.condition);
      forEachQuery(branch.body, fn);
    }
    if (f.elseBody) forEachQuery(*f.elseBody, fn);
  }
}

}  // namespace

SolverSize solverSize(const Program& program, const std::vector<unsigned>& clauseCells, const RuleDepths& depths) {
  const Agent& agent = program.agent();
  if (agent.rules.empty()) return {};
  Sizer sizer(agent, clauseCells, depths);
  SolverSize most;
  auto query = [&](const Term& q) { most = max(most, sizer.query(q)); };
  for (const Plan& plan : agent.plans) {
    if (plan.context) query(*plan.context);
    if (plan.body) forEachQuery(*plan.body, query);
  }
  return most;
}

}  // namespace aslc::analysis
