#include "analysis/Declarations.h"

#include <algorithm>

namespace aslc::analysis {

using namespace ast;

namespace {

// A positive integer; one past 32 bits is malformed too (and the lexer has
// reported it).
std::optional<std::uint32_t> positiveInteger(const Term& t) {
  const auto* n = t.as<Number>();
  if (!n || !n->isInteger || n->value < 1 || n->value > 2147483647.0) return std::nullopt;
  return static_cast<std::uint32_t>(n->value);
}

bool knownBudget(std::string_view name) {
  return std::find(std::begin(kBudgetNames), std::end(kBudgetNames), name) != std::end(kBudgetNames);
}

void unknownBudget(const std::string& name, SourceRange range, DiagnosticEngine& diags) {
  if (name == "cycles") {
    diags.report(DiagId::InvalidDeclaration, range,
                 {"a cycle budget names its phase: '{ budget(cycles(plan_selection), N) }', or in an interface file "
                  "'budget cycles(plan_selection, N).'"});
    return;
  }
  diags.report(DiagId::InvalidDeclaration, range,
               {"unknown budget '" + name + "'; expected ram_bytes, intentions, events, stack_depth or beliefs" +
                didYouMean(name, kBudgetNames)});
}

// A cycle budget's phase, or an error.
bool knownPhase(const std::string& phase, SourceRange range, DiagnosticEngine& diags) {
  if (std::find(std::begin(kCyclePhases), std::end(kCyclePhases), phase) != std::end(kCyclePhases)) return true;
  diags.report(DiagId::InvalidDeclaration, range,
               {"unknown phase '" + phase + "'; expected belief_update, plan_selection, intention_step or reasoning_cycle" +
                didYouMean(phase, kCyclePhases)});
  return false;
}

// `{ capacity(name/arity, N) }`, `{ depth(name/arity, N) }`
void predicateDirective(const Literal& d, std::map<Signature, Declared>& out, DiagnosticEngine& diags) {
  const Binary* predicate = d.args.size() == 2 ? d.args[0]->as<Binary>() : nullptr;
  const Literal* name = predicate && predicate->op == BinaryOp::Divide ? predicate->lhs->as<Literal>() : nullptr;
  auto arity = predicate ? positiveInteger(*predicate->rhs) : std::nullopt;
  if (predicate && !arity) {
    if (const auto* n = predicate->rhs->as<Number>(); n && n->isInteger && n->value == 0) arity = 0;
  }
  auto value = d.args.size() == 2 ? positiveInteger(*d.args[1]) : std::nullopt;
  if (!name || !name->args.empty() || !arity || !value) {
    diags.report(DiagId::InvalidDeclaration, d.range,
                 {"expected '{ " + d.functor + "(name/arity, N) }' with N a positive integer"});
    return;
  }
  Signature signature{predicateName(*name), *arity};
  out[signature] = {*value, d.range};
}

// `{ budget(name, N) }`, `{ budget(cycles(PHASE), N) }`
void budgetDirective(const Literal& d, Declarations& out, DiagnosticEngine& diags) {
  const Literal* name = d.args.size() == 2 ? d.args[0]->as<Literal>() : nullptr;
  auto value = d.args.size() == 2 ? positiveInteger(*d.args[1]) : std::nullopt;
  const Literal* phase = name && name->functor == "cycles" && name->args.size() == 1 ? name->args[0]->as<Literal>() : nullptr;
  if (phase && phase->args.empty() && value) {
    if (knownPhase(phase->functor, phase->range, diags)) out.cycleBudgets[phase->functor] = {*value, d.range};
    return;
  }
  if (!name || !name->args.empty() || !value) {
    diags.report(DiagId::InvalidDeclaration, d.range,
                 {"expected '{ budget(name, N) }' or '{ budget(cycles(phase), N) }' with N a positive integer"});
    return;
  }
  if (!knownBudget(name->functor)) {
    unknownBudget(name->functor, name->range, diags);
    return;
  }
  out.budgets[name->functor] = {*value, d.range};
}

}  // namespace

Declarations collectDeclarations(const Program& program, DiagnosticEngine& diags) {
  Declarations out;
  if (const Interface* interface = program.interface()) {
    for (const InterfaceDecl& decl : interface->decls()) {
      if (decl.kind == InterfaceDecl::Kind::Belief && decl.capacity) {
        out.capacities[Signature{decl.name, decl.params.size()}] = {*decl.capacity, decl.range};
      } else if (decl.kind == InterfaceDecl::Kind::Budget && decl.capacity && !decl.phase.empty()) {
        if (knownPhase(decl.phase, decl.nameRange, diags)) out.cycleBudgets[decl.phase] = {*decl.capacity, decl.range};
      } else if (decl.kind == InterfaceDecl::Kind::Budget && decl.capacity) {
        if (knownBudget(decl.name)) {
          out.budgets[decl.name] = {*decl.capacity, decl.range};
        } else {
          unknownBudget(decl.name, decl.nameRange, diags);
        }
      }
    }
  }
  // The agent's own declarations come after the interface's and win.
  for (const Directive& d : program.agent().directives) {
    const auto* l = d.literal ? d.literal->as<Literal>() : nullptr;
    if (!l || d.kind != DirectiveKind::Simple) continue;
    if (l->functor == "capacity") predicateDirective(*l, out.capacities, diags);
    if (l->functor == "depth") predicateDirective(*l, out.depths, diags);
    if (l->functor == "budget") budgetDirective(*l, out, diags);
  }
  return out;
}

}  // namespace aslc::analysis
