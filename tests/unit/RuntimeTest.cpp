// The agent runtime (runtime/src) on its own: unification, relations and
// arithmetic, printing, the belief base and the reasoning cycle.
//
// The test stands in for the generated code: it defines the hooks and the
// agent's compiled parts (aslc_agent_select/run/perceive) as fakes each test
// scripts, and builds aslc_program descriptors by hand. Storage is laid out
// in one static arena with the sizes of docs/bounds.md (frame 8 + 8 x cells,
// intention 4 + stack x frame, event 8 + 8 x cells, belief store 4 +
// capacity x cells x 8, state 32), each region followed by guard words that
// every test checks at its end.
//
// Expected values come from Jason's semantics (the behaviour a compiled
// agent must share with Jason) or from derivations written next to them.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <initializer_list>
#include <ostream>
#include <set>
#include <string>
#include <utility>
#include <vector>

extern "C" {
// rt.h uses C99 flexible array members, which ISO C++ does not have.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic"
#include "runtime/src/rt.h"
#pragma GCC diagnostic pop
}

#include "frontend/StandardLibrary.h"

namespace {

// ------------------------------------------------------------------ fakes

// What the hooks saw.
struct HookLog {
  std::string out;  // aslc_hook_write, concatenated
  std::vector<std::pair<std::string, aslc_fault>> faults;
  std::vector<std::pair<std::string, std::string>> dropped;  // agent, goal
  std::vector<aslc_phase> phases;
  std::uint64_t clock = 0;                // what aslc_hook_clock answers
  std::vector<std::uint64_t> sleeps;      // aslc_hook_sleep's wake times
};
HookLog g_hooks;

// One step of a fake plan: what aslc_agent_run returns for it.
using Step = std::function<uint32_t(const aslc_program*, uint32_t intention, aslc_frame*)>;

// The compiled parts of the agent, as each test scripts them.
struct FakeAgent {
  std::vector<std::vector<Step>> plans;  // the steps of each plan
  std::vector<int32_t> planFor;          // per trigger: the plan select returns, or a negative code
  // Overrides planFor when set.
  std::function<int32_t(uint32_t trigger, const aslc_cell* args, aslc_frame* out)> select;
  std::function<void(const aslc_program*)> perceive;
  std::vector<uint32_t> selected;  // the triggers select saw, in order
  std::vector<std::string> trace;  // what the plans "did"
  unsigned runs = 0, perceives = 0;
  uint32_t frameCells = 0;
};
FakeAgent g_agent;

}  // namespace

extern "C" {

void aslc_hook_write(const char* bytes, unsigned length) { g_hooks.out.append(bytes, length); }
void aslc_hook_phase(aslc_phase phase) { g_hooks.phases.push_back(phase); }
void aslc_hook_fault(const char* agent, aslc_fault fault) { g_hooks.faults.emplace_back(agent, fault); }
void aslc_hook_dropped(const char* agent, const char* goal) { g_hooks.dropped.emplace_back(agent, goal); }
uint64_t aslc_hook_clock(void) { return g_hooks.clock; }
void aslc_hook_sleep(uint64_t wake) { g_hooks.sleeps.push_back(wake); }
uint32_t aslc_hook_random_seed(void) { return 7; }

int32_t aslc_agent_select(const aslc_program*, uint32_t trigger, const aslc_cell* args, aslc_frame* out) {
  g_agent.selected.push_back(trigger);
  // The generated code clears the frame's variables before it tries a plan.
  std::memset(out->vars, 0, 8 * g_agent.frameCells);
  if (g_agent.select) return g_agent.select(trigger, args, out);
  return trigger < g_agent.planFor.size() ? g_agent.planFor[trigger] : ASLC_NO_RELEVANT_PLAN;
}

uint32_t aslc_agent_run(const aslc_program* p, uint32_t intention, aslc_frame* frame) {
  ++g_agent.runs;
  if (frame->plan >= g_agent.plans.size() || frame->pc >= g_agent.plans[frame->plan].size()) {
    ADD_FAILURE() << "run on plan " << frame->plan << " at step " << frame->pc << ", which does not exist";
    return ASLC_STOP;
  }
  // As the generated code does: the next step is stored before the step
  // returns, except when it fails (the failed frame stays where it was).
  uint16_t pc = frame->pc;
  frame->pc = static_cast<uint16_t>(pc + 1);
  uint32_t outcome = g_agent.plans[frame->plan][pc](p, intention, frame);
  if (outcome == ASLC_FAIL) frame->pc = pc;
  return outcome;
}

// Every function (a compiled program has a switch over its own).
uint32_t aslc_agent_function(const aslc_program* p, uint32_t id, const aslc_cell* args, const aslc_cell* list,
                             const aslc_cell* vars, aslc_cell* out) {
  return aslc_rt_function(p, id, args, list, vars, out);
}

// Rule bodies here call no internal action (a compiled program has a switch over its own).
uint32_t aslc_agent_action(const aslc_program*, uint32_t, const aslc_cell*, uint32_t, aslc_cell*, aslc_trail*, uint32_t*) {
  ADD_FAILURE() << "an internal action in a rule body";
  return 0;
}

void aslc_agent_perceive(const aslc_program* p) {
  ++g_agent.perceives;
  if (g_agent.perceive) g_agent.perceive(p);
}

float aslc_agent_power(float x, float y) { return aslc_rt_power(x, y); }

}  // extern "C"

namespace {

// ------------------------------------------------------------------ terms

// A term in prefix order; the builders below work out the sizes
// (a structure or list cell's size is 1 plus its arguments' sizes).
using Cells = std::vector<aslc_cell>;

aslc_cell cell(uint8_t tag, uint8_t arity, uint16_t size, uint32_t value) { return aslc_cell{tag, arity, size, value}; }

Cells Int(int32_t v) { return {cell(ASLC_INT, 0, 1, static_cast<uint32_t>(v))}; }
Cells Float(float f) {
  uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  return {cell(ASLC_FLOAT, 0, 1, bits)};
}
Cells Atom(uint32_t atom) { return {cell(ASLC_ATOM, 0, 1, atom)}; }
Cells Str(uint32_t string) { return {cell(ASLC_STRING, 0, 1, string)}; }
Cells Var(uint32_t slot) { return {cell(ASLC_VAR, 0, 1, slot)}; }
// A variable with room for a term of `cells` cells from `slot` on.
Cells RoomVar(uint32_t slot, uint8_t cells) { return {cell(ASLC_VAR, static_cast<uint8_t>(cells - 1), 1, slot)}; }
Cells Anon() { return {cell(ASLC_ANON, 0, 1, 0)}; }
Cells Nil() { return {cell(ASLC_NIL, 0, 1, 0)}; }
Cells Free() { return {cell(ASLC_FREE, 0, 1, 0)}; }

Cells compound(uint8_t tag, uint32_t value, std::initializer_list<Cells> args) {
  Cells out{cell(tag, static_cast<uint8_t>(args.size()), 0, value)};
  for (const Cells& a : args) out.insert(out.end(), a.begin(), a.end());
  out[0].size = static_cast<uint16_t>(out.size());
  return out;
}
Cells Struct(uint32_t functor, std::initializer_list<Cells> args) { return compound(ASLC_STRUCT, functor, args); }
Cells Op(uint32_t op, Cells a, Cells b) { return compound(ASLC_OP, op, {std::move(a), std::move(b)}); }
Cells Op(uint32_t op, Cells a) { return compound(ASLC_OP, op, {std::move(a)}); }
Cells Fn(uint32_t id, std::initializer_list<Cells> args = {}) { return compound(ASLC_FUNCTION, id, args); }

// [e1, ..., en | tail]: CONS(e1, CONS(e2, ... tail)).
Cells List(std::vector<Cells> items, Cells tail = Nil()) {
  Cells out = std::move(tail);
  for (auto it = items.rbegin(); it != items.rend(); ++it) {
    Cells cons{cell(ASLC_CONS, 2, 0, 0)};
    cons.insert(cons.end(), it->begin(), it->end());
    cons.insert(cons.end(), out.begin(), out.end());
    cons[0].size = static_cast<uint16_t>(cons.size());
    out = std::move(cons);
  }
  return out;
}

// Terms one after another (an argument list).
Cells Seq(std::initializer_list<Cells> terms) {
  Cells out;
  for (const Cells& t : terms) out.insert(out.end(), t.begin(), t.end());
  return out;
}

float floatOf(const aslc_cell& c) {
  float f;
  std::memcpy(&f, &c.value, sizeof f);
  return f;
}

// The atom and string tables of every test program.
enum : uint32_t { kA, kB, kC, kF, kG, kH, kK, kHello, kNegB, kX, kP, kQ, kSource, kSelf, kPercept, kVisited, kT, kAlice, kAtomCount };
const char* const kAtoms[] = {"a", "b", "c", "f", "g", "h", "k", "hello", "~b", "x", "p", "q",
                              "source", "self", "percept", "visited", "t", "alice"};
static_assert(sizeof kAtoms / sizeof kAtoms[0] == kAtomCount);

enum : uint32_t { kStrA, kStrB, kStrHi, kStrEmpty, kStrLong, kStrUnicode, kStringCount };
const char* const kStrings[] = {
    "a", "b", "hi", "",
    // 150 characters: more than the printer's 64-byte buffer holds at once
    // (one string in two pieces, in parentheses to say so).
    ("0123456789abcdefghijklmnopqrstuvwxyz0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789abcdefghijklmnopqrstuvwxyz"
     "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ012345"),
    // Java counts 7 characters: h, e with an accent, l, l, o, and a face
    // beyond the BMP, which is two UTF-16 units.
    "h\xC3\xA9llo\xF0\x9F\x98\x80"};
static_assert(sizeof kStrings / sizeof kStrings[0] == kStringCount);

// ------------------------------------------------------------------ the program

constexpr uint32_t kGuardWords = 4;
constexpr uint32_t kGuard = 0xDEADBEEFu;
constexpr uint32_t kArenaWords = 4096;
alignas(8) uint32_t g_arena[kArenaWords];

// A hand-built program: capacities and tables set by each test before
// build(), storage carved from the arena.
class Runtime : public ::testing::Test {
 protected:
  // Capacities (the bounds the analysis would have found).
  uint32_t eventCapacity = 4, eventCells = 2;
  uint32_t intentionCapacity = 2, stackCapacity = 4, frameCells = 4;
  uint32_t solverCells = 0, solverNodes = 0, solverChoices = 0;  // the rule solver's stacks
  bool waits = false;  // a program with .wait: its intentions' wake times are stored

  std::vector<aslc_trigger> triggers;
  std::vector<aslc_predicate> predicates;
  std::vector<aslc_plan> plans;
  std::vector<aslc_initial> initialBeliefs, initialGoals;
  std::vector<Cells> initialArgs;  // storage of the initial beliefs' and goals' arguments

  aslc_program prog{};
  aslc_state* state = nullptr;

  // A term's variables, and the trail of a query over them.
  aslc_cell vars[80] = {};
  aslc_trail trail{};

  void SetUp() override {
    g_hooks = HookLog{};
    g_agent = FakeAgent{};
  }

  void TearDown() override {
    for (const Guard& g : guards_) {
      for (uint32_t k = 0; k < kGuardWords; ++k) {
        EXPECT_EQ(g_arena[g.at + k], kGuard) << "guard word " << k << " after " << g.what << " overwritten";
      }
    }
    g_agent = FakeAgent{};
  }

  // ---- descriptor parts

  uint16_t trigger(uint16_t kind, uint16_t name, bool hasPlans = true, uint16_t failure = ASLC_NONE) {
    triggers.push_back(aslc_trigger{kind, failure, static_cast<uint16_t>(hasPlans), name});
    return static_cast<uint16_t>(triggers.size() - 1);
  }

  // A predicate and its two change triggers: with or without relevant plans,
  // or none at all (ASLC_NONE: no plan reacts and no plan body changes it).
  enum Change { kReacts, kNoPlans, kNoTrigger };
  uint32_t predicate(uint16_t name, uint16_t arity, uint16_t cells, uint16_t capacity, Change add = kReacts,
                     Change remove = kReacts) {
    aslc_predicate d{};
    d.arity = arity;
    d.cells = cells;
    d.capacity = capacity;
    d.name = name;
    d.add_trigger = add == kNoTrigger ? uint16_t{ASLC_NONE} : trigger(ASLC_ADD_BELIEF, name, add == kReacts);
    d.remove_trigger = remove == kNoTrigger ? uint16_t{ASLC_NONE} : trigger(ASLC_REMOVE_BELIEF, name, remove == kReacts);
    predicates.push_back(d);
    return static_cast<uint32_t>(predicates.size() - 1);
  }

  // A plan for `trigger` made of `steps`; select returns the first plan of a trigger.
  uint16_t plan(uint16_t forTrigger, std::vector<Step> steps) {
    plans.push_back(aslc_plan{static_cast<uint16_t>(steps.size()), forTrigger, nullptr, 0, 0});
    g_agent.plans.push_back(std::move(steps));
    if (g_agent.planFor.size() <= forTrigger) g_agent.planFor.resize(forTrigger + 1u, ASLC_NO_RELEVANT_PLAN);
    auto id = static_cast<uint16_t>(plans.size() - 1);
    if (g_agent.planFor[forTrigger] < 0) g_agent.planFor[forTrigger] = id;
    return id;
  }

  // Initial beliefs and goals point into the program's constant pool even
  // without arguments (never null), as in generated code.
  void initialBelief(uint32_t pred, Cells args, uint32_t count) {
    initialArgs.push_back(args.empty() ? Free() : std::move(args));
    initialBeliefs.push_back(aslc_initial{pred, static_cast<uint16_t>(count), 0, nullptr});
  }
  void initialGoal(uint32_t goal, Cells args = {}, uint32_t count = 0) {
    initialArgs.push_back(args.empty() ? Free() : std::move(args));
    initialGoals.push_back(aslc_initial{goal, static_cast<uint16_t>(count), 0, nullptr});
  }

  // ---- storage

  // Lays the storage out in the arena and fills in the descriptor.
  void build() {
    guards_.clear();
    // Garbage everywhere: the runtime must initialize what it relies on.
    std::memset(g_arena, 0xA5, sizeof g_arena);
    uint32_t at = 0;
    auto region = [&](uint64_t bytes, const char* what) -> void* {
      uint32_t words = static_cast<uint32_t>((bytes + 3) / 4);
      EXPECT_LE(at + words + kGuardWords, kArenaWords) << "the test arena is too small";
      void* start = &g_arena[at];
      at += words;
      for (uint32_t k = 0; k < kGuardWords; ++k) g_arena[at + k] = kGuard;
      guards_.push_back(Guard{at, what});
      at += kGuardWords;
      return start;
    };
    uint64_t frame = 8 + 8 * uint64_t{frameCells};
    prog.name = "agent";
    prog.state = static_cast<aslc_state*>(region(32, "the state"));
    prog.events = static_cast<uint8_t*>(region(eventCapacity * (8 + 8 * uint64_t{eventCells}), "the events"));
    prog.run_queue = static_cast<uint16_t*>(region((2 * uint64_t{intentionCapacity} + 3) / 4 * 4, "the run queue"));
    prog.intentions = static_cast<uint8_t*>(region(intentionCapacity * (4 + stackCapacity * frame), "the intentions"));
    for (aslc_predicate& d : predicates) {
      d.store = d.capacity ? static_cast<uint32_t*>(region(4 + uint64_t{d.capacity} * d.cells * 8 + 4 * uint64_t{d.groups},
                                                           "a belief store"))
                           : nullptr;
    }
    prog.event_capacity = eventCapacity;
    prog.event_cells = eventCells;
    prog.intention_capacity = intentionCapacity;
    prog.stack_capacity = stackCapacity;
    prog.frame_cells = frameCells;
    g_agent.frameCells = frameCells;
    prog.predicate_count = static_cast<uint32_t>(predicates.size());
    prog.trigger_count = static_cast<uint32_t>(triggers.size());
    prog.plan_count = static_cast<uint32_t>(plans.size());
    std::size_t arg = 0;
    for (aslc_initial& b : initialBeliefs) b.args = initialArgs[arg++].data();
    for (aslc_initial& g : initialGoals) g.args = initialArgs[arg++].data();
    prog.initial_belief_count = static_cast<uint32_t>(initialBeliefs.size());
    prog.initial_goal_count = static_cast<uint32_t>(initialGoals.size());
    prog.predicates = predicates.data();
    prog.triggers = triggers.data();
    prog.plans = plans.data();
    // As code generation sets it (codegen/Emitter.cpp, programFlags).
    bool emptyPlans = std::any_of(plans.begin(), plans.end(), [](const aslc_plan& plan) { return plan.length == 0; });
    prog.flags = (emptyPlans ? uint32_t{ASLC_PROGRAM_EMPTY_PLANS} : 0u) | ASLC_PROGRAM_FUNCTIONS;
    prog.initial_beliefs = initialBeliefs.data();
    prog.initial_goals = initialGoals.data();
    prog.atoms = kAtoms;
    prog.strings = kStrings;
    // The solver: its tops, cells, nodes (16 bytes), choices (20), trail (2 per cell).
    uint64_t solverBytes = 8 + 8 * uint64_t{solverCells} + 16 * uint64_t{solverNodes} + 20 * uint64_t{solverChoices} +
                           (2 * uint64_t{solverCells} + 3) / 4 * 4;
    prog.solver = solverCells ? static_cast<aslc_solver*>(region(solverBytes, "the solver")) : nullptr;
    prog.solver_cells = solverCells;
    prog.solver_nodes = solverNodes;
    prog.solver_choices = solverChoices;
    prog.wake_times = waits ? static_cast<uint32_t*>(region(8 * uint64_t{intentionCapacity}, "the wake times")) : nullptr;
    state = prog.state;
  }

  // build() and aslc_rt_init.
  void start() {
    build();
    aslc_rt_init(&prog);
  }

  // ---- looking at the storage

  // The k-th queued event, oldest first.
  const aslc_event* queued(uint32_t k) const {
    uint32_t slot = (state->event_head + k) % prog.event_capacity;
    return reinterpret_cast<const aslc_event*>(prog.events + slot * (8 + 8 * prog.event_cells));
  }

  aslc_intention* intention(uint32_t k) const {
    return reinterpret_cast<aslc_intention*>(prog.intentions +
                                             k * (4 + prog.stack_capacity * (8 + 8 * prog.frame_cells)));
  }
  aslc_frame* frame(uint32_t k, uint32_t depth) const {
    return reinterpret_cast<aslc_frame*>(reinterpret_cast<uint8_t*>(intention(k) + 1) +
                                         depth * (8 + 8 * prog.frame_cells));
  }

  uint32_t held(uint32_t pred) const { return aslc_rt_belief_count(&prog, pred); }
  const aslc_cell* belief(uint32_t pred, uint32_t index) const {
    const aslc_predicate& d = predicates[pred];
    return reinterpret_cast<const aslc_cell*>(d.store + 1) + index * d.cells;
  }

  std::vector<aslc_fault> faults() const {
    std::vector<aslc_fault> out;
    for (const auto& f : g_hooks.faults) out.push_back(f.second);
    return out;
  }

  // ---- steps of fake plans

  Step say(std::string text) {
    return [text](const aslc_program*, uint32_t, aslc_frame*) {
      g_agent.trace.push_back(text);
      return uint32_t{ASLC_CONTINUE};
    };
  }
  // `!g`: the intention waits for the event; `tail` when it is a tail call.
  Step achieve(uint32_t goal, bool tail = false) {
    return [goal, tail](const aslc_program* p, uint32_t i, aslc_frame*) {
      return aslc_rt_post_goal0(p, goal, i, tail ? 1u : 0u);
    };
  }
  // `!!g`: a new intention; this one goes on.
  Step spawn(uint32_t goal) {
    return [goal](const aslc_program* p, uint32_t, aslc_frame*) { return aslc_rt_post_goal0(p, goal, ASLC_NONE, 0); };
  }
  Step failing() {
    return [](const aslc_program*, uint32_t, aslc_frame*) { return uint32_t{ASLC_FAIL}; };
  }

