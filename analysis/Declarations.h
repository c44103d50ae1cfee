// Capacities and budgets the user declares, from interface files
// (`belief b(int)[capacity(8)].`, `budget ram_bytes(512).`) and from
// directives in the agent (`{ capacity(b/1, 8) }`, `{ budget(ram_bytes, 512) }`,
// `{ depth(len/2, 16) }`).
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
  std::map<Signature, Declared> depths;      // rule predicate -> nested calls of its recursion
};

// The budgets aslc knows.
inline constexpr std::string_view kBudgetNames[] = {"ram_bytes", "intentions", "events", "stack_depth", "beliefs"};

// Reports malformed declarations (invalid-declaration).
Declarations collectDeclarations(const Program& program, DiagnosticEngine& diags);

}  // namespace aslc::analysis
