#include "frontend/ProfileCheck.h"

#include <algorithm>
#include <array>
#include <vector>

#include "frontend/StandardLibrary.h"
#include "support/Utf8.h"

namespace aslc {

namespace {

using namespace ast;

constexpr std::string_view kFixedPlans = "the plan library is fixed at compile time so that its bounds can be proven";
constexpr std::string_view kNotYet = "not implemented yet";

constexpr std::string_view kKnownDirectives[] = {"include", "begin", "end", "register_function", "namespace",
                                                 "capacity", "budget", "depth"};
// Jason's goal patterns (`{ begin dg(g) } ... { end }`).
constexpr std::string_view kGoalPatterns[] = {"dg", "bdg", "ebdg", "bc", "smc", "rc", "omc", "mg", "sga"};

// Where a term occurs decides what it may contain: a formula of a body, a
// context (or condition, or the query of .findall), a rule body, a
// predicate's place (a belief, a goal, a trigger), or inside another term
// (an argument, an annotation, a list element, an operand of a relation).
// Contexts are compiled code, rule bodies are proved by the runtime's
// solver: a few goals are compiled in the first only.
enum class Place { Body, Context, Rule, Belief, Term };

// Both kinds of search.
bool searched(Place place) { return place == Place::Context || place == Place::Rule; }

class Checker {
 public:
  Checker(const SourceManager& sources, DiagnosticEngine& diags, const Interface* interface)
      : sources_(sources), diags_(diags), interface_(interface) {}

  void agent(const Agent& a) {
    for (const ItemRef& item : itemsInSourceOrder(a)) {
      std::visit([&](const auto* i) { visit(*i); }, item);
    }
  }

 private:
  void visit(const Directive& d) { directive(d); }
  void visit(const Belief& b) { term(*b.literal, Place::Belief); }
  void visit(const Rule& r) {
    term(*r.head, Place::Belief);
    term(*r.body, Place::Rule);
  }
  void visit(const InitialGoal& g) { goal(*g.literal, "an initial goal"); }
  void visit(const Plan& p) { plan(p); }

  void unsupported(const SourceRange& range, std::string what, std::string_view why) {
    diags_.report(DiagId::UnsupportedConstruct, range, {std::move(what), std::string(why)});
  }

  std::string quote(const SourceRange& range) const {
    std::string_view text = sources_.text(range);
    if (text.size() > 40) return "'" + std::string(utf8::truncate(text, 37)) + "...'";
    return "'" + std::string(text) + "'";
  }

  void directive(const Directive& d) {
    if (d.kind == DirectiveKind::End) return;  // reported with its `begin`
    const auto* lit = d.literal->as<Literal>();
    std::string_view name = lit ? std::string_view(lit->functor) : std::string_view();
    // `include` and `namespace` were applied before (frontend/Directives.h).
    bool pattern = std::find(std::begin(kGoalPatterns), std::end(kGoalPatterns), name) != std::end(kGoalPatterns);
    if (d.kind == DirectiveKind::Begin && pattern) {
      unsupported(d.range, "the goal pattern '{ begin " + std::string(name) + "(...) }'", kNotYet);
    } else if (d.kind == DirectiveKind::Begin) {
      std::string shown = name.empty() ? std::string(sources_.text(d.literal->range)) : std::string(name);
      std::vector<std::string_view> known(std::begin(kGoalPatterns), std::end(kGoalPatterns));
      known.push_back("namespace");
      diags_.report(DiagId::UnknownDirective, d.literal->range, {"begin " + shown, didYouMean(shown, known)});
    } else if (name == "capacity" || name == "budget" || name == "depth") {
      // aslc's own declarations: checked by the bounds analysis.
    } else if (name == "register_function") {
      unsupported(d.range, "the 'register_function' directive", "user-defined functions are Java code in Jason");
    } else {
      std::string shown = name.empty() ? std::string(sources_.text(d.literal->range)) : std::string(name);
      diags_.report(DiagId::UnknownDirective, d.literal->range, {shown, didYouMean(shown, kKnownDirectives)});
    }
  }

