/* Jason's internal actions on lists and terms, compiled to one call each
 * (frontend/StandardLibrary.cpp names the function of each action). Every
 * function has the same form:
 *
 *   uint32_t aslc_rt_ia_NAME(p, args, count, vars, trail)
 *
 * `args` are the call's `count` argument patterns over the frame's `vars`;
 * it returns 1 if the action held (its outputs unified with the results), 0
 * if it failed, which fails the plan as in Jason (where Jason throws, for a
 * wrong argument, the plan fails as well). A result is built on the C stack
 * in ASLC_SCRATCH_CELLS cells; one that does not fit, or a string Jason
 * would make (strings are the program's constants here), stops the agent
 * with a fault instead. Only the functions a program calls are linked.
 *
 * The actions of which Jason enumerates several solutions (.member, .nth
 * with an unbound index, .range with an unbound variable, .sublist,
 * .prefix, .suffix) have a second entry that resumes the enumeration:
 *
 *   uint32_t aslc_rt_ia_NAME_next(p, args, count, vars, trail, state)
 *
 * `*state` is 0 for the first solution; after a solution it says where the
 * next one is looked for, or is 0 again when that was the last, so a
 * caller retries only while it is not 0. Nothing else is kept between the
 * calls: the caller undoes the solution's bindings before it retries, so
 * the arguments are built again as they were. A plan body takes the first
 * solution (the entry without _next); contexts, conditions and rule bodies
 * retry on backtracking (codegen/Emitter.cpp, solver.c). */
#include "internal.h"

/* A list of ASLC_SCRATCH_CELLS cells has at most this many elements. */
#define MAX_ELEMENTS (ASLC_SCRATCH_CELLS / 2)

typedef aslc_cell term[ASLC_SCRATCH_CELLS];

/* ------------------------------------------------------------- arguments */

static const aslc_cell *argument(const aslc_cell *args, uint32_t k) { return aslc_rt_skip(args, k); }

/* The value of argument pattern `arg` (unbound variables as FREE cells);
 * false if it failed (arithmetic on an unbound variable) or faulted. */
static bool value_of(const aslc_program *p, const aslc_cell *arg, const aslc_cell *vars, aslc_cell *out) {
  int32_t n = aslc_rt_build(p, arg, vars, out, ASLC_SCRATCH_CELLS);
  if (n == -1) aslc_rt_fault(p, ASLC_FAULT_TERM_TOO_LARGE);
  return n > 0;
}

static bool ground(const aslc_cell *t) {
  for (uint32_t k = 0; k < t->size; ++k) {
    ASLC_LOOP_BOUND(ASLC_BOUND_TERM_CELLS);
    if (t[k].tag == ASLC_FREE) return false;
  }
  return true;
}

/* Unifies output pattern `arg` with the value `v`, or binds nothing. A
 * value with unbound variables inside (`.member(X, [A])`) would share them
 * in Jason, which a compiled variable (a ground copy) cannot: a fault. */
static bool bind(const aslc_program *p, const aslc_cell *arg, const aslc_cell *v, aslc_cell *vars, aslc_trail *trail) {
  if (!ground(v)) {
    aslc_rt_fault(p, ASLC_FAULT_UNSUPPORTED);
    return false;
  }
  uint32_t mark = trail->count;
  if (aslc_rt_unify(p, arg, v, vars, trail)) return true;
  aslc_rt_undo(vars, trail, mark);
  return false;
}

static bool bind_int(const aslc_program *p, const aslc_cell *arg, int32_t n, aslc_cell *vars, aslc_trail *trail) {
  aslc_cell c = {ASLC_INT, 0, 1, (uint32_t)n};
  return bind(p, arg, &c, vars, trail);
}

/* A solution of an enumeration whose next candidate is `next` of `total`. */
static uint32_t solution(uint32_t *state, uint32_t next, uint32_t total) {
  *state = next < total ? next : 0;
  return 1;
}

/* The body's entry of an enumerating action: its first solution. */
#define FIRST_SOLUTION(name)                                                                               \
  uint32_t aslc_rt_ia_##name(const aslc_program *p, const aslc_cell *args, uint32_t count, aslc_cell *vars, \
                             aslc_trail *trail) {                                                          \
    uint32_t state = 0;                                                                                    \
    return aslc_rt_ia_##name##_next(p, args, count, vars, trail, &state);                                  \
  }

