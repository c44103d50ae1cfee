#include "analysis/TermWidths.h"

#include <algorithm>
#include <set>
#include <utility>

#include "analysis/Annotations.h"
#include "analysis/Bindings.h"
#include "analysis/ForLoops.h"
#include "analysis/TermFlows.h"
#include "analysis/Rules.h"
#include "frontend/AstWalk.h"
#include "frontend/StandardLibrary.h"

namespace aslc::analysis {

using namespace ast;

unsigned cellsOf(const Term& term, const VariableCells& variable) {
  switch (term.kind) {
    case TermKind::Variable: return variable(*term.as<Variable>());
    case TermKind::Literal: {
      unsigned cells = 1;
      if (calledFunction(term)) return cells;  // a function call evaluates to a number
      for (const TermPtr& a : term.as<Literal>()->args) cells += cellsOf(*a, variable);
      return cells;
    }
    case TermKind::List: {
      const auto* l = term.as<List>();
      unsigned cells = 1;  // the [] at the end, or replaced by the tail
      for (const TermPtr& e : l->elements) cells += cellsOf(*e, variable) + 1;
      if (l->tail) cells += cellsOf(*l->tail, variable) - 1;
      return cells;
    }
    default: return 1;  // numbers, strings; an expression evaluates to a number
  }
}

unsigned cellsOf(const Term& term) {
  return cellsOf(term, [](const Variable&) { return 1u; });
}

unsigned TermWidths::cellsIn(const Term& term, std::optional<std::size_t> plan) const {
  return cellsOf(term, [&](const Variable& v) {
    if (!plan || v.anonymous()) return 1u;
    auto it = frames.at(*plan).variables.find(v.name);
    return it == frames[*plan].variables.end() ? 1u : it->second.cells;
  });
}

unsigned TermWidths::argumentCells(const Term& literal, std::optional<std::size_t> plan) const {
  const auto* l = literal.as<Literal>();
  if (!l) return 0;
  unsigned cells = 0;
  for (const TermPtr& a : l->args) cells += cellsIn(*a, plan);
  return cells;
}

namespace {

// The first variable of a structure or list (of a list from element
// `first` on) that may be unbound where it is built (`_` always is); empty
// when it is ground. An expression on an unbound variable fails the
// formula instead, so it does not count.
std::string unboundInside(const Term& t, const Names& bound, std::size_t first = 0) {
  if (const auto* v = t.as<Variable>()) return v->anonymous() ? "_" : bound.contains(v->name) ? "" : v->name;
  std::string found;
  auto visit = [&](const Term& part) {
    if (found.empty()) found = unboundInside(part, bound);
  };
  if (calledFunction(t)) return found;  // evaluated: like an expression
  if (const auto* l = t.as<Literal>()) {
    for (const TermPtr& a : l->args) visit(*a);
  } else if (const auto* list = t.as<List>()) {
    for (std::size_t k = first; k < list->elements.size(); ++k) visit(*list->elements[k]);
    if (list->tail) visit(*list->tail);
  }
  return found;
}

bool compound(const Term& t) { return (t.as<Literal>() && !calledFunction(t)) || t.as<List>(); }

// Widths only grow and stop at kMaxTermCells, so the iteration ends.
class Solver {
 public:
  Solver(const Agent& agent, TermWidths& widths, std::map<Signature, unsigned> annotations,
         std::map<Channel, std::vector<std::size_t>> answers)
      : agent_(agent), widths_(widths), annotations_(std::move(annotations)), answers_(std::move(answers)) {}

  bool changed = false;
  // Bound the solutions of a .findall's query (computeTermWidths).
  const Program* program = nullptr;
  const std::vector<BeliefBound>* beliefs = nullptr;
  std::set<const Literal*> unboundedQueries;  // .findall and .setof calls whose solutions have no bound
  std::map<const Term*, unsigned> tooLarge;  // terms that can exceed the limit, and the cells first seen

