// The plan checks: goals no plan handles, plans hidden behind an earlier
// plan, plans whose event never happens, contexts that can never hold.
#include <algorithm>
#include <functional>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "analysis/Checks.h"
#include "frontend/AstWalk.h"
#include "support/DiagnosticBuffer.h"
#include "analysis/PlanCheckTerms.h"

namespace aslc::analysis {

namespace {

using namespace ast;

// A literal naming a fixed predicate that can be a belief or a goal: not a
// variable, not `true`/`false`, not an internal action.
const Literal* predicateLiteral(const Term& t) {
  const auto* l = t.as<Literal>();
  if (!l || l->isInternalAction()) return nullptr;
  return l->functorKind == FunctorKind::Atom || l->functorKind == FunctorKind::QuotedAtom ? l : nullptr;
}

// No context, or `true`: the plan applies whenever it is relevant.
bool alwaysApplies(const Plan& plan) {
  if (!plan.context) return true;
  const auto* l = plan.context->as<Literal>();
  return l && l->functorKind == FunctorKind::True;
}

void addSignature(std::set<Signature>& set, const Term& t) {
  if (const Literal* l = predicateLiteral(t)) set.insert(*signatureOf(*l));
}

class PlanChecker {
 public:
  PlanChecker(const Program& program, const SourceManager& sources, DiagnosticEngine& diags)
      : program_(program), agent_(program.agent()), sources_(sources), diags_(diags) {
    collectUses();
  }

  void run() {
    for (const InitialGoal& g : agent_.initialGoals) {
      if (pending_.full()) break;
      checkGoal(*g.literal);
    }
    for (const Rule& r : agent_.rules) {
      if (pending_.full()) break;
      checkContext(*r.body);
    }
    for (std::size_t i = 0; i < agent_.plans.size(); ++i) {
      if (pending_.full()) break;
      checkPlan(i);
    }
    pending_.flush();
  }

 private:
  // What the inventory does not keep apart: test goals (it counts them as
  // belief reads), removals by `-+b`, initial beliefs without rule heads.
  void collectUses() {
    for (const Belief& b : agent_.beliefs) addSignature(initialBeliefs_, *b.literal);
    for (const Plan& p : agent_.plans) {
      if (!p.body) continue;
      forEachFormula(*p.body, [&](const Formula& f) {
        if (f.kind == FormulaKind::Test) addSignature(testsAsked_, *f.term);
        if (f.kind == FormulaKind::RemoveBelief || f.kind == FormulaKind::ReplaceBelief) {
          addSignature(beliefsRemoved_, *f.term);
        }
        const auto* call = f.kind == FormulaKind::Action && f.term ? f.term->as<Literal>() : nullptr;
        if (call && call->functor == ".abolish" && call->args.size() == 1) addSignature(beliefsRemoved_, *call->args[0]);
      });
    }
    for (const auto& [key, plans] : program_.plansByTrigger()) {
      if (key.op == TriggerOp::Add && key.type == TriggerType::Achieve) goalNames_.insert(key.signature.name);
    }
    if (const Interface* interface = program_.interface()) {
      for (const InterfaceDecl& d : interface->decls()) {
        if (d.kind == InterfaceDecl::Kind::Percept) perceptNames_.push_back(d.name);
      }
    }
  }

  void checkPlan(std::size_t index) {
    const Plan& plan = agent_.plans[index];
    checkDead(plan);
    checkSelectable(index);
    if (plan.context) checkContext(*plan.context);
    if (!plan.body) return;
    forEachFormula(*plan.body, [&](const Formula& f) {
      if (f.kind == FormulaKind::Achieve || f.kind == FormulaKind::AchieveAsync) checkGoal(*f.term);
      if (f.kind == FormulaKind::If || f.kind == FormulaKind::While || f.kind == FormulaKind::For) {
        for (const ConditionalBody& branch : f.branches) checkContext(*branch.condition);
      }
    });
  }

  // ---- no-relevant-plan: a goal that no `+!g` trigger unifies with

