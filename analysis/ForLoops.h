// `for (query) { body }` as code generation runs it: the solutions of the
// query are found when the loop starts (Jason's semantics) and kept in the
// plan's frame, after its variables, one loop after another. The analysis
// sizes frames with the same layout.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "analysis/Bounds.h"
#include "analysis/LibraryGoals.h"

namespace aslc::analysis {

// A loop keeps at most this many solutions when the belief bounds do not
// bound its query (rules that recurse, or more than kMaxForSolutions);
// more stop the agent with a fault.
inline constexpr unsigned kForSolutions = 16;
inline constexpr unsigned kMaxForSolutions = 64;

struct ForLoop {
  const ast::Formula* formula = nullptr;
  unsigned offset = 0;                 // its first cell in the frame: the loop's state
  unsigned capacity = 0;               // solutions kept
  std::vector<std::string> stored;     // what a solution binds: variables first used in the loop, named in its query
  unsigned solutionCells = 0;          // a solution keeps each stored variable's room, one after another
  std::vector<std::string> locals;     // every variable first used in the loop: unbound before each iteration
  unsigned cells() const { return 1 + capacity * solutionCells; }
};

// The most solutions `query` has (a context's formula): see ForLoop's
// capacity; none through recursive rules, internal-action goals or beyond
// kMaxForSolutions. A .findall's result is sized from it.
std::optional<std::uint64_t> querySolutions(const ast::Term& query, const Program& program,
                                            const std::vector<BeliefBound>& beliefs);

// The calls of the function `.count(Q)` of a term (frontend/StandardLibrary.h)
// or of a plan's context and body. In a plan body each is searched when its
// formula runs, in a context when the search reaches the relation it is
// in, into a frame cell of its own after the loops' (one per call of the
// context and the body).
using aslc::countCalls;
std::vector<const ast::Literal*> countCalls(const ast::Plan& plan);

// The plan's loops in source order; the first starts after the variables
// of `frame` (the plan's layout, whose rooms the solutions keep). An
// internal action in a loop's query has the solutions `library` gives it.
std::vector<ForLoop> forLoops(const ast::Plan& plan, const FrameLayout& frame, const Program& program,
                              const std::vector<BeliefBound>& beliefs, const LibrarySolutions& library);

}  // namespace aslc::analysis
