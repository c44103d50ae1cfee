#include "analysis/IntentionStarts.h"

#include <algorithm>
#include <limits>
#include <map>
#include <set>

namespace aslc::analysis {

namespace {

using ast::TriggerOp;
using ast::TriggerType;

// Counts saturate at "unbounded"; anything past kLarge is as good as that.
constexpr std::uint64_t kUnbounded = std::numeric_limits<std::uint64_t>::max();
constexpr std::uint64_t kLarge = std::uint64_t{1} << 40;

std::uint64_t add(std::uint64_t a, std::uint64_t b) { return a > kLarge || b > kLarge ? kUnbounded : a + b; }
std::uint64_t times(std::uint64_t a, std::uint64_t b) {
  if (a == 0 || b == 0) return 0;
  return a > kLarge / b ? kUnbounded : a * b;
}

// Steps inside a loop run any number of times per run of their plan. Loops
// are structured: a jump back to a test closes one.
std::vector<bool> stepsInLoops(const PlanCode& plan) {
  std::vector<bool> inLoop(plan.steps.size(), false);
  for (std::size_t pc = 0; pc < plan.steps.size(); ++pc) {
    const Step& step = plan.steps[pc];
    if (step.kind != StepKind::Jump || step.targets.front() > pc) continue;
    for (std::size_t k = step.targets.front(); k <= pc; ++k) inLoop[k] = true;
  }
  return inLoop;
}

struct Graph {
  std::map<TriggerKey, std::size_t> ids;
  std::vector<TriggerKey> keys;
  std::vector<std::vector<std::size_t>> plans;              // key -> plans (indices into code)
  std::vector<std::map<std::size_t, std::uint64_t>> posts;  // key -> key -> most posts per event
  std::vector<std::uint64_t> starts;                        // key -> most intentions one event's plan starts
  std::vector<std::uint64_t> initial;                       // key -> initial events