 private:
  struct Guard {
    uint32_t at;
    const char* what;
  };
  std::vector<Guard> guards_;
};

// ==================================================================== unification

class RuntimeUnify : public Runtime {
 protected:
  void SetUp() override {
    Runtime::SetUp();
    build();
    aslc_rt_init(&prog);
  }
  uint32_t unify(const Cells& pattern, const Cells& value) {
    return aslc_rt_unify(&prog, pattern.data(), value.data(), vars, &trail);
  }
  uint32_t unifyArgs(const Cells& patterns, uint32_t count, const Cells& values) {
    return aslc_rt_unify_args(&prog, patterns.data(), count, values.data(), vars, &trail);
  }
};

TEST_F(RuntimeUnify, VariableBindsAnAtomicValue) {
  EXPECT_EQ(unify(Var(2), Int(7)), 1u);
  EXPECT_EQ(vars[2].tag, ASLC_INT);
  EXPECT_EQ(static_cast<int32_t>(vars[2].value), 7);
  ASSERT_EQ(trail.count, 1u);
  EXPECT_EQ(trail.slots[0], 2u);
  EXPECT_EQ(unify(Var(3), Atom(kHello)), 1u);
  EXPECT_EQ(vars[3].tag, ASLC_ATOM);
  EXPECT_EQ(vars[3].value, kHello);
  EXPECT_TRUE(g_hooks.faults.empty());
}

TEST_F(RuntimeUnify, BoundVariableComparesWithTheValue) {
  vars[0] = Int(5)[0];
  EXPECT_EQ(unify(Var(0), Int(5)), 1u);
  EXPECT_EQ(unify(Var(0), Int(6)), 0u);
  EXPECT_EQ(unify(Var(0), Atom(kA)), 0u);
  EXPECT_EQ(unify(Var(0), Struct(kF, {Int(5)})), 0u);
  EXPECT_EQ(trail.count, 0u);  // nothing newly bound
  EXPECT_EQ(static_cast<int32_t>(vars[0].value), 5);
}

// An action's out argument meets the one value the C code wrote: a free
// variable binds, a bound one or a constant compares (1 = 1.0 as in
// Jason), a structure never matches.
TEST_F(RuntimeUnify, OutArgumentUnifiesWithTheAtomicValueWritten) {
  auto atomic = [&](const Cells& pattern, const Cells& value) {
    return aslc_rt_unify_atomic(&prog, pattern.data(), value.data(), vars, &trail);
  };
  EXPECT_EQ(atomic(Var(1), Int(40)), 1u);
  EXPECT_EQ(vars[1].tag, ASLC_INT);
  EXPECT_EQ(static_cast<int32_t>(vars[1].value), 40);
  ASSERT_EQ(trail.count, 1u);
  EXPECT_EQ(trail.slots[0], 1u);
  EXPECT_EQ(atomic(Var(1), Int(40)), 1u);  // bound now: compares
  EXPECT_EQ(atomic(Var(1), Int(41)), 0u);
  EXPECT_EQ(trail.count, 1u);
  EXPECT_EQ(atomic(Int(3), Int(3)), 1u);
  EXPECT_EQ(atomic(Int(3), Int(4)), 0u);
  EXPECT_EQ(atomic(Int(2), Float(2.0f)), 1u);
  EXPECT_EQ(atomic(Float(1.5f), Float(1.5f)), 1u);
  EXPECT_EQ(atomic(Atom(kA), Int(0)), 0u);
  EXPECT_EQ(atomic(Anon(), Float(0.5f)), 1u);
  EXPECT_EQ(atomic(Struct(kF, {Int(1)}), Int(1)), 0u);
  vars[2] = Struct(kF, {Int(1)})[0];  // the first cell of a bound structure
  vars[2].size = 2;
  EXPECT_EQ(atomic(Var(2), Int(1)), 0u);
  // X + 1 with X = 40 is 41.
  EXPECT_EQ(atomic(Op(ASLC_OP_ADD, Var(1), Int(1)), Int(41)), 1u);
  EXPECT_EQ(atomic(Op(ASLC_OP_ADD, Var(1), Int(1)), Int(40)), 0u);
  EXPECT_EQ(trail.count, 1u);
  EXPECT_TRUE(g_hooks.faults.empty());
}

TEST_F(RuntimeUnify, AnonymousVariableMatchesAnythingAndBindsNothing) {
  EXPECT_EQ(unify(Anon(), Int(1)), 1u);
  EXPECT_EQ(unify(Anon(), Str(kStrHi)), 1u);
  EXPECT_EQ(unify(Anon(), Struct(kF, {Atom(kA), List({Int(1)})})), 1u);
  EXPECT_EQ(unify(Anon(), Nil()), 1u);
  EXPECT_EQ(trail.count, 0u);
}

TEST_F(RuntimeUnify, StructureBindsItsArguments) {
  // f(X, b) = f(a, b): X = a.
  EXPECT_EQ(unify(Struct(kF, {Var(0), Atom(kB)}), Struct(kF, {Atom(kA), Atom(kB)})), 1u);
  EXPECT_EQ(vars[0].tag, ASLC_ATOM);
  EXPECT_EQ(vars[0].value, kA);
}

TEST_F(RuntimeUnify, StructureNeedsTheSameFunctorAndArity) {
  Cells pattern = Struct(kF, {Var(0), Atom(kB)});
  EXPECT_EQ(unifyArgs(pattern, 1, Struct(kG, {Atom(kA), Atom(kB)})), 0u);
  EXPECT_EQ(unifyArgs(pattern, 1, Struct(kF, {Atom(kA)})), 0u);
  EXPECT_EQ(unifyArgs(pattern, 1, Struct(kF, {Atom(kA), Atom(kB), Atom(kC)})), 0u);
  EXPECT_EQ(unifyArgs(pattern, 1, Atom(kF)), 0u);
  EXPECT_EQ(vars[0].tag, ASLC_FREE);
}

TEST_F(RuntimeUnify, StructureWithAClashingArgumentFailsAndUndoesItsBindings) {
  // f(X, b) = f(a, c): X = a is undone when b meets c.
  EXPECT_EQ(unifyArgs(Struct(kF, {Var(0), Atom(kB)}), 1, Struct(kF, {Atom(kA), Atom(kC)})), 0u);
  EXPECT_EQ(vars[0].tag, ASLC_FREE);
  EXPECT_EQ(trail.count, 0u);
}

TEST_F(RuntimeUnify, NestedStructuresUnify) {
  // f(a, g(Y)) = f(a, g(1)): Y = 1.
  EXPECT_EQ(unify(Struct(kF, {Atom(kA), Struct(kG, {Var(1)})}), Struct(kF, {Atom(kA), Struct(kG, {Int(1)})})), 1u);
  EXPECT_EQ(vars[1].tag, ASLC_INT);
  EXPECT_EQ(vars[1].value, 1u);
}

TEST_F(RuntimeUnify, ListBuilderWritesConsCellsInPrefixOrder) {
  // [a, b | T] is CONS(a, CONS(b, T)) in prefix order: sizes 5 and 3.
  Cells expected{cell(ASLC_CONS, 2, 5, 0), cell(ASLC_ATOM, 0, 1, kA), cell(ASLC_CONS, 2, 3, 0),
                 cell(ASLC_ATOM, 0, 1, kB), cell(ASLC_VAR, 0, 1, 0)};
  Cells built = List({Atom(kA), Atom(kB)}, Var(0));
  ASSERT_EQ(built.size(), expected.size());
  for (std::size_t k = 0; k < built.size(); ++k) {
    EXPECT_EQ(built[k].tag, expected[k].tag) << k;
    EXPECT_EQ(built[k].arity, expected[k].arity) << k;
    EXPECT_EQ(built[k].size, expected[k].size) << k;
    EXPECT_EQ(built[k].value, expected[k].value) << k;
  }
}

TEST_F(RuntimeUnify, ListPatternMatchesElementsAndAnEmptyTail) {
  // [X, b | T] = [a, b]: X = a, T = [].
  EXPECT_EQ(unify(List({Var(0), Atom(kB)}, Var(1)), List({Atom(kA), Atom(kB)})), 1u);
  EXPECT_EQ(vars[0].tag, ASLC_ATOM);
  EXPECT_EQ(vars[0].value, kA);
  EXPECT_EQ(vars[1].tag, ASLC_NIL);
}

TEST_F(RuntimeUnify, HeadOfAListBinds) {
  // [X | _] = [1, 2, 3]: X = 1.
  EXPECT_EQ(unify(List({Var(0)}, Anon()), List({Int(1), Int(2), Int(3)})), 1u);
  EXPECT_EQ(vars[0].tag, ASLC_INT);
  EXPECT_EQ(vars[0].value, 1u);
}

TEST_F(RuntimeUnify, ListsOfDifferentLengthsDoNotUnify) {
  EXPECT_EQ(unifyArgs(List({Atom(kA), Atom(kB)}), 1, List({Atom(kA), Atom(kB), Atom(kC)})), 0u);
  EXPECT_EQ(unifyArgs(List({Atom(kA), Atom(kB), Atom(kC)}), 1, List({Atom(kA), Atom(kB)})), 0u);
  EXPECT_EQ(unifyArgs(List({Atom(kA)}), 1, Nil()), 0u);
  EXPECT_TRUE(g_hooks.faults.empty());
}

// A variable with room holds a copy of the structure or list it is bound
// to (Jason: [a,b|T] = [a,b,c] gives T = [c]); the cells after its room
// are not touched.
TEST_F(RuntimeUnify, VariableWithRoomHoldsACopyOfAList) {
  vars[3] = cell(ASLC_INT, 0, 1, 99);  // the slot after T's room
  EXPECT_EQ(unifyArgs(List({Atom(kA), Atom(kB)}, RoomVar(0, 3)), 1, List({Atom(kA), Atom(kB), Atom(kC)})), 1u);
  // [c] is CONS(c, []): three cells.
  EXPECT_EQ(vars[0].tag, ASLC_CONS);
  EXPECT_EQ(vars[0].size, 3u);
  EXPECT_EQ(vars[1].tag, ASLC_ATOM);
  EXPECT_EQ(vars[1].value, kC);
  EXPECT_EQ(vars[2].tag, ASLC_NIL);
  EXPECT_EQ(vars[3].value, 99u);
  EXPECT_EQ(trail.count, 1u);
  EXPECT_TRUE(g_hooks.faults.empty());
}

// The analysis sizes the room; a larger value would overwrite the next
// variable, so it stops the agent instead, with nothing written.
TEST_F(RuntimeUnify, ValueLargerThanTheRoomFaultsTooLarge) {
  vars[2] = cell(ASLC_INT, 0, 1, 99);
  EXPECT_EQ(unify(RoomVar(0, 2), List({Atom(kC)})), 0u);  // [c] needs 3 cells
  EXPECT_EQ(faults(), std::vector<aslc_fault>{ASLC_FAULT_TERM_TOO_LARGE});
  EXPECT_EQ(state->status, ASLC_FAULT);
  EXPECT_EQ(vars[0].tag, ASLC_FREE);
  EXPECT_EQ(vars[2].value, 99u);
  EXPECT_EQ(trail.count, 0u);
}

// A variable bound to a structure unifies with equal values only.
TEST_F(RuntimeUnify, BoundStructureMatchesAsItsValue) {
  EXPECT_EQ(unify(RoomVar(0, 2), Struct(kF, {Atom(kA)})), 1u);
  EXPECT_EQ(unify(RoomVar(0, 2), Struct(kF, {Atom(kA)})), 1u);
  EXPECT_EQ(unify(RoomVar(0, 2), Struct(kF, {Atom(kB)})), 0u);
  EXPECT_EQ(unify(RoomVar(0, 2), Struct(kG, {Atom(kA)})), 0u);
  EXPECT_EQ(unify(RoomVar(0, 2), Atom(kF)), 0u);
  EXPECT_EQ(unify(RoomVar(0, 2), Struct(kF, {Free()})), 1u);  // an unbound argument matches anything
  EXPECT_TRUE(g_hooks.faults.empty());
}

// Jason would share the unbound variable inside; a copy cannot, so it is a
// clear fault rather than a silently different binding.
TEST_F(RuntimeUnify, StructureWithAnUnboundVariableInsideFaultsUnsupported) {
  EXPECT_EQ(unify(RoomVar(0, 3), Struct(kF, {Atom(kA), Free()})), 0u);
  EXPECT_EQ(faults(), std::vector<aslc_fault>{ASLC_FAULT_UNSUPPORTED});
  EXPECT_EQ(vars[0].tag, ASLC_FREE);
}

TEST_F(RuntimeUnify, IntegerAndEqualFloatUnify) {
  // Jason's numbers are doubles: 1 = 1.0.
  EXPECT_EQ(unify(Int(1), Float(1.0f)), 1u);
  EXPECT_EQ(unify(Float(1.0f), Int(1)), 1u);
  EXPECT_EQ(unify(Int(1), Float(1.5f)), 0u);
  vars[0] = Int(2)[0];
  EXPECT_EQ(unify(Var(0), Float(2.0f)), 1u);
  EXPECT_EQ(unify(Struct(kF, {Int(3)}), Struct(kF, {Float(3.0f)})), 1u);
}

TEST_F(RuntimeUnify, AtomAndStringWithTheSameTextDiffer) {
  // kA is the atom a, kStrA the string "a".
  EXPECT_EQ(unify(Atom(kA), Str(kStrA)), 0u);
  EXPECT_EQ(unify(Str(kStrA), Atom(kA)), 0u);
  EXPECT_EQ(unify(Str(kStrA), Str(kStrA)), 1u);
  EXPECT_EQ(unify(Str(kStrA), Str(kStrB)), 0u);
}

TEST_F(RuntimeUnify, UndoRestoresFreeBackToTheMark) {
  EXPECT_EQ(unifyArgs(Seq({Var(0), Var(1), Var(2)}), 3, Seq({Int(1), Int(2), Int(3)})), 1u);
  ASSERT_EQ(trail.count, 3u);
  aslc_rt_undo(vars, &trail, 1);
  EXPECT_EQ(trail.count, 1u);
  EXPECT_EQ(vars[0].tag, ASLC_INT);
  EXPECT_EQ(vars[1].tag, ASLC_FREE);
  EXPECT_EQ(vars[2].tag, ASLC_FREE);
  aslc_rt_undo(vars, &trail, 0);
  EXPECT_EQ(trail.count, 0u);
  EXPECT_EQ(vars[0].tag, ASLC_FREE);
}

TEST_F(RuntimeUnify, FailedArgumentListKeepsBindingsMadeBeforeIt) {
  EXPECT_EQ(unify(Var(5), Int(10)), 1u);  // an earlier query's binding
  // (X, 2) = (1, 3): X = 1 is undone, the earlier binding stays.
  EXPECT_EQ(unifyArgs(Seq({Var(0), Int(2)}), 2, Seq({Int(1), Int(3)})), 0u);
  EXPECT_EQ(vars[0].tag, ASLC_FREE);
  EXPECT_EQ(vars[5].tag, ASLC_INT);
  EXPECT_EQ(trail.count, 1u);
}

TEST_F(RuntimeUnify, UnboundValueMatchesAnyPattern) {
  // A goal posted with an unbound argument, g(_), is relevant to +!g(3).
  EXPECT_EQ(unify(Int(3), Free()), 1u);
  EXPECT_EQ(unify(Struct(kF, {Var(0)}), Free()), 1u);
  EXPECT_EQ(vars[0].tag, ASLC_FREE);
}

TEST_F(RuntimeUnify, TrailOverflowFaultsAndUndoes) {
  // 65 variables bound in one query: one more than ASLC_TRAIL_MAX (64).
  Cells patterns, values;
  for (int32_t k = 0; k < 65; ++k) {
    Cells v = Var(static_cast<uint32_t>(k)), n = Int(k);
    patterns.insert(patterns.end(), v.begin(), v.end());
    values.insert(values.end(), n.begin(), n.end());
  }
  EXPECT_EQ(unifyArgs(patterns, 65, values), 0u);
  EXPECT_EQ(faults(), std::vector<aslc_fault>{ASLC_FAULT_TERM_TOO_LARGE});
  EXPECT_EQ(trail.count, 0u);
  for (int k = 0; k < 65; ++k) EXPECT_EQ(vars[k].tag, ASLC_FREE) << k;
}

// `!g(X, 5)` with X unbound, against `+!g(A, 6)`: Jason finds g(X, 5) and
// g(A, 6) do not unify (5 is not 6), so the plan is not relevant. The event's
// arguments are built by aslc_rt_post_goal from frame variables that the
// generated code cleared to zero.
class RuntimeUnboundArgument : public Runtime {};

TEST_F(RuntimeUnboundArgument, DoesNotHideTheArgumentsAfterIt) {
  eventCapacity = 1;
  eventCells = 2;
  uint16_t g = trigger(ASLC_ADD_GOAL, kG);
  start();
  aslc_cell cleared[2] = {};  // X unbound, as clearVars leaves it
  Cells args = Seq({Var(0), Int(5)});
  ASSERT_EQ(aslc_rt_post_goal(&prog, g, args.data(), 2, cleared, ASLC_NONE, 0), uint32_t{ASLC_CONTINUE});
  ASSERT_EQ(state->event_count, 1u);
  const aslc_cell* posted = queued(0)->args;
  EXPECT_EQ(aslc_rt_unify_args(&prog, Seq({Var(0), Int(6)}).data(), 2, posted, vars, &trail), 0u)
      << "g(X, 5) unified with g(A, 6)";
  EXPECT_EQ(aslc_rt_unify_args(&prog, Seq({Var(0), Int(5)}).data(), 2, posted, vars, &trail), 1u);
}

TEST_F(RuntimeUnboundArgument, InsideAStructureDoesNotHideTheArgumentsAfterIt) {
  eventCapacity = 1;
  eventCells = 3;
  uint16_t g = trigger(ASLC_ADD_GOAL, kG);
  start();
  aslc_cell cleared[2] = {};
  Cells args = Struct(kF, {Var(0), Int(5)});
  ASSERT_EQ(aslc_rt_post_goal(&prog, g, args.data(), 1, cleared, ASLC_NONE, 0), uint32_t{ASLC_CONTINUE});
  const aslc_cell* posted = queued(0)->args;
  EXPECT_EQ(posted[0].size, 3u);
  EXPECT_EQ(aslc_rt_unify_args(&prog, Struct(kF, {Anon(), Int(6)}).data(), 1, posted, vars, &trail), 0u)
      << "f(X, 5) unified with f(_, 6)";
}

// ==================================================================== relations and arithmetic

class RuntimeArith : public Runtime {
 protected:
  void SetUp() override {
    Runtime::SetUp();
    build();
    aslc_rt_init(&prog);
  }
  uint32_t holds(const Cells& expression) { return aslc_rt_test(&prog, expression.data(), vars, &trail); }
  // The value of an arithmetic expression (fails the test if there is none).
  aslc_cell eval(const Cells& expression) {
    aslc_cell out{};
    EXPECT_EQ(aslc_rt_value(&prog, expression.data(), vars, &out), 1u);
    return out;
  }
  int32_t evalInt(const Cells& expression) {
    aslc_cell v = eval(expression);
    EXPECT_EQ(v.tag, ASLC_INT);
    return static_cast<int32_t>(v.value);
  }
};

TEST_F(RuntimeArith, UnifyWithASumBindsItsValue) {
  // X = 3 + 4: X = 7.
  EXPECT_EQ(holds(Op(ASLC_OP_UNIFY, Var(0), Op(ASLC_OP_ADD, Int(3), Int(4)))), 1u);
  EXPECT_EQ(vars[0].tag, ASLC_INT);
  EXPECT_EQ(static_cast<int32_t>(vars[0].value), 7);
  // And then X = 7 holds, X = 8 does not.
  EXPECT_EQ(holds(Op(ASLC_OP_UNIFY, Var(0), Int(7))), 1u);
  EXPECT_EQ(holds(Op(ASLC_OP_UNIFY, Var(0), Int(8))), 0u);
}

TEST_F(RuntimeArith, UnifyBindsVariablesOnBothSides) {
  // f(A, b) = f(a, B): A = a, B = b.
  EXPECT_EQ(holds(Op(ASLC_OP_UNIFY, Struct(kF, {Var(0), Atom(kB)}), Struct(kF, {Atom(kA), Var(1)}))), 1u);
  EXPECT_EQ(vars[0].tag, ASLC_ATOM);
  EXPECT_EQ(vars[0].value, kA);
  EXPECT_EQ(vars[1].tag, ASLC_ATOM);
  EXPECT_EQ(vars[1].value, kB);
  // [H | T] = L with L bound to [a, b]: H = a, T = [b] (3 cells).
  Cells l = List({Atom(kA), Atom(kB)});
  std::copy(l.begin(), l.end(), vars + 10);
  EXPECT_EQ(holds(Op(ASLC_OP_UNIFY, List({RoomVar(2, 1)}, RoomVar(3, 3)), RoomVar(10, 5))), 1u);
  EXPECT_EQ(vars[2].value, kA);
  EXPECT_EQ(vars[3].tag, ASLC_CONS);
  EXPECT_EQ(vars[3].size, 3u);
  EXPECT_EQ(vars[4].value, kB);
  EXPECT_EQ(vars[5].tag, ASLC_NIL);
  EXPECT_TRUE(g_hooks.faults.empty());
}

TEST_F(RuntimeArith, UnifyFailingHalfwayLeavesNothingBound) {
  // f(A, b) = f(a, c): A would be a, but b = c fails: A stays unbound.
  EXPECT_EQ(holds(Op(ASLC_OP_UNIFY, Struct(kF, {Var(0), Atom(kB)}), Struct(kF, {Atom(kA), Atom(kC)}))), 0u);
  EXPECT_EQ(vars[0].tag, ASLC_FREE);
  EXPECT_EQ(trail.count, 0u);
}

TEST_F(RuntimeArith, UnifyOfTwoUnboundVariablesFaultsUnsupported) {
  // Jason makes X and Y one variable; a cell each cannot.
  EXPECT_EQ(holds(Op(ASLC_OP_UNIFY, Var(0), Var(1))), 0u);
  EXPECT_EQ(faults(), std::vector<aslc_fault>{ASLC_FAULT_UNSUPPORTED});
}

TEST_F(RuntimeArith, UnifyOfAnUnboundVariableWithItselfHolds) {
  EXPECT_EQ(holds(Op(ASLC_OP_UNIFY, Var(0), Var(0))), 1u);
  EXPECT_EQ(vars[0].tag, ASLC_FREE);
  EXPECT_TRUE(g_hooks.faults.empty());
}

TEST_F(RuntimeArith, SlashOfIntegersIsAFloat) {
  // Jason: 7/2 is the double 3.5.
  aslc_cell v = eval(Op(ASLC_OP_DIV, Int(7), Int(2)));
  EXPECT_EQ(v.tag, ASLC_FLOAT);
  EXPECT_EQ(floatOf(v), 3.5f);
}

TEST_F(RuntimeArith, SlashWithAnIntegralResultPrintsAsAnInteger) {
  // Jason prints 4/2 as 2 (a double with no fraction prints without ".0").
  aslc_cell v = eval(Op(ASLC_OP_DIV, Int(4), Int(2)));
  EXPECT_EQ(v.tag, ASLC_FLOAT);
  EXPECT_EQ(floatOf(v), 2.0f);
  Cells arg = Op(ASLC_OP_DIV, Int(4), Int(2));
  aslc_rt_print(&prog, arg.data(), 1, vars);
  EXPECT_EQ(g_hooks.out, "2\n");
}

TEST_F(RuntimeArith, IntegerOperationsStayIntegers) {
  EXPECT_EQ(evalInt(Op(ASLC_OP_SUB, Int(3), Int(10))), -7);
  EXPECT_EQ(evalInt(Op(ASLC_OP_MUL, Int(-6), Int(7))), -42);
  EXPECT_EQ(evalInt(Op(ASLC_OP_NEG, Int(5))), -5);
  // An operand that is a float makes the result a float: 1 + 0.5 = 1.5.
  aslc_cell mixed = eval(Op(ASLC_OP_ADD, Int(1), Float(0.5f)));
  EXPECT_EQ(mixed.tag, ASLC_FLOAT);
  EXPECT_EQ(floatOf(mixed), 1.5f);
}

TEST_F(RuntimeArith, DivTruncatesTowardZero) {
  EXPECT_EQ(evalInt(Op(ASLC_OP_IDIV, Int(-17), Int(5))), -3);  // -3.4 -> -3
  EXPECT_EQ(evalInt(Op(ASLC_OP_IDIV, Int(17), Int(5))), 3);
  EXPECT_EQ(evalInt(Op(ASLC_OP_IDIV, Int(17), Int(-5))), -3);
}

TEST_F(RuntimeArith, ModHasTheSignOfTheDividend) {
  // x mod y = x - (x div y) * y with div truncating: -17 - (-3 * 5) = -2,
  // 17 - (-3 * -5) = 2.
  EXPECT_EQ(evalInt(Op(ASLC_OP_MOD, Int(-17), Int(5))), -2);
  EXPECT_EQ(evalInt(Op(ASLC_OP_MOD, Int(17), Int(-5))), 2);
  EXPECT_EQ(evalInt(Op(ASLC_OP_MOD, Int(17), Int(5))), 2);
}

TEST_F(RuntimeArith, DivisionByZeroFailsTheFormulaWithoutAFault) {
  // Jason: an arithmetic error (Java's int division by zero) makes the
  // formula fail; the agent goes on. `mod` is Java's % on doubles: NaN.
  EXPECT_EQ(holds(Op(ASLC_OP_UNIFY, Var(0), Op(ASLC_OP_IDIV, Int(5), Int(0)))), 0u);
  EXPECT_TRUE(std::isnan(floatOf(eval(Op(ASLC_OP_MOD, Int(5), Int(0))))));
  aslc_cell out{};
  EXPECT_EQ(aslc_rt_value(&prog, Op(ASLC_OP_IDIV, Int(5), Int(0)).data(), vars, &out), 0u);
  EXPECT_EQ(vars[0].tag, ASLC_FREE);
  EXPECT_TRUE(g_hooks.faults.empty());
  EXPECT_EQ(state->status, ASLC_RUNNING);
}

// Jason computes + - * in doubles, exactly: a result beyond 32 bits is no
// value the profile holds, and the agent stops with a fault (it wrapped).
TEST_F(RuntimeArith, IntegerOverflowFaults) {
  const std::vector<Cells> overflowing = {
      Op(ASLC_OP_ADD, Int(INT32_MAX), Int(1)), Op(ASLC_OP_SUB, Int(INT32_MIN), Int(1)),
      Op(ASLC_OP_MUL, Int(65536), Int(65536)), Op(ASLC_OP_NEG, Int(INT32_MIN))};
  for (const Cells& e : overflowing) {
    aslc_rt_init(&prog);
    g_hooks.faults.clear();
    aslc_cell out{};
    EXPECT_EQ(aslc_rt_value(&prog, e.data(), vars, &out), 0u);
    ASSERT_EQ(g_hooks.faults.size(), 1u);
    EXPECT_EQ(g_hooks.faults[0].second, ASLC_FAULT_UNSUPPORTED);
  }
  g_hooks.faults.clear();
  EXPECT_EQ(evalInt(Op(ASLC_OP_ADD, Int(INT32_MAX - 1), Int(1))), INT32_MAX);
  EXPECT_EQ(evalInt(Op(ASLC_OP_MUL, Int(-65536), Int(32768))), INT32_MIN);
  EXPECT_TRUE(g_hooks.faults.empty());
}

TEST_F(RuntimeArith, IntMinDivMinusOneDoesNotTrap) {
  // -2^31 div -1 is 2^31, one more than int32 holds: Jason's div is Java's
  // int division, which wraps it to -2^31. The remainder is exactly 0.
  EXPECT_EQ(evalInt(Op(ASLC_OP_IDIV, Int(INT32_MIN), Int(-1))), INT32_MIN);
  EXPECT_EQ(evalInt(Op(ASLC_OP_MOD, Int(INT32_MIN), Int(-1))), 0);
}

TEST_F(RuntimeArith, PowerWithAnIntegralExponent) {
  // Jason's ** is Math.pow on doubles: 2 ** 3 = 8.0 (printed 8), 2 ** -1 = 0.5.
  aslc_cell cube = eval(Op(ASLC_OP_POW, Int(2), Int(3)));
  EXPECT_EQ(cube.tag, ASLC_FLOAT);
  EXPECT_EQ(floatOf(cube), 8.0f);
  EXPECT_EQ(floatOf(eval(Op(ASLC_OP_POW, Int(2), Int(-1)))), 0.5f);
  EXPECT_EQ(floatOf(eval(Op(ASLC_OP_POW, Float(1.5f), Float(2.0f)))), 2.25f);
  EXPECT_TRUE(g_hooks.faults.empty());
}

// Math.pow in doubles, rounded to a float. The expected values are
// Python's math.pow of the same 32-bit operands, rounded to 32 bits (an
// independent libm): 2.5 ** 3.7, 10 ** -2.5, 3 ** 0.5, a subnormal base, a
// subnormal result, an overflow.
TEST_F(RuntimeArith, PowerWithAFractionalExponentIsMathPowRoundedToAFloat) {
  auto power = [&](float x, float y) { return floatOf(eval(Op(ASLC_OP_POW, Float(x), Float(y)))); };
  EXPECT_EQ(power(2.5f, 3.7f), 29.67413330078125f);
  EXPECT_EQ(power(10.0f, -2.5f), 0.003162277629598975f);
  EXPECT_EQ(power(3.0f, 0.5f), 1.7320507764816284f);
  EXPECT_EQ(power(9.0f, 0.5f), 3.0f);  // Jason prints 3: so must we
  EXPECT_EQ(power(1e-40f, 0.5f), 9.999973025467516e-21f);
  EXPECT_EQ(power(0.5f, 140.5f), 5.072700440855838e-43f);
  EXPECT_EQ(power(100.0f, 19.5f), INFINITY);
  EXPECT_EQ(floatOf(eval(Op(ASLC_OP_POW, Int(2), Float(0.5f)))), 1.4142135623730951f);
  EXPECT_TRUE(g_hooks.faults.empty());
}

// A whole exponent is squared in doubles and rounded once: Python's
// math.pow(float32(1.0001), 10000) rounded to 32 bits is 2.718596935...
// (squaring in floats gives 2.7180233). A NaN base gives NaN for any
// exponent but 0, however large (Math.pow).
TEST_F(RuntimeArith, PowerWithAWholeExponentIsRoundedOnce) {
  auto power = [&](float x, float y) { return floatOf(eval(Op(ASLC_OP_POW, Float(x), Float(y)))); };
  EXPECT_EQ(power(1.0001f, 10000.0f), 2.718596935272217f);
  EXPECT_TRUE(std::isnan(power(NAN, 3e9f)));
  EXPECT_TRUE(std::isnan(power(NAN, -3e9f)));
  EXPECT_TRUE(std::isnan(power(NAN, 2.0f)));
  EXPECT_EQ(power(2.0f, 1e10f), INFINITY);
}

// Java's special cases of Math.pow for a fractional exponent.
TEST_F(RuntimeArith, PowerWithAFractionalExponentHasJavasSpecialCases) {
  auto power = [&](float x, float y) { return floatOf(eval(Op(ASLC_OP_POW, Float(x), Float(y)))); };
  EXPECT_TRUE(std::isnan(power(-8.0f, 0.5f)));  // no real root
  EXPECT_EQ(power(0.0f, 0.5f), 0.0f);
  EXPECT_EQ(power(0.0f, -0.5f), INFINITY);
  EXPECT_EQ(power(-INFINITY, 0.5f), INFINITY);
  EXPECT_EQ(power(-INFINITY, -0.5f), 0.0f);
  EXPECT_EQ(power(INFINITY, -0.5f), 0.0f);
  EXPECT_EQ(power(1.0f, 0.5f), 1.0f);
  EXPECT_TRUE(std::isnan(power(NAN, 0.5f)));
  EXPECT_TRUE(std::isnan(power(1.0f, INFINITY)));  // Java: NaN where C's pow gives 1
  EXPECT_EQ(power(NAN, 0.0f), 1.0f);
}

// Java's % on doubles is exact and keeps the dividend's sign: the values
// are Python's math.fmod of the same 32-bit operands.
TEST_F(RuntimeArith, ModOfFloatsIsJavasExactRemainder) {
  auto mod = [&](float x, float y) { return floatOf(eval(Op(ASLC_OP_MOD, Float(x), Float(y)))); };
  EXPECT_EQ(mod(7.5f, 2.0f), 1.5f);
  EXPECT_EQ(mod(-7.5f, 2.0f), -1.5f);
  EXPECT_EQ(mod(123456.789f, 0.1f), 0.08722285181283951f);
  EXPECT_EQ(mod(1e30f, 7.0f), 1.0f);
  EXPECT_EQ(mod(3.4e38f, 3.0f), 2.0f);
  EXPECT_EQ(mod(1e-40f, 3e-41f), 9.99826454295757e-42f);  // subnormals
  EXPECT_EQ(mod(2.0f, INFINITY), 2.0f);
  EXPECT_TRUE(std::isnan(mod(INFINITY, 2.0f)));
  EXPECT_TRUE(std::isnan(mod(2.0f, 0.0f)));
  EXPECT_EQ(floatOf(eval(Op(ASLC_OP_MOD, Int(7), Float(2.5f)))), 2.0f);
}

// Java's div is (int) x / (int) y: each operand truncated (NaN to 0,
// saturating), then an int division.
TEST_F(RuntimeArith, DivOfFloatsTruncatesEachOperandFirst) {
  EXPECT_EQ(evalInt(Op(ASLC_OP_IDIV, Float(7.9f), Int(2))), 3);
  EXPECT_EQ(evalInt(Op(ASLC_OP_IDIV, Float(-7.9f), Float(2.5f))), -3);  // -7 / 2
  EXPECT_EQ(evalInt(Op(ASLC_OP_IDIV, Float(1e20f), Int(3))), 715827882);  // INT32_MAX / 3
  EXPECT_EQ(evalInt(Op(ASLC_OP_IDIV, Float(NAN), Int(3))), 0);
  EXPECT_EQ(holds(Op(ASLC_OP_UNIFY, Var(0), Op(ASLC_OP_IDIV, Int(5), Float(0.5f)))), 0u);  // 5 / 0
  EXPECT_TRUE(g_hooks.faults.empty());
}

TEST_F(RuntimeArith, PowerWithAHugeIntegralExponentOverflowsToInfinity) {
  // 1.0e10 is an integral exponent (every float above 2^24 is an integer);
  // Math.pow(2, 1e10) is +Infinity, as is the float 2^(10^10).
  aslc_cell v = eval(Op(ASLC_OP_POW, Int(2), Float(1.0e10f)));
  EXPECT_EQ(v.tag, ASLC_FLOAT);
  EXPECT_EQ(floatOf(v), INFINITY);
  EXPECT_TRUE(g_hooks.faults.empty());
}

TEST_F(RuntimeArith, ArithmeticOnAnUnboundVariableFailsWithoutAFault) {
  // Y = X + 1 with X unbound.
  EXPECT_EQ(holds(Op(ASLC_OP_UNIFY, Var(1), Op(ASLC_OP_ADD, Var(0), Int(1)))), 0u);
  EXPECT_EQ(vars[1].tag, ASLC_FREE);
  EXPECT_TRUE(g_hooks.faults.empty());
}

TEST_F(RuntimeArith, LessThanAndGreaterOrEqualOnNumbers) {
  EXPECT_EQ(holds(Op(ASLC_OP_LT, Int(3), Int(4))), 1u);
  EXPECT_EQ(holds(Op(ASLC_OP_LT, Int(4), Int(3))), 0u);
  EXPECT_EQ(holds(Op(ASLC_OP_LT, Int(3), Int(3))), 0u);
  EXPECT_EQ(holds(Op(ASLC_OP_LT, Int(-1), Int(0))), 1u);
  EXPECT_EQ(holds(Op(ASLC_OP_LT, Int(3), Float(3.5f))), 1u);
  EXPECT_EQ(holds(Op(ASLC_OP_GE, Int(4), Int(4))), 1u);
  EXPECT_EQ(holds(Op(ASLC_OP_GE, Int(3), Int(4))), 0u);
  EXPECT_EQ(holds(Op(ASLC_OP_GE, Float(4.5f), Int(4))), 1u);
  EXPECT_EQ(holds(Op(ASLC_OP_GT, Int(5), Int(4))), 1u);
  EXPECT_EQ(holds(Op(ASLC_OP_LE, Int(5), Int(4))), 0u);
  vars[0] = Int(10)[0];
  EXPECT_EQ(holds(Op(ASLC_OP_GT, Var(0), Op(ASLC_OP_MUL, Int(3), Int(3)))), 1u);  // 10 > 9
}

TEST_F(RuntimeArith, OrderOnAtomsIsAlphabetical) {
  EXPECT_EQ(holds(Op(ASLC_OP_LT, Atom(kA), Atom(kB))), 1u);
  EXPECT_EQ(holds(Op(ASLC_OP_LT, Atom(kB), Atom(kA))), 0u);
  EXPECT_EQ(holds(Op(ASLC_OP_GE, Atom(kB), Atom(kA))), 1u);
  EXPECT_EQ(holds(Op(ASLC_OP_GE, Atom(kA), Atom(kA))), 1u);
  // "h" < "hello": a prefix comes first. "hello" < "k", though hello's
  // index in the atom table is the larger.
  EXPECT_EQ(holds(Op(ASLC_OP_LT, Atom(kH), Atom(kHello))), 1u);
  EXPECT_EQ(holds(Op(ASLC_OP_LT, Atom(kHello), Atom(kK))), 1u);
  EXPECT_EQ(holds(Op(ASLC_OP_GE, Atom(kK), Atom(kHello))), 1u);
}

TEST_F(RuntimeArith, EqualityOfNumbersIsByValue) {
  EXPECT_EQ(holds(Op(ASLC_OP_EQ, Int(1), Float(1.0f))), 1u);
  EXPECT_EQ(holds(Op(ASLC_OP_EQ, Int(1), Int(2))), 0u);
  EXPECT_EQ(holds(Op(ASLC_OP_NE, Int(1), Int(2))), 1u);
  EXPECT_EQ(holds(Op(ASLC_OP_NE, Int(1), Float(1.0f))), 0u);
  EXPECT_EQ(holds(Op(ASLC_OP_EQ, Op(ASLC_OP_ADD, Int(3), Int(4)), Int(7))), 1u);
}

TEST_F(RuntimeArith, EqualityOfAtomsAndStructures) {
  EXPECT_EQ(holds(Op(ASLC_OP_EQ, Atom(kA), Atom(kA))), 1u);
  EXPECT_EQ(holds(Op(ASLC_OP_EQ, Atom(kA), Atom(kB))), 0u);
  EXPECT_EQ(holds(Op(ASLC_OP_NE, Atom(kA), Atom(kB))), 1u);
  EXPECT_EQ(holds(Op(ASLC_OP_NE, Atom(kA), Atom(kA))), 0u);
  EXPECT_EQ(holds(Op(ASLC_OP_EQ, Atom(kA), Str(kStrA))), 0u);
  Cells f1 = Struct(kF, {Atom(kA), Struct(kG, {Int(1)})});
  Cells f2 = Struct(kF, {Atom(kA), Struct(kG, {Int(2)})});
  EXPECT_EQ(holds(Op(ASLC_OP_EQ, f1, f1)), 1u);
  EXPECT_EQ(holds(Op(ASLC_OP_EQ, f1, f2)), 0u);
  EXPECT_EQ(holds(Op(ASLC_OP_NE, f1, f2)), 1u);
}

TEST_F(RuntimeArith, UnboundVariableIsNotIdenticalToAValue) {
  // Jason's == does not bind: X == 3 is false with X free, X \== 3 true.
  EXPECT_EQ(holds(Op(ASLC_OP_EQ, Var(0), Int(3))), 0u);
  EXPECT_EQ(holds(Op(ASLC_OP_NE, Var(0), Int(3))), 1u);
  EXPECT_EQ(vars[0].tag, ASLC_FREE);
}

TEST_F(RuntimeArith, RelationOnAnUnboundVariableIsFalse) {
  EXPECT_EQ(holds(Op(ASLC_OP_LT, Var(0), Int(3))), 0u);
  EXPECT_EQ(holds(Op(ASLC_OP_GE, Var(0), Int(3))), 0u);
  EXPECT_TRUE(g_hooks.faults.empty());
}

TEST_F(RuntimeArith, ConjunctionBindsThenTests) {
  // X = 1 & X > 0: X = 1.
  EXPECT_EQ(holds(Op(ASLC_OP_AND, Op(ASLC_OP_UNIFY, Var(0), Int(1)), Op(ASLC_OP_GT, Var(0), Int(0)))), 1u);
  EXPECT_EQ(vars[0].tag, ASLC_INT);
  EXPECT_EQ(vars[0].value, 1u);
}

TEST_F(RuntimeArith, FalseConjunctionUndoesItsBindings) {
  // X = 1 & X > 5 fails; X stays free.
  EXPECT_EQ(holds(Op(ASLC_OP_AND, Op(ASLC_OP_UNIFY, Var(0), Int(1)), Op(ASLC_OP_GT, Var(0), Int(5)))), 0u);
  EXPECT_EQ(vars[0].tag, ASLC_FREE);
  EXPECT_EQ(trail.count, 0u);
}

TEST_F(RuntimeArith, DisjunctionHoldsWhenEitherSideHolds) {
  EXPECT_EQ(holds(Op(ASLC_OP_OR, Op(ASLC_OP_GT, Int(3), Int(4)), Op(ASLC_OP_GT, Int(2), Int(1)))), 1u);
  EXPECT_EQ(holds(Op(ASLC_OP_OR, Op(ASLC_OP_GT, Int(3), Int(4)), Op(ASLC_OP_GT, Int(1), Int(2)))), 0u);
  // X > 5 | X = 2 with X free: the left side is false, the right binds X = 2.
  EXPECT_EQ(holds(Op(ASLC_OP_OR, Op(ASLC_OP_GT, Var(0), Int(5)), Op(ASLC_OP_UNIFY, Var(0), Int(2)))), 1u);
  EXPECT_EQ(vars[0].tag, ASLC_INT);
  EXPECT_EQ(vars[0].value, 2u);
}

// Jason's logical consequence enumerates the solutions of `|` and `&` tries
// each: in (X = 1 | X = 2) & X > 1 the first solution X = 1 fails X > 1, the
// second X = 2 passes, so the formula holds with X = 2.
// ------------------------------------------------------------------ functions

// The frontend's table names the runtime's functions by their place in
// enum aslc_function.
TEST(RuntimeFunctions, IdsAreTheFrontendTable) {
  auto id = [](std::string_view name, std::size_t arity) {
    const aslc::CompiledFunction* f = aslc::compiledFunction(name, arity);
    EXPECT_NE(f, nullptr) << name;
    return f ? int{f->runtimeId} : -1;
  };
  EXPECT_EQ(id("math.abs", 1), ASLC_FN_ABS);
  EXPECT_EQ(id("math.max", 2), ASLC_FN_MAX);
  EXPECT_EQ(id("math.min", 2), ASLC_FN_MIN);
  EXPECT_EQ(id("math.max", 1), ASLC_FN_MAX_LIST);
  EXPECT_EQ(id("math.min", 1), ASLC_FN_MIN_LIST);
  EXPECT_EQ(id("math.round", 1), ASLC_FN_ROUND);
  EXPECT_EQ(id("math.floor", 1), ASLC_FN_FLOOR);
  EXPECT_EQ(id("math.ceil", 1), ASLC_FN_CEIL);
  EXPECT_EQ(id("math.sqrt", 1), ASLC_FN_SQRT);
  EXPECT_EQ(id("math.log", 1), ASLC_FN_LOG);
  EXPECT_EQ(id("math.sin", 1), ASLC_FN_SIN);
  EXPECT_EQ(id("math.cos", 1), ASLC_FN_COS);
  EXPECT_EQ(id("math.tan", 1), ASLC_FN_TAN);
  EXPECT_EQ(id("math.asin", 1), ASLC_FN_ASIN);
  EXPECT_EQ(id("math.acos", 1), ASLC_FN_ACOS);
  EXPECT_EQ(id("math.atan", 1), ASLC_FN_ATAN);
  EXPECT_EQ(id("math.e", 0), ASLC_FN_E);
  EXPECT_EQ(id("math.pi", 0), ASLC_FN_PI);
  EXPECT_EQ(id("math.sum", 1), ASLC_FN_SUM);
  EXPECT_EQ(id("math.average", 1), ASLC_FN_AVERAGE);
  EXPECT_EQ(id("math.mean", 1), ASLC_FN_MEAN);
  EXPECT_EQ(id("math.median", 1), ASLC_FN_MEDIAN);
  EXPECT_EQ(id("math.std_dev", 1), ASLC_FN_STD_DEV);
  EXPECT_EQ(id(".length", 1), ASLC_FN_LENGTH);
  EXPECT_EQ(id("math.random", 0), ASLC_FN_RANDOM);
  EXPECT_EQ(id("math.random", 1), ASLC_FN_RANDOM_SCALED);
  EXPECT_EQ(id("system.time", 0), ASLC_FN_TIME);
  EXPECT_EQ(aslc::compiledFunctions().size(), std::size_t{ASLC_FN_TIME} + 1);
}

class RuntimeFunction : public RuntimeArith {
 protected:
  float unary(uint32_t id, float x) { return floatOf(eval(Fn(id, {Float(x)}))); }
  // Faults with ASLC_FAULT_UNSUPPORTED: Jason reports an error there.
  void expectUnsupported(const Cells& call) {
    aslc_rt_init(&prog);
    g_hooks.faults.clear();
    aslc_cell out{};
    EXPECT_EQ(aslc_rt_value(&prog, call.data(), vars, &out), 0u);
    ASSERT_EQ(g_hooks.faults.size(), 1u);
    EXPECT_EQ(g_hooks.faults[0].second, ASLC_FAULT_UNSUPPORTED);
    g_hooks.faults.clear();
  }
};

// Deterministic float samples: every exponent, scattered mantissas.
std::vector<float> samples(float low, float high) {
  std::vector<float> out;
  uint32_t x = 12345;
  for (int k = 0; k < 20000; ++k) {
    x = x * 1103515245u + 12345u;
    uint32_t bits = x;
    float f;
    std::memcpy(&f, &bits, sizeof f);
    if (f >= low && f <= high) out.push_back(f);
  }
  for (float f : {low, high, 0.0f, 1.0f, -1.0f, 0.5f}) {
    if (f >= low && f <= high) out.push_back(f);
  }
  return out;
}

int ulpsApart(float a, float b) {
  int32_t x, y;
  std::memcpy(&x, &a, sizeof x);
  std::memcpy(&y, &b, sizeof y);
  if ((x < 0) != (y < 0)) return a == b ? 0 : 1 << 30;
  return std::abs(x - y);
}

// math.sqrt is Math.sqrt correctly rounded to a float: the host's sqrt in
// doubles, rounded once, is the reference (a double root of a float is
// never a rounding tie for floats). Subnormals and 0, -0, inf, NaN too.
TEST_F(RuntimeFunction, SqrtIsCorrectlyRounded) {
  for (float x : samples(0.0f, 3.4e38f)) {
    ASSERT_EQ(unary(ASLC_FN_SQRT, x), static_cast<float>(std::sqrt(static_cast<double>(x)))) << x;
  }
  EXPECT_EQ(unary(ASLC_FN_SQRT, 16.0f), 4.0f);
  EXPECT_EQ(floatOf(eval(Fn(ASLC_FN_SQRT, {Int(2)}))), 1.41421353816986083984375f);
  EXPECT_EQ(unary(ASLC_FN_SQRT, 1.4e-45f), static_cast<float>(std::sqrt(static_cast<double>(1.4e-45f))));
  EXPECT_TRUE(std::signbit(unary(ASLC_FN_SQRT, -0.0f)));
  EXPECT_EQ(unary(ASLC_FN_SQRT, INFINITY), INFINITY);
  EXPECT_TRUE(std::isnan(unary(ASLC_FN_SQRT, -1.0f)));
  EXPECT_TRUE(std::isnan(unary(ASLC_FN_SQRT, NAN)));
}

// The others within a few units in the last place of the double result
// rounded to a float (the host's libm as the reference): two for one
// series, three where two results are divided or composed.
TEST_F(RuntimeFunction, TranscendentalsAreWithinAFewUlps) {
  struct Case {
    uint32_t id;
    double (*reference)(double);
    float low, high;
    int ulps;
  };
  const Case cases[] = {
      {ASLC_FN_LOG, std::log, 0.0f, 3.4e38f, 2},       {ASLC_FN_SIN, std::sin, -8191.0f, 8191.0f, 2},
      {ASLC_FN_COS, std::cos, -8191.0f, 8191.0f, 2},   {ASLC_FN_TAN, std::tan, -8191.0f, 8191.0f, 3},
      {ASLC_FN_ATAN, std::atan, -3.4e38f, 3.4e38f, 2}, {ASLC_FN_ASIN, std::asin, -1.0f, 1.0f, 3},
      {ASLC_FN_ACOS, std::acos, -1.0f, 1.0f, 3},
  };
  for (const Case& c : cases) {
    int worst = 0;
    for (float x : samples(c.low, c.high)) {
      float expected = static_cast<float>(c.reference(static_cast<double>(x)));
      int apart = ulpsApart(unary(c.id, x), expected);
      // Near a zero of sin, cos or tan the reduction's absolute error is
      // what counts.
      if (apart > c.ulps && std::fabs(expected) < 1e-3f) apart = std::fabs(unary(c.id, x) - expected) < 1e-9f ? 0 : apart;
      worst = std::max(worst, apart);
      EXPECT_LE(apart, c.ulps) << "function " << c.id << " of " << x << ": " << unary(c.id, x) << " for " << expected;
      if (apart > c.ulps) break;
    }
    EXPECT_LE(worst, c.ulps) << "function " << c.id;
  }
  // Where Jason's result is a whole number, exactly that.
  EXPECT_EQ(unary(ASLC_FN_LOG, 1.0f), 0.0f);
  EXPECT_EQ(unary(ASLC_FN_SIN, 0.0f), 0.0f);
  EXPECT_EQ(unary(ASLC_FN_COS, 0.0f), 1.0f);
  EXPECT_EQ(unary(ASLC_FN_TAN, 0.0f), 0.0f);
  EXPECT_EQ(unary(ASLC_FN_ASIN, 0.0f), 0.0f);
  EXPECT_EQ(unary(ASLC_FN_ACOS, 1.0f), 0.0f);
  EXPECT_EQ(unary(ASLC_FN_ATAN, 0.0f), 0.0f);
  EXPECT_EQ(unary(ASLC_FN_LOG, 0.0f), -INFINITY);
  EXPECT_TRUE(std::isnan(unary(ASLC_FN_LOG, -1.0f)));
  EXPECT_TRUE(std::isnan(unary(ASLC_FN_ASIN, 1.5f)));
  EXPECT_TRUE(std::isnan(unary(ASLC_FN_SIN, INFINITY)));
  EXPECT_TRUE(g_hooks.faults.empty());
  // An angle the single-precision reduction cannot take stops the agent.
  expectUnsupported(Fn(ASLC_FN_SIN, {Float(8192.0f)}));
  expectUnsupported(Fn(ASLC_FN_TAN, {Int(-100000)}));
}

// Java's Math.round, Math.floor and Math.ceil on doubles; a whole result is
// an int where 32 bits hold it.
TEST_F(RuntimeFunction, RoundFloorCeil) {
  auto whole = [&](uint32_t id, Cells x) { return evalInt(Fn(id, {std::move(x)})); };
  EXPECT_EQ(whole(ASLC_FN_ROUND, Float(2.5f)), 3);
  EXPECT_EQ(whole(ASLC_FN_ROUND, Float(-2.5f)), -2);  // floor(x + 1/2)
  EXPECT_EQ(whole(ASLC_FN_ROUND, Float(0.49999997f)), 0);  // x + 0.5 would round up in floats
  EXPECT_EQ(whole(ASLC_FN_ROUND, Float(-0.4f)), 0);
  EXPECT_EQ(whole(ASLC_FN_ROUND, Float(NAN)), 0);
  EXPECT_EQ(whole(ASLC_FN_ROUND, Int(-7)), -7);
  EXPECT_EQ(whole(ASLC_FN_FLOOR, Float(-2.5f)), -3);
  EXPECT_EQ(whole(ASLC_FN_FLOOR, Float(2.9f)), 2);
  EXPECT_EQ(whole(ASLC_FN_CEIL, Float(2.1f)), 3);
  EXPECT_EQ(whole(ASLC_FN_CEIL, Float(-2.9f)), -2);
  EXPECT_EQ(whole(ASLC_FN_FLOOR, Float(8388607.5f)), 8388607);  // the largest float with a fraction
  EXPECT_EQ(whole(ASLC_FN_CEIL, Float(0.0f)), 0);
  // Math.ceil(-0.5) is -0.0: a float, so that 1 / it is -Infinity.
  aslc_cell negativeZero = eval(Fn(ASLC_FN_CEIL, {Float(-0.5f)}));
  EXPECT_EQ(negativeZero.tag, ASLC_FLOAT);
  EXPECT_TRUE(std::signbit(floatOf(negativeZero)));
  // Beyond 32 bits: the whole float itself, as Jason's double prints.
  aslc_cell big = eval(Fn(ASLC_FN_FLOOR, {Float(1e10f)}));
  EXPECT_EQ(big.tag, ASLC_FLOAT);
  EXPECT_EQ(floatOf(big), 1e10f);
  EXPECT_EQ(eval(Fn(ASLC_FN_ROUND, {Float(-1e12f)})).tag, ASLC_FLOAT);
  EXPECT_TRUE(std::isnan(floatOf(eval(Fn(ASLC_FN_FLOOR, {Float(NAN)})))));
  EXPECT_TRUE(g_hooks.faults.empty());
  // Math.round saturates at a long's ends, which no 32-bit value prints as.
  expectUnsupported(Fn(ASLC_FN_ROUND, {Float(1e19f)}));
  expectUnsupported(Fn(ASLC_FN_ROUND, {Float(INFINITY)}));
}

TEST_F(RuntimeFunction, AbsMaxMin) {
  EXPECT_EQ(evalInt(Fn(ASLC_FN_ABS, {Int(-3)})), 3);
  EXPECT_EQ(floatOf(eval(Fn(ASLC_FN_ABS, {Float(-2.5f)}))), 2.5f);
  EXPECT_FALSE(std::signbit(floatOf(eval(Fn(ASLC_FN_ABS, {Float(-0.0f)})))));
  EXPECT_EQ(evalInt(Fn(ASLC_FN_MAX, {Int(3), Int(7)})), 7);
  EXPECT_EQ(floatOf(eval(Fn(ASLC_FN_MIN, {Int(3), Float(2.5f)}))), 2.5f);
  EXPECT_TRUE(std::isnan(floatOf(eval(Fn(ASLC_FN_MAX, {Float(NAN), Int(1)})))));
  EXPECT_TRUE(std::signbit(floatOf(eval(Fn(ASLC_FN_MIN, {Int(0), Float(-0.0f)})))));
  // A list first: its largest number (Jason skips the rest), even with two arguments.
  EXPECT_EQ(evalInt(Fn(ASLC_FN_MAX_LIST, {List({Int(3), Atom(kA), Int(5), Str(kStrA)})})), 5);
  EXPECT_EQ(evalInt(Fn(ASLC_FN_MAX, {List({Int(3), Int(9)}), Int(100)})), 9);
  EXPECT_EQ(evalInt(Fn(ASLC_FN_MIN_LIST, {List({Int(3), Op(ASLC_OP_NEG, Int(4)), Float(2.5f)})})), -4);
  EXPECT_TRUE(g_hooks.faults.empty());
  expectUnsupported(Fn(ASLC_FN_ABS, {Int(INT32_MIN)}));  // 2^31 in Jason
  // Jason's largest starts at Double.MIN_VALUE (4.9E-324), its least at
  // Double.MAX_VALUE: no 32-bit number is either.
  expectUnsupported(Fn(ASLC_FN_MAX_LIST, {List({Int(-3), Int(0)})}));
  expectUnsupported(Fn(ASLC_FN_MIN_LIST, {Nil()}));
  expectUnsupported(Fn(ASLC_FN_MAX_LIST, {Int(3)}));  // Jason: an index out of bounds
  expectUnsupported(Fn(ASLC_FN_MAX, {Int(3), List({Int(1)})}));
  expectUnsupported(Fn(ASLC_FN_ABS, {Atom(kA)}));
}

TEST_F(RuntimeFunction, ListFolds) {
  EXPECT_EQ(evalInt(Fn(ASLC_FN_SUM, {List({Int(1), Int(2), Atom(kA), Int(3)})})), 6);
  EXPECT_EQ(floatOf(eval(Fn(ASLC_FN_SUM, {List({Int(1), Float(0.5f)})}))), 1.5f);
  EXPECT_EQ(evalInt(Fn(ASLC_FN_SUM, {Nil()})), 0);
  EXPECT_EQ(floatOf(eval(Fn(ASLC_FN_AVERAGE, {List({Int(1), Int(2), Int(3), Int(4)})}))), 2.5f);
  EXPECT_TRUE(std::isnan(floatOf(eval(Fn(ASLC_FN_AVERAGE, {Nil()})))));  // 0 / 0
  EXPECT_EQ(floatOf(eval(Fn(ASLC_FN_MEAN, {List({Int(2), Int(4)})}))), 3.0f);
  EXPECT_EQ(evalInt(Fn(ASLC_FN_MEDIAN, {List({Int(5), Int(1), Int(3)})})), 3);
  EXPECT_EQ(floatOf(eval(Fn(ASLC_FN_MEDIAN, {List({Int(4), Int(1), Int(3), Int(2)})}))), 2.5f);
  EXPECT_EQ(evalInt(Fn(ASLC_FN_MEDIAN, {List({Int(2), Int(1), Int(4), Int(6)})})), 3);  // (2 + 4) / 2
  EXPECT_EQ(floatOf(eval(Fn(ASLC_FN_MEDIAN, {List({Float(1.5f), Int(-7), Float(0.25f)})}))), 0.25f);
  EXPECT_EQ(floatOf(eval(Fn(ASLC_FN_STD_DEV, {List({Int(2), Int(4), Int(6)})}))), 2.0f);
  EXPECT_TRUE(std::isnan(floatOf(eval(Fn(ASLC_FN_STD_DEV, {List({Int(2)})})))));  // 0 / 0
  EXPECT_EQ(evalInt(Fn(ASLC_FN_LENGTH, {List({Atom(kA), Struct(kF, {Int(1)}), Nil()})})), 3);
  EXPECT_EQ(evalInt(Fn(ASLC_FN_LENGTH, {Nil()})), 0);
  EXPECT_EQ(evalInt(Fn(ASLC_FN_LENGTH, {Str(kStrUnicode)})), 7);
  EXPECT_EQ(evalInt(Fn(ASLC_FN_LENGTH, {Str(kStrEmpty)})), 0);
  EXPECT_TRUE(g_hooks.faults.empty());
  expectUnsupported(Fn(ASLC_FN_SUM, {List({Int(INT32_MAX), Int(1)})}));  // exact in Jason
  expectUnsupported(Fn(ASLC_FN_MEDIAN, {Nil()}));
  expectUnsupported(Fn(ASLC_FN_MEDIAN, {List({Int(1), Atom(kA)})}));
  expectUnsupported(Fn(ASLC_FN_MEAN, {Nil()}));
  expectUnsupported(Fn(ASLC_FN_LENGTH, {Int(3)}));
  expectUnsupported(Fn(ASLC_FN_SUM, {List({Op(ASLC_OP_ADD, Int(1), Int(2))})}));  // the frontend keeps these out
}

// A list argument held by a variable, or a written list with variables:
// their values; an unbound one fails the formula as arithmetic on an
// unbound variable does.
TEST_F(RuntimeFunction, ListsThroughVariables) {
  Cells list = List({Int(4), Int(6)});
  std::memcpy(&vars[0], list.data(), list.size() * sizeof list[0]);
  vars[5] = Int(10)[0];
  EXPECT_EQ(evalInt(Fn(ASLC_FN_SUM, {RoomVar(0, 5)})), 10);
  EXPECT_EQ(evalInt(Fn(ASLC_FN_SUM, {List({Var(5)}, RoomVar(0, 5))})), 20);
  EXPECT_EQ(evalInt(Fn(ASLC_FN_LENGTH, {List({Var(5), Int(1)}, RoomVar(0, 5))})), 4);
  EXPECT_EQ(evalInt(Op(ASLC_OP_ADD, Fn(ASLC_FN_ABS, {Op(ASLC_OP_SUB, Int(1), Var(5))}), Int(1))), 10);
  aslc_cell out{};
  EXPECT_EQ(aslc_rt_value(&prog, Fn(ASLC_FN_SUM, {List({Int(1), Var(7)})}).data(), vars, &out), 0u);
  EXPECT_EQ(aslc_rt_value(&prog, Fn(ASLC_FN_SUM, {List({Int(1)}, Var(7))}).data(), vars, &out), 0u);
  EXPECT_EQ(aslc_rt_value(&prog, Fn(ASLC_FN_ABS, {Var(7)}).data(), vars, &out), 0u);
  EXPECT_EQ(aslc_rt_value(&prog, Fn(ASLC_FN_LENGTH, {List({Struct(kF, {Var(7)})})}).data(), vars, &out), 0u);
  EXPECT_TRUE(g_hooks.faults.empty());
  // X = math.abs(-2) binds 2; a program with no function call has none.
  EXPECT_EQ(holds(Op(ASLC_OP_UNIFY, Var(8), Fn(ASLC_FN_ABS, {Int(-2)}))), 1u);
  EXPECT_EQ(static_cast<int32_t>(vars[8].value), 2);
  prog.flags &= ~uint32_t{ASLC_PROGRAM_FUNCTIONS};
  EXPECT_EQ(aslc_rt_value(&prog, Fn(ASLC_FN_PI).data(), vars, &out), 0u);
}

TEST_F(RuntimeArith, ConjunctionRetriesTheNextSolutionOfADisjunction) {
  Cells either = Op(ASLC_OP_OR, Op(ASLC_OP_UNIFY, Var(0), Int(1)), Op(ASLC_OP_UNIFY, Var(0), Int(2)));
  EXPECT_EQ(holds(Op(ASLC_OP_AND, either, Op(ASLC_OP_GT, Var(0), Int(1)))), 1u);
  EXPECT_EQ(vars[0].tag, ASLC_INT);
  EXPECT_EQ(vars[0].value, 2u);
}

TEST_F(RuntimeArith, NotIsNegationAsFailureAndKeepsNoBindings) {
  // not (X = 1) with X free: X = 1 holds, so the negation is false, and X stays free.
  EXPECT_EQ(holds(Op(ASLC_OP_NOT, Op(ASLC_OP_UNIFY, Var(0), Int(1)))), 0u);
  EXPECT_EQ(vars[0].tag, ASLC_FREE);
  EXPECT_EQ(trail.count, 0u);
  EXPECT_EQ(holds(Op(ASLC_OP_NOT, Op(ASLC_OP_GT, Int(3), Int(4)))), 1u);
  // X = 1 & not (X > 5).
  EXPECT_EQ(holds(Op(ASLC_OP_AND, Op(ASLC_OP_UNIFY, Var(0), Int(1)), Op(ASLC_OP_NOT, Op(ASLC_OP_GT, Var(0), Int(5))))),
            1u);
  EXPECT_EQ(vars[0].value, 1u);
}

TEST_F(RuntimeArith, UnifyOfGroundStructures) {
  // f(X, 2) = f(1, 2): X = 1; f(X, 2) = f(1, 3) fails and leaves X free.
  EXPECT_EQ(holds(Op(ASLC_OP_UNIFY, Struct(kF, {Var(0), Int(2)}), Struct(kF, {Int(1), Int(3)}))), 0u);
  EXPECT_EQ(vars[0].tag, ASLC_FREE);
  EXPECT_EQ(holds(Op(ASLC_OP_UNIFY, Struct(kF, {Var(0), Int(2)}), Struct(kF, {Int(1), Int(2)}))), 1u);
  EXPECT_EQ(vars[0].value, 1u);
}

// ==================================================================== printing

class RuntimePrint : public Runtime {
 protected:
  void SetUp() override {
    Runtime::SetUp();
    build();
    aslc_rt_init(&prog);
  }
  // .print(args...): what it writes.
  std::string print(std::initializer_list<Cells> args) {
    Cells all = Seq(args);
    g_hooks.out.clear();
    aslc_rt_print(&prog, all.data(), static_cast<uint32_t>(args.size()), vars);
    return g_hooks.out;
  }
};

TEST_F(RuntimePrint, Integers) {
  EXPECT_EQ(print({Int(42)}), "42\n");
  EXPECT_EQ(print({Int(0)}), "0\n");
}

TEST_F(RuntimePrint, NegativeIntegers) {
  EXPECT_EQ(print({Int(-7)}), "-7\n");
  EXPECT_EQ(print({Int(INT32_MIN)}), "-2147483648\n");
}

TEST_F(RuntimePrint, FloatsPrintMinimally) {
  EXPECT_EQ(print({Float(3.5f)}), "3.5\n");
  EXPECT_EQ(print({Float(2.0f)}), "2\n");  // Jason: 3.0 prints 3
  EXPECT_EQ(print({Float(-0.5f)}), "-0.5\n");
}

TEST_F(RuntimePrint, Atoms) { EXPECT_EQ(print({Atom(kHello)}), "hello\n"); }

TEST_F(RuntimePrint, StringsAreBareAtTheTopLevel) { EXPECT_EQ(print({Str(kStrHi)}), "hi\n"); }

TEST_F(RuntimePrint, StringsAreQuotedInsideLists) {
  EXPECT_EQ(print({List({Str(kStrA), Str(kStrB), Atom(kC)})}), "[\"a\",\"b\",c]\n");
}

TEST_F(RuntimePrint, StringsAreQuotedInsideStructures) {
  EXPECT_EQ(print({Struct(kF, {Str(kStrHi), Atom(kA)})}), "f(\"hi\",a)\n");
}

TEST_F(RuntimePrint, NestedStructures) {
  EXPECT_EQ(print({Struct(kF, {Atom(kA), Struct(kG, {Int(1)})})}), "f(a,g(1))\n");
}

TEST_F(RuntimePrint, Lists) {
  EXPECT_EQ(print({List({Int(1), Int(2), Int(3)})}), "[1,2,3]\n");
  EXPECT_EQ(print({Nil()}), "[]\n");
  EXPECT_EQ(print({List({Float(1.5f), Float(2.0f)})}), "[1.5,2]\n");
  EXPECT_EQ(print({List({List({Int(1)}), Nil()})}), "[[1],[]]\n");
  EXPECT_EQ(print({Struct(kF, {List({Atom(kA)})})}), "f([a])\n");
}

TEST_F(RuntimePrint, StrongNegationKeepsItsTilde) {
  // ~b is the atom "~b"; ~b(1) the structure with functor "~b".
  EXPECT_EQ(print({Atom(kNegB)}), "~b\n");
  EXPECT_EQ(print({Struct(kNegB, {Int(1)})}), "~b(1)\n");
}

TEST_F(RuntimePrint, SeveralArgumentsAreConcatenated) {
  EXPECT_EQ(print({Atom(kA), Int(1), Str(kStrHi), Struct(kF, {Atom(kX)})}), "a1hif(x)\n");
}

TEST_F(RuntimePrint, EmptyStringPrintsAnEmptyLine) {
  EXPECT_EQ(print({Str(kStrEmpty)}), "\n");
  EXPECT_EQ(print({}), "\n");  // .print() with no arguments
}

TEST_F(RuntimePrint, UnboundVariablePrintsAnUnderscore) {
  EXPECT_EQ(print({Var(0)}), "_\n");
  EXPECT_EQ(print({Struct(kF, {Var(0)})}), "f(_)\n");
}

TEST_F(RuntimePrint, BoundVariablesAndArithmeticPrintTheirValues) {
  vars[0] = Int(5)[0];
  EXPECT_EQ(print({Atom(kX), Var(0)}), "x5\n");
  EXPECT_EQ(print({Op(ASLC_OP_ADD, Var(0), Int(2))}), "7\n");
  EXPECT_EQ(print({Struct(kF, {Var(0), Op(ASLC_OP_DIV, Int(7), Int(2))})}), "f(5,3.5)\n");
}

TEST_F(RuntimePrint, LongOutputIsWrittenWhole) {
  std::string expected = std::string(kStrings[kStrLong]) + "\n";
  ASSERT_EQ(expected.size(), 151u);
  EXPECT_EQ(print({Str(kStrLong)}), expected);
  EXPECT_EQ(print({Str(kStrLong), Int(1), Str(kStrLong)}),
            std::string(kStrings[kStrLong]) + "1" + kStrings[kStrLong] + "\n");
}

TEST_F(RuntimePrint, TermTooLargeToPrintFaults) {
  // A list of 20 numbers is 41 cells: more than the printer's 32 scratch cells.
  std::vector<Cells> items;
  for (int32_t k = 0; k < 20; ++k) items.push_back(Int(k));
  EXPECT_EQ(print({List(items)}), "");
  EXPECT_EQ(faults(), std::vector<aslc_fault>{ASLC_FAULT_TERM_TOO_LARGE});
}

// ==================================================================== beliefs

// A queued event: trigger, owner, first argument (0 for none).
struct Posted {
  uint16_t trigger, owner;
  int32_t arg;
  bool operator==(const Posted&) const = default;
};
void PrintTo(const Posted& e, std::ostream* out) {
  *out << "{trigger " << e.trigger << ", owner " << e.owner << ", arg " << e.arg << "}";
}
constexpr uint16_t kNoOwner = ASLC_NONE;

class RuntimeBeliefs : public Runtime {
 protected:
  uint32_t b = 0, p = 0, q = 0;  // b/1 (capacity 3), the percepts p/1 and q/0
  uint16_t addB = 0, delB = 0, addP = 0, delP = 0, addQ = 0, delQ = 0;