  void plan(const Plan& p) {
    if (p.label) label(*p.label);
    const Trigger& t = p.trigger;
    if (t.op == TriggerOp::GoalState) {
      unsupported(t.range, "a goal-state trigger " + quote(t.range), kNotYet);
    }
    if (t.op == TriggerOp::Remove && t.type == TriggerType::Test) {
      unsupported(t.range, "a test-goal failure plan " + quote(t.range), kNotYet);
    }
    if (isVariableGoal(*t.literal)) {
      unsupported(t.range, "a trigger given by a variable " + quote(t.range),
                  "plans must name a fixed predicate so that the plan library can be analysed");
    } else {
      term(*t.literal, Place::Belief);
    }
    if (p.context) term(*p.context, Place::Context);
    if (p.goalCondition) {
      unsupported(p.goalCondition->range, "a goal condition '<: ...' (Jason-ER)", kNotYet);
    }
    if (p.body) {
      inBody_ = true;
      body(*p.body);
      inBody_ = false;
    }
    if (!p.subPlans.empty()) {
      unsupported(p.subPlans.front().range.to(p.subPlans.back().range), "sub-plans '{ ... }' after a plan (Jason-ER)",
                  kNotYet);
    }
  }

  // Jason gives meaning to a few annotations of a plan's label; the others
  // are the program's own and change nothing.
  void label(const Literal& l) {
    for (const TermPtr& a : l.annotations) {
      const auto* annotation = a->as<Literal>();
      if (!annotation || annotation->functorKind != FunctorKind::Atom) continue;
      if (annotation->functor == "hard_deadline") {
        unsupported(a->range, "a plan deadline 'hard_deadline(...)'", kNotYet);
      }
    }
    term(l, Place::Belief);
  }

  static bool isVariableGoal(const Term& t) {
    if (t.kind == TermKind::Variable) return true;
    const auto* l = t.as<Literal>();
    return l && l->functorKind == FunctorKind::Variable;
  }

  void goal(const Term& t, std::string_view what) {
    if (isVariableGoal(t)) {
      unsupported(t.range, std::string(what) + " given by a variable " + quote(t.range),
                  "goals and beliefs must name a fixed predicate so that the plan library can be analysed");
      return;
    }
    term(t, Place::Belief);
  }

  void body(const Body& b) {
    for (const Formula& f : b.formulas) formula(f);
  }

