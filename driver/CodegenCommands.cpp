// `aslc compile` and `aslc run`: code generation, and running the result on
// the host or in the emulated RP2040.
#include <cctype>
#include <charconv>
#include <filesystem>
#include <iostream>

#include "codegen/AgentModel.h"
#include "driver/Commands.h"
#include "driver/Firmware.h"
#include "driver/Latency.h"
#include "driver/Pipeline.h"
#include "driver/RunAgent.h"

namespace aslc::driver {

namespace fs = std::filesystem;

namespace {

const char* const kCompileHelp =
    "Usage: aslc compile FILE.asl [--interface FILE.asi | --board NAME]... --target rp2040|host\n"
    "                    -o OUT [--emit obj|asm|llvm|header] [-O0|-O1|-O2|-Os] [--name PREFIX]\n"
    "\n"
    "Compiles an agent to an object file that implements the C interface of\n"
    "docs/abi.md: PREFIX_init, PREFIX_step and PREFIX_stats, with all of the\n"
    "agent's storage static and sized by the bounds 'aslc analyze' reports.\n"
    "\n"
    "Options:\n"
    "  --interface FILE.asi  the actions and percepts the agent may use (repeatable)\n"
    "  --board NAME          use the interface of a board in targets/NAME/\n"
    "  -I DIR                also look for included files in DIR (repeatable)\n"
    "  --target T            rp2040 (Thumb, Cortex-M0+, the default) or host (x86-64)\n"
    "  -o OUT                the output file ('-': standard output; see docs/cli.md for\n"
    "                        what else it may name)\n"
    "  --emit K              obj (the default), asm, llvm (IR) or header (the C header)\n"
    "  -O0 -O1 -O2 -Os       optimization (default -Os)\n"
    "  --name NAME           the agent's name: what .my_name gives, and the prefix of its\n"
    "                        symbols (default: the file's base name; a C identifier)\n"
    "  --verify              check the diagnostics against the 'expected-error {{...}}'\n"
    "                        comments in the sources instead of printing them (writes nothing)\n"
    "  -h, --help            show this help\n"
    "\n";

const char* const kRunHelp =
    "Usage: aslc run FILE.asl [--interface FILE.asi | --board NAME]... [--target host|rp2040]\n"
    "                [--env none|stub|maze|robot|FILE.c] [--max-cycles N] [--stats FILE] [-O0|-O1|-O2|-Os] [--name NAME]\n"
    "                [--maze FILE [--max-time SECONDS] [--summary OUT.json] [--picture OUT.svg]]\n"
    "                [--trace OUT.svg [--trace-window FROM_US:LENGTH_US]]\n"
    "\n"
    "Compiles the agent, links it with an environment and runs it until it is\n"
    "idle (no events, no intentions), halts (.stopMAS) or the environment ends\n"
    "the run. stdout carries exactly the lines the agent prints; diagnostics,\n"
    "the environment's progress and a run summary go to stderr. --target rp2040\n"
    "runs the Thumb code in an emulated RP2040.\n"
    "\n"
    "Options:\n"
    "  --interface FILE.asi  the actions and percepts the agent may use (repeatable)\n"
    "  --board NAME          use the interface of a board in targets/NAME/\n"
    "  -I DIR                also look for included files in DIR (repeatable)\n"
    "  --target T            host (the default) or rp2040\n"
    "  --env E               none (the default: the agent may use no actions or\n"
    "                        percepts), stub (every action succeeds, writing 0 to its\n"
    "                        out parameters; no percept holds),\n"
    "                        maze (the 3pi+ 2040 board in a simulated line maze, see\n"
    "                        docs/maze.md; on rp2040 the simulation runs beside the\n"
    "                        emulator), robot (--board pololu-3pi-2040: the agent in the\n"
    "                        board's firmware, as 'aslc firmware' builds it, run in the\n"
    "                        emulated RP2040 with a virtual robot in the maze that its\n"
    "                        motors drive and its line sensors see, see\n"
    "                        docs/robot-sim.md) or FILE.c, C code that implements the\n"
    "                        actions, internal actions and percepts (the prototypes\n"
    "                        of 'aslc compile --emit=header'; include \"agent.h\")\n"
    "  --maze FILE           the maze for --env maze and robot (its text format:\n"
    "                        docs/maze.md)\n"
    "  --summary OUT.json    --env maze, robot: write the run's result (path, simulated\n"
    "                        time, reasoning cycles, phase times; maze: actions)\n"
    "  --picture OUT.svg     --env maze, robot: draw the maze and the robot's route\n"
    "  --max-time SECONDS    --env maze, robot: stop when the robot's simulated clock\n"
    "                        reaches SECONDS (default 1800, half an hour; robot:\n"
    "                        counted from the start button)\n"
    "  --trace OUT.svg       --env robot: plot the phase-marker pins over a window of\n"
    "                        simulated time, as a logic analyser shows them\n"
    "  --trace-window W      --env robot: that window, FROM_US:LENGTH_US in µs from\n"
    "                        power-up (default: the 50 µs with the most reasoning cycles)\n"
    "  --max-cycles N        stop after N reasoning cycles (default 100000); not with\n"
    "                        --env robot, where the firmware runs the cycle\n"
    "  --stats FILE          write the observed maxima as JSON, under the keys of\n"
    "                        'aslc analyze --format json' (on rp2040 with 'cycles':\n"
    "                        per phase the most emulator cycles in the agent's own\n"
    "                        code, what 'aslc analyze --timing emulator' bounds)\n"
    "  -O0 -O1 -O2 -Os       optimization (default -Os)\n"
    "  --name NAME           the agent's name, which .my_name gives (default: the\n"
    "                        file's base name; a C identifier)\n"
    "  -h, --help            show this help\n"
    "\n"
    "The output files ('-': standard output) are checked before anything is built;\n"
    "the TMPDIR folder (default /tmp) holds the program while it runs.\n"
    "\n";

const char* const kCompileExit =
    "\nExit status: 0 success, 1 errors in the input or the output cannot be written,\n"
    "2 usage error.\n";
const char* const kRunExit =
    "\nExit status: 0 the agent became idle or halted, or the environment ended the\n"
    "run (with --env maze or robot: the robot reached the goal), 1 errors in the\n"
    "input or an output that cannot be written, 2 usage error, 3 the agent stopped\n"
    "with a fault (robot: the firmware did what the emulator cannot run), 4 a run\n"
    "limit reached (--max-cycles, --max-time), 5 the program could not be built or\n"
    "run, 6 (--env maze, robot) the run ended without reaching the goal.\n";

enum class Emit { Object, Assembly, Llvm, Header };

struct Request {
  bool run = false;
  bool help = false;
  RunOptions agent;  // its target, optimization and agent file serve `compile` too
  std::vector<std::string> interfacePaths;
  IncludeSearch includes;
  std::string board;
  std::string output;
  Emit emit = Emit::Object;
  std::string name;  // the symbol prefix
  bool nameGiven = false;
  bool verify = false;
  bool maxTimeGiven = false;
  bool targetGiven = false;
  bool maxCyclesGiven = false;
  DiagnosticFlags diagnostics;
};

std::uint64_t parseCount(const std::string& text, const char* option) {
  std::uint64_t value = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || value == 0 || value > 0xFFFFFFFFull) {
    throw UsageError{"invalid value '" + text + "' for " + option + "; expected a number from 1 to 4294967295"};
  }
  return value;
}

// Seconds of simulated time: a positive number (90, 90.5), at most 10^9.
double parseSeconds(const std::string& text, const char* option) {
  double value = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !(value > 0) || value > 1e9) {
    throw UsageError{"invalid value '" + text + "' for " + option + "; expected a number of seconds above 0"};
  }
  return value;
}

