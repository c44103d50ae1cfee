#include "codegen/AgentModel.h"

#include <algorithm>
#include <cstring>
#include <set>

#include "analysis/Annotations.h"
#include "analysis/ForLoops.h"
#include "analysis/LibraryGoals.h"
#include "analysis/Rules.h"
#include "frontend/AstWalk.h"
#include "frontend/StandardLibrary.h"

namespace aslc::codegen {

using namespace ast;
using analysis::StepKind;
using analysis::TriggerKey;

namespace {

// Each named variable of a plan or clause: its first cell and its room.
using Variables = std::map<std::string, analysis::VariableSlot>;

std::optional<OpCode> opOf(BinaryOp op) {
  switch (op) {
    case BinaryOp::Add: return kAdd;
    case BinaryOp::Subtract: return kSub;
    case BinaryOp::Multiply: return kMul;
    case BinaryOp::Divide: return kDiv;
    case BinaryOp::IntDivide: return kIntDiv;
    case BinaryOp::Modulo: return kMod;
    case BinaryOp::Power: return kPow;
    case BinaryOp::Less: return kLess;
    case BinaryOp::LessEqual: return kLessEqual;
    case BinaryOp::Greater: return kGreater;
    case BinaryOp::GreaterEqual: return kGreaterEqual;
    case BinaryOp::Equal: return kEqual;
    case BinaryOp::NotEqual: return kNotEqual;
    case BinaryOp::Unify: return kUnify;
    case BinaryOp::And: return kAnd;
    case BinaryOp::Or: return kOr;
    case BinaryOp::Univ: return std::nullopt;
  }
  return std::nullopt;
}

std::optional<TriggerKind> kindOf(const TriggerKey& key) {
  if (key.type == TriggerType::Belief) return key.op == TriggerOp::Add ? kAddBelief : kRemoveBelief;
  if (key.type == TriggerType::Achieve && key.op != TriggerOp::GoalState) {
    return key.op == TriggerOp::Add ? kAddGoal : kRemoveGoal;
  }
  if (key.type == TriggerType::Test && key.op == TriggerOp::Add) return kAddTest;
  return std::nullopt;
}

class Lowerer {
 public:
  Lowerer(const analysis::Program& program, const analysis::Bounds& bounds, DiagnosticEngine& diags)
      : program_(program), bounds_(bounds), diags_(diags) {}

  std::optional<AgentModel> run(std::string name) {
    model_.name = std::move(name);
    model_.eventCapacity = bounds_.events;
    model_.eventCells = bounds_.eventCells;
    model_.intentionCapacity = bounds_.intentions;
    model_.stackCapacity = bounds_.stackDepth;
    model_.frameCells = bounds_.frameCells;
    model_.waits = bounds_.waits;
    model_.eventWaits = bounds_.eventWaits;
    model_.ramBytes = bounds_.ramBytes;
    model_.solver = bounds_.solver;
    const Agent& agent = program_.agent();
    annotated_ = analysis::storedAnnotations(agent);
    // Indexed once: a scan per predicate was quadratic (10,000 predicates).
    for (const analysis::BeliefBound& b : bounds_.beliefs) beliefBounds_[b.signature] = &b;
    // Storage for every predicate the analysis sized, in its order.
    for (const analysis::BeliefBound& b : bounds_.beliefs) {
      if (b.count > 0) predicate(b.signature);
    }
    lowerRules();
    for (std::size_t i = 0; i < agent.plans.size(); ++i) {
      auto key = analysis::keyOf(agent.plans[i].trigger);
      if (!key) continue;
      std::uint16_t t = trigger(*key);
      model_.triggers[t].plans.push_back(static_cast<std::uint16_t>(model_.plans.size()));
      model_.plans.push_back(lowerPlan(agent.plans[i], i, *key, t));
    }
    for (std::size_t k = 0; k < agent.beliefs.size(); ++k) lowerInitialBelief(agent.beliefs[k], order_.groupOf[k]);
    for (const InitialGoal& g : agent.initialGoals) {
      auto sig = signatureOf(*g.literal);
      if (!sig) continue;
      InitialModel initial;
      initial.id = trigger({TriggerOp::Add, TriggerType::Achieve, *sig});
      initial.args = groundArgs(*g.literal, "an initial goal");
      model_.initialGoals.push_back(initial);
    }
    for (std::size_t t = 0; t < model_.triggers.size(); ++t) linkFailure(static_cast<std::uint16_t>(t));
    // A belief change has an event when a plan is relevant to it, or when a
    // plan body makes it: that costs its intention a cycle even when no
    // plan is relevant. Other changes (percepts, initial beliefs) need none.
    for (PredicateModel& p : model_.predicates) {
      TriggerKey add{TriggerOp::Add, TriggerType::Belief, p.signature};
      TriggerKey remove{TriggerOp::Remove, TriggerType::Belief, p.signature};
      bool changed = changedByBody_.contains(p.signature);
      // A .wait for the change has made its trigger already.
      if (changed || !program_.plansFor(add).empty() || triggers_.contains(add)) p.addTrigger = trigger(add);
      if (changed || !program_.plansFor(remove).empty() || triggers_.contains(remove)) p.removeTrigger = trigger(remove);
    }
    checkStorage();
    checkRuntimeLimits();
    if (!ok_) return std::nullopt;
    return std::move(model_);
  }

 private:
  void unsupported(SourceRange range, std::string what, std::string why) {
    diags_.report(DiagId::CodegenUnsupported, range, {std::move(what), std::move(why)});
    ok_ = false;
  }

