#include "analysis/Report.h"

#include <algorithm>
#include <iomanip>
#include <ostream>
#include <unordered_map>

#include "support/DiagnosticPrinters.h"

namespace aslc::analysis {

namespace {

std::string join(const std::vector<std::string>& items, const char* separator) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : separator) + item;
  return out.empty() ? "-" : out;
}

// The distinct items, each once, with a count: "2 x !!a (line 3)".
std::vector<std::string> tally(const std::vector<std::string>& items) {
  std::vector<std::pair<std::string, unsigned>> counts;
  for (const std::string& item : items) {
    auto it = std::find_if(counts.begin(), counts.end(), [&](const auto& c) { return c.first == item; });
    if (it == counts.end()) {
      counts.emplace_back(item, 1);
    } else {
      ++it->second;
    }
  }
  std::vector<std::string> out;
  for (const auto& [item, n] : counts) out.push_back(n > 1 ? std::to_string(n) + " x " + item : item);
  return out;
}

// The RAM structures by name, the first of each: the reports look one up
// per predicate, and a scan each was quadratic (100,000 predicates).
class Structures {
 public:
  explicit Structures(const Bounds& b) {
    for (const StructureSize& s : b.ram) byName_.emplace(s.name, &s);
  }
  const StructureSize* operator()(const std::string& name) const {
    auto it = byName_.find(name);
    return it == byName_.end() ? nullptr : it->second;
  }

 private:
  std::unordered_map<std::string, const StructureSize*> byName_;
};

std::string jsonString(const std::string& text) {
  std::string out;
  appendJsonString(out, text);
  return out;
}

std::string jsonList(const std::vector<std::string>& items) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? "," : "") + jsonString(items[i]);
  return out + "]";
}

std::string depthWhy(const RuleDepth& d) {
  switch (d.source) {
    case RuleDepth::Source::ShrinkingArgument: return "argument " + std::to_string(d.argument + 1) + " shrinks";
    case RuleDepth::Source::CountingArgument: return "argument " + std::to_string(d.argument + 1) + " counts down";
    case RuleDepth::Source::Declared: return "declared";
    case RuleDepth::Source::Assumed: return "assumed";
    case RuleDepth::Source::NotRecursive: break;
  }
  return "not recursive";
}

// The most activations of one cycle of rules a proof holds (0: no rules).
unsigned deepest(const RuleDepths& d) {
  unsigned most = 0;
  for (const RuleDepth& depth : d.depths) most = std::max(most, depth.depth);
  return most;
}

// The rules of cycle `i`, by name.
std::vector<std::string> cycleRules(const RuleDepths& d, std::size_t i) {
  std::vector<std::string> names;
  for (const Signature& m : d.members[i]) names.push_back(m.str());
  return names;
}

// How deep each recursive cycle of rules nests: "; len/2 4 deep (argument 1 shrinks)".
std::string recursion(const RuleDepths& d) {
  std::vector<std::string> cycles;
  for (std::size_t i = 0; i < d.depths.size(); ++i) {
    const RuleDepth& depth = d.depths[i];
    if (depth.source == RuleDepth::Source::NotRecursive) continue;
    cycles.push_back(join(cycleRules(d, i), " ") + " " + std::to_string(depth.depth) + " deep (" + depthWhy(depth) + ")");
  }
  return cycles.empty() ? "" : "; " + join(cycles, ", ");
}

}  // namespace

void printBoundsText(const Bounds& b, const std::string& file, std::ostream& out) {
  out << file << ": static bounds for " << spelling(b.target) << " (" << storage::kCellBytes << "-byte term cells, "
      << storage::kAlignment << "-byte alignment)\n";
  if (!b.complete) out << "  (incomplete: see the errors above)\n";
  if (b.coarse) out << "  (coarse: see the warning above)\n";
  out << '\n';
  auto row = [&](const std::string& what, const std::string& bound, const std::string& bytes, const std::string& why) {
    out << "  " << std::left << std::setw(26) << what << std::right << std::setw(8) << bound << std::setw(8) << bytes
        << "  " << why << '\n';
  };
  row("structure", "bound", "bytes", "worst case");
  Structures structure(b);
  const StructureSize* intentions = structure("intentions");
  const StructureSize* events = structure("event queue");
  std::uint64_t frameBytes = storage::frameBytes(b.frameCells);
  row("intention stack (frames)", std::to_string(b.stackDepth), std::to_string(b.stackDepth * frameBytes),
      join(b.stackDrivers, " > "));
  row("intentions", std::to_string(b.intentions), intentions ? std::to_string(intentions->bytes()) : "-",
      join(tally(b.intentionDrivers), ", "));
  row("queued events", std::to_string(b.events), events ? std::to_string(events->bytes()) : "-",
      join(tally(b.eventDrivers), ", "));
  std::uint64_t beliefBytes = 0;
  for (const StructureSize& s : b.ram) {
    if (s.name.rfind("beliefs ", 0) == 0) beliefBytes += s.bytes();
  }
  row("beliefs", std::to_string(b.beliefsTotal), std::to_string(beliefBytes), "");
  for (const BeliefBound& belief : b.beliefs) {
    const StructureSize* s = structure("beliefs " + belief.signature.str());
    row("  " + belief.signature.str(), std::to_string(belief.count), s ? std::to_string(s->bytes()) : "0", belief.why);
  }
  if (const StructureSize* solver = structure("rule solver")) {
    row("rule solver", "", std::to_string(solver->bytes()),
        std::to_string(b.solver.cells) + " cells, " + std::to_string(b.solver.nodes) + " goals, " +
            std::to_string(b.solver.choices) + " choice points" + recursion(b.ruleDepths));
  }
  if (const StructureSize* wakes = structure("wake times")) {
    row("wake times", "", std::to_string(wakes->bytes()),
        b.eventWaits ? "24 bytes per intention: the agent waits for events with .wait"
                     : "8 bytes per intention: the agent calls .wait");
  }
  const StructureSize* agent = structure("agent state");
  row("agent state", "", agent ? std::to_string(agent->bytes()) : "-", "");
  row("total RAM", "", std::to_string(b.ramBytes), "");
  out << "\n  a frame holds " << b.frameCells << " term cells (" << frameBytes << " bytes); an event holds "
      << b.eventCells << " argument cells\n";
  if (b.statesExplored) out << "  " << b.statesExplored << " states of the reasoning cycle explored\n";
}