/* A new string would be needed (Jason's string forms of .concat, .reverse,
 * .delete, .nth): the profile has no storage for strings made at run time. */
static uint32_t needs_new_string(const aslc_program *p) {
  aslc_rt_fault(p, ASLC_FAULT_UNSUPPORTED);
  return 0;
}

/* ------------------------------------------------------------- lists */

static bool is_list(const aslc_cell *t) { return t->tag == ASLC_CONS || t->tag == ASLC_NIL; }

static const aslc_cell *next_element(const aslc_cell *cons) { return cons + 1 + cons[1].size; }

/* The elements of a list value into `out`; their count, or -1 if `t` is not
 * a list that ends in []. Jason reads the elements before an unbound tail
 * (`[a | T]`), whose list would share T: a fault. */
static int32_t elements(const aslc_program *p, const aslc_cell *t, const aslc_cell **out) {
  if (!is_list(t)) return -1;
  uint32_t n = 0;
  for (; t->tag == ASLC_CONS; t = next_element(t)) {
    ASLC_LOOP_CONSTANT(MAX_ELEMENTS);
    if (n == MAX_ELEMENTS) return -1; /* never: a value has ASLC_SCRATCH_CELLS cells */
    out[n++] = t + 1;
  }
  if (t->tag == ASLC_FREE) aslc_rt_fault(p, ASLC_FAULT_UNSUPPORTED);
  return t->tag == ASLC_NIL ? (int32_t)n : -1;
}

/* Builds a list element by element into `out`. */
typedef struct list_writer {
  aslc_cell *out;
  uint32_t used;
  uint32_t count;
  uint16_t conses[MAX_ELEMENTS];
  bool full;
} list_writer;

static void append(list_writer *w, const aslc_cell *item) {
  /* The element's CONS cell, the element, and the [] still to come. */
  if (w->full || w->count == MAX_ELEMENTS || w->used + 1u + item->size + 1u > ASLC_SCRATCH_CELLS) {
    w->full = true;
    return;
  }
  w->conses[w->count++] = (uint16_t)w->used;
  w->out[w->used++] = (aslc_cell){ASLC_CONS, 2, 0, 0};
  __builtin_memcpy(w->out + w->used, item, item->size * sizeof *item);
  w->used += item->size;
}

/* Ends the list; false (after a TERM_TOO_LARGE fault) if it did not fit. */
static bool finish(const aslc_program *p, list_writer *w) {
  if (w->full) {
    aslc_rt_fault(p, ASLC_FAULT_TERM_TOO_LARGE);
    return false;
  }
  w->out[w->used++] = (aslc_cell){ASLC_NIL, 0, 1, 0};
  for (uint32_t k = 0; k < w->count; ++k) {
    ASLC_LOOP_CONSTANT(MAX_ELEMENTS);
    w->out[w->conses[k]].size = (uint16_t)(w->used - w->conses[k]);
  }
  return true;
}

/* ------------------------------------------------------------- text */

/* Java's String.length() of a UTF-8 string: UTF-16 code units (a
 * character beyond the Basic Multilingual Plane counts two). */
static int32_t java_length(const char *s) {
  int32_t n = 0;
  for (; *s; ++s) {
    ASLC_LOOP_BOUND(ASLC_BOUND_TEXT); /* a string of the program */
    unsigned char c = (unsigned char)*s;
    if ((c & 0xC0) != 0x80) n += c >= 0xF0 ? 2 : 1; /* one per first byte */
  }
  return n;
}

/* ------------------------------------------------------------- actions */

/* .length(L, N): the elements of a list, or the characters of a string. */
uint32_t aslc_rt_ia_length(const aslc_program *p, const aslc_cell *args, uint32_t count, aslc_cell *vars,
                           aslc_trail *trail) {
  (void)count;
  term l;
  const aslc_cell *items[MAX_ELEMENTS];
  if (!value_of(p, args, vars, l)) return 0;
  int32_t n = l->tag == ASLC_STRING ? java_length(p->strings[l->value]) : elements(p, l, items);
  return n >= 0 && bind_int(p, argument(args, 1), n, vars, trail);
}