  // The number of `text` in `table`, added if new.
  static std::uint32_t intern(std::map<std::string, std::uint32_t>& index, std::vector<std::string>& table,
                              const std::string& text) {
    auto [it, inserted] = index.emplace(text, static_cast<std::uint32_t>(table.size()));
    if (inserted) table.push_back(text);
    return it->second;
  }
  std::uint32_t atom(const std::string& text) { return intern(atoms_, model_.atoms, text); }
  std::uint32_t string(const std::string& text) { return intern(strings_, model_.strings, text); }

  std::uint16_t trigger(const TriggerKey& key) {
    auto it = triggers_.find(key);
    if (it != triggers_.end()) return it->second;
    auto id = static_cast<std::uint16_t>(model_.triggers.size());
    triggers_.emplace(key, id);
    TriggerModel t{key, kindOf(key).value_or(kAddGoal), kNone, !program_.plansFor(key).empty(), false,
                   atom(key.signature.name), {}};
    model_.triggers.push_back(std::move(t));
    return id;
  }

  std::uint32_t predicate(const Signature& signature) {
    auto it = predicates_.find(signature);
    if (it != predicates_.end()) return it->second;
    auto id = static_cast<std::uint32_t>(model_.predicates.size());
    predicates_.emplace(signature, id);
    PredicateModel p;
    p.signature = signature;
    p.nameAtom = atom(signature.name);
    p.cells = static_cast<unsigned>(signature.arity);
    if (auto b = beliefBounds_.find(signature); b != beliefBounds_.end()) {
      p.capacity = b->second->count;
      p.cells = b->second->cellsEach;
      p.groups = b->second->groups;
    }
    p.percept = program_.percept(signature);
    p.annotated = annotated_.contains(signature);
    if (p.annotated && p.percept) {
      unsupported({}, "annotations on the percept '" + signature.str() + "'", "a percept's beliefs come from the board");
    }
    model_.predicates.push_back(p);
    if (p.percept) checkPercept(*p.percept);
    return id;
  }

  void checkPercept(const InterfaceDecl& decl) {
    for (std::size_t k = 0; k < decl.params.size(); ++k) {
      if (decl.params[k] != ValueType::Int && decl.params[k] != ValueType::Float) {
        unsupported(decl.paramRanges[k], "a percept argument of type '" + std::string(spelling(decl.params[k])) + "'",
                    "percepts carry int and float values only");
      }
    }
  }

  void linkFailure(std::uint16_t t) {
    TriggerModel& trig = model_.triggers[t];
    if (trig.kind != kAddGoal) return;
    TriggerKey handler{TriggerOp::Remove, TriggerType::Achieve, trig.key.signature};
    if (!program_.plansFor(handler).empty()) {
      std::uint16_t h = trigger(handler);
      model_.triggers[t].failure = h;
    }
  }

  // ------------------------------------------------------------ patterns

  static std::uint32_t floatBits(float f) {
    std::uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    return bits;
  }

