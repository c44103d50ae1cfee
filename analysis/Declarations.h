// Capacities and budgets the user declares, from interface files
// (`belief b(int)[capacity(8)].`, `budget ram_bytes(512).`) and from
// directives in the agent (`{ capacity(b/1, 8) }`, `{ budget(ram_bytes, 512) }`,
// `{ budget(cycles(plan_selection), 2000) }`, `{ depth(len/2, 16) }`).
#pragma once

#include <map>
#include <string>

#include "analysis/Program.h"
#include "support/Diagnostics.h"

namespace aslc::analysis {

struct Declared {
  std::uint32_t value;
  SourceRange range;
};

struct Declarations {
  std::map<Signature, Declared> capacities;  // belief predicate -> most instances
  std::map<std::string, Declared> budgets;   // "ram_bytes", "intentions", ...
  std::map<std::string, Declared> cycleBudgets;  // phase ("plan_selection", ...) -> most cycles on rp2040
  std::map<Signature, Declared> depths;      // rule predicate -> nested calls of its recursion
};

// The budgets aslc knows.
inline constexpr std::string_view kBudgetNames[] = {"ram_bytes", "intentions", "events", "stack_depth", "beliefs"};
// The phases a cycle budget may name: the keys of the latency bound
// (timing/Latency.h, phaseKey).
inline constexpr std::string_view kCyclePhases[] = {"belief_update", "plan_selection", "intention_step", "reasoning_cycle"};

// Reports malformed declarations (invalid-declaration).
Declarations collectDeclarations(const Program& program, DiagnosticEngine& diags);

}  // namespace aslc::analysis
