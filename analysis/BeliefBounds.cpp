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

bool isGround(const Term& t) {
  switch (t.kind) {
    case TermKind::Variable: return false;
    case TermKind::Literal: {
      const auto* l = t.as<Literal>();
      if (l->functorKind == FunctorKind::Variable) return false;
      return std::all_of(l->args.begin(), l->args.end(), [](const TermPtr& a) { return isGround(*a); });
    }
    case TermKind::List: {
      const auto* l = t.as<List>();
      bool elements = std::all_of(l->elements.begin(), l->elements.end(), [](const TermPtr& e) { return isGround(*e); });
      return elements && (!l->tail || isGround(*l->tail));
    }
    case TermKind::Binary: return isGround(*t.as<Binary>()->lhs) && isGround(*t.as<Binary>()->rhs);
    case TermKind::Unary: return isGround(*t.as<Unary>()->operand);
    default: return true;
  }
}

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

// The constants every poster of `goal` passes at argument `position`, or
// none if some poster passes something else.
std::optional<std::set<std::string>> postedConstants(const Program& program, const Signature& goal, std::size_t position,
                                                     const SourceManager& sources) {
  std::set<std::string> values;
  bool finite = true;
  auto consider = [&](const Term& posted) {
    const auto* l = posted.as<Literal>();
    if (!l || l->args.size() != goal.arity || !signatureOf(*l) || *signatureOf(*l) != goal) return;
    const Term& arg = *l->args[position];
    if (isGround(arg)) {
      values.insert(std::string(sources.text(arg.range)));
    } else {
      finite = false;
    }
  };
  const Agent& agent = program.agent();
  for (const InitialGoal& g : agent.initialGoals) consider(*g.literal);
  for (const Plan& p : agent.plans) {
    if (!p.body) continue;
    forEachFormula(*p.body, [&](const Formula& f) {
      if (f.kind == FormulaKind::Achieve || f.kind == FormulaKind::AchieveAsync) consider(*f.term);
    });
  }
  if (!finite) return std::nullopt;
  return values;
}

// How many distinct beliefs one `+b(...)` site can add, or none if its
// arguments do not come from a finite domain.
std::optional<unsigned> siteInstances(const Program& program, const AddSite& site, const SourceManager& sources) {
  const auto* literal = site.formula->term->as<Literal>();
  std::set<std::string> variables;
  std::function<void(const Term&)> collect = [&](const Term& t) {
    if (const auto* v = t.as<Variable>()) {
      variables.insert(v->name);
    } else if (const auto* l = t.as<Literal>()) {
      for (const TermPtr& a : l->args) collect(*a);
    } else if (const auto* list = t.as<List>()) {
      for (const TermPtr& e : list->elements) collect(*e);
      if (list->tail) collect(*list->tail);
    } else if (t.kind == TermKind::Binary || t.kind == TermKind::Unary) {
      variables.insert("");  // arithmetic: an unbounded domain
    }
  };
  for (const TermPtr& a : literal->args) collect(*a);
  unsigned instances = 1;
  const auto* trigger = site.plan->trigger.literal->as<Literal>();
  auto goal = signatureOf(*site.plan->trigger.literal);
  for (const std::string& name : variables) {
    // A variable is finite only if it is a trigger argument of an
    // achievement goal that every poster gives as a constant.
    std::optional<std::size_t> position;
    if (trigger && goal && site.plan->trigger.type == TriggerType::Achieve) {
      for (std::size_t i = 0; i < trigger->args.size(); ++i) {
        const auto* v = trigger->args[i]->as<Variable>();
        if (v && v->name == name) position = i;
      }
    }
    if (!position) return std::nullopt;
    auto constants = postedConstants(program, *goal, *position, sources);
    if (!constants) return std::nullopt;
    instances *= std::max<unsigned>(1, static_cast<unsigned>(constants->size()));
  }
  return instances;
}

}  // namespace

std::vector<BeliefBound> boundBeliefs(const Program& program, const Declarations& declarations,
                                      const std::vector<Signature>& percepts, const TermWidths& widths,
                                      const SourceManager& sources, DiagnosticEngine& diags, bool& complete) {
  const Agent& agent = program.agent();
  std::map<Signature, std::vector<AddSite>> adds;
  std::map<Signature, std::vector<AddSite>> replaces;
  for (std::size_t i = 0; i < agent.plans.size(); ++i) {
    if (agent.plans[i].body) collectSites(*agent.plans[i].body, agent.plans[i], i, adds, replaces);
  }
  std::map<Signature, unsigned> annotations = storedAnnotations(agent);
  std::map<Signature, std::set<std::string>> initial;  // distinct initial beliefs
  std::map<Signature, unsigned> initialCells;
  for (const Belief& b : agent.beliefs) {
    if (auto sig = signatureOf(*b.literal)) {
      initial[*sig].insert(std::string(sources.text(b.literal->range)));
      initialCells[*sig] = std::max(initialCells[*sig], widths.argumentCells(*b.literal, std::nullopt));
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
    unsigned count = static_cast<unsigned>(initial[sig].size());
    std::string why = std::to_string(count) + " initial";
    const AddSite* unbounded = nullptr;
    std::set<std::string> groundAdds;  // the same ground belief added twice is one belief
    // Next to `+b`, a `-+b` may remove a belief `+b` just added and keep its
    // own: its values count like added ones.
    std::vector<AddSite> growing = adds[sig];
    if (!adds[sig].empty()) growing.insert(growing.end(), replaces[sig].begin(), replaces[sig].end());
    for (const AddSite& site : growing) {
      bound.cellsEach = std::max(bound.cellsEach, widths.argumentCells(*site.formula->term, site.planIndex));
      if (isGround(*site.formula->term)) {
        std::string text(sources.text(site.formula->term->range));
        if (!initial[sig].contains(text) && groundAdds.insert(text).second) ++count;
        continue;
      }
      auto instances = siteInstances(program, site, sources);
      if (!instances) {
        unbounded = &site;
        break;
      }
      count += *instances;
    }
    if (!groundAdds.empty() || !adds[sig].empty()) why += " + added by '+" + sig.name + "'";
    for (const AddSite& site : replaces[sig]) {
      bound.cellsEach = std::max(bound.cellsEach, widths.argumentCells(*site.formula->term, site.planIndex));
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
        diags.report(DiagId::UnboundedBeliefs, unbounded->formula->range,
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