  void encode(const Term& term, const Variables* vars, std::vector<Cell>& out) {
    std::size_t at = out.size();
    out.push_back({});
    auto finish = [&](std::uint8_t tag, std::uint8_t arity, std::uint32_t value) {
      std::size_t size = out.size() - at;
      if (size > 0xFFFF) unsupported(term.range, "a term this large", "a term has at most 65535 cells");
      out[at] = {tag, arity, static_cast<std::uint16_t>(size), value};
    };
    switch (term.kind) {
      case TermKind::Variable: {
        const auto& v = *term.as<Variable>();
        if (v.anonymous() || !vars) return finish(kAnon, 0, 0);
        // The arity holds the variable's room beyond its first cell.
        const analysis::VariableSlot& slot = vars->at(v.name);
        return finish(kVar, static_cast<std::uint8_t>(slot.cells - 1), slot.offset);
      }
      case TermKind::Number: {
        const auto& n = *term.as<Number>();
        if (n.isInteger) {
          if (n.value < -2147483648.0 || n.value > 2147483647.0) {
            unsupported(term.range, "this integer", "integers are 32 bits wide");
            return finish(kInt, 0, 0);
          }
          return finish(kInt, 0, static_cast<std::uint32_t>(static_cast<std::int32_t>(n.value)));
        }
        return finish(kFloat, 0, floatBits(static_cast<float>(n.value)));
      }
      case TermKind::String: return finish(kString, 0, string(term.as<String>()->value));
      case TermKind::Literal: {
        const auto& l = *term.as<Literal>();
        if (l.hasAnnotations) unsupported(term.range, "an annotated term", "annotations are not compiled yet");
        if (l.functorKind == FunctorKind::Variable) {
          unsupported(term.range, "a variable functor", "functors must be known at compile time");
        }
        if (l.args.size() > 255) unsupported(term.range, "a structure with more than 255 arguments", "arity is 8 bits");
        // `~f(x)` has the functor `~f` and `ns::f(x)` the functor `ns::f`: each
        // prints as Jason prints it and unifies only with itself, as a
        // separate predicate.
        // .count(Q): the count its step wrote to the call's frame cell.
        if (auto count = countCells_.find(&l); count != countCells_.end()) return finish(kVar, 0, count->second);
        if (const LibraryEntry* called = calledFunction(l)) {
          // A function call: its arguments, evaluated where the call is (the
          // profile check reported those not compiled).
          const CompiledFunction* f = compiledFunction(l.functor, l.arity());
          if (called->status != LibraryStatus::Compiled || !f) {
            unsupported(term.range, "the function '" + l.functor + "'", "it is not compiled");
            return finish(kAtom, 0, 0);
          }
          for (const TermPtr& a : l.args) encode(*a, vars, out);
          return finish(kFunction, static_cast<std::uint8_t>(l.args.size()), f->runtimeId);
        }
        std::uint32_t functor = atom(predicateName(l));
        if (l.args.empty()) return finish(kAtom, 0, functor);
        for (const TermPtr& a : l.args) encode(*a, vars, out);
        return finish(kStruct, static_cast<std::uint8_t>(l.args.size()), functor);
      }
      case TermKind::List: {
        const auto& list = *term.as<List>();
        if (list.elements.empty()) return finish(kNil, 0, 0);
        // [a, b | T] is CONS(a, CONS(b, T)); each CONS cell is written before its head.
        std::vector<std::size_t> conses;
        out.pop_back();
        for (const TermPtr& e : list.elements) {
          conses.push_back(out.size());
          out.push_back({});
          encode(*e, vars, out);
        }
        if (list.tail) encode(*list.tail, vars, out);
        else out.push_back({kNil, 0, 1, 0});
        for (std::size_t c : conses) out[c] = {kCons, 2, static_cast<std::uint16_t>(out.size() - c), 0};
        return;
      }
      case TermKind::Binary: {
        const auto& b = *term.as<Binary>();
        auto op = opOf(b.op);
        if (!op) {
          unsupported(term.range, "'=..'", "the profile check rejects it");
          return finish(kAtom, 0, 0);
        }
        encode(*b.lhs, vars, out);
        encode(*b.rhs, vars, out);
        return finish(kOp, 2, *op);
      }
      case TermKind::Unary: {
        const auto& u = *term.as<Unary>();
        if (u.op == UnaryOp::Plus) {
          out.pop_back();
          return encode(*u.operand, vars, out);
        }
        if (u.op == UnaryOp::Negate) {
          if (const auto* n = u.operand->as<Number>(); n && !n->isInteger) {
            return finish(kFloat, 0, floatBits(-static_cast<float>(n->value)));  // -1.5 is a constant
          }
        }
        encode(*u.operand, vars, out);
        return finish(kOp, 1, u.op == UnaryOp::Not ? kNot : kNeg);
      }
      default:
        unsupported(term.range, "this term", "plan terms are rejected by the profile check");
        return finish(kAtom, 0, 0);
    }
  }

  PatternRef pattern(std::span<const TermPtr> terms, const Variables* vars) {
    PatternRef ref{static_cast<std::uint32_t>(model_.pool.size()), static_cast<std::uint32_t>(terms.size())};
    for (const TermPtr& t : terms) encode(*t, vars, model_.pool);
    return ref;
  }

  PatternRef pattern(const Term& term, const Variables* vars) {
    PatternRef ref{static_cast<std::uint32_t>(model_.pool.size()), 1};
    encode(term, vars, model_.pool);
    return ref;
  }

  // ------------------------------------------------------------ annotations

  const AnnotationsModel& annotations() {
    if (model_.annotations) return *model_.annotations;
    AnnotationsModel a;
    a.sourceAtom = atom("source");
    auto implied = [&](const char* source) {
      PatternRef ref{static_cast<std::uint32_t>(model_.pool.size()), 1};
      model_.pool.push_back({kCons, 2, 4, 0});
      model_.pool.push_back({kStruct, 1, 2, a.sourceAtom});
      model_.pool.push_back({kAtom, 0, 1, atom(source)});
      model_.pool.push_back({kNil, 0, 1, 0});
      return ref;
    };
    a.self = implied("self");
    a.percept = implied("percept");
    model_.annotations = a;
    return *model_.annotations;
  }

  // What a belief literal is used for: its annotations are matched as a
  // subset (a query, a trigger), stored (a change), or removed (with
  // source(self) when it names no source, as Jason adds it).
  enum class BeliefUse { Query, Write, Remove };

  // The literal's arguments, then its annotations as a list when the use
  // needs them (the pattern has one term more than the arity).
  PatternRef beliefArgs(const Literal& l, const Variables* vars, BeliefUse use) {
    auto sig = signatureOf(l);
    bool stored = sig && annotated_.contains(*sig);
    bool list = use == BeliefUse::Query ? !l.annotations.empty() : stored || !l.annotations.empty();
    if (!list) return pattern(l.args, vars);
    if (use == BeliefUse::Write) {
      bool ground = true;
      for (const TermPtr& a : l.annotations) {
        ground = ground && analysis::groundIn(*a, {});
      }
      if (!ground) {
        unsupported(l.range, "an annotation with variables in a belief change",
                    "the annotations a belief can hold are counted from the program's text");
      }
    }
    std::uint32_t source = annotations().sourceAtom;
    PatternRef ref = pattern(l.args, vars);
    std::vector<std::size_t> conses;
    auto element = [&]() {
      conses.push_back(model_.pool.size());
      model_.pool.push_back({});
    };
    for (const TermPtr& a : l.annotations) {
      element();
      encode(*a, vars, model_.pool);
    }
    if (use == BeliefUse::Remove && !analysis::namesSource(l)) {
      element();
      model_.pool.push_back({kStruct, 1, 2, source});
      model_.pool.push_back({kAtom, 0, 1, atom("self")});
    }
    model_.pool.push_back({kNil, 0, 1, 0});
    for (std::size_t c : conses) model_.pool[c] = {kCons, 2, static_cast<std::uint16_t>(model_.pool.size() - c), 0};
    model_.annotationElements = std::max<unsigned>(model_.annotationElements, static_cast<unsigned>(conses.size()));
    ref.count++;
    return ref;
  }

