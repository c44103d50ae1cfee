// Rules as the runtime's solver runs them (runtime/src/solver.c): which
// predicates are rules, and the solver storage a query over them can need.
// The analysis reports that storage and code generation allocates it.
#pragma once

#include <map>
#include <vector>

#include "analysis/Program.h"
#include "analysis/RuleDepths.h"

namespace aslc::analysis {

// The clauses of each rule predicate, indices into Agent::rules in source order.
std::map<Signature, std::vector<std::size_t>> rulesOf(const ast::Agent& agent);

// Jason keeps a predicate's rules in its belief base beside its beliefs,
// and a query visits them in belief-base order: beliefs added at run time
// in front, initial beliefs and rules in source order. The solver visits
// the stored beliefs in groups among the clauses (runtime/src/rt.h,
// aslc_rule): group 0 (added at run time, and the initial beliefs before
// the first rule) first, then each run of initial beliefs after a rule.
struct Candidate {
  bool stored = false;    // a group of stored beliefs, else a clause
  std::size_t index = 0;  // the group, or the clause (an index into Agent::rules)
};
struct BeliefOrder {
  std::map<Signature, std::vector<Candidate>> candidates;  // per rule predicate, group 0 first
  std::map<Signature, unsigned> groups;                    // groups after the first, where there are any
  std::vector<unsigned> groupOf;                           // per Agent::beliefs
};
BeliefOrder beliefOrder(const ast::Agent& agent);

// The solver's stacks, in entries (storage:: in Bounds.h gives the bytes).
struct SolverSize {
  unsigned cells = 0;    // the variables of active clauses; also the trail's entries
  unsigned nodes = 0;    // goals still to prove
  unsigned choices = 0;  // choice points
  bool empty() const { return cells == 0 && nodes == 0 && choices == 0; }
};

// Enough for every query of the plans (contexts, test goals, conditions),
// with each recursive cycle of rules nesting as deep as `depths` says.
// `clauseCells`: per Agent::rules, the cells its variables take (TermWidths).
SolverSize solverSize(const Program& program, const std::vector<unsigned>& clauseCells, const RuleDepths& depths);

}  // namespace aslc::analysis