  void SetUp() override {
    Runtime::SetUp();
    eventCapacity = 8;
    eventCells = 1;
    b = predicate(kB, 1, 1, 3);
    p = predicate(kP, 1, 1, 1);
    q = predicate(kQ, 0, 0, 1);
    addB = predicates[b].add_trigger;
    delB = predicates[b].remove_trigger;
    addP = predicates[p].add_trigger;
    delP = predicates[p].remove_trigger;
    addQ = predicates[q].add_trigger;
    delQ = predicates[q].remove_trigger;
  }

  // +b(n) / -b(...) / -+b(n) in a plan body of intention `by`.
  uint32_t add(int32_t n, uint32_t by = 0) { return aslc_rt_add_belief(&prog, b, Int(n).data(), 1, vars, by); }
  uint32_t remove(const Cells& arg, uint32_t by = 0) { return aslc_rt_remove_belief(&prog, b, arg.data(), 1, vars, by); }
  uint32_t replace(int32_t n, uint32_t by = 0) { return aslc_rt_replace_belief(&prog, b, Int(n).data(), 1, vars, by); }
  void percept(uint32_t present, int32_t n = 0) { aslc_rt_percept(&prog, p, present, Int(n).data()); }

  // The values of b, newest first.
  std::vector<int32_t> heldB() const {
    std::vector<int32_t> out;
    for (uint32_t k = 0; k < held(b); ++k) out.push_back(static_cast<int32_t>(belief(b, k)->value));
    return out;
  }

