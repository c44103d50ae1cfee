#include "frontend/Interface.h"

namespace aslc {

std::string_view spelling(ValueType type) {
  switch (type) {
    case ValueType::Int: return "int";
    case ValueType::Float: return "float";
    case ValueType::Atom: return "atom";
    case ValueType::String: return "string";
    case ValueType::Term: return "term";
  }
  return "term";
}

std::string_view spelling(InterfaceDecl::Kind kind) {
  switch (kind) {
    case InterfaceDecl::Kind::Action: return "action";
    case InterfaceDecl::Kind::Internal: return "internal action";
    case InterfaceDecl::Kind::Percept: return "percept";
    case InterfaceDecl::Kind::Belief: return "belief";
    case InterfaceDecl::Kind::Budget: return "budget";
  }
  return "action";
}

bool InterfaceDecl::hasOutputs() const {
  for (bool out : outputs) {
    if (out) return true;
  }
  return false;
}

const InterfaceDecl* Interface::add(InterfaceDecl decl) {
  Key key{decl.kind, decl.name, decl.params.size(), decl.phase};
  if (auto it = index_.find(key); it != index_.end()) return &decls_[it->second];
  index_.emplace(std::move(key), decls_.size());
  decls_.push_back(std::move(decl));
  return nullptr;
}

const InterfaceDecl* Interface::find(InterfaceDecl::Kind kind, std::string_view name, std::size_t arity,
                                     std::string_view phase) const {
  auto it = index_.find(Key{kind, std::string(name), arity, std::string(phase)});
  return it == index_.end() ? nullptr : &decls_[it->second];
}

InterfaceDecl::Kind actionKind(std::string_view name) {
  return name.find('.') != std::string_view::npos ? InterfaceDecl::Kind::Internal : InterfaceDecl::Kind::Action;
}

const InterfaceDecl* Interface::action(std::string_view name, std::size_t arity) const { return find(actionKind(name), name, arity); }

}  // namespace aslc
