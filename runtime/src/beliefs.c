/* The belief base: per predicate a count and a fixed array of beliefs, newest
 * first (Jason adds at the front), and the events their changes raise. */
#include "internal.h"
#include "loop_bound.h"

/* A predicate the agent can never hold has no storage at all. */
static uint32_t held(const aslc_predicate *d) { return d->store ? d->store[0] : 0; }

static aslc_cell *slot(const aslc_predicate *d, uint32_t index) {
  return (aslc_cell *)(d->store + 1) + index * d->cells;
}

/* A predicate with rules (rt.h, aslc_rule): how many of its beliefs are in
 * each group after the first. The store holds the groups in order, group 0
 * (what was added at run time) in front. */
static uint32_t *group_counts(const aslc_predicate *d) { return d->store + 1 + d->capacity * d->cells * 2u; }

void aslc_rt_belief_group(const aslc_program *p, uint32_t predicate, uint32_t group, uint32_t *from, uint32_t *to) {
  const aslc_predicate *d = &p->predicates[predicate];
  uint32_t end = held(d);
  for (uint32_t g = d->groups; g > group; --g) {
    ASLC_LOOP_BOUND(ASLC_BOUND_GROUPS);
    end -= group_counts(d)[g - 1];
  }
  *to = end;
  *from = group == 0 ? 0 : end - group_counts(d)[group - 1];
}

/* Belief `index` leaves: its group has one fewer. */
static void leave_group(const aslc_predicate *d, uint32_t index) {
  uint32_t start = d->store[0];
  for (uint32_t g = d->groups; g > 0; --g) {
    ASLC_LOOP_BOUND(ASLC_BOUND_GROUPS);
    start -= group_counts(d)[g - 1];
    if (index >= start) {
      group_counts(d)[g - 1]--;
      return;
    }
  }
}

static bool same_args(const aslc_predicate *d, const aslc_cell *a, const aslc_cell *b) {
  for (uint32_t k = 0, at = 0; k < d->arity; ++k) {
    ASLC_LOOP_BOUND(ASLC_BOUND_ARGUMENTS); /* each argument is a cell at least */
    if (!aslc_rt_equal(a + at, b + at)) return false;
    at += a[at].size;
  }
  return true;
}

static bool holds(const aslc_predicate *d, const aslc_cell *args) {
  for (uint32_t i = 0; i < held(d); ++i) {
    ASLC_LOOP_BOUND(ASLC_BOUND_BELIEFS);
    if (same_args(d, slot(d, i), args)) return true;
  }
  return false;
}

/* Adds a belief at the front; a full predicate faults instead. */
static bool insert_front(const aslc_program *p, const aslc_predicate *d, const aslc_cell *args) {
  uint32_t n = held(d);
  if (n >= d->capacity) {
    aslc_rt_fault(p, ASLC_FAULT_BELIEFS_FULL);
    return false;
  }
  if (d->cells) {
    __builtin_memmove(slot(d, 1), slot(d, 0), n * d->cells * sizeof(aslc_cell));
    __builtin_memcpy(slot(d, 0), args, d->cells * sizeof(aslc_cell));
  }
  d->store[0] = n + 1;
  p->state->beliefs_held++;
  return true;
}

static void remove_at(const aslc_program *p, const aslc_predicate *d, uint32_t index) {
  uint32_t n = d->store[0];
  if (d->groups) leave_group(d, index);
  if (d->cells) __builtin_memmove(slot(d, index), slot(d, index + 1), (n - index - 1) * d->cells * sizeof(aslc_cell));
  d->store[0] = n - 1;
  p->state->beliefs_held--;
}

/* Posts the event of a belief change: internal (the intention waits) when a
 * plan body made it, external otherwise and only if a plan is relevant. A
 * .wait for it sees it either way. */