// FROM_US:LENGTH_US, two numbers of µs, the length above 0.
std::string parseWindow(const std::string& text) {
  std::size_t colon = text.find(':');
  double from = -1, length = 0;
  bool ok = colon != std::string::npos;
  if (ok) {
    auto [fromEnd, fromError] = std::from_chars(text.data(), text.data() + colon, from);
    auto [lengthEnd, lengthError] = std::from_chars(text.data() + colon + 1, text.data() + text.size(), length);
    ok = fromError == std::errc() && fromEnd == text.data() + colon && lengthError == std::errc() &&
         lengthEnd == text.data() + text.size() && from >= 0 && length > 0 && text[0] != '-' && text[0] != '+';
  }
  if (!ok) throw UsageError{"invalid value '" + text + "' for --trace-window; expected FROM_US:LENGTH_US, such as 2553000:50"};
  return text;
}

// `aslc_` is the runtime's and the interface's namespace (aslc_rt_*,
// aslc_action_*, ...): an agent prefix there would collide with them.
bool reservedName(const std::string& name) { return name.rfind("aslc_", 0) == 0 || name == "aslc"; }

// A C identifier from the file's base name: maze.asl -> maze.
std::string defaultName(const std::string& path) {
  std::string stem = fs::path(path).stem().string();
  std::string name;
  for (char c : stem) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0])) || reservedName(name)) name = "agent_" + name;
  return name;
}

