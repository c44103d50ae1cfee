#include "frontend/JasonRewrites.h"

#include <algorithm>
#include <memory>
#include <set>

#include "frontend/Signature.h"
#include "support/StableSort.h"

namespace aslc {

using namespace ast;

namespace {

// Whether `t` has a variable (`_` too) anywhere, annotations included.
bool hasVariables(const Term& t) {
  if (t.as<Variable>()) return true;
  auto any = [](const std::vector<TermPtr>& terms) {
    return std::any_of(terms.begin(), terms.end(), [](const TermPtr& x) { return hasVariables(*x); });
  };
  if (const auto* l = t.as<Literal>()) return l->functorKind == FunctorKind::Variable || any(l->args) || any(l->annotations);
  if (const auto* l = t.as<List>()) return any(l->elements) || (l->tail && hasVariables(*l->tail));
  if (const auto* b = t.as<Binary>()) return hasVariables(*b->lhs) || hasVariables(*b->rhs);
  if (const auto* u = t.as<Unary>()) return hasVariables(*u->operand);
  return false;
}

// Gives each `_` in `t` a name of its own, which no source can spell.
void nameAnonymous(Term& t, unsigned& count) {
  if (auto* v = t.as<Variable>()) {
    if (v->anonymous()) v->name = "_#" + std::to_string(++count);
  } else if (auto* l = t.as<Literal>()) {
    for (TermPtr& a : l->args) nameAnonymous(*a, count);
  } else if (auto* list = t.as<List>()) {
    for (TermPtr& e : list->elements) nameAnonymous(*e, count);
    if (list->tail) nameAnonymous(*list->tail, count);
  }
}

// Jason's `_` is a variable like any other: in the trigger of a +!g plan it
// takes the goal's argument, and the -!g event Jason builds from that
// trigger when the plan fails carries the value. aslc's `_` keeps nothing,
// so where a -!g plan could see it, each `_` of the trigger gets a name.
void nameFailureArguments(Agent& agent) {
  std::set<Signature> handled;
  for (const Plan& p : agent.plans) {
    auto sig = signatureOf(*p.trigger.literal);
    if (sig && p.trigger.op == TriggerOp::Remove && p.trigger.type == TriggerType::Achieve) handled.insert(*sig);
  }
  unsigned count = 0;
  for (Plan& p : agent.plans) {
    auto sig = signatureOf(*p.trigger.literal);
    bool achieve = p.trigger.op == TriggerOp::Add && p.trigger.type == TriggerType::Achieve;
    if (achieve && sig && handled.contains(*sig)) nameAnonymous(*p.trigger.literal, count);
  }
}

TermPtr trueLiteral(SourceRange range) {
  auto t = std::make_unique<Literal>(range);
  t->functorKind = FunctorKind::True;
  t->functor = "true";
  t->functorRange = range;
  return t;
}

// `.my_name(T)` as `T = name`, else null.
TermPtr myNameRelation(Literal& l, std::string_view name) {
  if (!l.isInternalAction() || l.functor != ".my_name" || l.arity() != 1 || l.hasAnnotations || l.strongNegation) return nullptr;
  auto atom = std::make_unique<Literal>(l.functorRange);
  atom->functor = std::string(name);
  atom->functorRange = l.functorRange;
  auto relation = std::make_unique<Binary>(l.range, BinaryOp::Unify, std::move(l.args[0]), std::move(atom));
  relation->opRange = l.functorRange;
  return relation;
}

// The formulas of a context or rule body: literals joined by & | not.
void rewriteInQuery(TermPtr& t, std::string_view name) {
  if (auto* l = t->as<Literal>()) {
    if (TermPtr relation = myNameRelation(*l, name)) t = std::move(relation);
  } else if (auto* b = t->as<Binary>()) {
    if (b->op == BinaryOp::And || b->op == BinaryOp::Or) {
      rewriteInQuery(b->lhs, name);
      rewriteInQuery(b->rhs, name);
    }
  } else if (auto* u = t->as<Unary>()) {
    if (u->op == UnaryOp::Not) rewriteInQuery(u->operand, name);
  }
}

// `.log(level, args...)` as the formula it is on Jason's console; left as
// it is when the level is no atom.
void lowerLog(Formula& f, Literal& l) {
  const auto* level = l.arity() > 0 ? l.args[0]->as<Literal>() : nullptr;
  if (!level || level->functorKind != FunctorKind::Atom || level->arity() > 0 || level->hasAnnotations ||
      level->strongNegation || level->nameSpace) {
    return;
  }
  if (level->functor == "fine" || level->functor == "finer" || level->functor == "finest") {
    f.kind = FormulaKind::Constraint;
    f.term = std::make_unique<Binary>(l.range, BinaryOp::Equal, trueLiteral(l.range), trueLiteral(l.range));
    return;
  }
  l.functor = ".print";
  l.args.erase(l.args.begin());
}

// Every goal event is the agent's own (it receives no messages), and
// Jason annotates it `source(self)`; a -!g event keeps the failed goal's
// annotations. A goal trigger's annotations are matched as a subset of
// those: where each is `source(X)`, that is the relation
// `source(X) = source(self)` before the plan's context (the trigger
// unifies first). Other annotations stay for the profile check.
void sourceOfGoals(Plan& p) {
  auto* trigger = p.trigger.literal->as<Literal>();
  if (p.trigger.type == TriggerType::Belief || !trigger || !trigger->hasAnnotations || trigger->annotationsTail) return;
  auto isSource = [](const TermPtr& a) {
    const auto* l = a->as<Literal>();
    return l && l->functorKind == FunctorKind::Atom && l->functor == "source" && l->arity() == 1 && !l->hasAnnotations &&
           !l->strongNegation && !l->nameSpace;
  };
  if (!std::all_of(trigger->annotations.begin(), trigger->annotations.end(), isSource)) return;
  TermPtr test;
  for (TermPtr& annotation : trigger->annotations) {
    SourceRange at = annotation->range;
    auto self = std::make_unique<Literal>(at);
    self->functor = "self";
    self->functorRange = at;
    auto source = std::make_unique<Literal>(at);
    source->functor = "source";
    source->functorRange = at;
    source->args.push_back(std::move(self));
    auto relation = std::make_unique<Binary>(at, BinaryOp::Unify, std::move(annotation), std::move(source));
    relation->opRange = at;
    test = test ? std::make_unique<Binary>(at, BinaryOp::And, std::move(test), std::move(relation)) : std::move(relation);
  }
  trigger->annotations.clear();
  trigger->hasAnnotations = false;
  if (!test) return;  // `+!g[]`: no annotation to match
  if (p.context) {
    SourceRange whole = test->range.to(p.context->range);
    p.context = std::make_unique<Binary>(whole, BinaryOp::And, std::move(test), std::move(p.context));
  } else {
    p.context = std::move(test);
  }
}

// Jason's parser drops a plan body's first formula when it is `true`
// (`+!g <- true.` has an empty body); a later `true` stays, an action.
void dropLeadingTrue(Plan& p) {
  if (!p.body || p.body->formulas.empty()) return;
  const Formula& first = p.body->formulas.front();
  const auto* l = first.kind == FormulaKind::Action && first.term ? first.term->as<Literal>() : nullptr;
  if (l && l->functorKind == FunctorKind::True && l->args.empty() && !l->hasAnnotations) {
    p.body->formulas.erase(p.body->formulas.begin());
  }
}

void rewriteInBody(Body& body, std::string_view name) {
  for (Formula& f : body.formulas) {
    if (f.kind == FormulaKind::Action && f.term) {
      if (auto* l = f.term->as<Literal>()) {
        if (TermPtr relation = myNameRelation(*l, name)) {
          f.kind = FormulaKind::Constraint;
          f.term = std::move(relation);
        } else if (l->isInternalAction() && l->functor == ".log" && !l->hasAnnotations) {
          lowerLog(f, *l);
        }
      }
    }
    for (ConditionalBody& branch : f.branches) {
      if (branch.condition) rewriteInQuery(branch.condition, name);
      rewriteInBody(branch.body, name);
    }
    if (f.elseBody) rewriteInBody(*f.elseBody, name);
    if (!f.operands.empty()) {
      Body operands{f.range, std::move(f.operands)};
      rewriteInBody(operands, name);
      f.operands = std::move(operands.formulas);
    }
  }
}

}  // namespace

void rewriteSimpleActions(Agent& agent, std::string_view name) {
  for (Plan& p : agent.plans) {
    dropLeadingTrue(p);
    sourceOfGoals(p);
    if (p.context) rewriteInQuery(p.context, name);
    if (p.body) rewriteInBody(*p.body, name);
  }
  for (Rule& r : agent.rules) {
    if (r.body) rewriteInQuery(r.body, name);
  }
}

void applyJasonRewrites(Agent& agent) {
  nameFailureArguments(agent);
  auto open = stablePartition(agent.beliefs, [](const Belief& b) { return !hasVariables(*b.literal); });
  if (open == agent.beliefs.end()) return;
  for (auto it = open; it != agent.beliefs.end(); ++it) {
    agent.rules.push_back({it->range, it->order, std::move(it->literal), trueLiteral(it->range), true});
  }
  agent.beliefs.erase(open, agent.beliefs.end());
  stableSort(agent.rules, [](const Rule& a, const Rule& b) { return a.order < b.order; });
}

}  // namespace aslc
