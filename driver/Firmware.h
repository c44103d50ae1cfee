// Building a board's firmware around a compiled agent: for `aslc firmware`,
// which writes the image to flash, and `aslc run --env robot`, which runs
// it in the emulator with a virtual robot.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "codegen/AgentModel.h"
#include "codegen/TargetMachine.h"
#include "driver/FirmwareImage.h"
#include "support/Diagnostics.h"

namespace aslc::driver {

// A usage error unless board `name` has a firmware (targets/NAME/).
void requireFirmwareBoard(const std::string& name);

// Generates the agent's Thumb object at `opt` and its header into `dir`
// (agent/agent.o, agent.h) for the firmware; false if that failed (reported).
bool writeFirmwareAgent(const codegen::AgentModel& model, const std::string& agentPath, codegen::OptLevel opt,
                        const std::filesystem::path& dir, DiagnosticEngine& diags);

struct LinkedFirmware {
  std::string elf;  // the executable, with boot2's checksum written
  std::string map;  // the linker's map
  std::vector<LoadSegment> flashSegments;  // those that store bytes in flash
  std::uint64_t flashBytes = 0, ramBytes = 0;
};

// Compiles board `name`'s firmware and the C files `libraries` (the user's
// actions and internal actions) in `dir` and links them with the agent
// object writeFirmwareAgent left there (symbol prefix `agentName`). False
// if a tool failed or the image is unusable (reported on stderr).
bool linkFirmware(const std::string& name, const std::string& agentName, bool phasePins, const std::filesystem::path& dir,
                  LinkedFirmware& out, const std::vector<std::string>& libraries = {});

}  // namespace aslc::driver