bool validName(const std::string& name) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0])) || reservedName(name)) return false;
  for (char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

// --env robot runs the board's firmware on the emulated RP2040: it needs
// a board with a firmware and takes no options of the other environments.
void checkRobotOptions(Request& r) {
  if (r.board.empty()) throw UsageError{"--env robot needs the robot's board (--board pololu-3pi-2040)"};
  requireFirmwareBoard(r.board);
  if (r.targetGiven && r.agent.target != analysis::Target::Rp2040) {
    throw UsageError{"--env robot runs the firmware on the RP2040; --target host is not possible"};
  }
  for (const auto& [given, option] : {std::pair{r.maxCyclesGiven, "--max-cycles"}, {!r.agent.stats.empty(), "--stats"}}) {
    if (given) throw UsageError{std::string(option) + " is not an option of --env robot"};
  }
  r.agent.target = analysis::Target::Rp2040;
  r.agent.board = r.board;
}

Request parseArguments(Arguments& args, bool run) {
  static constexpr std::string_view kCompileOptions[] = {"--interface", "--board", "-I", "--target", "-o", "--emit", "-O0",
                                                         "-O1", "-O2", "-Os", "--name", "--verify", "--help", "--color",
                                                         "--diagnostics-format", "--error-limit", "-Werror"};
  static constexpr std::string_view kRunOptions[] = {"--interface", "--board", "-I", "--target", "--env", "--max-cycles",
                                                     "--max-time", "--stats", "--maze", "--summary", "--picture", "--trace", "--trace-window", "-O0", "-O1", "-O2", "-Os", "--name",
                                                     "--help", "--color",
                                                     "--diagnostics-format", "--error-limit", "-Werror"};
  Request r;
  r.run = run;
  r.agent.target = run ? analysis::Target::Host : analysis::Target::Rp2040;
  while (!args.done()) {
    if (args.flag("--help") || args.flag("-h")) {
      r.help = true;
    } else if (!run && args.flag("--verify")) {
      r.verify = true;
    } else if (args.diagnosticFlag(r.diagnostics)) {
    } else if (auto path = args.value("--interface")) {
      r.interfacePaths.push_back(*path);
    } else if (auto dir = args.value("-I")) {
      r.includes.sourcePath.push_back(*dir);
    } else if (auto board = args.value("--board")) {
      r.board = *board;
    } else if (auto target = args.value("--target")) {
      r.targetGiven = true;
      if (*target == "rp2040") r.agent.target = analysis::Target::Rp2040;
      else if (*target == "host") r.agent.target = analysis::Target::Host;
      else throw UsageError{"invalid value '" + *target + "' for --target; expected rp2040 or host"};
    } else if (args.flag("-O0")) {
      r.agent.opt = codegen::OptLevel::O0;
    } else if (args.flag("-O1")) {
      r.agent.opt = codegen::OptLevel::O1;
    } else if (args.flag("-O2")) {
      r.agent.opt = codegen::OptLevel::O2;
    } else if (args.flag("-Os")) {
      r.agent.opt = codegen::OptLevel::Os;
    } else if (auto out = !run ? args.value("-o") : std::nullopt) {
      r.output = *out;
    } else if (auto emit = !run ? args.value("--emit") : std::nullopt) {
      if (*emit == "obj") r.emit = Emit::Object;
      else if (*emit == "asm") r.emit = Emit::Assembly;
      else if (*emit == "llvm") r.emit = Emit::Llvm;
      else if (*emit == "header") r.emit = Emit::Header;
      else throw UsageError{"invalid value '" + *emit + "' for --emit; expected obj, asm, llvm or header"};
    } else if (auto name = args.value("--name")) {
      if (!validName(*name)) {
        throw UsageError{"invalid value '" + *name + "' for --name; expected a C identifier not starting with 'aslc_'"};
      }
      r.name = *name;
      r.nameGiven = true;
    } else if (auto env = run ? args.value("--env") : std::nullopt) {
      bool file = env->size() > 2 && env->substr(env->size() - 2) == ".c";
      if (*env != "none" && *env != "stub" && *env != "maze" && *env != "robot" && !file) {
        throw UsageError{"invalid value '" + *env + "' for --env; expected none, stub, maze, robot or a FILE.c"};
      }
      std::error_code ec;
      if (file && !fs::is_regular_file(*env, ec)) throw UsageError{"environment file '" + *env + "' not found"};
      r.agent.env = *env;
    } else if (auto cycles = run ? args.value("--max-cycles") : std::nullopt) {
      r.agent.maxCycles = parseCount(*cycles, "--max-cycles");
      r.maxCyclesGiven = true;
    } else if (auto time = run ? args.value("--max-time") : std::nullopt) {
      r.agent.maxTimeS = parseSeconds(*time, "--max-time");
      r.maxTimeGiven = true;
    } else if (auto stats = run ? args.value("--stats") : std::nullopt) {
      r.agent.stats = *stats;
    } else if (auto maze = run ? args.value("--maze") : std::nullopt) {
      r.agent.maze = *maze;
    } else if (auto summary = run ? args.value("--summary") : std::nullopt) {
      r.agent.summary = *summary;
    } else if (auto picture = run ? args.value("--picture") : std::nullopt) {
      r.agent.picture = *picture;
    } else if (auto trace = run ? args.value("--trace") : std::nullopt) {
      r.agent.trace = *trace;
    } else if (auto window = run ? args.value("--trace-window") : std::nullopt) {
      r.agent.traceWindow = parseWindow(*window);
    } else if (args.peek().size() > 1 && args.peek()[0] == '-') {
      args.unknown(run ? std::span<const std::string_view>(kRunOptions) : std::span<const std::string_view>(kCompileOptions));
    } else if (r.agent.agentPath.empty()) {
      r.agent.agentPath = args.take();
    } else {
      throw UsageError{"more than one agent file given ('" + r.agent.agentPath + "' and '" + args.peek() + "')"};
    }
  }
  if (r.help) return r;
  if (r.agent.agentPath.empty()) throw UsageError{"no agent file given"};
  if (!run && r.output.empty() && !r.verify) throw UsageError{"no output file given (-o OUT)"};
  bool inMaze = r.agent.env == "maze" || r.agent.env == "robot";
  if (inMaze && r.agent.maze.empty()) throw UsageError{"--env " + r.agent.env + " needs a maze file (--maze FILE)"};
  if (!inMaze) {
    for (const auto& [given, option] : {std::pair{!r.agent.maze.empty(), "--maze"}, {!r.agent.summary.empty(), "--summary"},
                                        {!r.agent.picture.empty(), "--picture"}, {r.maxTimeGiven, "--max-time"}}) {
      if (given) throw UsageError{std::string(option) + " is an option of --env maze and --env robot"};
    }
  }
  if (r.agent.env == "robot") checkRobotOptions(r);
  for (const auto& [given, option] : {std::pair{!r.agent.trace.empty(), "--trace"}, {!r.agent.traceWindow.empty(), "--trace-window"}}) {
    if (given && r.agent.env != "robot") throw UsageError{std::string(option) + " is an option of --env robot"};
  }
  if (!r.agent.traceWindow.empty() && r.agent.trace.empty()) throw UsageError{"--trace-window needs --trace OUT.svg"};
  if (!r.board.empty()) r.interfacePaths.insert(r.interfacePaths.begin(), boardInterface(r.board));
  if (r.name.empty()) r.name = defaultName(r.agent.agentPath);
  return r;
}

int command(Arguments& args, bool run) {
  Request r = parseArguments(args, run);
  if (r.help) {
    std::cout << (run ? kRunHelp : kCompileHelp) << kDiagnosticHelp << (run ? kRunExit : kCompileExit);
    return kSuccess;
  }
  SourceManager sources;
  DiagnosticSink sink(sources, r.diagnostics, r.verify);
  DiagnosticEngine& diags = sink.engine();
  // The outputs first: one that cannot be written is an error before any
  // work is done.
  std::optional<OutputFile> output;
  RunFiles files;
  if (!run && !r.verify) {
    OutputError error;
    output = OutputFile::open(r.output, error);
    if (!output) diags.report(DiagId::CannotWrite, {}, {error.target, error.reason});
  }
  if ((!run && !r.verify && !output) || (run && !prepareRun(r.agent, files, diags))) {
    diags.finish();
    return kErrors;
  }
  Frontend front;
  front.agentName = r.nameGiven ? r.name : "";
  runFrontend(r.agent.agentPath, r.interfacePaths, r.includes, false, r.agent.target, sources, diags, front);
  std::optional<codegen::AgentModel> model;
  if (front.bounds && front.bounds->complete && !diags.hasErrors()) {
    model = codegen::lowerAgent(*front.program, *front.bounds, r.name, diags);
  }
  if (model && r.agent.target == analysis::Target::Rp2040) checkCycleBudgets(*front.bounds, *model, r.agent.opt, diags);
  if (model && run && (r.agent.env == "maze" || r.agent.env == "robot")) checkMazeFile(r.agent.maze, sources, diags);
  if (model && output && !diags.hasErrors()) {
    std::string bytes, error;
    if (r.emit == Emit::Header) {
      bytes = headerText(*model, r.agent.agentPath);
    } else if (!generateCode(*model, r.agent.target, r.agent.opt,
                             r.emit == Emit::Object     ? codegen::OutputKind::Object
                             : r.emit == Emit::Assembly ? codegen::OutputKind::Assembly
                                                        : codegen::OutputKind::LlvmIr,
                             bytes, error)) {
      diags.report(DiagId::CodegenFailed, {}, {error});
    }
    if (!diags.hasErrors()) {
      OutputError failure;
      output->write(bytes);
      if (!output->commit(failure)) diags.report(DiagId::CannotWrite, {}, {failure.target, failure.reason});
    }
  }
  // Unless it was committed, the output is discarded: an old file of its
  // name stays as it was.
  if (output) output->discard();
  diags.finish();
  if (r.verify) return sink.verified(front.files) ? kSuccess : kErrors;
  if (!model || diags.hasErrors()) return kErrors;
  if (!run) return kSuccess;
  if (r.agent.env == "robot") return runRobot(r.agent, *model, files, diags);
  return runAgent(r.agent, *model, files, diags);
}

}  // namespace

int runCompile(Arguments& args) { return command(args, false); }
int runRun(Arguments& args) { return command(args, true); }

}  // namespace aslc::driver
