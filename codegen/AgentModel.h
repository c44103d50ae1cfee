// The agent as code generation sees it: every name numbered (atoms, strings,
// predicates, triggers), every term a pattern in one constant pool of cells
// (the runtime's encoding, runtime/src/rt.h), every plan a list of steps
// with resolved jumps, every context a query tree. Storage sizes come from
// the analysis' bounds, so the object and the report cannot disagree.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analysis/Bounds.h"
#include "analysis/PlanSteps.h"
#include "analysis/Program.h"
#include "frontend/StandardLibrary.h"
#include "support/Diagnostics.h"

namespace aslc::codegen {

inline constexpr std::uint16_t kNone = 0xFFFF;

// One cell of a pattern, as in the runtime's aslc_cell.
struct Cell {
  std::uint8_t tag = 0;
  std::uint8_t arity = 0;
  std::uint16_t size = 1;
  std::uint32_t value = 0;
};

enum CellTag : std::uint8_t { kFree, kInt, kFloat, kAtom, kString, kStruct, kNil, kCons, kVar, kAnon, kOp, kBelief, kCall, kFunction, kAction };
enum OpCode : std::uint32_t {
  kAdd, kSub, kMul, kDiv, kIntDiv, kMod, kPow, kNeg,
  kLess, kLessEqual, kGreater, kGreaterEqual, kEqual, kNotEqual, kUnify,
  kAnd, kOr, kNot, kTrue, kFalse
};
enum TriggerKind : std::uint16_t { kAddBelief, kRemoveBelief, kAddGoal, kRemoveGoal, kAddTest };

// `count` terms, one after another, from `offset` in the pool.
struct PatternRef {
  std::uint32_t offset = 0;
  std::uint32_t count = 0;
};

struct PredicateModel {
  Signature signature;  // `~b` keeps its tilde
  unsigned cells = 0;     // per belief
  unsigned capacity = 0;  // from the bounds
  unsigned groups = 0;    // a predicate with rules: its store's group counts (analysis::BeliefOrder)
  std::uint16_t addTrigger = kNone, removeTrigger = kNone;
  std::uint32_t nameAtom = 0;
  const InterfaceDecl* percept = nullptr;  // polled in the belief update
  bool annotated = false;  // its beliefs store annotations after their arguments
};

// A program with annotations has the implied lists [source(self)] and
// [source(percept)] in its pool, and the atom `source`.
struct AnnotationsModel {
  PatternRef self, percept;
  std::uint32_t sourceAtom = 0;
};

struct TriggerModel {
  analysis::TriggerKey key;
  TriggerKind kind;
  std::uint16_t failure = kNone;  // +!g: the -!g trigger, if a -!g plan exists
  bool hasPlans = false;
  bool waited = false;  // a .wait waits for it: its changes are noticed even without a plan
  std::uint32_t nameAtom = 0;
  std::vector<std::uint16_t> plans;  // model plan indices, source order
};

// A rule predicate: its clauses are clauses[first .. first + count), in
// belief-base order with its stored beliefs among them (runtime/src/rt.h).
struct RuleModel {
  Signature signature;
  std::uint16_t first = 0, count = 0;
  std::uint16_t predicate = kNone;  // where its beliefs are stored, if it can hold any
};

// A clause as the runtime's solver runs it: its head's arguments and its
// body, a goal pattern (kBelief, kCall and kOp cells) over its own variables;
// or the predicate's stored beliefs of one group.
struct ClauseModel {
  PatternRef head;
  PatternRef body;
  unsigned variables = 0;
  std::optional<unsigned> storedGroup;
};

// A context, an `if`/`while` condition or a test goal, compiled to a search.
// Library: a compiled internal action as a goal; one that enumerates keeps
// its place in the enumeration (runtime/src/library.c, _next) in a word of
// the function's stack while the search lasts, and is retried from there
// at most `solutions` times.
struct Query {
  // Print: .print or .println, which prints its arguments each time the
  // search reaches it and holds once. Collect: .findall, .setof or .count
  // as a goal, which searches every solution of `lhs` and holds once, with
  // its result bound.
  enum class Kind { True, False, Belief, Rule, Test, And, Or, Not, Library, Print, Collect } kind = Kind::True;
  std::uint32_t predicate = 0;  // Belief
  // Belief, Library, Print: the arguments; Rule: one kCall cell; Test: one
  // relational expression; Collect: the template (but for .count), then the result.
  PatternRef pattern;
  const CompiledAction* library = nullptr;  // Library, Collect
  std::uint32_t solutions = 1;              // Library
  std::unique_ptr<Query> lhs, rhs;
  // The calls of the function .count(Q) a formula or a goal evaluates: each
  // query is searched before it, and its count written (an int) to its
  // frame cell, which the patterns read. A goal of a search (but And, Or,
  // Not, Collect) evaluates those of its arguments when the search reaches it.
  struct Count {
    std::unique_ptr<Query> query;
    std::uint32_t cell;
  };
  std::vector<Count> counts;
};

// A `for` head: the solutions of its query, found when the loop starts,
// are kept in the frame from cell `offset` (analysis/ForLoops.h): a state
// cell (the next solution + 1, 0 before the loop starts; the count), then
// `capacity` solutions of the `stored` variables.
struct LoopModel {
  struct Stored {
    std::uint32_t offset, cells;  // a variable's room in the frame
  };
  std::uint32_t offset = 0, capacity = 0;
  std::vector<Stored> stored;       // kept per solution, rooms one after another
  std::uint32_t solutionCells = 0;  // their sum
};

struct StepModel {
  analysis::StepKind kind;
  SourceRange range;
  PatternRef args;           // the formula's arguments or expression
  std::uint32_t id = 0;      // the predicate (beliefs) or trigger (goals; a test goal's +?g plans, or kNone)
  std::uint16_t next = 0;    // pc after the step, jumps followed
  std::uint16_t onTrue = 0;  // Branch
  std::uint16_t onFalse = 0;
  bool tailCall = false;
  // Achieve: the goal's declared depth (0: none). The formula fails when the
  // intention already holds that many frames of the goal's plans.
  std::uint16_t depthLimit = 0;
  // Achieve, Test: the goal may bind the frame's variables when it finishes:
  // its index in AgentModel::sites, or kNone.
  std::uint16_t site = kNone;
  const InterfaceDecl* action = nullptr;  // Action
  const CompiledAction* library = nullptr;  // Library: the internal action and its runtime function
  std::unique_ptr<Query> query;           // Branch, Test
  // A `while` test: the variables the loop binds first, unbound again before
  // each test (Jason tests each iteration under the bindings from before the loop).
  // A `for` head resets the loop's variables before each iteration too.
  std::vector<std::uint32_t> resetVars;
  std::optional<LoopModel> loop;  // a `for` head
  // The calls of the function .count(Q) the step evaluates, searched when
  // the step runs, before anything else.
  std::vector<Query::Count> counts;
};

struct PlanModel {
  std::uint16_t trigger = 0;
  PatternRef triggerArgs;  // one more than the arity: the trigger's annotations
  std::optional<std::uint32_t> annotatedPredicate;  // with them, its predicate
  std::unique_ptr<Query> context;  // null: none
  unsigned variables = 0;
  unsigned loopCells = 0;  // after the variables: the `for` loops' solutions, then a cell per .count(Q)
  std::vector<StepModel> steps;
  bool atomic = false;  // `@l[atomic]` (analysis::PlanCode::atomic)
};

struct InitialModel {
  std::uint32_t id = 0;  // predicate (belief) or trigger (goal)
  PatternRef args;
  std::uint16_t group = 0;  // a belief of a predicate with rules: its group
};

struct AgentModel {
  std::string name;  // the symbol prefix
  std::vector<std::string> atoms;
  std::vector<std::string> strings;
  std::vector<Cell> pool;
  std::vector<PredicateModel> predicates;
  std::vector<TriggerModel> triggers;
  std::vector<PlanModel> plans;
  std::vector<InitialModel> initialBeliefs;  // source order
  std::vector<InitialModel> initialGoals;
  std::vector<RuleModel> rules;
  std::optional<AnnotationsModel> annotations;
  // The most elements of an annotation list a pattern matches as a subset
  // of a belief's (runtime/src/annotations.c): 0 where none does.
  unsigned annotationElements = 0;
  std::vector<ClauseModel> clauses;
  // The internal actions of rule bodies (kAction goals, by pool offset):
  // the most solutions of each (analysis/LibraryGoals.h).
  std::map<std::uint32_t, std::uint32_t> actionSolutions;
  // The arguments of the `!g` and `?g` formulas a finished goal is unified
  // with (the runtime's sites: a waiting frame names one).
  std::vector<PatternRef> sites;
  // Storage, from the bounds.
  analysis::SolverSize solver;
  unsigned eventCapacity = 0, eventCells = 0;
  unsigned intentionCapacity = 0, stackCapacity = 0, frameCells = 0;
  bool waits = false;  // some plan calls .wait: the intentions' wake times are stored
  bool eventWaits = false;  // some .wait waits for an event: and the event
  std::uint64_t ramBytes = 0;  // the analysis' figure, which the storage must match
};

// Lowers a checked program. Constructs code generation does not handle yet
// are errors (codegen-unsupported); returns nothing if there was one.
std::optional<AgentModel> lowerAgent(const analysis::Program& program, const analysis::Bounds& bounds,
                                     std::string name, DiagnosticEngine& diags);

// The interface functions the object calls, each once: the actions its plans
// use (first use first) and the percepts it polls.
std::vector<const InterfaceDecl*> actionsCalled(const AgentModel& model);
std::vector<const InterfaceDecl*> perceptsPolled(const AgentModel& model);

// The bytes of each storage structure, in the runtime's layout: what the
// object's .bss holds. Their total must be the analysis' ram_bytes.
struct StorageSizes {
  std::uint64_t state, events, runQueue, intentions, solver;
  std::uint64_t wakeTimes = 0;  // an agent that calls .wait
  std::vector<std::uint64_t> beliefs;  // per predicate
  std::uint64_t total() const;
};
StorageSizes storageSizes(const AgentModel& model);

}  // namespace aslc::codegen
