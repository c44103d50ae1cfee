// Names, types and variables. One walker goes through every plan and rule
// in source order, left to right, carrying the variables bound so far and
// the type each one is known to have. On the way it checks
//   - actions and percepts against the interface (or, without one, each
//     action against its earlier uses),
//   - argument types, inferred through variables, unification and
//     arithmetic,
//   - variables that may be unbound where a value is needed,
// and afterwards counts occurrences for singleton variables.
#include <algorithm>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "analysis/Checks.h"
#include "analysis/ForLoops.h"
#include "frontend/AstWalk.h"
#include "frontend/StandardLibrary.h"
#include "support/DiagnosticBuffer.h"
#include "support/StableSort.h"

namespace aslc::analysis {

namespace {

using namespace ast;

// ------------------------------------------------------------------ types

// What a term evaluates to. `Number` is an int or a float, we do not know
// which (`X + 1` with X untyped); `Term` is a structure or a list.
enum class Type : std::uint8_t { Unknown, Int, Float, Number, Atom, String, Term };

Type typeOf(ValueType type) {
  switch (type) {
    case ValueType::Int: return Type::Int;
    case ValueType::Float: return Type::Float;
    case ValueType::Atom: return Type::Atom;
    case ValueType::String: return Type::String;
    case ValueType::Term: return Type::Term;
  }
  return Type::Term;
}

// The type a variable bound to a declared parameter gets: a `term`
// parameter may hold anything, an int as well as a structure.
Type boundType(ValueType type) { return type == ValueType::Term ? Type::Unknown : typeOf(type); }

std::string_view spelling(Type type) {
  switch (type) {
    case Type::Unknown: return "unknown";
    case Type::Int: return "int";
    case Type::Float: return "float";
    case Type::Number: return "number";
    case Type::Atom: return "atom";
    case Type::String: return "string";
    case Type::Term: return "term";
  }
  return "term";
}

std::string withArticle(Type type) {
  bool vowel = type == Type::Int || type == Type::Atom || type == Type::Unknown;
  return (vowel ? "an " : "a ") + std::string(spelling(type));
}

bool numeric(Type type) { return type == Type::Int || type == Type::Float || type == Type::Number; }

// True if a parameter of type `expected` takes a value of type `found`. An
// unknown value is accepted: only what is known to be wrong is an error.
bool accepts(Type expected, Type found) {
  if (found == Type::Unknown || expected == Type::Term || expected == found) return true;
  if (expected == Type::Float && found == Type::Int) return true;  // widening
  if (expected == Type::Number) return numeric(found);
  // A number of unknown kind may well be the int or float expected.
  return found == Type::Number && numeric(expected);
}

// The type of a variable bound on only some paths, or on several paths
// with different types.
Type join(Type a, Type b) {
  if (a == b) return a;
  if (numeric(a) && numeric(b)) return Type::Number;
  return Type::Unknown;
}

// A value's type and, when it came through a variable, where that variable
// got it (for the note).
struct Typed {
  Type type = Type::Unknown;
  SourceRange origin;
  std::string variable;
};

// A bound variable: its type and the occurrence that gave it that type.
struct Binding {
  Type type = Type::Unknown;
  SourceRange origin;
};

// The variables that are certainly bound at a point of a plan, with their
// types.
struct Env {
  // Two variables unified while both were free (`X = Y`): binding one binds
  // the other, at its occurrence there.
  struct Alias {
    std::string a, b;
    SourceRange aRange, bRange;
    bool operator==(const Alias& other) const { return a == other.a && b == other.b; }
  };

  std::map<std::string, Binding, std::less<>> vars;
  std::vector<Alias> aliases;