  void clearEvents() {
    state->event_head = 0;
    state->event_count = 0;
  }

  std::vector<Posted> events() const {
    std::vector<Posted> out;
    for (uint32_t k = 0; k < state->event_count; ++k) {
      const aslc_event* e = queued(k);
      bool noArgs = e->trigger == addQ || e->trigger == delQ;
      out.push_back(Posted{e->trigger, e->owner, noArgs ? 0 : static_cast<int32_t>(e->args[0].value)});
    }
    return out;
  }
};

TEST_F(RuntimeBeliefs, NewestBeliefComesFirst) {
  start();
  add(1);
  add(2);
  add(3);
  EXPECT_EQ(heldB(), (std::vector<int32_t>{3, 2, 1}));
  EXPECT_EQ(state->beliefs_held, 3u);
  // ?b(X) tries index 0 first: X = 3.
  EXPECT_EQ(aslc_rt_belief_match(&prog, b, 0, 0, Var(0).data(), 1, vars, &trail), 1u);
  EXPECT_EQ(vars[0].value, 3u);
  aslc_rt_undo(vars, &trail, 0);
  EXPECT_EQ(aslc_rt_belief_match(&prog, b, 2, 0, Var(0).data(), 1, vars, &trail), 1u);
  EXPECT_EQ(vars[0].value, 1u);
}

TEST_F(RuntimeBeliefs, BeliefMatchComparesAndUndoesOnFailure) {
  start();
  add(1);
  EXPECT_EQ(aslc_rt_belief_match(&prog, b, 0, 0, Int(2).data(), 1, vars, &trail), 0u);
  EXPECT_EQ(aslc_rt_belief_match(&prog, b, 0, 0, Int(1).data(), 1, vars, &trail), 1u);
  EXPECT_EQ(aslc_rt_belief_match(&prog, b, 0, 0, Float(1.0f).data(), 1, vars, &trail), 1u);
  EXPECT_EQ(trail.count, 0u);
}

TEST_F(RuntimeBeliefs, AddingAHeldBeliefChangesNothingAndPostsNothing) {
  start();
  EXPECT_EQ(add(1), uint32_t{ASLC_SUSPEND});
  ASSERT_EQ(state->event_count, 1u);
  EXPECT_EQ(add(1), uint32_t{ASLC_CONTINUE});
  // b(1.0) is b(1): Jason's numbers compare by value.
  EXPECT_EQ(aslc_rt_add_belief(&prog, b, Float(1.0f).data(), 1, vars, 0), uint32_t{ASLC_CONTINUE});
  EXPECT_EQ(state->event_count, 1u);
  EXPECT_EQ(heldB(), std::vector<int32_t>{1});
  EXPECT_EQ(state->beliefs_held, 1u);
}

TEST_F(RuntimeBeliefs, ChangeByAPlanBodyPostsAnInternalEventAndSuspends) {
  start();
  EXPECT_EQ(add(7, 1), uint32_t{ASLC_SUSPEND});
  EXPECT_EQ(events(), (std::vector<Posted>{{addB, 1, 7}}));
  EXPECT_EQ(queued(0)->drop_to, ASLC_NONE);
  EXPECT_EQ(queued(0)->tail, 0u);
}

TEST_F(RuntimeBeliefs, ChangeByAPlanBodyPostsAnEventEvenWithoutARelevantPlan) {
  // The intention waits one cycle for its change whether or not a plan reacts.
  triggers[addB].has_plans = 0;
  triggers[delB].has_plans = 0;
  start();
  EXPECT_EQ(add(7), uint32_t{ASLC_SUSPEND});
  EXPECT_EQ(remove(Int(7)), uint32_t{ASLC_SUSPEND});
  EXPECT_EQ(events(), (std::vector<Posted>{{addB, 0, 7}, {delB, 0, 7}}));
}

TEST_F(RuntimeBeliefs, RemovingAnAbsentBeliefIsNoError) {
  start();
  EXPECT_EQ(remove(Int(5)), uint32_t{ASLC_CONTINUE});
  add(1);
  clearEvents();
  EXPECT_EQ(remove(Int(5)), uint32_t{ASLC_CONTINUE});
  EXPECT_EQ(heldB(), std::vector<int32_t>{1});
  EXPECT_EQ(state->event_count, 0u);
  EXPECT_TRUE(g_hooks.faults.empty());
}

TEST_F(RuntimeBeliefs, RemoveTakesOnlyTheNewestMatchAndBindsIt) {
  start();
  add(1);
  add(2);
  add(3);
  clearEvents();
  // -b(X): the newest, b(3), goes; X = 3.
  EXPECT_EQ(remove(Var(0)), uint32_t{ASLC_SUSPEND});
  EXPECT_EQ(heldB(), (std::vector<int32_t>{2, 1}));
  EXPECT_EQ(vars[0].tag, ASLC_INT);
  EXPECT_EQ(vars[0].value, 3u);
  EXPECT_EQ(events(), (std::vector<Posted>{{delB, 0, 3}}));
  EXPECT_EQ(state->beliefs_held, 2u);
}

TEST_F(RuntimeBeliefs, RemoveOfAValueKeepsTheOthersInOrder) {
  start();
  add(1);
  add(2);
  add(3);
  clearEvents();
  EXPECT_EQ(remove(Int(2)), uint32_t{ASLC_SUSPEND});
  EXPECT_EQ(heldB(), (std::vector<int32_t>{3, 1}));
  EXPECT_EQ(events(), (std::vector<Posted>{{delB, 0, 2}}));
}

TEST_F(RuntimeBeliefs, ReplaceRemovesTheNewestAndAddsAtTheFront) {
  start();
  add(1);
  add(2);
  clearEvents();
  // -+b(7) with b(2), b(1) held: b(2) goes (the removal is an external
  // event), b(7) comes first (internal: the intention waits for it).
  EXPECT_EQ(replace(7), uint32_t{ASLC_SUSPEND});
  EXPECT_EQ(heldB(), (std::vector<int32_t>{7, 1}));
  EXPECT_EQ(events(), (std::vector<Posted>{{delB, kNoOwner, 2}, {addB, 0, 7}}));
}

TEST_F(RuntimeBeliefs, ReplacePostsTheRemovalOnlyWhenAPlanIsRelevant) {
  triggers[delB].has_plans = 0;
  start();
  add(1);
  add(2);
  clearEvents();
  EXPECT_EQ(replace(7), uint32_t{ASLC_SUSPEND});
  EXPECT_EQ(heldB(), (std::vector<int32_t>{7, 1}));
  EXPECT_EQ(events(), (std::vector<Posted>{{addB, 0, 7}}));
}

TEST_F(RuntimeBeliefs, ReplaceWithNothingHeldOnlyAdds) {
  start();
  EXPECT_EQ(replace(7), uint32_t{ASLC_SUSPEND});
  EXPECT_EQ(heldB(), std::vector<int32_t>{7});
  EXPECT_EQ(events(), (std::vector<Posted>{{addB, 0, 7}}));
}

TEST_F(RuntimeBeliefs, ReplaceByAValueStillHeldOnlyRemoves) {
  start();
  add(1);
  add(2);
  clearEvents();
  // -+b(1) with b(2), b(1) held: b(2) goes; b(1) is there already, so the
  // addition changes nothing, posts nothing and does not suspend.
  EXPECT_EQ(replace(1), uint32_t{ASLC_CONTINUE});
  EXPECT_EQ(heldB(), std::vector<int32_t>{1});
  EXPECT_EQ(events(), (std::vector<Posted>{{delB, kNoOwner, 2}}));
}

TEST_F(RuntimeBeliefs, FullCapacityFaultsAndWritesNothing) {
  start();
  add(1);
  add(2);
  add(3);
  clearEvents();
  EXPECT_EQ(add(4), uint32_t{ASLC_STOP});
  EXPECT_EQ(faults(), std::vector<aslc_fault>{ASLC_FAULT_BELIEFS_FULL});
  EXPECT_EQ(state->status, ASLC_FAULT);
  EXPECT_EQ(heldB(), (std::vector<int32_t>{3, 2, 1}));
  EXPECT_EQ(state->beliefs_held, 3u);
  EXPECT_EQ(state->event_count, 0u);
  // The guard words right after the store are checked in TearDown.
}

TEST_F(RuntimeBeliefs, PerceptHoldsOneValueAndPostsItsChanges) {
  start();
  percept(1, 5);
  EXPECT_EQ(held(p), 1u);
  EXPECT_EQ(belief(p, 0)->value, 5u);
  EXPECT_EQ(events(), (std::vector<Posted>{{addP, kNoOwner, 5}}));
  clearEvents();
  percept(1, 5);  // unchanged
  EXPECT_EQ(state->event_count, 0u);
  percept(1, 6);  // -p(5), +p(6)
  EXPECT_EQ(held(p), 1u);
  EXPECT_EQ(belief(p, 0)->value, 6u);
  EXPECT_EQ(events(), (std::vector<Posted>{{delP, kNoOwner, 5}, {addP, kNoOwner, 6}}));
  clearEvents();
  percept(0);
  EXPECT_EQ(held(p), 0u);
  EXPECT_EQ(events(), (std::vector<Posted>{{delP, kNoOwner, 6}}));
  clearEvents();
  percept(0);  // still absent
  EXPECT_EQ(state->event_count, 0u);
  EXPECT_EQ(state->beliefs_held, 0u);
}

TEST_F(RuntimeBeliefs, PerceptChangesPostEventsOnlyWhenAPlanIsRelevant) {
  triggers[addP].has_plans = 0;
  triggers[delP].has_plans = 0;
  start();
  percept(1, 5);
  percept(1, 6);
  EXPECT_EQ(held(p), 1u);
  EXPECT_EQ(belief(p, 0)->value, 6u);
  percept(0);
  EXPECT_EQ(held(p), 0u);
  EXPECT_EQ(state->event_count, 0u);
}

TEST_F(RuntimeBeliefs, PerceptWithoutArgumentsFlips) {
  start();
  aslc_rt_percept_flip(&prog, q, 1, 1);
  EXPECT_EQ(held(q), 1u);
  EXPECT_EQ(state->beliefs_held, 1u);
  aslc_rt_percept_flip(&prog, q, 0, 1);
  EXPECT_EQ(held(q), 0u);
  EXPECT_EQ(state->beliefs_held, 0u);
  EXPECT_EQ(events(), (std::vector<Posted>{{addQ, kNoOwner, 0}, {delQ, kNoOwner, 0}}));
}

TEST_F(RuntimeBeliefs, PredicateWithoutTriggersChangesWithoutEvents) {
  uint32_t silent = predicate(kX, 1, 1, 1, kNoTrigger, kNoTrigger);
  uint32_t flag = predicate(kC, 0, 0, 1, kNoTrigger, kNoTrigger);
  start();
  aslc_rt_percept(&prog, silent, 1, Int(5).data());
  aslc_rt_percept(&prog, silent, 1, Int(6).data());
  EXPECT_EQ(held(silent), 1u);
  EXPECT_EQ(belief(silent, 0)->value, 6u);
  aslc_rt_percept(&prog, silent, 0, Int(0).data());
  EXPECT_EQ(held(silent), 0u);
  aslc_rt_percept_flip(&prog, flag, 1, 1);
  EXPECT_EQ(held(flag), 1u);
  aslc_rt_percept_flip(&prog, flag, 0, 1);
  EXPECT_EQ(held(flag), 0u);
  EXPECT_EQ(state->event_count, 0u);
  EXPECT_TRUE(g_hooks.faults.empty());
}

TEST_F(RuntimeBeliefs, FlipOfAPerceptNothingReactsToPostsNothing) {
  start();
  aslc_rt_percept_flip(&prog, q, 1, 0);
  EXPECT_EQ(held(q), 1u);
  EXPECT_EQ(state->beliefs_held, 1u);
  aslc_rt_percept_flip(&prog, q, 0, 0);
  EXPECT_EQ(held(q), 0u);
  EXPECT_EQ(state->beliefs_held, 0u);
  EXPECT_EQ(state->event_count, 0u);
}

TEST_F(RuntimeBeliefs, FlipPostsOnlyWhenAPlanIsRelevant) {
  triggers[addQ].has_plans = 0;
  start();
  aslc_rt_percept_flip(&prog, q, 1, 1);
  EXPECT_EQ(state->event_count, 0u);
  aslc_rt_percept_flip(&prog, q, 0, 1);
  EXPECT_EQ(events(), (std::vector<Posted>{{delQ, kNoOwner, 0}}));
}

// ==================================================================== the cycle

class RuntimeCycle : public Runtime {
 protected:
  void SetUp() override {
    Runtime::SetUp();
    eventCapacity = 4;
    eventCells = 1;
    intentionCapacity = 2;
    stackCapacity = 4;
    frameCells = 2;
  }

