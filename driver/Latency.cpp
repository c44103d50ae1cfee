#include "driver/Latency.h"

#include <algorithm>
#include <cstdio>
#include <map>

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

// The most rounds of the rule solver's search loop (runtime/src/solver.c,
// run) in one search: each round proves or retries one goal. A goal's
// search is counted as its rounds and its solutions: a conjunction
// searches its right side once per solution of its left, a belief or a
// stored group gives a solution per belief it may hold (each way its
// annotations match: 255 at most), an internal action one per solution it
// may give, and each retried clause or belief is a round. Every call and every `&` and `not` holds a node of the solver's
// stack until the search backtracks past it, so a branch of the search
// holds at most `nodes` of them: deeper recursion faults. Saturates at
// kManyCalls, also where the counting would take too long.
class SolverSteps {
 public:
  explicit SolverSteps(const codegen::AgentModel& model) : m_(model) {}

  // The most rounds, and the most solutions, of one call of a rule from compiled code.
  std::uint64_t mostSteps() {
    std::uint64_t most = 0;
    for (std::uint32_t r = 0; r < m_.rules.size(); ++r) most = std::max(most, call(r, m_.solver.nodes).rounds);
    return add(most, 1);  // the round that finds the call's own choice point: no more solutions
  }
  std::uint64_t mostSolutions() {
    std::uint64_t most = 0;
    for (std::uint32_t r = 0; r < m_.rules.size(); ++r) most = std::max(most, call(r, m_.solver.nodes).solutions);
    return most;
  }

 private:
  struct Search {
    std::uint64_t rounds = 1, solutions = 0;
  };
  static constexpr Search kTooMany{kManyCalls, kManyCalls};
  struct Deeper {  // one level of the count's own recursion, while it lasts
    unsigned& depth;
    explicit Deeper(unsigned& d) : depth(++d) {}
    ~Deeper() { --depth; }
  };
  static std::uint64_t add(std::uint64_t a, std::uint64_t b) { return std::min(kManyCalls, a + b); }
  static std::uint64_t times(std::uint64_t a, std::uint64_t b) {
    return a != 0 && b > kManyCalls / a ? kManyCalls : std::min(kManyCalls, a * b);
  }

  std::uint64_t beliefSolutions(std::uint32_t predicate) const {
    const codegen::PredicateModel& p = m_.predicates.at(predicate);
    return times(p.capacity, p.annotated ? 255 : 1);
  }

  // `nodes`: how many more nodes the branch may hold.
  Search goal(std::uint32_t at, unsigned nodes) {
    const codegen::Cell& e = m_.pool.at(at);
    if (e.tag == codegen::kBelief) {
      if (e.arity == 0) return {1, 1};
      std::uint64_t s = beliefSolutions(e.value);
      return {add(1, s), s};
    }
    if (e.tag == codegen::kCall) return call(e.value, nodes);
    if (e.tag == codegen::kAction) {
      // An internal action: a round per solution it may give (the first
      // and each retry), and the round that finds no more.
      std::uint64_t s = m_.actionSolutions.contains(at) ? m_.actionSolutions.at(at) : 1;
      return {add(1, s), s};
    }
    if (e.tag != codegen::kOp || e.value == codegen::kTrue) return {1, 1};
    if (e.value == codegen::kFalse) return {1, 0};
    std::uint32_t lhs = at + 1, rhs = lhs + m_.pool.at(lhs).size;
    bool connective = e.value == codegen::kAnd || e.value == codegen::kOr || e.value == codegen::kNot;
    if (!connective) return {1, 1};  // a relation or `=`: one solution at most
    if (e.value != codegen::kOr && nodes == 0) return {1, 0};
    Deeper deeper(depth_);
    if (depth_ > kMostDepth) return kTooMany;
    Search result;
    if (e.value == codegen::kOr) {
      Search a = goal(lhs, nodes), b = goal(rhs, nodes);
      result = {add(1, add(a.rounds, b.rounds)), add(a.solutions, b.solutions)};
    } else if (e.value == codegen::kAnd) {
      Search a = goal(lhs, nodes - 1), b = goal(rhs, nodes - 1);
      result = {add(1, add(a.rounds, times(a.solutions, b.rounds))), times(a.solutions, b.solutions)};
    } else {
      result = {add(2, goal(lhs, nodes - 1).rounds), 1};  // the `not`, its operand, and where it goes on
    }
    return result;
  }

  Search call(std::uint32_t rule, unsigned nodes) {
    if (nodes == 0) return {1, 0};  // no room for its exit: the agent stops
    if (auto it = memo_.find({rule, nodes}); it != memo_.end()) return it->second;
    Deeper deeper(depth_);
    if (depth_ > kMostDepth || memo_.size() > kMostCounted) return kTooMany;
    const codegen::RuleModel& r = m_.rules.at(rule);
    Search result{1, 0};
    for (std::uint32_t c = r.first; c < r.first + r.count; ++c) {
      const codegen::ClauseModel& clause = m_.clauses.at(c);
      // A stored group: a round for each belief it answers with.
      std::uint64_t stored = clause.storedGroup ? beliefSolutions(r.predicate) : 0;
      Search body = clause.storedGroup ? Search{stored, stored} : goal(clause.body.offset, nodes - 1);
      result.rounds = add(result.rounds, add(1, body.rounds));  // the round that retries the clause, and its body's
      result.solutions = add(result.solutions, body.solutions);
    }
    return memo_[{rule, nodes}] = result;
  }

  // Past these the count gives up: no bound (a chain of thousands of rules).
  static constexpr unsigned kMostDepth = 512;
  static constexpr std::size_t kMostCounted = 100000;
  const codegen::AgentModel& m_;
  std::map<std::pair<std::uint32_t, unsigned>, Search> memo_;
  unsigned depth_ = 0;
};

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
  // longest annotation pattern of the program.
  std::uint64_t longest = model.annotationElements;
  std::uint64_t subsetCalls = 0, power = 1;
  for (std::uint64_t k = 0; k <= longest && subsetCalls < kManyCalls; ++k, power *= analysis::kMaxTermCells / 2) {
    subsetCalls += power;
    if (power >= kManyCalls) subsetCalls = kManyCalls;
  }
  if (subsetCalls < kManyCalls) capacities[timing::BoundKind::SubsetCalls] = subsetCalls;
  if (!model.rules.empty()) {
    SolverSteps search(model);
    std::uint64_t steps = search.mostSteps(), solutions = search.mostSolutions();
    if (steps < kManyCalls) capacities[timing::BoundKind::SolverSteps] = steps;
    if (solutions < kManyCalls) capacities[timing::BoundKind::RuleSolutions] = solutions;
    capacities[timing::BoundKind::SolverNodes] = std::uint64_t{model.solver.nodes} + 1;  // the round that finds the end
    capacities[timing::BoundKind::SolverCells] = model.solver.cells;
    std::uint64_t clauses = 1;
    for (const codegen::RuleModel& r : model.rules) clauses = std::max<std::uint64_t>(clauses, r.count);
    capacities[timing::BoundKind::Clauses] = clauses;
  }
  return capacities;
}

std::map<std::string, std::uint64_t> declaredCosts(const codegen::AgentModel& model) {
  std::map<std::string, std::uint64_t> costs;
  for (const InterfaceDecl* a : codegen::actionsCalled(model)) {
    if (a->cycles) costs[codegen::actionSymbol(*a)] = *a->cycles;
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