  // The arguments of an initial belief or goal: constants (and a belief's
  // annotations when its predicate stores them).
  PatternRef groundArgs(const Term& literal, const char* what, bool annotated = false) {
    const auto* l = literal.as<Literal>();
    if (!l) return {};
    if (l->hasAnnotations && !annotated) unsupported(literal.range, std::string(what) + " with annotations", "only beliefs carry annotations");
    PatternRef ref = annotated ? beliefArgs(*l, nullptr, BeliefUse::Write) : pattern(l->args, nullptr);
    for (std::size_t k = ref.offset; k < model_.pool.size(); ++k) {
      std::uint8_t tag = model_.pool[k].tag;
      if (tag == kVar || tag == kAnon || tag == kOp || tag == kFunction) {
        unsupported(literal.range, std::string("a variable or expression in ") + what, "its arguments must be constants");
        break;
      }
    }
    return ref;
  }

  void lowerInitialBelief(const Belief& b, unsigned group) {
    auto sig = signatureOf(*b.literal);
    if (!sig) return;
    InitialModel initial;
    initial.id = predicate(*sig);
    initial.args = groundArgs(*b.literal, "an initial belief", model_.predicates[initial.id].annotated);
    initial.group = static_cast<std::uint16_t>(group);
    model_.initialBeliefs.push_back(initial);
  }

  // ------------------------------------------------------------ queries

  // The search of `term`; each of its goals evaluates the `.count(Q)` calls
  // of its arguments when the search reaches it.
  std::unique_ptr<Query> query(const Term& term, const Variables& vars) {
    std::unique_ptr<Query> q = search(term, vars);
    using K = Query::Kind;
    if (q->kind == K::And || q->kind == K::Or || q->kind == K::Not || q->kind == K::Collect) return q;
    for (const Literal* count : analysis::countCalls(term)) {
      auto cell = countCells_.find(count);
      if (cell == countCells_.end()) {
        unsupported(count->range, "'.count' inside the query of another", "not compiled yet");
        continue;
      }
      q->counts.push_back({query(*count->args[0], vars), cell->second});
    }
    return q;
  }

  std::unique_ptr<Query> search(const Term& term, const Variables& vars) {
    auto q = std::make_unique<Query>();
    if (const auto* b = term.as<Binary>()) {
      if (b->op == BinaryOp::And || b->op == BinaryOp::Or) {
        q->kind = b->op == BinaryOp::And ? Query::Kind::And : Query::Kind::Or;
        q->lhs = query(*b->lhs, vars);
        q->rhs = query(*b->rhs, vars);
        return q;
      }
      q->kind = Query::Kind::Test;
      q->pattern = pattern(term, &vars);
      return q;
    }
    if (const auto* u = term.as<Unary>(); u && u->op == UnaryOp::Not) {
      q->kind = Query::Kind::Not;
      q->lhs = query(*u->operand, vars);
      return q;
    }
    if (const auto* l = term.as<Literal>()) {
      if (l->functorKind == FunctorKind::True || l->functorKind == FunctorKind::False) {
        q->kind = l->functorKind == FunctorKind::True ? Query::Kind::True : Query::Kind::False;
        return q;
      }
      if (l->isInternalAction() && isPrint(l->functor)) {
        q->kind = Query::Kind::Print;
        q->pattern = pattern(l->args, &vars);
        return q;
      }
      if (analysis::searchedQuery(*l)) {
        q->kind = Query::Kind::Collect;
        q->library = findCompiledAction(l->functor);
        collected(*l, vars, q->lhs, q->pattern);
        return q;
      }
      if (const CompiledAction* action = analysis::libraryGoal(*l)) {
        q->kind = Query::Kind::Library;
        q->library = action;
        q->solutions = librarySolutions(*l);
        q->pattern = pattern(l->args, &vars);
        return q;
      }
      auto sig = signatureOf(*l);
      if (!sig) {
        unsupported(term.range, "this condition", "a query needs a known predicate");
        return q;
      }
      if (rules_.contains(*sig)) {
        if (l->hasAnnotations) unsupported(term.range, "an annotated rule query", "only beliefs carry annotations");
        q->kind = Query::Kind::Rule;
        q->pattern = {static_cast<std::uint32_t>(model_.pool.size()), 1};
        encodeGoal(term, vars, model_.pool);
        return q;
      }
      q->kind = Query::Kind::Belief;
      q->predicate = predicate(*sig);
      q->pattern = beliefArgs(*l, &vars, BeliefUse::Query);
      return q;
    }
    unsupported(term.range, "this condition", "a condition is a belief, a relation, or a combination with & | not");
    return q;
  }

  // .findall, .setof, .count: the query is searched as a context is; the
  // other arguments (the template, the result) are patterns one after another.
  void collected(const Literal& call, const Variables& vars, std::unique_ptr<Query>& searched, PatternRef& args) {
    std::size_t q = argumentAt(findCompiledAction(call.functor)->query, call.args.size());
    searched = query(*call.args[q], vars);
    args = {static_cast<std::uint32_t>(model_.pool.size()), 0};
    for (std::size_t k = 0; k < call.args.size(); ++k) {
      if (k == q) continue;
      encode(*call.args[k], &vars, model_.pool);
      args.count++;
    }
  }