void printBoundsJson(const Bounds& b, const std::string& file, std::ostream& out) {
  Structures structure(b);
  auto bytesOf = [&](const std::string& name) {
    const StructureSize* s = structure(name);
    return s ? s->bytes() : std::uint64_t{0};
  };
  std::uint64_t frameBytes = storage::frameBytes(b.frameCells);
  out << "{\"file\":" << jsonString(file) << ",\"target\":" << jsonString(std::string(spelling(b.target)))
      << ",\"complete\":" << (b.complete ? "true" : "false") << ",\"intention_stack_depth\":" << b.stackDepth
      << ",\"intentions\":" << b.intentions << ",\"events\":" << b.events << ",\"beliefs\":" << b.beliefsTotal
      << ",\"ram_bytes\":" << b.ramBytes << ",\"states_explored\":" << b.statesExplored
      << ",\"coarse\":" << (b.coarse ? "true" : "false") << ",\"detail\":{";
  out << "\"intention_stack_depth\":{\"bound\":" << b.stackDepth << ",\"frame_cells\":" << b.frameCells
      << ",\"frame_bytes\":" << frameBytes << ",\"worst_case\":" << jsonList(b.stackDrivers) << "},";
  out << "\"intentions\":{\"bound\":" << b.intentions << ",\"bytes\":" << bytesOf("intentions")
      << ",\"worst_case\":" << jsonList(tally(b.intentionDrivers)) << "},";
  out << "\"events\":{\"bound\":" << b.events << ",\"event_cells\":" << b.eventCells
      << ",\"bytes\":" << bytesOf("event queue") << ",\"worst_case\":" << jsonList(tally(b.eventDrivers)) << "},";
  out << "\"beliefs\":{\"bound\":" << b.beliefsTotal << ",\"predicates\":[";
  for (std::size_t i = 0; i < b.beliefs.size(); ++i) {
    const BeliefBound& belief = b.beliefs[i];
    out << (i ? "," : "") << "{\"predicate\":" << jsonString(belief.signature.str()) << ",\"bound\":" << belief.count
        << ",\"cells_each\":" << belief.cellsEach << ",\"bytes\":" << bytesOf("beliefs " + belief.signature.str())
        << ",\"percept\":" << (belief.percept ? "true" : "false") << ",\"why\":" << jsonString(belief.why) << "}";
  }
  out << "]},\"rule_solver\":{\"bytes\":" << bytesOf("rule solver") << ",\"rule_depth\":" << deepest(b.ruleDepths)
      << ",\"recursion\":[";
  bool first = true;
  for (std::size_t i = 0; i < b.ruleDepths.depths.size(); ++i) {
    const RuleDepth& d = b.ruleDepths.depths[i];
    if (d.source == RuleDepth::Source::NotRecursive) continue;
    out << (first ? "" : ",") << "{\"rules\":" << jsonList(cycleRules(b.ruleDepths, i)) << ",\"depth\":" << d.depth
        << ",\"why\":" << jsonString(depthWhy(d)) << "}";
    first = false;
  }
  out << "]},\"ram\":{\"bytes\":" << b.ramBytes << ",\"structures\":[";
  for (std::size_t i = 0; i < b.ram.size(); ++i) {
    const StructureSize& s = b.ram[i];
    out << (i ? "," : "") << "{\"structure\":" << jsonString(s.name) << ",\"slots\":" << s.count
        << ",\"bytes_each\":" << s.bytesEach << ",\"overhead\":" << s.overhead << ",\"bytes\":" << s.bytes() << "}";
  }
  out << "]}}}\n";
}

}  // namespace aslc::analysis
