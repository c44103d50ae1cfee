#include "analysis/Program.h"

namespace aslc::analysis {

std::string TriggerKey::str() const { return ast::spelling(op, type) + signature.str(); }

std::optional<TriggerKey> keyOf(const ast::Trigger& trigger) {
  auto signature = signatureOf(*trigger.literal);
  if (!signature) return std::nullopt;
  return TriggerKey{trigger.op, trigger.type, std::move(*signature)};
}

Program::Program(const ast::Agent& agent, const Interface* interface)
    : agent_(agent),
      interface_(interface),
      inventory_(takeInventory(agent)),
      ground_(analysis::groundArguments(agent, GoalBindings::Unknown, interface)) {
  for (std::size_t i = 0; i < agent.plans.size(); ++i) {
    if (auto key = keyOf(agent.plans[i].trigger)) plans_[*key].push_back(i);
  }
}

std::span<const std::size_t> Program::plansFor(const TriggerKey& key) const {
  auto it = plans_.find(key);
  if (it == plans_.end()) return {};
  return it->second;
}

const InterfaceDecl* Program::percept(const Signature& signature) const {
  return interface_ ? interface_->find(InterfaceDecl::Kind::Percept, signature.name, signature.arity) : nullptr;
}

const InterfaceDecl* Program::action(const Signature& signature) const {
  return interface_ ? interface_->action(signature.name, signature.arity) : nullptr;
}

bool Program::agentManaged(const Signature& signature) const {
  return inventory_.beliefsDeclared.contains(signature) || inventory_.beliefsAdded.contains(signature);
}

}  // namespace aslc::analysis