  void formula(const Formula& f) {
    switch (f.kind) {
      case FormulaKind::Action:
        if (f.term->kind == TermKind::Number || f.term->kind == TermKind::String) return;  // a syntax error
        if (f.term->kind != TermKind::Literal && f.term->kind != TermKind::Variable) {
          // `a & b`, `not a`, `X + 1`, `[a]`, `{ +!x <- y }`, `((a; b); c)`:
          // one step with that term, which Jason's reasoning cycle sends to
          // the environment.
          unsupported(f.range, "a formula that is no literal, goal or relation " + quote(f.range),
                      "Jason runs it as an environment action; write a relation, or test it with 'if'");
          return;
        }
        if (f.term->kind == TermKind::Variable || isVariableGoal(*f.term)) {
          goal(*f.term, "a formula");
        } else {
          term(*f.term, Place::Body);
        }
        return;
      case FormulaKind::Constraint: term(*f.term, Place::Body); return;
      case FormulaKind::Achieve:
      case FormulaKind::AchieveAsync: goal(*f.term, "a goal"); return;
      case FormulaKind::Test:
        if (f.term->kind == TermKind::Literal || f.term->kind == TermKind::Variable) {
          goal(*f.term, "a goal");
        } else {
          unsupported(f.range, "a test goal on a formula " + quote(f.range),
                      "not implemented yet; test one literal at a time or use an 'if'");
        }
        return;
      case FormulaKind::AddBelief:
      case FormulaKind::RemoveBelief:
      case FormulaKind::ReplaceBelief:
        if (f.term->kind != TermKind::Literal && f.term->kind != TermKind::Variable) {
          unsupported(f.range, std::string("'") + spelling(f.kind) + "' of a formula " + quote(f.term->range),
                      "only a literal can be a belief (Jason fails when it runs this)");
          return;
        }
        goal(*f.term, "a belief");
        return;
      case FormulaKind::AddBeliefFront:
      case FormulaKind::AddBeliefEnd:
        unsupported(f.range, std::string("the belief operator '") + spelling(f.kind) + "'", "not implemented yet; use '+'");
        return;
      case FormulaKind::AddBeliefNewFocus:
      case FormulaKind::RemoveBeliefNewFocus:
        unsupported(f.range, std::string("the belief operator '") + spelling(f.kind) + "'",
                    "belief changes in a new focus are not implemented yet");
        return;
      case FormulaKind::AddPlan:
      case FormulaKind::RemovePlan:
        unsupported(f.range, "adding or removing plans at run time", kFixedPlans);
        return;
      case FormulaKind::If:
      case FormulaKind::While:
      case FormulaKind::For:
        for (const ConditionalBody& c : f.branches) {
          term(*c.condition, Place::Context);
          if (f.kind == FormulaKind::For) printInQuery(*c.condition);
          body(c.body);
        }
        if (f.elseBody) body(*f.elseBody);
        return;
      case FormulaKind::ForkAll:
      case FormulaKind::ForkAny:
        unsupported(f.range, std::string("fork/join '") + spelling(f.kind) + "'", kNotYet);
        return;
      case FormulaKind::Sequence:  // only inside forks: the builder inlines the others
        for (const Formula& operand : f.operands) formula(operand);
        return;
    }
  }

  // A `for` loop finds its query's solutions when it starts; Jason finds
  // each as it iterates, so a .print there would print in another order.
  void printInQuery(const Term& t) {
    if (const auto* b = t.as<Binary>(); b && (b->op == BinaryOp::And || b->op == BinaryOp::Or)) {
      printInQuery(*b->lhs);
      printInQuery(*b->rhs);
    } else if (const auto* u = t.as<Unary>(); u && u->op == UnaryOp::Not) {
      printInQuery(*u->operand);
    } else if (const auto* l = t.as<Literal>(); l && l->isInternalAction() && isPrint(l->functor)) {
      unsupported(l->range, "'" + l->functor + "' in a 'for' query",
                  "the loop finds its solutions when it starts, Jason as it iterates, so the lines would come in "
                  "another order");
    }
  }

  void term(const Term& t, Place place) {
    switch (t.kind) {
      case TermKind::Variable:
      case TermKind::Number:
      case TermKind::String: return;
      case TermKind::Literal: literal(*t.as<Literal>(), place); return;
      case TermKind::List: {
        const auto* l = t.as<List>();
        for (const TermPtr& e : l->elements) term(*e, Place::Term);
        if (l->tail) term(*l->tail, Place::Term);
        return;
      }
      case TermKind::Binary: {
        const auto* b = t.as<Binary>();
        if (b->op == BinaryOp::Univ) {
          unsupported(b->opRange, "'=..' (univ)", "terms cannot be taken apart at run time yet");
          return;
        }
        // A context evaluates the functions of its relations where its
        // search reaches them.
        bool relation = relation_;
        if (isRelation(b->op) && place == Place::Context) relation_ = true;
        term(*b->lhs, isRelation(b->op) ? Place::Term : place);
        term(*b->rhs, isRelation(b->op) ? Place::Term : place);
        relation_ = relation;
        return;
      }
      case TermKind::Unary: term(*t.as<Unary>()->operand, place); return;
      case TermKind::PlanTerm:
      case TermKind::BodyTerm: unsupported(t.range, "a plan term '{ ... }'", kFixedPlans); return;
      case TermKind::RuleTerm:
        unsupported(t.range, "a rule as a term '{ ... :- ... }'",
                    "rules are fixed at compile time so that their bounds can be proven");
        return;
    }
  }

