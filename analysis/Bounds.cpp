#include "analysis/Bounds.h"

#include <algorithm>
#include <functional>
#include <map>
#include <set>

#include "analysis/Annotations.h"
#include "analysis/BeliefBounds.h"
#include "analysis/Declarations.h"
#include "analysis/Explorer.h"
#include "analysis/IntentionStarts.h"
#include "analysis/RetryCounter.h"
#include "analysis/GoalRecursion.h"
#include "analysis/ForLoops.h"

namespace aslc::analysis {

using namespace ast;

std::string_view spelling(Target target) { return target == Target::Rp2040 ? "rp2040" : "host"; }

namespace {

std::string where(const SourceManager& sources, SourceRange range) {
  if (!range.valid()) return "";
  return " (line " + std::to_string(sources.lineColumn(range.file, range.begin).line) + ")";
}

// An edge of the goal graph: running a plan for `from` pushes a plan for
// `to` on the same intention, at `site`.
struct Edge {
  TriggerKey to;
  SourceRange site;
  std::string how;
};

// The stack grows without limit exactly when the goal graph has a cycle
// (contexts are not known, so every edge may be taken), unless the cycle
// is a goal posting itself with an argument that shrinks (GoalRecursion.h):
// its edge goes, and its frames count that many times (`recursion` becomes
// true). Tail calls to the same goal replace their frame and are no edges.
// Without a cycle, the longest path is a bound (not always reached: the
// exploration finds the exact one).
std::optional<unsigned> structuralStackDepth(const Program& program, const std::vector<PlanCode>& code,
                                             const TermWidths& widths, const ValueDomains& domains,
                                             const std::map<Signature, unsigned>& goalDepths, bool& recursion,
                                             DiagnosticEngine& diags) {
  std::map<TriggerKey, std::vector<Edge>> edges;
  for (const PlanCode& plan : code) {
    auto& out = edges[plan.trigger];
    for (const Step& step : plan.steps) {
      if (!step.event) continue;
      bool pushes = false;
      std::string how;
      switch (step.kind) {
        case StepKind::Achieve:
          pushes = !step.tailCall;
          how = "'!" + step.event->signature.name + "'";
          break;
        case StepKind::Test:
          pushes = true;
          how = "'?" + step.event->signature.name + "'";
          break;
        case StepKind::AddBelief:
        case StepKind::ReplaceBelief:
          pushes = true;
          how = "'+" + step.event->signature.name + "'";
          break;
        case StepKind::RemoveBelief:
          pushes = true;
          how = "'-" + step.event->signature.name + "'";
          break;
        default: break;
      }
      // (The removal half of `-+b` starts an intention of its own: no edge.)
      if (pushes && !program.plansFor(*step.event).empty()) {
        out.push_back({*step.event, step.range, how});
      } else if (step.kind == StepKind::Achieve) {
        // A goal without plans fails at once: its -!g plan runs here.
        TriggerKey handler{TriggerOp::Remove, TriggerType::Achieve, step.event->signature};
        if (!program.plansFor(handler).empty()) out.push_back({handler, step.range, how + " failing"});
      }
    }
    // A -!g plan runs on top of the failed plan for g.
    if (plan.trigger.op == TriggerOp::Add && plan.trigger.type == TriggerType::Achieve) {
      TriggerKey handler{TriggerOp::Remove, TriggerType::Achieve, plan.trigger.signature};
      if (!program.plansFor(handler).empty()) {
        out.push_back({handler, program.agent().plans[program.plansFor(handler).front()].trigger.range,
                       "its failure plan"});
      }
    }
  }

  std::map<TriggerKey, unsigned> rounds;  // frames of a goal that posts itself, beyond the first
  // A declared depth: its rounds, enforced at run time; its own posts and
  // its failure plan's are no edges then.
  for (const auto& [sig, depth] : goalDepths) {
    TriggerKey goal{TriggerOp::Add, TriggerType::Achieve, sig};
    TriggerKey failure{TriggerOp::Remove, TriggerType::Achieve, sig};
    for (const TriggerKey& from : {goal, failure}) {
      auto it = edges.find(from);
      if (it != edges.end()) std::erase_if(it->second, [&](const Edge& e) { return e.to == goal; });
    }
    rounds[goal] = depth - 1;
    recursion = true;
  }
  for (auto& [from, out] : edges) {
    if (rounds.contains(from)) continue;
    auto self = [&](const Edge& e) { return e.to == from; };
    if (std::none_of(out.begin(), out.end(), self)) continue;
    if (auto frames = recursionFrames(program, code, widths, domains, from)) {
      std::erase_if(out, self);
      rounds[from] = *frames - 1;
      recursion = true;
    }
  }

  // A goal that its failure plan posts again, until a belief counter stops
  // it (RetryCounter.h): each retry is a round, its failed frame and the
  // failure plan's, as for a goal that posts itself.
  for (auto& [from, out] : edges) {
    if (from.op != TriggerOp::Remove || from.type != TriggerType::Achieve) continue;
    TriggerKey goal{TriggerOp::Add, TriggerType::Achieve, from.signature};
    auto retry = [&](const Edge& e) { return e.to == goal; };
    if (rounds.contains(goal) || std::none_of(out.begin(), out.end(), retry)) continue;
    if (auto retries = counterRetries(program, code, goal)) {
      std::erase_if(out, retry);
      rounds[goal] = *retries;
      recursion = true;
    }
  }

  // Peel off plans whose callees are all done, deepest first; what is left
  // lies on a cycle or leads into one. Iterative: a generated chain of
  // 30,000 subgoals must not overflow the stack.
  std::vector<TriggerKey> nodes;
  std::map<TriggerKey, std::size_t> index;
  auto node = [&](const TriggerKey& key) {
    auto [it, inserted] = index.emplace(key, nodes.size());
    if (inserted) nodes.push_back(key);
    return it->second;
  };
  for (const PlanCode& plan : code) node(plan.trigger);
  for (const auto& [from, out] : edges) {
    node(from);
    for (const Edge& e : out) node(e.to);
  }
  std::vector<std::vector<std::size_t>> callers(nodes.size());
  std::vector<std::size_t> pending(nodes.size(), 0);
  for (const auto& [from, out] : edges) {
    for (const Edge& e : out) {
      callers[index[e.to]].push_back(index[from]);
      ++pending[index[from]];
    }
  }
  std::vector<unsigned> frames(nodes.size(), 0);
  std::vector<std::size_t> ready;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (pending[i] == 0) ready.push_back(i);
  }
  std::size_t done = 0;
  while (!ready.empty()) {
    std::size_t i = ready.back();
    ready.pop_back();
    ++done;
    // A plan's frame, its deepest callee, and a failure plan on top of
    // everything that failed.
    unsigned callee = 0;
    unsigned handler = 0;
    for (const Edge& e : edges[nodes[i]]) {
      bool isHandler = e.to.op == TriggerOp::Remove && e.to.type == TriggerType::Achieve &&
                       e.to.signature == nodes[i].signature;
      unsigned& slot = isHandler ? handler : callee;
      slot = std::max(slot, frames[index[e.to]]);
    }
    // A goal that posts itself: each round below the deepest is a frame,
    // and a failure plan may stand on top of each (a failed -!g plan fails
    // the round below, whose own -!g plan then runs on top of it all).
    auto extra = rounds.find(nodes[i]);
    frames[i] = 1 + callee + handler + (extra == rounds.end() ? 0 : extra->second * (1 + handler));
    for (std::size_t caller : callers[i]) {
      if (--pending[caller] == 0) ready.push_back(caller);
    }
  }
  if (done < nodes.size()) {
    // Walk from a node left over along edges to left-over nodes until one
    // repeats: that is a cycle.
    std::size_t at = 0;
    while (pending[at] == 0) ++at;
    std::vector<std::size_t> walk;
    std::vector<const Edge*> taken;
    std::map<std::size_t, std::size_t> seenAt;
    while (!seenAt.contains(at)) {
      seenAt[at] = walk.size();
      walk.push_back(at);
      for (const Edge& e : edges[nodes[at]]) {
        if (pending[index[e.to]] != 0) {
          taken.push_back(&e);
          at = index[e.to];
          break;
        }
      }
    }
    std::size_t start = seenAt[at];
    const Edge* closing = taken.back();
    auto report = diags.report(DiagId::UnboundedStack, closing->site,
                               {"'" + closing->to.str() + "' can run again before its plan ends, through " + closing->how});
    for (std::size_t k = start; k + 1 < walk.size(); ++k) {
      report.note(taken[k]->site, "'" + nodes[walk[k]].str() + "' pushes '" + taken[k]->to.str() + "' here, with " + taken[k]->how);
    }
    for (std::size_t k = start; k < walk.size() && k < taken.size(); ++k) {
      const TriggerKey& here = nodes[walk[k]];
      if (here.op == TriggerOp::Remove && here.type == TriggerType::Achieve && taken[k]->to.signature == here.signature &&
          taken[k]->to.op == TriggerOp::Add) {
        report.note({}, "a goal that its failure plan posts again is bounded when a belief counter stops the retries: "
                        "its first plan, '+!g : b(N) & N >= L', cannot fail, and every other plan reads b(N) and starts "
                        "with '-+b(N + c)'; or declare the most frames of it one intention holds: '{ depth(" +
                            here.signature.str() + ", N) }'");
        break;
      }
    }
    report.note({}, "only a '!g' that is the last formula of a plan for the same goal runs in constant stack, if it binds none of the plan's unbound trigger variables; a goal that posts itself with a proper part of a ground trigger argument (a list's tail), or with 'N - c' under a context 'N > L', stacks as many frames as that allows");
    return std::nullopt;
  }
  unsigned deepest = 0;
  for (unsigned f : frames) deepest = std::max(deepest, f);
  return deepest;
}

// The percepts the agent polls: those it reads (contexts, rules, ?g) or has
// plans for. A percept it never looks at cannot change what it does, so it
// costs neither a belief slot nor a poll.
std::vector<Signature> perceptsOf(const Program& program) {
  std::set<Signature> seen;
  for (const auto& [sig, _] : program.inventory().beliefsRead) seen.insert(sig);
  for (const auto& [key, _] : program.plansByTrigger()) {
    if (key.type == TriggerType::Belief && key.op != TriggerOp::GoalState) seen.insert(key.signature);
  }
  // Without an interface there is no environment (as Jason runs an agent
  // without one): nothing changes a belief from outside.
  std::vector<Signature> percepts;
  if (const Interface* interface = program.interface()) {
    // Declaration order, so the poll order follows the interface file.
    for (const InterfaceDecl& d : interface->decls()) {
      Signature sig{d.name, d.params.size()};
      if (d.kind == InterfaceDecl::Kind::Percept && seen.count(sig)) percepts.push_back(sig);
    }
  }
  return percepts;
}

std::string originList(const std::vector<std::size_t>& ids, const std::vector<Origin>& origins) {
  std::map<std::string, unsigned> counts;
  for (std::size_t id : ids) ++counts[origins[id].what];
  std::string out;
  for (const auto& [what, n] : counts) out += (out.empty() ? "" : ", ") + (n > 1 ? std::to_string(n) + " x " : "") + what;
  return out;
}

// More intentions started than this, counted one by one, is no bound: the
// runtime numbers intentions with 16 bits.
constexpr std::uint64_t kMostCountedIntentions = 0xFFFF;

// What made the exploration stop, after "the bounds analysis".
std::string whyStopped(const Exploration& x, const ExplorationLimits& limits) {
  std::string limit = std::to_string(limits.maxMeasure);
  switch (x.overflow) {
    case Exploration::Overflow::Intentions: return "found a run with more than " + limit + " intentions at once, more than it explores";
    case Exploration::Overflow::Events: return "found a run that queues more than " + limit + " events, more than it explores";
    default:
      if (x.storedBytes >= limits.maxStoredBytes) {
        return "explored " + std::to_string(x.states) + " states of the reasoning cycle, " +
               std::to_string(limits.maxStoredBytes >> 20) + " MB of them, without finishing";
      }
      return "explored " + std::to_string(limits.maxStates) + " states of the reasoning cycle without finishing";
  }
}

// The coarse bounds when the exploration gives up: every intention the
// agent can start, alive at once (IntentionStarts.h).
void countStarts(Bounds& b, const IntentionStarts& starts, const SourceManager& sources) {
  b.coarse = true;
  b.intentions = static_cast<unsigned>(*starts.total);
  b.events = static_cast<unsigned>(starts.events);
  b.stackDrivers = {"longest chain of subgoals"};
  for (const IntentionStart& start : starts.starts) {
    std::string times = start.count > 1 ? std::to_string(start.count) + " x " : "";
    b.intentionDrivers.push_back(times + start.what + where(sources, start.range));
  }
  if (starts.events < *starts.total) {
    b.eventDrivers = {"initial events (a cycle takes one event and posts at most one)"};
  } else {
    b.eventDrivers = b.intentionDrivers;
  }
}

void reportCoarseBounds(const Exploration& x, const ExplorationLimits& limits, const IntentionStarts& starts,
                        DiagnosticEngine& diags) {
  auto report = diags.report(DiagId::CoarseBounds, {}, {whyStopped(x, limits), std::to_string(*starts.total), std::to_string(starts.events)});
  report.note({}, "possible races between intentions are not looked for");
  for (const IntentionStart& start : starts.starts) {
    report.note(start.range, "starts " + std::to_string(start.count) + " intention(s): " + start.what);
  }
}

void reportOverflow(const Exploration& x, const std::vector<Origin>& origins, const ExplorationLimits& limits,
                    const IntentionStarts& starts, DiagnosticEngine& diags) {
  auto notes = [&](DiagnosticEngine::Builder& report, const std::vector<std::size_t>& ids, const char* what) {
    std::map<std::size_t, unsigned> counts;
    for (std::size_t id : ids) ++counts[id];
    for (const auto& [id, n] : counts) {
      report.note(origins[id].range, std::to_string(n) + " " + what + " started by " + origins[id].what + " here");
    }
  };
  std::string limit = std::to_string(limits.maxMeasure);
  switch (x.overflow) {
    case Exploration::Overflow::Intentions: {
      std::size_t first = x.intentionOrigins.empty() ? 0 : x.intentionOrigins.front();
      auto report = diags.report(DiagId::UnboundedIntentions, origins.empty() ? SourceRange{} : origins[first].range,
                                 {"some run has more than " + limit + " at once (" + originList(x.intentionOrigins, origins) + ")"});
      notes(report, x.intentionOrigins, "intention(s)");
      break;
    }
    case Exploration::Overflow::Events: {
      std::size_t first = x.eventOrigins.empty() ? 0 : x.eventOrigins.front();
      auto report = diags.report(DiagId::UnboundedEvents, origins.empty() ? SourceRange{} : origins[first].range,
                                 {"some run queues more than " + limit + " (" + originList(x.eventOrigins, origins) + ")"});
      notes(report, x.eventOrigins, "event(s)");
      break;
    }
    case Exploration::Overflow::Stack:
      diags.report(DiagId::UnboundedStack, {}, {"some run stacks more than " + limit + " plans on one intention"});
      break;
    case Exploration::Overflow::States: {
      auto report = diags.report(DiagId::AnalysisLimit, {},
                                 {"the bounds analysis " + whyStopped(x, limits) + "; the bounds are unknown"});
      if (starts.uncounted) {
        report.note(starts.uncounted->range, "nor can it count the intentions the agent starts: " +
                                                 starts.uncounted->what + " here can run without limit: " + starts.why);
      }
      break;
    }
    case Exploration::Overflow::None: break;
  }
}

void reportRaces(const Exploration& x, const std::vector<Origin>& origins, const Program& program,
                 DiagnosticEngine& diags) {
  for (const Race& race : x.races) {
    const Plan& reading = program.agent().plans[race.readingPlan];
    SourceRange at = reading.context ? reading.context->range : reading.trigger.range;
    const Origin& actor = origins[race.actor];
    const Origin& reader = origins[race.reader];
    auto report = diags.report(DiagId::PossibleRace, at,
                               {"the intention started by " + actor.what + " can act while this context, of the plan for " +
                                reader.what + ", reads '" + race.belief.str() + "'"});
    report.note(actor.range, "the intention that acts is started here");
    report.note(reader.range, "the event whose plan reads '" + race.belief.str() + "' is posted here");
  }
}

// The structures of the runtime's layout (storage:: in Bounds.h).
void sizeMemory(Bounds& b) {
  using namespace storage;
  b.ram.push_back({"agent state", 1, kStateBytes, 0});
  b.ram.push_back({"event queue", b.events, eventSlotBytes(b.eventCells), 0});
  b.ram.push_back({"intentions", b.intentions, intentionSlotBytes(b.stackDepth, b.frameCells), runQueueBytes(b.intentions)});
  if (b.waits) b.ram.push_back({"wake times", b.intentions, waitBytes(b.eventWaits), 0});
  if (!b.solver.empty()) {
    b.ram.push_back({"rule solver", 1, solverBytes(b.solver.cells, b.solver.nodes, b.solver.choices), 0});
  }
  for (const BeliefBound& belief : b.beliefs) {
    if (belief.count == 0) continue;
    b.ram.push_back({"beliefs " + belief.signature.str(), belief.count, beliefSlotBytes(belief.cellsEach),
                     kBeliefCountBytes + belief.groups * kBeliefGroupBytes});
  }
  b.ramBytes = 0;
  for (const StructureSize& s : b.ram) b.ramBytes += s.bytes();
}

void checkBudgets(const Bounds& b, const Declarations& declarations, DiagnosticEngine& diags) {
  auto check = [&](const char* name, std::uint64_t value, const char* what) {
    auto it = declarations.budgets.find(name);
    if (it == declarations.budgets.end() || value <= it->second.value) return;
    diags.report(DiagId::BudgetExceeded, it->second.range,
                 {std::string("the agent"), std::to_string(value) + " " + what, std::to_string(it->second.value)});
  };
  check("ram_bytes", b.ramBytes, "bytes of RAM");
  check("intentions", b.intentions, "intentions");
  check("events", b.events, "queued events");
  check("stack_depth", b.stackDepth, "frames on an intention stack");
  check("beliefs", b.beliefsTotal, "beliefs");
}

}  // namespace

