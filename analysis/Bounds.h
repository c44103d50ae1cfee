// Static bounds of an agent: intention stack depth, intentions, queued
// events, beliefs, and the bytes of RAM each structure takes on a target.
// docs/bounds.md defines each bound against Jason's reasoning cycle. Code
// generation sizes its static storage from these same numbers.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "analysis/Declarations.h"
#include "analysis/LibraryGoals.h"
#include "analysis/Program.h"
#include "analysis/Rules.h"
#include "analysis/TermWidths.h"
#include "support/Diagnostics.h"

namespace aslc::analysis {

enum class Target { Rp2040, Host };
std::string_view spelling(Target target);

// The runtime's storage layout (runtime/src/rt.h, docs/bounds.md). The
// agent's state holds indices, never pointers, so it is the same on every
// target. The analysis reports these sizes and code generation allocates
// them: both use the functions below.
namespace storage {
inline constexpr unsigned kCellBytes = 8;   // a tag, an arity, a size, a 32-bit payload
inline constexpr unsigned kAlignment = 4;   // of every structure
inline constexpr std::uint64_t kStateBytes = 32;       // queue heads and counts, status, maxima
inline constexpr std::uint64_t kBeliefCountBytes = 4;  // per predicate with storage
// A frame: plan, pc, drop depth, the goal site it waits at; then its variables.
constexpr std::uint64_t frameBytes(std::uint64_t frameCells) { return 8 + frameCells * kCellBytes; }
constexpr std::uint64_t eventSlotBytes(std::uint64_t eventCells) { return 8 + eventCells * kCellBytes; }
// An intention: its depth, then its frames.
constexpr std::uint64_t intentionSlotBytes(std::uint64_t stackDepth, std::uint64_t frameCells) {
  return 4 + stackDepth * frameBytes(frameCells);
}
// The round-robin queue: a 16-bit slot number per intention.
constexpr std::uint64_t runQueueBytes(std::uint64_t intentions) {
  return (2 * intentions + kAlignment - 1) / kAlignment * kAlignment;
}
constexpr std::uint64_t beliefSlotBytes(std::uint64_t cells) { return cells * kCellBytes; }
// An agent that calls `.wait`: a 64-bit wake time per intention slot; one
// that waits for an event also the event (its literal and trigger, 32 bits
// each) and the time the wait started (runtime/src/cycle.c, wait_of).
inline constexpr std::uint64_t kWakeTimeBytes = 8;
inline constexpr std::uint64_t kEventWaitBytes = 24;
constexpr std::uint64_t waitBytes(bool events) { return events ? kEventWaitBytes : kWakeTimeBytes; }
// A predicate with rules counts its initial beliefs in each group after
// the first (analysis/Rules.h, BeliefOrder), 32 bits each, after its beliefs.
inline constexpr std::uint64_t kBeliefGroupBytes = 4;
// The rule solver (runtime/src/solver.c): its stack tops, then the clauses'
// variables, the goals to prove, the choice points and a 16-bit trail entry
// per variable cell. None without rules.
inline constexpr std::uint64_t kSolverNodeBytes = 16;
inline constexpr std::uint64_t kSolverChoiceBytes = 20;
constexpr std::uint64_t solverBytes(std::uint64_t cells, std::uint64_t nodes, std::uint64_t choices) {
  if (cells + nodes + choices == 0) return 0;
  return 8 + cells * kCellBytes + nodes * kSolverNodeBytes + choices * kSolverChoiceBytes +
         (2 * cells + kAlignment - 1) / kAlignment * kAlignment;
}
}  // namespace storage

struct BeliefBound {
  Signature signature;
  unsigned count = 0;      // most instances held at once
  unsigned cellsEach = 0;  // term storage per instance
  unsigned groups = 0;     // its store's group counts (BeliefOrder::groups)
  std::string why;         // how the count was found
  bool percept = false;
};

struct StructureSize {
  std::string name;
  std::uint64_t count;      // slots
  std::uint64_t bytesEach;  // per slot
  std::uint64_t overhead;   // bookkeeping of the whole structure
  std::uint64_t bytes() const { return count * bytesEach + overhead; }
};

struct Bounds {
  Target target = Target::Rp2040;
  bool complete = false;  // false: some bound could not be established (an error was reported)
  unsigned stackDepth = 0;
  unsigned intentions = 0;
  unsigned events = 0;
  unsigned frameCells = 0;  // term storage per frame
  std::vector<FrameLayout> frames;   // per plan: where its variables live
  std::vector<FrameLayout> clauses;  // per rule clause: its variables in the solver
  unsigned eventCells = 0;  // arguments per queued event
  SolverSize solver;        // the rule solver's stacks
  RuleDepths ruleDepths;    // how deep each recursive cycle of rules nests
  // The internal actions used as goals (contexts, conditions, rule bodies):
  // the most solutions of each, which bound its retries on backtracking.
  LibrarySolutions librarySolutions;
  std::vector<BeliefBound> beliefs;
  unsigned beliefsTotal = 0;
  // Some plan calls `.wait`: each intention slot keeps the time its wait
  // ends; some `.wait` waits for an event: and the event.
  bool waits = false;
  bool eventWaits = false;
  std::vector<StructureSize> ram;
  std::uint64_t ramBytes = 0;
  std::size_t statesExplored = 0;
  // Goals with a declared depth (`{ depth(connect/0, 3) }`): the most frames
  // of their +!g plans one intention holds; a `!g` that would go past it
  // fails where it is posted (docs/bounds.md, "Intention stack").
  std::map<Signature, unsigned> goalDepths;
  // The exploration gave up and intentions and events are counted instead
  // (the coarse-bounds warning): sound, but maybe far above a real run.
  bool coarse = false;
  // The cycle budgets the agent declares, per phase: checked against the
  // latency of its rp2040 object where one is built (driver/Latency.h).
  std::map<std::string, Declared> cycleBudgets;
  // What drives the worst cases, for people.
  std::vector<std::string> stackDrivers;       // the deepest stack's plans, bottom first
  std::vector<std::string> intentionDrivers;   // origins of the intentions alive at the worst point
  std::vector<std::string> eventDrivers;       // origins of the events queued at the worst point
};

// Computes the bounds and reports what makes one unbounded, a budget
// exceeded, a malformed capacity or budget, and possible races.
Bounds computeBounds(const Program& program, Target target, const SourceManager& sources, DiagnosticEngine& diags);

}  // namespace aslc::analysis
