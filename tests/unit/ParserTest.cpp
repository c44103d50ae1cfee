// parseAgent and parseInterface: the AST each construct of the grammar
// becomes. Shapes are checked as S-expressions (see TestSupport.h).
#include <gtest/gtest.h>

#include <iterator>
#include <utility>

#include "TestSupport.h"

namespace aslc {
namespace {

using namespace ast;
using test::parse;
using test::sexpr;

// The only plan's body; fails the test if the agent has no such plan.
const Body* onlyBody(const test::Parsed& p) {
  if (p.agent->plans.size() != 1 || !p.agent->plans[0].body) {
    ADD_FAILURE() << "expected exactly one plan with a body";
    return nullptr;
  }
  return &*p.agent->plans[0].body;
}

// The context of the only plan, as an S-expression.
std::string context(const std::string& source) {
  auto p = parse(source);
  EXPECT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
  if (p->agent->plans.size() != 1 || !p->agent->plans[0].context) return "<no context>";
  return sexpr(*p->agent->plans[0].context);
}

// The first formula of the only plan's body, as an S-expression.
std::string firstFormula(const std::string& source) {
  auto p = parse(source);
  EXPECT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
  const Body* body = onlyBody(*p);
  if (!body || body->formulas.empty()) return "<no formula>";
  return sexpr(body->formulas[0]);
}

// The only belief, as an S-expression.
std::string belief(const std::string& source) {
  auto p = parse(source);
  EXPECT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
  if (p->agent->beliefs.size() != 1) return "<not one belief>";
  return sexpr(*p->agent->beliefs[0].literal);
}

// ------------------------------------------------------------------ items

// Each kind of top-level item lands in its own list, in source order.
TEST(Parser, CountsEveryKindOfItem) {
  auto p = parse(
      "b(1). c.\n"
      "r(X) :- b(X) & X > 0.\n"
      "!start.\n"
      "{ include(\"x.asl\") }\n"
      "+!start <- .print(hi).\n"
      "+b(X) : true <- true.\n");
  EXPECT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
  const Agent& a = *p->agent;
  ASSERT_EQ(a.beliefs.size(), 2u);
  EXPECT_EQ(sexpr(*a.beliefs[0].literal), "b(1)");
  EXPECT_EQ(sexpr(*a.beliefs[1].literal), "c");
  ASSERT_EQ(a.rules.size(), 1u);
  EXPECT_EQ(sexpr(*a.rules[0].head), "r(X)");
  EXPECT_EQ(sexpr(*a.rules[0].body), "(& b(X) (> X 0))");
  ASSERT_EQ(a.initialGoals.size(), 1u);
  EXPECT_EQ(sexpr(*a.initialGoals[0].literal), "start");
  ASSERT_EQ(a.directives.size(), 1u);
  EXPECT_EQ(a.directives[0].kind, DirectiveKind::Simple);
  EXPECT_EQ(sexpr(*a.directives[0].literal), "include(\"x.asl\")");
  EXPECT_EQ(a.plans.size(), 2u);
  EXPECT_EQ(a.file, p->file);
}

// An empty file, or one with only comments, is an empty agent.
TEST(Parser, EmptyAgent) {
  auto p = parse("// nothing here\n/* at all */\n");
  EXPECT_TRUE(p->consumer.empty());
  EXPECT_TRUE(p->agent->beliefs.empty());
  EXPECT_TRUE(p->agent->plans.empty());
}

// `{ begin ... }` and `{ end }` are separate directives that pair up.
TEST(Parser, BeginEndDirectives) {
  auto p = parse("{ begin namespace(ns) }\nb.\n{ end }\n");
  EXPECT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
  ASSERT_EQ(p->agent->directives.size(), 2u);
  EXPECT_EQ(p->agent->directives[0].kind, DirectiveKind::Begin);
  EXPECT_EQ(sexpr(*p->agent->directives[0].literal), "namespace(ns)");
  EXPECT_EQ(p->agent->directives[1].kind, DirectiveKind::End);
  EXPECT_EQ(p->agent->directives[1].literal, nullptr);
  EXPECT_EQ(p->agent->beliefs.size(), 1u);
}

// A `{ begin }` without `{ end }`, and the reverse, are errors.
TEST(Parser, UnmatchedBeginAndEnd) {
  auto p = parse("{ end }\n{ begin x }\n");
  ASSERT_EQ(p->consumer.size(), 2u) << test::dump(p->consumer);
  EXPECT_EQ(p->consumer[0].id, DiagId::UnmatchedEnd);
  EXPECT_EQ(p->consumer[0].message, "'{ end }' has no matching '{ begin ... }'");
  EXPECT_EQ(p->start(p->consumer[0].range), "1:1");
  EXPECT_EQ(p->consumer[1].id, DiagId::UnmatchedBegin);
  EXPECT_EQ(p->consumer[1].message, "'{ begin x }' has no matching '{ end }'");
  EXPECT_EQ(p->start(p->consumer[1].range), "2:1");
}

// A label used twice is a warning at the second use, noting the first.
TEST(Parser, DuplicateLabel) {
  auto p = parse("@a +!g <- x.\n@b +!g <- x.\n@a +!h <- y.\n");
  ASSERT_EQ(p->consumer.size(), 1u) << test::dump(p->consumer);
  const Diagnostic& d = p->consumer[0];
  EXPECT_EQ(d.id, DiagId::DuplicateLabel);
  EXPECT_EQ(d.severity, Severity::Warning);
  EXPECT_EQ(d.message, "plan label '@a' is used more than once");
  EXPECT_EQ(p->span(d.range), "3:2-3:3");
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_EQ(d.notes[0].message, "first used here");
  EXPECT_EQ(p->span(d.notes[0].range), "1:2-1:3");
  EXPECT_EQ(p->agent->plans.size(), 3u);
}

// ------------------------------------------------------------------ triggers

// All six trigger kinds (and the goal-state `^`) set op and type.
TEST(Parser, TriggerKinds) {
  auto p = parse(
      "+b <- a.\n-b <- a.\n+!g <- a.\n-!g <- a.\n+?t <- a.\n-?t <- a.\n^!g <- a.\n");
  EXPECT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
  struct Expected {
    TriggerOp op;
    TriggerType type;
    const char* literal;
  };
  const Expected expected[] = {
      {TriggerOp::Add, TriggerType::Belief, "b"},     {TriggerOp::Remove, TriggerType::Belief, "b"},
      {TriggerOp::Add, TriggerType::Achieve, "g"},    {TriggerOp::Remove, TriggerType::Achieve, "g"},
      {TriggerOp::Add, TriggerType::Test, "t"},       {TriggerOp::Remove, TriggerType::Test, "t"},
      {TriggerOp::GoalState, TriggerType::Achieve, "g"},
  };
  ASSERT_EQ(p->agent->plans.size(), std::size(expected));
  for (std::size_t i = 0; i < std::size(expected); ++i) {
    const Trigger& t = p->agent->plans[i].trigger;
    EXPECT_EQ(t.op, expected[i].op) << "plan " << i;
    EXPECT_EQ(t.type, expected[i].type) << "plan " << i;
    EXPECT_EQ(sexpr(*t.literal), expected[i].literal) << "plan " << i;
  }
  EXPECT_EQ(spelling(TriggerOp::Remove, TriggerType::Test), "-?");
  EXPECT_EQ(spelling(TriggerOp::GoalState, TriggerType::Achieve), "^!");
}

// A trigger on a variable keeps the variable; a label is a literal.
TEST(Parser, VariableTriggerAndLabel) {
  auto p = parse("@p1[atomic] +!G <- a.\n");
  EXPECT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
  ASSERT_EQ(p->agent->plans.size(), 1u);
  const Plan& plan = p->agent->plans[0];
  ASSERT_NE(plan.label, nullptr);
  EXPECT_EQ(sexpr(*plan.label), "p1[atomic]");
  ASSERT_EQ(plan.trigger.literal->kind, TermKind::Variable);
  EXPECT_EQ(plan.trigger.literal->as<Variable>()->name, "G");
}

// Without `<-` a plan has no body; `<- true` is a body of one `true`.
TEST(Parser, PlansWithoutBodyAndWithTrueBody) {
  auto p = parse("+b.\n+c : d.\n+e <- true.\n+f : true.\n");
  EXPECT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
  ASSERT_EQ(p->agent->plans.size(), 4u);
  const auto& plans = p->agent->plans;
  EXPECT_FALSE(plans[0].body.has_value());
  EXPECT_EQ(plans[0].context, nullptr);
  EXPECT_FALSE(plans[1].body.has_value());
  ASSERT_NE(plans[1].context, nullptr);
  EXPECT_EQ(sexpr(*plans[1].context), "d");
  ASSERT_TRUE(plans[2].body.has_value());
  ASSERT_EQ(plans[2].body->formulas.size(), 1u);
  const Formula& t = plans[2].body->formulas[0];
  EXPECT_EQ(t.kind, FormulaKind::Action);
  ASSERT_EQ(t.term->kind, TermKind::Literal);
  EXPECT_EQ(t.term->as<Literal>()->functorKind, FunctorKind::True);
  ASSERT_NE(plans[3].context, nullptr);
  EXPECT_EQ(plans[3].context->as<Literal>()->functorKind, FunctorKind::True);
  EXPECT_FALSE(plans[3].body.has_value());
}

// ------------------------------------------------------------------ expressions

// '&' binds tighter than '|'; parentheses override; chains group left.
TEST(Parser, LogicalPrecedence) {
  EXPECT_EQ(context("+!g : a | b & c <- x."), "(| a (& b c))");
  EXPECT_EQ(context("+!g : a & b | c <- x."), "(| (& a b) c)");
  EXPECT_EQ(context("+!g : (a | b) & c <- x."), "(& (| a b) c)");
  EXPECT_EQ(context("+!g : a & b & c <- x."), "(& (& a b) c)");
  EXPECT_EQ(context("+!g : a | b | c <- x."), "(| (| a b) c)");
}

// `not` applies to one factor, so `not a & b` is `(not a) & b`.
TEST(Parser, NotBindsTighterThanAnd) {
  EXPECT_EQ(context("+!g : not a & b <- x."), "(& (not a) b)");
  EXPECT_EQ(context("+!g : not (a & b) <- x."), "(not (& a b))");
  EXPECT_EQ(context("+!g : not not a <- x."), "(not (not a))");
}

// Relations sit between arithmetic and the logical operators.
TEST(Parser, RelationalOperators) {
  EXPECT_EQ(context("+!g : X + 1 < Y * 2 <- x."), "(< (+ X 1) (* Y 2))");
  EXPECT_EQ(context("+!g : a & X > 1 | b <- x."), "(| (& a (> X 1)) b)");
  EXPECT_EQ(context("+!g : X <= 1 & X >= 0 <- x."), "(& (<= X 1) (>= X 0))");
  EXPECT_EQ(context("+!g : X == Y & X \\== Z <- x."), "(& (== X Y) (\\== X Z))");
  EXPECT_EQ(context("+!g : X = f(Y) & T =.. L <- x."), "(& (= X f(Y)) (=.. T L))");
}

// Each relational token becomes its BinaryOp, with the operator's range.
TEST(Parser, RelationalOpsAndOpRange) {
  const std::pair<const char*, BinaryOp> cases[] = {
      {"<", BinaryOp::Less},       {"<=", BinaryOp::LessEqual}, {">", BinaryOp::Greater},
      {">=", BinaryOp::GreaterEqual}, {"==", BinaryOp::Equal}, {"\\==", BinaryOp::NotEqual},
      {"=", BinaryOp::Unify},      {"=..", BinaryOp::Univ},
  };
  for (const auto& [op, expected] : cases) {
    auto p = parse(std::string("+!g : X ") + op + " Y <- x.\n");
    ASSERT_TRUE(p->consumer.empty()) << op << "\n" << test::dump(p->consumer);
    ASSERT_EQ(p->agent->plans.size(), 1u);
    const auto* b = p->agent->plans[0].context->as<Binary>();
    ASSERT_NE(b, nullptr) << op;
    EXPECT_EQ(b->op, expected) << op;
    EXPECT_EQ(p->text(b->opRange), op);
    EXPECT_EQ(p->text(b->range), std::string("X ") + op + " Y");
  }
}

// '*' binds tighter than '+'; '-' and '/' group to the left.
TEST(Parser, ArithmeticPrecedence) {
  EXPECT_EQ(firstFormula("+!g <- X = 1 + 2 * 3."), "constraint (= X (+ 1 (* 2 3)))");
  EXPECT_EQ(firstFormula("+!g <- X = 1 * 2 + 3."), "constraint (= X (+ (* 1 2) 3))");
  EXPECT_EQ(firstFormula("+!g <- X = 10 - 4 - 3."), "constraint (= X (- (- 10 4) 3))");
  EXPECT_EQ(firstFormula("+!g <- X = 8 / 4 / 2."), "constraint (= X (/ (/ 8 4) 2))");
  EXPECT_EQ(firstFormula("+!g <- X = 7 div 2 mod 3."), "constraint (= X (mod (div 7 2) 3))");
  EXPECT_EQ(firstFormula("+!g <- X = (1 + 2) * 3."), "constraint (= X (* (+ 1 2) 3))");
}

// '**' is right-associative and binds tighter than '*'.
TEST(Parser, PowerIsRightAssociative) {
  EXPECT_EQ(firstFormula("+!g <- X = 2 ** 3 ** 2."), "constraint (= X (** 2 (** 3 2)))");
  EXPECT_EQ(firstFormula("+!g <- X = 2 * 3 ** 2."), "constraint (= X (* 2 (** 3 2)))");
}

// A sign applies to one simple operand.
TEST(Parser, UnarySigns) {
  EXPECT_EQ(firstFormula("+!g <- X = -Y * 2."), "constraint (= X (* (- Y) 2))");
  EXPECT_EQ(firstFormula("+!g <- X = +3 - -4."), "constraint (= X (- (+ 3) -4))");
}

// A parenthesised operand's range includes its parentheses, so a binary
// expression's range covers all of its text.
TEST(Parser, ParenthesesBelongToTheRange) {
  auto p = parse("+!g <- X = (1 + 2) * (3 - 4).\n");
  ASSERT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
  const Body* body = onlyBody(*p);
  ASSERT_NE(body, nullptr);
  const auto* unify = body->formulas[0].term->as<Binary>();
  ASSERT_NE(unify, nullptr);
  const auto* times = unify->rhs->as<Binary>();
  ASSERT_NE(times, nullptr);
  EXPECT_EQ(p->text(times->range), "(1 + 2) * (3 - 4)");
  EXPECT_EQ(p->text(times->lhs->range), "(1 + 2)");
}

// ------------------------------------------------------------------ formulas

// Every simple formula kind, in one body.
TEST(Parser, EverySimpleFormulaKind) {
  auto p = parse(
      "+!g <- act(1); .print(\"x\"); X = 1 + 2; X > 0; !a; !!b; ?c(Y); +d; -e; -+f(1);\n"
      "       +<h; +>i; ++j; --k; +{+!p <- q}; -{@l +!p}; Y.\n");
  ASSERT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
  const Body* body = onlyBody(*p);
  ASSERT_NE(body, nullptr);
  using K = FormulaKind;
  EXPECT_EQ(test::kinds(*body),
            (std::vector<K>{K::Action, K::Action, K::Constraint, K::Constraint, K::Achieve, K::AchieveAsync, K::Test,
                            K::AddBelief, K::RemoveBelief, K::ReplaceBelief, K::AddBeliefFront, K::AddBeliefEnd,
                            K::AddBeliefNewFocus, K::RemoveBeliefNewFocus, K::AddPlan, K::RemovePlan, K::Action}));
  ASSERT_EQ(body->formulas.size(), 17u);
  const auto& f = body->formulas;
  EXPECT_EQ(sexpr(f[0]), "action act(1)");
  EXPECT_FALSE(f[0].term->as<Literal>()->isInternalAction());
  EXPECT_EQ(sexpr(f[1]), "action .print(\"x\")");
  EXPECT_TRUE(f[1].term->as<Literal>()->isInternalAction());
  EXPECT_EQ(sexpr(f[2]), "constraint (= X (+ 1 2))");
  EXPECT_EQ(sexpr(f[6]), "? c(Y)");
  EXPECT_EQ(sexpr(f[9]), "-+ f(1)");
  EXPECT_EQ(sexpr(f[14]), "+{} {plan +!p}");
  EXPECT_EQ(sexpr(f[15]), "-{} {plan +!p}");
  const auto* added = f[14].term->as<PlanTerm>();
  ASSERT_NE(added, nullptr);
  ASSERT_TRUE(added->plan.body.has_value());
  EXPECT_EQ(added->plan.body->formulas.size(), 1u);
  const auto* removed = f[15].term->as<PlanTerm>();
  ASSERT_NE(removed, nullptr);
  EXPECT_FALSE(removed->plan.body.has_value());
  // A bare variable used as a formula is an action on a Variable.
  EXPECT_EQ(f[16].term->kind, TermKind::Variable);
}

// `{ a; b }` as an argument is a body term.
TEST(Parser, BodyTermAsArgument) {
  auto p = parse("+!g <- x({ a; b }).\n");
  ASSERT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
  const Body* body = onlyBody(*p);
  ASSERT_NE(body, nullptr);
  const auto* x = body->formulas[0].term->as<Literal>();
  ASSERT_NE(x, nullptr);
  ASSERT_EQ(x->args.size(), 1u);
  const auto* b = x->args[0]->as<BodyTerm>();
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(test::kinds(b->body), (std::vector<FormulaKind>{FormulaKind::Action, FormulaKind::Action}));
}

// A body term's Body has the term's range, braces included, like a block's
// body, whether it is empty or not.
// BUG: AstBuilder::planTerm overwrites the range of a non-empty body term's
// Body with the range of the formulas inside ("a; b"); only an empty `{}`
// keeps its braces. (ConditionalBody got the same fix for blocks.)
TEST(Parser, BodyTermRangeIncludesBraces) {
  auto p = parse("+!g <- x({ a; b }, {}).\n");
  ASSERT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
  const Body* body = onlyBody(*p);
  ASSERT_NE(body, nullptr);
  const auto* x = body->formulas[0].term->as<Literal>();
  ASSERT_NE(x, nullptr);
  ASSERT_EQ(x->args.size(), 2u);
  const auto* full = x->args[0]->as<BodyTerm>();
  const auto* empty = x->args[1]->as<BodyTerm>();
  ASSERT_NE(full, nullptr);
  ASSERT_NE(empty, nullptr);
  EXPECT_EQ(p->text(full->range), "{ a; b }");
  EXPECT_EQ(p->text(empty->body.range), "{}");
  EXPECT_EQ(p->text(full->body.range), "{ a; b }");
}

// if/elif/else keeps one branch per condition and the else body.
TEST(Parser, IfElifElse) {
  auto p = parse("+!g <- if (X > 1) { a; b } elif (X < 0) { c } elif (X == 0) { } else { d; e; f }.\n");
  ASSERT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
  const Body* body = onlyBody(*p);
  ASSERT_NE(body, nullptr);
  ASSERT_EQ(body->formulas.size(), 1u);
  const Formula& f = body->formulas[0];
  EXPECT_EQ(f.kind, FormulaKind::If);
  EXPECT_EQ(f.term, nullptr);
  ASSERT_EQ(f.branches.size(), 3u);
  EXPECT_EQ(sexpr(*f.branches[0].condition), "(> X 1)");
  EXPECT_EQ(f.branches[0].body.formulas.size(), 2u);
  EXPECT_EQ(sexpr(*f.branches[1].condition), "(< X 0)");
  EXPECT_EQ(f.branches[1].body.formulas.size(), 1u);
  EXPECT_EQ(sexpr(*f.branches[2].condition), "(== X 0)");
  EXPECT_EQ(f.branches[2].body.formulas.size(), 0u);
  ASSERT_TRUE(f.elseBody.has_value());
  EXPECT_EQ(f.elseBody->formulas.size(), 3u);
  // Ranges: the branch from its keyword to its '}', bodies with braces.
  EXPECT_EQ(p->text(f.branches[0].range), "if (X > 1) { a; b }");
  EXPECT_EQ(p->text(f.branches[0].body.range), "{ a; b }");
  EXPECT_EQ(p->text(f.branches[1].range), "elif (X < 0) { c }");
  EXPECT_EQ(p->text(f.branches[2].body.range), "{ }");
  EXPECT_EQ(p->text(f.elseBody->range), "{ d; e; f }");
  EXPECT_EQ(p->text(f.range), "if (X > 1) { a; b } elif (X < 0) { c } elif (X == 0) { } else { d; e; f }");
}

// An if without else has one branch and no else body.
TEST(Parser, IfWithoutElse) {
  auto p = parse("+!g <- if (ok) { go }.\n");
  ASSERT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
  const Body* body = onlyBody(*p);
  ASSERT_NE(body, nullptr);
  const Formula& f = body->formulas[0];
  EXPECT_EQ(f.kind, FormulaKind::If);
  EXPECT_EQ(f.branches.size(), 1u);
  EXPECT_FALSE(f.elseBody.has_value());
}

// while and for have a single branch holding condition and body.
TEST(Parser, WhileAndFor) {
  auto p = parse("+!g <- while (X < 3) { a; b }; for (.member(Y, [1, 2])) { .print(Y) }.\n");
  ASSERT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
  const Body* body = onlyBody(*p);
  ASSERT_NE(body, nullptr);
  ASSERT_EQ(body->formulas.size(), 2u);
  const Formula& w = body->formulas[0];
  EXPECT_EQ(w.kind, FormulaKind::While);
  ASSERT_EQ(w.branches.size(), 1u);
  EXPECT_EQ(sexpr(*w.branches[0].condition), "(< X 3)");
  EXPECT_EQ(w.branches[0].body.formulas.size(), 2u);
  EXPECT_FALSE(w.elseBody.has_value());
  const Formula& loop = body->formulas[1];
  EXPECT_EQ(loop.kind, FormulaKind::For);
  ASSERT_EQ(loop.branches.size(), 1u);
  EXPECT_EQ(sexpr(*loop.branches[0].condition), ".member(Y,[1,2])");
  EXPECT_EQ(loop.branches[0].body.formulas.size(), 1u);
}

// The ';' after a control formula's '}' may be left out.
TEST(Parser, OptionalSemicolonAfterBrace) {
  using K = FormulaKind;
  auto p = parse("+!g <- if (a) { b } c; while (d) { e } for (f) { g } h.\n");
  ASSERT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
  const Body* body = onlyBody(*p);
  ASSERT_NE(body, nullptr);
  EXPECT_EQ(test::kinds(*body), (std::vector<K>{K::If, K::Action, K::While, K::For, K::Action}));

  auto q = parse("+!g <- if (a) { b }; c.\n+!h <- c; if (a) { b }.\n");
  ASSERT_TRUE(q->consumer.empty()) << test::dump(q->consumer);
  ASSERT_EQ(q->agent->plans.size(), 2u);
  EXPECT_EQ(test::kinds(*q->agent->plans[0].body), (std::vector<K>{K::If, K::Action}));
  EXPECT_EQ(test::kinds(*q->agent->plans[1].body), (std::vector<K>{K::Action, K::If}));
}

// `|&|` and `|||` make fork formulas as Jason's plan_body_term and
// plan_body_factor do: `|&|` binds tighter, and a chain of one operator is
// one fork with every operand (Jason's `.fork(or, a, b, c)`).
TEST(Parser, ForkFormulas) {
  EXPECT_EQ(firstFormula("+!g <- !a |&| !b."), "(|&| ! a ! b)");
  EXPECT_EQ(firstFormula("+!g <- !a ||| !b ||| c."), "(||| ! a ! b action c)");
  EXPECT_EQ(firstFormula("+!g <- !a |&| !b ||| !c."), "(||| (|&| ! a ! b) ! c)");
  EXPECT_EQ(firstFormula("+!g <- !a ||| !b |&| !c."), "(||| ! a (|&| ! b ! c))");
  EXPECT_EQ(firstFormula("+!g <- (!a; !b) ||| !c."), "(||| (( ) ! a ! b) ! c)");
  auto p = parse("+!g <- x; !a |&| !b.\n");
  const Body* body = onlyBody(*p);
  ASSERT_NE(body, nullptr);
  ASSERT_EQ(body->formulas.size(), 2u);
  EXPECT_EQ(p->text(body->formulas[1].range), "!a |&| !b");
}

// ------------------------------------------------------------------ terms

// Lists: elements, a variable or list tail, the empty list.
TEST(Parser, Lists) {
  EXPECT_EQ(belief("b([1, 2 | T])."), "b([1,2|T])");
  EXPECT_EQ(belief("b([])."), "b([])");
  EXPECT_EQ(belief("b([H | [x, y]])."), "b([H|[x,y]])");
  EXPECT_EQ(belief("b([[1], a, \"s\"])."), "b([[1],a,\"s\"])");
  auto p = parse("b([1, 2 | T]).\n");
  const auto* list = p->agent->beliefs[0].literal->as<Literal>()->args[0]->as<List>();
  ASSERT_NE(list, nullptr);
  EXPECT_EQ(list->elements.size(), 2u);
  ASSERT_NE(list->tail, nullptr);
  EXPECT_EQ(list->tail->kind, TermKind::Variable);
  EXPECT_EQ(p->text(list->range), "[1, 2 | T]");
}

// Annotations: present and empty `b[]` differs from none at all.
TEST(Parser, Annotations) {
  auto p = parse("b(1)[source(self), a].\nc[].\nd.\n");
  ASSERT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
  ASSERT_EQ(p->agent->beliefs.size(), 3u);
  const auto* b = p->agent->beliefs[0].literal->as<Literal>();
  EXPECT_TRUE(b->hasAnnotations);
  EXPECT_EQ(b->annotations.size(), 2u);
  EXPECT_EQ(sexpr(*b), "b(1)[source(self),a]");
  const auto* c = p->agent->beliefs[1].literal->as<Literal>();
  EXPECT_TRUE(c->hasAnnotations);
  EXPECT_TRUE(c->annotations.empty());
  const auto* d = p->agent->beliefs[2].literal->as<Literal>();
  EXPECT_FALSE(d->hasAnnotations);
}

// A variable with annotations is a literal with a variable functor; a
// bare variable stays a Variable.
TEST(Parser, VariableLiterals) {
  auto p = parse("+!g <- ?X[source(A)]; ?Y.\n");
  ASSERT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
  const Body* body = onlyBody(*p);
  ASSERT_NE(body, nullptr);
  const auto* x = body->formulas[0].term->as<Literal>();
  ASSERT_NE(x, nullptr);
  EXPECT_EQ(x->functorKind, FunctorKind::Variable);
  EXPECT_EQ(x->functor, "X");
  EXPECT_EQ(x->annotations.size(), 1u);
  EXPECT_EQ(body->formulas[1].term->kind, TermKind::Variable);
}

// `~` marks strong negation on beliefs, triggers and contexts.
TEST(Parser, StrongNegation) {
  auto p = parse("~b(1).\n+~c <- a.\n+!g : ~d & not e <- a.\n");
  ASSERT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
  const auto* b = p->agent->beliefs[0].literal->as<Literal>();
  EXPECT_TRUE(b->strongNegation);
  EXPECT_EQ(b->functor, "b");
  EXPECT_EQ(p->text(b->range), "~b(1)");
  ASSERT_EQ(p->agent->plans.size(), 2u);
  EXPECT_TRUE(p->agent->plans[0].trigger.literal->as<Literal>()->strongNegation);
  EXPECT_EQ(sexpr(*p->agent->plans[1].context), "(& ~d (not e))");
}

// `ns::lit` sets the namespace; `::lit` is the empty (default) namespace.
TEST(Parser, Namespaces) {
  auto p = parse("ns::b(1).\n::c.\nNS::d.\ne.\n");
  ASSERT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
  ASSERT_EQ(p->agent->beliefs.size(), 4u);
  const auto* b = p->agent->beliefs[0].literal->as<Literal>();
  ASSERT_TRUE(b->nameSpace.has_value());
  EXPECT_EQ(*b->nameSpace, "ns");
  EXPECT_EQ(b->functor, "b");
  EXPECT_EQ(p->text(b->namespaceRange), "ns::");
  EXPECT_EQ(p->text(b->functorRange), "b");
  const auto* c = p->agent->beliefs[1].literal->as<Literal>();
  ASSERT_TRUE(c->nameSpace.has_value());
  EXPECT_EQ(*c->nameSpace, "");
  EXPECT_EQ(*p->agent->beliefs[2].literal->as<Literal>()->nameSpace, "NS");
  EXPECT_FALSE(p->agent->beliefs[3].literal->as<Literal>()->nameSpace.has_value());
}

// Quoted atoms keep their quotes, as Jason's functors do ('a' and a are
// two atoms), and have no escapes.
TEST(Parser, QuotedAtoms) {
  auto p = parse("'hello world'(1).\n'a\\b'.\nb('A b').\n");
  ASSERT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
  ASSERT_EQ(p->agent->beliefs.size(), 3u);
  const auto* hello = p->agent->beliefs[0].literal->as<Literal>();
  EXPECT_EQ(hello->functorKind, FunctorKind::QuotedAtom);
  EXPECT_EQ(hello->functor, "'hello world'");
  EXPECT_EQ(p->text(hello->functorRange), "'hello world'");
  EXPECT_EQ(p->agent->beliefs[1].literal->as<Literal>()->functor, "'a\\b'");
  const auto* arg = p->agent->beliefs[2].literal->as<Literal>()->args[0]->as<Literal>();
  ASSERT_NE(arg, nullptr);
  EXPECT_EQ(arg->functorKind, FunctorKind::QuotedAtom);
  EXPECT_EQ(arg->functor, "'A b'");
}

// `begin` and `end` may name predicates.
TEST(Parser, BeginAndEndAsFunctors) {
  auto p = parse("begin(1).\n+!g <- end.\n");
  ASSERT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
  ASSERT_EQ(p->agent->beliefs.size(), 1u);
  EXPECT_EQ(sexpr(*p->agent->beliefs[0].literal), "begin(1)");
  EXPECT_EQ(firstFormula("+!g <- end."), "action end");
}

// As Jason's parser: \n and \" are resolved in strings, \t \r \' \\ (which
// its lexer accepts) are kept as written.
TEST(Parser, StringEscapes) {
  auto p = parse("b(\"a\\nb\\tc\\rd\\\"e\\'f\\\\g\").\n");
  ASSERT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
  const auto* s = p->agent->beliefs[0].literal->as<Literal>()->args[0]->as<String>();
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->value, "a\nb\\tc\\rd\"e\\'f\\\\g");
  EXPECT_EQ(p->text(s->range), "\"a\\nb\\tc\\rd\\\"e\\'f\\\\g\"");
}

// An escape Jason's lexer rejects is a warning at the backslash; it stays as
// written.
TEST(Parser, UnknownEscapeWarns) {
  auto p = parse("b(\"x\\qy\").\n");
  ASSERT_EQ(p->consumer.size(), 1u) << test::dump(p->consumer);
  const Diagnostic& d = p->consumer[0];
  EXPECT_EQ(d.id, DiagId::UnknownEscape);
  EXPECT_EQ(d.severity, Severity::Warning);
  EXPECT_EQ(d.message, "unknown escape sequence '\\q': Jason rejects it; aslc keeps it as written");
  EXPECT_EQ(p->span(d.range), "1:5-1:7");
  const auto* s = p->agent->beliefs[0].literal->as<Literal>()->args[0]->as<String>();
  EXPECT_EQ(s->value, "x\\qy");
}

// Integers have no '.' or exponent; everything else is a float.
TEST(Parser, IntegersAndFloats) {
  auto p = parse("b(42, 3.5, 1e3, 1.5e3, 0).\n");
  ASSERT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
  const auto& args = p->agent->beliefs[0].literal->as<Literal>()->args;
  ASSERT_EQ(args.size(), 5u);
  const struct {
    double value;
    bool integer;
  } expected[] = {{42, true}, {3.5, false}, {1000, false}, {1500, false}, {0, true}};
  for (std::size_t i = 0; i < args.size(); ++i) {
    const auto* n = args[i]->as<Number>();
    ASSERT_NE(n, nullptr) << i;
    EXPECT_DOUBLE_EQ(n->value, expected[i].value) << i;
    EXPECT_EQ(n->isInteger, expected[i].integer) << i;
  }
}

// Integers must fit 32 bits and floats FLT_MAX; the largest ones are fine.
TEST(Parser, NumberRange) {
  auto ok = parse("b(2147483647, 3.4e38).\n");
  EXPECT_TRUE(ok->consumer.empty()) << test::dump(ok->consumer);

  auto big = parse("b(2147483648).\nc(1e39).\n");
  ASSERT_EQ(big->consumer.size(), 2u) << test::dump(big->consumer);
  EXPECT_EQ(big->consumer[0].id, DiagId::NumberOutOfRange);
  EXPECT_EQ(big->consumer[0].message, "number '2147483648' is out of range");
  EXPECT_EQ(big->span(big->consumer[0].range), "1:3-1:13");
  ASSERT_EQ(big->consumer[0].notes.size(), 1u);
  EXPECT_EQ(big->consumer[0].notes[0].message, "integers are 32-bit signed in the embedded profile");
  EXPECT_EQ(big->consumer[1].message, "number '1e39' is out of range");
  ASSERT_EQ(big->consumer[1].notes.size(), 1u);
  EXPECT_EQ(big->consumer[1].notes[0].message, "floats are 32-bit in the embedded profile");
  // The items are kept: the error is about a value, not the syntax.
  EXPECT_EQ(big->agent->beliefs.size(), 2u);
}

// The most negative 32-bit integer can be written, as in Java (Jason's
// language), where 2147483648 is allowed as the operand of unary minus.
// BUG: the range check looks at the literal 2147483648 alone, so
// `b(-2147483648).` is "number '2147483648' is out of range" although the
// value fits the profile's 32-bit signed integers.
TEST(Parser, MostNegativeInteger) {
  auto p = parse("b(-2147483648).\n");
  EXPECT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
}

// Source ranges of items, triggers, contexts, bodies, formulas and terms.
TEST(Parser, SourceRanges) {
  auto p = parse(
      "b(1).\n"
      "+!go : ready\n"
      "   <- move(1, 2);\n"
      "      .print(\"done\").\n");
  ASSERT_TRUE(p->consumer.empty()) << test::dump(p->consumer);
  EXPECT_EQ(p->span(p->agent->beliefs[0].range), "1:1-1:6");
  EXPECT_EQ(p->span(p->agent->beliefs[0].literal->range), "1:1-1:5");
  ASSERT_EQ(p->agent->plans.size(), 1u);
  const Plan& plan = p->agent->plans[0];
  EXPECT_EQ(p->span(plan.range), "2:1-4:22");
  EXPECT_EQ(p->span(plan.trigger.range), "2:1-2:5");
  EXPECT_EQ(p->span(plan.trigger.literal->range), "2:3-2:5");
  EXPECT_EQ(p->span(plan.context->range), "2:8-2:13");
  ASSERT_TRUE(plan.body.has_value());
  EXPECT_EQ(p->span(plan.body->range), "3:7-4:21");
  ASSERT_EQ(plan.body->formulas.size(), 2u);
  const Formula& move = plan.body->formulas[0];
  EXPECT_EQ(p->span(move.range), "3:7-3:17");
  const auto* lit = move.term->as<Literal>();
  EXPECT_EQ(p->span(lit->functorRange), "3:7-3:11");
  EXPECT_EQ(p->span(lit->args[1]->range), "3:15-3:16");
  const auto* print = plan.body->formulas[1].term->as<Literal>();
  EXPECT_EQ(p->span(print->functorRange), "4:7-4:13");
  EXPECT_EQ(p->span(print->args[0]->range), "4:14-4:20");
  // Every range is in the parsed file.
  EXPECT_EQ(plan.range.file, p->file);
}

// ------------------------------------------------------------------ interface files

// Interface declarations: kind, name, parameter types and ranges.
TEST(Parser, InterfaceDeclarations) {
  SourceManager sources;
  test::CollectingConsumer consumer;
  DiagnosticEngine diags(consumer);
  FileId file = sources.addBuffer("robot.asi", "action set_motors(int, int).\npercept line(float).\naction beep.\n");
  Interface api;
  parseInterface(file, sources, diags, api);
  ASSERT_TRUE(consumer.empty()) << test::dump(consumer);
  ASSERT_EQ(api.decls().size(), 3u);
  EXPECT_EQ(api.decls()[0].kind, InterfaceDecl::Kind::Action);
  EXPECT_EQ(api.decls()[0].name, "set_motors");
  EXPECT_EQ(api.decls()[0].params, (std::vector<ValueType>{ValueType::Int, ValueType::Int}));
  EXPECT_EQ(test::span(sources, api.decls()[0].nameRange), "1:8-1:18");
  ASSERT_EQ(api.decls()[0].paramRanges.size(), 2u);
  EXPECT_EQ(sources.text(api.decls()[0].paramRanges[1]), "int");
  EXPECT_EQ(api.decls()[1].kind, InterfaceDecl::Kind::Percept);
  EXPECT_EQ(api.decls()[1].params, (std::vector<ValueType>{ValueType::Float}));
  EXPECT_TRUE(api.decls()[2].params.empty());
  EXPECT_EQ(api.find(InterfaceDecl::Kind::Action, "set_motors", 2), &api.decls()[0]);
  EXPECT_EQ(api.find(InterfaceDecl::Kind::Action, "set_motors", 1), nullptr);
  EXPECT_EQ(api.find(InterfaceDecl::Kind::Percept, "set_motors", 2), nullptr);
  EXPECT_EQ(api.find(InterfaceDecl::Kind::Percept, "line", 1), &api.decls()[1]);
}

// Unknown keywords and types are errors with a suggestion; duplicates note
// the first declaration.
TEST(Parser, InterfaceErrors) {
  SourceManager sources;
  test::CollectingConsumer consumer;
  DiagnosticEngine diags(consumer);
  FileId file = sources.addBuffer("bad.asi", "actoin a.\naction b(flaot).\naction c.\naction c.\naction c(int).\n");
  Interface api;
  parseInterface(file, sources, diags, api);
  ASSERT_EQ(consumer.size(), 3u) << test::dump(consumer);
  EXPECT_EQ(consumer[0].id, DiagId::UnknownInterfaceDecl);
  EXPECT_EQ(consumer[0].message, "unknown declaration 'actoin'; expected 'action' or 'percept'; did you mean 'action'?");
  EXPECT_EQ(consumer[1].id, DiagId::UnknownType);
  EXPECT_EQ(consumer[1].message, "unknown type 'flaot'; expected int, float, atom, string or term; did you mean 'float'?");
  EXPECT_EQ(test::span(sources, consumer[1].range), "2:10-2:15");
  EXPECT_EQ(consumer[2].id, DiagId::DuplicateInterfaceDecl);
  EXPECT_EQ(consumer[2].message, "action 'c/0' is declared more than once");
  EXPECT_EQ(test::span(sources, consumer[2].range), "4:8-4:9");
  ASSERT_EQ(consumer[2].notes.size(), 1u);
  EXPECT_EQ(consumer[2].notes[0].message, "previously declared here");
  EXPECT_EQ(test::span(sources, consumer[2].notes[0].range), "3:8-3:9");
  // The bad declarations are dropped; `c/0` once and `c/1` are kept.
  ASSERT_EQ(api.decls().size(), 2u);
  EXPECT_EQ(api.decls()[0].name, "c");
  EXPECT_EQ(api.decls()[1].params.size(), 1u);
}

// `out` parameters and user internal actions: which parameters are outputs,
// their types and ranges; an internal action is found by its dotted name.
TEST(Parser, InterfaceOutParametersAndInternalActions) {
  SourceManager sources;
  test::CollectingConsumer consumer;
  DiagnosticEngine diags(consumer);
  FileId file = sources.addBuffer("lib.asi",
                                  "action lookup(string, out int).\n"
                                  "internal mylib.dist(int, int, out float)[cycles(20)].\n"
                                  "action read_distance(out int).\n"
                                  "action beep(int).\n");
  Interface api;
  parseInterface(file, sources, diags, api);
  ASSERT_TRUE(consumer.empty()) << test::dump(consumer);
  ASSERT_EQ(api.decls().size(), 4u);
  const InterfaceDecl& lookup = api.decls()[0];
  EXPECT_EQ(lookup.kind, InterfaceDecl::Kind::Action);
  EXPECT_EQ(lookup.params, (std::vector<ValueType>{ValueType::String, ValueType::Int}));
  EXPECT_EQ(lookup.outputs, (std::vector<bool>{false, true}));
  EXPECT_TRUE(lookup.hasOutputs());
  EXPECT_FALSE(lookup.isOutput(0));
  EXPECT_TRUE(lookup.isOutput(1));
  EXPECT_FALSE(lookup.isOutput(2));  // past the parameters
  // The range of an out parameter is its type's.
  EXPECT_EQ(test::span(sources, lookup.paramRanges[1]), "1:27-1:30");
  const InterfaceDecl& dist = api.decls()[1];
  EXPECT_EQ(dist.kind, InterfaceDecl::Kind::Internal);
  EXPECT_EQ(dist.name, "mylib.dist");
  EXPECT_EQ(test::span(sources, dist.nameRange), "2:10-2:20");
  EXPECT_EQ(dist.params, (std::vector<ValueType>{ValueType::Int, ValueType::Int, ValueType::Float}));
  EXPECT_EQ(dist.outputs, (std::vector<bool>{false, false, true}));
  EXPECT_EQ(dist.cycles, std::optional<std::uint32_t>(20));
  EXPECT_EQ(api.decls()[2].outputs, (std::vector<bool>{true}));
  EXPECT_FALSE(api.decls()[3].hasOutputs());
  EXPECT_EQ(api.action("mylib.dist", 3), &dist);
  EXPECT_EQ(api.action("lookup", 2), &lookup);
  EXPECT_EQ(api.action("mylib.dist", 2), nullptr);
  EXPECT_EQ(api.find(InterfaceDecl::Kind::Action, "mylib.dist", 3), nullptr);
  EXPECT_EQ(actionKind("mylib.dist"), InterfaceDecl::Kind::Internal);
  EXPECT_EQ(actionKind("lookup"), InterfaceDecl::Kind::Action);
}

// A mode other than `out`, `out` outside an action, an internal action
// without a library, and an action with one are errors that drop the
// declaration.
TEST(Parser, InterfaceOutParameterErrors) {
  SourceManager sources;
  test::CollectingConsumer consumer;
  DiagnosticEngine diags(consumer);
  FileId file = sources.addBuffer("bad.asi",
                                  "action a(in int).\n"
                                  "percept b(out int).\n"
                                  "internal c(out int).\n"
                                  "action d.e(out int).\n"
                                  "action f(int, out int).\n");
  Interface api;
  parseInterface(file, sources, diags, api);
  ASSERT_EQ(consumer.size(), 4u) << test::dump(consumer);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(consumer[k].id, DiagId::InvalidInterfaceDecl) << k;
  EXPECT_EQ(test::span(sources, consumer[0].range), "1:10-1:12");
  EXPECT_EQ(test::span(sources, consumer[1].range), "2:11-2:14");
  EXPECT_EQ(test::span(sources, consumer[2].range), "3:10-3:11");
  EXPECT_EQ(test::span(sources, consumer[3].range), "4:8-4:11");
  ASSERT_EQ(api.decls().size(), 1u);
  EXPECT_EQ(api.decls()[0].name, "f");
}

}  // namespace
}  // namespace aslc
