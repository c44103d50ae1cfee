#include "driver/Latency.h"

#include <algorithm>
#include <cstdio>

#include "analysis/TermWidths.h"

#include "codegen/Emitter.h"
#include "driver/Generate.h"
#include "timing/LoopBounds.h"
#include "timing/StackDepth.h"

namespace aslc::driver {

namespace {

// The bindings a trail holds (runtime/src/rt.h, ASLC_TRAIL_MAX).
constexpr std::uint64_t kTrailEntries = 64;

// The RP2040's system clock as Pololu's and the SDK's code set it.
constexpr double kClockHz = 125e6;

std::string microseconds(std::uint64_t cycles) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", static_cast<double>(cycles) * 1e6 / kClockHz);
  return text;
}

std::string joinedWith(const std::vector<std::string>& names, const std::string& separator) {
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : separator) + n;
  return text.empty() ? "-" : text;
}

std::string joined(const std::vector<std::string>& names) { return joinedWith(names, ", "); }

const char* kindName(timing::PathCall::Kind kind) {
  switch (kind) {
    case timing::PathCall::Kind::Object: return "object";
    case timing::PathCall::Kind::Declared: return "declared";
    case timing::PathCall::Kind::Excluded: return "excluded";
  }
  return "object";
}

// "select 280, aslc_action_stop 40 (declared), aslc_hook_fault (excluded)"
std::string pathText(const std::vector<timing::PathCall>& path) {
  std::vector<std::string> calls;
  for (const timing::PathCall& c : path) {
    std::string text = c.function;
    if (c.kind != timing::PathCall::Kind::Excluded) text += " " + std::to_string(c.cycles);
    if (c.kind != timing::PathCall::Kind::Object) text += std::string(" (") + kindName(c.kind) + ")";
    if (!c.path.empty()) text += " [" + pathText(c.path) + "]";
    calls.push_back(text);
  }
  return joined(calls);
}

// [{"function", "cycles", "kind": object|declared|excluded, "path": [...]}]
Json pathJson(const std::vector<timing::PathCall>& path) {
  Json::Array calls;
  for (const timing::PathCall& c : path) {
    Json call{Json::Object{}};
    call.set("function", Json{c.function});
    call.set("cycles", Json{static_cast<double>(c.cycles)});
    call.set("kind", Json{std::string(kindName(c.kind))});
    call.set("path", pathJson(c.path));
    calls.push_back(call);
  }
  return Json{calls};
}


// The most calls runtime/src/terms.c's solve makes proving the goals
// `todo` (pool offsets, the first goal first): one per goal it meets and
// one at the end, the rest of the list proved again after each side of a
// `|` and after a `not`. Saturates at kManyCalls.
constexpr std::uint64_t kManyCalls = std::uint64_t{1} << 32;
std::uint64_t testCalls(const std::vector<codegen::Cell>& pool, std::vector<std::uint32_t>& todo, unsigned depth) {
  if (todo.empty()) return 1;
  if (depth > 256) return kManyCalls;  // deeper than any expression the checks accept
  std::uint32_t at = todo.back();
  const codegen::Cell& e = pool[at];
  auto sum = [](std::uint64_t a, std::uint64_t b) { return std::min(kManyCalls, a + b); };
  // The operands of and, or, not (true and false have none).
  std::uint32_t lhs = at + 1, rhs = e.arity == 2 ? at + 1 + pool[at + 1].size : lhs;
  todo.pop_back();
  std::uint64_t calls = 1;
  if (e.tag == codegen::kOp && e.value == codegen::kAnd) {
    todo.push_back(rhs);
    todo.push_back(lhs);
    calls = sum(calls, testCalls(pool, todo, depth + 1));
    todo.resize(todo.size() - 2);
  } else if (e.tag == codegen::kOp && e.value == codegen::kOr) {
    for (std::uint32_t side : {lhs, rhs}) {
      todo.push_back(side);
      calls = sum(calls, testCalls(pool, todo, depth + 1));
      todo.pop_back();
    }
  } else if (e.tag == codegen::kOp && e.value == codegen::kNot) {
    std::vector<std::uint32_t> inner{lhs};
    calls = sum(calls, testCalls(pool, inner, depth + 1));
    calls = sum(calls, testCalls(pool, todo, depth + 1));
  } else {
    calls = sum(calls, testCalls(pool, todo, depth + 1));
  }
  todo.push_back(at);
  return calls;
}

}  // namespace

