// Explores every run of the agent's reasoning cycle, with the data left out:
// contexts, conditions, actions and test goals may come out either way, and
// belief changes may or may not change the belief base. Scheduling is kept
// exactly as Jason's (FIFO events, one per cycle, round-robin intentions,
// one step per cycle, an atomic intention and its event first), because
// bounds depend on it. Every real run is one of the explored runs, so the maxima found are sound bounds; on programs whose
// contexts do not constrain the schedule they are reached by a real run.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "analysis/PlanSteps.h"
#include "analysis/Program.h"

namespace aslc::analysis {

// Where intentions and events come from: an initial goal or belief, a `!!g`
// or `-+b` formula, or a percept.
struct Origin {
  SourceRange range;
  std::string what;  // "!!make_decision", "initial goal !solve_maze", "percept +p/0"
};

// What an exploration may take unless told otherwise: 1,000,000 states or
// 128 MB of them, a few seconds. The fuzz targets lower it, so that one
// input takes a fraction of a second.
struct ExplorationBudget {
  std::size_t maxStates = 1000000;
  std::size_t maxStoredBytes = std::size_t{128} << 20;
};
ExplorationBudget& explorationBudget();

struct ExplorationLimits {
  // The exploration stops (Overflow::States) past either: states kept, and
  // the bytes their encodings take (which bounds its memory and, roughly,
  // its time).
  std::size_t maxStates = explorationBudget().maxStates;
  std::size_t maxStoredBytes = explorationBudget().maxStoredBytes;
  // More intentions or events than this count as unbounded (the
  // exploration stops); the stack is bounded beforehand (Bounds.cpp).
  unsigned maxMeasure = 64;
  unsigned maxStack = 64;
  // The stack bound is proven from an argument that shrinks (a goal posting
  // itself), which the exploration does not follow: a state with a deeper
  // stack cannot happen and is dropped instead of reported.
  bool deeperIsInfeasible = false;
  // A declared capacity of the event queue: an event that does not fit
  // stops the agent with a fault (as the generated code does). Percept
  // events are explored only with a capacity: the environment may change a
  // percept in every cycle, faster than events are handled.
  std::optional<unsigned> eventCapacity;
  // Goals with a declared depth: a `!g` for one may fail where it is posted
  // (the generated code's check at the depth).
  std::set<TriggerKey> limitedGoals;
  // The most beliefs each predicate holds: an .abolish removes up to that
  // many, each posting its event (a predicate not listed: none).
  std::map<Signature, unsigned> beliefCounts;
};

// One possible race: an intention that can act while an event whose plans'
// contexts read a percept (or a belief the actor changes) waits.
struct Race {
  std::size_t actor;   // Origin index
  std::size_t reader;  // Origin index
  std::size_t readingPlan;
  Signature belief;
};

struct Exploration {
  unsigned stackDepth = 0;
  unsigned intentions = 0;
  unsigned events = 0;
  std::size_t states = 0;
  std::size_t storedBytes = 0;  // of the states' encodings
  enum class Overflow { None, States, Stack, Intentions, Events } overflow = Overflow::None;
  // The worst cases, as origins (intentions, events) and plans (stack).
  std::vector<std::size_t> intentionOrigins;
  std::vector<std::size_t> eventOrigins;
  std::vector<std::size_t> deepestStack;  // plan indices, bottom first
  std::vector<Race> races;
};

class Explorer {
 public:
  // `percepts`: beliefs that the environment changes (the declared percepts
  // the agent reads; none without an interface).
  Explorer(const Program& program, const SourceManager& sources, std::vector<Signature> percepts);

  Exploration run(const ExplorationLimits& limits);
  const std::vector<Origin>& origins() const { return origins_; }
  const std::vector<PlanCode>& plans() const { return code_; }

 private:
  struct Impl;
  const Program& program_;
  const SourceManager& sources_;
  std::vector<Signature> percepts_;
  std::vector<PlanCode> code_;
  std::vector<Origin> origins_;
};

}  // namespace aslc::analysis
