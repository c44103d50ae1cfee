#include "frontend/AstBuilder.h"

#include <cerrno>
#include <cfloat>
#include <cstdlib>
#include <map>

namespace aslc::frontend {

using namespace aslc::ast;
using L = aslc_antlr::AgentSpeakParser;

AstBuilder::AstBuilder(const SourceManager& sources, FileId file, DiagnosticEngine& diags)
    : sources_(sources), file_(file), contents_(sources.contents(file)), diags_(diags) {}

SourceRange AstBuilder::range(antlr4::Token* token) const {
  auto begin = static_cast<std::uint32_t>(token->getStartIndex());
  if (token->getType() == antlr4::Token::EOF) return SourceRange::point(file_, begin);
  return {file_, begin, static_cast<std::uint32_t>(token->getStopIndex() + 1)};
}

SourceRange AstBuilder::range(antlr4::ParserRuleContext* ctx) const {
  SourceRange begin = range(ctx->getStart());
  antlr4::Token* stop = ctx->getStop();
  if (!stop || stop->getTokenIndex() < ctx->getStart()->getTokenIndex()) return SourceRange::point(file_, begin.begin);
  return begin.to(range(stop));
}

std::string_view AstBuilder::text(antlr4::Token* token) const {
  SourceRange r = range(token);
  return contents_.substr(r.begin, r.end - r.begin);
}

void AstBuilder::enter(unsigned extra) {
  depth_ += extra;
  if (depth_ > kMaxAstDepth) throw Abandon{DiagId::NestingTooDeep, std::to_string(kMaxAstDepth)};
}

void AstBuilder::checkChain(std::size_t length) {
  if (length > kMaxChainLength) throw Abandon{DiagId::ExpressionTooLong, std::to_string(kMaxChainLength)};
}

// ------------------------------------------------------------------ items

void AstBuilder::addItem(P::ItemContext* item, Agent& agent) {
  depth_ = 0;
  std::uint32_t order = nextOrder_++;
  try {
    if (auto* d = item->directive()) {
      agent.directives.push_back(directive(d));
      agent.directives.back().order = order;
    } else if (auto* g = item->initialGoal()) {
      agent.initialGoals.push_back({range(g), order, literalTerm(g->literal())});
    } else if (auto* p = item->plan()) {
      agent.plans.push_back(plan(p));
      agent.plans.back().order = order;
    } else if (auto* b = item->beliefOrRule()) {
      if (b->RULE_ARROW()) {
        agent.rules.push_back({range(b), order, literalTerm(b->literal()), logExpr(b->logExpr())});
      } else {
        agent.beliefs.push_back({range(b), order, literalTerm(b->literal())});
      }
    }
  } catch (const Abandon& abandon) {
    diags_.report(abandon.id, range(item->getStart()), {abandon.limit});
  }
}

Directive AstBuilder::directive(P::DirectiveContext* ctx) {
  Directive d;
  d.range = range(ctx);
  if (auto* begin = dynamic_cast<P::BeginDirectiveContext*>(ctx)) {
    d.kind = DirectiveKind::Begin;
    d.literal = literalTerm(begin->literal());
  } else if (dynamic_cast<P::EndDirectiveContext*>(ctx)) {
    d.kind = DirectiveKind::End;
  } else {
    d.literal = literalTerm(static_cast<P::SimpleDirectiveContext*>(ctx)->literal());
  }
  return d;
}

void AstBuilder::finish(Agent& agent) {
  std::vector<const Directive*> open;
  for (const Directive& d : agent.directives) {
    if (d.kind == DirectiveKind::Begin) {
      open.push_back(&d);
    } else if (d.kind == DirectiveKind::End) {
      if (open.empty()) {
        diags_.report(DiagId::UnmatchedEnd, d.range);
      } else {
        open.pop_back();
      }
    }
  }
  for (const Directive* d : open) {
    std::string name(sources_.text(d->literal->range));
    diags_.report(DiagId::UnmatchedBegin, d->range, {name});
  }

  std::map<std::string, const Plan*, std::less<>> labels;
  for (const Plan& p : agent.plans) {
    if (!p.label || p.label->functorKind == FunctorKind::Variable || p.label->functor.empty()) continue;
    auto [it, inserted] = labels.emplace(p.label->functor, &p);
    if (!inserted) {
      diags_.report(DiagId::DuplicateLabel, p.label->functorRange, {p.label->functor})
          .note(it->second->label->functorRange, "first used here");
    }
  }
}

// ------------------------------------------------------------------ plans

Plan AstBuilder::plan(P::PlanContext* ctx) {
  enter();
  Plan p;
  p.range = range(ctx);
  if (ctx->label) p.label = label(ctx->label);
  p.trigger = trigger(ctx->trigger());
  if (auto* c = ctx->planContext()) p.context = logExpr(c->logExpr());
  if (ctx->goalCondition) p.goalCondition = logExpr(ctx->goalCondition);
  if (auto* b = ctx->body()) p.body = body(b);
  if (auto* subs = ctx->subPlans()) {
    for (auto* sub : subs->plan()) p.subPlans.push_back(plan(sub));
  }
  leave();
  return p;
}

std::unique_ptr<Literal> AstBuilder::label(P::PlanLabelContext* ctx) {
  if (auto* l = ctx->literal()) return literal(l);
  // `@[atomic]`: annotations without a name.
  auto lit = std::make_unique<Literal>(range(ctx));
  lit->functorRange = SourceRange::point(file_, lit->range.begin);
  annotations(ctx->annotations(), *lit);
  return lit;
}

Trigger AstBuilder::trigger(P::TriggerContext* ctx) {
  Trigger t;
  t.range = range(ctx);
  switch (ctx->op->getType()) {
    case L::MINUS: t.op = TriggerOp::Remove; break;
    case L::CARET: t.op = TriggerOp::GoalState; break;
    default: t.op = TriggerOp::Add; break;
  }
  if (ctx->kind) t.type = ctx->kind->getType() == L::BANG ? TriggerType::Achieve : TriggerType::Test;
  t.literal = literalTerm(ctx->literal());
  return t;
}

Body AstBuilder::body(P::BodyContext* ctx) {
  Body b;
  b.range = range(ctx);
  for (auto* segment : ctx->segment()) {
    for (auto* control : segment->controlFormula()) b.formulas.push_back(controlFormula(control));
    if (auto* f = segment->formula()) b.formulas.push_back(formula(f));
  }
  inlineSequences(b);
  return b;
}

// A parenthesised body `( f1; f2 )` outside a fork runs as part of the
// body it stands in, as in Jason (which splices it in when it gets there).
void AstBuilder::inlineSequences(Body& b) {
  for (std::size_t i = 0; i < b.formulas.size(); ++i) {
    if (b.formulas[i].kind != FormulaKind::Sequence) continue;
    std::vector<Formula> inner = std::move(b.formulas[i].operands);
    b.formulas.erase(b.formulas.begin() + static_cast<std::ptrdiff_t>(i));
    b.formulas.insert(b.formulas.begin() + static_cast<std::ptrdiff_t>(i), std::make_move_iterator(inner.begin()),
                      std::make_move_iterator(inner.end()));
    i += inner.size() - 1;
  }
}

ConditionalBody AstBuilder::conditional(antlr4::ParserRuleContext* whole, P::LogExprContext* cond,
                                        P::BlockContext* block) {
  ConditionalBody c;
  c.range = range(whole);
  c.condition = logExpr(cond);
  if (auto* b = block->body()) c.body = body(b);
  c.body.range = range(block);  // braces included, also for an empty block
  return c;
}

Formula AstBuilder::controlFormula(P::ControlFormulaContext* ctx) {
  enter();
  Formula f;
  f.range = range(ctx);
  if (auto* i = dynamic_cast<P::IfFormulaContext*>(ctx)) {
    f.kind = FormulaKind::If;
    // The first branch runs from `if` to its block's '}'.
    ConditionalBody first = conditional(i, i->logExpr(), i->block());
    first.range = range(i->IF()).to(range(i->block()));
    f.branches.push_back(std::move(first));
    for (auto* elif : i->elifBranch()) f.branches.push_back(conditional(elif, elif->logExpr(), elif->block()));
    if (auto* e = i->elseBranch()) {
      Body elseBody;
      if (auto* b = e->block()->body()) elseBody = body(b);
      elseBody.range = range(e->block());
      f.elseBody = std::move(elseBody);
    }
  } else if (auto* w = dynamic_cast<P::WhileFormulaContext*>(ctx)) {
    f.kind = FormulaKind::While;
    f.branches.push_back(conditional(w, w->logExpr(), w->block()));
  } else {
    auto* loop = static_cast<P::ForFormulaContext*>(ctx);
    f.kind = FormulaKind::For;
    f.branches.push_back(conditional(loop, loop->logExpr(), loop->block()));
  }
  leave();
  return f;
}

// `f1 op f2 op ...` is one fork with every operand, as Jason's `.fork`.
template <typename Operand, typename Build>
Formula AstBuilder::fork(FormulaKind kind, const std::vector<Operand*>& operands, Build build) {
  if (operands.size() == 1) return build(operands[0]);
  checkChain(operands.size());
  Formula f;
  f.kind = kind;
  for (auto* operand : operands) f.operands.push_back(build(operand));
  f.range = f.operands.front().range.to(f.operands.back().range);
  return f;
}

Formula AstBuilder::formula(P::FormulaContext* ctx) {
  return fork(FormulaKind::ForkAny, ctx->forkAll(), [&](P::ForkAllContext* all) {
    return fork(FormulaKind::ForkAll, all->simpleFormula(), [&](P::SimpleFormulaContext* s) { return simpleFormula(s); });
  });
}

Formula AstBuilder::simpleFormula(P::SimpleFormulaContext* ctx) {
  enter();
  Formula f;
  f.range = range(ctx);
  if (auto* g = dynamic_cast<P::GoalFormulaContext*>(ctx)) {
    f.kind = g->op->getType() == L::BANG ? FormulaKind::Achieve : FormulaKind::AchieveAsync;
    f.term = literalTerm(g->literal());
  } else if (auto* add = dynamic_cast<P::AddBeliefVariantFormulaContext*>(ctx)) {
    switch (add->op2->getType()) {
      case L::PLUS: f.kind = FormulaKind::AddBeliefNewFocus; break;
      case L::LT: f.kind = FormulaKind::AddBeliefFront; break;
      default: f.kind = FormulaKind::AddBeliefEnd; break;
    }
    f.term = logExpr(add->logExpr());
    beliefOperand(f);
  } else if (auto* remove = dynamic_cast<P::RemoveBeliefVariantFormulaContext*>(ctx)) {
    f.kind = remove->op2->getType() == L::PLUS ? FormulaKind::ReplaceBelief : FormulaKind::RemoveBeliefNewFocus;
    f.term = logExpr(remove->logExpr());
    beliefOperand(f);
  } else if (auto* prefixed = dynamic_cast<P::PrefixedFormulaContext*>(ctx)) {
    f.term = logExpr(prefixed->logExpr());
    if (prefixed->op->getType() == L::QUESTION) {
      f.kind = FormulaKind::Test;
      if (const auto* l = f.term->as<Literal>(); l && l->isInternalAction()) {
        diags_.report(DiagId::InvalidBodyFormula, f.range, {"'?' cannot take an internal action"});
      }
    } else {
      f.kind = prefixed->op->getType() == L::PLUS ? FormulaKind::AddBelief : FormulaKind::RemoveBelief;
      beliefOperand(f);
    }
  } else if (auto* b = dynamic_cast<P::BodyFormulaContext*>(ctx)) {
    if (startsWithSequence(b->body())) {
      // Jason's parser makes this one step whose term is the body, which its
      // reasoning cycle then runs as an environment action.
      f.kind = FormulaKind::Action;
      Body content = body(b->body());
      content.range = range(b);
      f.term = std::make_unique<BodyTerm>(range(b), std::move(content));
    } else {
      f.kind = FormulaKind::Sequence;
      f.operands = std::move(body(b->body()).formulas);
    }
  } else {
    f.term = logExpr(static_cast<P::ExpressionFormulaContext*>(ctx)->logExpr());
    // Jason's body_formula: a relation is a constraint, anything else but a
    // number or a string is one step its reasoning cycle runs as an action.
    const auto* relation = f.term->as<Binary>();
    f.kind = relation && isRelation(relation->op) ? FormulaKind::Constraint : FormulaKind::Action;
    if (f.term->kind == TermKind::Number || f.term->kind == TermKind::String) {
      diags_.report(DiagId::InvalidBodyFormula, f.range,
                    {"'" + std::string(sources_.text(f.term->range)) + "' is not a body formula"});
    }
  }
  leave();
  return f;
}

bool AstBuilder::startsWithSequence(P::BodyContext* ctx) {
  auto* first = ctx->segment(0);
  if (!first->controlFormula().empty()) return false;
  auto* f = first->formula();
  return f->forkAll().size() == 1 && f->forkAll(0)->simpleFormula().size() == 1 &&
         dynamic_cast<P::BodyFormulaContext*>(f->forkAll(0)->simpleFormula(0)) != nullptr;
}

// After `+`, `-`, `-+`, `++`, `--`, `+<`, `+>`: a plan term makes `+`, `+<`
// and `+>` Jason's .add_plan and `-` its .remove_plan; an internal action is
// an error, as in Jason's body_formula. (Other expressions parse, as in
// Jason; the profile check rejects them.)
void AstBuilder::beliefOperand(Formula& f) {
  const Term& t = *f.term;
  // A whole plan, not a trigger alone (`+{ +!g }` adds a trigger term, as
  // Jason's body_formula has it).
  const auto* p = t.as<PlanTerm>();
  bool wholePlan = p && (p->plan.label || p->plan.context || p->plan.body);
  if (wholePlan) {
    switch (f.kind) {
      case FormulaKind::AddBelief: case FormulaKind::AddBeliefFront: case FormulaKind::AddBeliefEnd:
        f.kind = FormulaKind::AddPlan;
        return;
      case FormulaKind::RemoveBelief: f.kind = FormulaKind::RemovePlan; return;
      default: break;
    }
  }
  const auto* l = t.as<Literal>();
  if (l && l->isInternalAction()) {
    diags_.report(DiagId::InvalidBodyFormula, f.range,
                  {std::string("'") + spelling(f.kind) + "' cannot take an internal action"});
  }
}

// ------------------------------------------------------------------ expressions

// Folds `operands[0] op operands[1] op ...` to the left; the chain counts
// as deep as it is long.
template <typename Operand, typename Build, typename OpAt>
TermPtr AstBuilder::chain(const std::vector<Operand*>& operands, Build build, OpAt opAt) {
  checkChain(operands.size());
  auto length = static_cast<unsigned>(operands.size());
  enter(length);
  TermPtr result = build(operands[0]);
  for (std::size_t i = 1; i < operands.size(); ++i) {
    TermPtr rhs = build(operands[i]);
    SourceRange r = result->range.to(rhs->range);
    result = std::make_unique<Binary>(r, opAt(i - 1), std::move(result), std::move(rhs));
  }
  leave(length);
  return result;
}

TermPtr AstBuilder::logExpr(P::LogExprContext* ctx) {
  return chain(ctx->logTerm(), [&](auto* c) { return logTerm(c); }, [](std::size_t) { return BinaryOp::Or; });
}

TermPtr AstBuilder::logTerm(P::LogTermContext* ctx) {
  return chain(ctx->logFactor(), [&](auto* c) { return logFactor(c); }, [](std::size_t) { return BinaryOp::And; });
}

TermPtr AstBuilder::logFactor(P::LogFactorContext* ctx) {
  if (auto* n = dynamic_cast<P::NotExprContext*>(ctx)) {
    enter();
    TermPtr operand = logFactor(n->logFactor());
    leave();
    return std::make_unique<Unary>(range(n), UnaryOp::Not, std::move(operand));
  }
  return relExpr(static_cast<P::RelationExprContext*>(ctx)->relExpr());
}

TermPtr AstBuilder::relExpr(P::RelExprContext* ctx) {
  auto sides = ctx->arithExpr();
  if (sides.size() == 1) return arithExpr(sides[0]);
  BinaryOp op;
  switch (ctx->op->getType()) {
    case L::LT: op = BinaryOp::Less; break;
    case L::LE: op = BinaryOp::LessEqual; break;
    case L::GT: op = BinaryOp::Greater; break;
    case L::GE: op = BinaryOp::GreaterEqual; break;
    case L::EQ: op = BinaryOp::Equal; break;
    case L::NE: op = BinaryOp::NotEqual; break;
    case L::UNIV: op = BinaryOp::Univ; break;
    default: op = BinaryOp::Unify; break;
  }
  enter();
  auto b = std::make_unique<Binary>(range(ctx), op, arithExpr(sides[0]), arithExpr(sides[1]));
  leave();
  b->opRange = range(ctx->op);
  return b;
}

TermPtr AstBuilder::arithExpr(P::ArithExprContext* ctx) {
  auto ops = ctx->addOp();
  return chain(ctx->arithTerm(), [&](auto* c) { return arithTerm(c); },
               [&](std::size_t i) { return ops[i]->PLUS() ? BinaryOp::Add : BinaryOp::Subtract; });
}

TermPtr AstBuilder::arithTerm(P::ArithTermContext* ctx) {
  auto ops = ctx->mulOp();
  return chain(ctx->arithFactor(), [&](auto* c) { return arithFactor(c); }, [&](std::size_t i) {
    if (ops[i]->STAR()) return BinaryOp::Multiply;
    if (ops[i]->SLASH()) return BinaryOp::Divide;
    if (ops[i]->DIV()) return BinaryOp::IntDivide;
    return BinaryOp::Modulo;
  });
}

TermPtr AstBuilder::arithFactor(P::ArithFactorContext* ctx) {
  enter();
  TermPtr base = arithSimple(ctx->arithSimple());
  TermPtr result;
  if (auto* exponent = ctx->arithFactor()) {
    result = std::make_unique<Binary>(range(ctx), BinaryOp::Power, std::move(base), arithFactor(exponent));
  } else {
    result = std::move(base);
  }
  leave();
  return result;
}

TermPtr AstBuilder::arithSimple(P::ArithSimpleContext* ctx) {
  enter();
  TermPtr result;
  if (auto* n = dynamic_cast<P::NumberExprContext*>(ctx)) {
    result = number(n->NUMBER()->getSymbol());
  } else if (auto* s = dynamic_cast<P::StringExprContext*>(ctx)) {
    result = std::make_unique<String>(range(s), stringValue(s->STRING()->getSymbol()));
  } else if (auto* sign = dynamic_cast<P::SignExprContext*>(ctx)) {
    UnaryOp op = sign->op->getType() == L::MINUS ? UnaryOp::Negate : UnaryOp::Plus;
    auto* literal = dynamic_cast<P::NumberExprContext*>(sign->arithSimple());
    if (op == UnaryOp::Negate && literal) {
      // `-2147483648` is a number, not the negation of one out of range.
      result = number(literal->NUMBER()->getSymbol(), true);
      result->range = range(sign);
    } else {
      result = std::make_unique<Unary>(range(sign), op, arithSimple(sign->arithSimple()));
    }
  } else if (auto* paren = dynamic_cast<P::ParenExprContext*>(ctx)) {
    result = logExpr(paren->logExpr());
    result->range = range(paren);  // the parentheses belong to the expression
  } else if (auto* l = dynamic_cast<P::ListExprContext*>(ctx)) {
    result = list(l->list());
  } else if (auto* p = dynamic_cast<P::PlanTermExprContext*>(ctx)) {
    result = planTerm(p->planTerm());
  } else {
    result = literalTerm(static_cast<P::LiteralExprContext*>(ctx)->literal());
  }
  leave();
  return result;
}

TermPtr AstBuilder::number(antlr4::Token* token, bool negated) {
  std::string spelling(text(token));
  bool isInteger = spelling.find_first_of(".eE") == std::string::npos;
  errno = 0;
  double value = std::strtod(spelling.c_str(), nullptr);
  // The embedded profile has 32-bit integers and 32-bit floats.
  double intMax = negated ? 2147483648.0 : 2147483647.0;
  bool outOfRange = isInteger ? value > intMax : (errno == ERANGE && value != 0.0) || value > FLT_MAX;
  if (negated) value = -value;
  if (outOfRange) {
    diags_.report(DiagId::NumberOutOfRange, range(token), {(negated ? "-" : "") + spelling})
        .note({}, isInteger ? "integers are 32-bit signed in the embedded profile"
                            : "floats are 32-bit in the embedded profile");
  }
  return std::make_unique<Number>(range(token), value, isInteger);
}

TermPtr AstBuilder::list(P::ListContext* ctx) {
  enter();
  auto l = std::make_unique<List>(range(ctx));
  auto elements = ctx->listElement();
  checkChain(elements.size());
  for (auto* e : elements) l->elements.push_back(arithExpr(e->arithExpr()));
  if (auto* tail = ctx->tail) {
    if (auto* v = tail->variable()) {
      l->tail = std::make_unique<Variable>(range(v), std::string(text(v->getStart())));
    } else {
      l->tail = list(tail->list());
    }
  }
  leave();
  return l;
}

TermPtr AstBuilder::planTerm(P::PlanTermContext* ctx) {
  enter();
  TermPtr result;
  if (auto* p = dynamic_cast<P::PlanTermPlanContext*>(ctx)) {
    Plan plan;
    plan.range = range(p);
    if (p->label) plan.label = label(p->label);
    plan.trigger = trigger(p->trigger());
    if (auto* c = p->planContext()) plan.context = logExpr(c->logExpr());
    if (auto* b = p->body()) plan.body = body(b);
    bool bare = !plan.label && !plan.context && !plan.body;
    if (bare && plan.trigger.type == TriggerType::Belief && plan.trigger.op != TriggerOp::GoalState) {
      // `{ +b }` is the body `+b`, as Jason reads it (a trigger only with `!` or `?`).
      Formula f;
      f.kind = plan.trigger.op == TriggerOp::Add ? FormulaKind::AddBelief : FormulaKind::RemoveBelief;
      f.range = plan.trigger.range;
      f.term = std::move(plan.trigger.literal);
      Body content;
      content.range = range(p);
      content.formulas.push_back(std::move(f));
      result = std::make_unique<BodyTerm>(range(p), std::move(content));
    } else {
      result = std::make_unique<PlanTerm>(range(p), std::move(plan));
    }
  } else if (auto* r = dynamic_cast<P::PlanTermRuleContext*>(ctx)) {
    result = std::make_unique<RuleTerm>(range(r), literalTerm(r->head), logExpr(r->logExpr()));
  } else {
    auto* b = static_cast<P::PlanTermBodyContext*>(ctx);
    Body content;
    if (b->body()) content = body(b->body());
    content.range = range(b);  // braces included, as for blocks
    result = std::make_unique<BodyTerm>(range(b), std::move(content));
  }
  leave();
  return result;
}

// ------------------------------------------------------------------ literals

TermPtr AstBuilder::literalTerm(P::LiteralContext* ctx) {
  if (auto* v = dynamic_cast<P::VarLiteralContext*>(ctx)) {
    if (!v->neg && !v->namespacePrefix() && !v->annotations()) {
      return std::make_unique<Variable>(range(v), std::string(text(v->getStart())));
    }
  }
  return literal(ctx);
}

std::unique_ptr<Literal> AstBuilder::literal(P::LiteralContext* ctx) {
  enter();
  auto lit = std::make_unique<Literal>(range(ctx));
  auto setNamespace = [&](P::NamespacePrefixContext* ns) {
    if (!ns) return;
    lit->namespaceRange = range(ns);
    lit->namespaceIsVariable = ns->variable() != nullptr;
    lit->nameSpace = ns->ATOM() ? std::string(text(ns->ATOM()->getSymbol()))
                     : ns->variable() ? std::string(text(ns->variable()->getStart()))
                                      : std::string();
  };
  if (dynamic_cast<P::TrueLiteralContext*>(ctx)) {
    lit->functorKind = FunctorKind::True;
    lit->functor = "true";
    lit->functorRange = lit->range;
  } else if (dynamic_cast<P::FalseLiteralContext*>(ctx)) {
    lit->functorKind = FunctorKind::False;
    lit->functor = "false";
    lit->functorRange = lit->range;
  } else if (auto* v = dynamic_cast<P::VarLiteralContext*>(ctx)) {
    lit->strongNegation = v->neg != nullptr;
    setNamespace(v->namespacePrefix());
    lit->functorKind = FunctorKind::Variable;
    lit->functor = text(v->variable()->getStart());
    lit->functorRange = range(v->variable());
    annotations(v->annotations(), *lit);
  } else {
    auto* s = static_cast<P::StructLiteralContext*>(ctx);
    lit->strongNegation = s->neg != nullptr;
    setNamespace(s->namespacePrefix());
    antlr4::Token* functor = s->functor()->getStart();
    lit->functorRange = range(functor);
    // A quoted atom keeps its quotes, as in Jason: 'a' and a are two atoms.
    lit->functorKind = functor->getType() == L::QUOTED_ATOM ? FunctorKind::QuotedAtom : FunctorKind::Atom;
    lit->functor = text(functor);
    if (auto* terms = s->terms()) {
      auto args = terms->term();
      checkChain(args.size());
      for (auto* t : args) lit->args.push_back(logExpr(t->logExpr()));
    }
    annotations(s->annotations(), *lit);
  }
  leave();
  return lit;
}

void AstBuilder::annotations(P::AnnotationsContext* ctx, Literal& into) {
  if (!ctx) return;
  into.hasAnnotations = true;
  TermPtr annots = list(ctx->list());
  auto& l = *annots->as<List>();
  into.annotations = std::move(l.elements);
  into.annotationsTail = std::move(l.tail);
}

// A string's value as Jason's parser makes it: of the escapes its lexer
// accepts (\n \t \b \r \f \\ \' \" and octal), it replaces `\n` by a
// newline, then `\"` by a quote, and keeps every other as written.
std::string AstBuilder::stringValue(antlr4::Token* token) {
  std::string_view quoted = text(token);
  std::string_view inside = quoted.substr(1, quoted.size() - 2);
  auto offset = static_cast<std::uint32_t>(token->getStartIndex()) + 1;
  for (std::size_t i = 0; i + 1 < inside.size(); ++i) {
    if (inside[i] != '\\') continue;
    char e = inside[++i];
    if (std::string_view("ntbrf\\'\"01234567").find(e) == std::string_view::npos) {
      auto at = offset + static_cast<std::uint32_t>(i - 1);
      diags_.report(DiagId::UnknownEscape, {file_, at, at + 2}, {std::string(1, e)});
    }
  }
  auto replaceAll = [](std::string s, std::string_view from, std::string_view to) {
    std::string out;
    for (std::size_t i = 0; i < s.size();) {
      if (s.compare(i, from.size(), from) == 0) {
        out += to;
        i += from.size();
      } else {
        out += s[i++];
      }
    }
    return out;
  };
  return replaceAll(replaceAll(std::string(inside), "\\n", "\n"), "\\\"", "\"");
}

// ------------------------------------------------------------------ interface files

std::optional<InterfaceDecl> AstBuilder::interfaceDecl(P::InterfaceDeclContext* ctx) {
  static constexpr std::string_view kKeywords[] = {"action", "internal", "percept", "belief", "budget"};
  static constexpr std::string_view kTypes[] = {"int", "float", "atom", "string", "term"};
  InterfaceDecl decl;
  decl.range = range(ctx);
  std::string_view keyword = text(ctx->keyword);
  if (keyword == "action") {
    decl.kind = InterfaceDecl::Kind::Action;
  } else if (keyword == "internal") {
    decl.kind = InterfaceDecl::Kind::Internal;
  } else if (keyword == "percept") {
    decl.kind = InterfaceDecl::Kind::Percept;
  } else if (keyword == "belief") {
    decl.kind = InterfaceDecl::Kind::Belief;
  } else if (keyword == "budget") {
    decl.kind = InterfaceDecl::Kind::Budget;
  } else {
    diags_.report(DiagId::UnknownInterfaceDecl, range(ctx->keyword), {std::string(keyword), didYouMean(keyword, kKeywords)});
    return std::nullopt;
  }
  bool annotationsAllowed = decl.kind != InterfaceDecl::Kind::Budget;
  bool actionLike = decl.kind == InterfaceDecl::Kind::Action || decl.kind == InterfaceDecl::Kind::Internal;
  // The name and parameters: a literal, or the form with `out` parameters.
  struct Param {
    SourceRange range;
    std::string_view type;
    antlr4::Token* mode = nullptr;  // `out`
  };
  std::vector<Param> params;
  P::FunctorContext* functor = nullptr;
  P::AnnotationsContext* annotations = nullptr;
  std::vector<P::TermContext*> args;
  if (ctx->literal()) {
    auto* s = dynamic_cast<P::StructLiteralContext*>(ctx->literal());
    if (!s || s->neg || s->namespacePrefix() || (s->annotations() && !annotationsAllowed) ||
        s->functor()->getStart()->getType() != L::ATOM) {
      diags_.report(DiagId::InvalidInterfaceDecl, range(ctx->literal()),
                    {"expected a name and parameter types, such as 'set_motors(int, int)'"});
      return std::nullopt;
    }
    functor = s->functor();
    annotations = s->annotations();
    if (s->terms()) args = s->terms()->term();
    for (auto* t : args) params.push_back({range(t), sources_.text(range(t))});
  } else {
    functor = ctx->functor();
    annotations = ctx->annotations();
    if (functor->getStart()->getType() != L::ATOM || !annotationsAllowed) {
      diags_.report(DiagId::InvalidInterfaceDecl, range(functor), {"expected a name and parameter types, such as 'set_motors(int, int)'"});
      return std::nullopt;
    }
    // The parameters in order: `outParam` is the first with a direction.
    for (auto* child : ctx->children) {
      if (auto* p = dynamic_cast<P::InterfaceParamContext*>(child)) {
        params.push_back({range(p->typeName), text(p->typeName), p->direction});
      } else if (auto* o = dynamic_cast<P::OutParamContext*>(child)) {
        params.push_back({range(o->typeName), text(o->typeName), o->direction});
      }
    }
  }
  decl.name = text(functor->getStart());
  decl.nameRange = range(functor);
  // An internal action is named with its library (`mylib.dist`); a name
  // with a '.' in a body is one (Jason), so an environment action has none.
  bool dotted = decl.name.find('.') != std::string::npos;
  if (decl.kind == InterfaceDecl::Kind::Internal && (!dotted || decl.name[0] == '.')) {
    diags_.report(DiagId::InvalidInterfaceDecl, decl.nameRange,
                  {"expected an internal action named with its library, such as 'mylib.dist' (a leading '.' names the standard library)"});
    return std::nullopt;
  }
  if (decl.kind == InterfaceDecl::Kind::Action && dotted) {
    diags_.report(DiagId::InvalidInterfaceDecl, decl.nameRange,
                  {"a name with a '.' is an internal action; declare it as 'internal " + decl.name + "(...)'"});
    return std::nullopt;
  }

  // `budget name(N)`, `[capacity(N)]` and `[cycles(N)]` take a positive
  // integer.
  auto positive = [&](const Term& t) -> std::optional<std::uint32_t> {
    const auto* n = t.as<Number>();
    if (!n || !n->isInteger || n->value < 1) {
      diags_.report(DiagId::InvalidInterfaceDecl, t.range, {"expected a positive integer"});
      return std::nullopt;
    }
    // Past 32 bits the lexer has reported the number (number-out-of-range).
    if (n->value > 2147483647.0) return std::nullopt;
    return static_cast<std::uint32_t>(n->value);
  };
  if (decl.kind == InterfaceDecl::Kind::Budget) {
    // `budget NAME(N).`, or `budget cycles(PHASE, N).` (the phase is
    // checked with the agent's own budgets, analysis/Declarations.cpp).
    bool cycles = decl.name == "cycles";
    const Literal* phase = nullptr;
    TermPtr phaseTerm = cycles && args.size() == 2 ? logExpr(args[0]->logExpr()) : nullptr;
    if (phaseTerm) phase = phaseTerm->as<Literal>();
    if (!ctx->literal() || args.size() != (cycles ? 2u : 1u) || (cycles && (!phase || !phase->args.empty()))) {
      diags_.report(DiagId::InvalidInterfaceDecl, ctx->literal() ? range(ctx->literal()) : decl.nameRange,
                    {cycles ? "expected a budget such as 'cycles(plan_selection, 2000)'"
                            : "expected a budget such as 'ram_bytes(512)'"});
      return std::nullopt;
    }
    if (phase) decl.phase = phase->functor;
    decl.capacity = positive(*logExpr(args.back()->logExpr()));
    if (!decl.capacity) return std::nullopt;
    return decl;
  }
  for (const Param& p : params) {
    std::string_view name = p.type;
    ValueType type;
    if (name == "int") {
      type = ValueType::Int;
    } else if (name == "float") {
      type = ValueType::Float;
    } else if (name == "atom") {
      type = ValueType::Atom;
    } else if (name == "string") {
      type = ValueType::String;
    } else if (name == "term") {
      type = ValueType::Term;
    } else {
      diags_.report(DiagId::UnknownType, p.range, {std::string(name), didYouMean(name, kTypes)});
      return std::nullopt;
    }
    if (p.mode && text(p.mode) != "out") {
      diags_.report(DiagId::InvalidInterfaceDecl, range(p.mode),
                    {"unknown parameter mode '" + std::string(text(p.mode)) + "'; expected 'out' or a type alone"});
      return std::nullopt;
    }
    if (p.mode && !actionLike) {
      diags_.report(DiagId::InvalidInterfaceDecl, range(p.mode),
                    {"only an action's or internal action's parameter can be 'out'; a " + std::string(spelling(decl.kind)) +
                         "'s values all come from the board"});
      return std::nullopt;
    }
    decl.params.push_back(type);
    decl.outputs.push_back(p.mode != nullptr);
    decl.paramRanges.push_back(p.range);
  }
  // A belief's `[capacity(N)]`; an action's or percept's `[cycles(N)]`.
  bool belief = decl.kind == InterfaceDecl::Kind::Belief;
  std::string expected = belief ? "expected 'capacity(N)'" : "expected 'cycles(N)'";
  if (annotations) {
    if (annotations->list()->tail) {
      diags_.report(DiagId::InvalidInterfaceDecl, range(annotations), {expected});
      return std::nullopt;
    }
    for (auto* element : annotations->list()->listElement()) {
      TermPtr annotation = arithExpr(element->arithExpr());
      const auto* a = annotation->as<Literal>();
      if (!a || a->functor != (belief ? "capacity" : "cycles") || a->args.size() != 1) {
        diags_.report(DiagId::InvalidInterfaceDecl, annotation->range, {expected});
        return std::nullopt;
      }
      auto value = positive(*a->args[0]);
      if (!value) return std::nullopt;
      (belief ? decl.capacity : decl.cycles) = value;
    }
  }
  return decl;
}

}  // namespace aslc::frontend
