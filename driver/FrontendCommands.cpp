// `aslc parse`, `aslc check` and `aslc analyze`: the front end and analyses.
#include <algorithm>
#include <iostream>
#include <optional>
#include <sstream>

#include "analysis/Bounds.h"
#include "analysis/Report.h"
#include "driver/Commands.h"
#include "driver/Latency.h"
#include "driver/Pipeline.h"
#include "frontend/AstDump.h"
#include "frontend/Inventory.h"
#include "frontend/JasonPrinter.h"

namespace aslc::driver {

namespace {

const char* const kCheckHelp =
    "Usage: aslc check FILE.asl [--interface FILE.asi]... [options]\n"
    "\n"
    "Parses an agent, checks that the embedded profile can compile it, and\n"
    "checks it against the interface (without one, actions are inferred from\n"
    "their uses). With no errors, prints what the agent uses to stdout.\n"
    "\n"
    "Options:\n"
    "  --interface FILE.asi  read the actions and percepts the agent may use\n"
    "                        (repeatable)\n"
    "  --board NAME          use the interface of a board in targets/NAME/\n"
    "                        (pololu-3pi-2040)\n"
    "  -I DIR                also look for included files in DIR (repeatable)\n"
    "  --verify              check the diagnostics against the 'expected-error {{...}}'\n"
    "                        comments in the sources instead of printing them\n"
    "  -q, --quiet           print nothing but diagnostics\n"
    "  -h, --help            show this help\n"
    "\n";

const char* const kParseHelp =
    "Usage: aslc parse FILE.asl [--dump-ast | --print-jason] [options]\n"
    "\n"
    "Parses an agent and reports syntax errors only (no profile check).\n"
    "\n"
    "Options:\n"
    "  --dump-ast            print the syntax tree to stdout (included files in place)\n"
    "  --print-jason         print the program as Jason's toString() prints what Jason\n"
    "                        reads: expressions in parentheses, annotations sorted,\n"
    "                        if/while/for as .if_then_else/.loop/.foreach\n"
    "  -I DIR                also look for included files in DIR (repeatable)\n"
    "  --verify              check the diagnostics against the 'expected-error {{...}}'\n"
    "                        comments in the source instead of printing them\n"
    "  -h, --help            show this help\n"
    "\n";

const char* const kAnalyzeHelp =
    "Usage: aslc analyze FILE.asl [--interface FILE.asi | --board NAME]... [--target rp2040|host]\n"
    "                    [--format text|json] [--timing silicon|emulator] [options]\n"
    "\n"
    "Checks an agent as 'aslc check' does and prints its static bounds: the\n"
    "intention stack depth, the intentions, queued events and beliefs it can\n"
    "hold at once, and the bytes of RAM each structure takes on the target\n"
    "(docs/bounds.md defines them). Declared budgets are checked, cycle budgets\n"
    "('budget cycles(plan_selection, N).') on the rp2040 code.\n"
    "\n"
    "Options:\n"
    "  --interface FILE.asi  read the actions and percepts the agent may use\n"
    "  --board NAME          use the interface of a board in targets/NAME/\n"
    "  -I DIR                also look for included files in DIR (repeatable)\n"
    "  --target T            rp2040 (32-bit, the default) or host (64-bit)\n"
    "  --format F            text (a table, the default) or json, on stdout\n"
    "  --timing MODEL        also bound the latency on rp2040: the worst-case cycles\n"
    "                        of belief update, plan selection, intention step and the\n"
    "                        reasoning cycle, from the agent's Thumb code (-Os), with\n"
    "                        the cycle table of MODEL: silicon (the Cortex-M0+\n"
    "                        manual's figures) or emulator (rp2040js's count), and\n"
    "                        the stack of one cycle (docs/bounds.md, \"Latency\");\n"
    "                        code with no bound is an error. none: no latency.\n"
    "                        [silicon with --board, where code with no bound is a\n"
    "                        line of the report; else none]\n"
    "  --verify              check the diagnostics against the 'expected-error {{...}}'\n"
    "                        comments in the sources instead of printing them\n"
    "  -h, --help            show this help\n"
    "\n";

const char* const kExitHelp = "\nExit status: 0 no errors, 1 errors in the input, 2 usage error.\n";

enum class Mode { Parse, Check, Analyze };

struct Request {
  Mode mode = Mode::Check;
  analysis::Target target = analysis::Target::Rp2040;
  bool json = false;
  std::optional<timing::TimingModel> timing;  // bound the latency with this model
  bool timingAsked = false;  // --timing MODEL given: no bound is an error, not a line of the report
  bool timingOff = false;    // --timing none
  std::string agentPath;
  std::vector<std::string> interfacePaths;
  IncludeSearch includes;
  std::string board;
  DiagnosticFlags diagnostics;
  bool verify = false;
  bool quiet = false;
  bool dumpAst = false;
  bool printJason = false;
  bool help = false;
};

Request parseArguments(Arguments& args, Mode mode) {
  static constexpr std::string_view kCheckOptions[] = {"--interface", "--board", "-I", "--verify", "--quiet", "--help",
                                                       "--color", "--diagnostics-format", "--error-limit", "-Werror"};
  static constexpr std::string_view kAnalyzeOptions[] = {"--interface", "--board", "-I", "--target", "--format", "--timing", "--verify",
                                                         "--help", "--color", "--diagnostics-format", "--error-limit",
                                                         "-Werror"};
  static constexpr std::string_view kParseOptions[] = {"--dump-ast", "--print-jason", "-I", "--verify", "--help", "--color",
                                                       "--diagnostics-format", "--error-limit", "-Werror"};
  Request r;
  r.mode = mode;
  bool checks = mode != Mode::Parse;
  while (!args.done()) {
    if (args.flag("--help") || args.flag("-h")) {
      r.help = true;
    } else if (args.flag("--verify")) {
      r.verify = true;
    } else if (args.diagnosticFlag(r.diagnostics)) {
    } else if (mode == Mode::Check && (args.flag("--quiet") || args.flag("-q"))) {
      r.quiet = true;
    } else if (auto dir = args.value("-I")) {
      r.includes.sourcePath.push_back(*dir);
    } else if (auto path = checks ? args.value("--interface") : std::nullopt) {
      r.interfacePaths.push_back(*path);
    } else if (auto board = checks ? args.value("--board") : std::nullopt) {
      r.board = *board;
    } else if (auto target = mode == Mode::Analyze ? args.value("--target") : std::nullopt) {
      if (*target == "rp2040") r.target = analysis::Target::Rp2040;
      else if (*target == "host") r.target = analysis::Target::Host;
      else throw UsageError{"invalid value '" + *target + "' for --target; expected rp2040 or host"};
    } else if (auto format = mode == Mode::Analyze ? args.value("--format") : std::nullopt) {
      if (*format == "text") r.json = false;
      else if (*format == "json") r.json = true;
      else throw UsageError{"invalid value '" + *format + "' for --format; expected text or json"};
    } else if (auto model = mode == Mode::Analyze ? args.value("--timing") : std::nullopt) {
      r.timingOff = *model == "none";
      r.timing = timing::parseModel(*model);
      r.timingAsked = r.timing.has_value();
      if (!r.timing && !r.timingOff) {
        throw UsageError{"invalid value '" + *model + "' for --timing; expected silicon, emulator or none"};
      }
    } else if (mode == Mode::Parse && args.flag("--dump-ast")) {
      r.dumpAst = true;
    } else if (mode == Mode::Parse && args.flag("--print-jason")) {
      r.printJason = true;
    } else if (args.peek().size() > 1 && args.peek()[0] == '-') {
      if (mode == Mode::Check) args.unknown(kCheckOptions);
      if (mode == Mode::Analyze) args.unknown(kAnalyzeOptions);
      args.unknown(kParseOptions);
    } else if (r.agentPath.empty()) {
      r.agentPath = args.take();
    } else {
      throw UsageError{"more than one agent file given ('" + r.agentPath + "' and '" + args.peek() + "')"};
    }
  }
  if (!r.help && r.agentPath.empty()) throw UsageError{"no agent file given"};
  if (r.timing && r.target != analysis::Target::Rp2040) throw UsageError{"--timing needs --target rp2040"};
  // A board's agent is bounded in time as well as in memory, unless asked not to.
  if (mode == Mode::Analyze && !r.board.empty() && r.target == analysis::Target::Rp2040 && !r.timingOff && !r.timing) {
    r.timing = timing::TimingModel::Silicon;
  }
  if (!r.board.empty()) r.interfacePaths.insert(r.interfacePaths.begin(), boardInterface(r.board));
  return r;
}

std::string plural(std::size_t n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

// The uses, in the order they first occur in the source.
std::string listUses(const Uses& uses) {
  std::vector<std::pair<SourceRange, std::string>> ordered;
  for (const auto& [signature, where] : uses) ordered.emplace_back(where, signature.str());
  std::sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) { return a.first.begin < b.first.begin; });
  std::string out;
  for (const auto& [where, name] : ordered) out += (out.empty() ? "" : ", ") + name;
  return out.empty() ? "none" : out;
}

void printSummary(const ast::Agent& agent, const Interface& interface, const SourceManager& sources, std::ostream& out) {
  Inventory inv = takeInventory(agent);
  out << sources.name(agent.file) << ": " << plural(agent.initialGoals.size(), "initial goal") << ", "
      << plural(agent.plans.size(), "plan") << ", " << plural(agent.beliefs.size(), "initial belief") << ", "
      << plural(agent.rules.size(), "rule") << '\n';
  out << "  goals handled:  " << listUses(inv.goalsHandled) << '\n';
  out << "  actions:        " << listUses(inv.actions) << '\n';
  out << "  beliefs read:   " << listUses(inv.beliefsRead) << '\n';
  out << "  beliefs added:  " << listUses(inv.beliefsAdded) << '\n';
  if (!inv.beliefsRemoved.empty()) out << "  beliefs removed: " << listUses(inv.beliefsRemoved) << '\n';
  if (!inv.internalActions.empty()) out << "  internal actions: " << listUses(inv.internalActions) << '\n';
  if (!interface.decls().empty()) {
    auto count = [&](InterfaceDecl::Kind kind) {
      return static_cast<std::size_t>(std::count_if(interface.decls().begin(), interface.decls().end(),
                                                    [kind](const InterfaceDecl& d) { return d.kind == kind; }));
    };
    out << "  interface:      " << plural(count(InterfaceDecl::Kind::Action), "action") << ", ";
    if (std::size_t internal = count(InterfaceDecl::Kind::Internal)) out << plural(internal, "internal action") << ", ";
    out << plural(count(InterfaceDecl::Kind::Percept), "percept") << " declared\n";
  }
}

void printTotals(const DiagnosticEngine& diags) {
  if (!diags.errorCount() && !diags.warningCount()) return;
  std::string text;
  if (diags.warningCount()) text = plural(diags.warningCount(), "warning");
  if (diags.errorCount()) text = plural(diags.errorCount(), "error") + (text.empty() ? "" : " and " + text);
  std::cerr << text << " generated\n";
}

// The latency of the agent's code (with a model) and its cycle budgets
// checked; an error (reported) where a budget is exceeded, or where some
// code has no bound and the latency was `asked` for (else `unbounded` says
// why).
std::optional<timing::LatencyResult> boundLatency(const Frontend& front, std::optional<timing::TimingModel> model,
                                                  bool asked, std::string& unbounded, DiagnosticEngine& diags) {
  auto agent = codegen::lowerAgent(*front.program, *front.bounds, "agent", diags);
  if (!agent) return std::nullopt;
  std::optional<timing::LatencyResult> latency;
  if (model) {
    std::string error;
    latency = agentLatency(*agent, *model, codegen::OptLevel::Os, error);
    if (!latency && asked) diags.report(DiagId::AnalysisLimit, {}, {"no latency bound: " + error});
    if (!latency) unbounded = error;
  }
  // Budgets are silicon cycles, whichever model the table shows; code with
  // no bound cannot meet one (an error, unless it was reported just now).
  if (latency || !model || !asked) {
    bool silicon = latency && latency->model == timing::TimingModel::Silicon;
    checkCycleBudgets(*front.bounds, *agent, codegen::OptLevel::Os, diags, silicon ? &*latency : nullptr);
  }
  return latency;
}

int run(Arguments& args, Mode mode) {
  Request r = parseArguments(args, mode);
  if (r.help) {
    const char* help = mode == Mode::Parse ? kParseHelp : mode == Mode::Check ? kCheckHelp : kAnalyzeHelp;
    std::cout << help << kDiagnosticHelp << kExitHelp;
    return kSuccess;
  }
  SourceManager sources;
  DiagnosticSink sink(sources, r.diagnostics, r.verify);
  DiagnosticEngine& diags = sink.engine();

  Frontend front;
  runFrontend(r.agentPath, r.interfacePaths, r.includes, mode == Mode::Parse, r.target, sources, diags, front);
  std::optional<timing::LatencyResult> latency;
  bool budgets = r.target == analysis::Target::Rp2040 && front.bounds && !front.bounds->cycleBudgets.empty();
  std::string unbounded;  // why the latency has no bound, if it was not asked for
  // check and analyze check the cycle budgets as they check the others.
  if (front.bounds && ((mode == Mode::Analyze && r.timing) || (mode != Mode::Parse && budgets)) &&
      front.bounds->complete && !diags.hasErrors()) {
    latency = boundLatency(front, mode == Mode::Analyze ? r.timing : std::nullopt, r.timingAsked, unbounded, diags);
  }
  diags.finish();

  if (r.verify) return sink.verified(front.files) ? kSuccess : kErrors;
  if (front.agent && r.dumpAst) dumpAst(*front.agent, sources, std::cout);
  if (front.agent && r.printJason) printAsJason(*front.agent, std::cout);
  if (front.agent && mode == Mode::Check && !r.quiet && !diags.hasErrors()) {
    printSummary(*front.agent, front.interface, sources, std::cout);
  }
  if (front.bounds && mode == Mode::Analyze) {
    if (r.json && (latency || !unbounded.empty())) {
      // The bounds' JSON with the latency's `cycles` object, or why there
      // is none, added; on one line as the bounds are.
      std::ostringstream bounds;
      analysis::printBoundsJson(*front.bounds, r.agentPath, bounds);
      std::optional<Json> all = parseJson(bounds.str());
      if (all) all->set(latency ? "cycles" : "latency_unbounded", latency ? latencyJson(*latency) : Json{unbounded});
      if (all) writeJson(std::cout, *all, -1);
      std::cout << '\n';
    } else if (r.json) {
      analysis::printBoundsJson(*front.bounds, r.agentPath, std::cout);
    } else {
      analysis::printBoundsText(*front.bounds, r.agentPath, std::cout);
      if (latency) printLatencyText(*latency, std::cout);
      if (!unbounded.empty()) std::cout << "\n  latency: no bound: " << unbounded << " (docs/bounds.md, \"Latency\")\n";
    }
  }
  if (r.diagnostics.format == DiagnosticFlags::Format::Text) printTotals(diags);
  return diags.hasErrors() ? kErrors : kSuccess;
}

}  // namespace

int runCheck(Arguments& args) { return run(args, Mode::Check); }
int runParse(Arguments& args) { return run(args, Mode::Parse); }
int runAnalyze(Arguments& args) { return run(args, Mode::Analyze); }

}  // namespace aslc::driver
