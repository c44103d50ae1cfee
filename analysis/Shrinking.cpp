#include "analysis/Shrinking.h"

#include <algorithm>

namespace aslc::analysis {

using namespace ast;

namespace {

bool contains(const Term& t, const std::string& part) {
  if (const auto* v = t.as<Variable>()) return v->name == part;
  auto any = [&](const std::vector<TermPtr>& terms) {
    return std::any_of(terms.begin(), terms.end(), [&](const TermPtr& x) { return contains(*x, part); });
  };
  if (const auto* l = t.as<Literal>()) return any(l->args);
  if (const auto* l = t.as<List>()) return any(l->elements) || (l->tail && contains(*l->tail, part));
  return false;
}

}  // namespace

bool properPart(const Term& whole, const std::string& part) { return !whole.as<Variable>() && contains(whole, part); }

bool countsDown(std::int64_t guard, std::int64_t step) { return step >= 1 && guard - step >= INT32_MIN; }

std::optional<unsigned> countedCalls(std::int64_t largest, std::int64_t least, std::int64_t step) {
  if (largest < least) return 1u;
  std::int64_t calls = (largest - least) / step + 2;
  if (calls > 0xFFFFFF) return std::nullopt;
  return static_cast<unsigned>(calls);
}

std::optional<std::int64_t> integerConstant(const Term& t) {
  if (const auto* n = t.as<Number>(); n && n->isInteger) return static_cast<std::int64_t>(n->value);
  if (const auto* u = t.as<Unary>(); u && u->op == UnaryOp::Negate) {
    if (auto v = integerConstant(*u->operand)) return -*v;
  }
  return std::nullopt;
}

std::optional<std::int64_t> lowerBound(const Term* context, const std::string& name) {
  if (!context) return std::nullopt;
  const auto* b = context->as<Binary>();
  if (!b) return std::nullopt;
  if (b->op == BinaryOp::And) {
    auto l = lowerBound(b->lhs.get(), name), r = lowerBound(b->rhs.get(), name);
    if (l && r) return std::max(*l, *r);
    return l ? l : r;
  }
  auto isName = [&](const Term& t) {
    const auto* v = t.as<Variable>();
    return v && v->name == name;
  };
  auto bound = [&](const Term& var, const Term& value, bool strict) -> std::optional<std::int64_t> {
    auto c = integerConstant(value);
    if (!isName(var) || !c) return std::nullopt;
    return strict ? *c + 1 : *c;
  };
  switch (b->op) {
    case BinaryOp::Greater: return bound(*b->lhs, *b->rhs, true);
    case BinaryOp::GreaterEqual: return bound(*b->lhs, *b->rhs, false);
    case BinaryOp::Less: return bound(*b->rhs, *b->lhs, true);
    case BinaryOp::LessEqual: return bound(*b->rhs, *b->lhs, false);
    default: return std::nullopt;
  }
}

}  // namespace aslc::analysis