Bounds computeBounds(const Program& program, Target target, const SourceManager& sources, DiagnosticEngine& diags) {
  Bounds b;
  b.target = target;
  b.complete = true;
  Declarations declarations = collectDeclarations(program, diags);
  b.cycleBudgets = declarations.cycleBudgets;
  std::vector<Signature> percepts = perceptsOf(program);
  ValueDomains domains(program, percepts, sources);

  Explorer explorer(program, sources, percepts);
  const std::vector<PlanCode>& code = explorer.plans();
  TermFlows flows = collectTermFlows(program.agent(), program.interface());
  // How many beliefs each predicate holds needs no widths (the cells each
  // takes come below): a .findall's result is sized from it, and the
  // exploration posts an .abolish's events for it.
  bool counted = true;
  std::vector<BeliefBound> held = boundBeliefs(program, declarations, percepts, domains, nullptr, nullptr, counted);
  TermWidths widths = computeTermWidths(program, flows, percepts, diags, b.complete, &held);
  for (const PlanCode& plan : code) {
    b.waits = b.waits || std::any_of(plan.steps.begin(), plan.steps.end(), [](const Step& s) { return s.waits; });
    b.eventWaits = b.eventWaits || std::any_of(plan.steps.begin(), plan.steps.end(),
                                               [](const Step& s) { return s.waits && s.event; });
  }
  for (const PlanCode& plan : code) {
    // Terms are built on the C stack while a formula runs; a frame keeps
    // only its variables.
    b.frameCells = std::max(b.frameCells, widths.frames[plan.planIndex].cells);
    for (const Step& step : plan.steps) {
      if (step.event && step.kind != StepKind::Branch) {
        b.eventCells = std::max(b.eventCells, widths.argumentCells(*step.formula->term, plan.planIndex));
      }
    }
  }
  // Events also come from initial beliefs and percepts: their arguments too.
  for (const InitialGoal& g : program.agent().initialGoals) b.eventCells = std::max(b.eventCells, widths.argumentCells(*g.literal, std::nullopt));
  for (const Belief& belief : program.agent().beliefs) b.eventCells = std::max(b.eventCells, widths.argumentCells(*belief.literal, std::nullopt));
  for (const Signature& p : percepts) b.eventCells = std::max(b.eventCells, static_cast<unsigned>(p.arity));
  std::vector<unsigned> clauseCells;
  for (const FrameLayout& clause : widths.clauses) clauseCells.push_back(clause.cells);
  b.ruleDepths = computeRuleDepths(program, flows, widths, declarations, diags);
  b.librarySolutions = librarySolutions(program, widths.frames, widths.clauses, domains, diags, b.complete);
  b.solver = solverSize(program, clauseCells, b.ruleDepths);

  ExplorationLimits limits;
  for (const BeliefBound& belief : held) limits.beliefCounts[belief.signature] = belief.count;
  auto eventsBudget = declarations.budgets.find("events");
  // Plans that react to percepts: the environment may change a percept in
  // every cycle, and only one event is handled per cycle.
  std::vector<std::size_t> perceptPlans;
  for (const Signature& p : percepts) {
    for (auto op : {TriggerOp::Add, TriggerOp::Remove}) {
      for (std::size_t plan : program.plansFor({op, TriggerType::Belief, p})) perceptPlans.push_back(plan);
    }
  }
  bool recursion = false;
  // A depth declared for a goal with no rules of its name (else it is the
  // rules', RuleDepths.h).
  auto hasRules = [&](const Signature& sig) {
    const auto& rules = program.agent().rules;
    return std::any_of(rules.begin(), rules.end(), [&](const Rule& r) { return signatureOf(*r.head) == sig; });
  };
  for (const auto& [sig, declared] : declarations.depths) {
    if (program.plansFor({TriggerOp::Add, TriggerType::Achieve, sig}).empty() || hasRules(sig)) continue;
    b.goalDepths[sig] = declared.value;
    limits.limitedGoals.insert({TriggerOp::Add, TriggerType::Achieve, sig});
  }
  std::optional<unsigned> structuralDepth =
      structuralStackDepth(program, code, widths, domains, b.goalDepths, recursion, diags);
  for (const PlanCode& plan : code) {
    if (plan.steps.size() >= 0xFFF0) {
      diags.report(DiagId::AnalysisLimit, program.agent().plans[plan.planIndex].trigger.range,
                   {"this plan has more than 65,000 steps, more than the bounds analysis handles"});
      structuralDepth.reset();
      break;
    }
  }
  if (!structuralDepth) b.complete = false;
  // A copy: GCC 12 sees the optional as maybe uninitialized in the fallbacks.
  const unsigned longestChain = structuralDepth ? *structuralDepth : 0;

  auto intentionsBudget = declarations.budgets.find("intentions");
  // Only percept plans make the event budget a capacity; otherwise it is a
  // limit the exact bound is checked against.
  if (!perceptPlans.empty() && eventsBudget != declarations.budgets.end()) {
    limits.eventCapacity = eventsBudget->second.value;
  }
  if (!perceptPlans.empty()) {
    // Percept events come at the environment's pace: only declared
    // capacities, enforced by the generated code, bound the queue and the
    // intentions those events start.
    bool declared = limits.eventCapacity && intentionsBudget != declarations.budgets.end();
    if (!declared) {
      b.complete = false;
      std::sort(perceptPlans.begin(), perceptPlans.end());
      const Plan& first = program.agent().plans[perceptPlans.front()];
      auto report = diags.report(DiagId::UnboundedEvents, first.trigger.range,
                                 {"the environment may change a percept in every cycle, and plans react to " +
                                  std::to_string(perceptPlans.size()) + " percept event(s), but only one event is handled per cycle"});
      for (std::size_t k = 1; k < perceptPlans.size(); ++k) {
        report.note(program.agent().plans[perceptPlans[k]].trigger.range, "this plan reacts to a percept too");
      }
      report.note({}, "declare capacities, '{ budget(events, N) }' and '{ budget(intentions, M) }' in the agent or "
                      "'budget events(N).' and 'budget intentions(M).' in an interface file: the generated code then "
                      "stops the agent with a fault when one is full");
    } else if (structuralDepth) {
      b.events = *limits.eventCapacity;
      b.intentions = intentionsBudget->second.value;
      b.stackDepth = longestChain;
      b.eventDrivers = {"declared capacity (percept events)"};
      b.intentionDrivers = {"declared capacity (percept events)"};
      b.stackDrivers = {"longest chain of subgoals"};
    }
  } else if (structuralDepth) {
    // Without `!!` (or `-+` removals that start intentions) no intention
    // starts after the initial events, and each intention waits for at
    // most one event: a bound that needs no exploration.
    bool spawns = false;
    for (const PlanCode& plan : code) {
      for (const Step& step : plan.steps) {
        spawns |= startsIntention(program, step);
      }
    }
    unsigned initialEvents = static_cast<unsigned>(program.agent().initialGoals.size());
    for (const Belief& belief : program.agent().beliefs) {
      auto sig = signatureOf(*belief.literal);
      if (sig && !program.plansFor({TriggerOp::Add, TriggerType::Belief, *sig}).empty()) ++initialEvents;
    }
    auto fallBack = [&]() {
      b.stackDepth = longestChain;
      b.intentions = b.events = initialEvents;
      b.stackDrivers = {"longest chain of subgoals"};
      b.intentionDrivers = b.eventDrivers = {"initial goals and beliefs"};
    };
    limits.maxStack = longestChain;
    limits.deeperIsInfeasible = recursion;
    Exploration x;
    if (longestChain > limits.maxMeasure && !spawns) {
      x.overflow = Exploration::Overflow::States;  // too deep to explore: fall back
    } else {
      x = explorer.run(limits);
    }
    const std::vector<Origin>& origins = explorer.origins();
    b.statesExplored = x.states;
    // Without spawns, no run holds more intentions or events than there are
    // initial events: where those alone pass the exploration's limit (10,000
    // initial goals), they are the bound, as when it is too deep to explore.
    bool initialOverflow = (x.overflow == Exploration::Overflow::Intentions || x.overflow == Exploration::Overflow::Events) &&
                           initialEvents > limits.maxMeasure;
    bool gaveUp = x.overflow == Exploration::Overflow::States || x.overflow == Exploration::Overflow::Intentions ||
                  x.overflow == Exploration::Overflow::Events;
    IntentionStarts starts;
    if (gaveUp && spawns) starts = countIntentionStarts(program, code);
    if ((x.overflow == Exploration::Overflow::States || initialOverflow) && !spawns) {
      fallBack();
    } else if (gaveUp && spawns && starts.total && *starts.total <= kMostCountedIntentions) {
      b.stackDepth = longestChain;
      countStarts(b, starts, sources);
      reportCoarseBounds(x, limits, starts, diags);
    } else if (x.overflow != Exploration::Overflow::None) {
      b.complete = false;
      reportOverflow(x, origins, limits, starts, diags);
    } else {
      b.stackDepth = x.stackDepth;
      b.intentions = x.intentions;
      b.events = x.events;
      for (std::size_t plan : x.deepestStack) {
        const Plan& p = program.agent().plans[plan];
        b.stackDrivers.push_back(keyOf(p.trigger)->str() + where(sources, p.range));
      }
      for (std::size_t id : x.intentionOrigins) {
        b.intentionDrivers.push_back(origins[id].what + where(sources, origins[id].range));
      }
      for (std::size_t id : x.eventOrigins) b.eventDrivers.push_back(origins[id].what + where(sources, origins[id].range));
      reportRaces(x, origins, program, diags);
    }
  }

  b.beliefs = boundBeliefs(program, declarations, percepts, domains, &widths, &diags, b.complete);
  BeliefOrder order = beliefOrder(program.agent());
  for (BeliefBound& belief : b.beliefs) {
    b.beliefsTotal += belief.count;
    auto groups = order.groups.find(belief.signature);
    if (groups != order.groups.end() && belief.count > 0) belief.groups = groups->second;
  }
  // A belief event of an annotated predicate carries the belief's cells.
  for (const auto& [sig, cells] : storedAnnotations(program.agent())) {
    for (const BeliefBound& belief : b.beliefs) {
      if (belief.signature == sig) b.eventCells = std::max(b.eventCells, belief.cellsEach);
    }
  }
  // A frame also keeps the solutions of its plan's `for` loops, which the
  // belief bounds bound, and a cell per `.count(Q)` of its body.
  for (const PlanCode& plan : code) {
    std::size_t cells = widths.frames[plan.planIndex].cells + countCalls(program.agent().plans[plan.planIndex]).size();
    for (const ForLoop& loop : forLoops(program.agent().plans[plan.planIndex], widths.frames[plan.planIndex], program,
                                        b.beliefs, b.librarySolutions)) {
      cells += loop.cells();
    }
    b.frameCells = std::max(b.frameCells, static_cast<unsigned>(cells));
  }
  b.frames = std::move(widths.frames);
  b.clauses = std::move(widths.clauses);
  sizeMemory(b);
  if (b.complete) checkBudgets(b, declarations, diags);
  return b;
}

}  // namespace aslc::analysis