  // The most solutions of an internal action used as a goal (the analysis
  // reported one it could not bound).
  std::uint32_t librarySolutions(const Literal& call) const {
    auto it = bounds_.librarySolutions.find(&call);
    return it == bounds_.librarySolutions.end() ? 1 : it->second;
  }

  // ------------------------------------------------------------ rules

  // Numbers every rule predicate first (bodies call each other), then
  // lowers the clauses, each rule's in belief-base order: a predicate that
  // can hold beliefs has its stored beliefs among them.
  void lowerRules() {
    const Agent& agent = program_.agent();
    for (const auto& [sig, candidates] : order_.candidates) {
      rules_.emplace(sig, static_cast<std::uint32_t>(model_.rules.size()));
      RuleModel rule{sig, 0, 0, kNone};
      if (auto it = predicates_.find(sig); it != predicates_.end()) {
        rule.predicate = static_cast<std::uint16_t>(it->second);
        const PredicateModel& p = model_.predicates[it->second];
        if (p.percept && p.groups > 0) {
          unsupported(agent.rules[candidates[1].index].range,
                      "initial beliefs after a rule for the percept '" + sig.str() + "'",
                      "a percept's beliefs come from the environment");
        }
      }
      model_.rules.push_back(rule);
    }
    for (RuleModel& rule : model_.rules) {
      rule.first = static_cast<std::uint16_t>(model_.clauses.size());
      for (const analysis::Candidate& c : order_.candidates.at(rule.signature)) {
        if (!c.stored) {
          model_.clauses.push_back(lowerClause(agent.rules[c.index], c.index));
        } else if (rule.predicate != kNone) {
          ClauseModel stored;
          stored.storedGroup = static_cast<unsigned>(c.index);
          model_.clauses.push_back(stored);
        }
      }
      rule.count = static_cast<std::uint16_t>(model_.clauses.size() - rule.first);
    }
  }

  ClauseModel lowerClause(const Rule& rule, std::size_t index) {
    // The clause's variables in the solver, with the rooms the analysis gave them.
    const analysis::FrameLayout& layout = bounds_.clauses.at(index);
    const Variables& vars = layout.variables;
    ClauseModel clause;
    clause.variables = layout.cells;
    const auto* head = rule.head->as<Literal>();
    if (head && head->hasAnnotations) unsupported(rule.range, "an annotated rule head", "annotations are not compiled yet");
    if (head) clause.head = pattern(head->args, &vars);
    clause.body = {static_cast<std::uint32_t>(model_.pool.size()), 1};
    if (rule.body) encodeGoal(*rule.body, vars, model_.pool);
    else model_.pool.push_back({kOp, 0, 1, kTrue});
    return clause;
  }

  // A query as the solver's goal pattern: connectives as kOp cells, a
  // belief literal as kBelief (value: the predicate), a rule call as kCall
  // (value: the rule), each followed by its arguments; relations as encode().
  void encodeGoal(const Term& term, const Variables& vars, std::vector<Cell>& out) {
    std::size_t at = out.size();
    auto finish = [&](std::uint8_t tag, std::uint8_t arity, std::uint32_t value) {
      std::size_t size = out.size() - at;
      if (size > 0xFFFF) unsupported(term.range, "a query this large", "a term has at most 65535 cells");
      out[at] = {tag, arity, static_cast<std::uint16_t>(size), value};
    };
    const auto* b = term.as<Binary>();
    if (b && (b->op == BinaryOp::And || b->op == BinaryOp::Or)) {
      out.push_back({});
      encodeGoal(*b->lhs, vars, out);
      encodeGoal(*b->rhs, vars, out);
      return finish(kOp, 2, b->op == BinaryOp::And ? kAnd : kOr);
    }
    if (const auto* u = term.as<Unary>(); u && u->op == UnaryOp::Not) {
      out.push_back({});
      encodeGoal(*u->operand, vars, out);
      return finish(kOp, 1, kNot);
    }
    const auto* l = term.as<Literal>();
    if (!l || b) return encode(term, &vars, out);
    if (l->functorKind == FunctorKind::True || l->functorKind == FunctorKind::False) {
      out.push_back({kOp, 0, 1, l->functorKind == FunctorKind::True ? kTrue : kFalse});
      return;
    }
    const CompiledAction* action = analysis::libraryGoal(*l);
    if (action || (l->isInternalAction() && isPrint(l->functor))) {
      // An internal action: the solver calls it (rt.h, aslc_agent_action).
      model_.actionSolutions[static_cast<std::uint32_t>(at)] = librarySolutions(*l);
      out.push_back({});
      for (const TermPtr& a : l->args) encode(*a, &vars, out);
      return finish(kAction, static_cast<std::uint8_t>(l->args.size()), action ? action->id() : kPrintGoalId);
    }
    if (l->hasAnnotations) unsupported(term.range, "an annotated belief query", "annotations are not compiled yet");
    auto sig = signatureOf(*l);
    if (!sig || l->args.size() > 255) {
      unsupported(term.range, "this condition", "a query needs a known predicate of at most 255 arguments");
      out.push_back({kOp, 0, 1, kFalse});
      return;
    }
    out.push_back({});
    for (const TermPtr& a : l->args) encode(*a, &vars, out);
    auto rule = rules_.find(*sig);
    if (rule != rules_.end()) return finish(kCall, static_cast<std::uint8_t>(l->args.size()), rule->second);
    finish(kBelief, static_cast<std::uint8_t>(l->args.size()), predicate(*sig));
  }