  bool bound(std::string_view name) const { return vars.contains(name); }
  const Binding* find(std::string_view name) const {
    auto it = vars.find(name);
    return it == vars.end() ? nullptr : &it->second;
  }
  void bind(const std::string& name, const Binding& binding) {
    if (!vars.try_emplace(name, binding).second) return;
    for (const Alias& alias : aliases) {
      if (alias.a == name) bind(alias.b, {binding.type, alias.bRange});
      if (alias.b == name) bind(alias.a, {binding.type, alias.aRange});
    }
  }
  // A variable bound without a known type learns one.
  void learn(const std::string& name, const Binding& binding) {
    auto it = vars.find(name);
    if (it != vars.end() && it->second.type == Type::Unknown) it->second = binding;
  }
};

// What both paths bind.
Env meet(const Env& a, const Env& b) {
  Env out;
  for (const auto& [name, binding] : a.vars) {
    const Binding* other = b.find(name);
    if (!other) continue;
    Type type = join(binding.type, other->type);
    out.vars[name] = {type, type == binding.type ? binding.origin : SourceRange{}};
  }
  for (const auto& alias : a.aliases) {
    if (std::find(b.aliases.begin(), b.aliases.end(), alias) != b.aliases.end()) out.aliases.push_back(alias);
  }
  return out;
}

// ------------------------------------------------------------------ variables

// Every variable occurrence of a plan, rule or belief, in source order.
using Occurrences = std::vector<std::pair<std::string, SourceRange>>;

Occurrences occurrences(const Plan& p) {
  Occurrences out;
  auto add = [&out](const std::string& name, SourceRange range) { out.emplace_back(name, range); };
  if (p.label) forEachVariable(*p.label, add);
  forEachVariable(*p.trigger.literal, add);
  if (p.context) forEachVariable(*p.context, add);
  if (p.body) forEachVariable(*p.body, add);
  return out;
}

std::string quoted(std::string_view text) { return "'" + std::string(text) + "'"; }

// "no arguments", "1 argument", "2 arguments", "1 or 2 arguments".
std::string argumentCount(const std::set<std::size_t>& arities) {
  std::string out;
  std::size_t i = 0;
  for (std::size_t n : arities) {
    if (i > 0) out += i + 1 == arities.size() ? " or " : ", ";
    out += arities.size() == 1 && n == 0 ? "no" : std::to_string(n);
    ++i;
  }
  bool singular = arities.size() == 1 && *arities.begin() == 1;
  return out + (singular ? " argument" : " arguments");
}

// ------------------------------------------------------------------ the walker

// Diagnostics are held back until their clause is done, so that each
// clause's diagnostics come out in source order.
using Pending = DiagnosticBuffer::Held;

class Checker {
 public:
  Checker(const Program& program, DiagnosticEngine& diags) : program_(program), diags_(diags) {
    if (const Interface* interface = program.interface()) {
      for (const InterfaceDecl& d : interface->decls()) {
        if (d.kind == InterfaceDecl::Kind::Action) actionNames_.push_back(d.name);
        if (d.kind == InterfaceDecl::Kind::Percept) perceptNames_.push_back(d.name);
      }
    }
  }