/* .member(X, L): X unified with each element it unifies with, in order;
 * `*state` is the element to try next. */
uint32_t aslc_rt_ia_member_next(const aslc_program *p, const aslc_cell *args, uint32_t count, aslc_cell *vars,
                                aslc_trail *trail, uint32_t *state) {
  (void)count;
  term l;
  const aslc_cell *items[MAX_ELEMENTS];
  if (!value_of(p, argument(args, 1), vars, l)) return 0;
  int32_t n = elements(p, l, items);
  for (int32_t k = (int32_t)*state; k < n; ++k) {
    ASLC_LOOP_CONSTANT(MAX_ELEMENTS);
    if (bind(p, args, items[k], vars, trail)) return solution(state, (uint32_t)k + 1, (uint32_t)n);
  }
  return 0;
}
FIRST_SOLUTION(member)

/* .nth(I, L, X): element I (from 0) of L; with I unbound, the first element
 * X unifies with, and its index. An index out of range fails. */
uint32_t aslc_rt_ia_nth_next(const aslc_program *p, const aslc_cell *args, uint32_t count, aslc_cell *vars,
                             aslc_trail *trail, uint32_t *state) {
  (void)count;
  term l;
  aslc_cell index[ASLC_SCRATCH_CELLS];
  const aslc_cell *items[MAX_ELEMENTS];
  if (!value_of(p, args, vars, index) || !value_of(p, argument(args, 1), vars, l)) return 0;
  if (l->tag == ASLC_STRING) return needs_new_string(p); /* Jason's elements are one-character strings */
  int32_t n = elements(p, l, items);
  const aslc_cell *x = argument(args, 2);
  if (index->tag == ASLC_INT || index->tag == ASLC_FLOAT) {
    float f;
    __builtin_memcpy(&f, &index->value, sizeof f);
    int32_t i = index->tag == ASLC_INT ? (int32_t)index->value : aslc_rt_float_to_int(f);
    return i >= 0 && i < n && bind(p, x, items[i], vars, trail); /* one solution: `*state` stays 0 */
  }
  if (index->tag != ASLC_FREE) return 0;
  for (int32_t k = (int32_t)*state; k < n; ++k) { /* each match and its index, in order */
    ASLC_LOOP_CONSTANT(MAX_ELEMENTS);
    uint32_t mark = trail->count;
    if (!bind(p, x, items[k], vars, trail)) continue;
    if (bind_int(p, args, k, vars, trail)) return solution(state, (uint32_t)k + 1, (uint32_t)n);
    aslc_rt_undo(vars, trail, mark);
  }
  return 0;
}
FIRST_SOLUTION(nth)

/* .concat(L1, ..., Ln, R): the lists one after another. */
uint32_t aslc_rt_ia_concat(const aslc_program *p, const aslc_cell *args, uint32_t count, aslc_cell *vars,
                           aslc_trail *trail) {
  term in, out;
  const aslc_cell *items[MAX_ELEMENTS];
  list_writer w = {out, 0, 0, {0}, false};
  const aslc_cell *arg = args;
  for (uint32_t k = 0; k + 1 < count; ++k, arg += arg->size) {
    ASLC_LOOP_BOUND(ASLC_BOUND_ARGUMENTS);
    if (!value_of(p, arg, vars, in)) return 0;
    if (k == 0 && !is_list(in)) return needs_new_string(p); /* Jason concatenates strings then */
    int32_t n = elements(p, in, items);
    if (n < 0) return 0;
    for (int32_t j = 0; j < n; ++j) {
      ASLC_LOOP_CONSTANT(MAX_ELEMENTS);
      append(&w, items[j]);
    }
  }
  return finish(p, &w) && bind(p, arg, out, vars, trail);
}