  uint16_t goal(uint16_t name, uint16_t failure = ASLC_NONE) { return trigger(ASLC_ADD_GOAL, name, true, failure); }
  uint16_t failureGoal(uint16_t name) { return trigger(ASLC_REMOVE_GOAL, name); }
  // What select answers for `t` instead of its first plan.
  void selectAnswers(uint16_t t, int32_t code) {
    if (g_agent.planFor.size() <= t) g_agent.planFor.resize(t + 1u, ASLC_NO_RELEVANT_PLAN);
    g_agent.planFor[t] = code;
  }

  aslc_status step() { return aslc_rt_step(&prog); }
  // Cycles until the agent stops running; how many it took.
  unsigned runToEnd(unsigned limit = 100) {
    for (unsigned n = 1; n <= limit; ++n) {
      if (step() != ASLC_RUNNING) return n;
    }
    ADD_FAILURE() << "still running after " << limit << " cycles";
    return limit;
  }
  aslc_stats stats() const {
    aslc_stats s{};
    aslc_rt_stats(&prog, &s);
    return s;
  }
  using Trace = std::vector<std::string>;
};

TEST_F(RuntimeCycle, InitialGoalsBecomeExternalEventsInSourceOrder) {
  uint16_t a = goal(kA), b = goal(kB);
  plan(a, {say("a")});
  plan(b, {say("b")});
  initialGoal(a);
  initialGoal(b);
  start();
  ASSERT_EQ(state->event_count, 2u);
  EXPECT_EQ(queued(0)->trigger, a);
  EXPECT_EQ(queued(0)->owner, ASLC_NONE);
  EXPECT_EQ(queued(0)->drop_to, ASLC_NONE);
  EXPECT_EQ(queued(0)->tail, 0u);
  EXPECT_EQ(queued(1)->trigger, b);
  EXPECT_EQ(queued(1)->owner, ASLC_NONE);
  EXPECT_EQ(runToEnd(), 2u);
  EXPECT_EQ(g_agent.selected, (std::vector<uint32_t>{a, b}));
  EXPECT_EQ(g_agent.trace, (Trace{"a", "b"}));
}

// A formula that faults and fails (a rule proof out of solver storage):
// the agent stops there; no failure handling follows, so no dropped hook.
TEST_F(RuntimeCycle, FaultWhileAFormulaRunsEndsTheCycle) {
  uint16_t g = goal(kG);
  plan(g, {[](const aslc_program* p, uint32_t, aslc_frame*) {
             aslc_rt_fault(p, ASLC_FAULT_STACK_FULL);
             return uint32_t{ASLC_FAIL};
           },
           say("after")});
  initialGoal(g);
  start();
  EXPECT_EQ(aslc_rt_step(&prog), ASLC_FAULT);
  EXPECT_EQ(faults(), std::vector<aslc_fault>{ASLC_FAULT_STACK_FULL});
  EXPECT_TRUE(g_hooks.dropped.empty());
  EXPECT_TRUE(g_agent.trace.empty());
}

TEST_F(RuntimeCycle, InitialGoalArgumentsAreCopiedToTheEvent) {
  eventCells = 2;
  uint16_t g = goal(kG);
  initialGoal(g, Struct(kF, {Int(1)}), 1);  // !g(f(1))
  start();
  ASSERT_EQ(state->event_count, 1u);
  const aslc_cell* args = queued(0)->args;
  EXPECT_EQ(args[0].tag, ASLC_STRUCT);
  EXPECT_EQ(args[0].value, kF);
  EXPECT_EQ(args[0].size, 2u);
  EXPECT_EQ(args[1].tag, ASLC_INT);
  EXPECT_EQ(args[1].value, 1u);
}

TEST_F(RuntimeCycle, InitialBeliefsPostTheirEventsInReverseSourceOrderBeforeTheGoals) {
  uint32_t b = predicate(kB, 1, 1, 2);
  uint32_t c = predicate(kC, 1, 1, 1, kNoPlans);
  uint16_t g = goal(kG);
  // b(1). c(9). b(2). !g.
  initialBelief(b, Int(1), 1);
  initialBelief(c, Int(9), 1);
  initialBelief(b, Int(2), 1);
  initialGoal(g);
  start();
  // +b(2), +b(1) (no plan is relevant to +c), then !g.
  ASSERT_EQ(state->event_count, 3u);
  EXPECT_EQ(queued(0)->trigger, predicates[b].add_trigger);
  EXPECT_EQ(queued(0)->args[0].value, 2u);
  EXPECT_EQ(queued(0)->owner, ASLC_NONE);
  EXPECT_EQ(queued(1)->trigger, predicates[b].add_trigger);
  EXPECT_EQ(queued(1)->args[0].value, 1u);
  EXPECT_EQ(queued(2)->trigger, g);
  // The base keeps source order: b(1) before b(2); c(9) is held too.
  ASSERT_EQ(held(b), 2u);
  EXPECT_EQ(belief(b, 0)->value, 1u);
  EXPECT_EQ(belief(b, 1)->value, 2u);
  EXPECT_EQ(held(c), 1u);
  EXPECT_EQ(state->beliefs_held, 3u);
}

TEST_F(RuntimeCycle, InitialBeliefWithoutATriggerPostsNothing) {
  uint32_t b = predicate(kB, 1, 1, 1, kNoTrigger, kNoTrigger);
  initialBelief(b, Int(1), 1);
  start();
  EXPECT_EQ(held(b), 1u);
  EXPECT_EQ(state->event_count, 0u);
  EXPECT_EQ(step(), ASLC_IDLE);
}

TEST_F(RuntimeCycle, BeliefStatedTwiceIsOneBeliefAndOneEvent) {
  uint32_t b = predicate(kB, 1, 1, 2);
  initialBelief(b, Int(1), 1);
  initialBelief(b, Int(1), 1);
  start();
  EXPECT_EQ(held(b), 1u);
  EXPECT_EQ(state->event_count, 1u);
}

TEST_F(RuntimeCycle, InitialBeliefsBeyondTheCapacityFault) {
  uint32_t b = predicate(kB, 1, 1, 1);
  initialBelief(b, Int(1), 1);
  initialBelief(b, Int(2), 1);
  start();
  EXPECT_EQ(faults(), std::vector<aslc_fault>{ASLC_FAULT_BELIEFS_FULL});
  EXPECT_EQ(held(b), 1u);
  EXPECT_EQ(step(), ASLC_FAULT);
}

TEST_F(RuntimeCycle, OneEventIsHandledPerCycle) {
  intentionCapacity = 3;
  uint16_t a = goal(kA), b = goal(kB), c = goal(kC);
  plan(a, {say("a")});
  plan(b, {say("b")});
  plan(c, {say("c")});
  initialGoal(a);
  initialGoal(b);
  initialGoal(c);
  start();
  EXPECT_EQ(step(), ASLC_RUNNING);
  EXPECT_EQ(g_agent.selected, std::vector<uint32_t>{a});
  EXPECT_EQ(state->event_count, 2u);
}

TEST_F(RuntimeCycle, EventNoPlanIsRelevantToIsDiscardedAndTheNextTakenInTheSameCycle) {
  uint16_t x = goal(kX), a = goal(kA);
  plan(a, {say("a")});  // none for x
  initialGoal(x);
  initialGoal(a);
  start();
  EXPECT_EQ(step(), ASLC_IDLE);
  EXPECT_EQ(g_agent.selected, (std::vector<uint32_t>{x, a}));
  EXPECT_EQ(g_agent.trace, Trace{"a"});
  EXPECT_EQ(state->event_count, 0u);
}

TEST_F(RuntimeCycle, IntentionsTakeTurnsOneFormulaEach) {
  // The semantics' example: !a. !b. with three prints each gives
  // a1 a2 b1 a3 b2 b3 (cycle 1 adopts a and runs a1; cycle 2 adopts b behind
  // a and runs a2; then they alternate).
  uint16_t a = goal(kA), b = goal(kB);
  plan(a, {say("a1"), say("a2"), say("a3")});
  plan(b, {say("b1"), say("b2"), say("b3")});
  initialGoal(a);
  initialGoal(b);
  start();
  EXPECT_EQ(runToEnd(), 6u);
  EXPECT_EQ(g_agent.trace, (Trace{"a1", "a2", "b1", "a3", "b2", "b3"}));
}

TEST_F(RuntimeCycle, FullEventQueueAtTheStartFaultsOnceAndStaysStopped) {
  eventCapacity = 2;
  uint16_t a = goal(kA), b = goal(kB), c = goal(kC);
  plan(a, {say("a")});
  plan(b, {say("b")});
  plan(c, {say("c")});
  initialGoal(a);
  initialGoal(b);
  initialGoal(c);
  start();
  EXPECT_EQ(faults(), std::vector<aslc_fault>{ASLC_FAULT_EVENTS_FULL});
  ASSERT_EQ(state->event_count, 2u);
  EXPECT_EQ(queued(0)->trigger, a);  // not overwritten by c
  EXPECT_EQ(queued(1)->trigger, b);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(step(), ASLC_FAULT);
  EXPECT_EQ(g_hooks.faults.size(), 1u);
  EXPECT_EQ(g_agent.perceives, 0u);
  EXPECT_TRUE(g_agent.selected.empty());
  EXPECT_EQ(g_agent.runs, 0u);
}

TEST_F(RuntimeCycle, FullEventQueueWhileRunningFaultsOnceAndStaysStopped) {
  eventCapacity = 1;
  uint16_t a = goal(kA), b = goal(kB);
  // +!a <- !!b; !!b. in one step, so that the second finds the queue full.
  plan(a, {[b](const aslc_program* p, uint32_t, aslc_frame*) {
         EXPECT_EQ(aslc_rt_post_goal0(p, b, ASLC_NONE, 0), uint32_t{ASLC_CONTINUE});
         return aslc_rt_post_goal0(p, b, ASLC_NONE, 0);
       }});
  initialGoal(a);
  start();
  EXPECT_EQ(step(), ASLC_FAULT);
  EXPECT_EQ(faults(), std::vector<aslc_fault>{ASLC_FAULT_EVENTS_FULL});
  ASSERT_EQ(state->event_count, 1u);
  EXPECT_EQ(queued(0)->trigger, b);
  EXPECT_EQ(queued(0)->owner, ASLC_NONE);
  EXPECT_EQ(step(), ASLC_FAULT);
  EXPECT_EQ(step(), ASLC_FAULT);
  EXPECT_EQ(g_hooks.faults.size(), 1u);
  EXPECT_EQ(g_agent.runs, 1u);
  EXPECT_EQ(g_agent.perceives, 1u);
}

TEST_F(RuntimeCycle, NoFreeIntentionSlotFaults) {
  intentionCapacity = 1;
  uint16_t a = goal(kA), b = goal(kB);
  plan(a, {say("a1"), say("a2")});
  plan(b, {say("b1")});
  initialGoal(a);
  initialGoal(b);
  start();
  EXPECT_EQ(step(), ASLC_RUNNING);  // a adopted
  EXPECT_EQ(step(), ASLC_FAULT);    // b needs a second intention
  EXPECT_EQ(faults(), std::vector<aslc_fault>{ASLC_FAULT_INTENTIONS_FULL});
  EXPECT_EQ(g_agent.trace, Trace{"a1"});
}

// !g. +!g <- !h; .print(after). +!h <- .fail. -!h <- .print(recover).
// Jason prints recover, then after: the caller continues.
class RuntimeFailure : public RuntimeCycle {
 protected:
  uint16_t g = 0, h = 0, dh = 0;
  void SetUp() override {
    RuntimeCycle::SetUp();
    dh = failureGoal(kH);
    g = goal(kG);
    h = goal(kH, dh);
    plan(g, {achieve(h), say("after")});
    plan(h, {failing()});
    plan(dh, {say("recover")});
    initialGoal(g);
  }
};

TEST_F(RuntimeFailure, FailedGoalPostsItsFailureEventWithDropTo) {
  start();
  step();  // g adopted; !h posted, intention 0 waits
  step();  // h pushed on intention 0 and fails
  ASSERT_EQ(state->event_count, 1u);
  EXPECT_EQ(queued(0)->trigger, dh);
  EXPECT_EQ(queued(0)->owner, 0u);
  EXPECT_EQ(queued(0)->drop_to, 1u);  // g's frame is at depth 0, h's (the failed goal's) at 1
  EXPECT_EQ(intention(0)->depth, 2u);  // the failed frames stay under the handler
  EXPECT_TRUE(g_agent.trace.empty());
}

TEST_F(RuntimeFailure, WhenTheHandlerEndsTheCallerContinues) {
  start();
  step();
  step();
  step();  // -!h pushed on top of g and h; it prints recover and ends
  EXPECT_EQ(g_agent.trace, Trace{"recover"});
  EXPECT_EQ(intention(0)->depth, 1u);  // down to g's frame: h's is dropped
  EXPECT_EQ(frame(0, 0)->plan, 0u);
  EXPECT_EQ(step(), ASLC_IDLE);
  EXPECT_EQ(g_agent.trace, (Trace{"recover", "after"}));
  EXPECT_EQ(stats().intention_stack_depth, 3u);  // g, h and -!h at once
  EXPECT_TRUE(g_hooks.dropped.empty());
}

TEST_F(RuntimeFailure, GoalWithNoApplicablePlanRunsItsFailurePlanAndTheCallerContinues) {
  selectAnswers(h, ASLC_NO_APPLICABLE_PLAN);
  start();
  step();  // g adopted; !h posted
  step();  // no plan applies to h: -!h for intention 0, over g's frame only
  ASSERT_EQ(state->event_count, 1u);
  EXPECT_EQ(queued(0)->trigger, dh);
  EXPECT_EQ(queued(0)->owner, 0u);
  EXPECT_EQ(queued(0)->drop_to, 1u);
  EXPECT_EQ(runToEnd(), 2u);
  EXPECT_EQ(g_agent.trace, (Trace{"recover", "after"}));
  EXPECT_TRUE(g_hooks.dropped.empty());
}

TEST_F(RuntimeFailure, FailurePlanThatDoesNotApplyDropsTheIntention) {
  selectAnswers(dh, ASLC_NO_APPLICABLE_PLAN);
  start();
  EXPECT_EQ(runToEnd(), 3u);
  EXPECT_TRUE(g_agent.trace.empty());
  ASSERT_EQ(g_hooks.dropped.size(), 1u);
  EXPECT_EQ(g_hooks.dropped[0].first, "agent");
  EXPECT_EQ(state->intentions_live, 0u);
}

TEST_F(RuntimeCycle, UnhandledFailureDropsTheIntention) {
  uint16_t g = goal(kG);
  plan(g, {failing(), say("never")});
  initialGoal(g);
  start();
  EXPECT_EQ(step(), ASLC_IDLE);
  ASSERT_EQ(g_hooks.dropped.size(), 1u);
  EXPECT_EQ(g_hooks.dropped[0], (std::pair<std::string, std::string>{"agent", "g"}));
  EXPECT_EQ(state->intentions_live, 0u);
  EXPECT_EQ(intention(0)->depth, 0u);
  EXPECT_TRUE(g_agent.trace.empty());
}

TEST_F(RuntimeCycle, UnhandledFailureDropsOnlyItsOwnIntention) {
  uint16_t a = goal(kA), b = goal(kB);
  plan(a, {say("a1"), failing(), say("never")});
  plan(b, {say("b1"), say("b2"), say("b3")});
  initialGoal(a);
  initialGoal(b);
  start();
  // 1: a adopted, a1. 2: b adopted, a fails. 3-5: b1 b2 b3.
  EXPECT_EQ(runToEnd(), 5u);
  EXPECT_EQ(g_agent.trace, (Trace{"a1", "b1", "b2", "b3"}));
  ASSERT_EQ(g_hooks.dropped.size(), 1u);
  EXPECT_EQ(g_hooks.dropped[0].second, "a");
}

// Goal bindings: +!main <- !g(R); <records R>.  +!g(Y) <- <binds Y>.
// When g's plan ends, its trigger g(Y) under its bindings is unified with
// the g(R) main waits at (its site): R gets Y's value, as in Jason.
class RuntimeGoalBindings : public RuntimeCycle {
 protected:
  Cells slot0 = Var(0);  // the one argument of every site and trigger here: the frame's slot 0
  aslc_site site{slot0.data(), 1};

