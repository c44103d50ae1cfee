// The front half every command shares: load the interface files and the
// agent, parse, check the profile, names, types and plans, and compute the
// bounds.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analysis/Bounds.h"
#include "driver/CommandLine.h"
#include "analysis/Program.h"
#include "frontend/Ast.h"
#include "frontend/Directives.h"
#include "frontend/Interface.h"
#include "support/DiagnosticVerifier.h"
#include "support/Diagnostics.h"

namespace aslc::driver {

// Where a command's diagnostics go: printed (text or JSON), or with
// --verify checked against the expectations written in the sources.
class DiagnosticSink {
 public:
  DiagnosticSink(SourceManager& sources, const DiagnosticFlags& flags, bool verify);
  DiagnosticEngine& engine() { return engine_; }
  // --verify: whether the diagnostics met the expectations in `files`
  // (the mismatches are printed).
  bool verified(const std::vector<FileId>& files);

 private:
  DiagnosticVerifier verifier_;
  std::unique_ptr<DiagnosticConsumer> printer_;
  DiagnosticEngine engine_;
};

struct Frontend {
  // In: the agent's name, which `.my_name` gives (empty: the base name of
  // the agent's file, as Jason names an agent after its source).
  std::string agentName;
  std::vector<FileId> files;  // every file read, for --verify
  Interface interface;
  std::unique_ptr<ast::Agent> agent;
  std::unique_ptr<analysis::Program> program;  // after the checks passed
  std::optional<analysis::Bounds> bounds;
};

// `parseOnly`: stop after parsing (includes and namespaces applied; no
// checks, no bounds).
void runFrontend(const std::string& agentPath, const std::vector<std::string>& interfacePaths,
                 const IncludeSearch& includes, bool parseOnly, analysis::Target target, SourceManager& sources,
                 DiagnosticEngine& diags, Frontend& out);

// The same in steps, for text already loaded: addInterface for each
// interface file, then runFrontend on the agent (`interfaceGiven`: whether
// any interface file was named, even one that could not be read).
void addInterface(FileId file, const SourceManager& sources, DiagnosticEngine& diags, Frontend& out);
void runFrontend(FileId agent, bool interfaceGiven, const IncludeSearch& includes, bool parseOnly,
                 analysis::Target target, SourceManager& sources, DiagnosticEngine& diags, Frontend& out);

// The interface file of a board: targets/NAME/NAME.asi (a usage error if
// there is no such board).
std::string boardInterface(const std::string& board);

}  // namespace aslc::driver