  // ------------------------------------------------------------ plans

  PlanModel lowerPlan(const Plan& plan, std::size_t index, const TriggerKey& key, std::uint16_t triggerId) {
    analysis::PlanCode code = analysis::compilePlan(plan, index, key, program_.groundArguments(), program_.interface());
    PlanModel m;
    m.trigger = triggerId;
    const analysis::FrameLayout& layout = bounds_.frames.at(index);
    Variables vars = layout.variables;
    firstUse_.clear();
    auto add = [&](const std::string& name, SourceRange range) { firstUse_.emplace(name, range.begin); };
    forEachVariable(*plan.trigger.literal, add);
    if (plan.context) forEachVariable(*plan.context, add);
    if (plan.body) forEachVariable(*plan.body, add);
    m.variables = layout.cells;
    m.atomic = analysis::isAtomic(plan);
    loops_ = analysis::forLoops(plan, layout, program_, bounds_.beliefs, bounds_.librarySolutions);
    for (const analysis::ForLoop& loop : loops_) m.loopCells += loop.cells();
    countCells_.clear();
    for (const Literal* count : analysis::countCalls(plan)) countCells_[count] = m.variables + m.loopCells++;
    if (!kindOf(key)) unsupported(plan.trigger.range, "this trigger", "the profile check rejects it");
    if (const auto* l = plan.trigger.literal->as<Literal>()) {
      bool belief = key.type == TriggerType::Belief;
      if (l->hasAnnotations && !belief) unsupported(plan.trigger.range, "an annotated goal trigger", "only beliefs carry annotations");
      m.triggerArgs = belief ? beliefArgs(*l, &vars, BeliefUse::Query) : pattern(l->args, &vars);
      if (belief && !l->annotations.empty()) m.annotatedPredicate = predicate(key.signature);
    }
    if (plan.context) m.context = query(*plan.context, vars);

    auto resolve = [&](std::size_t pc) {
      for (std::size_t hops = 0; pc < code.steps.size() && code.steps[pc].kind == StepKind::Jump; ++hops) {
        if (hops > code.steps.size()) break;
        pc = code.steps[pc].targets.front();
      }
      return static_cast<std::uint16_t>(pc);
    };
    for (std::size_t pc = 0; pc < code.steps.size(); ++pc) {
      const analysis::Step& step = code.steps[pc];
      StepModel s;
      s.kind = step.kind;
      s.range = step.range;
      s.next = resolve(pc + 1);
      s.tailCall = step.tailCall;
      if (step.kind == StepKind::Achieve && !step.tailCall) {
        auto depth = bounds_.goalDepths.find(step.event->signature);
        if (depth != bounds_.goalDepths.end()) s.depthLimit = static_cast<std::uint16_t>(depth->second);
      }
      lowerStep(step, s, vars, resolve);
      m.steps.push_back(std::move(s));
    }
    return m;
  }