  // A plan whose trigger has the argument slot0.
  uint16_t planWithArg(uint16_t forTrigger, std::vector<Step> steps) {
    uint16_t id = plan(forTrigger, std::move(steps));
    plans[id].trigger_args = slot0.data();
    plans[id].trigger_arg_count = 1;
    return id;
  }
  // `!goal(X)` with X in slot 0; the frame waits at the site or at none.
  Step await(uint16_t goal, bool atSite) {
    return [goal, atSite](const aslc_program* p, uint32_t i, aslc_frame* f) {
      if (atSite) f->site = 1;
      return aslc_rt_post_goal(p, goal, f->vars, 1, f->vars, i, 0);
    };
  }
  Step bind(int32_t value) {
    return [value](const aslc_program*, uint32_t, aslc_frame* f) {
      f->vars[0] = Int(value)[0];
      return uint32_t{ASLC_CONTINUE};
    };
  }
  Step record() {
    return [](const aslc_program*, uint32_t, aslc_frame* f) {
      const aslc_cell& v = f->vars[0];
      g_agent.trace.push_back(v.tag == ASLC_INT ? std::to_string(static_cast<int32_t>(v.value)) : "_");
      return uint32_t{ASLC_CONTINUE};
    };
  }
  void startWithSite() {
    build();
    prog.sites = &site;
    prog.site_count = 1;
    aslc_rt_init(&prog);
  }
};

TEST_F(RuntimeGoalBindings, FinishedGoalBindsTheVariablesOfTheFrameThatWaits) {
  uint16_t main = goal(kA), g = goal(kG);
  plan(main, {await(g, true), record()});
  planWithArg(g, {bind(8)});
  initialGoal(main);
  startWithSite();
  runToEnd();
  EXPECT_EQ(g_agent.trace, Trace{"8"});
}

TEST_F(RuntimeGoalBindings, FrameWaitingAtNoSiteGetsNothing) {
  uint16_t main = goal(kA), g = goal(kG);
  plan(main, {await(g, false), record()});
  planWithArg(g, {bind(8)});
  initialGoal(main);
  startWithSite();
  runToEnd();
  EXPECT_EQ(g_agent.trace, Trace{"_"});
}

// +!main <- !o(T); <records T>.  +!o(Z) <- !g(Z).  g binds 6: both frames
// end in the same cycle, each handing back to the one below.
TEST_F(RuntimeGoalBindings, BindingsGoDownThroughFramesThatEndTogether) {
  uint16_t main = goal(kA), o = goal(kB), g = goal(kG);
  plan(main, {await(o, true), record()});
  planWithArg(o, {await(g, true)});
  planWithArg(g, {bind(6)});
  initialGoal(main);
  startWithSite();
  runToEnd();
  EXPECT_EQ(g_agent.trace, Trace{"6"});
}

// Jason unifies the -!g trigger with the caller's !g(R) when the failure
// plan ends, too: +!g(Y) <- .fail.  -!g(Y) <- <binds Y to 5>.
TEST_F(RuntimeGoalBindings, FailurePlanHandsItsBindingsBack) {
  uint16_t main = goal(kA), dg = failureGoal(kG), g = goal(kG, dg);
  plan(main, {await(g, true), record()});
  planWithArg(g, {failing()});
  planWithArg(dg, {bind(5)});
  initialGoal(main);
  startWithSite();
  runToEnd();
  EXPECT_EQ(g_agent.trace, Trace{"5"});
  EXPECT_TRUE(g_hooks.dropped.empty());
}

// A value that does not unify with the site (main's slot is already 3 and
// g ends with 8) binds nothing and changes nothing.
TEST_F(RuntimeGoalBindings, ValueThatDoesNotUnifyChangesNothing) {
  uint16_t main = goal(kA), g = goal(kG);
  plan(main, {bind(3), await(g, true), record()});
  planWithArg(g, {bind(8)});
  initialGoal(main);
  startWithSite();
  runToEnd();
  EXPECT_EQ(g_agent.trace, Trace{"3"});
}

// +!main <- !g(R, S); <records R>.  +!g(Y, Y).  Y is still unbound when
// g ends: Jason makes R and S one variable, a compiled variable (a ground
// copy) cannot be one with another, so the agent faults instead of
// leaving R and S apart.
TEST_F(RuntimeGoalBindings, AnswerThatWouldMakeTwoVariablesOneFaults) {
  Cells twice = Seq({Var(0), Var(0)}), apart = Seq({Var(0), Var(1)});
  aslc_site pair{apart.data(), 2};
  eventCells = 2;
  uint16_t main = goal(kA), g = goal(kG);
  plan(main, {[g, &apart](const aslc_program* p, uint32_t i, aslc_frame* f) {
                f->site = 1;
                return aslc_rt_post_goal(p, g, apart.data(), 2, f->vars, i, 0);
              },
              record()});
  uint16_t same = plan(g, {});
  plans[same].trigger_args = twice.data();
  plans[same].trigger_arg_count = 2;
  initialGoal(main);
  build();
  prog.sites = &pair;
  prog.site_count = 1;
  aslc_rt_init(&prog);
  runToEnd();
  EXPECT_EQ(faults(), std::vector<aslc_fault>{ASLC_FAULT_UNSUPPORTED});
  EXPECT_TRUE(g_agent.trace.empty());
}

TEST_F(RuntimeCycle, FailureIsHandledByTheNearestGoalWithAFailurePlan) {
  // +!g <- !h; print(g-after). +!h <- !k; print(h-after). +!k <- .fail.
  // -!g <- print(recover). Neither k nor h has a failure plan; g's handles
  // it on top of g, h and k, and when it ends all three frames go: g had no
  // caller, so the intention is done.
  uint16_t dg = failureGoal(kG);
  uint16_t g = goal(kG, dg), h = goal(kH), k = goal(kK);
  plan(g, {achieve(h), say("g-after")});
  plan(h, {achieve(k), say("h-after")});
  plan(k, {failing()});
  plan(dg, {say("recover")});
  initialGoal(g);
  start();
  step();
  step();
  step();  // k fails
  ASSERT_EQ(state->event_count, 1u);
  EXPECT_EQ(queued(0)->trigger, dg);
  EXPECT_EQ(queued(0)->drop_to, 0u);
  EXPECT_EQ(step(), ASLC_IDLE);
  EXPECT_EQ(g_agent.trace, Trace{"recover"});
  EXPECT_EQ(state->intentions_live, 0u);
  EXPECT_EQ(stats().intention_stack_depth, 4u);
  EXPECT_TRUE(g_hooks.dropped.empty());
}

TEST_F(RuntimeCycle, FailureEventCarriesTheGoalsArguments) {
  // +!g(N) <- .fail. -!g(N) <- ...  with !g(5): the event is -!g(5).
  uint16_t dg = failureGoal(kG);
  uint16_t g = goal(kG, dg);
  static const Cells triggerArgs = Var(0);
  uint16_t fails = plan(g, {failing()});
  plans[fails].trigger_args = triggerArgs.data();
  plans[fails].trigger_arg_count = 1;
  plan(dg, {say("recover")});
  g_agent.select = [&](uint32_t t, const aslc_cell* args, aslc_frame* out) -> int32_t {
    aslc_trail local{};
    if (t == g) return aslc_rt_unify_args(&prog, triggerArgs.data(), 1, args, out->vars, &local) ? fails : -2;
    return g_agent.planFor[t];
  };
  initialGoal(g, Int(5), 1);
  start();
  step();
  ASSERT_EQ(state->event_count, 1u);
  EXPECT_EQ(queued(0)->trigger, dg);
  EXPECT_EQ(queued(0)->args[0].tag, ASLC_INT);
  EXPECT_EQ(queued(0)->args[0].value, 5u);
  EXPECT_EQ(queued(0)->drop_to, 0u);
}

TEST_F(RuntimeCycle, ExternalGoalWithNoApplicablePlanRaisesItsFailureGoalInANewIntention) {
  uint16_t dg = failureGoal(kG);
  uint16_t g = goal(kG, dg);
  plan(g, {say("never")});
  selectAnswers(g, ASLC_NO_APPLICABLE_PLAN);
  plan(dg, {say("recover")});
  initialGoal(g);
  start();
  EXPECT_EQ(step(), ASLC_RUNNING);
  ASSERT_EQ(state->event_count, 1u);
  EXPECT_EQ(queued(0)->trigger, dg);
  EXPECT_EQ(queued(0)->owner, ASLC_NONE);
  EXPECT_EQ(step(), ASLC_IDLE);
  EXPECT_EQ(g_agent.trace, Trace{"recover"});
}

// +!g <- ...; !g. ends with a call of its own goal: Jason's tail-call
// optimisation replaces the finished frame, so the stack never grows.
class RuntimeTailCall : public RuntimeCycle {
 protected:
  uint16_t g = 0;
  unsigned calls = 0;
  void program(bool tail) {
    stackCapacity = 1;
    g = goal(kG);
    uint16_t again = plan(g, {achieve(g, tail)});
    uint16_t done = plan(g, {say("done")});
    // The first three times the recursive plan applies, then the other.
    g_agent.select = [this, again, done](uint32_t, const aslc_cell*, aslc_frame*) -> int32_t {
      return ++calls <= 3 ? again : done;
    };
    initialGoal(g);
  }
};

TEST_F(RuntimeTailCall, ReplacesTheCallersFrame) {
  program(true);
  start();
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(step(), ASLC_RUNNING);
    EXPECT_EQ(intention(0)->depth, 1u) << "cycle " << k + 1;
  }
  EXPECT_EQ(step(), ASLC_IDLE);
  EXPECT_EQ(g_agent.trace, Trace{"done"});
  EXPECT_EQ(stats().intention_stack_depth, 1u);
  EXPECT_TRUE(g_hooks.faults.empty());
}