timing::Capacities agentCapacities(const codegen::AgentModel& model) {
  // The most cells of one term: one built (at most kMaxTermCells), or a
  // pattern of the program (its first cell's size covers it).
  std::uint64_t termCells = analysis::kMaxTermCells;
  for (const codegen::Cell& cell : model.pool) termCells = std::max<std::uint64_t>(termCells, cell.size);
  // The most cells a stored argument list has: an argument takes one at least.
  std::uint64_t listCells = std::max<std::uint64_t>({model.eventCells, model.frameCells, termCells});
  for (const codegen::PredicateModel& predicate : model.predicates) listCells = std::max<std::uint64_t>(listCells, predicate.cells);
  // A clause's head: its arguments' patterns one after another.
  for (const codegen::ClauseModel& clause : model.clauses) {
    std::uint64_t cells = 0;
    for (std::uint32_t k = 0, at = clause.head.offset; k < clause.head.count && at < model.pool.size(); ++k) {
      cells += model.pool[at].size;
      at += model.pool[at].size;
    }
    listCells = std::max(listCells, cells);
  }
  // The longest text printed at once: a name, a string, or a number (its
  // buffer in runtime/src/terms.c holds 32 characters).
  std::uint64_t text = 32;
  for (const auto* names : {&model.atoms, &model.strings}) {
    for (const std::string& name : *names) text = std::max<std::uint64_t>(text, name.size());
  }
  // Every expression aslc_rt_test can be given is an operator of the pool.
  std::uint64_t tests = 1;
  for (std::uint32_t at = 0; at < model.pool.size(); ++at) {
    if (model.pool[at].tag != codegen::kOp) continue;
    std::vector<std::uint32_t> todo{at};
    tests = std::max(tests, testCalls(model.pool, todo, 0));
  }
  timing::Capacities capacities = {{timing::BoundKind::Events, model.eventCapacity},
          {timing::BoundKind::Intentions, model.intentionCapacity},
          {timing::BoundKind::Stack, model.stackCapacity},
          {timing::BoundKind::TermCells, termCells},
          {timing::BoundKind::TermCalls, 2 * termCells},
          {timing::BoundKind::Trail, kTrailEntries},
          {timing::BoundKind::Arguments, listCells},
          {timing::BoundKind::Text, text}};
  if (tests < kManyCalls) capacities[timing::BoundKind::TestCalls] = tests;
  std::uint64_t beliefs = 1, groups = 1;
  for (const codegen::PredicateModel& predicate : model.predicates) {
    beliefs = std::max<std::uint64_t>(beliefs, predicate.capacity);
    groups = std::max<std::uint64_t>(groups, predicate.groups);
  }
  capacities[timing::BoundKind::Beliefs] = beliefs;
  capacities[timing::BoundKind::Groups] = groups;
  // The annotation subset search (runtime/src/annotations.c) tries each of
  // a list's elements (16 at most: two cells each in a term of 32) for each
  // element of the pattern: 1 + 16 + ... + 16^w calls for w elements, w the
  // longest list of the pool.
  std::uint64_t longest = 0;
  for (std::uint32_t at = 0; at < model.pool.size(); ++at) {
    std::uint64_t elements = 0;
    for (std::uint32_t c = at; c < model.pool.size() && model.pool[c].tag == codegen::kCons; ++elements) {
      c = c + 1 + (c + 1 < model.pool.size() ? model.pool[c + 1].size : 0);
    }
    longest = std::max(longest, elements);
  }
  std::uint64_t subsetCalls = 0, power = 1;
  for (std::uint64_t k = 0; k <= longest && subsetCalls < kManyCalls; ++k, power *= analysis::kMaxTermCells / 2) {
    subsetCalls += power;
    if (power >= kManyCalls) subsetCalls = kManyCalls;
  }
  if (subsetCalls < kManyCalls) capacities[timing::BoundKind::SubsetCalls] = subsetCalls;
  return capacities;
}

std::map<std::string, std::uint64_t> declaredCosts(const codegen::AgentModel& model) {
  std::map<std::string, std::uint64_t> costs;
  for (const InterfaceDecl* a : codegen::actionsCalled(model)) {
    if (a->cycles) costs[codegen::actionSymbol(a->name)] = *a->cycles;
  }
  for (const InterfaceDecl* p : codegen::perceptsPolled(model)) {
    if (p->cycles) costs[codegen::perceptSymbol(p->name)] = *p->cycles;
  }
  return costs;
}