  void run() {
    // Beliefs, rules and plans in source order, so that the diagnostics are.
    const Agent& agent = program_.agent();
    std::vector<std::pair<std::uint32_t, std::function<void()>>> clauses;
    for (const Belief& b : agent.beliefs) clauses.emplace_back(b.range.begin, [this, &b] { belief(b); });
    for (const Rule& r : agent.rules) clauses.emplace_back(r.range.begin, [this, &r] { rule(r); });
    for (const Plan& p : agent.plans) clauses.emplace_back(p.range.begin, [this, &p] { plan(p); });
    stableSort(clauses, [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& clause : clauses) {
      if (diags_.stopped()) return;
      clause.second();
      flush();
    }
  }

 private:
  // ---- clauses

  void startClause(const Occurrences& found) {
    firstOccurrence_.clear();
    reported_.clear();
    for (const auto& [name, range] : found) firstOccurrence_.try_emplace(name, range);
  }

  void belief(const Belief& b) {
    Occurrences found;
    forEachVariable(*b.literal, [&found](const std::string& n, SourceRange r) { found.emplace_back(n, r); });
    singletons(found, "belief");
  }

  void plan(const Plan& p) {
    Occurrences found = occurrences(p);
    startClause(found);
    Env env;
    trigger(p.trigger, env);
    if (p.context) condition(*p.context, env);
    if (p.body) body(*p.body, env);
    singletons(found, "plan");
  }

  // Head variables are bound (the rule is called with them); the body is
  // read left to right like a context.
  void rule(const Rule& r) {
    Occurrences found;
    auto add = [&found](const std::string& n, SourceRange range) { found.emplace_back(n, range); };
    forEachVariable(*r.head, add);
    forEachVariable(*r.body, add);
    startClause(found);
    Env env;
    bindAll(*r.head, env);
    condition(*r.body, env);
    singletons(found, r.writtenAsBelief ? "belief" : "rule");
  }

  void singletons(const Occurrences& found, const char* what) {
    std::map<std::string_view, int> count;
    for (const auto& occurrence : found) ++count[occurrence.first];
    for (const auto& [name, range] : found) {
      if (name[0] != '_' && count[name] == 1) diagnose(DiagId::SingletonVariable, range, {name, what});
    }
  }

  // The trigger binds all its variables. Those of a percept's event carry
  // the percept's declared types.
  void trigger(const Trigger& t, Env& env) {
    const auto* l = t.literal->as<Literal>();
    auto signature = signatureOf(*t.literal);
    if (l && signature && t.type == TriggerType::Belief && !l->strongNegation) {
      if (const InterfaceDecl* decl = program_.percept(*signature)) {
        for (std::size_t i = 0; i < l->args.size(); ++i) {
          if (const auto* v = l->args[i]->as<Variable>(); v && !v->anonymous()) {
            env.bind(v->name, {boundType(decl->params[i]), v->range});
          }
        }
      }
    }
    bindAll(*t.literal, env);
  }

  // ---- bodies

  void body(const Body& b, Env& env) {
    for (const Formula& f : b.formulas) formula(f, env);
  }

  void formula(const Formula& f, Env& env) {
    switch (f.kind) {
      case FormulaKind::Action:
        if (const auto* l = f.term->as<Literal>()) action(*l, env);
        return;
      case FormulaKind::Constraint: condition(*f.term, env); return;
      case FormulaKind::Achieve:
        // Jason lets a subgoal return values through its arguments.
        arguments(*f.term, env, nullptr);
        bindAll(*f.term, env);
        return;
      case FormulaKind::AchieveAsync:
        // The new intention runs later: nothing is bound here.
        arguments(*f.term, env, nullptr);
        return;
      case FormulaKind::Test:
        if (const auto* l = f.term->as<Literal>()) beliefRead(*l, env, true);
        return;
      case FormulaKind::AddBelief:
      case FormulaKind::AddBeliefFront:
      case FormulaKind::AddBeliefEnd:
      case FormulaKind::AddBeliefNewFocus:
      case FormulaKind::ReplaceBelief: {
        // A belief is stored with its values: a free variable has none.
        std::string need = "the belief addition '" + std::string(spelling(f.kind)) + beliefName(*f.term) + "'";
        arguments(*f.term, env, &need);
        return;
      }
      case FormulaKind::RemoveBelief:
      case FormulaKind::RemoveBeliefNewFocus:
        // `-b(X)` removes the first match and binds X to it.
        arguments(*f.term, env, nullptr);
        bindAll(*f.term, env);
        return;
      case FormulaKind::If: {
        // After the `if`, what every branch binds; a missing else binds nothing.
        std::optional<Env> after;
        for (const ConditionalBody& branch : f.branches) {
          Env inside = env;
          condition(*branch.condition, inside);
          body(branch.body, inside);
          after = after ? meet(*after, inside) : inside;
        }
        Env otherwise = env;
        if (f.elseBody) body(*f.elseBody, otherwise);
        env = after ? meet(*after, otherwise) : otherwise;
        return;
      }
      case FormulaKind::While:
      case FormulaKind::For:
        // The loop's bindings stay inside it.
        for (const ConditionalBody& branch : f.branches) {
          Env inside = env;
          condition(*branch.condition, inside);
          body(branch.body, inside);
        }
        return;
      case FormulaKind::ForkAll:
      case FormulaKind::ForkAny:
      case FormulaKind::Sequence:
        for (const Formula& operand : f.operands) {
          Env inside = env;
          formula(operand, inside);
        }
        return;
      case FormulaKind::AddPlan:
      case FormulaKind::RemovePlan: return;
    }
  }

  static std::string beliefName(const Term& t) {
    const auto* l = t.as<Literal>();
    return l ? predicateName(*l) : "";
  }

  // Evaluates the arguments and annotations of a literal; `need` names what
  // needs their variables' values, if anything does.
  std::vector<Typed> arguments(const Term& t, Env& env, const std::string* need) {
    std::vector<Typed> types;
    const auto* l = t.as<Literal>();
    if (!l) return types;
    for (const TermPtr& a : l->args) types.push_back(value(*a, env, need));
    for (const TermPtr& a : l->annotations) value(*a, env, need);
    return types;
  }

  void action(const Literal& l, Env& env) {
    if (l.functorKind != FunctorKind::Atom && l.functorKind != FunctorKind::QuotedAtom) return;  // `true`
    if (l.isInternalAction()) {
      std::string need = quoted(l.functor);
      if (const CompiledAction* a = findCompiledAction(l.functor)) return libraryCall(l, *a, env, need);
      // .print and .println print their arguments; .fail and .stopMAS take none.
      bool prints = l.functor == ".print" || l.functor == ".println";
      arguments(l, env, prints ? &need : nullptr);
      return;
    }
    std::string name = beliefName(l);
    const InterfaceDecl* decl = program_.action({name, l.arity()});
    InterfaceDecl::Kind kind = actionKind(name);
    std::string need = (kind == InterfaceDecl::Kind::Internal ? "the internal action " : "the action ") + quoted(name);
    // The arguments are values, but for the `out` ones, which the action
    // binds when it succeeds. Called with another arity than declared, it
    // is that error alone: which arguments are outputs is not known.
    bool wrongArity = !decl && program_.interface() && !declaredArities(kind, name).empty();
    std::vector<Typed> types;
    for (std::size_t k = 0; k < l.args.size(); ++k) {
      types.push_back(value(*l.args[k], env, wrongArity || (decl && decl->isOutput(k)) ? nullptr : &need));
    }
    for (const TermPtr& a : l.annotations) value(*a, env, &need);
    if (program_.interface()) {
      declaredAction(l, name, types);
    } else {
      inferredAction(l, name, types);
    }
    if (!decl) return;
    for (std::size_t k = 0; k < l.args.size(); ++k) {
      if (!decl->isOutput(k)) continue;
      const auto* v = l.args[k]->as<Variable>();
      if (v && !v->anonymous()) {
        env.bind(v->name, {boundType(decl->params[k]), v->range});
        env.learn(v->name, {boundType(decl->params[k]), v->range});
      }
      bindAll(*l.args[k], env);
    }
  }

  // A compiled internal action reads the arguments that are not outputs
  // (a type test may read an unbound one, .delete matches a pattern) and,
  // when it holds, has bound its outputs (.length's to an int) and the
  // variables it read whole.
  void libraryCall(const Literal& l, const CompiledAction& a, Env& env, const std::string& need) {
    std::size_t n = l.args.size();
    if (auto waited = waitedTrigger(l)) {
      // .wait({+b(X)}, T, E): T is a number; the event binds X (with E, the
      // milliseconds it took, an int, a timeout goes on with X unbound,
      // which Jason's programs take in their stride: docs/language.md).
      if (n > 1) numberOperand(2, "internal action", l.functor, value(*l.args[1], env, &need), Type::Number, l.args[1]->range);
      bindAll(*waited->literal, env);
      if (n < 3) return;
      bindAll(*l.args[2], env);
      if (const auto* v = l.args[2]->as<Variable>(); v && !v->anonymous()) env.learn(v->name, {Type::Int, v->range});
      return;
    }
    if (a.query >= 0) {
      // .findall, .setof, .count: the query as a context; the template's
      // variables must be bound by it (or before), and only the result is
      // bound after (Jason keeps the query's bindings to itself).
      Env inside = env;
      condition(*l.args[argumentAt(a.query, n)], inside);
      for (std::size_t k = 0; k + 1 < n; ++k) {
        if (k != argumentAt(a.query, n)) value(*l.args[k], inside, &need);
      }
      bindAll(*l.args.back(), env);
      if (l.functor == ".count") {
        if (const auto* v = l.args.back()->as<Variable>(); v && !v->anonymous()) env.learn(v->name, {Type::Int, v->range});
      }
      return;
    }
    for (std::size_t k = 0; k < n; ++k) {
      Typed t = value(*l.args[k], env, a.needsValue(k, n) ? &need : nullptr);
      // Where a string is known here, Jason's string form would make a new
      // one, which is not compiled (a run-time fault otherwise).
      if (t.type == Type::String && a.newString >= 0 && argumentAt(a.newString, n) == k) {
        Pending& diag = diagnose(DiagId::UnsupportedConstruct, l.args[k]->range,
                                 {"internal action " + need + " on a string",
                                  "it would make a new string at run time, and strings are the program's constants; "
                                  "not implemented yet"});
        if (t.origin.valid() && !t.variable.empty()) diag.note(t.origin, quoted(t.variable) + " is a string from here");
      }
    }
    for (std::size_t k = 0; k < n; ++k) {
      const Term& arg = *l.args[k];
      const auto* v = arg.as<Variable>();
      if (a.isOutput(k, n) || l.functor == ".ground") {
        bindAll(arg, env);
      } else if (v && !v->anonymous() && (a.test || a.needsValue(k, n))) {
        env.bind(v->name, {Type::Unknown, v->range});
      }
    }
    if (l.functor == ".length") {
      if (const auto* v = l.args.back()->as<Variable>(); v && !v->anonymous()) env.learn(v->name, {Type::Int, v->range});
    }
  }

  // ---- conditions: contexts, rule bodies, if/while/for conditions

  void condition(const Term& t, Env& env) {
    if (const auto* b = t.as<Binary>()) {
      switch (b->op) {
        case BinaryOp::And:
          condition(*b->lhs, env);
          condition(*b->rhs, env);
          return;
        case BinaryOp::Or: {
          Env left = env;
          Env right = env;
          condition(*b->lhs, left);
          condition(*b->rhs, right);
          env = meet(left, right);
          return;
        }
        case BinaryOp::Unify: unify(*b->lhs, *b->rhs, env); return;
        default: value(t, env, nullptr); return;
      }
    }
    if (const auto* u = t.as<Unary>(); u && u->op == UnaryOp::Not) {
      // Negation as failure binds nothing.
      Env inside = env;
      condition(*u->operand, inside);
      return;
    }
    if (const auto* l = t.as<Literal>()) {
      // An internal action is a goal as in a body.
      if (l->isInternalAction()) return action(*l, env);
      beliefRead(*l, env, false);
      return;
    }
    value(t, env, nullptr);
  }

  // A belief read in a condition or by a test goal binds its variables; a
  // percept's arguments take the declared types.
  void beliefRead(const Literal& l, Env& env, bool isTest) {
    if (l.functorKind == FunctorKind::True || l.functorKind == FunctorKind::False) return;
    const InterfaceDecl* decl = nullptr;
    if (l.functorKind != FunctorKind::Variable && !l.strongNegation) {
      Signature signature = *signatureOf(l);
      decl = program_.percept(signature);
      if (!decl) perceptName(l, signature, isTest);
    }
    for (std::size_t i = 0; i < l.args.size(); ++i) {
      const Term& arg = *l.args[i];
      Typed found = value(arg, env, nullptr);
      if (!decl) continue;
      Type param = typeOf(decl->params[i]);
      const auto* v = arg.as<Variable>();
      if (v && !v->anonymous() && found.type == Type::Unknown) {
        // A free variable gets the percept's value; an untyped one learns its type.
        env.bind(v->name, {boundType(decl->params[i]), v->range});
        env.learn(v->name, {boundType(decl->params[i]), v->range});
      } else if (!accepts(param, found.type)) {
        wrongType(i + 1, "percept", l.functor, param, found, arg.range);
      }
    }
    for (const TermPtr& a : l.annotations) value(*a, env, nullptr);
    bindAll(l, env);
  }

  // `X = e` binds X when e has a value, and the variables of e when X has
  // one; two structures unify argument by argument.
  void unify(const Term& lhs, const Term& rhs, Env& env) {
    const auto* ls = lhs.as<Literal>();
    const auto* rs = rhs.as<Literal>();
    if (ls && rs && ls->functorKind != FunctorKind::Variable && rs->functorKind != FunctorKind::Variable &&
        sameName(*ls, *rs) && ls->arity() == rs->arity()) {
      for (std::size_t i = 0; i < ls->arity(); ++i) unify(*ls->args[i], *rs->args[i], env);
      return;
    }
    if (lhs.kind == TermKind::List && rhs.kind == TermKind::List) {
      unifyLists(*lhs.as<List>(), *rhs.as<List>(), env);
      return;
    }
    const Variable* lfree = freeVariable(lhs, env);
    const Variable* rfree = freeVariable(rhs, env);
    if (lfree && rfree) {
      // Neither has a value yet; whichever gets one first gives it to both.
      if (lfree->name != rfree->name) env.aliases.push_back({lfree->name, rfree->name, lfree->range, rfree->range});
      return;
    }
    if (lfree || rfree) {
      const Variable& v = lfree ? *lfree : *rfree;
      const Term& other = lfree ? rhs : lhs;
      Typed found = value(other, env, nullptr);  // arithmetic needs its operands
      if (ground(other, env)) env.bind(v.name, {found.type, v.range});
      return;
    }
    Typed left = value(lhs, env, nullptr);
    Typed right = value(rhs, env, nullptr);
    bool leftGround = ground(lhs, env);
    bool rightGround = ground(rhs, env);
    // A variable known only to be bound learns the other side's type.
    if (rightGround) learnType(lhs, right, env);
    if (leftGround) learnType(rhs, left, env);
    if (leftGround || rightGround) {
      bindAll(lhs, env);
      bindAll(rhs, env);
    }
  }

  // Two lists unify element by element; the tail of the shorter one takes
  // what is left of the longer one (`[H | T] = [1, 2, 3]`).
  void unifyLists(const List& a, const List& b, Env& env) {
    bool aShorter = a.elements.size() < b.elements.size() || (a.elements.size() == b.elements.size() && a.tail);
    const List& shorter = aShorter ? a : b;
    const List& longer = aShorter ? b : a;
    std::size_t n = shorter.elements.size();
    for (std::size_t i = 0; i < n; ++i) unify(*a.elements[i], *b.elements[i], env);
    if (!shorter.tail) return;
    if (longer.elements.size() == n && longer.tail) {
      unify(*shorter.tail, *longer.tail, env);
      return;
    }
    std::vector<const Term*> rest;
    for (std::size_t i = n; i < longer.elements.size(); ++i) rest.push_back(longer.elements[i].get());
    if (longer.tail) rest.push_back(longer.tail.get());
    for (const Term* t : rest) value(*t, env, nullptr);
    bool restGround = std::all_of(rest.begin(), rest.end(), [&env](const Term* t) { return ground(*t, env); });
    if (restGround) {
      bindAll(*shorter.tail, env);
    } else if (ground(*shorter.tail, env)) {
      for (const Term* t : rest) bindAll(*t, env);
    }
  }

  static void learnType(const Term& t, const Typed& other, Env& env) {
    const auto* v = t.as<Variable>();
    if (!v || other.type == Type::Unknown) return;
    env.learn(v->name, {other.type, v->range});
  }

  static const Variable* freeVariable(const Term& t, const Env& env) {
    const auto* v = t.as<Variable>();
    return v && !v->anonymous() && !env.bound(v->name) ? v : nullptr;
  }

  // True if every named variable in `t` is bound; `_` never needs a value.
  // The variables of a `.count(Q)` are its query's own: the call is an int.
  static bool ground(const Term& t, const Env& env) {
    std::vector<const Literal*> counts = countCalls(t);
    auto counted = [&](SourceRange at) {
      return std::any_of(counts.begin(), counts.end(),
                         [&](const Literal* c) { return c->range.begin <= at.begin && at.end <= c->range.end; });
    };
    bool all = true;
    forEachVariable(t, [&](const std::string& name, SourceRange at) { all = all && (env.bound(name) || counted(at)); });
    return all;
  }

  static void bindAll(const Term& t, Env& env) {
    forEachVariable(t, [&env](const std::string& name, SourceRange range) { env.bind(name, {Type::Unknown, range}); });
  }

  // ---- values

  // The type of `t`. Its variables must be bound when `need` names what
  // needs them; arithmetic and comparisons always need their operands.
  Typed value(const Term& t, Env& env, const std::string* need) {
    switch (t.kind) {
      case TermKind::Variable: {
        const auto& v = static_cast<const Variable&>(t);
        return v.anonymous() ? Typed{} : variable(v.name, v.range, env, need);
      }
      case TermKind::Number: return {static_cast<const Number&>(t).isInteger ? Type::Int : Type::Float, {}, {}};
      case TermKind::String: return {Type::String, {}, {}};
      case TermKind::Literal: {
        const auto& l = static_cast<const Literal&>(t);
        if (calledFunction(l)) return functionCall(l, env);
        if (l.functorKind == FunctorKind::Variable && l.functor != "_") variable(l.functor, l.functorRange, env, need);
        for (const TermPtr& a : l.args) value(*a, env, need);
        for (const TermPtr& a : l.annotations) value(*a, env, need);
        bool atom = l.args.empty() && !l.strongNegation && l.functorKind != FunctorKind::Variable;
        return {atom ? Type::Atom : Type::Term, {}, {}};
      }
      case TermKind::List: {
        const auto& list = static_cast<const List&>(t);
        for (const TermPtr& e : list.elements) value(*e, env, need);
        if (list.tail) value(*list.tail, env, need);
        return {Type::Term, {}, {}};
      }
      case TermKind::Binary: return binary(static_cast<const Binary&>(t), env, need);
      case TermKind::Unary: {
        const auto& u = static_cast<const Unary&>(t);
        if (u.op == UnaryOp::Not) {
          value(*u.operand, env, need);
          return {Type::Term, {}, {}};
        }
        std::string what = std::string("the arithmetic '") + spelling(u.op) + "'";
        Typed operand = value(*u.operand, env, &what);
        operand = numberOperand(1, spelling(u.op), operand, Type::Number, u.operand->range);
        if (operand.type == Type::Unknown) operand.type = Type::Number;
        return operand;
      }
      case TermKind::PlanTerm:
      case TermKind::BodyTerm:
      case TermKind::RuleTerm: return {Type::Term, {}, {}};
    }
    return {};
  }

  // A function call: its arguments must be bound, as an operator's are, and
  // of the kinds it takes; its result is a number.
  Typed functionCall(const Literal& l, Env& env) {
    if (l.functor == ".count" && l.arity() == 1) {
      // A query, as in a context: its bindings are its own.
      Env inside = env;
      condition(*l.args[0], inside);
      return {Type::Int, {}, {}};
    }
    const CompiledFunction* f = compiledFunction(l.functor, l.arity());
    std::string what = "the function '" + l.functor + "'";
    std::vector<Typed> args;
    for (const TermPtr& a : l.args) args.push_back(value(*a, env, &what));
    if (!f) return {Type::Number, {}, {}};  // not compiled: the profile check reports it
    for (std::size_t k = 0; k < args.size(); ++k) {
      Type found = args[k].type;
      bool list = f->args == FunctionArgs::List || f->args == FunctionArgs::ListOrString;
      if (f->args == FunctionArgs::Number) {
        args[k] = numberOperand(k + 1, "function", l.functor, args[k], Type::Number, l.args[k]->range);
      } else if (list && found != Type::Unknown && found != Type::Term &&
                 !(found == Type::String && f->args == FunctionArgs::ListOrString)) {
        Pending& diag = diagnose(DiagId::WrongArgumentType, l.args[k]->range,
                                 {std::to_string(k + 1), "function", l.functor,
                                  f->args == FunctionArgs::List ? "a list" : "a list or a string", std::string(spelling(found))});
        if (args[k].origin.valid()) {
          diag.note(args[k].origin, quoted(args[k].variable) + " is bound to " + withArticle(found) + " here");
        }
      }
    }
    switch (f->result) {
      case FunctionResult::Int: return {Type::Int, {}, {}};
      case FunctionResult::Float: return {Type::Float, {}, {}};
      case FunctionResult::Number: return {Type::Number, {}, {}};
      case FunctionResult::LikeArgument: {
        Typed r = args.empty() ? Typed{} : args[0];
        if (r.type == Type::Unknown) r.type = Type::Number;
        return r;
      }
    }
    return {Type::Number, {}, {}};
  }

  Typed variable(const std::string& name, SourceRange range, Env& env, const std::string* need) {
    if (const Binding* b = env.find(name)) return {b->type, b->origin, name};
    if (need) unbound(name, range, *need, env);
    return {};
  }

  Typed binary(const Binary& b, Env& env, const std::string* need) {
    std::string op = spelling(b.op);
    switch (b.op) {
      case BinaryOp::Less:
      case BinaryOp::LessEqual:
      case BinaryOp::Greater:
      case BinaryOp::GreaterEqual:
      case BinaryOp::Equal:
      case BinaryOp::NotEqual: {
        std::string what = "the comparison '" + op + "'";
        value(*b.lhs, env, &what);
        value(*b.rhs, env, &what);
        return {Type::Term, {}, {}};
      }
      case BinaryOp::Or:
      case BinaryOp::And:
      case BinaryOp::Unify:
      case BinaryOp::Univ:
        value(*b.lhs, env, need);
        value(*b.rhs, env, need);
        return {Type::Term, {}, {}};
      case BinaryOp::Add:
      case BinaryOp::Subtract:
      case BinaryOp::Multiply:
      case BinaryOp::Divide:
      case BinaryOp::IntDivide:
      case BinaryOp::Modulo:
      case BinaryOp::Power: break;
    }
    std::string what = "the arithmetic '" + op + "'";
    Typed l = numberOperand(1, op, value(*b.lhs, env, &what), Type::Number, b.lhs->range);
    Typed r = numberOperand(2, op, value(*b.rhs, env, &what), Type::Number, b.rhs->range);
    // Where the result's type came from: the operand that decided it.
    const Typed& decisive = l.type == Type::Float || (r.type != Type::Float && l.origin.valid()) ? l : r;
    if (b.op == BinaryOp::IntDivide) return {Type::Int, {}, {}};  // Jason: (int) x / (int) y
    if (l.type == Type::Float || r.type == Type::Float) return {Type::Float, decisive.origin, decisive.variable};
    if (b.op == BinaryOp::Divide) return {Type::Float, {}, {}};  // Jason: 7/2 is 3.5
    if (l.type == Type::Int && r.type == Type::Int) {
      // 2 ** -1 is 0.5: a power of ints is a number, not necessarily an int.
      if (b.op == BinaryOp::Power) return {Type::Number, {}, {}};
      return {Type::Int, decisive.origin, decisive.variable};
    }
    return {Type::Number, {}, {}};
  }

  // Checks an operand of an arithmetic operator; a wrong one counts as
  // unknown from then on, so that one mistake gives one error.
  Typed numberOperand(std::size_t position, std::string_view op, Typed operand, Type expected, SourceRange range) {
    return numberOperand(position, "operator", op, operand, expected, range);
  }
  Typed numberOperand(std::size_t position, std::string_view kind, std::string_view op, Typed operand, Type expected,
                      SourceRange range) {
    if (accepts(expected, operand.type)) return operand;
    wrongType(position, kind, op, expected, operand, range);
    return {};
  }

  // ---- reports

  Pending& diagnose(DiagId id, SourceRange range, std::vector<std::string> args) {
    return pending_.report(id, range, std::move(args));
  }

  void flush() { pending_.flush(); }

  void unbound(const std::string& name, SourceRange range, const std::string& what, Env& env) {
    if (reported_.insert(name).second) {
      Pending& diag = diagnose(DiagId::UnboundVariable, range, {name, what});
      auto first = firstOccurrence_.find(name);
      if (first != firstOccurrence_.end() && first->second.begin != range.begin) {
        diag.note(first->second, quoted(name) + " first occurs here");
      }
    }
    // Once reported, the variable counts as bound: one mistake, one error.
    env.bind(name, {});
  }

  void wrongType(std::size_t position, std::string_view kind, std::string_view name, Type expected, const Typed& found,
                 SourceRange range, std::optional<std::pair<SourceRange, std::string>> extraNote = std::nullopt) {
    Pending& diag = diagnose(DiagId::WrongArgumentType, range,
                             {std::to_string(position), std::string(kind), std::string(name),
                              std::string(spelling(expected)), std::string(spelling(found.type))});
    if (extraNote) diag.note(extraNote->first, extraNote->second);
    if (found.origin.valid()) {
      diag.note(found.origin, quoted(found.variable) + " is bound to " + withArticle(found.type) + " here");
    }
  }

  // ---- the interface

  std::set<std::size_t> declaredArities(InterfaceDecl::Kind kind, std::string_view name,
                                        std::vector<const InterfaceDecl*>* decls = nullptr) const {
    std::set<std::size_t> arities;
    for (const InterfaceDecl& d : program_.interface()->decls()) {
      if (d.kind != kind || d.name != name) continue;
      arities.insert(d.params.size());
      if (decls) decls->push_back(&d);
    }
    return arities;
  }

  // A belief read that is no declared percept. It is a percept use when the
  // agent never holds the belief itself (and no plan answers the test goal):
  // then a declared percept of another arity or a close name is a mistake.
  // Anything else is left to the check that the context can hold.
  void perceptName(const Literal& l, const Signature& signature, bool isTest) {
    if (!program_.interface() || program_.agentManaged(signature)) return;
    if (isTest && !program_.plansFor({TriggerOp::Add, TriggerType::Test, signature}).empty()) return;
    std::vector<const InterfaceDecl*> decls;
    std::set<std::size_t> arities = declaredArities(InterfaceDecl::Kind::Percept, signature.name, &decls);
    if (!arities.empty()) {
      Pending& diag = diagnose(DiagId::WrongArity, l.range,
                               {"percept", signature.name, argumentCount(arities), std::to_string(signature.arity)});
      for (const InterfaceDecl* d : decls) diag.note(d->nameRange, quoted(d->name) + " is declared here");
      return;
    }
    std::string suggestion = didYouMean(signature.name, perceptNames_);
    if (!suggestion.empty()) diagnose(DiagId::UndeclaredPercept, l.range, {signature.name, suggestion});
  }

  void declaredAction(const Literal& l, const std::string& name, const std::vector<Typed>& types) {
    InterfaceDecl::Kind kind = actionKind(name);
    std::string what(spelling(kind));
    if (const InterfaceDecl* decl = program_.action({name, l.arity()})) {
      for (std::size_t i = 0; i < types.size(); ++i) {
        Type param = typeOf(decl->params[i]);
        if (!accepts(param, types[i].type)) wrongType(i + 1, what, name, param, types[i], l.args[i]->range);
      }
      return;
    }
    std::vector<const InterfaceDecl*> decls;
    std::set<std::size_t> arities = declaredArities(kind, name, &decls);
    if (!arities.empty()) {
      Pending& diag =
          diagnose(DiagId::WrongArity, l.range, {what, name, argumentCount(arities), std::to_string(l.arity())});
      for (const InterfaceDecl* d : decls) diag.note(d->nameRange, quoted(d->name) + " is declared here");
      return;
    }
    diagnose(DiagId::UndeclaredAction, l.range, {name, didYouMean(name, actionNames_)});
  }

  // Without an interface the first use of an action declares it: its arity,
  // and for each argument the first known type. Later uses must agree; an
  // int parameter widens to float when a later use passes a float.
  struct InferredParam {
    Type type = Type::Unknown;
    SourceRange where;  // the argument that gave the type
  };
  struct InferredAction {
    std::size_t arity = 0;
    SourceRange firstUse;
    std::vector<InferredParam> params;
  };

  void inferredAction(const Literal& l, const std::string& name, const std::vector<Typed>& types) {
    auto [it, inserted] = inferred_.try_emplace(name);
    InferredAction& inferred = it->second;
    if (inserted) {
      inferred.arity = l.arity();
      inferred.firstUse = l.range;
      inferred.params.resize(l.arity());
    }
    if (l.arity() != inferred.arity) {
      Pending& diag = diagnose(DiagId::WrongArity, l.range,
                               {"action", name, argumentCount({inferred.arity}), std::to_string(l.arity())});
      diag.note(inferred.firstUse, "first used here with " + argumentCount({inferred.arity}));
      return;
    }
    for (std::size_t i = 0; i < types.size(); ++i) {
      InferredParam& param = inferred.params[i];
      const Typed& found = types[i];
      if (found.type == Type::Unknown) continue;
      bool widens = found.type == Type::Float && (param.type == Type::Int || param.type == Type::Number);
      if (param.type == Type::Unknown || widens) {
        param = {found.type, l.args[i]->range};
      } else if (!accepts(param.type, found.type)) {
        wrongType(i + 1, "action", name, param.type, found, l.args[i]->range,
                  std::pair{param.where, "argument " + std::to_string(i + 1) + " of " + quoted(name) + " is " +
                                             withArticle(param.type) + " here"});
      }
    }
  }

  const Program& program_;
  DiagnosticEngine& diags_;
  std::vector<std::string_view> actionNames_;
  std::vector<std::string_view> perceptNames_;
  std::map<std::string, InferredAction> inferred_;
  // Per plan or rule.
  std::map<std::string, SourceRange> firstOccurrence_;
  std::set<std::string> reported_;
  DiagnosticBuffer pending_{diags_};
};

}  // namespace

void checkNamesAndTypes(const Program& program, const SourceManager&, DiagnosticEngine& diags) {
  Checker(program, diags).run();
}

}  // namespace aslc::analysis