  template <typename Resolve>
  void lowerStep(const analysis::Step& step, StepModel& s, const Variables& vars, Resolve& resolve) {
    const Formula& f = *step.formula;
    const auto* literal = f.term ? f.term->as<Literal>() : nullptr;
    // A search evaluates them where it reaches their goal (Query::counts).
    if (step.kind != StepKind::Branch && step.kind != StepKind::Test && f.term) addCounts(*f.term, s, vars);
    auto beliefTarget = [&]() {
      s.id = predicate(step.event->signature);
      s.args = beliefArgs(*literal, &vars, step.kind == StepKind::RemoveBelief ? BeliefUse::Remove : BeliefUse::Write);
      changedByBody_.insert(step.event->signature);
    };
    switch (step.kind) {
      case StepKind::Print:
        s.args = pattern(literal->args, &vars);
        return;
      case StepKind::Drop: s.id = step.drops; return;
      case StepKind::Fail:
      case StepKind::Halt:
      case StepKind::Jump: return;
      case StepKind::Action: {
        if (!literal) return;
        s.action = program_.action({literal->functor, literal->args.size()});
        if (!s.action) {
          unsupported(f.range, "action '" + literal->functor + "' without a declaration",
                      "compiled actions need their types: give an --interface or --board");
          return;
        }
        for (std::size_t k = 0; k < s.action->params.size(); ++k) {
          ValueType type = s.action->params[k];
          if (type == ValueType::Term) {
            unsupported(literal->args[k]->range, "an action argument of type 'term'", "terms cannot cross the C interface yet");
          } else if (s.action->isOutput(k) && type != ValueType::Int && type != ValueType::Float) {
            unsupported(literal->args[k]->range, "an 'out' parameter of type '" + std::string(spelling(type)) + "'",
                        "a name the C code returns would need a store of names made at run time; int and float are compiled");
          }
        }
        s.args = pattern(literal->args, &vars);
        return;
      }
      case StepKind::Constraint: s.args = pattern(*f.term, &vars); return;
      case StepKind::Library: {
        s.library = findCompiledAction(literal->functor);
        if (s.library->suspends) s.id = kNone;
        if (auto waited = waitedTrigger(*literal); waited && step.event) {
          // The event's trigger; the literal it must unify with, then the
          // timeout and the elapsed time, one pattern after another.
          s.id = trigger(*step.event);
          model_.triggers[s.id].waited = true;
          s.args = {static_cast<std::uint32_t>(model_.pool.size()), 0};
          for (std::size_t k = 0; k < literal->args.size(); ++k) {
            encode(k == 0 ? *waited->literal : *literal->args[k], &vars, model_.pool);
            s.args.count++;
          }
          return;
        }
        if (s.library->query < 0) {
          s.args = pattern(literal->args, &vars);
          return;
        }
        collected(*literal, vars, s.query, s.args);
        return;
      }
      case StepKind::Abolish: {
        const auto* pattern = literal->args[0]->as<Literal>();
        if (!step.event || !pattern) {
          unsupported(f.range, "'.abolish' of a variable", "goals and beliefs must name a fixed predicate so that the plan library can be analysed");
          return;
        }
        s.id = predicate(step.event->signature);
        s.args = beliefArgs(*pattern, &vars, BeliefUse::Query);
        changedByBody_.insert(step.event->signature);
        // Jason's events carry no annotations; a predicate that stores none
        // would give them its implied source.
        if (!model_.predicates[s.id].annotated) {
          for (std::size_t plan : program_.plansFor(*step.event)) {
            const auto* trigger = program_.agent().plans[plan].trigger.literal->as<Literal>();
            if (trigger && !trigger->annotations.empty()) {
              unsupported(f.range, "'.abolish' of '" + step.event->signature.str() + "', whose '-" + step.event->signature.name +
                                       "' plan reads annotations",
                          "Jason's .abolish events carry none, and this predicate's beliefs store none");
              break;
            }
          }
        }
        return;
      }
      case StepKind::Achieve:
      case StepKind::AchieveAsync:
        if (!literal || !step.event) return;
        if (literal->hasAnnotations) unsupported(f.range, "an annotated goal", "annotations are not compiled yet");
        s.id = trigger(*step.event);
        s.args = pattern(literal->args, &vars);
        addSite(step, s);
        return;
      case StepKind::Test:
        if (!literal) {
          unsupported(f.range, "this test goal", "a test goal is a belief query");
          return;
        }
        s.query = query(*f.term, vars);
        s.id = kNone;
        // Unanswered by the beliefs, it is posted to its +?g plans.
        if (step.event && !program_.plansFor(*step.event).empty()) {
          s.id = trigger(*step.event);
          s.args = pattern(literal->args, &vars);
          addSite(step, s);
        }
        return;
      case StepKind::AddBelief:
      case StepKind::RemoveBelief:
      case StepKind::ReplaceBelief:
        if (!literal || !step.event) return;
        beliefTarget();
        return;
      case StepKind::Branch: {
        const Term* condition = nullptr;
        for (const ConditionalBody& branch : f.branches) {
          if (f.kind != FormulaKind::If || (branch.range.begin == step.range.begin && branch.range.end == step.range.end)) {
            condition = branch.condition.get();
          }
        }
        if (!condition) return;
        s.query = query(*condition, vars);
        if (f.kind == FormulaKind::While) {
          std::set<std::uint32_t> local;
          forEachVariable(f, [&](const std::string& name, SourceRange) {
            if (firstUse_.at(name) >= f.range.begin) local.insert(vars.at(name).offset);
          });
          s.resetVars.assign(local.begin(), local.end());
        }
        if (f.kind == FormulaKind::For) {
          auto loop = std::find_if(loops_.begin(), loops_.end(), [&](const analysis::ForLoop& l) { return l.formula == &f; });
          if (loop == loops_.end()) return;
          LoopModel model{loop->offset, loop->capacity, {}, loop->solutionCells};
          for (const std::string& name : loop->stored) model.stored.push_back({vars.at(name).offset, vars.at(name).cells});
          for (const std::string& name : loop->locals) s.resetVars.push_back(vars.at(name).offset);
          s.loop = std::move(model);
        }
        s.onTrue = resolve(step.targets[0]);
        s.onFalse = resolve(step.targets[1]);
        return;
      }
    }
  }

  // The step's .count(Q) calls, taken before it runs: a variable of Q that
  // the rest of the formula binds first (`b(X) & .count(c(X)) > 0`) would
  // still be unbound then, where Jason counts under its binding.
  void addCounts(const Term& evaluated, StepModel& s, const Variables& vars) {
    auto uses = [](const Term& t) {
      std::map<std::string, unsigned> n;
      forEachVariable(t, [&](const std::string& name, SourceRange) { ++n[name]; });
      return n;
    };
    std::map<std::string, unsigned> all = uses(evaluated);
    for (const Literal* count : analysis::countCalls(evaluated)) {
      for (const auto& [name, n] : uses(*count)) {
        if (all.at(name) > n && firstUse_.at(name) >= evaluated.range.begin) {
          unsupported(count->range, "'.count' of a query that shares '" + name + "' with the rest of its formula",
                      "the count is taken before the formula runs, where '" + name + "' is not bound yet");
        }
      }
      s.counts.push_back({query(*count->args[0], vars), countCells_.at(count)});
    }
  }

  void addSite(const analysis::Step& step, StepModel& s) {
    if (!step.bindsBack) return;
    if (model_.sites.size() >= kNone) {
      unsupported(step.range, "more than 65534 goals that bind their caller's variables", "sites are 16-bit");
      return;
    }
    s.site = static_cast<std::uint16_t>(model_.sites.size());
    model_.sites.push_back(s.args);
  }