  // A variable that may be unbound where it would take a structure with
  // unbound variables inside, or meet another unbound variable: Jason
  // shares them; a compiled variable holds a ground copy.
  struct Sharing {
    std::string what;
    SourceRange written;  // where the structure is built, when elsewhere
  };
  std::map<const Term*, Sharing> shared;

  // The cells `t` takes when plan `plan` builds it; a variable not in
  // `seen` is unbound there (one cell).
  unsigned built(const Term& t, std::size_t plan, const Names* seen = nullptr) {
    if (plan == kNoPlan) return checked(t, cellsOf(t));
    const FrameLayout& frame = scope(plan);
    return checked(t, cellsOf(t, [&](const Variable& v) {
      auto it = frame.variables.find(v.name);
      if (v.anonymous() || it == frame.variables.end() || (seen && !seen->contains(v.name))) return 1u;
      return it->second.cells;
    }));
  }

  // Reports a term that can exceed the limit, and takes the limit instead.
  unsigned checked(const Term& t, unsigned cells) {
    if (cells <= kMaxTermCells) return cells;
    tooLarge.emplace(&t, cells);
    return kMaxTermCells;
  }

  // What argument `k` of the goal `site` posts comes back as: each
  // answering plan's trigger argument, where a variable that is a whole
  // trigger argument the site passes ground has that argument's value (so
  // '+!pair(A, B, [A, B])' answers [x,f(y)] to '!pair(x, f(y), L)' however
  // large other posts make A), any other variable its room.
  unsigned answer(const Use& site, std::size_t k) {
    unsigned widest = 0;
    auto plans = answers_.find(site.channel);
    if (plans == answers_.end()) return 0;
    for (std::size_t plan : plans->second) {
      const Term& head = plan < agent_.plans.size() ? *agent_.plans[plan].trigger.literal
                                                    : *agent_.rules[plan - agent_.plans.size()].head;
      const auto* trigger = head.as<Literal>();
      if (!trigger || k >= trigger->args.size()) continue;
      unsigned cells = cellsOf(*trigger->args[k], [&](const Variable& v) {
        for (std::size_t j = 0; j < trigger->args.size() && j < site.literal->args.size(); ++j) {
          const auto* whole = trigger->args[j]->as<Variable>();
          if (whole && whole->name == v.name && groundIn(*site.literal->args[j], site.bound)) {
            return built(*site.literal->args[j], site.plan);
          }
        }
        auto it = scope(plan).variables.find(v.name);
        return v.anonymous() || it == scope(plan).variables.end() ? 1u : it->second.cells;
      });
      widest = std::max(widest, std::min(cells, kMaxTermCells));
    }
    return widest;
  }

  // Plans first, then the rules' clauses (scope plans + k: rule k).
  FrameLayout& scope(std::size_t index) {
    std::size_t plans = widths_.frames.size();
    return index < plans ? widths_.frames[index] : widths_.clauses[index - plans];
  }

  // Something written to a channel: a literal's arguments built in
  // `scope` (kNoPlan: constants), or a percept's values (no literal: one
  // cell each).
  // `bound`: its variables certainly bound there.
  struct Producer {
    const Literal* literal;
    std::size_t scope;
    std::optional<Names> seen;
    Names bound;
  };

  void produce(const Channel& c, const Literal* literal, std::size_t scope, std::optional<Names> seen = std::nullopt,
               Names bound = {}) {
    producers_[c].push_back({literal, scope, std::move(seen), std::move(bound)});
  }

  // The first round reports the shared variables; they depend on no width,
  // so later rounds need not look again.
  bool firstRound = true;