/* .reverse(L, R). */
uint32_t aslc_rt_ia_reverse(const aslc_program *p, const aslc_cell *args, uint32_t count, aslc_cell *vars,
                            aslc_trail *trail) {
  (void)count;
  term l, out;
  const aslc_cell *items[MAX_ELEMENTS];
  list_writer w = {out, 0, 0, {0}, false};
  if (!value_of(p, args, vars, l)) return 0;
  if (l->tag == ASLC_STRING) return needs_new_string(p);
  int32_t n = elements(p, l, items);
  if (n < 0) return 0;
  for (int32_t k = n - 1; k >= 0; --k) {
    ASLC_LOOP_CONSTANT(MAX_ELEMENTS);
    append(&w, items[k]);
  }
  return finish(p, &w) && bind(p, argument(args, 1), out, vars, trail);
}

/* .empty(L): an empty list or string. */
uint32_t aslc_rt_ia_empty(const aslc_program *p, const aslc_cell *args, uint32_t count, aslc_cell *vars,
                          aslc_trail *trail) {
  (void)count, (void)trail;
  term l;
  if (!value_of(p, args, vars, l)) return 0;
  return l->tag == ASLC_NIL || (l->tag == ASLC_STRING && p->strings[l->value][0] == '\0');
}

/* .max(L, X) and .min(L, X): the first greatest (least) element in Jason's
 * order of terms; an empty list fails. */
static uint32_t extreme(const aslc_program *p, const aslc_cell *args, aslc_cell *vars, aslc_trail *trail, int sign) {
  term l;
  const aslc_cell *items[MAX_ELEMENTS];
  if (!value_of(p, args, vars, l)) return 0;
  int32_t n = elements(p, l, items);
  if (n <= 0) return 0;
  const aslc_cell *best = items[0];
  for (int32_t k = 1; k < n; ++k) {
    ASLC_LOOP_CONSTANT(MAX_ELEMENTS);
    if (aslc_rt_compare(p, items[k], best) * sign > 0) best = items[k];
  }
  return bind(p, argument(args, 1), best, vars, trail);
}

uint32_t aslc_rt_ia_max(const aslc_program *p, const aslc_cell *args, uint32_t count, aslc_cell *vars,
                        aslc_trail *trail) {
  (void)count;
  return extreme(p, args, vars, trail, 1);
}

uint32_t aslc_rt_ia_min(const aslc_program *p, const aslc_cell *args, uint32_t count, aslc_cell *vars,
                        aslc_trail *trail) {
  (void)count;
  return extreme(p, args, vars, trail, -1);
}

/* .sort(L, R): Jason's order of terms, stable (Java's Collections.sort). */
uint32_t aslc_rt_ia_sort(const aslc_program *p, const aslc_cell *args, uint32_t count, aslc_cell *vars,
                         aslc_trail *trail) {
  (void)count;
  term l, out;
  const aslc_cell *items[MAX_ELEMENTS];
  list_writer w = {out, 0, 0, {0}, false};
  if (!value_of(p, args, vars, l)) return 0;
  int32_t n = elements(p, l, items);
  if (n < 0) return 0;
  for (int32_t k = 1; k < n; ++k) { /* insertion sort: stable, and at most MAX_ELEMENTS items */
    ASLC_LOOP_CONSTANT(MAX_ELEMENTS);
    const aslc_cell *item = items[k];
    int32_t at = k;
    while (at > 0 && aslc_rt_compare(p, items[at - 1], item) > 0) {
      ASLC_LOOP_CONSTANT(MAX_ELEMENTS);
      items[at] = items[at - 1];
      --at;
    }
    items[at] = item;
  }
  for (int32_t k = 0; k < n; ++k) {
    ASLC_LOOP_CONSTANT(MAX_ELEMENTS);
    append(&w, items[k]);
  }
  return finish(p, &w) && bind(p, argument(args, 1), out, vars, trail);
}


static int32_t as_index(const aslc_cell *t) {
  if (t->tag == ASLC_INT) return (int32_t)t->value;
  float f;
  __builtin_memcpy(&f, &t->value, sizeof f);
  return aslc_rt_float_to_int(f);
}

/* .delete(X, L, R): R is L without the elements X unifies with. As in
 * Jason, what the first match binds stays bound for the rest of the list
 * (`_` too: .delete(f(_), [f(1), f(2)], R) gives [f(2)]), so after it only
 * elements equal to that first match go; the caller's X stays as it was.
 * .delete(I, L, R) and .delete(I, J, L, R): without the elements at
 * indices [I, I + 1) or [I, J). The string forms would make a string. */
