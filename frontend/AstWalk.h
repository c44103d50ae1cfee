// Small walkers over the AST, shared by the passes that only need to see
// every variable or every formula.
#pragma once

#include <functional>

#include "frontend/Ast.h"

namespace aslc::ast {

template <typename Fn>
void forEachVariable(const Body& body, Fn&& fn);

// Calls `fn(name, range)` for every named variable in `term`, left to right
// (`_` is skipped). Of plan and body terms, which the profile rejects but
// as the event of a `.wait`, the trigger and the formulas.
template <typename Fn>
void forEachVariable(const Term& term, Fn&& fn) {
  if (const auto* v = term.as<Variable>()) {
    if (!v->anonymous()) fn(v->name, v->range);
  } else if (const auto* l = term.as<Literal>()) {
    if (l->functorKind == FunctorKind::Variable && l->functor != "_") fn(l->functor, l->functorRange);
    for (const TermPtr& a : l->args) forEachVariable(*a, fn);
    for (const TermPtr& a : l->annotations) forEachVariable(*a, fn);
  } else if (const auto* list = term.as<List>()) {
    for (const TermPtr& e : list->elements) forEachVariable(*e, fn);
    if (list->tail) forEachVariable(*list->tail, fn);
  } else if (const auto* b = term.as<Binary>()) {
    forEachVariable(*b->lhs, fn);
    forEachVariable(*b->rhs, fn);
  } else if (const auto* u = term.as<Unary>()) {
    forEachVariable(*u->operand, fn);
  } else if (const auto* plan = term.as<PlanTerm>()) {
    if (plan->plan.trigger.literal) forEachVariable(*plan->plan.trigger.literal, fn);
    if (plan->plan.context) forEachVariable(*plan->plan.context, fn);
    if (plan->plan.body) forEachVariable(*plan->plan.body, fn);
  } else if (const auto* body = term.as<BodyTerm>()) {
    forEachVariable(body->body, fn);
  }
}

template <typename Fn>
void forEachVariable(const Formula& f, Fn&& fn) {
  if (f.term) forEachVariable(*f.term, fn);
  for (const ConditionalBody& branch : f.branches) {
    forEachVariable(*branch.condition, fn);
    forEachVariable(branch.body, fn);
  }
  if (f.elseBody) forEachVariable(*f.elseBody, fn);
  for (const Formula& operand : f.operands) forEachVariable(operand, fn);
}

template <typename Fn>
void forEachVariable(const Body& body, Fn&& fn) {
  for (const Formula& f : body.formulas) forEachVariable(f, fn);
}

// Visits every formula of a body, nested bodies included, in source order.
void forEachFormula(const Body& body, const std::function<void(const Formula&)>& visit);

}  // namespace aslc::ast