  void literal(const Literal& l, Place place) {
    if (l.namespaceIsVariable) {
      unsupported(l.namespaceRange.to(l.functorRange),
                  "a namespace given by a variable " + quote(l.namespaceRange.to(l.functorRange)),
                  "namespaces must be known at compile time so that the plan library can be analysed");
      return;
    }
    if (l.nameSpace && place == Place::Term) {
      // Jason's unifier binds a variable to a namespaced literal only
      // through a namespace variable (`N::X`), which aslc does not compile.
      SourceRange at = l.namespaceRange.valid() ? l.namespaceRange.to(l.functorRange) : l.functorRange;
      unsupported(at, "a namespaced literal inside a term " + quote(l.range),
                  "in Jason no plain variable takes it; not implemented yet");
      return;
    }
    if (l.annotationsTail) {
      unsupported(l.annotationsTail->range, "an annotation list with a tail '[... | " +
                                                std::string(sources_.text(l.annotationsTail->range)) + "]'",
                  kNotYet);
    }
    if (l.functorKind == FunctorKind::Atom && l.functor.find('.') != std::string::npos) {
      // Where name and arity match, Jason reads the literal as a function
      // call, in any place (Jason's parser: function()).
      if (const LibraryEntry* f = findFunction(l.functor, l.arity())) {
        if (l.strongNegation || l.hasAnnotations) {
          // Jason's parser takes such a literal for an internal action and
          // rejects it ("cannot be negated", "cannot have annotations").
          unsupported(l.range, "a negated or annotated function call " + quote(l.range),
                      "Jason rejects it as an internal action with '~' or annotations");
        } else if (f->status != LibraryStatus::Compiled) {
          diags_.report(DiagId::UnsupportedFunction, l.functorRange,
                        {l.functor + "/" + std::to_string(l.arity()), std::string(reasonFor(*f))});
        } else if (l.functor == ".count" && !countCalls(*l.args[0]).empty()) {
          unsupported(l.range, "a '.count(Q)' whose query counts with '.count' again", kNotYet);
        } else if (l.functor == ".count" && !inBody_ && !relation_) {
          // Searched where its formula runs, a step of a plan body, or where
          // a context's search reaches its relation.
          diags_.report(DiagId::UnsupportedFunction, l.functorRange,
                        {l.functor + "/1", "in a rule, or in a context outside a relation, the query it counts is not compiled yet"});
        } else {
          listArgument(l);
        }
      } else if (l.isInternalAction()) {
        if (!internalAction(l)) return;
        // The actions on lists and terms are goals there as in Jason, and
        // so are .print and .println (which print when the search reaches
        // them); .fail and .stopMAS would act.
        if (searched(place) && !findCompiledAction(l.functor) && !isPrint(l.functor)) {
          unsupported(l.range, "internal action '" + l.functor + "' in a context or rule",
                      "contexts are evaluated while a plan is chosen and must not act");
          return;
        }
        if (const CompiledAction* a = findCompiledAction(l.functor); a && a->suspends && searched(place)) {
          unsupported(l.range, "internal action '" + l.functor + "' in a context or rule",
                      "it suspends an intention, which Jason does not allow there");
          return;
        }
        if (const CompiledAction* a = findCompiledAction(l.functor); a && a->query >= 0) {
          if (place == Place::Rule) {
            unsupported(l.range, "internal action '" + l.functor + "' in a rule",
                        "the query it searches is compiled in plan bodies and contexts; in rules it is " + std::string(kNotYet));
            return;
          }
          // The query is a search of its own, whichever place the action is in.
          std::size_t q = argumentAt(a->query, l.args.size());
          for (std::size_t k = 0; k < l.args.size(); ++k) term(*l.args[k], k == q ? Place::Context : Place::Term);
          return;
        }
      } else if ((place == Place::Body || searched(place)) && !declaredInternal(l.functor)) {
        unsupported(l.functorRange, "the user-defined internal action '" + l.functor + "'",
                    "internal actions are Java classes in Jason; declare it in an interface file, 'internal " + l.functor +
                        "(TYPES).', to call a C function");
        return;
      } else if (searched(place)) {
        // A declared one: a C call, a formula of a plan body.
        unsupported(l.range, "the user internal action '" + l.functor + "' in a context or rule",
                    "it is compiled as a formula of a plan body; in contexts and rules it is " + std::string(kNotYet));
        return;
      }
    }
    if (auto waited = waitedTrigger(l)) {  // its event, checked by compiledArity
      term(*waited->literal, Place::Belief);
      for (std::size_t k = 1; k < l.args.size(); ++k) term(*l.args[k], Place::Term);
      return;
    }
    for (const TermPtr& a : l.args) term(*a, Place::Term);
    for (const TermPtr& a : l.annotations) term(*a, Place::Term);
  }