  void run(const Use& u) {
    // A belief's annotations, matched element by element: each element of a
    // list of `cells` cells takes two fewer.
    if (!u.writes && u.channel.first == Flow::Belief) {
      auto stored = annotations_.find(u.channel.second);
      unsigned list = stored != annotations_.end() ? stored->second : kImpliedAnnotationCells;
      for (const TermPtr& a : u.literal->annotations) receive(*a, list - 2, u.plan, u.bound);
    }
    for (std::size_t k = 0; k < u.literal->args.size(); ++k) {
      const Term& arg = *u.literal->args[k];
      if (u.writes) {
        built(arg, u.plan, u.seen ? &*u.seen : nullptr);  // reports what cannot fit
        continue;
      }
      if (u.channel.first == Flow::GoalAnswer || u.channel.first == Flow::TestAnswer || u.channel.first == Flow::Rule) {
        if (!groundIn(arg, u.bound)) receive(arg, answer(u, k), u.plan, u.bound);
        continue;
      }
      auto written = producers_.find(u.channel);
      if (written == producers_.end()) continue;
      if (const auto* v = arg.as<Variable>()) {
        // A variable takes the widest of what is written (match() below,
        // one producer at a time, does the same): kept per channel and
        // argument until a producer's frame grows, since a belief read by
        // thousands of plans and written by thousands made this quadratic.
        if (v->anonymous() || u.bound.contains(v->name)) continue;
        std::size_t slot = widest(written->second, u.channel, k);
        raise(u.plan, v->name, widest_[slot].cells);
        // Only the first structure with an unbound variable inside is
        // reported for `v` (takesOpen keeps the first).
        if (firstRound && widest_[slot].firstOpen) {
          const Producer& from = written->second[*widest_[slot].firstOpen];
          const Term& value = *from.literal->args[k];
          takesOpen(*v, value, from.bound, value.range);
        }
        continue;
      }
      for (const Producer& from : written->second) {
        if (!from.literal) {
          receive(arg, 1, u.plan, u.bound);
        } else if (k < from.literal->args.size()) {
          match(arg, u.plan, u.bound, *from.literal->args[k], from);
        }
      }
    }
  }

  // A compiled internal action's outputs receive the widest result its
  // inputs allow (frontend/StandardLibrary.h, ResultCells): an element of a
  // list of c cells has at most c - 2, a part of it at most c, lists joined
  // their cells less the [] of all but the last.
  void library(const LibraryCall& c) {
    const CompiledAction* action = findCompiledAction(c.call->functor);
    const auto& args = c.call->args;
    for (const ActionOutput& o : action->outputs) {
      std::size_t k = argumentAt(o.argument, args.size());
      if (k >= args.size()) continue;  // a position this form lacks (`.random(X)`)
      unsigned cells = 1;
      switch (o.cells) {
        case ResultCells::One: break;
        case ResultCells::Element: {
          unsigned list = built(*args[argumentAt(o.from, args.size())], c.plan);
          cells = list > 2 ? list - 2 : 1;
          break;
        }
        case ResultCells::Part: cells = built(*args[argumentAt(o.from, args.size())], c.plan); break;
        case ResultCells::Collected: {
          // One instance of the template per solution, each in a list cell, then [].
          auto n = beliefs ? querySolutions(*args[argumentAt(action->query, args.size())], *program, *beliefs) : std::nullopt;
          if (!n) {
            unboundedQueries.insert(c.call);
            cells = kMaxTermCells;
            break;
          }
          unsigned each = built(*args[argumentAt(o.from, args.size())], c.plan) + 1;
          cells = checked(*c.call, static_cast<unsigned>(*n * each + 1));
          break;
        }
        case ResultCells::Joined: {
          unsigned joined = 1;
          for (std::size_t j = 0; j + 1 < args.size(); ++j) joined += built(*args[j], c.plan) - 1;
          cells = checked(*c.call, joined);
          break;
        }
      }
      receive(*args[k], cells, c.plan, c.bound);
    }
  }

