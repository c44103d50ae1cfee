#include "frontend/StandardLibrary.h"

#include <algorithm>

#include "frontend/Ast.h"

namespace aslc {

namespace {

using S = LibraryStatus;
constexpr LibraryKind A = LibraryKind::InternalAction;
constexpr LibraryKind F = LibraryKind::Function;

// Jason 3's standard internal actions (the classes of jason.stdlib and its
// map, queue and set packages), then the arithmetic functions Jason
// registers by default (jason.functions: FunctionRegister's global ones and
// the agent's .count), with the arities their checkArity accepts. Sorted by
// name within each kind.
constexpr LibraryEntry kEntries[] = {
    {".abolish", A, S::Compiled},
    {".add_annot", A, S::NotYet},
    {".add_nested_source", A, S::NotYet},
    {".add_plan", A, S::FixedPlans},
    {".all_names", A, S::MultiAgent},
    {".asserta", A, S::NotYet},
    {".assertz", A, S::NotYet},
    {".at", A, S::NotYet},
    {".atom", A, S::Compiled},
    {".belief", A, S::NotYet},
    {".broadcast", A, S::MultiAgent},
    {".clone", A, S::MultiAgent},
    {".concat", A, S::Compiled},
    {".copy_term", A, S::NotYet},
    {".count", A, S::Compiled},
    {".create_agent", A, S::MultiAgent},
    {".current_intention", A, S::NotYet},
    {".date", A, S::Compiled},
    {".delete", A, S::Compiled},
    {".desire", A, S::NotYet},
    {".df_deregister", A, S::MultiAgent},
    {".df_register", A, S::MultiAgent},
    {".df_search", A, S::MultiAgent},
    {".df_subscribe", A, S::MultiAgent},
    {".difference", A, S::Compiled},
    {".done", A, S::NotYet},
    {".drop_all_desires", A, S::Compiled},
    {".drop_all_events", A, S::Compiled},
    {".drop_all_intentions", A, S::Compiled},
    {".drop_desire", A, S::NotYet},
    {".drop_event", A, S::NotYet},
    {".drop_future_intention", A, S::NotYet},
    {".drop_intention", A, S::NotYet},
    {".empty", A, S::Compiled},
    {".eval", A, S::NotYet},
    {".fail", A, S::Compiled},
    {".fail_goal", A, S::NotYet},
    {".findall", A, S::Compiled},
    {".foreach", A, S::NotYet},
    {".fork", A, S::NotYet},
    {".get_src_info", A, S::NotYet},
    {".ground", A, S::Compiled},
    {".if_then_else", A, S::NotYet},
    {".include", A, S::FixedPlans},
    {".intend", A, S::NotYet},
    {".intention", A, S::NotYet},
    {".internal_action", A, S::NotYet},
    {".intersection", A, S::Compiled},
    {".join", A, S::NotYet},
    {".kill_agent", A, S::MultiAgent},
    {".length", A, S::Compiled},
    {".list", A, S::Compiled},
    {".list_files", A, S::NoHost},
    {".list_plans", A, S::FixedPlans},
    {".list_rules", A, S::NotYet},
    {".literal", A, S::Compiled},
    {".log", A, S::Compiled},
    {".loop", A, S::NotYet},
    {".lower_case", A, S::NotYet},
    {".map.clear", A, S::NotYet},
    {".map.copy", A, S::NotYet},
    {".map.create", A, S::NotYet},
    {".map.get", A, S::NotYet},
    {".map.key", A, S::NotYet},
    {".map.put", A, S::NotYet},
    {".map.remove", A, S::NotYet},
    {".map.value", A, S::NotYet},
    {".max", A, S::Compiled},
    {".member", A, S::Compiled},
    {".min", A, S::Compiled},
    {".my_name", A, S::Compiled},
    {".namespace", A, S::NotYet},
    {".namespace_get_prop", A, S::NotYet},
    {".namespace_set_prop", A, S::NotYet},
    {".nano_time", A, S::NotYet},
    {".nth", A, S::Compiled},
    {".number", A, S::Compiled},
    {".perceive", A, S::NotYet},
    {".plan_label", A, S::FixedPlans},
    {".prefix", A, S::Compiled},
    {".print", A, S::Compiled},
    {".print_unifier", A, S::NotYet},
    {".printf", A, S::NotYet},
    {".println", A, S::Compiled},
    {".puts", A, S::NotYet},
    {".queue.add", A, S::NotYet},
    {".queue.add_all", A, S::NotYet},
    {".queue.clear", A, S::NotYet},
    {".queue.copy", A, S::NotYet},
    {".queue.create", A, S::NotYet},
    {".queue.head", A, S::NotYet},
    {".queue.remove", A, S::NotYet},
    {".queue.to_list", A, S::NotYet},
    {".random", A, S::Compiled},
    {".range", A, S::Compiled},
    {".relevant_plan", A, S::FixedPlans},
    {".relevant_plans", A, S::FixedPlans},
    {".relevant_rules", A, S::NotYet},
    {".remove_plan", A, S::FixedPlans},
    {".remove_source_annot", A, S::NotYet},
    {".rename_apart", A, S::NotYet},
    {".replace", A, S::NotYet},
    {".resume", A, S::NotYet},
    {".reverse", A, S::Compiled},
    {".save_agent", A, S::NoHost},
    {".send", A, S::MultiAgent},
    {".set.add", A, S::NotYet},
    {".set.add_all", A, S::NotYet},
    {".set.clear", A, S::NotYet},
    {".set.copy", A, S::NotYet},
    {".set.create", A, S::NotYet},
    {".set.difference", A, S::NotYet},
    {".set.intersection", A, S::NotYet},
    {".set.remove", A, S::NotYet},
    {".set.to_list", A, S::NotYet},
    {".set.union", A, S::NotYet},
    {".set_random_seed", A, S::Compiled},
    {".setof", A, S::Compiled},
    {".shuffle", A, S::NotYet},
    {".signal", A, S::NotYet},
    {".sort", A, S::Compiled},
    {".stopMAS", A, S::Compiled},
    {".string", A, S::Compiled},
    {".structure", A, S::Compiled},
    {".sublist", A, S::Compiled},
    {".substring", A, S::NotYet},
    {".succeed_goal", A, S::NotYet},
    {".suffix", A, S::Compiled},
    {".suspend", A, S::NotYet},
    {".suspended", A, S::NotYet},
    {".term2string", A, S::NotYet},
    {".time", A, S::Compiled},
    {".type", A, S::NotYet},
    {".union", A, S::Compiled},
    {".upper_case", A, S::NotYet},
    {".verbose", A, S::NoHost},
    {".version", A, S::NotYet},
    {".wait", A, S::Compiled},
    {".count", F, S::Compiled, 1, 1},  // in plan bodies: frontend/ProfileCheck.cpp
    {".length", F, S::Compiled, 1, 1},
    {"math.abs", F, S::Compiled, 1, 1},
    {"math.acos", F, S::Compiled, 1, 1},
    {"math.asin", F, S::Compiled, 1, 1},
    {"math.atan", F, S::Compiled, 1, 1},
    {"math.average", F, S::Compiled, 1, 1},
    {"math.ceil", F, S::Compiled, 1, 1},
    {"math.cos", F, S::Compiled, 1, 1},
    {"math.e", F, S::Compiled, 0, 0},
    {"math.floor", F, S::Compiled, 1, 1},
    {"math.log", F, S::Compiled, 1, 1},
    {"math.max", F, S::Compiled, 1, 2},
    {"math.mean", F, S::Compiled, 1, 1},
    {"math.median", F, S::Compiled, 1, 1},
    {"math.min", F, S::Compiled, 1, 2},
    {"math.pi", F, S::Compiled, 0, 0},
    {"math.random", F, S::Compiled, 0, 1},
    {"math.round", F, S::Compiled, 1, 1},
    {"math.sin", F, S::Compiled, 1, 1},
    {"math.sqrt", F, S::Compiled, 1, 1},
    {"math.std_dev", F, S::Compiled, 1, 1},
    {"math.sum", F, S::Compiled, 1, 1},
    {"math.tan", F, S::Compiled, 1, 1},
    {"system.time", F, S::Compiled, 0, 0},
};

using Args = FunctionArgs;
using Result = FunctionResult;

// The compiled functions, one per name and arity, in the order of the
// runtime's enum aslc_function (runtime/src/rt.h): the index is the id.
constexpr CompiledFunction kFunctions[] = {
    {"math.abs", 1, 0, "abs", Args::Number, Result::LikeArgument},
    {"math.max", 2, 1, "max", Args::Any, Result::Number},
    {"math.min", 2, 2, "min", Args::Any, Result::Number},
    {"math.max", 1, 3, "max_list", Args::List, Result::Number},
    {"math.min", 1, 4, "min_list", Args::List, Result::Number},
    // Whole numbers: an int where 32 bits hold them, else a float.
    {"math.round", 1, 5, "round", Args::Number, Result::Number},
    {"math.floor", 1, 6, "floor", Args::Number, Result::Number},
    {"math.ceil", 1, 7, "ceil", Args::Number, Result::Number},
    {"math.sqrt", 1, 8, "sqrt", Args::Number, Result::Float},
    {"math.log", 1, 9, "log", Args::Number, Result::Float},
    {"math.sin", 1, 10, "sin", Args::Number, Result::Float},
    {"math.cos", 1, 11, "cos", Args::Number, Result::Float},
    {"math.tan", 1, 12, "tan", Args::Number, Result::Float},
    {"math.asin", 1, 13, "asin", Args::Number, Result::Float},
    {"math.acos", 1, 14, "acos", Args::Number, Result::Float},
    {"math.atan", 1, 15, "atan", Args::Number, Result::Float},
    {"math.e", 0, 16, "e", Args::None, Result::Float},
    {"math.pi", 0, 17, "pi", Args::None, Result::Float},
    {"math.sum", 1, 18, "sum", Args::List, Result::Number},
    {"math.average", 1, 19, "average", Args::List, Result::Float},
    {"math.mean", 1, 20, "mean", Args::List, Result::Float},
    {"math.median", 1, 21, "median", Args::List, Result::Number},
    {"math.std_dev", 1, 22, "std_dev", Args::List, Result::Float},
    {".length", 1, 23, "length", Args::ListOrString, Result::Int},
    // Time and chance (runtime/src/clock.c): a generator seeded by a hook, the clock's milliseconds.
    {"math.random", 0, 24, "random", Args::None, Result::Float},
    {"math.random", 1, 25, "random_scaled", Args::Number, Result::Float},
    {"system.time", 0, 26, "time", Args::None, Result::Int},
};

}  // namespace

std::span<const CompiledFunction> compiledFunctions() { return kFunctions; }

const CompiledFunction* compiledFunction(std::string_view name, std::size_t arity) {
  for (const CompiledFunction& f : kFunctions) {
    if (f.name == name && f.arity == arity) return &f;
  }
  return nullptr;
}

const LibraryEntry* calledFunction(const ast::Term& t) {
  const auto* l = t.as<ast::Literal>();
  if (!l || l->functorKind != ast::FunctorKind::Atom || l->functor.find('.') == std::string::npos) return nullptr;
  return findFunction(l->functor, l->arity());
}

namespace {

void collectCounts(const ast::Term& t, std::vector<const ast::Literal*>& out) {
  using namespace ast;
  if (const auto* l = t.as<Literal>()) {
    if (l->functor == ".count" && l->args.size() == 1 && calledFunction(t)) {
      out.push_back(l);
      return;
    }
    for (const TermPtr& a : l->args) collectCounts(*a, out);
  } else if (const auto* list = t.as<List>()) {
    for (const TermPtr& e : list->elements) collectCounts(*e, out);
    if (list->tail) collectCounts(*list->tail, out);
  } else if (const auto* b = t.as<Binary>()) {
    collectCounts(*b->lhs, out);
    collectCounts(*b->rhs, out);
  } else if (const auto* u = t.as<Unary>()) {
    collectCounts(*u->operand, out);
  }
}

}  // namespace

std::vector<const ast::Literal*> countCalls(const ast::Term& t) {
  std::vector<const ast::Literal*> out;
  collectCounts(t, out);
  return out;
}

std::optional<WaitedEvent> waitedTrigger(const ast::Literal& call) {
  using namespace ast;
  if (call.functor != ".wait" || call.args.empty()) return std::nullopt;
  if (const auto* term = call.args[0]->as<PlanTerm>()) {
    const Plan& plan = term->plan;
    bool onlyTrigger = !plan.label && !plan.context && (!plan.body || plan.body->formulas.empty());
    if (!onlyTrigger) return std::nullopt;
    return WaitedEvent{plan.trigger.op, plan.trigger.type, plan.trigger.literal.get()};
  }
  const auto* body = call.args[0]->as<BodyTerm>();
  if (!body || body->body.formulas.size() != 1) return std::nullopt;
  const Formula& f = body->body.formulas.front();
  if (!f.term) return std::nullopt;
  switch (f.kind) {
    case FormulaKind::AddBelief: return WaitedEvent{TriggerOp::Add, TriggerType::Belief, f.term.get()};
    case FormulaKind::RemoveBelief: return WaitedEvent{TriggerOp::Remove, TriggerType::Belief, f.term.get()};
    case FormulaKind::Achieve: return WaitedEvent{TriggerOp::Add, TriggerType::Achieve, f.term.get()};
    default: return std::nullopt;
  }
}

std::span<const LibraryEntry> standardLibrary() { return kEntries; }

const LibraryEntry* findInternalAction(std::string_view name) {
  for (const LibraryEntry& e : kEntries) {
    if (e.kind == LibraryKind::InternalAction && e.name == name) return &e;
  }
  return nullptr;
}

const LibraryEntry* findFunction(std::string_view name, std::size_t arity) {
  for (const LibraryEntry& e : kEntries) {
    if (e.kind == LibraryKind::Function && e.name == name && arity >= e.minArity && arity <= e.maxArity) return &e;
  }
  return nullptr;
}

bool isFunctionName(std::string_view name) {
  return std::any_of(std::begin(kEntries), std::end(kEntries),
                     [&](const LibraryEntry& e) { return e.kind == LibraryKind::Function && e.name == name; });
}

namespace {

using R = ResultCells;
constexpr ActionOutput kNumber[] = {{-1, R::One}};                      // .length(L, N)
constexpr ActionOutput kMember[] = {{0, R::Element, 1}};                // .member(X, L)
constexpr ActionOutput kNth[] = {{0, R::One}, {2, R::Element, 1}};      // .nth(I, L, X)
constexpr ActionOutput kJoined[] = {{-1, R::Joined}};                   // .concat(L1, ..., R), .union(A, B, R)
constexpr ActionOutput kPartOfFirst[] = {{-1, R::Part, 0}};             // .reverse(L, R), .sort(L, R), .difference
constexpr ActionOutput kElementOfFirst[] = {{-1, R::Element, 0}};       // .max(L, X), .min(L, X)
constexpr ActionOutput kPartOfPrevious[] = {{-1, R::Part, -2}};         // .delete(X, L, R), .delete(I, J, L, R)
constexpr ActionOutput kPartOfSecond[] = {{-1, R::Part, 1}};            // .intersection(A, B, R): B's elements
constexpr ActionOutput kFirstNumber[] = {{0, R::One}};                  // .range(X, S, E)
constexpr ActionOutput kSublist[] = {{0, R::Part, 1}};                  // .sublist(S, L), .prefix, .suffix
constexpr ActionOutput kCollected[] = {{2, R::Collected, 0}};           // .findall(T, Q, L), .setof(T, Q, L)
constexpr ActionOutput kCount[] = {{1, R::One}};                        // .count(Q, N)
constexpr ActionOutput kClock[] = {{0, R::One}, {1, R::One}, {2, R::One}, {-1, R::One}};  // .time(H, M, S[, MS]), .date
// .random(X[, N]) binds X; .random(L, X[, N]) an element of L (the runtime
// tells the forms apart by the first argument's value).
constexpr ActionOutput kRandom[] = {{0, R::One}, {1, R::Element, 0}};

// Sorted by name. The arities Jason accepts are in tests/jason/stdlib-actions-args.txt.
// Fields in CompiledAction's order: name, Jason's arities, the compiled ones,
// runtime, outputs, test, pattern, newString, query, enumerates, suspends.
constexpr CompiledAction kCompiled[] = {
    {".atom", 1, 1, 1, 1, "aslc_rt_ia_atom", {}, true},
    {".concat", 0, kAnyArgs, 2, kAnyArgs, "aslc_rt_ia_concat", kJoined, false, -1, 0},
    {".count", 2, 2, 2, 2, "aslc_rt_bag_count", kCount, false, -1, -1, 0},
    {".date", 3, 3, 3, 3, "aslc_rt_ia_date", kClock},
    {".delete", 3, 4, 3, 4, "aslc_rt_ia_delete", kPartOfPrevious, false, 0, -2},
    {".difference", 3, 3, 3, 3, "aslc_rt_ia_difference", kPartOfFirst},
    {".empty", 1, 1, 1, 1, "aslc_rt_ia_empty", {}},
    {".findall", 3, 3, 3, 3, "aslc_rt_bag_list", kCollected, false, -1, -1, 1},
    {".ground", 1, 1, 1, 1, "aslc_rt_ia_ground", {}, true},
    {".intersection", 3, 3, 3, 3, "aslc_rt_ia_intersection", kPartOfSecond},
    {".length", 2, 2, 2, 2, "aslc_rt_ia_length", kNumber},
    {".list", 1, 1, 1, 1, "aslc_rt_ia_list", {}, true},
    {".literal", 1, 1, 1, 1, "aslc_rt_ia_literal", {}, true},
    {".max", 2, 3, 2, 2, "aslc_rt_ia_max", kElementOfFirst},
    {".member", 2, 2, 2, 2, "aslc_rt_ia_member", kMember, false, -1, -1, -1, true},
    {".min", 2, 3, 2, 2, "aslc_rt_ia_min", kElementOfFirst},
    {".nth", 3, 3, 3, 3, "aslc_rt_ia_nth", kNth, false, -1, 1, -1, true},
    {".number", 1, 1, 1, 1, "aslc_rt_ia_number", {}, true},
    {".prefix", 2, 2, 2, 2, "aslc_rt_ia_prefix", kSublist, false, -1, 1, -1, true},
    {".random", 1, 3, 1, 3, "aslc_rt_ia_random", kRandom},
    {".range", 3, 4, 3, 4, "aslc_rt_ia_range", kFirstNumber, false, -1, -1, -1, true},
    {".reverse", 2, 2, 2, 2, "aslc_rt_ia_reverse", kPartOfFirst, false, -1, 0},
    {".set_random_seed", 0, kAnyArgs, 1, 1, "aslc_rt_ia_set_random_seed", {}},
    {".setof", 3, 3, 3, 3, "aslc_rt_bag_set", kCollected, false, -1, -1, 1},
    {".sort", 2, 2, 2, 2, "aslc_rt_ia_sort", kPartOfFirst},
    {".string", 1, 1, 1, 1, "aslc_rt_ia_string", {}, true},
    {".structure", 1, 1, 1, 1, "aslc_rt_ia_structure", {}, true},
    {".sublist", 2, 2, 2, 2, "aslc_rt_ia_sublist", kSublist, false, -1, 1, -1, true},
    {".suffix", 2, 2, 2, 2, "aslc_rt_ia_suffix", kSublist, false, -1, 1, -1, true},
    {".time", 3, 4, 3, 4, "aslc_rt_ia_time", kClock},
    {".union", 3, 3, 3, 3, "aslc_rt_ia_union", kJoined},
    // The intention waits (an outcome, runtime/src/clock.c): a number of
    // milliseconds; an event or a formula is not compiled yet.
    {".wait", 1, 3, 1, 3, "aslc_rt_ia_wait", {}, false, -1, -1, -1, false, true},
};

}  // namespace

std::span<const CompiledAction> compiledActions() { return kCompiled; }

std::uint32_t CompiledAction::id() const { return static_cast<std::uint32_t>(this - kCompiled); }

bool CompiledAction::isOutput(std::size_t k, std::size_t count) const {
  return std::any_of(outputs.begin(), outputs.end(), [&](const ActionOutput& o) { return argumentAt(o.argument, count) == k; });
}

bool CompiledAction::needsValue(std::size_t k, std::size_t count) const {
  // A query action reads its query and template under the query's solutions.
  if (query >= 0) return false;
  return !test && !isOutput(k, count) && (pattern < 0 || argumentAt(pattern, count) != k);
}

const CompiledAction* findCompiledAction(std::string_view name) {
  for (const CompiledAction& a : kCompiled) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

std::string_view reasonFor(LibraryStatus status, LibraryKind kind) {
  switch (status) {
    case S::Compiled: return "compiled";
    case S::NotYet:
      return kind == LibraryKind::Function ? "not compiled yet" : "not implemented yet";
    case S::MultiAgent: return "one agent runs per program and agents exchange no messages";
    case S::FixedPlans: return "the plan library is fixed at compile time so that its bounds can be proven";
    case S::NoHost: return "it needs a file system or a logger, which a microcontroller does not have";
  }
  return "not implemented yet";
}

std::string_view reasonFor(const LibraryEntry& entry) {
  return entry.why.empty() ? reasonFor(entry.status, entry.kind) : entry.why;
}

}  // namespace aslc
