// An environment that runs on the host while the agent runs in the
// emulated RP2040: the device side forwards each action and percept call
// as a semihosting request (targets/rp2040/semihosting.h); run.mjs passes
// it to the server, a host program linked with the environment's C code.
// Both sides are generated from the calls the agent makes, so they agree on
// the call numbers. Protocol: one line per call, "CALL ARG..." answered by
// "RESULT OUT...", unsigned decimal words; RESULT bit 0 is the call's
// result, bit 1 environment_complete(). Calls 0 and 1 are
// environment_start and environment_end (targets/harness/environment.h).
#pragma once

#include <optional>
#include <string>

#include "codegen/AgentModel.h"

namespace aslc::driver {

struct RemoteEnvironment {
  std::string device;  // C for the firmware: the aslc_action_* / aslc_percept_* stubs
  std::string server;  // C for the host: main() answering the calls
};

// Null, with `error` set, if a call passes a value the protocol cannot
// carry (only int and float arguments travel).
std::optional<RemoteEnvironment> remoteEnvironment(const codegen::AgentModel& model, std::string& error);

}  // namespace aslc::driver
