// Interface files (.asi): the hardware API an agent may use.
//
//   action follow_segment.
//   action set_motors(int, int).
//   action read_distance(out int).             an output: the C code writes it
//   internal mylib.dist(int, int, out int).   a user internal action, in C
//   percept line_position(int).
//   belief visited(int, int)[capacity(64)].   a belief predicate's capacity
//   action follow_segment[cycles(4000)].       the most cycles its body takes
//   budget ram_bytes(512).                     a limit the bounds must meet
//   budget cycles(plan_selection, 2000).       a limit on a phase's cycles
#pragma once

#include <cstdint>
#include <map>
#include <tuple>
#include <string>
#include <optional>
#include <string_view>
#include <vector>

#include "support/SourceManager.h"

namespace aslc {

enum class ValueType : std::uint8_t { Int, Float, Atom, String, Term };
std::string_view spelling(ValueType type);

struct InterfaceDecl {
  enum class Kind : std::uint8_t { Action, Internal, Percept, Belief, Budget };
  Kind kind = Kind::Action;
  std::string name;
  std::vector<ValueType> params;  // a budget has none
  std::vector<bool> outputs;      // per parameter: `out`, written by the C code (actions only)
  std::optional<std::uint32_t> capacity;  // Belief: `[capacity(N)]`; Budget: its value
  std::optional<std::uint32_t> cycles;    // Action, Percept: `[cycles(N)]`, its body's worst case
  std::string phase;                      // Budget: `cycles(PHASE, N)`'s phase
  SourceRange range;      // the whole declaration
  SourceRange nameRange;  // the declared name
  std::vector<SourceRange> paramRanges;

  bool isOutput(std::size_t k) const { return k < outputs.size() && outputs[k]; }
  bool hasOutputs() const;
};
std::string_view spelling(InterfaceDecl::Kind kind);

// What an action formula `name(...)` calls: a user internal action
// (`mylib.dist`, a name with a '.', as in Jason) or an environment action.
InterfaceDecl::Kind actionKind(std::string_view name);

// Everything declared by the interface files given to one compilation.
class Interface {
 public:
  const std::vector<InterfaceDecl>& decls() const { return decls_; }

  // Adds a declaration, unless one of the same kind, name and arity (and
  // budget phase) exists: then returns that one and adds nothing.
  const InterfaceDecl* add(InterfaceDecl decl);
  // The declaration of `name` with `arity` parameters (a cycle budget: of
  // `phase`), or null.
  const InterfaceDecl* find(InterfaceDecl::Kind kind, std::string_view name, std::size_t arity,
                            std::string_view phase = {}) const;
  // The declaration an action formula `name(...)` calls (actionKind), or null.
  const InterfaceDecl* action(std::string_view name, std::size_t arity) const;

 private:
  using Key = std::tuple<InterfaceDecl::Kind, std::string, std::size_t, std::string>;
  std::vector<InterfaceDecl> decls_;
  std::map<Key, std::size_t, std::less<>> index_;
};

}  // namespace aslc
