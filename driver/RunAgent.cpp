#include "driver/RunAgent.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "codegen/Emitter.h"
#include "codegen/Header.h"
#include "driver/CommandLine.h"
#include "driver/Json.h"
#include "driver/Latency.h"
#include "driver/Process.h"
#include "driver/RemoteEnvironment.h"
#include "driver/Targets.h"
#include "timing/Latency.h"
#include "timing/ThumbCode.h"

namespace aslc::driver {

namespace fs = std::filesystem;

namespace {

// ------------------------------------------------------------ environments

// The stub environment: every action the agent calls succeeds, writing 0
// to its `out` parameters (int and float, the ones compiled); no percept holds.
std::string stubEnvironment(const codegen::AgentModel& model) {
  auto define = [](std::string prototype, const InterfaceDecl& d, const char* result) {
    std::string body;
    for (std::size_t k = 0; k < d.params.size(); ++k) {
      std::string arg = "arg" + std::to_string(k);
      body += d.isOutput(k) ? "*" + arg + " = 0; " : "(void)" + arg + "; ";
    }
    return prototype + " { " + body + "return " + result + "; }\n";
  };
  std::string text = "#include \"agent.h\"\n";
  for (const InterfaceDecl* a : codegen::actionsCalled(model)) {
    text += define(codegen::cPrototype(codegen::actionSymbol(*a), *a, false), *a, "true");
  }
  for (const InterfaceDecl* p : codegen::perceptsPolled(model)) {
    text += define(codegen::cPrototype(codegen::perceptSymbol(p->name), *p, true), *p, "false");
  }
  return text;
}

bool usesEnvironment(const codegen::AgentModel& model) {
  return !codegen::actionsCalled(model).empty() || !codegen::perceptsPolled(model).empty();
}

// A file of the program in the temporary folder.
bool writeFile(const fs::path& path, std::string_view text, DiagnosticEngine& diags) {
  OutputError error;
  if (OutputFile::writeWhole(path.string(), text, error)) return true;
  diags.report(DiagId::CannotWrite, {}, {error.target, error.reason});
  return false;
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

// `path` made absolute, for programs that run elsewhere; as it is if the
// working folder cannot be found.
std::string absolute(const std::string& path) {
  std::error_code ec;
  fs::path full = fs::absolute(path, ec);
  return ec ? path : full.string();
}

std::string hostCompiler() {
  const char* cc = std::getenv("CC");
  return cc && *cc ? cc : "cc";
}

// Builds the program in `dir` and returns the command that runs it.
std::optional<std::vector<std::string>> buildProgram(const RunOptions& r, const codegen::AgentModel& model,
                                                     const fs::path& dir, std::uint64_t emulatorCycles,
                                                     DiagnosticEngine& diags) {
  fs::path targets = targetsDirectory();
  std::string harness = (targets / "harness").string();
  std::string error;
  std::string object = (dir / "agent.o").string();
  std::string bytes;
  if (!generateCode(model, r.target, r.opt, codegen::OutputKind::Object, bytes, error)) {
    diags.report(DiagId::CodegenFailed, {}, {error});
    return std::nullopt;
  }
  if (!writeFile(object, bytes, diags) || !writeFile(dir / "agent.h", headerText(model, r.agentPath), diags)) {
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
      diags.report(DiagId::CodegenFailed, {}, {error});
      return std::nullopt;
    }
    environment = {(dir / "remote-environment.c").string()};
  } else if (maze) {
    environment = simulation.sources;
  } else if (r.env == "none" || r.env == "stub") {
    environment = {(dir / "environment.c").string()};
  } else {
    environment = {absolute(r.env)};
  }
  bool written = true;
  if (remote) {
    written = writeFile(dir / "remote-environment.c", remote->device, diags) &&
              writeFile(dir / "environment-server.c", remote->server, diags);
  } else if (r.env == "none" || r.env == "stub") {
    written = writeFile(dir / "environment.c", r.env == "stub" ? stubEnvironment(model) : "/* no environment */\n", diags);
  }
  if (!written) return std::nullopt;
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
    if (!buildStep(command, dir / "build.log", "the agent program")) return std::nullopt;
    return std::vector<std::string>{program};
  }
  fs::path rp = targets / "rp2040";
  command = {"arm-none-eabi-gcc", "-mcpu=cortex-m0plus", "-mthumb", "-Os", "-ffreestanding",
             "-fno-tree-loop-distribute-patterns", "-nostdlib", "-I" + rp.string()};
  command.insert(command.end(), flags.begin(), flags.end());
  command.insert(command.end(), {"-T", (rp / "rp2040.ld").string(), (rp / "crt0.c").string(),
                                 (rp / "semihosting.c").string(), (rp / "platform.c").string(), (rp / "memory_functions.c").string(),
                                 (targets / "harness" / "run_agent.c").string()});
  command.insert(command.end(), environment.begin(), environment.end());
  command.insert(command.end(), {object, "-lgcc", "-o", program});
  if (!buildStep(command, dir / "build.log", "the agent program")) return std::nullopt;
  std::vector<std::string> run = {"node", (rp / "run.mjs").string(), program, "--max-cycles",
                                  std::to_string(emulatorCycles), "--phases", (dir / "phases.json").string()};
  // The phases' own cycles leave out the functions outside the agent
  // object (actions, percepts, hooks, helpers), as the latency bound does,
  // but for those whose cost the interface declares.
  timing::ThumbCode code;
  std::string undecoded;  // without the names, the run reports no own cycles
  if (timing::decodeThumbObject(bytes, code, undecoded)) {
    std::string names;
    std::map<std::string, std::uint64_t> declared = declaredCosts(model);
    for (const std::string& name : code.externalCallees()) {
      if (!declared.count(name)) names += (names.empty() ? "" : ",") + name;
    }
    if (!names.empty()) run.insert(run.end(), {"--own-cycles", names, "--step", codegen::entryPoints(model).at(1)});
  }
  if (remote) {
    std::string server = (dir / "environment-server").string();
    command = {hostCompiler(), "-O2"};
    command.insert(command.end(), flags.begin(), flags.end());
    command.push_back((dir / "environment-server.c").string());
    command.insert(command.end(), simulation.sources.begin(), simulation.sources.end());
    command.insert(command.end(), {"-o", server});
    if (!buildStep(command, dir / "build.log", "the agent program")) return std::nullopt;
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

// Per phase, the most emulator cycles one entry spent in the agent
// object's own code (run.mjs --own-cycles), under the latency bound's keys.
Json observedCycles(const Json& ownByPhase) {
  Json cycles{Json::Object{}};
  for (int id = 1; id <= 3; ++id) {
    if (auto n = ownByPhase.number(std::to_string(id))) cycles.set(timing::phaseKey(id), Json{*n});
  }
  return cycles;
}

// The maze simulation's result (maze-result.json), if it left one.
std::optional<Json> mazeResult(const fs::path& path) {
  std::optional<Json> result = parseJson(readText(path));
  if (!result || !std::holds_alternative<Json::Object>(result->value)) return std::nullopt;
  return result;
}

bool flag(const Json& json, std::string_view key) {
  const Json* v = json.find(key);
  return v && std::holds_alternative<bool>(v->value) && std::get<bool>(v->value);
}

// The maze run's summary: the simulation's result with the agent's
// reasoning cycles and phase figures.
Json mazeSummary(const RunOptions& r, const Json& stats, const Json& result, const char* limit) {
  bool cycles = r.target == analysis::Target::Rp2040;
  Json summary{Json::Object{}};
  summary.set("maze", Json{r.maze});
  summary.set("target", Json{std::string(cycles ? "rp2040" : "host")});
  for (const char* key : {"reached_goal", "path"}) {
    if (const Json* v = result.find(key)) summary.set(key, *v);
  }
  if (limit) summary.set("limit_reached", Json{std::string(limit)});
  summary.set("reasoning_cycles", Json{static_cast<double>(count(stats, "reasoning_cycles"))});
  for (const char* key : {"actions", "refused_actions", "sim_time_s", "distance_m"}) {
    if (const Json* v = result.find(key)) summary.set(key, *v);
  }
  summary.set("phase_unit", Json{std::string(cycles ? "emulator cycles" : "ns")});
  summary.set("phases", phaseFigures(stats, cycles));
  summary.set("phase_marker_cost", Json{markerCost(stats, cycles)});
  return summary;
}

std::string jsonText(const Json& json) {
  std::ostringstream out;
  writeJson(out, json);
  out << '\n';
  return out.str();
}

// Seconds as the user wrote them: 3600, 90.5.
std::string seconds(double value) {
  char text[32];
  auto [end, ec] = std::to_chars(text, text + sizeof text, value);
  return ec == std::errc() ? std::string(text, end) : std::to_string(value);
}

// run.mjs: the emulator's own cycle limit was reached.
constexpr int kEmulatorTimeout = 124;
// Emulator cycles per reasoning cycle the emulator allows: far more than a
// reasoning cycle of a correct agent takes (a few thousand).
constexpr std::uint64_t kEmulatorCyclesPerCycle = 200000;

}  // namespace

bool commitOutput(OutputFile& file, std::string_view bytes, DiagnosticEngine& diags) {
  OutputError error;
  file.write(bytes);
  if (file.commit(error)) return true;
  diags.report(DiagId::CannotWrite, {}, {error.target, error.reason});
  return false;
}

TempDir::~TempDir() {
  std::error_code ec;
  if (!path_.empty()) fs::remove_all(path_, ec);
}

bool TempDir::create(std::string& where, std::string& reason) {
  const char* variable = std::getenv("TMPDIR");
  bool fromVariable = variable && *variable;
  std::string base = fromVariable ? variable : "/tmp";
  where = "'" + base + "'" + (fromVariable ? " (TMPDIR)" : "");
  std::string pattern = base + (base.back() == '/' ? "" : "/") + "aslc-run-XXXXXX";
  if (!mkdtemp(pattern.data())) {
    reason = std::strerror(errno);
    return false;
  }
  // Absolute: the programs of the run get paths in it.
  path_ = absolute(pattern);
  return true;
}

bool prepareRun(const RunOptions& r, RunFiles& files, DiagnosticEngine& diags) {
  bool ok = true;
  for (auto [path, file] : {std::pair{&r.stats, &files.stats}, {&r.summary, &files.summary}, {&r.picture, &files.picture},
                            {&r.trace, &files.trace}}) {
    if (path->empty()) continue;
    OutputError error;
    *file = OutputFile::open(*path, error);
    if (!*file) {
      diags.report(DiagId::CannotWrite, {}, {error.target, error.reason});
      ok = false;
    }
  }
  if (!ok) return false;
  std::string where, reason;
  if (!files.dir.create(where, reason)) {
    diags.report(DiagId::TemporaryFolder, {}, {where, reason});
    return false;
  }
  return true;
}

int runAgent(const RunOptions& r, const codegen::AgentModel& model, RunFiles& files, DiagnosticEngine& diags) {
  if (r.env == "none" && usesEnvironment(model)) {
    std::cerr << "aslc: error: the agent uses actions or percepts; run it in an environment (--env stub)\n";
    return kErrors;
  }
  const fs::path dir = files.dir.path();
  bool maze = r.env == "maze";
  bool rp2040 = r.target == analysis::Target::Rp2040;
  fs::path resultPath = dir / "maze-result.json";
  fs::path picturePath = dir / "picture.svg";  // the simulation draws it here; aslc copies it to --picture
  if (maze) {
    setenv("ASLC_MAZE", absolute(r.maze).c_str(), 1);
    setenv("ASLC_MAZE_RESULT", resultPath.c_str(), 1);
    setenv("ASLC_MAZE_MAX_TIME", seconds(r.maxTimeS).c_str(), 1);
    if (files.picture) setenv("ASLC_MAZE_PICTURE", picturePath.c_str(), 1);
    else unsetenv("ASLC_MAZE_PICTURE");
  }
  // rp2040js: a generous cycle limit, far above what the reasoning-cycle
  // limit allows a correct agent.
  std::uint64_t emulatorCycles = std::min<std::uint64_t>(r.maxCycles * kEmulatorCyclesPerCycle, 1ull << 50);
  auto command = buildProgram(r, model, dir, emulatorCycles, diags);
  if (!command) return kToolFailure;
  fs::path statsPath = dir / "stats.txt";
  std::string signal;
  int status = runProcess(*command, "", statsPath.string(), &signal);
  std::optional<Json> stats = readStats(statsPath);
  if (rp2040 && status == kEmulatorTimeout && !stats) {
    std::cerr << "aslc run: stopped: the emulator's limit of " << emulatorCycles << " cycles was reached ("
              << kEmulatorCyclesPerCycle << " per reasoning cycle of --max-cycles " << r.maxCycles
              << "; raise it with --max-cycles N)\n";
    return kLimit;
  }
  if (status < 0 || !stats) {
    std::cerr << "aslc: error: the agent program did not finish"
              << (signal.empty() ? "" : " (" + signal + ")") << " (exit status " << status << ")\n";
    return kToolFailure;
  }
  if (rp2040) {
    if (auto phases = parseJson(readText(dir / "phases.json"))) {
      stats->set("phases_cycles", *phases);
      if (const Json* own = phases->find("own_max_cycles")) {
        Json cycles = observedCycles(*own);
        if (auto stack = phases->number("own_max_stack")) {
          Json bytes{Json::Object{}};
          bytes.set("bytes", Json{*stack});
          cycles.set("stack", bytes);
        }
        stats->set("cycles", cycles);
      }
    }
  }
  auto state = count(*stats, "status");
  bool complete = count(*stats, "environment_complete") != 0;
  std::optional<Json> result = maze ? mazeResult(resultPath) : std::nullopt;
  // The simulation ends the run when its clock passes --max-time.
  bool outOfTime = result && flag(*result, "time_limit_reached");
  const char* how = complete && !outOfTime ? "done (the environment ended the run)"
                    : state == 1 ? "idle"
                    : state == 2 ? "halted"
                    : state == 3 ? "fault"
                                 : "still running";
  std::cerr << "aslc run: " << model.name << " " << how << " after " << count(*stats, "reasoning_cycles")
            << " reasoning cycles (stack " << count(*stats, "intention_stack_depth") << ", intentions "
            << count(*stats, "intentions") << ", events " << count(*stats, "events") << ", beliefs "
            << count(*stats, "beliefs") << ")\n";
  bool written = true;
  if (files.stats) written = commitOutput(*files.stats, jsonText(*stats), diags);
  const char* limit = nullptr;
  if (status == kLimit) {
    limit = "max-cycles";
    std::cerr << "aslc run: stopped: the limit of " << r.maxCycles
              << " reasoning cycles was reached (raise it with --max-cycles N)\n";
  } else if (outOfTime) {
    limit = "max-time";
    std::cerr << "aslc run: stopped: the limit of " << seconds(r.maxTimeS)
              << " s of simulated time was reached (raise it with --max-time SECONDS)\n";
  }
  // The maze's outputs, whenever the simulation left a result: at a limit
  // or a fault they show how far the robot got.
  if (result && files.summary) {
    if (commitOutput(*files.summary, jsonText(mazeSummary(r, *stats, *result, limit)), diags)) {
      std::cerr << "aslc run: summary in " << r.summary << '\n';
    } else {
      written = false;
    }
  }
  if (result && files.picture) {
    std::error_code ec;
    if (!fs::is_regular_file(picturePath, ec)) {
      diags.report(DiagId::CannotWrite, {}, {"'" + r.picture + "'", "the maze simulation drew no picture"});
      written = false;
    } else if (commitOutput(*files.picture, readText(picturePath), diags)) {
      std::cerr << "aslc run: picture in " << r.picture << '\n';
    } else {
      written = false;
    }
  }
  if (!written) return kErrors;
  if (status == kFault) return kFault;
  if (limit) return kLimit;
  if (status != 0) return kToolFailure;
  if (!maze) return kSuccess;
  if (!result) {
    std::cerr << "aslc: error: the maze simulation left no result\n";
    return kToolFailure;
  }
  return flag(*result, "reached_goal") ? static_cast<int>(kSuccess) : static_cast<int>(kGoalNotReached);
}

}  // namespace aslc::driver