  // A pattern of scope `plan` matched against what `from` writes, shape by
  // shape: a variable takes the cells of the term it meets; where the
  // written term is a variable, the pattern takes that variable's room;
  // different functors never match, so they give nothing.
  void match(const Term& pattern, std::size_t plan, const Names& bound, const Term& value, const Producer& from) {
    const Names* seen = from.seen ? &*from.seen : nullptr;
    if (const auto* v = pattern.as<Variable>()) {
      if (!v->anonymous() && !bound.contains(v->name)) {
        raise(plan, v->name, built(value, from.scope, seen));
        takesOpen(*v, value, from.bound, value.range);
      }
      return;
    }
    if (value.as<Variable>()) return receive(pattern, built(value, from.scope, seen), plan, bound);
    const auto* lp = pattern.as<Literal>();
    const auto* lv = value.as<Literal>();
    if (lp && lv) {
      if (!sameName(*lp, *lv) || lp->args.size() != lv->args.size()) return;
      for (std::size_t k = 0; k < lp->args.size(); ++k) match(*lp->args[k], plan, bound, *lv->args[k], from);
      return;
    }
    const auto* xp = pattern.as<List>();
    const auto* xv = value.as<List>();
    if (xp && xv) matchLists(*xp, 0, plan, bound, *xv, 0, from);
  }

  void matchLists(const List& p, std::size_t i, std::size_t plan, const Names& bound, const List& v, std::size_t j,
                  const Producer& from) {
    for (; i < p.elements.size() && j < v.elements.size(); ++i, ++j) match(*p.elements[i], plan, bound, *v.elements[j], from);
    const Names* seen = from.seen ? &*from.seen : nullptr;
    if (i < p.elements.size()) {
      // The value ends first: its tail (a variable) holds the pattern's rest.
      if (!v.tail) return;
      if (const auto* tail = v.tail->as<List>()) return matchLists(p, i, plan, bound, *tail, 0, from);
      unsigned cells = built(*v.tail, from.scope, seen);
      for (; i < p.elements.size(); ++i) receive(*p.elements[i], cells > 2 ? cells - 2 : 1, plan, bound);
      if (p.tail) receive(*p.tail, cells, plan, bound);
      return;
    }
    if (!p.tail) return;
    if (const auto* tail = p.tail->as<List>()) return matchLists(*tail, 0, plan, bound, v, j, from);
    // The pattern's tail takes the value's rest, a list of its own.
    if (const auto* tail = p.tail->as<Variable>(); tail && !tail->anonymous() && !bound.contains(tail->name)) {
      takesOpen(*tail, v, from.bound, v.range, j);
    }
    unsigned rest = 1;
    for (; j < v.elements.size(); ++j) rest += built(*v.elements[j], from.scope, seen) + 1;
    if (v.tail) rest += built(*v.tail, from.scope, seen) - 1;
    receive(*p.tail, std::min(rest, kMaxTermCells), plan, bound);
  }

  // Unification binds one side's unbound variables to the other side's
  // value: a variable takes the other side's width where that side is
  // ground before the formula; a structure's variables take what the other
  // side's value can leave for them.
  // Arguments are matched left to right, as the runtime does: what one
  // pair binds is bound for the next (`[X, Y] = [[1, 2], X]`).
  void meet(const Term& a, const Term& b, std::size_t plan, Names& bound) {
    const auto* va = a.as<Variable>();
    const auto* vb = b.as<Variable>();
    if (va || vb) {
      const Term& var = va ? a : b;
      const Term& other = va ? b : a;
      sharesIn(*var.as<Variable>(), other, bound);
      if (groundIn(other, bound)) receive(var, built(other, plan), plan, bound);
      if (!var.as<Variable>()->anonymous()) receive(other, built(var, plan), plan, bound);
      // Matched: both sides are ground now.
      for (const Term* side : {&a, &b}) {
        forEachVariable(*side, [&](const std::string& name, SourceRange) { bound.insert(name); });
      }
      return;
    }
    const auto* la = a.as<Literal>();
    const auto* lb = b.as<Literal>();
    if (la && lb && sameName(*la, *lb) && la->args.size() == lb->args.size()) {
      for (std::size_t k = 0; k < la->args.size(); ++k) meet(*la->args[k], *lb->args[k], plan, bound);
      return;
    }
    const auto* xa = a.as<List>();
    const auto* xb = b.as<List>();
    if (xa && xb) meetLists(*xa, 0, *xb, 0, plan, bound);
  }