  // A function that folds the numbers of a list takes them as they are:
  // an expression written among them (`math.sum([X * 2, 1])`) would need
  // evaluating element by element, which is not compiled yet.
  void listArgument(const Literal& call) {
    const CompiledFunction* f = compiledFunction(call.functor, call.arity());
    if (!f || call.args.empty() || (f->args != FunctionArgs::List && f->args != FunctionArgs::Any)) return;
    const auto* list = call.args[0]->as<List>();
    if (!list) return;
    for (const TermPtr& e : list->elements) {
      const Term* t = e.get();
      if (const auto* u = t->as<Unary>(); u && u->op != UnaryOp::Not && u->operand->as<Number>()) continue;  // -3
      bool expression = t->as<Binary>() || t->as<Unary>() || calledFunction(*t);
      if (!expression) continue;
      unsupported(t->range, "an expression in the list given to '" + call.functor + "'",
                  "its elements are not evaluated one by one yet; bind the value to a variable first");
    }
  }

  // Reports an internal action the profile does not compile; returns true
  // if it is compiled.
  bool internalAction(const Literal& l) {
    const LibraryEntry* e = findInternalAction(l.functor);
    if (!e) {
      std::vector<std::string_view> candidates;
      for (const LibraryEntry& known : standardLibrary()) {
        if (known.kind == LibraryKind::InternalAction) candidates.push_back(known.name);
      }
      diags_.report(DiagId::UnknownInternalAction, l.functorRange, {l.functor, didYouMean(l.functor, candidates)});
      return false;
    }
    if (l.functor == ".log") {  // a valid one is a .print by now (frontend/JasonRewrites.h)
      const Term* level = l.arity() > 0 ? l.args[0].get() : nullptr;
      unsupported(level ? level->range : l.range, level ? "this level of '.log'" : "'.log' without a level",
                  "the level is an atom: severe, warning, info, fine, finer or finest");
      return false;
    }
    if (e->status == LibraryStatus::Compiled) return compiledArity(l);
    diags_.report(DiagId::UnsupportedInternalAction, l.functorRange, {l.functor, std::string(reasonFor(e->status, e->kind))});
    return false;
  }

