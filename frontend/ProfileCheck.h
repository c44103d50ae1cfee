// The embedded profile: what aslc compiles. Everything Jason parses reaches
// this check; what the profile cannot compile is an error that names the
// construct and the reason, never a silent change.
#pragma once

#include "frontend/Ast.h"
#include "frontend/Interface.h"
#include "support/Diagnostics.h"

namespace aslc {

// `interface`: the declarations given (null: none), where the user internal
// actions the agent may call are declared.
void checkEmbeddedProfile(const ast::Agent& agent, const SourceManager& sources, DiagnosticEngine& diags,
                          const Interface* interface = nullptr);

}  // namespace aslc