 private:
  // `v`, unbound, takes `value` (from element `first` on, for a list's
  // rest), built where the variables `ground` are bound.
  void takesOpen(const Variable& v, const Term& value, const Names& ground, SourceRange written, std::size_t first = 0) {
    if (!compound(value)) return;
    std::string inside = unboundInside(value, ground, first);
    if (inside.empty()) return;
    shared.try_emplace(&v, Sharing{"'" + v.name + "' may be bound here to a structure with '" + inside + "' unbound inside",
                                   written});
  }

  // `var = other` in a formula or condition, with `bound` bound before it.
  void sharesIn(const Variable& var, const Term& other, const Names& bound) {
    if (var.anonymous() || bound.contains(var.name)) return;
    const auto* v = other.as<Variable>();
    if (!v) return takesOpen(var, other, bound, {});
    if (v->anonymous() || v->name == var.name || bound.contains(v->name)) return;
    shared.try_emplace(&var, Sharing{"'" + var.name + "' and '" + v->name + "' may both be unbound here, and '=' would make "
                                     "them one variable", {}});
  }

  void raise(std::size_t plan, const std::string& name, unsigned cells) {
    if (plan == kNoPlan) return;
    auto it = scope(plan).variables.find(name);
    if (it == scope(plan).variables.end() || cells <= it->second.cells) return;
    it->second.cells = std::min(cells, kMaxTermCells);
    changed = true;
    // What this scope writes may be wider now.
    auto writes = writtenBy_.find(plan);
    if (writes == writtenBy_.end()) return;
    for (std::size_t slot : writes->second) widest_[slot].stale = true;
  }

  // The slot of widest_ that holds the most cells argument `k` of what
  // `producers` (those of `channel`) write can take (a percept's value one
  // cell), brought up to date.
  std::size_t widest(const std::vector<Producer>& producers, const Channel& channel, std::size_t k) {
    auto [it, added] = slots_.try_emplace({channel, k}, widest_.size());
    if (added) {
      Widest fresh;
      for (std::size_t i = 0; i < producers.size(); ++i) {
        const Producer& from = producers[i];
        if (from.literal && from.scope != kNoPlan) writtenBy_[from.scope].push_back(it->second);
        if (fresh.firstOpen || !from.literal || k >= from.literal->args.size()) continue;
        const Term& value = *from.literal->args[k];
        if (compound(value) && !unboundInside(value, from.bound).empty()) fresh.firstOpen = i;
      }
      widest_.push_back(fresh);
    }
    Widest& w = widest_[it->second];
    if (!w.stale) return it->second;
    w.cells = 0;
    for (const Producer& from : producers) {
      if (!from.literal) {
        w.cells = std::max(w.cells, 1u);
      } else if (k < from.literal->args.size()) {
        w.cells = std::max(w.cells, built(*from.literal->args[k], from.scope, from.seen ? &*from.seen : nullptr));
      }
    }
    w.stale = false;
    return it->second;
  }

  // `pattern` matched against a value of `cells` cells.
  void receive(const Term& pattern, unsigned cells, std::size_t plan, const Names& bound) {
    if (const auto* v = pattern.as<Variable>()) {
      if (!v->anonymous() && !bound.contains(v->name)) raise(plan, v->name, cells);
      return;
    }
    // Every other variable of the pattern takes at least one cell.
    unsigned skeleton = cellsOf(pattern);
    unsigned room = cells > skeleton ? cells - skeleton + 1 : 1;
    forEachVariable(pattern, [&](const std::string& name, SourceRange) {
      if (!bound.contains(name)) raise(plan, name, room);
    });
  }