uint32_t aslc_rt_ia_delete(const aslc_program *p, const aslc_cell *args, uint32_t count, aslc_cell *vars,
                           aslc_trail *trail) {
  term first, second, l, out;
  const aslc_cell *items[MAX_ELEMENTS];
  list_writer w = {out, 0, 0, {0}, false};
  if (!value_of(p, args, vars, first) || !value_of(p, argument(args, 1), vars, second)) return 0;
  if (aslc_rt_is_number(first)) {
    int32_t start = as_index(first), end = start + 1;
    const aslc_cell *list = second;
    if (count == 4) {
      /* Jason reads a non-numeric second argument as the list, and
       * unifies the third: a form whose result the analysis does not size. */
      if (!aslc_rt_is_number(second)) return needs_new_string(p);
      end = as_index(second);
      if (!value_of(p, argument(args, 2), vars, l)) return 0;
      list = l;
    }
    if (list->tag == ASLC_STRING) return needs_new_string(p);
    int32_t n = elements(p, list, items);
    if (n < 0) return 0;
    for (int32_t k = 0; k < n; ++k) {
      ASLC_LOOP_CONSTANT(MAX_ELEMENTS);
      if (k < start || k >= end) append(&w, items[k]);
    }
    return finish(p, &w) && bind(p, argument(args, count - 1), out, vars, trail);
  }
  if (first->tag == ASLC_STRING) return needs_new_string(p);
  if (count == 4) return needs_new_string(p); /* .delete(X, Y, L, R) with X not a number: as above */
  int32_t n = elements(p, second, items);
  if (n < 0) return 0;
  const aslc_cell *match = 0;
  for (int32_t k = 0; k < n; ++k) {
    ASLC_LOOP_CONSTANT(MAX_ELEMENTS);
    bool matches;
    if (match) {
      matches = aslc_rt_equal(match, items[k]);
    } else {
      uint32_t mark = trail->count;
      matches = aslc_rt_unify(p, args, items[k], vars, trail);
      aslc_rt_undo(vars, trail, mark);
      if (matches) match = items[k];
    }
    if (!matches) append(&w, items[k]);
  }
  return finish(p, &w) && bind(p, argument(args, 2), out, vars, trail);
}

/* .range(X, S, E) and .range(X, S, E, Step), on Java's (int) of each bound:
 * with X unbound, the values S, S + Step, ... while they are at most E (at
 * least E for a step of 0 or less), `*state` counting those taken; with X
 * bound, whether S <= X <= E, whatever the step (as Jason). Jason repeats S
 * forever for a step of 0; here it is one solution (the analysis rejects
 * such a range where its solutions are retried). */
static bool in_range(int64_t v, int32_t end, int32_t step) { return step > 0 ? v <= end : v >= end; }

uint32_t aslc_rt_ia_range_next(const aslc_program *p, const aslc_cell *args, uint32_t count, aslc_cell *vars,
                               aslc_trail *trail, uint32_t *state) {
  aslc_cell x[ASLC_SCRATCH_CELLS], bound[ASLC_SCRATCH_CELLS];
  int32_t values[3] = {0, 0, 1}; /* start, end, step */
  if (!value_of(p, args, vars, x)) return 0;
  for (uint32_t k = 1; k < count; ++k) {
    ASLC_LOOP_CONSTANT(3);
    if (!value_of(p, argument(args, k), vars, bound) || !aslc_rt_is_number(bound)) return 0;
    values[k - 1] = as_index(bound);
  }
  int32_t start = values[0], end = values[1], step = values[2];
  if (x->tag == ASLC_FREE) {
    int64_t k = *state, v = start + k * step;
    if (!in_range(v, end, step) || !bind_int(p, args, (int32_t)v, vars, trail)) return 0;
    bool more = step != 0 && in_range(v + step, end, step);
    return solution(state, more ? (uint32_t)k + 1 : 0, UINT32_MAX);
  }
  if (!aslc_rt_is_number(x)) return 0;
  int32_t v = as_index(x);
  return v >= start && v <= end;
}
FIRST_SOLUTION(range)