static bool post_change(const aslc_program *p, const aslc_predicate *d, uint32_t trigger, const aslc_cell *args,
                        uint32_t owner) {
  /* No trigger: nothing reacts, nothing waits for it, and no plan body makes this change. */
  if (trigger == ASLC_NONE) return true;
  aslc_rt_notice(p, trigger, args);
  if (owner == ASLC_NONE && !p->triggers[trigger].has_plans) return true;
  if (d->cells > p->event_cells) {
    aslc_rt_fault(p, ASLC_FAULT_TERM_TOO_LARGE);
    return false;
  }
  aslc_event *e = aslc_rt_reserve_event(p, trigger, owner, ASLC_NONE, false);
  if (!e) return false;
  if (d->cells) __builtin_memcpy(e->args, args, d->cells * sizeof(aslc_cell));
  return true;
}

/* Removes belief `index` and posts its -b event (see post_change);
 * `bare`: the event carries no annotations (.abolish). */
static bool remove_posting(const aslc_program *p, const aslc_predicate *d, uint32_t index, uint32_t owner, bool bare) {
  aslc_cell removed[ASLC_SCRATCH_CELLS];
  if (d->cells > ASLC_SCRATCH_CELLS) {
    aslc_rt_fault(p, ASLC_FAULT_TERM_TOO_LARGE);
    return false;
  }
  if (d->cells) __builtin_memcpy(removed, slot(d, index), d->cells * sizeof(aslc_cell));
  if (bare && (d->flags & ASLC_PREDICATE_ANNOTATED)) {
    *(aslc_cell *)aslc_rt_skip(removed, d->arity) = (aslc_cell){ASLC_NIL, 0, 1, 0};
  }
  remove_at(p, d, index);
  return post_change(p, d, d->remove_trigger, removed, owner);
}

uint32_t aslc_rt_belief_count(const aslc_program *p, uint32_t predicate) { return held(&p->predicates[predicate]); }

/* Unifies a belief's (or a belief event's) arguments with `count` patterns:
 * its arity, or one more, the annotations it must have (a subset of its
 * own). With annotations there may be several ways: `solution` picks one,
 * in Jason's order (0 the first); without, only solution 0 exists. */
static bool match(const aslc_program *p, const aslc_predicate *d, const aslc_cell *args, uint32_t count,
                  const aslc_cell *value, uint32_t solution, aslc_cell *vars, aslc_trail *trail) {
  const aslc_cell *belief = value;
  uint32_t mark = trail->count;
  if (solution > 0 && count <= d->arity) return false;
  for (uint32_t k = 0; k < count; ++k) {
    ASLC_LOOP_BOUND(ASLC_BOUND_ARGUMENTS);
    bool ok = k < d->arity ? aslc_rt_unify(p, args, value, vars, trail)
                           : aslc_rt_annotations_subset(p, args, aslc_rt_annotations_of(p, d, belief), vars, trail,
                                                        &solution);
    if (!ok) {
      aslc_rt_undo(vars, trail, mark);
      return false;
    }
    args += args->size;
    value += value->size;
  }
  return true;
}

uint32_t aslc_rt_belief_match(const aslc_program *p, uint32_t predicate, uint32_t index, uint32_t solution,
                              const aslc_cell *args, uint32_t count, aslc_cell *vars, aslc_trail *trail) {
  const aslc_predicate *d = &p->predicates[predicate];
  return match(p, d, args, count, slot(d, index), solution, vars, trail);
}

uint32_t aslc_rt_unify_event(const aslc_program *p, uint32_t predicate, const aslc_cell *patterns, uint32_t count,
                             const aslc_cell *values, aslc_cell *vars, aslc_trail *trail) {
  return match(p, &p->predicates[predicate], patterns, count, values, 0, vars, trail);
}

/* Adds a built belief unless it is held; the outcome for the intention. */
static uint32_t add_built(const aslc_program *p, const aslc_predicate *d, const aslc_cell *built, uint32_t intention) {
  if (holds(d, built)) return ASLC_CONTINUE; /* no change, no event */
  if (!insert_front(p, d, built)) return ASLC_STOP;
  return post_change(p, d, d->add_trigger, built, intention) ? ASLC_SUSPEND : ASLC_STOP;
}

/* The ground arguments of a belief a formula adds, or the outcome when
 * there are none: arithmetic on an unbound variable fails the formula (as in
 * Jason), a term larger than the slot stops the agent. A slot has room for
 * the largest shape; smaller ones leave cells unused. */