  // Element by element; where one list ends in a tail, the other's
  // remaining elements (and tail) are its value.
  void meetLists(const List& a, std::size_t i, const List& b, std::size_t j, std::size_t plan, Names& bound) {
    for (; i < a.elements.size() && j < b.elements.size(); ++i, ++j) {
      meet(*a.elements[i], *b.elements[j], plan, bound);
    }
    const List* longer = i < a.elements.size() ? &a : j < b.elements.size() ? &b : nullptr;
    const List* shorter = longer == &a ? &b : &a;
    if (!longer) {
      if (a.tail && b.tail) meet(*a.tail, *b.tail, plan, bound);
      return;
    }
    if (!shorter->tail) return;  // lengths differ: no match
    std::size_t from = longer == &a ? i : j;
    if (const auto* tail = shorter->tail->as<List>()) return meetLists(*longer, from, *tail, 0, plan, bound);
    // The rest of the longer list: its cells as a list of its own.
    unsigned rest = 1;
    bool ground = true;
    for (std::size_t k = from; k < longer->elements.size(); ++k) {
      rest += built(*longer->elements[k], plan) + 1;
      ground = ground && groundIn(*longer->elements[k], bound);
    }
    if (longer->tail) {
      rest += built(*longer->tail, plan) - 1;
      ground = ground && groundIn(*longer->tail, bound);
    }
    rest = std::min(rest, kMaxTermCells);
    if (ground) receive(*shorter->tail, rest, plan, bound);
    const auto* tailVar = shorter->tail->as<Variable>();
    if (tailVar && !tailVar->anonymous() && !bound.contains(tailVar->name)) takesOpen(*tailVar, *longer, bound, {}, from);
    if (tailVar && !tailVar->anonymous()) {
      unsigned tail = built(*shorter->tail, plan);
      for (std::size_t k = from; k < longer->elements.size(); ++k) receive(*longer->elements[k], tail > 2 ? tail - 2 : 1, plan, bound);
      if (longer->tail) receive(*longer->tail, tail, plan, bound);
    }
  }

