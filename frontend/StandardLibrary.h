// Jason's standard library as aslc knows it: every standard internal action
// and every arithmetic function Jason registers by default, each with what
// aslc does with it. One table, so that nothing of Jason's is ever called
// "unknown" or passed through unevaluated.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace aslc {

namespace ast {
struct Term;
struct Literal;
enum class TriggerOp : std::uint8_t;
enum class TriggerType : std::uint8_t;
}

enum class LibraryKind : std::uint8_t { InternalAction, Function };

// Why an entry is not compiled; `Compiled` entries are.
enum class LibraryStatus : std::uint8_t {
  Compiled,
  NotYet,       // part of the single-agent language, not implemented yet
  MultiAgent,   // needs other agents, messages or a directory facilitator
  FixedPlans,   // changes or inspects the plan library at run time
  NoHost,       // needs what a microcontroller lacks (files, a JVM, a logger)
};

struct LibraryEntry {
  std::string_view name;  // as written in AgentSpeak: `.print`, `math.abs`
  LibraryKind kind;
  LibraryStatus status;
  // Functions only: the arities Jason accepts (checkArity).
  std::uint8_t minArity = 0;
  std::uint8_t maxArity = 0;
  // Why it is not compiled, where the status' general reason says too little.
  std::string_view why = {};
};

// How a compiled function takes its arguments (for the checks).
enum class FunctionArgs : std::uint8_t {
  None,
  Number,        // one number
  List,          // one list, whose numbers it folds (others skipped or reported)
  ListOrString,  // .length
  Any,           // math.max and math.min of two: two numbers, or a list first
};

// The type of a compiled function's result.
enum class FunctionResult : std::uint8_t { Int, Float, Number, LikeArgument };

// A function that code generation compiles: a runtime function each
// (runtime/src/math.c, aslc_rt_function), named by `runtimeId`.
struct CompiledFunction {
  std::string_view name;
  std::uint8_t arity;
  std::uint8_t runtimeId;  // runtime/src/rt.h's enum aslc_function
  std::string_view runtimeName;  // its entry point is aslc_rt_fn_NAME (math.c)
  FunctionArgs args;
  FunctionResult result;
};

// Every compiled function, in the order of the runtime's enum aslc_function.
std::span<const CompiledFunction> compiledFunctions();
const CompiledFunction* compiledFunction(std::string_view name, std::size_t arity);

// The function `t` calls where Jason reads `t` as a function call (an atom
// functor with a dot, the name and arity of a registered function: Jason's
// parser, function()), else null. Its status says whether it is compiled.
const LibraryEntry* calledFunction(const ast::Term& t);

// The calls of the function `.count(Q)` in `t` (Q a query, as in a
// context), outermost first: those inside Q are not listed.
std::vector<const ast::Literal*> countCalls(const ast::Term& t);

// The event a `.wait({+b(X)}, ...)` waits for: the trigger of its first
// argument, a plan term with nothing else (`{+b(X)}`) or a one-formula body
// term (Jason's Trigger.tryToGetTrigger reads `{+b(X)}` either way); none
// for a time, a formula or another term.
struct WaitedEvent {
  ast::TriggerOp op;
  ast::TriggerType type;
  const ast::Term* literal;
};
std::optional<WaitedEvent> waitedTrigger(const ast::Literal& call);

// Every entry, internal actions first, each list in alphabetical order.
std::span<const LibraryEntry> standardLibrary();

// The internal action `name` (with its leading dot), or null.
const LibraryEntry* findInternalAction(std::string_view name);

// The arithmetic function `name` taking `arity` arguments, or null: Jason
// reads a literal as a function call only where name and arity both match.
const LibraryEntry* findFunction(std::string_view name, std::size_t arity);

// Whether some function has this name, whatever its arity.
bool isFunctionName(std::string_view name);

// Why an entry with this status is not compiled, as a diagnostic's reason.
std::string_view reasonFor(LibraryStatus status, LibraryKind kind);
// Why this entry is not compiled: its own reason, or its status'.
std::string_view reasonFor(const LibraryEntry& entry);

// ---- internal actions compiled to a runtime call (runtime/src/library.c)

// The cells a result bound to an output argument can take, from the
// arguments the action reads (term widths, analysis/TermWidths.cpp).
enum class ResultCells : std::uint8_t {
  One,      // a number
  Element,  // an element of the list argument `from`
  Part,     // at most the list argument `from` (reordered, or some of it)
  Joined,   // the list arguments before the last, one after another
  Collected,  // a list of one instance of argument `from` per solution of the query (.findall, .setof)
};

// An argument the action may bind, by position; a negative one counts from
// the end (-1: the last argument).
struct ActionOutput {
  std::int8_t argument;
  ResultCells cells;
  std::int8_t from = 0;  // Element, Part: the list argument, same convention
};

inline constexpr std::uint8_t kAnyArgs = 0xFF;

// A compiled internal action: Jason's arities (getMinArgs, getMaxArgs), the
// ones aslc compiles, what it may bind, and the runtime function that runs
// it. Every argument that is not an output is read, and needs a value (type
// tests excepted).
struct CompiledAction {
  std::string_view name;
  std::uint8_t jasonMinArgs, jasonMaxArgs;  // kAnyArgs: no maximum
  std::uint8_t minArgs, maxArgs;            // compiled
  std::string_view runtime;  // uint32_t f(p, args, count, vars, trail): 1 holds, 0 fails
  std::span<const ActionOutput> outputs;
  bool test = false;          // a type test: reads an argument that may be unbound
  std::int8_t pattern = -1;   // an argument read as a pattern, which may be unbound (.delete's first)
  // An argument that, given a string, would make a new string (.concat's
  // first, .reverse's): not compiled, strings being the program's constants.
  std::int8_t newString = -1;
  // An argument compiled as a query, as a context is (.findall's second,
  // .count's first): the action runs over all its solutions.
  std::int8_t query = -1;
  // Jason enumerates several solutions on backtracking (its execute returns
  // an iterator): the runtime also has aslc_rt_ia_NAME_next, which resumes
  // the enumeration (runtime/src/library.c). Contexts, conditions and rule
  // bodies retry it; a plan body takes the first solution, as Jason does.
  bool enumerates = false;
  // It may suspend the intention: the runtime function takes the intention
  // instead of the trail and returns an outcome (rt.h, aslc_outcome).
  bool suspends = false;

  // Its number in compiledActions(): the id a rule body's goal names
  // (runtime/src/rt.h, aslc_agent_action).
  std::uint32_t id() const;

  bool isOutput(std::size_t k, std::size_t count) const;
  // Whether argument k needs a value where the action runs.
  bool needsValue(std::size_t k, std::size_t count) const;
};

// .print or .println, which print one line each (runtime/src/format.c).
inline bool isPrint(std::string_view name) { return name == ".print" || name == ".println"; }

// The id after the compiled actions': .print or .println as a rule body's
// goal (runtime/src/rt.h, aslc_agent_action).
inline constexpr std::uint32_t kPrintGoalId = 0xFFFF;

// The internal actions compiled to runtime calls (not .print, .fail,
// .stopMAS and .abolish, which are steps of their own), or null.
const CompiledAction* findCompiledAction(std::string_view name);
std::span<const CompiledAction> compiledActions();

// The argument an ActionOutput position names in a call of `count` arguments.
inline std::size_t argumentAt(std::int8_t position, std::size_t count) {
  return position < 0 ? count - static_cast<std::size_t>(-position) : static_cast<std::size_t>(position);
}

}  // namespace aslc
