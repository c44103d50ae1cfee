// How many cells each plan variable needs: a variable bound to a structure
// or a list holds a copy of it, so its room is the largest term it can meet
// where it may still be unbound. docs/bounds.md gives the rules; frames,
// events and beliefs are sized from them, and code generation lays out its
// frames from the same layout.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "analysis/Program.h"
#include "analysis/TermFlows.h"
#include "support/Diagnostics.h"

namespace aslc::analysis {

struct BeliefBound;

// The runtime builds a term in at most this many cells (on the C stack:
// runtime/src/internal.h, ASLC_SCRATCH_CELLS); a larger one is an error.
inline constexpr unsigned kMaxTermCells = 32;

// Term cells a term needs: one per atomic value, plus one per structure,
// list element and argument inside it; a variable takes what `variable` says.
using VariableCells = std::function<unsigned(const ast::Variable&)>;
unsigned cellsOf(const ast::Term& term, const VariableCells& variable);
// The same with every variable one cell: a term's skeleton.
unsigned cellsOf(const ast::Term& term);

struct VariableSlot {
  unsigned offset = 0;  // the first cell in the frame
  unsigned cells = 1;
};

// A plan's variables in the frame, in order of first occurrence (trigger,
// context, body).
struct FrameLayout {
  std::map<std::string, VariableSlot> variables;
  unsigned cells = 0;
};

struct TermWidths {
  std::vector<FrameLayout> frames;   // per Agent::plans
  std::vector<FrameLayout> clauses;  // per Agent::rules: a clause's variables in the solver

  // The cells `term` takes when plan `plan` builds it (none: a constant of
  // an initial belief or goal).
  unsigned cellsIn(const ast::Term& term, std::optional<std::size_t> plan) const;
  // The cells of a literal's arguments, one after another (a belief, an event).
  unsigned argumentCells(const ast::Term& literal, std::optional<std::size_t> plan) const;
};

// Solves the rooms from `flows` (collectTermFlows). Reports unbounded-term
// where a term can grow beyond kMaxTermCells (a list that a recursion keeps
// extending); `complete` becomes false then. `percepts` carry int and float
// arguments, one cell each. `beliefs` (their counts) bound the solutions
// of a .findall's query, and so its result; without them, or where they
// do not bound it, the result is unbounded-term.
TermWidths computeTermWidths(const Program& program, const TermFlows& flows, const std::vector<Signature>& percepts,
                             DiagnosticEngine& diags, bool& complete, const std::vector<BeliefBound>* beliefs = nullptr);

}  // namespace aslc::analysis
