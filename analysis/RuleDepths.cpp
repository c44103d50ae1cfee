#include "analysis/RuleDepths.h"

#include <algorithm>
#include <functional>
#include <optional>

#include "analysis/Rules.h"
#include "analysis/Shrinking.h"
#include "analysis/TermFlows.h"

namespace aslc::analysis {

using namespace ast;

namespace {

// The literals a clause body calls, under `&`, `|` and `not`.
void forEachCall(const Term& t, const std::function<void(const Literal&)>& fn) {
  if (const auto* b = t.as<Binary>(); b && (b->op == BinaryOp::And || b->op == BinaryOp::Or)) {
    forEachCall(*b->lhs, fn);
    forEachCall(*b->rhs, fn);
  } else if (const auto* u = t.as<Unary>(); u && u->op == UnaryOp::Not) {
    forEachCall(*u->operand, fn);
  } else if (const auto* l = t.as<Literal>()) {
    fn(*l);
  }
}

// Strongly connected components of the rule call graph (Tarjan's, with an
// explicit stack: a generated program may chain thousands of rules).
class Cycles {
 public:
  explicit Cycles(const std::map<Signature, std::vector<Signature>>& calls) : calls_(calls) {}

  RuleDepths run() {
    for (const auto& [sig, _] : calls_) {
      if (!index_.contains(sig)) visit(sig);
    }
    return std::move(out_);
  }

 private:
  struct Visit {
    Signature sig;
    std::size_t next = 0;
  };

  void visit(const Signature& root) {
    std::vector<Visit> work{{root}};
    enter(root);
    while (!work.empty()) {
      Visit& v = work.back();
      const std::vector<Signature>& out = calls_.at(v.sig);
      if (v.next < out.size()) {
        const Signature& to = out[v.next++];
        if (!index_.contains(to)) {
          enter(to);
          work.push_back({to});
        } else if (onStack_.contains(to)) {
          low_[v.sig] = std::min(low_[v.sig], index_[to]);
        }
        continue;
      }
      Signature done = v.sig;
      work.pop_back();
      if (!work.empty()) low_[work.back().sig] = std::min(low_[work.back().sig], low_[done]);
      if (low_[done] != index_[done]) continue;
      std::vector<Signature> members;
      for (bool last = false; !last;) {
        Signature s = stack_.back();
        stack_.pop_back();
        onStack_.erase(s);
        out_.cycle[s] = out_.depths.size();
        last = s == done;
        members.push_back(std::move(s));
      }
      std::reverse(members.begin(), members.end());
      out_.members.push_back(std::move(members));
      out_.depths.emplace_back();
    }
  }

  void enter(const Signature& sig) {
    index_[sig] = low_[sig] = next_++;
    stack_.push_back(sig);
    onStack_.insert(sig);
  }

  const std::map<Signature, std::vector<Signature>>& calls_;
  std::map<Signature, std::size_t> index_, low_;
  std::vector<Signature> stack_;
  std::set<Signature> onStack_;
  std::size_t next_ = 0;
  RuleDepths out_;
};

// The depth argument `k` gives `rule`, a rule that calls only itself, if
// every recursive call passes a proper part of the head's argument k and
// every other call passes it ground: from an argument of W cells, each
// recursive call passes at least `shrink` cells fewer, and a call recurses
// only with at least `smallest` cells (the smallest recursive head).
std::optional<unsigned> shrinkingDepth(const Program& program, const TermWidths& widths, const TermFlows& flows,
                                       const Signature& rule, std::size_t k) {
  const Agent& agent = program.agent();
  std::vector<std::size_t> clauses = rulesOf(agent).at(rule);
  unsigned shrink = kMaxTermCells, smallest = kMaxTermCells;
  for (std::size_t c : clauses) {
    const auto* head = agent.rules[c].head->as<Literal>();
    bool ok = true, recursive = false;
    forEachCall(*agent.rules[c].body, [&](const Literal& call) {
      if (signatureOf(call) != rule) return;
      recursive = true;
      const auto* passed = call.args[k]->as<Variable>();
      ok = ok && passed && !passed->anonymous() && properPart(*head->args[k], passed->name);
    });
    if (!ok) return std::nullopt;
    if (!recursive) continue;
    unsigned cells = cellsOf(*head->args[k]);
    shrink = std::min(shrink, cells - 1);
    smallest = std::min(smallest, cells);
  }
  unsigned deepest = 1;
  for (const Use& u : flows.uses) {
    if (!u.writes || u.channel != Channel{Flow::RuleCall, rule}) continue;
    std::size_t clause = u.plan - agent.plans.size();
    if (u.plan >= agent.plans.size() && signatureOf(*agent.rules[clause].head->as<Literal>()) == rule) continue;
    const Term& arg = *u.literal->args[k];
    if (!groundIn(arg, u.bound)) return std::nullopt;
    unsigned cells = u.plan < agent.plans.size() ? widths.cellsIn(arg, u.plan) : cellsOf(arg, [&](const Variable& v) {
      auto it = widths.clauses[clause].variables.find(v.name);
      return it == widths.clauses[clause].variables.end() ? 1u : it->second.cells;
    });
    deepest = std::max(deepest, nestedCalls(cells, smallest, shrink));
  }
  return deepest;
}

}  // namespace

RuleDepths computeRuleDepths(const Program& program, const TermWidths& widths, const Declarations& declarations,
                             DiagnosticEngine& diags) {
  const Agent& agent = program.agent();
  std::map<Signature, std::vector<std::size_t>> rules = rulesOf(agent);
  std::map<Signature, std::vector<Signature>> calls;
  std::set<Signature> callsItself;
  for (const auto& [sig, clauses] : rules) {
    std::vector<Signature>& out = calls[sig];
    for (std::size_t c : clauses) {
      forEachCall(*agent.rules[c].body, [&](const Literal& call) {
        auto callee = signatureOf(call);
        if (!callee || !rules.contains(*callee)) return;
        out.push_back(*callee);
        if (*callee == sig) callsItself.insert(sig);
      });
    }
  }
  RuleDepths result = Cycles(calls).run();
  TermFlows flows = collectTermFlows(agent);
  for (std::size_t i = 0; i < result.depths.size(); ++i) {
    const std::vector<Signature>& members = result.members[i];
    RuleDepth& d = result.depths[i];
    if (members.size() == 1 && !callsItself.contains(members[0])) continue;
    for (const Signature& m : members) {
      if (auto it = declarations.depths.find(m); it != declarations.depths.end()) {
        d = {std::max(d.source == RuleDepth::Source::Declared ? d.depth : 0u, it->second.value), RuleDepth::Source::Declared, 0};
      }
    }
    if (d.source == RuleDepth::Source::Declared) continue;
    if (members.size() == 1) {
      for (std::size_t k = 0; k < members[0].arity; ++k) {
        auto depth = shrinkingDepth(program, widths, flows, members[0], k);
        if (depth && (d.source != RuleDepth::Source::ShrinkingArgument || *depth < d.depth)) {
          d = {*depth, RuleDepth::Source::ShrinkingArgument, k};
        }
      }
    }
    if (d.source == RuleDepth::Source::ShrinkingArgument) continue;
    d = {kAssumedRuleDepth, RuleDepth::Source::Assumed, 0};
    const Rule& first = agent.rules[rules.at(members[0]).front()];
    diags.report(DiagId::AssumedRuleDepth, first.head->range, {members[0].str(), std::to_string(kAssumedRuleDepth)})
        .note({}, "declare how deep it can go with '{ depth(" + members[0].str() + ", N) }'");
  }
  return result;
}

}  // namespace aslc::analysis