#define BUILT 0xFFu
static uint32_t build(const aslc_program *p, const aslc_predicate *d, const aslc_cell *args, uint32_t count,
                      const aslc_cell *vars, aslc_cell *out) {
  int32_t n = d->cells <= ASLC_SCRATCH_CELLS ? aslc_rt_build_args(p, args, count, vars, out, d->cells) : -1;
  if (n >= 0) return BUILT;
  if (n == -2) return ASLC_FAIL;
  if (p->state->status == ASLC_RUNNING) aslc_rt_fault(p, ASLC_FAULT_TERM_TOO_LARGE);
  return ASLC_STOP;
}

static uint32_t add_annotated(const aslc_program *p, const aslc_predicate *d, const aslc_cell *args, uint32_t count,
                              aslc_cell *vars, uint32_t intention);

uint32_t aslc_rt_add_belief(const aslc_program *p, uint32_t predicate, const aslc_cell *args, uint32_t count,
                            aslc_cell *vars, uint32_t intention) {
  const aslc_predicate *d = &p->predicates[predicate];
  if (d->flags & ASLC_PREDICATE_ANNOTATED) return add_annotated(p, d, args, count, vars, intention);
  aslc_cell built[ASLC_SCRATCH_CELLS];
  uint32_t outcome = build(p, d, args, count, vars, built);
  if (outcome != BUILT) return outcome;
  return add_built(p, d, built, intention);
}

static uint32_t remove_annotations(const aslc_program *p, const aslc_predicate *d, uint32_t index,
                                   const aslc_cell *args, aslc_cell *vars, uint32_t owner);

uint32_t aslc_rt_remove_belief(const aslc_program *p, uint32_t predicate, const aslc_cell *args, uint32_t count,
                               aslc_cell *vars, uint32_t intention) {
  const aslc_predicate *d = &p->predicates[predicate];
  aslc_trail trail;
  trail.count = 0;
  for (uint32_t i = 0; i < held(d); ++i) {
    ASLC_LOOP_BOUND(ASLC_BOUND_BELIEFS);
    if (!aslc_rt_belief_match(p, predicate, i, 0, args, count, vars, &trail)) continue;
    /* Annotated: what the formula names goes; the belief with its last source. */
    if (d->flags & ASLC_PREDICATE_ANNOTATED) return remove_annotations(p, d, i, args, vars, intention);
    return remove_posting(p, d, i, intention, false) ? ASLC_SUSPEND : ASLC_STOP;
  }
  return ASLC_CONTINUE; /* removing an absent belief is no error */
}

/* Jason's Agent.abolish: every belief the pattern unifies with (each tried
 * afresh) goes whole, whatever its sources, in belief-base order; rules
 * stay. Each removal is an external event, whose literal has lost its
 * annotations: Jason removes them from the very literal it posts. */
uint32_t aslc_rt_abolish(const aslc_program *p, uint32_t predicate, const aslc_cell *args, uint32_t count,
                         aslc_cell *vars) {
  const aslc_predicate *d = &p->predicates[predicate];
  aslc_trail trail;
  trail.count = 0;
  /* One round per belief held when it starts: a removed one's place is
   * taken by the next. */
  uint32_t n = held(d), i = 0;
  for (uint32_t k = 0; k < n; ++k) {
    ASLC_LOOP_BOUND(ASLC_BOUND_BELIEFS);
    bool matches = aslc_rt_belief_match(p, predicate, i, 0, args, count, vars, &trail);
    aslc_rt_undo(vars, &trail, 0);
    if (!matches) ++i;
    else if (!remove_posting(p, d, i, ASLC_NONE, true)) return ASLC_STOP;
  }
  return ASLC_CONTINUE;
}