TEST_F(RuntimeTailCall, WithoutTheFlagTheCallNeedsAnotherFrame) {
  program(false);
  start();
  EXPECT_EQ(step(), ASLC_RUNNING);
  EXPECT_EQ(step(), ASLC_FAULT);
  EXPECT_EQ(faults(), std::vector<aslc_fault>{ASLC_FAULT_STACK_FULL});
}

TEST_F(RuntimeCycle, IdleWithNoEventsAndNoIntentions) {
  start();
  EXPECT_EQ(step(), ASLC_IDLE);
  EXPECT_EQ(step(), ASLC_IDLE);
  EXPECT_EQ(stats().reasoning_cycles, 2u);
}

TEST_F(RuntimeCycle, RunningWhileAnIntentionIsLeft) {
  uint16_t a = goal(kA);
  plan(a, {say("a1"), say("a2")});
  initialGoal(a);
  start();
  EXPECT_EQ(step(), ASLC_RUNNING);
  EXPECT_EQ(step(), ASLC_IDLE);
}

TEST_F(RuntimeCycle, StatsReportTheMaxima) {
  // b(1). b(2). !a. !b.  +!a <- !h; a2.  +!b <- b1; b2.  +!h <- h1.
  // 1: a adopted, !h posted (events: b, h). 2: b adopted (2 intentions), b1.
  // 3: h pushed on a (depth 2), b2. 4: h1. 5: a2.
  uint32_t bel = predicate(kB, 1, 1, 2, kNoPlans);
  uint16_t a = goal(kA), b = goal(kB), h = goal(kH);
  plan(a, {achieve(h), say("a2")});
  plan(b, {say("b1"), say("b2")});
  plan(h, {say("h1")});
  initialBelief(bel, Int(1), 1);
  initialBelief(bel, Int(2), 1);
  initialGoal(a);
  initialGoal(b);
  start();
  EXPECT_EQ(runToEnd(), 5u);
  EXPECT_EQ(g_agent.trace, (Trace{"b1", "b2", "h1", "a2"}));
  aslc_stats s = stats();
  EXPECT_EQ(s.reasoning_cycles, 5u);
  EXPECT_EQ(s.intention_stack_depth, 2u);
  EXPECT_EQ(s.intentions, 2u);
  EXPECT_EQ(s.events, 2u);
  EXPECT_EQ(s.beliefs, 2u);
}

TEST_F(RuntimeCycle, HaltStopsTheAgent) {
  uint16_t a = goal(kA);
  plan(a, {say("a1"), [](const aslc_program*, uint32_t, aslc_frame*) { return uint32_t{ASLC_HALT}; }, say("never")});
  initialGoal(a);
  start();
  EXPECT_EQ(step(), ASLC_RUNNING);
  EXPECT_EQ(step(), ASLC_HALTED);
  EXPECT_EQ(step(), ASLC_HALTED);
  EXPECT_EQ(g_agent.runs, 2u);
  EXPECT_EQ(g_agent.perceives, 2u);
  EXPECT_EQ(g_agent.trace, Trace{"a1"});
}

TEST_F(RuntimeCycle, BeliefEventNoPlanHandlesResumesTheIntention) {
  // +!g <- +b(1); after.  No plan for +b: the intention waits one cycle for
  // its change, then goes on after the +b.
  uint32_t bel = predicate(kB, 1, 1, 1, kNoPlans);
  uint16_t g = goal(kG);
  plan(g, {[bel](const aslc_program* p, uint32_t i, aslc_frame* f) {
             return aslc_rt_add_belief(p, bel, Int(1).data(), 1, f->vars, i);
           },
           say("after")});
  initialGoal(g);
  start();
  EXPECT_EQ(step(), ASLC_RUNNING);
  EXPECT_TRUE(g_agent.trace.empty());
  EXPECT_EQ(step(), ASLC_IDLE);
  EXPECT_EQ(g_agent.trace, Trace{"after"});
  EXPECT_EQ(held(bel), 1u);
}

TEST_F(RuntimeCycle, BeliefPlanRunsOnTheIntentionThatChangedTheBelief) {
  // +!g <- +b(1); after.  +b(_) <- plus-b.  Jason's sameFocus: the +b plan is
  // pushed on g's intention, so no second intention exists.
  uint32_t bel = predicate(kB, 1, 1, 1);
  uint16_t g = goal(kG);
  plan(g, {[bel](const aslc_program* p, uint32_t i, aslc_frame* f) {
             return aslc_rt_add_belief(p, bel, Int(1).data(), 1, f->vars, i);
           },
           say("after")});
  plan(predicates[bel].add_trigger, {say("plus-b")});
  initialGoal(g);
  start();
  EXPECT_EQ(runToEnd(), 3u);
  EXPECT_EQ(g_agent.trace, (Trace{"plus-b", "after"}));
  EXPECT_EQ(stats().intentions, 1u);
  EXPECT_EQ(stats().intention_stack_depth, 2u);
}

TEST_F(RuntimeCycle, PerceptsAreReadFirstAndTheirEventHandledInTheSameCycle) {
  uint32_t per = predicate(kP, 1, 1, 1);
  plan(predicates[per].add_trigger, {say("plus-p")});
  g_agent.perceive = [per](const aslc_program* p) {
    if (g_agent.perceives == 1) aslc_rt_percept(p, per, 1, Int(5).data());
  };
  start();
  EXPECT_EQ(step(), ASLC_IDLE);
  EXPECT_EQ(g_agent.trace, Trace{"plus-p"});
  EXPECT_EQ(g_hooks.phases, (std::vector<aslc_phase>{ASLC_PHASE_BELIEF_UPDATE, ASLC_PHASE_NONE,
                                                     ASLC_PHASE_PLAN_SELECTION, ASLC_PHASE_NONE,
                                                     ASLC_PHASE_INTENTION, ASLC_PHASE_NONE}));
}

TEST_F(RuntimeCycle, EventRingWrapsAround) {
  // !g(0).  +!g(N) <- if N < 5 then !!g(N + 1).  Two event slots carry six
  // events, each with its argument, in order.
  eventCapacity = 2;
  intentionCapacity = 1;
  uint16_t g = goal(kG);
  static const Cells triggerArg = Var(0);
  static const Cells next = Op(ASLC_OP_ADD, Var(0), Int(1));
  std::vector<int32_t> seen;
  plan(g, {[g](const aslc_program* p, uint32_t, aslc_frame* f) {
         if (static_cast<int32_t>(f->vars[0].value) < 5) return aslc_rt_post_goal(p, g, next.data(), 1, f->vars, ASLC_NONE, 0);
         return uint32_t{ASLC_CONTINUE};
       }});
  g_agent.select = [&](uint32_t, const aslc_cell* args, aslc_frame* out) -> int32_t {
    aslc_trail local{};
    EXPECT_EQ(aslc_rt_unify_args(&prog, triggerArg.data(), 1, args, out->vars, &local), 1u);
    seen.push_back(static_cast<int32_t>(out->vars[0].value));
    return 0;
  };
  initialGoal(g, Int(0), 1);
  start();
  EXPECT_EQ(runToEnd(), 6u);
  EXPECT_EQ(seen, (std::vector<int32_t>{0, 1, 2, 3, 4, 5}));
  EXPECT_TRUE(g_hooks.faults.empty());
}

// ==================================================================== rules

// Goals of rule bodies and calls (solver.c).
Cells Belief(uint32_t predicate, std::initializer_list<Cells> args) { return compound(ASLC_BELIEF, predicate, args); }
Cells Call(uint32_t rule, std::initializer_list<Cells> args) { return compound(ASLC_CALL, rule, args); }
Cells True() { return {cell(ASLC_OP, 0, 1, ASLC_OP_TRUE)}; }

class RuntimeRules : public Runtime {
 protected:
  uint32_t edge = 0;  // edge/2, initial beliefs in source order
  Cells pool;         // every pattern the solver's goals point into
  std::vector<aslc_rule> rules;
  std::vector<aslc_clause> clauses;
  std::vector<std::pair<uint32_t, uint32_t>> clauseAt;  // head and body offsets in the pool
  std::vector<bool> storedAt;                           // per clause: stored beliefs (no head, no body)

  void SetUp() override {
    Runtime::SetUp();
    solverCells = 32;
    solverNodes = 16;
    solverChoices = 16;
    edge = predicate(kP, 2, 2, 8, kNoTrigger, kNoTrigger);
  }

  uint32_t put(const Cells& c) {
    auto at = static_cast<uint32_t>(pool.size());
    pool.insert(pool.end(), c.begin(), c.end());
    return at;
  }
  // A rule; the clause() calls after it add its clauses in order.
  uint32_t rule(uint16_t arity, uint16_t beliefs = ASLC_NONE) {
    rules.push_back(aslc_rule{arity, static_cast<uint16_t>(clauseAt.size()), 0, beliefs});
    return static_cast<uint32_t>(rules.size() - 1);
  }
  void clause(const Cells& headArgs, const Cells& body, uint32_t variables) {
    clauseAt.emplace_back(put(headArgs), put(body));
    storedAt.push_back(false);
    clauses.push_back(aslc_clause{nullptr, nullptr, variables});
    rules.back().count++;
  }
  // The stored beliefs of `group` of the rule's predicate, as its next clause.
  void stored(uint32_t group) {
    clauseAt.emplace_back(0, 0);
    storedAt.push_back(true);
    clauses.push_back(aslc_clause{nullptr, nullptr, group});
    rules.back().count++;
  }
  void edges(std::initializer_list<std::pair<uint32_t, uint32_t>> list) {
    for (auto [from, to] : list) initialBelief(edge, Seq({Atom(from), Atom(to)}), 2);
  }
  // Once every pattern is in the pool (it does not move after this).
  void begin() {
    for (std::size_t k = 0; k < clauses.size(); ++k) {
      if (storedAt[k]) continue;
      clauses[k].head = &pool[clauseAt[k].first];
      clauses[k].body = &pool[clauseAt[k].second];
    }
    start();
    prog.pool = pool.data();
    prog.rules = rules.data();
    prog.clauses = clauses.data();
  }

  // Every solution of the call at `at`, as the atoms bound to `slots` ("_" unbound).
  std::vector<std::string> solutions(uint32_t at, std::initializer_list<uint32_t> slots) {
    std::vector<std::string> out;
    aslc_rt_solver_reset(&prog);
    trail.count = 0;
    for (uint32_t ok = aslc_rt_rule_first(&prog, &pool[at], vars, &trail); ok;
         ok = aslc_rt_rule_next(&prog, vars, &trail)) {
      std::string solution;
      for (uint32_t slot : slots) solution += vars[slot].tag == ASLC_ATOM ? kAtoms[vars[slot].value] : "_";
      out.push_back(solution);
      aslc_rt_undo(vars, &trail, 0);  // as compiled code does before asking for the next one
    }
    return out;
  }
};

// path(X, Y) :- edge(X, Y).
// path(X, Y) :- edge(X, Z) & path(Z, Y).
// with edges a-b, b-c, c-f, a-g: the solutions of path(a, N) in Prolog
// order are clause 1 (b, g), then clause 2 through b (c, then through c: f)
// and through g (none): b g c f.
TEST_F(RuntimeRules, RecursiveRuleGivesSolutionsInPrologOrder) {
  edges({{kA, kB}, {kB, kC}, {kC, kF}, {kA, kG}});
  uint32_t path = rule(2);
  clause(Seq({Var(0), Var(1)}), Belief(edge, {Var(0), Var(1)}), 2);
  clause(Seq({Var(0), Var(1)}), Op(ASLC_OP_AND, Belief(edge, {Var(0), Var(2)}), Call(path, {Var(2), Var(1)})), 3);
  uint32_t query = put(Call(path, {Atom(kA), Var(0)}));
  uint32_t reach = put(Call(path, {Atom(kB), Atom(kF)}));
  uint32_t back = put(Call(path, {Atom(kF), Atom(kA)}));
  begin();
  EXPECT_EQ(solutions(query, {0}), (std::vector<std::string>{"b", "g", "c", "f"}));
  EXPECT_EQ(solutions(reach, {}).size(), 1u);  // b -> c -> f, one proof
  EXPECT_TRUE(solutions(back, {}).empty());
  EXPECT_TRUE(g_hooks.faults.empty());
}

// grandparent(X, Z) :- edge(X, Y) & edge(Y, Z), called with both ends
// open: every pair two edges apart, the first edge in belief order.
TEST_F(RuntimeRules, ConjunctionBacktracksIntoTheEarlierGoal) {
  edges({{kA, kB}, {kA, kC}, {kB, kF}, {kC, kG}});
  uint32_t grand = rule(2);
  clause(Seq({Var(0), Var(1)}), Op(ASLC_OP_AND, Belief(edge, {Var(0), Var(2)}), Belief(edge, {Var(2), Var(1)})), 3);
  uint32_t query = put(Call(grand, {Var(0), Var(1)}));
  begin();
  EXPECT_EQ(solutions(query, {0, 1}), (std::vector<std::string>{"af", "ag"}));
}

// leaf(X) :- edge(_, X) & not edge(X, _): a `not` keeps no bindings and
// fails when its operand holds. Edges a-b, b-c: c is the only leaf.
TEST_F(RuntimeRules, NotInABodyIsNegationAsFailure) {
  edges({{kA, kB}, {kB, kC}});
  uint32_t leaf = rule(1);
  clause(Var(0), Op(ASLC_OP_AND, Belief(edge, {Anon(), Var(0)}), Op(ASLC_OP_NOT, Belief(edge, {Var(0), Anon()}))), 1);
  uint32_t query = put(Call(leaf, {Var(0)}));
  begin();
  EXPECT_EQ(solutions(query, {0}), (std::vector<std::string>{"c"}));
}

// two(X) :- X = a | X = b. and a fact-like clause: a disjunction gives both
// sides in order; clauses come in source order.
TEST_F(RuntimeRules, DisjunctionAndClausesInSourceOrder) {
  uint32_t two = rule(1);
  clause(Var(0), Op(ASLC_OP_OR, Op(ASLC_OP_UNIFY, Var(0), Atom(kA)), Op(ASLC_OP_UNIFY, Var(0), Atom(kB))), 1);
  clause(Atom(kC), True(), 0);
  uint32_t query = put(Call(two, {Var(0)}));
  begin();
  EXPECT_EQ(solutions(query, {0}), (std::vector<std::string>{"a", "b", "c"}));
}

// A second call's choice points sit above the first's; a cut to a mark
// taken between them leaves the first call resumable.
TEST_F(RuntimeRules, CutKeepsTheChoicePointsBelowItsMark) {
  edges({{kA, kB}, {kA, kC}});
  uint32_t next = rule(2);
  clause(Seq({Var(0), Var(1)}), Belief(edge, {Var(0), Var(1)}), 2);
  uint32_t first = put(Call(next, {Atom(kA), Var(0)}));
  uint32_t second = put(Call(next, {Atom(kA), Var(1)}));
  begin();
  aslc_rt_solver_reset(&prog);
  trail.count = 0;
  ASSERT_TRUE(aslc_rt_rule_first(&prog, &pool[first], vars, &trail));
  EXPECT_EQ(vars[0].value, kB);
  uint32_t mark = aslc_rt_solver_mark(&prog);
  ASSERT_TRUE(aslc_rt_rule_first(&prog, &pool[second], vars, &trail));
  aslc_rt_solver_cut(&prog, mark);
  EXPECT_EQ(aslc_rt_solver_mark(&prog), mark);
  aslc_rt_undo(vars, &trail, 0);
  ASSERT_TRUE(aslc_rt_rule_next(&prog, vars, &trail));  // the first call's next solution
  EXPECT_EQ(vars[0].value, kC);
  aslc_rt_undo(vars, &trail, 0);
  EXPECT_FALSE(aslc_rt_rule_next(&prog, vars, &trail));
  EXPECT_EQ(aslc_rt_solver_mark(&prog), 0u);
}

// loop(X) :- loop(X). never ends: the stacks fill, the agent stops with
// STACK_FULL, and nothing past the solver's storage is written (the guards).
TEST_F(RuntimeRules, RecursionDeeperThanTheStorageFaults) {
  uint32_t loop = rule(1);
  clause(Var(0), Call(loop, {Var(0)}), 1);
  uint32_t query = put(Call(loop, {Atom(kA)}));
  begin();
  EXPECT_TRUE(solutions(query, {}).empty());
  EXPECT_EQ(faults(), std::vector<aslc_fault>{ASLC_FAULT_STACK_FULL});
}

// same(X, X) :- true. asked with two unbound variables would make them one
// variable, which the profile cannot hold: a fault, not a wrong answer.
TEST_F(RuntimeRules, AnswerThatAliasesTwoVariablesFaultsUnsupported) {
  uint32_t same = rule(2);
  clause(Seq({Var(0), Var(0)}), True(), 1);
  uint32_t bound = put(Call(same, {Atom(kA), Var(0)}));
  uint32_t open = put(Call(same, {Var(0), Var(1)}));
  begin();
  EXPECT_EQ(solutions(bound, {0}), (std::vector<std::string>{"a"}));
  EXPECT_TRUE(g_hooks.faults.empty());
  EXPECT_TRUE(solutions(open, {0, 1}).empty());
  EXPECT_EQ(faults(), std::vector<aslc_fault>{ASLC_FAULT_UNSUPPORTED});
}

// seen/1 as Jason's belief base holds it after
//   seen(a). seen(X) :- X = f. seen(b). seen(g). seen(c).
// (the last a rule with head g and no body): its candidates in belief-base
// order are group 0 [a], the first rule, group 1 [b], the second rule, group
// 2 [c]. A belief added at run time goes in front of everything; removing
// a belief of a later group leaves the rules where they were; a belief
// added again goes to the front, not back to its group.
TEST_F(RuntimeRules, StoredBeliefsSitAmongTheClausesInBeliefBaseOrder) {
  uint32_t seen = predicate(kQ, 1, 1, 6, kNoTrigger, kNoTrigger);
  predicates[seen].groups = 2;
  initialBelief(seen, Atom(kA), 1);
  initialBelief(seen, Atom(kB), 1);
  initialBelief(seen, Atom(kC), 1);
  initialBeliefs[1].group = 1;
  initialBeliefs[2].group = 2;
  uint32_t r = rule(1, static_cast<uint16_t>(seen));
  stored(0);
  clause(Var(0), Op(ASLC_OP_UNIFY, Var(0), Atom(kF)), 1);
  stored(1);
  clause(Atom(kG), True(), 0);
  stored(2);
  uint32_t query = put(Call(r, {Var(0)}));
  uint32_t b = put(Atom(kB)), c = put(Atom(kC)), h = put(Atom(kH));
  begin();
  using V = std::vector<std::string>;
  EXPECT_EQ(solutions(query, {0}), (V{"a", "f", "b", "g", "c"}));
  aslc_rt_add_belief(&prog, seen, &pool[h], 1, vars, ASLC_NONE);
  EXPECT_EQ(solutions(query, {0}), (V{"h", "a", "f", "b", "g", "c"}));
  aslc_rt_remove_belief(&prog, seen, &pool[b], 1, vars, ASLC_NONE);
  EXPECT_EQ(solutions(query, {0}), (V{"h", "a", "f", "g", "c"}));
  aslc_rt_remove_belief(&prog, seen, &pool[c], 1, vars, ASLC_NONE);
  EXPECT_EQ(solutions(query, {0}), (V{"h", "a", "f", "g"}));
  aslc_rt_add_belief(&prog, seen, &pool[b], 1, vars, ASLC_NONE);
  EXPECT_EQ(solutions(query, {0}), (V{"b", "h", "a", "f", "g"}));
  EXPECT_TRUE(g_hooks.faults.empty());
}

// Removing never touches a rule: -seen(f) finds no stored f (f is only
// derived) and changes nothing. A call with its argument bound tries the
// stored beliefs and the clauses alike.
TEST_F(RuntimeRules, RemovingADerivedBeliefChangesNothing) {
  uint32_t seen = predicate(kQ, 1, 1, 4, kNoTrigger, kNoTrigger);
  initialBelief(seen, Atom(kA), 1);
  uint32_t r = rule(1, static_cast<uint16_t>(seen));
  stored(0);
  clause(Var(0), Op(ASLC_OP_UNIFY, Var(0), Atom(kF)), 1);
  uint32_t query = put(Call(r, {Var(0)}));
  uint32_t f = put(Atom(kF));
  uint32_t askF = put(Call(r, {Atom(kF)}));
  uint32_t askA = put(Call(r, {Atom(kA)}));
  begin();
  EXPECT_EQ(aslc_rt_remove_belief(&prog, seen, &pool[f], 1, vars, ASLC_NONE), uint32_t{ASLC_CONTINUE});
  EXPECT_EQ(solutions(query, {0}), (std::vector<std::string>{"a", "f"}));
  EXPECT_EQ(solutions(askF, {}).size(), 1u);
  EXPECT_EQ(solutions(askA, {}).size(), 1u);
}