  void checkGoal(const Term& term) {
    const Literal* goal = predicateLiteral(term);
    if (!goal) return;
    Signature signature = *signatureOf(*goal);
    std::vector<Note> notes;
    // Relevant at signature level; still irrelevant if every trigger
    // clashes with the goal in some argument.
    auto relevant = [&](std::span<const std::size_t> plans) {
      for (std::size_t i : plans) {
        const Literal& trigger = *agent_.plans[i].trigger.literal->as<Literal>();
        auto clash = clashingArgument(*goal, trigger);
        if (!clash) return true;
        notes.push_back({trigger.args[*clash]->range,
                         "a plan for '" + signature.str() + "' is here, but its argument " + std::to_string(*clash + 1) +
                             " '" + text(*trigger.args[*clash]) + "' does not match '" + text(*goal->args[*clash]) +
                             "'"});
      }
      return false;
    };
    // As in Jason, a goal no +!g plan is relevant for fails, and a -!g plan
    // for it handles the failure.
    auto plans = program_.plansFor({TriggerOp::Add, TriggerType::Achieve, signature});
    auto handlers = program_.plansFor({TriggerOp::Remove, TriggerType::Achieve, signature});
    if (relevant(plans) || relevant(handlers)) return;
    if (plans.empty() && handlers.empty()) {
      if (const Plan* other = otherArity(signature)) {
        notes.push_back({other->trigger.range, "a plan for '" + keyOf(other->trigger)->signature.str() + "' is here"});
      }
    }
    // A suggestion compares the name with every handled goal's: the first
    // kSuggested unhandled goals get one, so that a program with thousands
    // of them (each only a warning) is still checked in linear time.
    std::string suggestion;
    if (unhandled_++ < kSuggested) {
      if (goalNameList_.empty()) goalNameList_.assign(goalNames_.begin(), goalNames_.end());
      suggestion = didYouMean(signature.name, goalNameList_);
    }
    pending_.report(DiagId::NoRelevantPlan, goal->range, {text(*goal), suggestion}).notes = std::move(notes);
  }

  // The first plan for a goal of the same name and the nearest other arity.
  const Plan* otherArity(const Signature& signature) const {
    const Plan* best = nullptr;
    std::size_t bestDistance = 0;
    for (const auto& [key, plans] : program_.plansByTrigger()) {
      if (key.op != TriggerOp::Add || key.type != TriggerType::Achieve || key.signature.name != signature.name) continue;
      std::size_t distance = key.signature.arity > signature.arity ? key.signature.arity - signature.arity
                                                                    : signature.arity - key.signature.arity;
      const Plan* first = &agent_.plans[plans.front()];
      // Ties go to the plan written first.
      if (!best || distance < bestDistance || (distance == bestDistance && first < best)) {
        best = first;
        bestDistance = distance;
      }
    }
    return best;
  }

  // ---- unselectable-plan: an earlier plan for the same trigger always applies

  void checkSelectable(std::size_t index) {
    const Plan& plan = agent_.plans[index];
    auto key = keyOf(plan.trigger);
    const auto* later = plan.trigger.literal->as<Literal>();
    if (!key || !later) return;
    for (std::size_t earlierIndex : program_.plansFor(*key)) {
      if (earlierIndex >= index) break;
      const Plan& earlierPlan = agent_.plans[earlierIndex];
      const auto* earlier = earlierPlan.trigger.literal->as<Literal>();
      if (earlier && alwaysApplies(earlierPlan) && subsumes(*earlier, *later)) {
        pending_.report(DiagId::UnselectablePlan, plan.trigger.range, {key->str()})
            .note(earlierPlan.trigger.range, "this plan always applies first");
        return;
      }
    }
  }

  // ---- dead-plan: nothing raises the plan's event

