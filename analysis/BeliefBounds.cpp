#include "analysis/BeliefBounds.h"

#include <algorithm>
#include <functional>
#include <map>
#include <set>

#include "analysis/Annotations.h"
#include "frontend/AstWalk.h"

namespace aslc::analysis {

using namespace ast;

namespace {

struct AddSite {
  const Formula* formula;
  const Plan* plan;
  std::size_t planIndex;
};

void collectSites(const Body& body, const Plan& plan, std::size_t index, std::map<Signature, std::vector<AddSite>>& adds,
                  std::map<Signature, std::vector<AddSite>>& replaces) {
  forEachFormula(body, [&](const Formula& f) {
    if (f.kind != FormulaKind::AddBelief && f.kind != FormulaKind::ReplaceBelief) return;
    if (auto sig = signatureOf(*f.term)) (f.kind == FormulaKind::AddBelief ? adds : replaces)[*sig].push_back({&f, &plan, index});
  });
}

using Tuple = std::vector<Value>;
constexpr std::size_t kMaxTuples = 65536;

// Adds the beliefs one `+b(...)` site can add to `tuples`: every
// combination of its arguments' values. False if an argument can have any
// value, or there are too many to list.
bool addTuples(const Literal& literal, std::optional<std::size_t> plan, const ValueDomains& domains,
               std::set<Tuple>& tuples) {
  std::vector<std::vector<Value>> choices;
  std::size_t combinations = 1;
  for (const TermPtr& arg : literal.args) {
    Domain d = domains.valuesOf(*arg, plan);
    if (d.any) return false;
    choices.emplace_back(d.values.begin(), d.values.end());
    combinations *= choices.back().size();
    if (combinations > kMaxTuples) return false;
  }
  if (combinations == 0) return true;  // this site never runs
  Tuple tuple(choices.size());
  std::function<void(std::size_t)> fill = [&](std::size_t k) {
    if (k == choices.size()) {
      tuples.insert(tuple);
      return;
    }
    for (const Value& v : choices[k]) {
      tuple[k] = v;
      fill(k + 1);
    }
  };
  fill(0);
  return tuples.size() <= kMaxTuples;
}

}  // namespace

std::vector<BeliefBound> boundBeliefs(const Program& program, const Declarations& declarations,
                                      const std::vector<Signature>& percepts, const ValueDomains& domains,
                                      const TermWidths* widths, DiagnosticEngine* diags, bool& complete) {
  auto cellsOf = [&](const Term& literal, std::optional<std::size_t> plan) {
    return widths ? widths->argumentCells(literal, plan) : 0u;
  };
  const Agent& agent = program.agent();
  std::map<Signature, std::vector<AddSite>> adds;
  std::map<Signature, std::vector<AddSite>> replaces;
  for (std::size_t i = 0; i < agent.plans.size(); ++i) {
    if (agent.plans[i].body) collectSites(*agent.plans[i].body, agent.plans[i], i, adds, replaces);
  }
  std::map<Signature, unsigned> annotations = storedAnnotations(agent);
  std::map<Signature, std::set<Tuple>> initial;  // distinct initial beliefs
  std::map<Signature, unsigned> nonGroundInitial;  // `b(X).`: one belief each
  std::map<Signature, unsigned> initialCells;
  for (const Belief& b : agent.beliefs) {
    if (auto sig = signatureOf(*b.literal)) {
      if (!addTuples(*b.literal->as<Literal>(), std::nullopt, domains, initial[*sig])) ++nonGroundInitial[*sig];
      initialCells[*sig] = std::max(initialCells[*sig], cellsOf(*b.literal, std::nullopt));
    }
  }

  std::set<Signature> predicates;
  for (const auto& [sig, _] : initial) predicates.insert(sig);
  for (const auto& [sig, _] : adds) predicates.insert(sig);
  for (const auto& [sig, _] : replaces) predicates.insert(sig);
  predicates.insert(percepts.begin(), percepts.end());

  std::vector<BeliefBound> bounds;
  for (const Signature& sig : predicates) {
    BeliefBound bound;
    bound.signature = sig;
    bound.cellsEach = std::max<unsigned>(initialCells[sig], static_cast<unsigned>(sig.arity));
    auto capacity = declarations.capacities.find(sig);
    if (std::find(percepts.begin(), percepts.end(), sig) != percepts.end()) {
      bound.percept = true;
      bound.count = 1;
      bound.why = "percept: one value at a time";
      bounds.push_back(bound);
      continue;
    }
    std::set<Tuple> held = initial[sig];
    std::string why = std::to_string(held.size() + nonGroundInitial[sig]) + " initial";
    const AddSite* unbounded = nullptr;
    // Next to `+b`, a `-+b` may remove a belief `+b` just added and keep its
    // own: its values count like added ones.
    std::vector<AddSite> growing = adds[sig];
    if (!adds[sig].empty()) growing.insert(growing.end(), replaces[sig].begin(), replaces[sig].end());
    for (const AddSite& site : growing) {
      bound.cellsEach = std::max(bound.cellsEach, cellsOf(*site.formula->term, site.planIndex));
      if (!addTuples(*site.formula->term->as<Literal>(), site.planIndex, domains, held)) {
        unbounded = &site;
        break;
      }
    }
    auto count = static_cast<unsigned>(held.size()) + nonGroundInitial[sig];
    if (!adds[sig].empty()) why += " + added by '+" + sig.name + "'";
    for (const AddSite& site : replaces[sig]) {
      bound.cellsEach = std::max(bound.cellsEach, cellsOf(*site.formula->term, site.planIndex));
    }
    if (!replaces[sig].empty()) {
      // `-+b` removes one b and adds one: it never grows a non-empty set.
      count = std::max(count, 1u);
      why += ", replaced by '-+" + sig.name + "'";
    }
    if (unbounded) {
      if (capacity != declarations.capacities.end()) {
        count = capacity->second.value;
        why = "declared capacity";
      } else {
        complete = false;
        if (diags) diags->report(DiagId::UnboundedBeliefs, unbounded->formula->range,
                     {"'+" + sig.str() + "' adds beliefs whose arguments do not come from a finite domain"})
            .note({}, "declare a capacity: '{ capacity(" + sig.str() + ", N) }' in the agent or 'belief " + sig.name +
                          "(...)[capacity(N)].' in an interface file");
        continue;
      }
    } else if (capacity != declarations.capacities.end() && capacity->second.value < count) {
      count = capacity->second.value;
      why = "declared capacity";
    }
    // Stored after the arguments: the annotations the program writes.
    if (auto a = annotations.find(sig); a != annotations.end()) bound.cellsEach += a->second;
    bound.count = count;
    bound.why = why;
    bounds.push_back(bound);
  }
  return bounds;
}

}  // namespace aslc::analysis
