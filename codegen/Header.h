// The C header of one agent object (`aslc compile --emit=header`): the ABI
// of runtime/include/aslc/agent.h, the agent's entry points, and the exact
// prototypes of the actions and percepts the object calls.
#pragma once

#include <ostream>
#include <string>

#include "codegen/AgentModel.h"

namespace aslc::codegen {

void writeHeader(const AgentModel& model, const std::string& source, std::ostream& out);

// `bool SYMBOL(int32_t arg0, ...)` for an action (a pointer for each `out`
// parameter), or with pointer parameters only (`outParams`) for a percept;
// no semicolon.
std::string cPrototype(const std::string& symbol, const InterfaceDecl& decl, bool outParams);

}  // namespace aslc::codegen
