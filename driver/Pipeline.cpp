#include "driver/Pipeline.h"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "analysis/Checks.h"
#include "driver/CommandLine.h"
#include "driver/Targets.h"
#include "frontend/JasonRewrites.h"
#include "frontend/Parser.h"
#include "frontend/ProfileCheck.h"
#include "support/FileLoader.h"

namespace aslc::driver {

DiagnosticSink::DiagnosticSink(SourceManager& sources, const DiagnosticFlags& flags, bool verify)
    : verifier_(sources),
      printer_(verify ? nullptr : makeConsumer(flags, sources)),
      engine_(verify ? static_cast<DiagnosticConsumer&>(verifier_) : *printer_, flags.options) {}

bool DiagnosticSink::verified(const std::vector<FileId>& files) { return verifier_.verify(files, std::cerr); }

void addInterface(FileId file, const SourceManager& sources, DiagnosticEngine& diags, Frontend& out) {
  out.files.push_back(file);
  parseInterface(file, sources, diags, out.interface);
}

void runFrontend(const std::string& agentPath, const std::vector<std::string>& interfacePaths,
                 const IncludeSearch& includes, bool parseOnly, analysis::Target target, SourceManager& sources,
                 DiagnosticEngine& diags, Frontend& out) {
  for (const std::string& path : interfacePaths) {
    if (auto file = loadFile(path, sources, diags)) addInterface(*file, sources, diags, out);
  }
  auto file = loadFile(agentPath, sources, diags);
  if (!file) return;
  runFrontend(*file, !interfacePaths.empty(), includes, parseOnly, target, sources, diags, out);
}

void runFrontend(FileId agent, bool interfaceGiven, const IncludeSearch& includes, bool parseOnly,
                 analysis::Target target, SourceManager& sources, DiagnosticEngine& diags, Frontend& out) {
  out.files.push_back(agent);
  out.agent = parseAgent(agent, sources, diags);
  if (!diags.stopped()) applyDirectives(*out.agent, includes, sources, diags, out.files);
  if (parseOnly || diags.stopped()) return;
  if (out.agentName.empty()) out.agentName = std::filesystem::path(sources.name(agent)).stem().string();
  rewriteSimpleActions(*out.agent, out.agentName);
  checkEmbeddedProfile(*out.agent, sources, diags, interfaceGiven ? &out.interface : nullptr);
  // The analyses need a well-formed program inside the profile.
  if (diags.hasErrors()) return;
  applyJasonRewrites(*out.agent);
  auto program = std::make_unique<analysis::Program>(*out.agent, interfaceGiven ? &out.interface : nullptr);
  analysis::checkNamesAndTypes(*program, sources, diags);
  if (!diags.stopped()) analysis::checkPlans(*program, sources, diags);
  if (diags.hasErrors()) return;
  out.bounds = analysis::computeBounds(*program, target, sources, diags);
  out.program = std::move(program);
}

std::string boardInterface(const std::string& board) {
  std::vector<std::string> boards;
  std::filesystem::path root = targetsDirectory();
  // Every call with an error_code: an unreadable folder is no board, not an
  // exception.
  std::error_code ec;
  for (std::filesystem::directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code missing;
    if (std::filesystem::exists(it->path() / (it->path().filename().string() + ".asi"), missing)) {
      boards.push_back(it->path().filename().string());
    }
  }
  if (std::find(boards.begin(), boards.end(), board) == boards.end()) {
    std::vector<std::string_view> names(boards.begin(), boards.end());
    std::sort(names.begin(), names.end());
    std::string known;
    for (std::string_view n : names) known += (known.empty() ? "" : ", ") + std::string(n);
    throw UsageError{"unknown board '" + board + "'" + didYouMean(board, names) + " (boards: " + known + ")"};
  }
  return (root / board / (board + ".asi")).string();
}

}  // namespace aslc::driver