uint32_t aslc_rt_replace_belief(const aslc_program *p, uint32_t predicate, const aslc_cell *args, uint32_t count,
                                aslc_cell *vars, uint32_t intention) {
  const aslc_predicate *d = &p->predicates[predicate];
  if (d->flags & ASLC_PREDICATE_ANNOTATED) {
    /* -+b(..)[..] is -b(_, ..)[source(self)], then +b(..)[..]. */
    aslc_trail trail;
    trail.count = 0;
    aslc_cell any[ASLC_SCRATCH_CELLS];
    const aslc_cell *self = p->annotations->self;
    aslc_cell anon = {ASLC_ANON, 0, 1, 0};
    for (uint32_t k = 0; k < d->arity; ++k) {
      ASLC_LOOP_BOUND(ASLC_BOUND_ARGUMENTS);
      any[k] = anon;
    }
    __builtin_memcpy(any + d->arity, self, self->size * sizeof *self);
    for (uint32_t i = 0; i < held(d); ++i) {
      ASLC_LOOP_BOUND(ASLC_BOUND_BELIEFS);
      if (!match(p, d, any, d->arity + 1u, slot(d, i), 0, vars, &trail)) continue;
      if (remove_annotations(p, d, i, any, vars, ASLC_NONE) == ASLC_STOP) return ASLC_STOP;
      break;
    }
    return add_annotated(p, d, args, count, vars, intention);
  }
  aslc_cell built[ASLC_SCRATCH_CELLS];
  uint32_t outcome = build(p, d, args, count, vars, built);
  if (outcome != BUILT) return outcome;
  /* The removal half is an external event, as in Jason. */
  if (held(d) > 0 && !remove_posting(p, d, 0, ASLC_NONE, false)) return ASLC_STOP;
  return add_built(p, d, built, intention);
}

void aslc_rt_percept(const aslc_program *p, uint32_t predicate, uint32_t present, const aslc_cell *args) {
  const aslc_predicate *d = &p->predicates[predicate];
  bool holding = held(d) > 0;
  if (present && holding && same_args(d, slot(d, 0), args)) return;
  if (holding && !remove_posting(p, d, 0, ASLC_NONE, false)) return;
  if (present && insert_front(p, d, args)) post_change(p, d, d->add_trigger, args, ASLC_NONE);
}

/* Inlined into the percept poll (clang builds the agents' runtime), where
 * `reacts` is a constant: a percept no plan reacts to costs a store and a
 * count. */
#ifdef __clang__
__attribute__((always_inline))
#endif
void aslc_rt_percept_flip(const aslc_program *p, uint32_t predicate, uint32_t present, uint32_t reacts) {
  const aslc_predicate *d = &p->predicates[predicate];
  d->store[0] = present != 0;
  if (present) p->state->beliefs_held++;
  else p->state->beliefs_held--;
  if (!reacts) return;
  uint32_t trigger = present ? d->add_trigger : d->remove_trigger;
  if (trigger == ASLC_NONE) return;
  aslc_rt_notice(p, trigger, 0);
  if (p->triggers[trigger].has_plans) aslc_rt_reserve_event(p, trigger, ASLC_NONE, ASLC_NONE, false);
}

void aslc_rt_add_initial_beliefs(const aslc_program *p) {
  for (uint32_t k = 0; k < p->predicate_count; ++k) {
    const aslc_predicate *d = &p->predicates[k];
    if (d->groups) __builtin_memset(group_counts(d), 0, d->groups * sizeof(uint32_t));
  }
  /* In reverse source order, each to the front: the base keeps source
   * order, and the +b events come newest first (Jason's order). A group's
   * beliefs come in front of the later groups' (rt.h, aslc_rule). */
  for (uint32_t k = p->initial_belief_count; k-- > 0;) {
    const aslc_initial *b = &p->initial_beliefs[k];
    const aslc_predicate *d = &p->predicates[b->id];
    if (d->flags & ASLC_PREDICATE_ANNOTATED) { /* sorted, with its source, merged with a twin */
      if (add_annotated(p, d, b->args, b->arg_count, 0, ASLC_NONE) == ASLC_STOP) return;
      continue;
    }
    if (holds(d, b->args)) continue; /* stated twice: one belief, one event */
    if (!insert_front(p, d, b->args)) return;
    if (b->group) group_counts(d)[b->group - 1]++;
    if (!post_change(p, d, d->add_trigger, b->args, ASLC_NONE)) return;
  }
}

/* ------------------------------------------------------------- annotated predicates */

