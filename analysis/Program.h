// The program as the analyses see it: the agent's plans indexed by trigger,
// the interface it is checked against, and where each predicate is used.
#pragma once

#include <map>
#include <optional>
#include <span>
#include <vector>

#include "analysis/Bindings.h"
#include "frontend/Ast.h"
#include "frontend/Interface.h"
#include "frontend/Inventory.h"
#include "frontend/Signature.h"

namespace aslc::analysis {

// What a plan's trigger reacts to: `+!g/1`, `-b/2`, ...
struct TriggerKey {
  ast::TriggerOp op = ast::TriggerOp::Add;
  ast::TriggerType type = ast::TriggerType::Belief;
  Signature signature;
  auto operator<=>(const TriggerKey&) const = default;
  std::string str() const;  // "+!g/1"
};

std::optional<TriggerKey> keyOf(const ast::Trigger& trigger);

class Program {
 public:
  // `interface` is null when no interface file was given: actions are then
  // inferred from their uses.
  Program(const ast::Agent& agent, const Interface* interface);

  const ast::Agent& agent() const { return agent_; }
  const Interface* interface() const { return interface_; }
  const Inventory& inventory() const { return inventory_; }

  // Indices into agent().plans of the plans for `key`, in source order.
  std::span<const std::size_t> plansFor(const TriggerKey& key) const;
  const std::map<TriggerKey, std::vector<std::size_t>>& plansByTrigger() const { return plans_; }

  // A declared percept, or (without an interface) null.
  const InterfaceDecl* percept(const Signature& signature) const;
  // A declared action, or (named `lib.name`) user internal action.
  const InterfaceDecl* action(const Signature& signature) const;
  // True if the agent itself can hold `signature` as a belief: initial
  // beliefs, rule heads, beliefs it adds.
  bool agentManaged(const Signature& signature) const;

  // The goal arguments every poster passes ground, counting only what is
  // certainly bound (a finished `!g` binds nothing for sure).
  const GroundArguments& groundArguments() const { return ground_; }

 private:
  const ast::Agent& agent_;
  const Interface* interface_;
  Inventory inventory_;
  std::map<TriggerKey, std::vector<std::size_t>> plans_;
  GroundArguments ground_;
};

}  // namespace aslc::analysis