// A predicate without arguments: flag. flag :- true. has two solutions,
// the stored one first, as a `for` over it in Jason runs twice.
TEST_F(RuntimeRules, ArgumentlessPredicateAnswersFromBeliefAndRule) {
  uint32_t flag = predicate(kP, 0, 0, 1, kNoTrigger, kNoTrigger);
  uint32_t r = rule(0, static_cast<uint16_t>(flag));
  stored(0);
  clause({}, True(), 0);
  uint32_t query = put(Call(r, {}));
  begin();
  EXPECT_EQ(solutions(query, {}).size(), 1u);
  aslc_rt_add_belief(&prog, flag, nullptr, 0, vars, ASLC_NONE);
  EXPECT_EQ(solutions(query, {}).size(), 2u);
}

}  // namespace

// ==================================================================== annotations

// Jason's annotations on beliefs (runtime/src/annotations.c): b/1 stores
// them after its argument, p/1 (a percept) stores none: its only source,
// source(percept), is implied.
class RuntimeAnnotations : public Runtime {
 protected:
  uint32_t b = 0, p = 0;
  Cells self = List({Struct(kSource, {Atom(kSelf)})});
  Cells perceptList = List({Struct(kSource, {Atom(kPercept)})});
  aslc_annotations table{};

  void SetUp() override {
    Runtime::SetUp();
    eventCapacity = 8;
    eventCells = 14;
    b = predicate(kB, 1, 14, 2);
    predicates[b].flags = ASLC_PREDICATE_ANNOTATED;
    p = predicate(kP, 1, 1, 1);
    predicates[p].flags = ASLC_PREDICATE_PERCEPT;
    build();
    table = aslc_annotations{self.data(), perceptList.data(), kSource};
    prog.annotations = &table;
    aslc_rt_init(&prog);
  }

  // +b(n)[annotations] / -b(n)[annotations] in a plan body.
  uint32_t add(int32_t n, std::vector<Cells> annotations) {
    Cells args = Seq({Int(n), List(std::move(annotations))});
    return aslc_rt_add_belief(&prog, b, args.data(), 2, vars, 0);
  }
  uint32_t remove(int32_t n, std::vector<Cells> annotations) {
    Cells args = Seq({Int(n), List(std::move(annotations))});
    return aslc_rt_remove_belief(&prog, b, args.data(), 2, vars, 0);
  }
  // The held belief's annotations, as cells (after its one-cell argument).
  Cells annotationsOf(uint32_t index) const {
    const aslc_cell* list = belief(b, index) + 1;
    return Cells(list, list + list->size);
  }
  Cells eventAnnotations(uint32_t k) const {
    const aslc_cell* list = queued(k)->args + 1;
    return Cells(list, list + list->size);
  }
  static bool same(const Cells& a, const Cells& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t k = 0; k < a.size(); ++k) {
      if (a[k].tag != b[k].tag || a[k].arity != b[k].arity || a[k].size != b[k].size || a[k].value != b[k].value) return false;
    }
    return true;
  }
};

TEST_F(RuntimeAnnotations, AddedBeliefGetsSourceSelfInJasonsOrder) {
  // +b(1)[visited]: Jason adds source(self); literals sort by functor
  // first (Jason 3.3.2 prints b(1)[source(self),visited]).
  EXPECT_EQ(add(1, {Atom(kVisited)}), uint32_t{ASLC_SUSPEND});
  ASSERT_EQ(held(b), 1u);
  EXPECT_EQ(belief(b, 0)->value, 1u);
  EXPECT_TRUE(same(annotationsOf(0), List({Struct(kSource, {Atom(kSelf)}), Atom(kVisited)})));
  ASSERT_EQ(state->event_count, 1u);
  EXPECT_TRUE(same(eventAnnotations(0), annotationsOf(0)));
}

TEST_F(RuntimeAnnotations, HeldBeliefTakesTheAnnotationsItLacksAndTheEventCarriesJustThose) {
  add(1, {Atom(kVisited)});
  // +b(1)[t(2)]: source(self) is held already, t(2) is new: source, t,
  // visited by functor.
  EXPECT_EQ(add(1, {Struct(kT, {Int(2)})}), uint32_t{ASLC_SUSPEND});
  ASSERT_EQ(held(b), 1u);
  EXPECT_TRUE(same(annotationsOf(0),
                   List({Struct(kSource, {Atom(kSelf)}), Struct(kT, {Int(2)}), Atom(kVisited)})));
  ASSERT_EQ(state->event_count, 2u);
  EXPECT_TRUE(same(eventAnnotations(1), List({Struct(kT, {Int(2)})})));
  // Nothing new: no change, no event.
  EXPECT_EQ(add(1, {Atom(kVisited)}), uint32_t{ASLC_CONTINUE});
  EXPECT_EQ(state->event_count, 2u);
}

TEST_F(RuntimeAnnotations, QueryAnnotationsAreASubset) {
  add(1, {Atom(kVisited)});
  // b(X)[source(S)]: X = 1, S = self.
  Cells q = Seq({Var(0), List({Struct(kSource, {Var(1)})})});
  EXPECT_EQ(aslc_rt_belief_match(&prog, b, 0, 0, q.data(), 2, vars, &trail), 1u);
  EXPECT_EQ(vars[0].value, 1u);
  EXPECT_EQ(vars[1].tag, ASLC_ATOM);
  EXPECT_EQ(vars[1].value, kSelf);
  aslc_rt_undo(vars, &trail, 0);
  // b(1)[alice] is no subset; b(1) alone matches whatever it carries.
  EXPECT_EQ(aslc_rt_belief_match(&prog, b, 0, 0, Seq({Int(1), List({Atom(kAlice)})}).data(), 2, vars, &trail), 0u);
  EXPECT_EQ(aslc_rt_belief_match(&prog, b, 0, 0, Int(1).data(), 1, vars, &trail), 1u);
  EXPECT_EQ(trail.count, 0u);
}

TEST_F(RuntimeAnnotations, AQueryVariableTakesEachAnnotationInTurn) {
  // b(1)[source(self), t(2), visited]: b(1)[A] has three ways, in the
  // belief's order (Jason enumerates each annotation that unifies); b(1)[t(T)]
  // has one, and no second.
  add(1, {Atom(kVisited), Struct(kT, {Int(2)})});
  Cells any = Seq({Int(1), List({RoomVar(0, 4)})});
  const std::vector<Cells> expected = {Struct(kSource, {Atom(kSelf)}), Struct(kT, {Int(2)}), Atom(kVisited)};
  for (uint32_t way = 0; way < expected.size(); ++way) {
    ASSERT_EQ(aslc_rt_belief_match(&prog, b, 0, way, any.data(), 2, vars, &trail), 1u) << way;
    EXPECT_TRUE(same(Cells(vars, vars + vars[0].size), expected[way])) << way;
    aslc_rt_undo(vars, &trail, 0);
  }
  EXPECT_EQ(aslc_rt_belief_match(&prog, b, 0, 3, any.data(), 2, vars, &trail), 0u);
  EXPECT_EQ(trail.count, 0u);
  Cells t = Seq({Int(1), List({Struct(kT, {Var(0)})})});
  EXPECT_EQ(aslc_rt_belief_match(&prog, b, 0, 0, t.data(), 2, vars, &trail), 1u);
  EXPECT_EQ(vars[0].value, 2u);
  aslc_rt_undo(vars, &trail, 0);
  EXPECT_EQ(aslc_rt_belief_match(&prog, b, 0, 1, t.data(), 2, vars, &trail), 0u);
  // Without annotations to match there is one way only.
  EXPECT_EQ(aslc_rt_belief_match(&prog, b, 0, 1, Int(1).data(), 1, vars, &trail), 0u);
}

TEST_F(RuntimeAnnotations, PerceptHasSourcePerceptImplied) {
  aslc_rt_percept(&prog, p, 1, Int(5).data());
  Cells q = Seq({Var(0), List({Struct(kSource, {Var(1)})})});
  EXPECT_EQ(aslc_rt_belief_match(&prog, p, 0, 0, q.data(), 2, vars, &trail), 1u);
  EXPECT_EQ(vars[1].value, kPercept);
  aslc_rt_undo(vars, &trail, 0);
  EXPECT_EQ(aslc_rt_belief_match(&prog, p, 0, 0, Seq({Var(0), self}).data(), 2, vars, &trail), 0u);
}

TEST_F(RuntimeAnnotations, RemovalTakesTheNamedAnnotationsAndTheBeliefGoesWithItsLastSource) {
  add(1, {Atom(kVisited), Struct(kT, {Int(2)})});
  // -b(1)[visited] is -b(1)[visited, source(self)] (code generation adds
  // the source): t(2) is left, no source: the belief goes.
  EXPECT_EQ(remove(1, {Atom(kVisited), Struct(kSource, {Atom(kSelf)})}), uint32_t{ASLC_SUSPEND});
  EXPECT_EQ(held(b), 0u);
  ASSERT_EQ(state->event_count, 2u);
  EXPECT_TRUE(same(eventAnnotations(1), List({Atom(kVisited), Struct(kSource, {Atom(kSelf)})})));
}

TEST_F(RuntimeAnnotations, BeliefFromAnotherSourceStays) {
  // +b(2)[source(alice)] names a source: no source(self) is added.
  add(2, {Struct(kSource, {Atom(kAlice)})});
  EXPECT_TRUE(same(annotationsOf(0), List({Struct(kSource, {Atom(kAlice)})})));
  // -b(2)[source(self)]: not a subset, nothing changes.
  EXPECT_EQ(remove(2, {Struct(kSource, {Atom(kSelf)})}), uint32_t{ASLC_CONTINUE});
  EXPECT_EQ(held(b), 1u);
  // Adding source(self) too, then removing it, leaves source(alice): the belief stays.
  add(2, {Struct(kSource, {Atom(kSelf)})});
  EXPECT_EQ(remove(2, {Struct(kSource, {Atom(kSelf)})}), uint32_t{ASLC_SUSPEND});
  ASSERT_EQ(held(b), 1u);
  EXPECT_TRUE(same(annotationsOf(0), List({Struct(kSource, {Atom(kAlice)})})));
}

// +b(X + 1) with X unbound: the arithmetic fails, so the formula fails (as
// '!g(X + 1)' does), the agent goes on, nothing is added.
TEST_F(RuntimeBeliefs, ArithmeticOnAnUnboundVariableFailsTheChange) {
  start();
  Cells arg = Op(ASLC_OP_ADD, Var(0), Int(1));
  EXPECT_EQ(aslc_rt_add_belief(&prog, b, arg.data(), 1, vars, 0), uint32_t{ASLC_FAIL});
  EXPECT_EQ(aslc_rt_replace_belief(&prog, b, arg.data(), 1, vars, 0), uint32_t{ASLC_FAIL});
  EXPECT_EQ(held(b), 0u);
  EXPECT_TRUE(g_hooks.faults.empty());
  EXPECT_EQ(state->status, ASLC_RUNNING);
}

// ==================================================================== step tables

// A large agent's steps and plans read from tables (runtime/src/table.c),
// with the generated code's answers for frames that name no step.
class RuntimeTables : public Runtime {
 protected:
  Cells pool;
  alignas(8) uint8_t frameBytes[8 + 8 * 4] = {};
  aslc_frame* frame() { return reinterpret_cast<aslc_frame*>(frameBytes); }

  void SetUp() override {
    Runtime::SetUp();
    g = trigger(ASLC_ADD_GOAL, kG);
    // Pool: X > 2 at 0, then the patterns g(1) and g(X) of two plans.
    pool = Op(ASLC_OP_GT, Var(0), Int(2));
    Cells one = Int(1), x = Var(0);
    pool.insert(pool.end(), one.begin(), one.end());
    pool.insert(pool.end(), x.begin(), x.end());
    plan(g, {say("a"), say("b")});
    plan(g, {say("c")});
    start();
    prog.pool = pool.data();
    plans[0].trigger_args = pool.data() + 3;
    plans[0].trigger_arg_count = 1;
    plans[1].trigger_args = pool.data() + 4;
    plans[1].trigger_arg_count = 1;
  }

  uint32_t run(const std::vector<aslc_table_step>& steps, const std::vector<uint32_t>& starts, uint16_t plan, uint16_t pc) {
    frame()->plan = plan;
    frame()->pc = pc;
    return aslc_rt_run_table(&prog, steps.data(), starts.data(), 0, frame());
  }

  uint16_t g = 0;
};

TEST_F(RuntimeTables, BranchGoesWhereItsTestSends) {
  // Plan 0: if (X > 2) then pc 1, else pc 7; plan 1: one compiled step.
  std::vector<aslc_table_step> steps{{ASLC_STEP_BRANCH, 0, 1, 7, 0, 0, 1, 0}, {ASLC_STEP_FAIL, 0, 0, 0, 0, 0, 0, 0},
                                     {ASLC_STEP_COMPILED, 0, 0, 0, 0, 0, 0, 0}};
  std::vector<uint32_t> starts{0, 2, 3};
  frame()->vars[0] = Int(3)[0];
  EXPECT_EQ(run(steps, starts, 0, 0), uint32_t{ASLC_CONTINUE});
  EXPECT_EQ(frame()->pc, 1u);
  frame()->vars[0] = Int(2)[0];
  EXPECT_EQ(run(steps, starts, 0, 0), uint32_t{ASLC_CONTINUE});
  EXPECT_EQ(frame()->pc, 7u);
  // .fail keeps the frame where it was.
  EXPECT_EQ(run(steps, starts, 0, 1), uint32_t{ASLC_FAIL});
  EXPECT_EQ(frame()->pc, 1u);
  EXPECT_EQ(run(steps, starts, 1, 0), uint32_t{ASLC_TABLE_COMPILED});
}

TEST_F(RuntimeTables, FrameThatNamesNoStepStops) {
  std::vector<aslc_table_step> steps{{ASLC_STEP_PRINT, 0, 1, 0, 0, 0, 0, 0}, {ASLC_STEP_NONE, 0, 0, 0, 0, 0, 0, 0}};
  std::vector<uint32_t> starts{0, 2, 2};
  EXPECT_EQ(run(steps, starts, 0, 1), uint32_t{ASLC_STOP});  // a jump is never a current step
  EXPECT_EQ(run(steps, starts, 0, 2), uint32_t{ASLC_STOP});  // past the plan's steps
  EXPECT_EQ(run(steps, starts, 1, 0), uint32_t{ASLC_STOP});  // a plan without steps
  EXPECT_EQ(run(steps, starts, 2, 0), uint32_t{ASLC_STOP});  // no such plan
  EXPECT_EQ(g_hooks.out, "");
  EXPECT_EQ(run(steps, starts, 0, 0), uint32_t{ASLC_CONTINUE});
  EXPECT_EQ(g_hooks.out, "\n");  // .print with no arguments
  EXPECT_EQ(frame()->pc, 1u);
}

TEST_F(RuntimeTables, SelectTakesTheFirstPlanWhoseTriggerUnifies) {
  std::vector<aslc_table_plan> table{{0, ASLC_NONE}, {1, ASLC_NONE}};
  std::vector<uint32_t> starts{0, 2};
  Cells five = Int(5), one = Int(1);
  EXPECT_EQ(aslc_rt_select_table(&prog, table.data(), starts.data(), g, one.data(), frame()), 0);
  // g(5): plan 0 wants g(1); plan 1 binds X.
  EXPECT_EQ(aslc_rt_select_table(&prog, table.data(), starts.data(), g, five.data(), frame()), 1);
  EXPECT_EQ(frame()->vars[0].tag, ASLC_INT);
  EXPECT_EQ(frame()->vars[0].value, 5u);
  // Only plan 0: no applicable plan for g(5).
  std::vector<uint32_t> first{0, 1};
  EXPECT_EQ(aslc_rt_select_table(&prog, table.data(), first.data(), g, five.data(), frame()), ASLC_NO_APPLICABLE_PLAN);
  // A trigger the table does not list is the generated code's.
  std::vector<uint32_t> none{0, 0};
  EXPECT_EQ(aslc_rt_select_table(&prog, table.data(), none.data(), g, five.data(), frame()), ASLC_TABLE_NOT_LISTED);
}

// ==================================================================== time and chance

// .wait: the intention leaves the run queue until the clock reaches its
// wake time; the other intention runs meanwhile, and when none can run the
// program is told when the first wait ends.
TEST_F(Runtime, AWaitingIntentionSleepsUntilItsWakeTime) {
  waits = true;
  uint16_t a = trigger(ASLC_ADD_GOAL, kA), b = trigger(ASLC_ADD_GOAL, kB);
  Step wait = [](const aslc_program* p, uint32_t i, aslc_frame*) { return aslc_rt_wait_until(p, i, 1000); };
  plan(a, {wait, say("a woke")});
  plan(b, {say("b1"), say("b2")});
  initialGoal(a);
  initialGoal(b);
  start();
  EXPECT_EQ(aslc_rt_step(&prog), ASLC_RUNNING);  // a adopted, waits
  EXPECT_EQ(intention(0)->waiting, 1u);
  EXPECT_EQ(aslc_rt_step(&prog), ASLC_RUNNING);  // b adopted, b1
  EXPECT_TRUE(g_hooks.sleeps.empty());
  EXPECT_EQ(aslc_rt_step(&prog), ASLC_RUNNING);  // b2, b ends: only a is left, waiting
  EXPECT_EQ(g_hooks.sleeps, (std::vector<std::uint64_t>{1000}));
  g_hooks.clock = 999;
  EXPECT_EQ(aslc_rt_step(&prog), ASLC_RUNNING);  // not yet
  EXPECT_EQ(g_agent.trace, (std::vector<std::string>{"b1", "b2"}));
  EXPECT_EQ(state->stats.intentions, 2u);  // the waiting one counts
  g_hooks.clock = 1000;
  EXPECT_EQ(aslc_rt_step(&prog), ASLC_IDLE);  // a wakes at the start of the cycle and ends
  EXPECT_EQ(g_agent.trace, (std::vector<std::string>{"b1", "b2", "a woke"}));
  EXPECT_EQ(intention(0)->waiting, 0u);
  EXPECT_TRUE(faults().empty());
}

class RuntimeClock : public RuntimeArith {
 protected:
  // The values an action binds to variables 0.. of its `count` arguments.
  std::vector<int32_t> bound(uint32_t (*action)(const aslc_program*, const aslc_cell*, uint32_t, aslc_cell*, aslc_trail*),
                             uint32_t count) {
    Cells args;
    for (uint32_t k = 0; k < count; ++k) args.push_back(Var(k)[0]);
    for (aslc_cell& v : vars) v = aslc_cell{};
    EXPECT_EQ(action(&prog, args.data(), count, vars, &trail), 1u);
    std::vector<int32_t> out;
    for (uint32_t k = 0; k < count; ++k) out.push_back(static_cast<int32_t>(vars[k].value));
    return out;
  }
};

extern "C" uint32_t aslc_rt_ia_time(const aslc_program*, const aslc_cell*, uint32_t, aslc_cell*, aslc_trail*);
extern "C" uint32_t aslc_rt_ia_date(const aslc_program*, const aslc_cell*, uint32_t, aslc_cell*, aslc_trail*);

// .time and .date read the clock as UTC microseconds since 1970-01-01.
TEST_F(RuntimeClock, TimeAndDateAreTheClocksUtcCalendar) {
  g_hooks.clock = 1798199665123000u;  // 2026-12-25 11:54:25.123
  EXPECT_EQ(bound(aslc_rt_ia_time, 4), (std::vector<int32_t>{11, 54, 25, 123}));
  EXPECT_EQ(bound(aslc_rt_ia_time, 3), (std::vector<int32_t>{11, 54, 25}));
  EXPECT_EQ(bound(aslc_rt_ia_date, 3), (std::vector<int32_t>{2026, 12, 25}));
  g_hooks.clock = 951868799999000u;  // 2000-02-29 23:59:59.999, a leap day
  EXPECT_EQ(bound(aslc_rt_ia_date, 3), (std::vector<int32_t>{2000, 2, 29}));
  EXPECT_EQ(bound(aslc_rt_ia_time, 4), (std::vector<int32_t>{23, 59, 59, 999}));
  g_hooks.clock = 0;
  EXPECT_EQ(bound(aslc_rt_ia_date, 3), (std::vector<int32_t>{1970, 1, 1}));
  EXPECT_EQ(evalInt(Fn(ASLC_FN_TIME)), 0);
  g_hooks.clock = 2147483647000u;  // the last millisecond an int holds
  EXPECT_EQ(evalInt(Fn(ASLC_FN_TIME)), 2147483647);
}

// The same seed gives the same numbers, all in [0, 1).
TEST_F(RuntimeClock, RandomNumbersRepeatAfterTheSameSeed) {
  std::vector<float> first, second;
  aslc_rt_seed(&prog, 42);
  for (int k = 0; k < 1000; ++k) first.push_back(floatOf(eval(Fn(ASLC_FN_RANDOM))));
  aslc_rt_seed(&prog, 42);
  for (int k = 0; k < 1000; ++k) second.push_back(floatOf(eval(Fn(ASLC_FN_RANDOM))));
  EXPECT_EQ(first, second);
  std::set<float> distinct(first.begin(), first.end());
  EXPECT_GT(distinct.size(), 990u);
  for (float x : first) {
    EXPECT_GE(x, 0.0f);
    EXPECT_LT(x, 1.0f);
  }
  float scaled = floatOf(eval(Fn(ASLC_FN_RANDOM_SCALED, {Int(10)})));
  EXPECT_GE(scaled, 0.0f);
  EXPECT_LT(scaled, 10.0f);
}