/* Where the annotation list of a belief (or built arguments) starts. */
static aslc_cell *annotations_in(const aslc_predicate *d, aslc_cell *belief) {
  return (aslc_cell *)aslc_rt_skip(belief, d->arity);
}

/* +b(..)[..]: the arguments and annotations built, then the annotations
 * sorted, without duplicates and with `source(self)` when they name no
 * source; a belief already held takes the annotations it lacks, and the
 * event carries just those (Jason's importAnnots). */
static uint32_t add_annotated(const aslc_program *p, const aslc_predicate *d, const aslc_cell *args, uint32_t count,
                              aslc_cell *vars, uint32_t intention) {
  aslc_cell built[ASLC_SCRATCH_CELLS];
  uint32_t outcome = build(p, d, args, count, vars, built);
  if (outcome != BUILT) return outcome;
  aslc_cell *named = annotations_in(d, built);
  uint32_t head = (uint32_t)(named - built); /* the arguments' cells */
  aslc_cell additions[ASLC_SCRATCH_CELLS];
  additions[0] = (aslc_cell){ASLC_NIL, 0, 1, 0};
  if (aslc_rt_annotations_merge(p, additions, ASLC_SCRATCH_CELLS, named, 0, 0) < 0 ||
      (!aslc_rt_annotations_sourced(p, additions) &&
       aslc_rt_annotations_merge(p, additions, ASLC_SCRATCH_CELLS, p->annotations->self, 0, 0) < 0)) {
    aslc_rt_fault(p, ASLC_FAULT_TERM_TOO_LARGE);
    return ASLC_STOP;
  }
  for (uint32_t i = 0; i < held(d); ++i) {
    ASLC_LOOP_BOUND(ASLC_BOUND_BELIEFS);
    aslc_cell *belief = slot(d, i);
    if (!same_args(d, belief, built)) continue;
    aslc_cell *list = annotations_in(d, belief);
    /* The event: the arguments, then the annotations that were new. */
    int32_t merged = aslc_rt_annotations_merge(p, list, d->cells - head, additions, named, ASLC_SCRATCH_CELLS - head);
    if (merged < 0) {
      aslc_rt_fault(p, ASLC_FAULT_TERM_TOO_LARGE);
      return ASLC_STOP;
    }
    if (merged == 0) return ASLC_CONTINUE; /* nothing new, no event */
    return post_change(p, d, d->add_trigger, built, intention) ? ASLC_SUSPEND : ASLC_STOP;
  }
  if (head + additions[0].size > d->cells) {
    aslc_rt_fault(p, ASLC_FAULT_TERM_TOO_LARGE);
    return ASLC_STOP;
  }
  __builtin_memcpy(named, additions, additions[0].size * sizeof *additions);
  if (!insert_front(p, d, built)) return ASLC_STOP;
  return post_change(p, d, d->add_trigger, built, intention) ? ASLC_SUSPEND : ASLC_STOP;
}

/* -b(..)[..] matched belief `index`: the annotations the formula names
 * (`source(self)` among them unless it names a source) leave the belief;
 * without a source left the belief goes. The event carries the formula's
 * annotations, as Jason's does. */
static uint32_t remove_annotations(const aslc_program *p, const aslc_predicate *d, uint32_t index,
                                   const aslc_cell *args, aslc_cell *vars, uint32_t owner) {
  aslc_cell named[ASLC_SCRATCH_CELLS];
  if (aslc_rt_build(p, aslc_rt_skip(args, d->arity), vars, named, ASLC_SCRATCH_CELLS) < 0) {
    aslc_rt_fault(p, ASLC_FAULT_TERM_TOO_LARGE);
    return ASLC_STOP;
  }
  aslc_cell *belief = slot(d, index);
  aslc_cell *list = annotations_in(d, belief);
  aslc_cell event[ASLC_SCRATCH_CELLS];
  uint32_t head = (uint32_t)(list - belief);
  __builtin_memcpy(event, belief, head * sizeof *belief);
  __builtin_memcpy(event + head, named, named->size * sizeof *named);
  if (!aslc_rt_annotations_remove(p, list, named)) remove_at(p, d, index);
  return post_change(p, d, d->remove_trigger, event, owner) ? ASLC_SUSPEND : ASLC_STOP;
}