  const Agent& agent_;
  TermWidths& widths_;
  std::map<Signature, unsigned> annotations_;  // storedAnnotations()
  std::map<Channel, std::vector<std::size_t>> answers_;
  std::map<Channel, std::vector<Producer>> producers_;
  struct Widest {
    unsigned cells = 0;
    bool stale = true;
    std::optional<std::size_t> firstOpen;  // the first producer whose value has an unbound variable inside
  };
  std::map<std::pair<Channel, std::size_t>, std::size_t> slots_;  // (channel, argument) -> widest_
  std::vector<Widest> widest_;
  std::map<std::size_t, std::vector<std::size_t>> writtenBy_;  // scope -> the widest_ its writes feed
};

// What a scope's variables occur in, in order: a plan's trigger, context
// and body; a clause's head and body.
struct Occurrences {
  const Term* first;
  const Term* second;
  const Body* body;
  template <typename Fn>
  void forEach(Fn&& fn) const {
    if (first) forEachVariable(*first, fn);
    if (second) forEachVariable(*second, fn);
    if (body) forEachVariable(*body, fn);
  }
};

FrameLayout layoutOf(const Occurrences& in) {
  FrameLayout layout;
  in.forEach([&](const std::string& name, SourceRange) {
    if (layout.variables.emplace(name, VariableSlot{}).second) ++layout.cells;
  });
  return layout;
}

FrameLayout initialLayout(const Plan& plan) {
  return layoutOf({plan.trigger.literal.get(), plan.context.get(), plan.body ? &*plan.body : nullptr});
}
FrameLayout initialLayout(const Term& head, const Term* body) { return layoutOf({&head, body, nullptr}); }

// Offsets in order of first occurrence, now that the widths are known.
void placeVariables(const Occurrences& in, FrameLayout& layout) {
  std::set<std::string> placed;
  layout.cells = 0;
  in.forEach([&](const std::string& name, SourceRange) {
    if (!placed.insert(name).second) return;
    VariableSlot& slot = layout.variables.at(name);
    slot.offset = layout.cells;
    layout.cells += slot.cells;
  });
}

}  // namespace

TermWidths computeTermWidths(const Program& program, const TermFlows& collected, const std::vector<Signature>& percepts,
                             DiagnosticEngine& diags, bool& complete, const std::vector<BeliefBound>* beliefs) {
  const Agent& agent = program.agent();
  TermWidths widths;
  for (const Plan& plan : agent.plans) widths.frames.push_back(initialLayout(plan));
  for (const Rule& rule : agent.rules) widths.clauses.push_back(initialLayout(*rule.head, rule.body.get()));

  const std::vector<Use>& uses = collected.uses;

  Solver solver(agent, widths, storedAnnotations(agent), collected.answers);
  solver.program = &program;
  solver.beliefs = beliefs;
  // What each channel carries: constants, percepts, and the plans' and
  // clauses' writes.
  auto constants = [&](Flow flow, const Term& literal) {
    const auto* l = literal.as<Literal>();
    auto sig = l ? signatureOf(*l) : std::nullopt;
    if (!sig) return;
    for (const TermPtr& a : l->args) solver.built(*a, kNoPlan);  // reports what cannot fit
    solver.produce({flow, *sig}, l, kNoPlan);
  };
  for (const Belief& b : agent.beliefs) constants(Flow::Belief, *b.literal);
  for (const InitialGoal& g : agent.initialGoals) constants(Flow::Goal, *g.literal);
  for (const Signature& p : percepts) solver.produce({Flow::Belief, p}, nullptr, kNoPlan);
  for (const Use& u : uses) {
    if (u.writes) solver.produce(u.channel, u.literal, u.plan, u.seen, u.bound);
  }
  do {
    solver.changed = false;
    for (const Use& u : uses) solver.run(u);
    for (const Meet& m : collected.meets) {
      Names bound = m.bound;
      solver.meet(*m.lhs, *m.rhs, m.plan, bound);
    }
    for (const LibraryCall& c : collected.libraryCalls) solver.library(c);
    solver.firstRound = false;
  } while (solver.changed);

  for (const auto& [term, plan] : collected.printed) solver.built(*term, plan);
  for (const auto& [term, cells] : solver.tooLarge) {
    complete = false;
    diags.report(DiagId::UnboundedTerm, term->range, {std::to_string(kMaxTermCells)})
        .note({}, "a variable bound to a structure or list holds a copy of it; a list that a recursion keeps extending "
                  "has no static bound");
  }
  for (const Literal* call : solver.unboundedQueries) {
    complete = false;
    diags.report(DiagId::UnboundedTerm, call->range, {std::to_string(kMaxTermCells)})
        .note({}, "its list holds one term per solution of its query, and the solutions have no static bound (a rule "
                  "that recurses, or more than " + std::to_string(kMaxForSolutions) + ")");
  }
  std::vector<std::pair<const Term*, Solver::Sharing>> shared(solver.shared.begin(), solver.shared.end());
  std::sort(shared.begin(), shared.end(), [](const auto& x, const auto& y) { return x.first->range.begin < y.first->range.begin; });
  for (const auto& [variable, sharing] : shared) {
    auto diag = diags.report(DiagId::SharedVariable, variable->range, {sharing.what});
    if (sharing.written.valid()) diag.note(sharing.written, "the structure is built here");
  }
  for (std::size_t i = 0; i < agent.plans.size(); ++i) {
    const Plan& plan = agent.plans[i];
    placeVariables({plan.trigger.literal.get(), plan.context.get(), plan.body ? &*plan.body : nullptr}, widths.frames[i]);
  }
  for (std::size_t k = 0; k < agent.rules.size(); ++k) {
    placeVariables({agent.rules[k].head.get(), agent.rules[k].body.get(), nullptr}, widths.clauses[k]);
  }
  return widths;
}

}  // namespace aslc::analysis
