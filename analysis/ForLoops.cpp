#include "analysis/ForLoops.h"

#include <map>
#include <optional>
#include <set>

#include "analysis/Annotations.h"
#include "analysis/Rules.h"
#include "frontend/AstWalk.h"
#include "frontend/StandardLibrary.h"

namespace aslc::analysis {

using namespace ast;

namespace {

// The most solutions a query has: a belief literal one per belief held, a
// rule the sum over its clauses and beliefs, an internal action what
// LibrarySolutions says (a query action one), a conjunction the product, a disjunction the sum.
// Unknown (nullopt) through recursive rules or beyond kMaxForSolutions.
class Counter {
 public:
  Counter(const Program& program, const std::vector<BeliefBound>& beliefs, const LibrarySolutions& library)
      : agent_(program.agent()), rules_(rulesOf(program.agent())), library_(library) {
    for (const BeliefBound& b : beliefs) held_[b.signature] = b.count;
  }

  std::optional<std::uint64_t> solutions(const Term& q) {
    if (const auto* b = q.as<Binary>(); b && (b->op == BinaryOp::And || b->op == BinaryOp::Or)) {
      auto l = solutions(*b->lhs), r = solutions(*b->rhs);
      if (!l || !r) return std::nullopt;
      return capped(b->op == BinaryOp::And ? *l * *r : *l + *r);
    }
    const auto* l = q.as<Literal>();
    if (!l || l->functorKind == FunctorKind::True) return 1;  // a relation, `not`, `true`
    if (l->functorKind == FunctorKind::False) return 0;
    if (l->isInternalAction()) {
      if (searchedQuery(q)) return 1;  // .findall, .setof and .count hold once, whatever their query finds
      auto it = library_.find(l);
      return it == library_.end() ? std::nullopt : capped(it->second);
    }
    auto sig = signatureOf(*l);
    if (!sig) return std::nullopt;
    // A belief matches once per way its annotations unify with the query's.
    auto ways = annotationWays(*l, *sig);
    if (!ways) return std::nullopt;
    auto rule = rules_.find(*sig);
    if (rule == rules_.end()) return l->args.empty() && l->annotations.empty() ? 1 : capped(held_[*sig] * *ways);
    if (!active_.insert(*sig).second) return std::nullopt;  // recursion
    std::uint64_t sum = held_[*sig] * *ways;  // its stored beliefs, beside its rules
    for (std::size_t k : rule->second) {
      const Rule& r = agent_.rules[k];
      auto n = r.body ? solutions(*r.body) : std::optional<std::uint64_t>{1};
      if (!n) {
        active_.erase(*sig);
        return std::nullopt;
      }
      sum += *n;
    }
    active_.erase(*sig);
    return capped(sum);
  }

