#include "driver/RunAgent.h"

#include <sys/wait.h>
#include <fcntl.h>
#include <spawn.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include <llvm/IR/LLVMContext.h>
#include <llvm/Support/raw_ostream.h>

#include "codegen/Emitter.h"
#include "codegen/Header.h"
#include "driver/CommandLine.h"
#include "driver/Json.h"
#include "driver/RemoteEnvironment.h"
#include "driver/Targets.h"
#include "support/FileLoader.h"

extern "C" {
#include "maze.h"
}

extern char** environ;

namespace aslc::driver {

namespace fs = std::filesystem;

bool generateTo(const codegen::AgentModel& model, analysis::Target target, codegen::OptLevel opt,
                codegen::OutputKind kind, const std::string& path, std::string& error) {
  llvm::LLVMContext context;
  auto module = codegen::emitAgent(model, context);
  std::error_code ec;
  llvm::raw_fd_ostream out(path, ec);
  if (ec) {
    error = "cannot write '" + path + "': " + ec.message();
    return false;
  }
  return codegen::generate(std::move(module), target, opt, kind, codegen::entryPoints(model), out, error);
}

bool writeHeaderTo(const codegen::AgentModel& model, const std::string& source, const std::string& path,
                   std::string& error) {
  std::ofstream out(path);
  if (!out) {
    error = "cannot write '" + path + "'";
    return false;
  }
  codegen::writeHeader(model, source, out);
  return static_cast<bool>(out);
}

bool checkMazeFile(const std::string& path, SourceManager& sources, DiagnosticEngine& diags) {
  std::optional<FileId> file = loadFile(path, sources, diags);
  if (!file) return false;
  std::string_view text = sources.contents(*file);
  maze parsed;
  maze_error error;
  if (!maze_parse(text.data(), text.size(), &parsed, &error)) {
    auto offset = static_cast<std::uint32_t>(std::min(error.offset, text.size()));
    std::uint32_t end = offset < text.size() && text[offset] != '\n' ? offset + 1 : offset;
    diags.report(DiagId::MazeSyntax, SourceRange{*file, offset, end}, {error.message});
    return false;
  }
  maze_free(&parsed);
  return true;
}

namespace {

// ------------------------------------------------------------ processes

// Runs `argv` with our stdin, stdout and stderr, and file descriptor 3
// opened on `fd3Path`. Returns the exit status, or -1 if it could not start
// or died of a signal.
int runProcess(const std::vector<std::string>& argv, const std::string& outputPath, const std::string& fd3Path,
               std::string* signalText = nullptr) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!outputPath.empty()) {
    posix_spawn_file_actions_addopen(&actions, 1, outputPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
  }
  if (!fd3Path.empty()) posix_spawn_file_actions_addopen(&actions, 3, fd3Path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> raw;
  for (const std::string& a : argv) raw.push_back(const_cast<char*>(a.c_str()));
  raw.push_back(nullptr);
  pid_t pid;
  int started = posix_spawnp(&pid, raw[0], &actions, nullptr, raw.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (started != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  if (WIFSIGNALED(status)) {
    if (signalText) *signalText = "killed by signal " + std::to_string(WTERMSIG(status));
    return -1;
  }
  return WEXITSTATUS(status);
}

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A temporary folder, removed when the run ends.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "aslc-run-XXXXXX").string();
    if (mkdtemp(pattern.data())) path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    if (!path_.empty()) fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// ------------------------------------------------------------ environments

// The stub environment: every action the agent calls succeeds, no percept holds.
std::string stubEnvironment(const codegen::AgentModel& model) {
  auto define = [](std::string prototype, const InterfaceDecl& d, const char* result) {
    std::string body;
    for (std::size_t k = 0; k < d.params.size(); ++k) body += "(void)arg" + std::to_string(k) + "; ";
    return prototype + " { " + body + "return " + result + "; }\n";
  };
  std::string text = "#include \"agent.h\"\n";
  for (const InterfaceDecl* a : codegen::actionsCalled(model)) {
    text += define(codegen::cPrototype(codegen::actionSymbol(a->name), *a, false), *a, "true");
  }
  for (const InterfaceDecl* p : codegen::perceptsPolled(model)) {
    text += define(codegen::cPrototype(codegen::perceptSymbol(p->name), *p, true), *p, "false");
  }
  return text;
}

bool usesEnvironment(const codegen::AgentModel& model) {
  return !codegen::actionsCalled(model).empty() || !codegen::perceptsPolled(model).empty();
}

bool writeFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  return static_cast<bool>(out);
}

// The C sources and include folder of a built-in environment (targets/host/NAME).
struct BuiltinEnvironment {
  std::vector<std::string> sources;
  std::string include;
};

BuiltinEnvironment mazeEnvironment() {
  fs::path dir = fs::path(targetsDirectory()) / "host" / "maze";
  BuiltinEnvironment env{{}, "-I" + dir.string()};
  for (const char* file : {"maze.c", "robot.c", "report.c", "board.c"}) env.sources.push_back((dir / file).string());
  return env;
}

// ------------------------------------------------------------ building

std::string hostCompiler() {
  const char* cc = std::getenv("CC");
  return cc && *cc ? cc : "cc";
}

bool compile(std::vector<std::string> command, const fs::path& dir) {
  std::string log = (dir / "build.log").string();
  if (runProcess(command, log, "") != 0) {
    std::cerr << "aslc: error: building the agent program failed (" << command[0] << "):\n" << readText(log);
    return false;
  }
  return true;
}

// Builds the program in `dir` and returns the command that runs it.
std::optional<std::vector<std::string>> buildProgram(const RunOptions& r, const codegen::AgentModel& model,
                                                     const fs::path& dir, std::uint64_t emulatorCycles) {
  fs::path targets = targetsDirectory();
  std::string harness = (targets / "harness").string();
  std::string error;
  std::string object = (dir / "agent.o").string();
  if (!generateTo(model, r.target, r.opt, codegen::OutputKind::Object, object, error) ||
      !writeHeaderTo(model, r.agentPath, (dir / "agent.h").string(), error)) {
    std::cerr << "aslc: error: " << error << '\n';
    return std::nullopt;
  }
  bool rp2040 = r.target == analysis::Target::Rp2040;
  bool maze = r.env == "maze";
  const BuiltinEnvironment simulation = mazeEnvironment();
  std::vector<std::string> environment;  // what the agent program links
  std::optional<RemoteEnvironment> remote;
  if (maze && rp2040) {
    // The simulation runs on the host, beside the emulator.
    remote = remoteEnvironment(model, error);
    if (!remote) {
      std::cerr << "aslc: error: " << error << '\n';
      return std::nullopt;
    }
    environment = {(dir / "remote-environment.c").string()};
  } else if (maze) {
    environment = simulation.sources;
  } else if (r.env == "none" || r.env == "stub") {
    environment = {(dir / "environment.c").string()};
  } else {
    environment = {fs::absolute(r.env).string()};
  }
  bool written = true;
  if (remote) {
    written = writeFile(dir / "remote-environment.c", remote->device) && writeFile(dir / "environment-server.c", remote->server);
  } else if (r.env == "none" || r.env == "stub") {
    written = writeFile(dir / "environment.c", r.env == "stub" ? stubEnvironment(model) : "/* no environment */\n");
  }
  if (!written) {
    std::cerr << "aslc: error: cannot write to the temporary folder " << dir << '\n';
    return std::nullopt;
  }
  std::vector<std::string> flags = {"-std=c11", "-w", "-DASLC_AGENT=" + model.name,
                                    "-DASLC_MAX_CYCLES=" + std::to_string(r.maxCycles) + "u", "-I" + dir.string(),
                                    "-I" + harness};
  if (maze) flags.push_back(simulation.include);
  std::vector<std::string> command;
  std::string program = (dir / "agent.elf").string();
  if (!rp2040) {
    command = {hostCompiler(), "-O2"};
    command.insert(command.end(), flags.begin(), flags.end());
    command.insert(command.end(), {(targets / "harness" / "run_agent.c").string(), (targets / "host" / "platform.c").string()});
    command.insert(command.end(), environment.begin(), environment.end());
    command.insert(command.end(), {object, "-o", program});
    if (!compile(command, dir)) return std::nullopt;
    return std::vector<std::string>{program};
  }
  fs::path rp = targets / "rp2040";
  command = {"arm-none-eabi-gcc", "-mcpu=cortex-m0plus", "-mthumb", "-Os", "-ffreestanding",
             "-fno-tree-loop-distribute-patterns", "-nostdlib", "-I" + rp.string()};
  command.insert(command.end(), flags.begin(), flags.end());
  command.insert(command.end(), {"-T", (rp / "rp2040.ld").string(), (rp / "crt0.c").string(),
                                 (rp / "semihosting.c").string(), (rp / "platform.c").string(),
                                 (targets / "harness" / "run_agent.c").string()});
  command.insert(command.end(), environment.begin(), environment.end());
  command.insert(command.end(), {object, "-lgcc", "-o", program});
  if (!compile(command, dir)) return std::nullopt;
  std::vector<std::string> run = {"node", (rp / "run.mjs").string(), program, "--max-cycles",
                                  std::to_string(emulatorCycles), "--phases", (dir / "phases.json").string()};
  if (remote) {
    std::string server = (dir / "environment-server").string();
    command = {hostCompiler(), "-O2"};
    command.insert(command.end(), flags.begin(), flags.end());
    command.push_back((dir / "environment-server.c").string());
    command.insert(command.end(), simulation.sources.begin(), simulation.sources.end());
    command.insert(command.end(), {"-o", server});
    if (!compile(command, dir)) return std::nullopt;
    run.insert(run.end(), {"--environment", server});
  }
  return run;
}

// ------------------------------------------------------------ reports

// The JSON after "aslc-stats " in the harness' statistics.
std::optional<Json> readStats(const fs::path& path) {
  std::istringstream lines(readText(path));
  std::string line;
  std::optional<Json> stats;
  while (std::getline(lines, line)) {
    if (line.rfind("aslc-stats ", 0) == 0) stats = parseJson(std::string_view(line).substr(11));
  }
  return stats;
}

unsigned long long count(const Json& json, std::string_view key) {
  return static_cast<unsigned long long>(json.number(key).value_or(0));
}

// What marking a phase costs: the least time the harness measured for an
// empty phase (ns on the host, emulator cycles on rp2040).
double markerCost(const Json& stats, bool cycles) {
  const Json* phases = stats.find(cycles ? "phases_cycles" : "phases_ns");
  if (phases && cycles) phases = phases->find("phases");
  const Json* empty = phases ? phases->find(cycles ? "4" : "hooks_only") : nullptr;
  return empty ? empty->number(cycles ? "min_cycles" : "min").value_or(0) : 0;
}

// Per phase, count, average and maximum, less what marking a phase costs.
Json phaseFigures(const Json& stats, bool cycles) {
  static const char* const kNames[] = {"belief_update", "plan_selection", "intention_execution"};
  Json phases{Json::Object{}};
  double hooks = markerCost(stats, cycles);
  auto figure = [](double count, double avg, double max) {
    Json f{Json::Object{}};
    f.set("count", Json{count});
    f.set("avg", Json{std::max(0.0, avg)});
    f.set("max", Json{std::max(0.0, max)});
    return f;
  };
  if (!cycles) {
    const Json* ns = stats.find("phases_ns");
    if (!ns) return phases;
    for (const char* name : kNames) {
      if (const Json* p = ns->find(name)) {
        phases.set(name, figure(p->number("count").value_or(0), p->number("avg").value_or(0) - hooks,
                                p->number("max").value_or(0) - hooks));
      }
    }
  } else {
    const Json* emulator = stats.find("phases_cycles");
    const Json* byId = emulator ? emulator->find("phases") : nullptr;
    if (!byId) return phases;
    for (int id = 1; id <= 3; ++id) {
      const Json* p = byId->find(std::to_string(id));
      if (!p) continue;
      double entered = p->number("entered").value_or(0);
      double avg = entered > 0 ? p->number("total_cycles").value_or(0) / entered : 0;
      phases.set(kNames[id - 1], figure(entered, avg - hooks, p->number("max_cycles").value_or(0) - hooks));
    }
  }
  return phases;
}

// The maze run's summary: the simulation's result with the agent's
// reasoning cycles and phase figures.
std::optional<Json> mazeSummary(const RunOptions& r, const Json& stats, const fs::path& resultPath) {
  std::optional<Json> result = parseJson(readText(resultPath));
  if (!result || !std::holds_alternative<Json::Object>(result->value)) return std::nullopt;
  bool cycles = r.target == analysis::Target::Rp2040;
  Json summary{Json::Object{}};
  summary.set("maze", Json{r.maze});
  summary.set("target", Json{std::string(cycles ? "rp2040" : "host")});
  for (const char* key : {"reached_goal", "path"}) {
    if (const Json* v = result->find(key)) summary.set(key, *v);
  }
  summary.set("reasoning_cycles", Json{static_cast<double>(count(stats, "reasoning_cycles"))});
  for (const char* key : {"actions", "refused_actions", "sim_time_s", "distance_m"}) {
    if (const Json* v = result->find(key)) summary.set(key, *v);
  }
  summary.set("phase_unit", Json{std::string(cycles ? "emulator cycles" : "ns")});
  summary.set("phases", phaseFigures(stats, cycles));
  summary.set("phase_marker_cost", Json{markerCost(stats, cycles)});
  return summary;
}

bool reachedGoal(const Json& summary) {
  const Json* v = summary.find("reached_goal");
  return v && std::holds_alternative<bool>(v->value) && std::get<bool>(v->value);
}

bool writeJsonFile(const std::string& path, const Json& json) {
  std::ofstream out(path);
  writeJson(out, json);
  out << '\n';
  if (out) return true;
  std::cerr << "aslc: error: cannot write '" << path << "'\n";
  return false;
}

}  // namespace

int runAgent(const RunOptions& r, const codegen::AgentModel& model) {
  if (r.env == "none" && usesEnvironment(model)) {
    std::cerr << "aslc: error: the agent uses actions or percepts; run it in an environment (--env stub)\n";
    return kErrors;
  }
  TempDir dir;
  if (dir.path().empty()) {
    std::cerr << "aslc: error: cannot create a temporary folder\n";
    return kToolFailure;
  }
  bool maze = r.env == "maze";
  fs::path resultPath = dir.path() / "maze-result.json";
  if (maze) {
    setenv("ASLC_MAZE", fs::absolute(r.maze).c_str(), 1);
    setenv("ASLC_MAZE_RESULT", resultPath.c_str(), 1);
    if (!r.picture.empty()) setenv("ASLC_MAZE_PICTURE", fs::absolute(r.picture).c_str(), 1);
    else unsetenv("ASLC_MAZE_PICTURE");
  }
  // rp2040js: a generous cycle limit, far above what the reasoning-cycle
  // limit allows a correct agent.
  std::uint64_t emulatorCycles = std::min<std::uint64_t>(r.maxCycles * 200000ull, 1ull << 50);
  auto command = buildProgram(r, model, dir.path(), emulatorCycles);
  if (!command) return kToolFailure;
  fs::path statsPath = dir.path() / "stats.txt";
  std::string signal;
  int status = runProcess(*command, "", statsPath.string(), &signal);
  std::optional<Json> stats = readStats(statsPath);
  if (status < 0 || !stats) {
    std::cerr << "aslc: error: the agent program did not finish"
              << (signal.empty() ? "" : " (" + signal + ")") << " (exit status " << status << ")\n";
    return kToolFailure;
  }
  if (r.target == analysis::Target::Rp2040) {
    if (auto phases = parseJson(readText(dir.path() / "phases.json"))) stats->set("phases_cycles", *phases);
  }
  if (!r.stats.empty() && !writeJsonFile(r.stats, *stats)) return kToolFailure;
  auto state = count(*stats, "status");
  bool complete = count(*stats, "environment_complete") != 0;
  const char* how = complete ? "done (the environment ended the run)"
                    : state == 1 ? "idle"
                    : state == 2 ? "halted"
                    : state == 3 ? "fault"
                                 : "still running";
  std::cerr << "aslc run: " << model.name << " " << how << " after " << count(*stats, "reasoning_cycles")
            << " reasoning cycles (stack " << count(*stats, "intention_stack_depth") << ", intentions "
            << count(*stats, "intentions") << ", events " << count(*stats, "events") << ", beliefs "
            << count(*stats, "beliefs") << ")\n";
  if (status == 3) return kFault;
  if (status == 4) {
    std::cerr << "aslc run: stopped at --max-cycles " << r.maxCycles << '\n';
    return kCycleLimit;
  }
  if (status != 0) return kToolFailure;
  if (!maze) return kSuccess;
  std::optional<Json> summary = mazeSummary(r, *stats, resultPath);
  if (!summary) {
    std::cerr << "aslc: error: the maze simulation left no result\n";
    return kToolFailure;
  }
  if (!r.summary.empty() && !writeJsonFile(r.summary, *summary)) return kToolFailure;
  if (!r.summary.empty()) std::cerr << "aslc run: summary in " << r.summary << '\n';
  if (!r.picture.empty()) std::cerr << "aslc run: picture in " << r.picture << '\n';
  return reachedGoal(*summary) ? static_cast<int>(kSuccess) : static_cast<int>(kGoalNotReached);
}

}  // namespace aslc::driver
