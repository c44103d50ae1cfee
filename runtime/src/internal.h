/* What the runtime's own files share (rt.h has what generated code calls). */
#ifndef ASLC_INTERNAL_H
#define ASLC_INTERNAL_H

#include "loop_bound.h"
#include "rt.h"

/* Writes the ground form of pattern `t` (variables substituted, arithmetic
 * evaluated, unbound variables as FREE cells) to `out`. Returns the cells
 * written, -1 if they do not fit in `room`, -2 if arithmetic failed. */
int32_t aslc_rt_build(const aslc_program *p, const aslc_cell *t, const aslc_cell *vars, aslc_cell *out, uint32_t room);
/* Structural equality of two ground terms (numbers by value). */
bool aslc_rt_equal(const aslc_cell *a, const aslc_cell *b);

/* Room for a term built on the C stack (a belief, an argument, a printed value). */
#define ASLC_SCRATCH_CELLS 32

/* Appends an event (arguments left for the caller to fill in), or faults
 * with a full queue and returns null. */
aslc_event *aslc_rt_reserve_event(const aslc_program *p, uint32_t trigger, uint32_t owner, uint32_t drop_to, bool tail);

/* Builds `count` argument patterns one after another into `out`; the cells
 * written, or -1 (faulted: too large) or -2 (arithmetic failed). */
int32_t aslc_rt_build_args(const aslc_program *p, const aslc_cell *args, uint32_t count, const aslc_cell *vars,
                           aslc_cell *out, uint32_t room);

/* Whether a variable unbound in `vars` occurs twice in the `count`
 * argument patterns `args`: handing them back would make two of the
 * caller's variables one, which a compiled variable (a ground copy) cannot
 * be (terms.c). */
bool aslc_rt_shares(const aslc_cell *args, uint32_t count, const aslc_cell *vars);

/* Java's arithmetic on doubles, for 32-bit values (math.c): `%` (exact,
 * NaN for a zero divisor) and the (int) cast (NaN 0, saturating); Math.pow
 * is aslc_rt_power (rt.h, aslc_agent_power). */
float aslc_rt_float_mod(float x, float y);
int32_t aslc_rt_float_to_int(float f);

/* One relation or `=` (no connectives), evaluated now (terms.c). */
bool aslc_rt_relation(const aslc_program *p, const aslc_cell *e, aslc_cell *vars, aslc_trail *trail);

/* Number cells, as every part of the runtime reads and makes them. */
static inline bool aslc_rt_is_number(const aslc_cell *c) { return c->tag == ASLC_INT || c->tag == ASLC_FLOAT; }

static inline float aslc_rt_as_float(const aslc_cell *c) {
  if (c->tag == ASLC_INT) return (float)(int32_t)c->value;
  float f;
  __builtin_memcpy(&f, &c->value, sizeof f);
  return f;
}

static inline aslc_cell aslc_rt_int_cell(int32_t v) {
  aslc_cell c = {ASLC_INT, 0, 1, (uint32_t)v};
  return c;
}

static inline aslc_cell aslc_rt_float_cell(float f) {
  aslc_cell c = {ASLC_FLOAT, 0, 1, 0};
  __builtin_memcpy(&c.value, &f, sizeof f);
  return c;
}

/* The cells after the first `count` terms from `t` (a belief's arguments:
 * its annotation list, when its predicate stores one). */
static inline const aslc_cell *aslc_rt_skip(const aslc_cell *t, uint32_t count) {
  for (uint32_t k = 0; k < count; ++k) {
    ASLC_LOOP_BOUND(ASLC_BOUND_ARGUMENTS); /* each term is a cell at least */
    t += t->size;
  }
  return t;
}

/* Annotations (annotations.c). The list of a stored belief (or belief
 * event), or the implied one of a predicate that stores none. */
const aslc_cell *aslc_rt_annotations_of(const aslc_program *p, const aslc_predicate *d, const aslc_cell *belief);
/* Each annotation of `pattern` (a list) unifies with one of `list`, tried in
 * the list's order with backtracking, as Jason enumerates a query's
 * annotation unifiers: the solutions come in that order, and the first
 * `*skip` of them are passed over (`*skip` counts down). */
bool aslc_rt_annotations_subset(const aslc_program *p, const aslc_cell *pattern, const aslc_cell *list, aslc_cell *vars,
                                aslc_trail *trail, uint32_t *skip);
/* Adds to `list` (in place, `room` cells) the annotations of `additions` it
 * lacks, in Jason's order, and writes those to `added` (unless null): 1 if
 * some were new, 0 if none, -1 if the result would not fit. */
int32_t aslc_rt_annotations_merge(const aslc_program *p, aslc_cell *list, uint32_t room, const aslc_cell *additions,
                                  aslc_cell *added, uint32_t added_room);
/* Removes from `list` those of `removals`; whether a source(..) is left. */
bool aslc_rt_annotations_remove(const aslc_program *p, aslc_cell *list, const aslc_cell *removals);
bool aslc_rt_annotations_sourced(const aslc_program *p, const aslc_cell *list);

/* Jason 3's order of two ground terms (its compareTo): -1, 0 or 1
 * (annotations.c; .sort, .max and .min use it too). */
int aslc_rt_compare(const aslc_program *p, const aslc_cell *a, const aslc_cell *b);

/* Beliefs [from, to) of `predicate` are its group `group` (rt.h, aslc_rule). */
void aslc_rt_belief_group(const aslc_program *p, uint32_t predicate, uint32_t group, uint32_t *from, uint32_t *to);

/* The functions of time and chance (clock.c), which math.c's
 * aslc_rt_function dispatches to as well. */
uint32_t aslc_rt_fn_random(const aslc_program *p, const aslc_cell *args, const aslc_cell *list, const aslc_cell *vars,
                           aslc_cell *out);
uint32_t aslc_rt_fn_random_scaled(const aslc_program *p, const aslc_cell *args, const aslc_cell *list,
                                  const aslc_cell *vars, aslc_cell *out);
uint32_t aslc_rt_fn_time(const aslc_program *p, const aslc_cell *args, const aslc_cell *list, const aslc_cell *vars,
                         aslc_cell *out);

/* Adds the initial beliefs and posts their events (beliefs.c). */
void aslc_rt_add_initial_beliefs(const aslc_program *p);

#endif
