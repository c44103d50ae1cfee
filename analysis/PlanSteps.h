// Plan bodies as the scheduler executes them: a flat list of steps, each
// costing one intention step (one body formula, one `if` test, one loop
// test), with jumps for the control structures. The bounds analysis runs
// this form; code generation will run the same steps.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "analysis/Bindings.h"
#include "analysis/Program.h"

namespace aslc::analysis {

enum class StepKind : std::uint8_t {
  Action,        // an environment action: may fail
  Print,         // .print, .println: never fails
  Fail,          // .fail
  Halt,          // .stopMAS
  Library,       // .length, .member, ...: a runtime call that may fail and bind (frontend/StandardLibrary.h)
  Constraint,    // X = Y + 1, X > 3: may fail
  Achieve,       // !g: posts an internal event and suspends
  AchieveAsync,  // !!g: posts an external event, continues
  Test,          // ?g: answered from beliefs, or by a +?g plan, or fails
  AddBelief,     // +b
  RemoveBelief,  // -b
  ReplaceBelief, // -+b
  Drop,          // .drop_all_intentions, .drop_all_desires, .drop_all_events: `drops` says what
  Abolish,       // .abolish(b): removes every match, each posting an external -b (event: -b)
  Branch,        // the test of an if/elif, a while, a for head: goes to one of `targets`
  Jump,          // back to a loop test, past an else: costs nothing
};

// What a Drop step removes, as bits (runtime/src/rt.h's ASLC_DROP_*): every
// other intention and the events they wait in; the events for goals; or
// every event (an intention waiting in one can never go on: it goes too).
enum DropBits : std::uint8_t { kDropIntentions = 1, kDropGoalEvents = 2, kDropEvents = 4 };

// The bits of Jason's internal action `name` that drops intentions or
// events, or 0.
std::uint8_t dropBitsOf(std::string_view name);

struct Step {
  StepKind kind;
  SourceRange range;
  std::optional<TriggerKey> event;  // the goal or belief it acts on
  std::vector<std::uint16_t> targets;  // Branch: where it may go; Jump: one target
  bool tailCall = false;  // Achieve: last formula, same predicate as the plan, hands nothing back
  const ast::Formula* formula = nullptr;
  // Achieve, Test: the goal has arguments that may be unbound when it runs, so
  // the plan that answers it hands its bindings back to this frame (Jason
  // unifies the finished goal with the formula that posted it).
  bool bindsBack = false;
  std::uint8_t drops = 0;  // Drop: DropBits
  // Library: `.wait`, whose intention waits, out of the run queue, until
  // some later cycle wakes it; for an event (`event`: `.wait({+b(X)})`), or
  // a time.
  bool waits = false;
};

struct PlanCode {
  std::size_t planIndex;  // into Agent::plans
  TriggerKey trigger;
  std::vector<Step> steps;  // pc == steps.size(): the plan has finished
  bool alwaysApplies;       // no context, or `true`
  std::vector<Signature> contextReads;  // beliefs its context reads
  std::size_t variables;    // distinct named variables in the plan
  // Labelled `@l[atomic]`: while an intention's stack holds such a plan, no
  // other intention runs and no other event is selected (Jason's atomic
  // intentions).
  bool atomic = false;
};

// Whether a plan's label carries Jason's `atomic` annotation.
bool isAtomic(const ast::Plan& plan);

// `ground`: Program::groundArguments(), for what the trigger binds;
// `interface`: Program::interface(), for what actions bind.
PlanCode compilePlan(const ast::Plan& plan, std::size_t index, const TriggerKey& trigger, const GroundArguments& ground,
                     const Interface* interface);

// The literals an expression queries (those under &, |, not), in order.
void forEachQueried(const ast::Term& expression, const std::function<void(const ast::Literal&)>& visit);

// The beliefs an expression reads (the named literals it queries).
void collectReads(const ast::Term& expression, std::vector<Signature>& into);

}  // namespace aslc::analysis