std::optional<timing::LatencyResult> agentLatency(const codegen::AgentModel& model, timing::TimingModel timingModel,
                                                  codegen::OptLevel opt, std::string& error) {
  std::string bytes;
  if (!generateCode(model, analysis::Target::Rp2040, opt, codegen::OutputKind::Object, bytes, error)) return std::nullopt;
  timing::ThumbCode code;
  if (!timing::decodeThumbObject(bytes, code, error)) return std::nullopt;
  timing::LatencyRequest request;
  request.stepFunction = codegen::entryPoints(model).at(1);
  request.model = timingModel;
  timing::Capacities capacities = agentCapacities(model);
  request.loopBound = timing::markedLoopBound(code, capacities);
  request.recursionBound = timing::markedRecursionBound(code, capacities);
  request.declaredCosts = declaredCosts(model);
  timing::LatencyResult result;
  if (!timing::computeLatency(code, request, result, error)) return std::nullopt;
  timing::StackDepth decoded, recorded;
  timing::FrameBytes decodedFrames = timing::decodedFrameBytes;
  if (!timing::worstStack(code, request.stepFunction, decodedFrames, request.recursionBound, decoded, error) ||
      !timing::worstStack(code, request.stepFunction, timing::recordedFrameBytes(code), request.recursionBound, recorded,
                          error)) {
    error = "no stack bound: " + error;
    return std::nullopt;
  }
  result.stackBytes = decoded.bytes;
  result.stackPath = decoded.path;
  result.recordedStackBytes = recorded.bytes;
  return result;
}

bool checkCycleBudgets(const analysis::Bounds& bounds, const codegen::AgentModel& model, codegen::OptLevel opt,
                       DiagnosticEngine& diags, const timing::LatencyResult* silicon) {
  if (bounds.cycleBudgets.empty()) return true;
  std::string error;
  auto latency = silicon ? std::optional<timing::LatencyResult>(*silicon)
                         : agentLatency(model, timing::TimingModel::Silicon, opt, error);
  if (!latency) {
    const analysis::Declared& first = bounds.cycleBudgets.begin()->second;
    diags.report(DiagId::AnalysisLimit, first.range, {"no latency bound to check the cycle budgets against: " + error});
    return false;
  }
  bool met = true;
  for (const timing::PhaseCycles& p : latency->phases) {
    auto budget = bounds.cycleBudgets.find(p.key);
    if (budget == bounds.cycleBudgets.end() || p.cycles <= budget->second.value) continue;
    met = false;
    diags.report(DiagId::BudgetExceeded, budget->second.range,
                 {"the " + p.key + " phase",
                  "up to " + std::to_string(p.cycles) + " cycles (" + microseconds(p.cycles) + " us at 125 MHz, silicon timing)",
                  std::to_string(budget->second.value) + " cycles"})
        .note({}, "the worst path calls " + pathText(p.path));
  }
  return met;
}

void printLatencyText(const timing::LatencyResult& latency, std::ostream& out) {
  out << "\n  latency (" << timing::modelName(latency.model) << " timing, 125 MHz)\n";
  out << "  phase                    cycles        us  calls on the worst path (their cycles)\n";
  for (const timing::PhaseCycles& p : latency.phases) {
    char line[96];
    std::snprintf(line, sizeof line, "  %-19s %11llu %9s  ", p.key.c_str(), static_cast<unsigned long long>(p.cycles),
                  microseconds(p.cycles).c_str());
    out << line << pathText(p.path) << '\n';
  }
  out << "  stack of one reasoning cycle: " << latency.stackBytes << " bytes below the caller of the step ("
      << joinedWith(latency.stackPath, " -> ") << ")\n";
  if (!latency.declared.empty()) out << "  declared (the interface's cycles): " << joined(latency.declared) << '\n';
  out << "  excluded (bodies outside the object): " << joined(latency.excluded) << '\n';
}

Json latencyJson(const timing::LatencyResult& latency) {
  Json cycles{Json::Object{}};
  cycles.set("model", Json{std::string(timing::modelName(latency.model))});
  cycles.set("clock_hz", Json{kClockHz});
  for (const timing::PhaseCycles& p : latency.phases) {
    Json phase{Json::Object{}};
    phase.set("cycles", Json{static_cast<double>(p.cycles)});
    phase.set("us", Json{static_cast<double>(p.cycles) * 1e6 / kClockHz});
    Json::Array drivers;
    for (const timing::PathCall& c : p.path) drivers.push_back(Json{c.function});
    phase.set("drivers", Json{drivers});
    phase.set("path", pathJson(p.path));
    cycles.set(p.key, phase);
  }
  Json stack{Json::Object{}};
  stack.set("bytes", Json{static_cast<double>(latency.stackBytes)});
  stack.set("recorded_bytes", Json{static_cast<double>(latency.recordedStackBytes)});
  Json::Array chain;
  for (const std::string& f : latency.stackPath) chain.push_back(Json{f});
  stack.set("path", Json{chain});
  cycles.set("stack", stack);
  for (const auto* list : {&latency.declared, &latency.excluded}) {
    Json::Array names;
    for (const std::string& e : *list) names.push_back(Json{e});
    cycles.set(list == &latency.declared ? "declared" : "excluded", Json{names});
  }
  return cycles;
}

}  // namespace aslc::driver
