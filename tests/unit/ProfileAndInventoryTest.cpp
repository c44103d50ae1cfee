// The embedded-profile check (what aslc compiles) and the inventory of
// goals, actions and beliefs an agent uses.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "TestSupport.h"
#include "frontend/Inventory.h"
#include "frontend/ProfileCheck.h"
#include "frontend/Signature.h"
#include "frontend/StandardLibrary.h"
#include "support/Utf8.h"

namespace aslc {
namespace {

// Parses `source` (which must be free of syntax errors) and runs the
// profile check on it; returns the profile's diagnostics.
std::unique_ptr<test::Parsed> check(const std::string& source) {
  auto p = test::parse(source);
  EXPECT_TRUE(p->consumer.empty()) << "syntax errors:\n" << test::dump(p->consumer);
  checkEmbeddedProfile(*p->agent, p->sources, *p->diags);
  return p;
}

// ------------------------------------------------------------------ profile

// The four implemented internal actions are accepted, in a body.
TEST(ProfileCheck, AcceptsSupportedInternalActions) {
  auto p = check("+!g <- .print(a, \"b\", 1); .println(x); .fail; .stopMAS.\n");
  EXPECT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
}

// The standard library table compiles exactly those four, .my_name, .log,
// the .drop_all_* actions and the actions on lists and terms (frontend/StandardLibrary.h,
// compiledActions).
TEST(ProfileCheck, SupportedList) {
  std::set<std::string_view> actual;
  for (const LibraryEntry& e : standardLibrary()) {
    // The compiled functions: StandardLibraryTest.cpp.
    if (e.kind == LibraryKind::InternalAction && e.status == LibraryStatus::Compiled) actual.insert(e.name);
  }
  EXPECT_EQ(actual, (std::set<std::string_view>{".print", ".println", ".fail", ".stopMAS", ".atom", ".concat", ".delete",
                                                 ".drop_all_desires", ".drop_all_events", ".drop_all_intentions", ".empty", ".ground", ".length", ".list", ".literal", ".max", ".member",
                                                 ".log", ".min", ".my_name", ".nth", ".number", ".reverse", ".sort", ".string", ".structure",
                                             ".range", ".sublist", ".prefix", ".suffix", ".difference",
                                             ".intersection", ".union", ".my_name", ".findall", ".setof", ".count",
                                             ".abolish", ".date", ".random", ".set_random_seed", ".time", ".wait"}));
}

// A plain agent with beliefs, rules, goals and control flow passes.
TEST(ProfileCheck, AcceptsPlainAgent) {
  auto p = check(
      "count(0).\n"
      "ready :- count(N) & N > 0.\n"
      "!start.\n"
      "+!start : ready & not ~blocked <- ?count(N); -+count(N + 1); +seen; -seen;\n"
      "    if (N > 3) { !!next } elif (N == 0) { .print(zero) } else { move(N) }\n"
      "    while (count(C) & C < 10) { -+count(C + 1) }.\n"
      "+!next.\n");
  EXPECT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
}

// Known Jason internal actions are "not supported", with the reason.
TEST(ProfileCheck, RejectsKnownInternalActions) {
  auto p = check("+!a <- .send(bob, tell, hi).\n+!b <- .add_plan({+!x <- y}).\n+!c <- .shuffle([1], L).\n");
  ASSERT_EQ(p->consumer.size(), 3u) << test::dump(p->consumer);
  for (const Diagnostic& d : p->consumer.diagnostics) EXPECT_EQ(d.id, DiagId::UnsupportedInternalAction);
  EXPECT_EQ(p->consumer[0].message,
            "internal action '.send' is not supported by the embedded profile: "
            "one agent runs per program and agents exchange no messages");
  EXPECT_EQ(p->span(p->consumer[0].range), "1:8-1:13");
  EXPECT_EQ(p->consumer[1].message,
            "internal action '.add_plan' is not supported by the embedded profile: "
            "the plan library is fixed at compile time so that its bounds can be proven");
  EXPECT_EQ(p->consumer[2].message,
            "internal action '.shuffle' is not supported by the embedded profile: not implemented yet");
}

// Unknown internal actions are errors, with a suggestion when one is close.
TEST(ProfileCheck, RejectsUnknownInternalActions) {
  auto p = check("+!a <- .prnt(x).\n+!b <- .frobnicate(1).\n");
  ASSERT_EQ(p->consumer.size(), 2u) << test::dump(p->consumer);
  EXPECT_EQ(p->consumer[0].id, DiagId::UnknownInternalAction);
  EXPECT_EQ(p->consumer[0].message, "unknown internal action '.prnt'; did you mean '.print'?");
  EXPECT_EQ(p->consumer[1].id, DiagId::UnknownInternalAction);
  EXPECT_EQ(p->consumer[1].message, "unknown internal action '.frobnicate'");
}

// An internal action that acts (.fail, .stopMAS) may not appear in a
// context or rule; the actions on lists and terms and .print may.
TEST(ProfileCheck, InternalActionInContextOrRule) {
  auto p = check("r :- .fail.\n+!g : .stopMAS <- true.\ns :- .print(y) & .member(a, [a]).\n");
  ASSERT_EQ(p->consumer.size(), 2u) << test::dump(p->consumer);
  EXPECT_EQ(p->consumer[0].id, DiagId::UnsupportedConstruct);
  EXPECT_EQ(p->consumer[0].message,
            "internal action '.fail' in a context or rule is not supported by the embedded profile: "
            "contexts are evaluated while a plan is chosen and must not act");
  EXPECT_EQ(p->span(p->consumer[0].range), "1:6-1:11");
  EXPECT_EQ(p->consumer[1].id, DiagId::UnsupportedConstruct);
  EXPECT_EQ(p->span(p->consumer[1].range), "2:7-2:15");
}

// Profile errors come in source order, like every other diagnostic, even
// when items of different kinds are interleaved.
// BUG: checkEmbeddedProfile visits directives, beliefs, rules, initial goals
// and plans list by list, so a rule's error on line 2 is reported before a
// plan's error on line 1.
TEST(ProfileCheck, DiagnosticsInSourceOrder) {
  auto p = check("+!g : .stopMAS <- true.\nr :- .fail.\n");
  ASSERT_EQ(p->consumer.size(), 2u) << test::dump(p->consumer);
  EXPECT_EQ(p->lines(), (std::vector<std::uint32_t>{1, 2}));
}

// Each construct outside the profile is one UnsupportedConstruct error at
// the construct, in source order.
TEST(ProfileCheck, RejectsUnsupportedConstructs) {
  const struct {
    const char* source;
    const char* messageStart;
  } cases[] = {
      {"^!g <- a.\n", "a goal-state trigger '^!g'"},
      {"+!G <- a.\n", "a trigger given by a variable '+!G'"},
      {"+!g(G) <- !G.\n", "a goal given by a variable 'G'"},
      {"+!g <- +<b.\n", "the belief operator '+<'"},
      {"+!g <- +>b.\n", "the belief operator '+>'"},
      {"+!g <- ++b.\n", "the belief operator '++'"},
      {"+!g <- --b.\n", "the belief operator '--'"},
      {"+!g <- +{+!h <- a}.\n", "adding or removing plans at run time"},
      {"+!g <- -{+!h <- a}.\n", "adding or removing plans at run time"},
      {"+!g <- a & b.\n", "a formula that is no literal, goal or relation 'a & b'"},
      {"+!g <- !a |&| !b.\n", "fork/join '|&|'"},
      {"+!g <- !a ||| !b.\n", "fork/join '|||'"},
      {"+!g(T) <- T =.. L.\n", "'=..' (univ)"},
      {"+!g <- X::act.\n", "a namespace given by a variable 'X::act'"},
      {"+!g <- my.lib.f(1).\n", "the user-defined internal action 'my.lib.f'"},
      {"+!g <- x({a; b}).\n", "a plan term '{ ... }'"},
      {"{ register_function(\"f\") }\n", "the 'register_function' directive"},
      {"@l[hard_deadline(10)] +!g.\n", "a plan deadline 'hard_deadline(...)'"},
      {"+!g <: done <- a.\n", "a goal condition '<: ...' (Jason-ER)"},
      {"+!g <- a. { +!h <- b. }\n", "sub-plans '{ ... }' after a plan (Jason-ER)"},
      {"+b[a | T] <- .print(T).\n", "an annotation list with a tail '[... | T]'"},
      {"+!g <- ?(a & b).\n", "a test goal on a formula '?(a & b)'"},
      {"+!g <- X = { h :- b }; .print(X).\n", "a rule as a term '{ ... :- ... }'"},
      {"{ begin dg(g) }\n+!g.\n{ end }\n", "the goal pattern '{ begin dg(...) }'"},
  };
  for (const auto& c : cases) {
    auto p = check(c.source);
    ASSERT_EQ(p->consumer.size(), 1u) << c.source << test::dump(p->consumer);
    EXPECT_EQ(p->consumer[0].id, DiagId::UnsupportedConstruct) << c.source;
    EXPECT_EQ(p->consumer[0].message.rfind(c.messageStart, 0), 0u) << c.source << p->consumer[0].message;
    EXPECT_NE(p->consumer[0].message.find(" is not supported by the embedded profile: "), std::string::npos)
        << p->consumer[0].message;
  }
}

// A dotted name is a user-defined internal action wherever it occurs (in
// Jason `lib.f` always names a Java class), so a context, a rule body or a
// condition that uses one is rejected as well, never silently read as a
// belief.
// BUG: the check for dotted functors only runs in plan bodies; in contexts,
// rules and conditions `my.lib.f(1)` passes and becomes a belief query.
TEST(ProfileCheck, UserDefinedInternalActionOutsideBody) {
  auto p = check("+!g : my.lib.f(1) <- a.\nr :- my.lib.g.\n+!h <- if (my.lib.k) { a }.\n");
  ASSERT_EQ(p->consumer.size(), 3u) << test::dump(p->consumer);
  const char* names[] = {"my.lib.f", "my.lib.g", "my.lib.k"};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(p->consumer[i].id, DiagId::UnsupportedConstruct);
    EXPECT_NE(p->consumer[i].message.find(names[i]), std::string::npos) << p->consumer[i].message;
  }
}

// A construct quoted in a message is shortened without cutting a UTF-8
// character in two, so the message stays valid UTF-8.
// BUG: ProfileCheck's quote() cuts at byte 37 regardless of UTF-8, leaving
// a lone lead byte 0xC3 before "..." (the JSON printer then shows \ufffd).
TEST(ProfileCheck, ShortenedQuoteKeepsUtf8Whole) {
  // `^!g[note("` is 10 bytes, then 26 'a's, so 'é' occupies bytes 36-37.
  auto p = check("^!g[note(\"" + std::string(26, 'a') + "\xC3\xA9\")] <- a.\n");
  ASSERT_EQ(p->consumer.size(), 1u) << test::dump(p->consumer);
  const std::string& message = p->consumer[0].message;
  for (std::size_t i = 0; i < message.size();) {
    std::size_t n = utf8::sequenceLength(message, i);
    ASSERT_NE(n, 0u) << "invalid UTF-8 at byte " << i << " of: " << message;
    i += n;
  }
}

// Long constructs are shortened to 37 characters and "..." in messages.
TEST(ProfileCheck, LongQuotesAreShortened) {
  auto p = check("^!g[note(\"" + std::string(40, 'a') + "\")] <- a.\n");
  ASSERT_EQ(p->consumer.size(), 1u) << test::dump(p->consumer);
  EXPECT_EQ(p->consumer[0].message,
            "a goal-state trigger '^!g[note(\"" + std::string(27, 'a') +
                "...' is not supported by the embedded profile: not implemented yet");
}

// Unknown directives are errors of their own kind, with a suggestion.
TEST(ProfileCheck, UnknownDirective) {
  auto p = check("{ inclde(\"x.asl\") }\n{ frobnicate }\n");
  ASSERT_EQ(p->consumer.size(), 2u) << test::dump(p->consumer);
  EXPECT_EQ(p->consumer[0].id, DiagId::UnknownDirective);
  EXPECT_EQ(p->consumer[0].message, "unknown directive 'inclde'; did you mean 'include'?");
  EXPECT_EQ(p->start(p->consumer[0].range), "1:3");
  EXPECT_EQ(p->consumer[1].message, "unknown directive 'frobnicate'");
}

// .wait is compiled for a time (a number, a variable, an expression) and
// for a belief's change or a goal posted, as a plan term or a body term
// (Jason reads `{+b}` either way), with a timeout and the time it took; for
// a formula, a goal's failure or an annotated belief it is an error at its
// argument.
TEST(ProfileCheck, WaitsForATimeOrABeliefChange) {
  auto p = check("+!g <- .wait(100); .wait(T); .wait(T * 2 + 1); .wait({+b(X)}); .wait({-b}, 10); .wait({+c(1)}, 5, E);\n"
                 "  .wait({+!g(1)}); .wait(done); .wait({-!g}); .wait({+b[source(s)]}); .wait(1, 2); .wait({+b : c}).\n");
  ASSERT_EQ(p->consumer.size(), 5u) << test::dump(p->consumer);
  EXPECT_EQ(p->consumer[0].message,
            "'.wait' for a formula is not supported by the embedded profile: "
            "not implemented yet; '.wait(ms)', and '.wait({+b(X)}, ...)' for a belief's change or a goal's, are compiled");
  EXPECT_EQ(p->span(p->consumer[0].range), "2:26-2:30");
  EXPECT_EQ(p->consumer[1].message,
            "'.wait' for '{-!g}' is not supported by the embedded profile: "
            "not implemented yet; '.wait(ms)', and '.wait({+b(X)}, ...)' for a belief's change or a goal's, are compiled");
  EXPECT_EQ(p->consumer[2].message,
            "'.wait' for an annotated or namespaced belief '{+b[source(s)]}' is not supported by the embedded profile: "
            "not implemented yet");
  EXPECT_EQ(p->consumer[3].message, "'.wait(ms)' with more arguments is not supported by the embedded profile: not implemented yet");
  EXPECT_EQ(p->consumer[4].message,
            "'.wait' for '{+b : c}' is not supported by the embedded profile: "
            "not implemented yet; '.wait(ms)', and '.wait({+b(X)}, ...)' for a belief's change or a goal's, are compiled");
  EXPECT_EQ(p->consumer.ids(), std::vector<DiagId>(5, DiagId::UnsupportedConstruct));
}

// Unsupported internal actions are found inside nested bodies and arguments.
TEST(ProfileCheck, LooksInsideControlFlow) {
  auto p = check("+!g <- if (a) { .shuffle([1], L) } else { while (b) { .send(x, tell, y) } }.\n");
  EXPECT_EQ(p->consumer.ids(),
            (std::vector<DiagId>{DiagId::UnsupportedInternalAction, DiagId::UnsupportedInternalAction}))
      << test::dump(p->consumer);
}

// ------------------------------------------------------------------ inventory

// examples/maze/maze.asl
constexpr const char* kMaze =
    "!solve_maze.\n"
    "\n"
    "+!solve_maze : at_intersection <- \n"
    "    !!handle_intersection.\n"
    "\n"
    "+!solve_maze <- \n"
    "    follow_segment; \n"
    "    !!solve_maze.\n"
    "\n"
    "+!handle_intersection <- \n"
    "    check_situation; \n"
    "    !!make_decision;\n"
    "    !!solve_maze.\n"
    "\n"
    "+!make_decision : goal_found <-stop.\n"
    "+!make_decision : path_left <- turn_left. \n"
    "+!make_decision : path_straight <- forward. \n"
    "+!make_decision : path_right <- turn_right. \n"
    "+!make_decision <- rotate_180.\n";

std::set<std::string> names(const Uses& uses) {
  std::set<std::string> out;
  for (const auto& [signature, range] : uses) out.insert(signature.str());
  return out;
}

using Names = std::set<std::string>;

// The maze agent compiles as is: no syntax or profile errors.
TEST(Inventory, MazeIsInProfile) {
  auto p = check(kMaze);
  EXPECT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
  EXPECT_EQ(p->agent->plans.size(), 8u);
  EXPECT_EQ(p->agent->initialGoals.size(), 1u);
}

// The maze agent handles three goals, calls seven actions, reads five beliefs.
TEST(Inventory, MazeAgent) {
  auto p = test::parse(kMaze);
  ASSERT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
  Inventory inv = takeInventory(*p->agent);
  EXPECT_EQ(names(inv.goalsHandled), (Names{"solve_maze/0", "handle_intersection/0", "make_decision/0"}));
  EXPECT_EQ(names(inv.goalsPosted), (Names{"solve_maze/0", "handle_intersection/0", "make_decision/0"}));
  EXPECT_EQ(names(inv.actions), (Names{"follow_segment/0", "check_situation/0", "stop/0", "turn_left/0",
                                       "forward/0", "turn_right/0", "rotate_180/0"}));
  EXPECT_EQ(inv.actions.size(), 7u);
  EXPECT_EQ(names(inv.beliefsRead),
            (Names{"at_intersection/0", "goal_found/0", "path_left/0", "path_straight/0", "path_right/0"}));
  EXPECT_EQ(inv.beliefsRead.size(), 5u);
  EXPECT_TRUE(inv.internalActions.empty());
  EXPECT_TRUE(inv.beliefsAdded.empty());
  EXPECT_TRUE(inv.beliefsRemoved.empty());
  EXPECT_TRUE(inv.beliefsDeclared.empty());
}

// Each use keeps the place it first occurs.
TEST(Inventory, MazeFirstUses) {
  auto p = test::parse(kMaze);
  Inventory inv = takeInventory(*p->agent);
  auto where = [&](const Uses& uses, const std::string& name) {
    auto it = uses.find(Signature{name, 0});
    return it == uses.end() ? std::string("<none>") : p->span(it->second);
  };
  EXPECT_EQ(where(inv.goalsHandled, "solve_maze"), "3:3-3:13");
  EXPECT_EQ(where(inv.goalsPosted, "solve_maze"), "1:2-1:12");
  EXPECT_EQ(where(inv.goalsPosted, "make_decision"), "12:7-12:20");
  EXPECT_EQ(where(inv.actions, "stop"), "15:32-15:36");
  EXPECT_EQ(where(inv.beliefsRead, "path_right"), "18:19-18:29");
}

// Every category, from every place a use can occur.
TEST(Inventory, EveryCategory) {
  auto p = test::parse(
      "count(0).\n"
      "ready :- count(N) & N > 0.\n"
      "!start.\n"
      "+!start : ready & not ~blocked & .print(x) <-\n"
      "    ?count(N);\n"
      "    if (door(open)) { walk; .print(N) } else { wait(1) }\n"
      "    while (low_battery) { charge }\n"
      "    for (item(I)) { pick(I) }\n"
      "    -+count(N + 1);\n"
      "    +seen(x);\n"
      "    -seen(y);\n"
      "    !!next;\n"
      "    !a |&| !b.\n"
      "+!next <- stop.\n"
      "-!next <- recover.\n"
      "+?where(X) <- locate.\n");
  ASSERT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
  Inventory inv = takeInventory(*p->agent);
  // Only `+!g` triggers handle goals.
  EXPECT_EQ(names(inv.goalsHandled), (Names{"start/0", "next/0"}));
  EXPECT_EQ(names(inv.goalsPosted), (Names{"start/0", "next/0", "a/0", "b/0"}));
  EXPECT_EQ(names(inv.actions),
            (Names{"walk/0", "wait/1", "charge/0", "pick/1", "stop/0", "recover/0", "locate/0"}));
  EXPECT_EQ(names(inv.internalActions), (Names{".print/1"}));
  EXPECT_EQ(names(inv.beliefsRead),
            (Names{"count/1", "ready/0", "~blocked/0", "door/1", "low_battery/0", "item/1"}));
  // `-+b` replaces, so it adds; only `-b` removes.
  EXPECT_EQ(names(inv.beliefsAdded), (Names{"count/1", "seen/1"}));
  EXPECT_EQ(names(inv.beliefsRemoved), (Names{"seen/1"}));
  EXPECT_EQ(names(inv.beliefsDeclared), (Names{"count/1", "ready/0"}));
}

// "Each use is kept with the first place it occurs" (Inventory.h): a goal
// posted in a plan before the initial goal is written keeps the plan's place.
// BUG: takeInventory walks initial goals before plans (and beliefs before
// rules), so the later initial goal is kept as the first use.
TEST(Inventory, FirstUseInSourceOrderAcrossItemKinds) {
  auto p = test::parse("+!start <- !g.\n!g.\np :- q.\np.\n");
  ASSERT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
  Inventory inv = takeInventory(*p->agent);
  auto posted = inv.goalsPosted.find(Signature{"g", 0});
  ASSERT_NE(posted, inv.goalsPosted.end());
  EXPECT_EQ(p->start(posted->second), "1:13");
  auto declared = inv.beliefsDeclared.find(Signature{"p", 0});
  ASSERT_NE(declared, inv.beliefsDeclared.end());
  EXPECT_EQ(p->start(declared->second), "3:1");
}

// Signatures order by name, then arity, and print as name/arity.
TEST(Inventory, Signature) {
  Signature a{"b", 2};
  Signature b{"b", 10};
  Signature c{"c", 0};
  EXPECT_LT(a, b);
  EXPECT_LT(b, c);
  EXPECT_EQ(b.str(), "b/10");
  EXPECT_EQ((Signature{"~b", 1}).str(), "~b/1");
}

}  // namespace
}  // namespace aslc