/* Elements [from, to) of `items` as a list in `out`, unified with `arg`.
 * Not inlined: inlined into set_operation, LLVM split its loop into copies
 * that the loop-bound mark did not all reach. */
static __attribute__((noinline)) bool bind_slice(const aslc_program *p, const aslc_cell *arg, const aslc_cell *const *items, int32_t from,
                       int32_t to, aslc_cell *out, aslc_cell *vars, aslc_trail *trail) {
  list_writer w = {out, 0, 0, {0}, false};
  for (int32_t k = from; k < to; ++k) {
    ASLC_LOOP_CONSTANT(2 * MAX_ELEMENTS); /* a union's elements: two lists' */
    append(&w, items[k]);
  }
  return finish(p, &w) && bind(p, arg, out, vars, trail);
}

/* The list argument `k`'s elements; -1 if it is not a list, or (after a
 * fault) a string, whose parts would be new strings. */
static int32_t list_argument(const aslc_program *p, const aslc_cell *args, uint32_t k, aslc_cell *vars, aslc_cell *value,
                             const aslc_cell **items) {
  if (!value_of(p, argument(args, k), vars, value)) return -1;
  if (value->tag == ASLC_STRING) {
    needs_new_string(p);
    return -1;
  }
  return elements(p, value, items);
}

/* .sublist(S, L), .prefix(P, L), .suffix(S, L): each part of L, in
 * Jason's order, that unifies with the first argument; [] comes last.
 * sublist: from each start, the longest first ([a,b,c], [a,b], [a], [b,c],
 * [b], [c], []); prefix: [a,b,c], [a,b], [a], []; suffix: [a,b,c], [b,c],
 * [c], []. For .sublist `*state` is the part to try next, its start times
 * SUBLIST_STARTS plus how much shorter than the longest from there it is
 * (the start n: []); for .prefix and .suffix, how many parts are behind. */
#define SUBLIST_STARTS 32u

uint32_t aslc_rt_ia_sublist_next(const aslc_program *p, const aslc_cell *args, uint32_t count, aslc_cell *vars,
                                 aslc_trail *trail, uint32_t *state) {
  (void)count;
  term l, out;
  const aslc_cell *items[MAX_ELEMENTS];
  int32_t n = list_argument(p, args, 1, vars, l, items);
  if (n < 0) return 0;
  int32_t from = (int32_t)(*state / SUBLIST_STARTS), shorter = (int32_t)(*state % SUBLIST_STARTS);
  for (; from < n; ++from, shorter = 0) {
    ASLC_LOOP_CONSTANT(MAX_ELEMENTS);
    for (int32_t to = n - shorter; to > from; --to) {
      ASLC_LOOP_CONSTANT(MAX_ELEMENTS);
      if (!bind_slice(p, args, items, from, to, out, vars, trail)) continue;
      /* Next: the same start one shorter, or the next start (n: []). */
      *state = to - 1 > from ? (uint32_t)from * SUBLIST_STARTS + (uint32_t)(n - to + 1) : (uint32_t)(from + 1) * SUBLIST_STARTS;
      return 1;
    }
  }
  return bind_slice(p, args, items, 0, 0, out, vars, trail) && solution(state, 0, 0);
}
FIRST_SOLUTION(sublist)

uint32_t aslc_rt_ia_prefix_next(const aslc_program *p, const aslc_cell *args, uint32_t count, aslc_cell *vars,
                                aslc_trail *trail, uint32_t *state) {
  (void)count;
  term l, out;
  const aslc_cell *items[MAX_ELEMENTS];
  int32_t n = list_argument(p, args, 1, vars, l, items);
  for (int32_t to = n - (int32_t)*state; to >= 0; --to) {
    ASLC_LOOP_CONSTANT(MAX_ELEMENTS + 1);
    if (bind_slice(p, args, items, 0, to, out, vars, trail)) return solution(state, (uint32_t)(n - to) + 1, (uint32_t)n + 1);
  }
  return 0;
}
FIRST_SOLUTION(prefix)