  // A compiled action called with an arity Jason rejects is an error; one
  // Jason accepts but aslc does not compile (`.max(V, query, M)`) as well.
  bool compiledArity(const Literal& l) {
    std::size_t n = l.arity();
    for (std::string_view step : {".drop_all_desires", ".drop_all_events", ".drop_all_intentions"}) {
      if (l.functor == step && n != 0) {  // steps of their own: Jason takes no argument
        diags_.report(DiagId::WrongArity, l.range, {"internal action", l.functor, "0 arguments", std::to_string(n)});
        return false;
      }
    }
    if (l.functor == ".abolish") {  // a step of its own, one argument in Jason
      if (n != 1) {
        diags_.report(DiagId::WrongArity, l.range, {"internal action", l.functor, "1 argument", std::to_string(n)});
        return false;
      }
      const auto* pattern = l.args[0]->as<Literal>();
      if (!pattern || pattern->functorKind == FunctorKind::Variable) {
        unsupported(l.args[0]->range, "'.abolish' of a belief given by a variable",
                    "beliefs must name a fixed predicate so that the plan library can be analysed");
        return false;
      }
    }
    const CompiledAction* a = findCompiledAction(l.functor);
    if (!a) return true;
    auto within = [n](std::uint8_t min, std::uint8_t max) { return n >= min && (max == kAnyArgs || n <= max); };
    auto range = [](std::uint8_t min, std::uint8_t max) {
      if (max == kAnyArgs) return std::to_string(min) + " or more arguments";
      if (min == max) return std::to_string(min) + (min == 1 ? " argument" : " arguments");
      return std::to_string(min) + " to " + std::to_string(max) + " arguments";
    };
    if (!within(a->jasonMinArgs, a->jasonMaxArgs)) {
      diags_.report(DiagId::WrongArity, l.range,
                    {"internal action", l.functor, range(a->jasonMinArgs, a->jasonMaxArgs), std::to_string(n)});
      return false;
    }
    if (!within(a->minArgs, a->maxArgs)) {
      unsupported(l.range, "internal action '" + l.functor + "' with " + range(static_cast<std::uint8_t>(n), static_cast<std::uint8_t>(n)),
                  "not implemented yet (the form with " + range(a->minArgs, a->maxArgs) + " is compiled)");
      return false;
    }
    if (a->suspends) return waitable(l);
    return true;
  }

  // `.wait(ms)`, or `.wait({+b(X)})` for a change of a belief (or a goal
  // posted, `{+!g(X)}`), with a timeout and the time it took as Jason's
  // second and third arguments.
  bool waitable(const Literal& l) {
    constexpr std::string_view kCompiled =
        "not implemented yet; '.wait(ms)', and '.wait({+b(X)}, ...)' for a belief's change or a goal's, are compiled";
    if (numeric(*l.args[0])) {
      if (l.arity() == 1) return true;
      unsupported(l.range, "'.wait(ms)' with more arguments", kNotYet);
      return false;
    }
    auto t = waitedTrigger(l);
    const auto* literal = t ? t->literal->as<Literal>() : nullptr;
    bool belief = t && t->type == TriggerType::Belief && t->op != TriggerOp::GoalState;
    bool goal = t && t->type == TriggerType::Achieve && t->op == TriggerOp::Add;
    if (!(belief || goal) || !literal || literal->functorKind == FunctorKind::Variable) {
      bool term = l.args[0]->as<PlanTerm>() || l.args[0]->as<BodyTerm>();
      unsupported(l.args[0]->range, term ? "'.wait' for " + quote(l.args[0]->range) : "'.wait' for a formula", kCompiled);
      return false;
    }
    if (literal->hasAnnotations || literal->nameSpace) {
      unsupported(l.args[0]->range, "'.wait' for an annotated or namespaced belief " + quote(l.args[0]->range), kNotYet);
      return false;
    }
    return true;
  }

  // Whether `t` may have a number as its value: a number, a variable, an
  // arithmetic expression or a function call.
  static bool numeric(const Term& t) {
    if (t.as<Number>() || t.as<Variable>() || calledFunction(t)) return true;
    if (const auto* u = t.as<Unary>()) return u->op != UnaryOp::Not;
    const auto* b = t.as<Binary>();
    return b && b->op >= BinaryOp::Add;
  }

  // Whether the interface declares a user internal action of this name (of
  // any arity: a call with another one is a wrong-arity error later).
  bool declaredInternal(const std::string& name) const {
    if (!interface_) return false;
    return std::any_of(interface_->decls().begin(), interface_->decls().end(),
                       [&](const InterfaceDecl& d) { return d.kind == InterfaceDecl::Kind::Internal && d.name == name; });
  }

  const SourceManager& sources_;
  DiagnosticEngine& diags_;
  const Interface* interface_;
  bool inBody_ = false;  // in a plan body (its formulas and conditions)
  bool relation_ = false;  // in a relation of a context
};

}  // namespace

void checkEmbeddedProfile(const ast::Agent& agent, const SourceManager& sources, DiagnosticEngine& diags,
                          const Interface* interface) {
  Checker(sources, diags, interface).agent(agent);
}

}  // namespace aslc
