// The table of Jason's standard library (frontend/StandardLibrary.h)
// against the lists recorded from Jason itself (tests/jason/): every
// internal action and function is in it once, none is "unknown" to the
// profile check, and no function ever passes the check unevaluated.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "TestSupport.h"
#include "frontend/ProfileCheck.h"
#include "frontend/StandardLibrary.h"

namespace aslc {
namespace {

std::vector<std::string> recorded(const std::string& name) {
  std::ifstream in(std::string(ASLC_JASON_FACTS) + "/" + name);
  EXPECT_TRUE(in) << "cannot read " << name;
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

std::vector<DiagId> profileOf(const std::string& source) {
  auto p = test::parse(source);
  EXPECT_TRUE(p->consumer.empty()) << source << test::dump(p->consumer);
  checkEmbeddedProfile(*p->agent, p->sources, *p->diags);
  return p->consumer.ids();
}

TEST(StandardLibrary, HasEveryInternalActionOfJasonOnce) {
  std::vector<std::string> jason = recorded("stdlib-actions.txt");
  ASSERT_EQ(jason.size(), 138u);
  std::multiset<std::string> table;
  for (const LibraryEntry& e : standardLibrary()) {
    if (e.kind == LibraryKind::InternalAction) table.insert(std::string(e.name));
  }
  EXPECT_EQ(table, std::multiset<std::string>(jason.begin(), jason.end()));
}

TEST(StandardLibrary, HasEveryFunctionOfJasonWithItsArities) {
  std::vector<std::string> jason = recorded("functions.txt");
  std::set<std::string> table;
  for (const LibraryEntry& e : standardLibrary()) {
    if (e.kind != LibraryKind::Function) continue;
    for (unsigned a = e.minArity; a <= e.maxArity; ++a) {
      EXPECT_TRUE(table.insert(std::string(e.name) + "/" + std::to_string(a)).second) << e.name;
    }
  }
  EXPECT_EQ(table, std::set<std::string>(jason.begin(), jason.end()));
  for (const std::string& f : jason) {
    std::size_t slash = f.rfind('/');
    EXPECT_NE(findFunction(f.substr(0, slash), std::stoul(f.substr(slash + 1))), nullptr) << f;
  }
  EXPECT_EQ(findFunction("math.abs", 2), nullptr);  // Jason reads math.abs(1, 2) as a plain structure
  EXPECT_TRUE(isFunctionName("math.abs"));
}

// What is compiled, and a reason for the rest.
TEST(StandardLibrary, StatusesAndReasons) {
  std::set<std::string> compiled;
  for (const LibraryEntry& e : standardLibrary()) {
    if (e.status == LibraryStatus::Compiled) {
      compiled.insert(std::string(e.name));
    } else {
      EXPECT_FALSE(reasonFor(e.status, e.kind).empty()) << e.name;
    }
  }
  // Both internal actions and functions (.length is both).
  EXPECT_EQ(compiled, (std::set<std::string>{".print", ".println", ".fail", ".stopMAS", ".abolish", ".atom", ".concat", ".count", ".delete",
                                             ".difference", ".drop_all_desires", ".drop_all_events", ".drop_all_intentions", ".empty", ".findall", ".ground", ".intersection", ".length", ".list",
                                             ".literal", ".log", ".max", ".member", ".min", ".my_name", ".nth", ".number", ".prefix",
                                             ".range", ".reverse", ".setof", ".sort", ".string", ".structure", ".sublist",
                                             ".suffix", ".union", "math.abs", "math.acos", "math.asin", "math.atan",
                                             "math.average", "math.ceil", "math.cos", "math.e", "math.floor",
                                             "math.log", "math.max", "math.mean", "math.median", "math.min",
                                             "math.pi", "math.round", "math.sin", "math.sqrt", "math.std_dev",
                                             "math.sum", "math.tan", ".date", ".random", ".set_random_seed", ".time",
                                             ".wait", "math.random", "system.time"}));
  EXPECT_EQ(findInternalAction(".send")->status, LibraryStatus::MultiAgent);
  EXPECT_EQ(findInternalAction(".add_plan")->status, LibraryStatus::FixedPlans);
  EXPECT_EQ(findInternalAction(".list_files")->status, LibraryStatus::NoHost);
  EXPECT_EQ(findInternalAction(".shuffle")->status, LibraryStatus::NotYet);
  EXPECT_EQ(findInternalAction(".nosuch"), nullptr);
}

// The internal actions compiled to runtime calls are exactly the compiled
// entries other than .print, .println, .fail and .stopMAS (steps of their
// own, as are the .drop_all_* actions and .abolish), .my_name and .log (a
// unification and a .print: frontend/JasonRewrites.h), and each has Jason's
// arities as recorded from Jason.
TEST(StandardLibrary, CompiledActionsHaveJasonsArities) {
  std::set<std::string> arities;
  for (const std::string& line : recorded("stdlib-actions-args.txt")) arities.insert(line);
  std::set<std::string> calls, compiled;
  for (const CompiledAction& a : compiledActions()) {
    calls.insert(std::string(a.name));
    std::string max = a.jasonMaxArgs == kAnyArgs ? "*" : std::to_string(a.jasonMaxArgs);
    EXPECT_TRUE(arities.contains(std::string(a.name) + "\targs " + std::to_string(a.jasonMinArgs) + ".." + max)) << a.name;
    // What aslc compiles is within what Jason accepts, and every output is
    // an argument of the longest form (`.random(L, X)`'s X is no argument
    // of `.random(X)`), its list one of the shortest.
    EXPECT_GE(a.minArgs, a.jasonMinArgs) << a.name;
    EXPECT_TRUE(a.jasonMaxArgs == kAnyArgs || a.maxArgs <= a.jasonMaxArgs) << a.name;
    std::uint8_t longest = a.maxArgs == kAnyArgs ? a.minArgs : a.maxArgs;
    for (const ActionOutput& o : a.outputs) {
      EXPECT_LT(argumentAt(o.argument, longest), longest) << a.name;
      EXPECT_LT(argumentAt(o.from, a.minArgs), a.minArgs) << a.name;
    }
    EXPECT_EQ(findCompiledAction(a.name), &a);
  }
  for (const LibraryEntry& e : standardLibrary()) {
    if (e.kind == LibraryKind::InternalAction && e.status == LibraryStatus::Compiled) compiled.insert(std::string(e.name));
  }
  for (const char* step : {".print", ".println", ".fail", ".stopMAS", ".my_name", ".log", ".drop_all_desires", ".drop_all_events",
                           ".drop_all_intentions", ".abolish"}) {
    compiled.erase(step);
  }
  EXPECT_EQ(calls, compiled);
  EXPECT_EQ(findCompiledAction(".print"), nullptr);
}

// The profile check knows every one of Jason's internal actions: each is
// compiled or "not supported" with its reason, never "unknown". (Two
// arguments: with one, `.count` and `.length` are functions.)
TEST(StandardLibrary, NoStandardInternalActionIsUnknown) {
  for (const std::string& action : recorded("stdlib-actions.txt")) {
    // Rewritten before the profile check (frontend/JasonRewrites.h).
    if (action == ".log" || action == ".my_name") continue;
    // A compiled runtime call takes its own arity (others are wrong-arity errors).
    std::string args = "(x, y)";
    if (action.starts_with(".drop_all_")) args = "";  // no argument
    if (action == ".abolish") args = "(x)";         // a step of its own, one argument
    if (const CompiledAction* a = findCompiledAction(action)) {
      args = a->suspends ? "(1" : "(x";  // .wait(ms)
      for (unsigned k = 1; k < a->minArgs; ++k) args += ", x";
      args += ")";
    }
    std::vector<DiagId> ids = profileOf("+!g <- " + action + args + ".\n");
    for (DiagId id : ids) EXPECT_NE(id, DiagId::UnknownInternalAction) << action;
    const LibraryEntry* e = findInternalAction(action);
    ASSERT_NE(e, nullptr) << action;
    if (e->status == LibraryStatus::Compiled) {
      EXPECT_TRUE(ids.empty()) << action;
    } else {
      EXPECT_EQ(ids, std::vector<DiagId>{DiagId::UnsupportedInternalAction}) << action;
    }
  }
}

// Every compiled function, with each arity Jason takes, has its runtime
// function; the ids are the table's order (runtime/src/rt.h's enum
// aslc_function, checked against it in RuntimeTest.cpp).
TEST(StandardLibrary, EveryCompiledFunctionHasARuntimeFunction) {
  for (const LibraryEntry& e : standardLibrary()) {
    if (e.kind != LibraryKind::Function || e.status != LibraryStatus::Compiled) continue;
    if (e.name == ".count") continue;  // a query, which generated code searches (codegen/Emitter.cpp, emitCount)
    for (unsigned a = e.minArity; a <= e.maxArity; ++a) EXPECT_NE(compiledFunction(e.name, a), nullptr) << e.name << "/" << a;
  }
  std::span<const CompiledFunction> all = compiledFunctions();
  for (std::size_t k = 0; k < all.size(); ++k) {
    EXPECT_EQ(all[k].runtimeId, k) << all[k].name;
    const LibraryEntry* e = findFunction(all[k].name, all[k].arity);
    ASSERT_NE(e, nullptr) << all[k].name;
    EXPECT_EQ(e->status, LibraryStatus::Compiled) << all[k].name;
  }
}

// A call is one where Jason reads one: the name and an arity it takes.
TEST(StandardLibrary, CalledFunctionIsJasonsReading) {
  auto called = [](const std::string& term) -> const LibraryEntry* {
    auto p = test::parse("+!g <- X = " + term + ".\n");
    const auto* unify = p->agent->plans.at(0).body->formulas.at(0).term->as<ast::Binary>();
    return unify ? calledFunction(*unify->rhs) : nullptr;  // the table's entry outlives the tree
  };
  EXPECT_NE(called("math.abs(1)"), nullptr);
  EXPECT_NE(called(".length([a])"), nullptr);
  EXPECT_NE(called("math.pi"), nullptr);
  EXPECT_EQ(called("math.abs(1, 2)"), nullptr);
  EXPECT_EQ(called("abs(1)"), nullptr);
  EXPECT_EQ(called("'math.abs'(1)"), nullptr);
}

// Every function of Jason's that is not compiled, with each arity it
// takes, is reported wherever it stands (a belief, an argument, a context,
// a rule), never passed on as a structure. The compiled ones pass the
// profile check (the conformance cases 200 and up run them).
TEST(StandardLibrary, NoFunctionPassesUnevaluated) {
  for (const std::string& f : recorded("functions.txt")) {
    std::size_t slash = f.rfind('/');
    std::string call = f.substr(0, slash);
    unsigned arity = static_cast<unsigned>(std::stoul(f.substr(slash + 1)));
    if (arity > 0) {
      call += "(";
      for (unsigned i = 0; i < arity; ++i) call += i ? ", 1" : "1";
      call += ")";
    }
    for (const std::string& source : {"+!g <- .print(" + call + ").\n", "b(" + call + ").\n",
                                      "+!g : X = " + call + " <- true.\n", "r(X) :- X > " + call + ".\n",
                                      "+!g <- X = [1, " + call + "].\n"}) {
      bool compiled = findFunction(f.substr(0, slash), arity)->status == LibraryStatus::Compiled;
      // .count(Q) is compiled in plan bodies and in the relations of contexts.
      bool searched = source.rfind("+!g <-", 0) == 0 || source.rfind("+!g : X =", 0) == 0;
      if (f == ".count/1" && !searched) compiled = false;
      EXPECT_EQ(profileOf(source), compiled ? std::vector<DiagId>{} : std::vector<DiagId>{DiagId::UnsupportedFunction})
          << source;
    }
  }
}

// docs/language.md lists the whole library, each entry once with its
// status as the table has it (so the page cannot fall behind the code).
TEST(StandardLibrary, TheLanguageDocumentListsEveryEntryWithItsStatus) {
  std::ifstream in(ASLC_LANGUAGE_DOC);
  ASSERT_TRUE(in) << "cannot read " << ASLC_LANGUAGE_DOC;
  // Rows `| `name` | status |` under the headings `| Jason's internal action | in aslc |`
  // and `| Jason's function | in aslc |`.
  std::map<std::pair<LibraryKind, std::string>, std::string> listed;
  bool inTable = false;
  LibraryKind section = LibraryKind::InternalAction;
  for (std::string line; std::getline(in, line);) {
    if (line == "| Jason's internal action | in aslc |" || line == "| Jason's function | in aslc |") {
      inTable = true;
      section = line.find("internal") != std::string::npos ? LibraryKind::InternalAction : LibraryKind::Function;
    } else if (line.empty()) {
      inTable = false;
    } else if (inTable && line.starts_with("| `")) {
      std::size_t close = line.find('`', 3);
      std::size_t bar = line.find(" | ", close);
      ASSERT_TRUE(close != std::string::npos && bar != std::string::npos && line.ends_with(" |")) << line;
      std::string name = line.substr(3, close - 3);
      std::string status = line.substr(bar + 3, line.size() - bar - 5);
      EXPECT_TRUE(listed.emplace(std::make_pair(section, name), status).second) << name << " is listed twice";
    }
  }
  auto word = [](LibraryStatus s) {
    switch (s) {
      case LibraryStatus::Compiled: return "compiled";
      case LibraryStatus::NotYet: return "not yet";
      case LibraryStatus::MultiAgent: return "multi-agent";
      case LibraryStatus::FixedPlans: return "fixed plans";
      case LibraryStatus::NoHost: return "no host";
    }
    return "?";
  };
  std::size_t entries = 0;
  for (const LibraryEntry& e : standardLibrary()) {
    auto it = listed.find({e.kind, std::string(e.name)});
    if (it == listed.end()) {
      ADD_FAILURE() << e.name << " is not in docs/language.md";
      continue;
    }
    EXPECT_EQ(it->second, word(e.status)) << e.name;
    ++entries;
  }
  EXPECT_GT(entries, 150u);
  // Nothing listed that the table lacks.
  for (const auto& [key, status] : listed) {
    bool known = key.first == LibraryKind::InternalAction ? findInternalAction(key.second) != nullptr : isFunctionName(key.second);
    EXPECT_TRUE(known) << key.second << " is listed but not in the table";
  }
}

// The table's positional fields say what Jason's classes do: exactly the
// actions whose execute returns an iterator enumerate, exactly the
// belief-base queries take a query argument, and only .wait suspends.
TEST(StandardLibrary, EnumeratingAndQueryActionsAreJasons) {
  std::set<std::string> enumerating, queries, suspending;
  for (const CompiledAction& a : compiledActions()) {
    if (a.enumerates) enumerating.insert(std::string(a.name));
    if (a.query >= 0) queries.insert(std::string(a.name));
    if (a.suspends) suspending.insert(std::string(a.name));
  }
  EXPECT_EQ(suspending, (std::set<std::string>{".wait"}));
  EXPECT_EQ(enumerating, (std::set<std::string>{".member", ".nth", ".prefix", ".range", ".sublist", ".suffix"}));
  EXPECT_EQ(queries, (std::set<std::string>{".count", ".findall", ".setof"}));
}

}  // namespace
}  // namespace aslc