uint32_t aslc_rt_ia_suffix_next(const aslc_program *p, const aslc_cell *args, uint32_t count, aslc_cell *vars,
                                aslc_trail *trail, uint32_t *state) {
  (void)count;
  term l, out;
  const aslc_cell *items[MAX_ELEMENTS];
  int32_t n = list_argument(p, args, 1, vars, l, items);
  for (int32_t from = (int32_t)*state; from <= n; ++from) {
    ASLC_LOOP_CONSTANT(MAX_ELEMENTS + 1);
    if (bind_slice(p, args, items, from, n, out, vars, trail)) return solution(state, (uint32_t)from + 1, (uint32_t)n + 1);
  }
  return 0;
}
FIRST_SOLUTION(suffix)

/* Adds `item` to the sorted `set` of `*n` terms unless an equal one (in
 * Jason's order) is there: Java's TreeSet.add, the first kept. */
static void set_add(const aslc_program *p, const aslc_cell **set, int32_t *n, const aslc_cell *item) {
  int32_t at = *n;
  while (at > 0 && aslc_rt_compare(p, set[at - 1], item) > 0) {
    ASLC_LOOP_CONSTANT(2 * MAX_ELEMENTS);
    --at;
  }
  if (at > 0 && aslc_rt_compare(p, set[at - 1], item) == 0) return;
  for (int32_t k = *n; k > at; --k) {
    ASLC_LOOP_CONSTANT(2 * MAX_ELEMENTS);
    set[k] = set[k - 1];
  }
  set[at] = item;
  ++*n;
}

static bool set_contains(const aslc_program *p, const aslc_cell *const *items, int32_t n, const aslc_cell *item) {
  for (int32_t k = 0; k < n; ++k) {
    ASLC_LOOP_CONSTANT(MAX_ELEMENTS);
    if (aslc_rt_compare(p, items[k], item) == 0) return true;
  }
  return false;
}

/* .union(A, B, R), .intersection(A, B, R), .difference(A, B, R) as Jason's
 * ListTermImpl computes them, in a TreeSet: sorted in Jason's order, without
 * duplicates. The union keeps B's of two equal elements (B goes in first),
 * the intersection B's elements that A has, the difference A's that B has
 * not. */
enum set_operation { SET_UNION, SET_INTERSECTION, SET_DIFFERENCE };

static uint32_t set_operation(const aslc_program *p, const aslc_cell *args, aslc_cell *vars, aslc_trail *trail,
                              enum set_operation op) {
  term a, b, out;
  const aslc_cell *as[MAX_ELEMENTS], *bs[MAX_ELEMENTS], *set[2 * MAX_ELEMENTS];
  int32_t na = list_argument(p, args, 0, vars, a, as), nb = list_argument(p, args, 1, vars, b, bs), n = 0;
  if (na < 0 || nb < 0) return 0;
  for (int32_t k = 0; k < nb; ++k) {
    ASLC_LOOP_CONSTANT(MAX_ELEMENTS);
    if (op == SET_UNION || (op == SET_INTERSECTION && set_contains(p, as, na, bs[k]))) set_add(p, set, &n, bs[k]);
  }
  for (int32_t k = 0; k < na; ++k) {
    ASLC_LOOP_CONSTANT(MAX_ELEMENTS);
    if (op == SET_UNION || (op == SET_DIFFERENCE && !set_contains(p, bs, nb, as[k]))) set_add(p, set, &n, as[k]);
  }
  return bind_slice(p, argument(args, 2), set, 0, n, out, vars, trail);
}

uint32_t aslc_rt_ia_union(const aslc_program *p, const aslc_cell *args, uint32_t count, aslc_cell *vars,
                          aslc_trail *trail) {
  (void)count;
  return set_operation(p, args, vars, trail, SET_UNION);
}

uint32_t aslc_rt_ia_intersection(const aslc_program *p, const aslc_cell *args, uint32_t count, aslc_cell *vars,
                                 aslc_trail *trail) {
  (void)count;
  return set_operation(p, args, vars, trail, SET_INTERSECTION);
}

