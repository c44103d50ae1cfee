#include "analysis/Annotations.h"

#include "analysis/TermWidths.h"
#include "frontend/AstWalk.h"

namespace aslc::analysis {

using namespace ast;

namespace {

// A source(..) annotation is two cells, its list cell one more.
constexpr unsigned kSourceSelfCells = 3;

void addWrite(const Term& term, std::map<Signature, unsigned>& stored) {
  const auto* l = term.as<Literal>();
  if (!l || l->annotations.empty()) return;
  auto sig = signatureOf(*l);
  if (!sig) return;
  auto [it, fresh] = stored.try_emplace(*sig, 1 + kSourceSelfCells);  // [] and source(self)
  (void)fresh;
  for (const TermPtr& a : l->annotations) it->second += cellsOf(*a) + 1;
}

}  // namespace

std::map<Signature, unsigned> storedAnnotations(const Agent& agent) {
  std::map<Signature, unsigned> stored;
  for (const Belief& b : agent.beliefs) addWrite(*b.literal, stored);
  for (const Plan& plan : agent.plans) {
    if (!plan.body) continue;
    forEachFormula(*plan.body, [&](const Formula& f) {
      bool adds = f.kind == FormulaKind::AddBelief || f.kind == FormulaKind::AddBeliefFront ||
                  f.kind == FormulaKind::AddBeliefEnd || f.kind == FormulaKind::AddBeliefNewFocus ||
                  f.kind == FormulaKind::ReplaceBelief;
      if (adds && f.term) addWrite(*f.term, stored);
    });
  }
  return stored;
}

bool namesSource(const Literal& literal) {
  for (const TermPtr& a : literal.annotations) {
    const auto* l = a->as<Literal>();
    if (l && l->functor == "source" && l->args.size() == 1) return true;
  }
  return false;
}

}  // namespace aslc::analysis