  void checkDead(const Plan& plan) {
    auto key = keyOf(plan.trigger);
    if (!key || key->op == TriggerOp::GoalState) return;
    const Inventory& inventory = program_.inventory();
    const Signature& s = key->signature;
    bool dead = false;
    std::vector<Note> notes;
    switch (key->type) {
      case TriggerType::Achieve: dead = !inventory.goalsPosted.contains(s); break;
      case TriggerType::Test: dead = !testsAsked_.contains(s); break;
      case TriggerType::Belief:
        if (program_.percept(s)) return;
        dead = key->op == TriggerOp::Add ? !inventory.beliefsAdded.contains(s) && !initialBeliefs_.contains(s)
                                         : !beliefsRemoved_.contains(s);
        // The name check looks at reads only; a misspelt percept in a
        // trigger shows up here.
        if (const InterfaceDecl* d = similarPercept(s)) {
          notes.push_back({d->nameRange, "percept '" + d->name + "/" + std::to_string(d->params.size()) +
                                             "' is declared here"});
        }
        break;
    }
    if (dead && key->type == TriggerType::Belief) noEnvironmentNote(notes);
    if (dead) pending_.report(DiagId::DeadPlan, plan.trigger.range, {key->str()}).notes = std::move(notes);
  }

  // Without an interface the agent has no environment, as in Jason: a
  // belief it never adds itself is never there. Say so, since a program
  // written for an environment gets this warning for every percept.
  void noEnvironmentNote(std::vector<Note>& notes) const {
    if (!program_.interface()) {
      notes.push_back({{}, "no interface is given, so no belief comes from an environment (declare percepts with "
                           "--interface FILE.asi or --board)"});
    }
  }

  // ---- context-never-holds: a conjunct no belief can ever match

  void checkContext(const Term& context) {
    if (const Literal* l = neverHolds(context)) {
      std::vector<Note> notes;
      noEnvironmentNote(notes);
      pending_.report(DiagId::ContextNeverHolds, l->range, {signatureOf(*l)->str()}).notes = std::move(notes);
    }
  }

  // A literal that makes `t` false whatever the belief base holds, or null.
  const Literal* neverHolds(const Term& t) const {
    if (const auto* b = t.as<Binary>()) {
      if (b->op == BinaryOp::And) {
        const Literal* l = neverHolds(*b->lhs);
        return l ? l : neverHolds(*b->rhs);
      }
      if (b->op == BinaryOp::Or) {
        const Literal* l = neverHolds(*b->lhs);
        return l && neverHolds(*b->rhs) ? l : nullptr;
      }
      return nullptr;
    }
    const Literal* l = predicateLiteral(t);  // `not b` is a Unary and never gets here
    if (!l) return nullptr;
    Signature s = *signatureOf(*l);
    return program_.agentManaged(s) || mayBePercept(s) ? nullptr : l;
  }

  // A declared percept, or close enough to one that the name check reports
  // the read as a misspelt percept.
  bool mayBePercept(const Signature& s) const { return program_.percept(s) || similarPercept(s); }

  // A percept declared with the same name and another arity, or with a
  // close name, as the name check finds them. The name check leaves `~b`
  // alone: it is no percept, nor a misspelling of one.
  const InterfaceDecl* similarPercept(const Signature& s) const {
    const Interface* interface = program_.interface();
    if (!interface || s.name.starts_with("~")) return nullptr;
    std::string_view name = closestName(s.name, perceptNames_);
    for (const InterfaceDecl& d : interface->decls()) {
      if (d.kind == InterfaceDecl::Kind::Percept && d.name == s.name) return &d;
    }
    for (const InterfaceDecl& d : interface->decls()) {
      if (d.kind == InterfaceDecl::Kind::Percept && !name.empty() && d.name == name) return &d;
    }
    return nullptr;
  }

  std::string text(const Term& t) const { return std::string(sources_.text(t.range)); }

  const Program& program_;
  const Agent& agent_;
  const SourceManager& sources_;
  DiagnosticEngine& diags_;
  std::set<Signature> initialBeliefs_;
  std::set<Signature> testsAsked_;
  std::set<Signature> beliefsRemoved_;
  std::set<std::string> goalNames_;        // goals some `+!g` plan handles
  std::vector<std::string_view> goalNameList_;  // the same, for didYouMean (built when first needed)
  static constexpr std::size_t kSuggested = 64;
  std::size_t unhandled_ = 0;              // no-relevant-plan warnings so far
  std::vector<std::string_view> perceptNames_;
  DiagnosticBuffer pending_{diags_};  // source order, although lists are checked one after the other
};

}  // namespace

void checkPlans(const Program& program, const SourceManager& sources, DiagnosticEngine& diags) {
  PlanChecker(program, sources, diags).run();
}

}  // namespace aslc::analysis