uint32_t aslc_rt_ia_difference(const aslc_program *p, const aslc_cell *args, uint32_t count, aslc_cell *vars,
                               aslc_trail *trail) {
  (void)count;
  return set_operation(p, args, vars, trail, SET_DIFFERENCE);
}

/* ------------------------------------------------------------- queries */

uint32_t aslc_rt_bag_add(const aslc_program *p, const aslc_cell *term, const aslc_cell *vars, aslc_bag *bag) {
  bag->count++;
  if (!term) return 1;
  int32_t n = aslc_rt_build(p, term, vars, bag->cells + bag->used, ASLC_BAG_CELLS - bag->used);
  if (n < 0) {
    /* Jason would list an expression it cannot evaluate as it is. */
    aslc_rt_fault(p, n == -1 ? ASLC_FAULT_TERM_TOO_LARGE : ASLC_FAULT_UNSUPPORTED);
    return 0;
  }
  bag->used += (uint32_t)n;
  return 1;
}

/* The bag's instances, in the order they were added. */
static uint32_t bag_items(const aslc_bag *bag, const aslc_cell **items) {
  uint32_t n = 0;
  for (uint32_t at = 0; at < bag->used; at += bag->cells[at].size) {
    ASLC_LOOP_CONSTANT(ASLC_BAG_CELLS); /* each instance is a cell at least */
    items[n++] = bag->cells + at;
  }
  return n;
}

uint32_t aslc_rt_bag_list(const aslc_program *p, const aslc_cell *out, const aslc_bag *bag, aslc_cell *vars,
                          aslc_trail *trail) {
  term list;
  const aslc_cell *items[ASLC_BAG_CELLS];
  uint32_t n = bag_items(bag, items);
  return bind_slice(p, out, items, 0, (int32_t)n, list, vars, trail);
}

/* Jason's TreeSet: sorted, the first of equal instances kept. */
uint32_t aslc_rt_bag_set(const aslc_program *p, const aslc_cell *out, const aslc_bag *bag, aslc_cell *vars,
                         aslc_trail *trail) {
  term list;
  const aslc_cell *items[ASLC_BAG_CELLS], *set[ASLC_BAG_CELLS];
  uint32_t n = bag_items(bag, items);
  int32_t kept = 0;
  for (uint32_t k = 0; k < n; ++k) {
    ASLC_LOOP_CONSTANT(ASLC_BAG_CELLS);
    set_add(p, set, &kept, items[k]);
  }
  return bind_slice(p, out, set, 0, kept, list, vars, trail);
}

uint32_t aslc_rt_bag_count(const aslc_program *p, const aslc_cell *out, const aslc_bag *bag, aslc_cell *vars,
                           aslc_trail *trail) {
  return bind_int(p, out, (int32_t)bag->count, vars, trail);
}

/* ------------------------------------------------------------- type tests */

/* What Jason 3.3.2's Term methods answer (recorded from Jason: conformance
 * case 101): `~a` is a structure but no atom; lists, [] included, are
 * structures but no literals; unbound is none of them. */
static bool negated_atom(const aslc_program *p, const aslc_cell *t) { return p->atoms[t->value][0] == '~'; }

/* The argument's value, in `t`; each test below is on it. (Direct code,
 * no table of tests: the latency analysis follows no indirect call.) */
#define TYPE_TEST(name, holds)                                                                                 \
  uint32_t aslc_rt_ia_##name(const aslc_program *p, const aslc_cell *args, uint32_t count, aslc_cell *vars,  \
                             aslc_trail *trail) {                                                            \
    (void)count, (void)trail;                                                                                \
    term t;                                                                                                  \
    return value_of(p, args, vars, t) && (holds);                                                            \
  }

TYPE_TEST(atom, t->tag == ASLC_ATOM && !negated_atom(p, t))
TYPE_TEST(number, aslc_rt_is_number(t))
TYPE_TEST(string, t->tag == ASLC_STRING)
TYPE_TEST(list, is_list(t))
TYPE_TEST(literal, t->tag == ASLC_ATOM || t->tag == ASLC_STRUCT)
TYPE_TEST(structure, t->tag == ASLC_STRUCT || is_list(t) || (t->tag == ASLC_ATOM && negated_atom(p, t)))
TYPE_TEST(ground, ground(t))
