#include "frontend/ProfileCheck.h"

#include <algorithm>
#include <array>
#include <vector>

#include "support/Utf8.h"

namespace aslc {

namespace {

using namespace ast;

constexpr std::array<std::string_view, 4> kSupported = {".print", ".println", ".fail", ".stopMAS"};

struct KnownInternalAction {
  std::string_view name;
  std::string_view reason;
};

constexpr std::string_view kMultiAgent = "one agent runs per program and agents exchange no messages";
constexpr std::string_view kFixedPlans = "the plan library is fixed at compile time so that its bounds can be proven";
constexpr std::string_view kNotYet = "not implemented yet";

// Jason's standard library beyond what the profile implements.
constexpr KnownInternalAction kUnsupported[] = {
    {".send", kMultiAgent}, {".broadcast", kMultiAgent}, {".my_name", kMultiAgent},
    {".all_names", kMultiAgent}, {".create_agent", kMultiAgent}, {".kill_agent", kMultiAgent},
    {".add_plan", kFixedPlans}, {".remove_plan", kFixedPlans}, {".relevant_plans", kFixedPlans},
    {".plan_label", kFixedPlans}, {".relevant_rules", kFixedPlans},
    {".intend", kNotYet}, {".desire", kNotYet}, {".drop_desire", kNotYet}, {".drop_intention", kNotYet},
    {".drop_all_desires", kNotYet}, {".drop_all_intentions", kNotYet}, {".drop_all_events", kNotYet},
    {".succeed_goal", kNotYet}, {".fail_goal", kNotYet}, {".suspend", kNotYet}, {".resume", kNotYet},
    {".suspended", kNotYet}, {".current_intention", kNotYet}, {".intention", kNotYet},
    {".wait", kNotYet}, {".at", kNotYet}, {".time", kNotYet}, {".date", kNotYet}, {".random", kNotYet},
    {".member", kNotYet}, {".length", kNotYet}, {".concat", kNotYet}, {".nth", kNotYet}, {".sort", kNotYet},
    {".max", kNotYet}, {".min", kNotYet}, {".reverse", kNotYet}, {".delete", kNotYet}, {".difference", kNotYet},
    {".intersection", kNotYet}, {".union", kNotYet}, {".substring", kNotYet}, {".string", kNotYet},
    {".term2string", kNotYet}, {".lower_case", kNotYet}, {".upper_case", kNotYet}, {".replace", kNotYet},
    {".findall", kNotYet}, {".setof", kNotYet}, {".count", kNotYet}, {".namespace", kNotYet},
    {".list", kNotYet}, {".atom", kNotYet}, {".number", kNotYet}, {".structure", kNotYet},
    {".ground", kNotYet}, {".literal", kNotYet}, {".abolish", kNotYet}, {".asserta", kNotYet},
    {".assertz", kNotYet}, {".eval", kNotYet}, {".perceive", kNotYet}, {".printf", kNotYet},
    {".puts", kNotYet}, {".clear", kNotYet}, {".if_then_else", kNotYet}, {".foreach", kNotYet},
    {".loop", kNotYet}, {".range", kNotYet}, {".prefix", kNotYet}, {".suffix", kNotYet},
    {".sublist", kNotYet}, {".shuffle", kNotYet}, {".empty", kNotYet}, {".add_annot", kNotYet},
    {".add_nested_source", kNotYet}, {".type", kNotYet}, {".fork", kNotYet}, {".done", kNotYet},
};

constexpr std::string_view kKnownDirectives[] = {"include", "begin", "end", "register_function", "namespace",
                                                 "capacity", "budget", "depth"};

// Where a term occurs decides what it may contain.
enum class Place { Body, Context, Belief };

class Checker {
 public:
  Checker(const SourceManager& sources, DiagnosticEngine& diags) : sources_(sources), diags_(diags) {}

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
    term(*r.body, Place::Context);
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
    if (d.kind == DirectiveKind::Begin || name == "namespace") {
      unsupported(d.range, "a namespace directive", "all beliefs, goals and plans share one namespace");
    } else if (name == "include") {
      unsupported(d.range, "the 'include' directive", "aslc compiles one source file per agent");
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
    if (p.label) term(*p.label, Place::Belief);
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
    if (p.body) body(*p.body);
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
        if (f.term->kind == TermKind::Variable || isVariableGoal(*f.term)) {
          goal(*f.term, "a formula");
        } else {
          term(*f.term, Place::Body);
        }
        return;
      case FormulaKind::Constraint: term(*f.term, Place::Body); return;
      case FormulaKind::Achieve:
      case FormulaKind::AchieveAsync:
      case FormulaKind::Test: goal(*f.term, "a goal"); return;
      case FormulaKind::AddBelief:
      case FormulaKind::RemoveBelief:
      case FormulaKind::ReplaceBelief: goal(*f.term, "a belief"); return;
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
          body(c.body);
        }
        if (f.elseBody) body(*f.elseBody);
        return;
      case FormulaKind::ForkAll:
      case FormulaKind::ForkAny:
        unsupported(f.range, std::string("fork/join '") + spelling(f.kind) + "'", kNotYet);
        return;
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
        for (const TermPtr& e : l->elements) term(*e, Place::Belief);
        if (l->tail) term(*l->tail, Place::Belief);
        return;
      }
      case TermKind::Binary: {
        const auto* b = t.as<Binary>();
        if (b->op == BinaryOp::Univ) {
          unsupported(b->opRange, "'=..' (univ)", "terms cannot be taken apart at run time yet");
          return;
        }
        term(*b->lhs, place);
        term(*b->rhs, place);
        return;
      }
      case TermKind::Unary: term(*t.as<Unary>()->operand, place); return;
      case TermKind::PlanTerm:
      case TermKind::BodyTerm: unsupported(t.range, "a plan term '{ ... }'", kFixedPlans); return;
    }
  }

  void literal(const Literal& l, Place place) {
    if (l.nameSpace) {
      unsupported(l.namespaceRange.to(l.functorRange), "a namespace " + quote(l.namespaceRange.to(l.functorRange)),
                  "all beliefs, goals and plans share one namespace");
      return;
    }
    if (l.isInternalAction()) {
      if (!internalAction(l)) return;
      if (place == Place::Context) {
        unsupported(l.range, "internal action '" + l.functor + "' in a context or rule",
                    "contexts are evaluated while a plan is chosen and must not act");
        return;
      }
    } else if (l.functorKind == FunctorKind::Atom && l.functor.find('.') != std::string::npos && place != Place::Belief) {
      unsupported(l.functorRange, "the user-defined internal action '" + l.functor + "'",
                  "internal actions are Java classes in Jason; declare an action in an interface file instead");
      return;
    }
    for (const TermPtr& a : l.args) term(*a, Place::Belief);
    for (const TermPtr& a : l.annotations) term(*a, Place::Belief);
  }

  // Reports an internal action the profile does not implement; returns
  // true if it is supported.
  bool internalAction(const Literal& l) {
    if (std::find(kSupported.begin(), kSupported.end(), l.functor) != kSupported.end()) return true;
    for (const KnownInternalAction& known : kUnsupported) {
      if (known.name == l.functor) {
        diags_.report(DiagId::UnsupportedInternalAction, l.functorRange, {l.functor, std::string(known.reason)});
        return false;
      }
    }
    std::vector<std::string_view> candidates(kSupported.begin(), kSupported.end());
    for (const KnownInternalAction& known : kUnsupported) candidates.push_back(known.name);
    diags_.report(DiagId::UnknownInternalAction, l.functorRange, {l.functor, didYouMean(l.functor, candidates)});
    return false;
  }

  const SourceManager& sources_;
  DiagnosticEngine& diags_;
};

}  // namespace

std::span<const std::string_view> supportedInternalActions() { return kSupported; }

void checkEmbeddedProfile(const ast::Agent& agent, const SourceManager& sources, DiagnosticEngine& diags) {
  Checker(sources, diags).agent(agent);
}

}  // namespace aslc