  std::size_t id(const TriggerKey& key) {
    auto [it, inserted] = ids.emplace(key, keys.size());
    if (inserted) {
      keys.push_back(key);
      plans.emplace_back();
      posts.emplace_back();
      starts.push_back(0);
      initial.push_back(0);
    }
    return it->second;
  }
  bool hasPlans(const TriggerKey& key) const {
    auto it = ids.find(key);
    return it != ids.end() && !plans[it->second].empty();
  }
};

TriggerKey removalOf(const Step& step) { return {TriggerOp::Remove, TriggerType::Belief, step.event->signature}; }
TriggerKey failureOf(const TriggerKey& goal) { return {TriggerOp::Remove, TriggerType::Achieve, goal.signature}; }


// Events posted on the intention that posts them: their plans run above
// other frames.
std::set<TriggerKey> postedInside(const std::vector<PlanCode>& code) {
  std::set<TriggerKey> inside;
  for (const PlanCode& plan : code) {
    for (const Step& step : plan.steps) {
      bool internal = step.kind == StepKind::Achieve || step.kind == StepKind::Test || step.kind == StepKind::AddBelief ||
                      step.kind == StepKind::RemoveBelief || step.kind == StepKind::ReplaceBelief;
      if (internal && step.event) inside.insert(*step.event);
    }
  }
  return inside;
}

// Is the step the plan's last (past it only jumps forward to the end)?
bool lastStep(const PlanCode& plan, std::size_t pc) {
  std::size_t next = pc + 1;
  while (next < plan.steps.size() && plan.steps[next].kind == StepKind::Jump && plan.steps[next].targets.front() > next) {
    next = plan.steps[next].targets.front();
  }
  return next >= plan.steps.size();
}

}  // namespace

bool startsIntention(const Program& program, const Step& step) {
  if (step.kind == StepKind::Abolish) return !program.plansFor(*step.event).empty();
  return step.kind == StepKind::AchieveAsync ||
         (step.kind == StepKind::ReplaceBelief && !program.plansFor(removalOf(step)).empty());
}

IntentionStarts countIntentionStarts(const Program& program, const std::vector<PlanCode>& code) {
  Graph graph;
  for (std::size_t p = 0; p < code.size(); ++p) graph.plans[graph.id(code[p].trigger)].push_back(p);
  IntentionStarts result;
  const ast::Agent& agent = program.agent();
  for (const ast::Belief& belief : agent.beliefs) {
    auto sig = signatureOf(*belief.literal);
    if (!sig || !graph.hasPlans({TriggerOp::Add, TriggerType::Belief, *sig})) continue;
    ++graph.initial[graph.id({TriggerOp::Add, TriggerType::Belief, *sig})];
    result.starts.push_back({belief.range, "initial belief " + sig->str(), 1});
  }
  for (const ast::InitialGoal& goal : agent.initialGoals) {
    auto sig = signatureOf(*goal.literal);
    if (!sig) continue;
    ++graph.initial[graph.id({TriggerOp::Add, TriggerType::Achieve, *sig})];
    result.starts.push_back({goal.range, "initial goal !" + sig->name, 1});
  }

  // Per event of a key, one of its plans runs: the most any one of them
  // posts of each key, and starts.
  std::vector<std::vector<bool>> loops;
  for (const PlanCode& plan : code) loops.push_back(stepsInLoops(plan));
  // A plan for an event that only ever starts an intention runs at the
  // bottom of its stack (and so does its -!g plan, which drops everything
  // below it when it ends): a `!!g` as its last formula ends the intention
  // as it starts the next one, and starts no more intentions than there
  // were (the maze agent's `!!make_decision`).
  std::set<TriggerKey> inside = postedInside(code);
  auto handsOver = [&](const PlanCode& plan, std::size_t pc) {
    TriggerKey bottom = plan.trigger;
    if (bottom.op == TriggerOp::Remove && bottom.type == TriggerType::Achieve) bottom.op = TriggerOp::Add;
    return plan.steps[pc].kind == StepKind::AchieveAsync && lastStep(plan, pc) && !inside.contains(bottom) &&
           !inside.contains(plan.trigger);
  };
  for (std::size_t p = 0; p < code.size(); ++p) {
    std::map<std::size_t, std::uint64_t> posted;
    std::uint64_t started = 0;
    for (std::size_t pc = 0; pc < code[p].steps.size(); ++pc) {
      const Step& step = code[p].steps[pc];
      if (!step.event || step.kind == StepKind::Branch) continue;
      // An .abolish posts as many events as beliefs match: not counted here.
      std::uint64_t each = loops[p][pc] || step.kind == StepKind::Abolish ? kUnbounded : 1;
      posted[graph.id(*step.event)] = add(posted[graph.id(*step.event)], each);
      if (step.kind == StepKind::ReplaceBelief && graph.hasPlans(removalOf(step))) {
        posted[graph.id(removalOf(step))] = add(posted[graph.id(removalOf(step))], each);
      }
      if (startsIntention(program, step) && !handsOver(code[p], pc)) started = add(started, each);
    }
    std::size_t from = graph.id(code[p].trigger);
    for (const auto& [to, n] : posted) graph.posts[from][to] = std::max(graph.posts[from][to], n);
    graph.starts[from] = std::max(graph.starts[from], started);
  }
  // A goal fails at most once per time it is posted: its -!g plan runs once.
  for (std::size_t k = 0; k < graph.keys.size(); ++k) {
    const TriggerKey key = graph.keys[k];  // a copy: id() may grow keys
    if (key.op == TriggerOp::Add && key.type == TriggerType::Achieve && graph.hasPlans(failureOf(key))) {
      std::size_t failure = graph.id(failureOf(key));
      graph.posts[k][failure] = std::max<std::uint64_t>(graph.posts[k][failure], 1);
    }
  }

  // Most events of each key in a run, in topological order from the initial
  // events (Kahn); keys on a cycle (a recursion) and below it stay unknown.
  std::size_t n = graph.keys.size();
  std::vector<bool> reached(n, false);
  std::vector<std::size_t> work;
  for (std::size_t k = 0; k < n; ++k) {
    if (graph.initial[k] > 0) {
      reached[k] = true;
      work.push_back(k);
    }
  }
  while (!work.empty()) {
    std::size_t k = work.back();
    work.pop_back();
    for (const auto& [to, count] : graph.posts[k]) {
      if (count > 0 && !reached[to]) {
        reached[to] = true;
        work.push_back(to);
      }
    }
  }
  std::vector<std::size_t> waiting(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    if (!reached[k]) continue;
    for (const auto& [to, count] : graph.posts[k]) waiting[to] += count > 0 && to != k ? 1 : 0;
  }
  std::vector<std::uint64_t> events(n, 0);
  std::vector<bool> known(n, false);
  for (std::size_t k = 0; k < n; ++k) {
    events[k] = graph.initial[k];
    // A key that posts itself is a recursion: never known.
    bool selfPost = graph.posts[k].count(k) && graph.posts[k].at(k) > 0;
    if (reached[k] && waiting[k] == 0 && !selfPost) work.push_back(k);
  }
  while (!work.empty()) {
    std::size_t k = work.back();
    work.pop_back();
    known[k] = true;
    for (const auto& [to, count] : graph.posts[k]) {
      if (count == 0 || to == k) continue;
      events[to] = add(events[to], times(events[k], count));
      bool selfPost = graph.posts[to].count(to) && graph.posts[to].at(to) > 0;
      if (--waiting[to] == 0 && !selfPost) work.push_back(to);
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (reached[k] && !known[k]) events[k] = kUnbounded;
  }

  std::uint64_t total = 0;
  for (const IntentionStart& start : result.starts) total = add(total, start.count);
  for (std::size_t k = 0; k < n; ++k) total = add(total, times(events[k], graph.starts[k]));
  // Each start, for people: the most times it runs.
  for (std::size_t p = 0; p < code.size(); ++p) {
    std::uint64_t runs = events[graph.id(code[p].trigger)];
    for (std::size_t pc = 0; pc < code[p].steps.size(); ++pc) {
      const Step& step = code[p].steps[pc];
      if (!step.event || !startsIntention(program, step) || handsOver(code[p], pc) || runs == 0) continue;
      bool abolish = step.kind == StepKind::Abolish;
      std::string what = (step.kind == StepKind::AchieveAsync ? "!!" : abolish ? ".abolish " : "-+") + step.event->signature.name;
      IntentionStart start{step.range, what, loops[p][pc] || abolish ? kUnbounded : runs};
      if (start.count == kUnbounded && !result.uncounted) {
        result.uncounted = start;
        result.why = abolish        ? "it removes as many beliefs as match, each starting an intention"
                     : loops[p][pc] ? "it is inside a loop, which may run any number of times"
                                    : "the plan it is in, for '" + code[p].trigger.str() +
                                          "', may run any number of times: a recursion, or a loop, posts its event";
      }
      result.starts.push_back(start);
    }
  }
  if (total != kUnbounded) result.total = total;
  std::uint64_t initialEvents = 0;
  bool postsTwice = false;
  for (std::size_t k = 0; k < n; ++k) initialEvents += graph.initial[k];
  for (const PlanCode& plan : code) {
    for (const Step& step : plan.steps) {
      postsTwice |= step.kind == StepKind::ReplaceBelief && graph.hasPlans(removalOf(step));
      postsTwice |= step.kind == StepKind::Abolish && graph.hasPlans(*step.event);
    }
  }
  result.events = postsTwice ? total : std::max<std::uint64_t>(initialEvents, 1);
  return result;
}

}  // namespace aslc::analysis