 private:
  // Each annotation of the query takes one of the belief's: at most n^k ways.
  std::optional<std::uint64_t> annotationWays(const Literal& l, const Signature& sig) {
    if (l.annotations.empty()) return 1;
    if (!mostAnnotations_) mostAnnotations_ = mostAnnotations(agent_);
    auto it = mostAnnotations_->find(sig);
    std::uint64_t ways = 1, n = it == mostAnnotations_->end() ? 1 : it->second;
    for (std::size_t k = 0; k < l.annotations.size(); ++k) {
      ways *= n;
      if (ways > kMaxForSolutions) return std::nullopt;
    }
    return ways;
  }
  static std::optional<std::uint64_t> capped(std::uint64_t n) {
    return n > kMaxForSolutions ? std::nullopt : std::optional<std::uint64_t>{n};
  }
  const Agent& agent_;
  std::map<Signature, std::vector<std::size_t>> rules_;
  const LibrarySolutions& library_;
  std::map<Signature, unsigned> held_;
  std::set<Signature> active_;
  std::optional<std::map<Signature, unsigned>> mostAnnotations_;
};

template <typename Fn>
void forEachFor(const Body& body, Fn&& fn) {
  for (const Formula& f : body.formulas) {
    if (f.kind == FormulaKind::For) fn(f);
    for (const ConditionalBody& branch : f.branches) forEachFor(branch.body, fn);
    if (f.elseBody) forEachFor(*f.elseBody, fn);
  }
}

// Every variable of `body` outside its `for` loops, nested bodies included.
template <typename Fn>
void outsideLoops(const Body& body, Fn&& fn) {
  for (const Formula& f : body.formulas) {
    if (f.kind == FormulaKind::For) continue;
    if (f.term) forEachVariable(*f.term, fn);
    for (const ConditionalBody& branch : f.branches) {
      forEachVariable(*branch.condition, fn);
      outsideLoops(branch.body, fn);
    }
    if (f.elseBody) outsideLoops(*f.elseBody, fn);
    for (const Formula& operand : f.operands) {
      if (operand.term) forEachVariable(*operand.term, fn);
    }
  }
}

}  // namespace

std::vector<const Literal*> countCalls(const Plan& plan) {
  std::vector<const Literal*> out;
  auto add = [&](const Term& t) {
    std::vector<const Literal*> calls = countCalls(t);
    out.insert(out.end(), calls.begin(), calls.end());
  };
  if (plan.context) add(*plan.context);
  if (!plan.body) return out;
  forEachFormula(*plan.body, [&](const Formula& f) {
    if (f.term) add(*f.term);
    for (const ConditionalBody& branch : f.branches) {
      if (branch.condition) add(*branch.condition);
    }
  });
  return out;
}

std::optional<std::uint64_t> querySolutions(const Term& query, const Program& program,
                                            const std::vector<BeliefBound>& beliefs) {
  // The term widths, which size a .findall's result, come before the
  // solutions of internal-action goals (which need them): such a goal in Q
  // has no bound here.
  static const LibrarySolutions kNoGoals;
  return Counter(program, beliefs, kNoGoals).solutions(query);
}

std::vector<ForLoop> forLoops(const Plan& plan, const FrameLayout& frame, const Program& program,
                              const std::vector<BeliefBound>& beliefs, const LibrarySolutions& library) {
  std::vector<ForLoop> loops;
  if (!plan.body) return loops;
  std::vector<const Formula*> all;
  forEachFor(*plan.body, [&](const Formula& f) { all.push_back(&f); });
  // Most plans have no loop: they need neither the counter (which indexes
  // every rule and belief predicate) nor the variables' first uses.
  if (all.empty()) return loops;
  // Where each variable first occurs outside the `for` loops: a loop
  // unbinds its variables when it ends (Jason restores the bindings from
  // before it), so one used only by earlier loops is this loop's own too.
  std::map<std::string, std::uint32_t> firstUse;
  auto add = [&](const std::string& name, SourceRange range) { firstUse.emplace(name, range.begin); };
  forEachVariable(*plan.trigger.literal, add);
  if (plan.context) forEachVariable(*plan.context, add);
  outsideLoops(*plan.body, add);
  Counter counter(program, beliefs, library);
  unsigned offset = frame.cells;
  forEachFor(*plan.body, [&](const Formula& f) {
    // Bound before the loop: used before it outside the loops, or earlier in
    // a loop around it.
    std::set<std::string> before;
    for (const auto& [name, at] : firstUse) {
      if (at < f.range.begin) before.insert(name);
    }
    for (const Formula* outer : all) {
      if (outer == &f || outer->range.begin > f.range.begin || outer->range.end < f.range.end) continue;
      forEachVariable(*outer, [&](const std::string& name, SourceRange range) {
        if (range.begin < f.range.begin) before.insert(name);
      });
    }
    const Term* query = f.branches.empty() ? nullptr : f.branches.front().condition.get();
    if (!query) return;
    ForLoop loop;
    loop.formula = &f;
    loop.offset = offset;
    auto n = counter.solutions(*query);
    loop.capacity = n ? static_cast<unsigned>(*n) : kForSolutions;
    std::set<std::string> locals, stored;
    forEachVariable(f, [&](const std::string& name, SourceRange) {
      if (!before.contains(name)) locals.insert(name);
    });
    forEachVariable(*query, [&](const std::string& name, SourceRange) {
      if (locals.contains(name)) stored.insert(name);
    });
    loop.locals.assign(locals.begin(), locals.end());
    loop.stored.assign(stored.begin(), stored.end());
    for (const std::string& name : loop.stored) loop.solutionCells += frame.variables.at(name).cells;
    offset += loop.cells();
    loops.push_back(std::move(loop));
  });
  return loops;
}

}  // namespace aslc::analysis
