// `aslc run`'s second half: link a compiled agent with its environment, run
// it on the host or in the emulated RP2040, and report what it did.
#pragma once

#include <cstdint>
#include <string>

#include "analysis/Bounds.h"
#include "codegen/AgentModel.h"
#include "codegen/TargetMachine.h"
#include "support/Diagnostics.h"

namespace aslc::driver {

// `aslc run` exit statuses beyond those of every command (CommandLine.h).
enum RunExit : int { kFault = 3, kCycleLimit = 4, kToolFailure = 5, kGoalNotReached = 6 };

struct RunOptions {
  analysis::Target target = analysis::Target::Host;
  codegen::OptLevel opt = codegen::OptLevel::Os;
  std::string agentPath;
  std::string env = "none";  // none, stub, maze or a FILE.c
  std::string maze, summary, picture;  // --env maze
  std::uint64_t maxCycles = 1000000;
  std::string stats;
};

// Writes the agent's object (or assembly, IR) or its C header to `path`.
bool generateTo(const codegen::AgentModel& model, analysis::Target target, codegen::OptLevel opt,
                codegen::OutputKind kind, const std::string& path, std::string& error);
bool writeHeaderTo(const codegen::AgentModel& model, const std::string& source, const std::string& path,
                   std::string& error);

// Checks a maze file (targets/host/maze/maze.h), reporting its first error.
bool checkMazeFile(const std::string& path, SourceManager& sources, DiagnosticEngine& diags);

// Returns the exit status of `aslc run`.
int runAgent(const RunOptions& options, const codegen::AgentModel& model);

}  // namespace aslc::driver