  // The runtime keeps these counts and indices in 16 bits (runtime/src/rt.h),
  // 0xFFFF meaning none: a program that needs more is not compiled (it
  // would be cut to 16 bits, silently).
  void checkRuntimeLimits() {
    const SourceRange whole{};
    auto check = [&](std::uint64_t n, const std::string& what) {
      if (n >= kNone) unsupported(whole, "more than 65534 " + what, "the runtime counts them in 16 bits");
    };
    check(model_.plans.size(), "plans");
    check(model_.triggers.size(), "triggers");
    check(model_.predicates.size(), "belief predicates");
    check(model_.atoms.size(), "atoms");
    check(model_.rules.size(), "rules");
    check(model_.clauses.size(), "rule clauses");
    check(model_.eventCapacity, "queued events");
    check(model_.intentionCapacity, "intentions");
    check(model_.stackCapacity, "frames on an intention's stack");
    std::uint64_t held = 0;
    for (const PredicateModel& p : model_.predicates) {
      check(p.capacity, "beliefs of '" + p.signature.str() + "'");
      check(p.cells, "cells in a belief of '" + p.signature.str() + "'");
      held += p.capacity;
    }
    check(held, "beliefs held at once");
    for (const PlanModel& p : model_.plans) check(p.steps.size(), "steps in one plan");
    check(model_.solver.cells, "cells of the rule solver");
    check(model_.solver.nodes, "goals of the rule solver");
    check(model_.solver.choices, "choice points of the rule solver");
  }

  // The storage the code needs must be what the analysis sized.
  void checkStorage() {
    unsigned variables = 0;
    for (const PlanModel& p : model_.plans) variables = std::max(variables, p.variables + p.loopCells);
    if (variables > model_.frameCells) {
      diags_.report(DiagId::CodegenFailed, {},
                    {"internal error: plans need " + std::to_string(variables) + " frame cells, the analysis sized " +
                     std::to_string(model_.frameCells)});
      ok_ = false;
    }
    if (ok_ && storageSizes(model_).total() != model_.ramBytes) {
      diags_.report(DiagId::CodegenFailed, {},
                    {"internal error: the storage takes " + std::to_string(storageSizes(model_).total()) +
                     " bytes, the analysis reported " + std::to_string(model_.ramBytes)});
      ok_ = false;
    }
  }

  const analysis::Program& program_;
  const analysis::Bounds& bounds_;
  DiagnosticEngine& diags_;
  AgentModel model_;
  bool ok_ = true;
  std::map<std::string, std::uint32_t> atoms_, strings_;
  std::map<TriggerKey, std::uint16_t> triggers_;
  std::map<Signature, std::uint32_t> predicates_;
  std::map<Signature, const analysis::BeliefBound*> beliefBounds_;  // the last bound of each signature
  std::map<Signature, std::uint32_t> rules_;  // rule predicates: their index in model_.rules
  analysis::BeliefOrder order_ = analysis::beliefOrder(program_.agent());
  std::map<std::string, std::uint32_t> firstUse_;  // the plan's variables: where each first occurs
  std::vector<analysis::ForLoop> loops_;           // the plan's `for` loops
  std::map<const Literal*, std::uint32_t> countCells_;  // the plan's .count(Q) calls: their frame cells
  std::map<Signature, unsigned> annotated_;        // predicates whose beliefs store annotations
  std::set<Signature> changedByBody_;              // predicates a plan body adds or removes
};

}  // namespace

std::optional<AgentModel> lowerAgent(const analysis::Program& program, const analysis::Bounds& bounds, std::string name,
                                     DiagnosticEngine& diags) {
  return Lowerer(program, bounds, diags).run(std::move(name));
}

std::vector<const InterfaceDecl*> actionsCalled(const AgentModel& model) {
  std::vector<const InterfaceDecl*> actions;
  for (const PlanModel& plan : model.plans) {
    for (const StepModel& step : plan.steps) {
      if (step.action && std::find(actions.begin(), actions.end(), step.action) == actions.end()) {
        actions.push_back(step.action);
      }
    }
  }
  return actions;
}

std::vector<const InterfaceDecl*> perceptsPolled(const AgentModel& model) {
  std::vector<const InterfaceDecl*> percepts;
  for (const PredicateModel& p : model.predicates) {
    if (p.percept) percepts.push_back(p.percept);
  }
  return percepts;
}

std::uint64_t StorageSizes::total() const {
  std::uint64_t sum = state + events + runQueue + intentions + solver + wakeTimes;
  for (std::uint64_t b : beliefs) sum += b;
  return sum;
}

StorageSizes storageSizes(const AgentModel& m) {
  // The analysis sizes the same structures from its bounds with the same
  // functions; checkStorage() compares the totals.
  using namespace analysis::storage;
  StorageSizes s;
  s.state = kStateBytes;
  s.events = m.eventCapacity * eventSlotBytes(m.eventCells);
  s.runQueue = runQueueBytes(m.intentionCapacity);
  s.intentions = m.intentionCapacity * intentionSlotBytes(m.stackCapacity, m.frameCells);
  s.solver = solverBytes(m.solver.cells, m.solver.nodes, m.solver.choices);
  s.wakeTimes = m.waits ? m.intentionCapacity * waitBytes(m.eventWaits) : 0;
  for (const PredicateModel& p : m.predicates) {
    s.beliefs.push_back(p.capacity ? kBeliefCountBytes + p.capacity * beliefSlotBytes(p.cells) + p.groups * kBeliefGroupBytes
                                   : 0);
  }
  return s;
}

}  // namespace aslc::codegen
