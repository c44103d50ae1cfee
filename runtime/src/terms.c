/* Terms: unification of a pattern (a constant term of the program, with
 * variables) against a ground value, evaluation of arithmetic and relational
 * expressions, and printing in Jason's format. */
#include "internal.h"
#include "loop_bound.h"

#include "format.h"

/* ------------------------------------------------------------- numbers */


/* An integer result beyond 32 bits: Jason computes it exactly (in
 * doubles), so it is no value this profile can hold; the agent stops. */
static bool overflow(const aslc_program *p) {
  aslc_rt_fault(p, ASLC_FAULT_UNSUPPORTED);
  return false;
}

static bool int_result(const aslc_program *p, bool overflowed, const int32_t *r, aslc_cell *out) {
  if (overflowed) return overflow(p);
  *out = aslc_rt_int_cell(*r);
  return true;
}

static bool arithmetic(const aslc_program *p, uint32_t op, const aslc_cell *a, const aslc_cell *b, aslc_cell *out) {
  if (!aslc_rt_is_number(a) || (b && !aslc_rt_is_number(b))) return false;
  bool ints = a->tag == ASLC_INT && (!b || b->tag == ASLC_INT);
  int32_t x = (int32_t)a->value, y = b ? (int32_t)b->value : 0, r = 0;
  if (op == ASLC_OP_NEG) {
    if (ints) return int_result(p, __builtin_sub_overflow(0, x, &r), &r, out);
    *out = aslc_rt_float_cell(-aslc_rt_as_float(a));
    return true;
  }
  switch (op) {
    case ASLC_OP_ADD:
      if (ints) return int_result(p, __builtin_add_overflow(x, y, &r), &r, out);
      *out = aslc_rt_float_cell(aslc_rt_as_float(a) + aslc_rt_as_float(b));
      return true;
    case ASLC_OP_SUB:
      if (ints) return int_result(p, __builtin_sub_overflow(x, y, &r), &r, out);
      *out = aslc_rt_float_cell(aslc_rt_as_float(a) - aslc_rt_as_float(b));
      return true;
    case ASLC_OP_MUL:
      if (ints) return int_result(p, __builtin_mul_overflow(x, y, &r), &r, out);
      *out = aslc_rt_float_cell(aslc_rt_as_float(a) * aslc_rt_as_float(b));
      return true;
    case ASLC_OP_DIV: *out = aslc_rt_float_cell(aslc_rt_as_float(a) / aslc_rt_as_float(b)); return true;
    case ASLC_OP_IDIV: {
      /* Jason: (int) x / (int) y; dividing by zero is an arithmetic error,
       * which fails the formula. */
      int32_t n = ints ? x : aslc_rt_float_to_int(aslc_rt_as_float(a)), d = ints ? y : aslc_rt_float_to_int(aslc_rt_as_float(b));
      if (d == 0) return false;
      *out = aslc_rt_int_cell(n == INT32_MIN && d == -1 ? INT32_MIN : n / d); /* C truncates toward zero, as Java */
      return true;
    }
    case ASLC_OP_MOD:
      /* Java's % on doubles: the sign of x, NaN for a zero divisor. */
      if (!ints || y == 0) *out = aslc_rt_float_cell(aslc_rt_float_mod(aslc_rt_as_float(a), aslc_rt_as_float(b)));
      else *out = aslc_rt_int_cell(y == -1 ? 0 : x % y);
      return true;
    case ASLC_OP_POW:
      *out = aslc_rt_float_cell(aslc_agent_power(aslc_rt_as_float(a), aslc_rt_as_float(b)));
      return true;
    default: return false;
  }
}

/* ------------------------------------------------------------- values */

/* A function's argument: numbers and strings reach the function as values,
 * a list (written or a variable's) as its cells, which the function walks
 * (`*list`: the first list argument), a structure as its first cell, which
 * it reports. Inlined: the recursion stays in aslc_rt_value. */
static inline __attribute__((always_inline)) bool function_argument(const aslc_program *p, const aslc_cell *arg,
                                                                   const aslc_cell *vars, aslc_cell *out,
                                                                   const aslc_cell **list) {
  const aslc_cell *c = arg->tag == ASLC_VAR ? &vars[arg->value] : arg;
  if (c->tag == ASLC_FREE) return false;
  if (c->tag == ASLC_CONS || c->tag == ASLC_NIL || c->tag == ASLC_STRUCT) {
    if (!*list && c->tag != ASLC_STRUCT) *list = c;
    *out = *c;
    return true;
  }
  return aslc_rt_value(p, arg, vars, out);
}

uint32_t aslc_rt_value(const aslc_program *p, const aslc_cell *t, const aslc_cell *vars, aslc_cell *out) {
  ASLC_RECURSION_BOUND(ASLC_BOUND_TERM_CALLS); /* one call per cell of the expression */
  switch (t->tag) {
    case ASLC_VAR:
      /* Unbound, or a structure or list: no single value. */
      if (vars[t->value].tag == ASLC_FREE || vars[t->value].size > 1) return false;
      *out = vars[t->value];
      return true;
    case ASLC_OP: {
      if (t->value > ASLC_OP_NEG) return false;
      aslc_cell a, b;
      if (!aslc_rt_value(p, t + 1, vars, &a)) return false;
      if (t->arity == 1) return arithmetic(p, t->value, &a, 0, out);
      if (!aslc_rt_value(p, t + 1 + t[1].size, vars, &b)) return false;
      return arithmetic(p, t->value, &a, &b, out);
    }
    case ASLC_FUNCTION: {
      if (!(p->flags & ASLC_PROGRAM_FUNCTIONS)) return false; /* none: the program calls no function */
      aslc_cell v[2]; /* its arguments: two at most */
      const aslc_cell *list = 0;
      if (t->arity > 0 && !function_argument(p, t + 1, vars, &v[0], &list)) return false;
      if (t->arity > 1 && !function_argument(p, t + 1 + t[1].size, vars, &v[1], &list)) return false;
      return aslc_agent_function(p, t->value, v, list, vars, out);
    }
    case ASLC_INT:
    case ASLC_FLOAT:
    case ASLC_ATOM:
    case ASLC_STRING:
    case ASLC_NIL: *out = *t; return true;
    default: return false; /* structures are no single value */
  }
}

int32_t aslc_rt_build(const aslc_program *p, const aslc_cell *t, const aslc_cell *vars, aslc_cell *out, uint32_t room) {
  /* Each call writes a cell of at most ASLC_SCRATCH_CELLS, or fails. */
  ASLC_RECURSION_BOUND(ASLC_BOUND_TERM_CALLS);
  if (room == 0) return -1;
  switch (t->tag) {
    case ASLC_VAR: {
      const aslc_cell *slot = &vars[t->value];
      /* An unbound slot is one FREE cell: a slot never bound is all zeros
       * (size 0), one unbound by undo keeps its old value. */
      if (slot->tag == ASLC_FREE) {
        out->tag = ASLC_FREE;
        out->arity = 0;
        out->size = 1;
        out->value = 0;
        return 1;
      }
      if (slot->size > room) return -1;
      __builtin_memcpy(out, slot, slot->size * sizeof *slot);
      return slot->size;
    }
    case ASLC_ANON: out->tag = ASLC_FREE; out->arity = 0; out->size = 1; out->value = 0; return 1;
    case ASLC_OP:
    case ASLC_FUNCTION: return aslc_rt_value(p, t, vars, out) ? 1 : -2;
    case ASLC_STRUCT:
    case ASLC_CONS: {
      uint32_t used = 1;
      const aslc_cell *arg = t + 1;
      for (uint32_t k = 0; k < t->arity; ++k) {
        ASLC_LOOP_BOUND(ASLC_BOUND_TERM_CELLS); /* each argument is a cell at least */
        int32_t n = aslc_rt_build(p, arg, vars, out + used, room - used);
        if (n < 0) return n;
        used += (uint32_t)n;
        arg += arg->size;
      }
      *out = *t;
      out->size = (uint16_t)used;
      return (int32_t)used;
    }
    default: *out = *t; return 1;
  }
}

int32_t aslc_rt_build_args(const aslc_program *p, const aslc_cell *args, uint32_t count, const aslc_cell *vars,
                           aslc_cell *out, uint32_t room) {
  uint32_t used = 0;
  for (uint32_t k = 0; k < count; ++k) {
    ASLC_LOOP_BOUND(ASLC_BOUND_ARGUMENTS);
    int32_t n = aslc_rt_build(p, args, vars, out + used, room - used);
    if (n == -1) aslc_rt_fault(p, ASLC_FAULT_TERM_TOO_LARGE);
    if (n < 0) return n;
    used += (uint32_t)n;
    args += args->size;
  }
  return (int32_t)used;
}

/* Jason numbers compare by value: 1 = 1.0. */
static bool same_atomic(const aslc_cell *a, const aslc_cell *b) {
  if (aslc_rt_is_number(a) && aslc_rt_is_number(b)) {
    if (a->tag == ASLC_INT && b->tag == ASLC_INT) return a->value == b->value;
    return aslc_rt_as_float(a) == aslc_rt_as_float(b);
  }
  return a->tag == b->tag && a->value == b->value;
}

bool aslc_rt_equal(const aslc_cell *a, const aslc_cell *b) {
  if (a->size != b->size || a->arity != b->arity) return false;
  if (a->tag == ASLC_STRUCT || a->tag == ASLC_CONS) {
    for (uint32_t k = 0; k < a->size; ++k) {
      ASLC_LOOP_BOUND(ASLC_BOUND_TERM_CELLS);
      if (!same_atomic(a + k, b + k) || a[k].arity != b[k].arity) return false;
    }
    return true;
  }
  return same_atomic(a, b);
}

/* ------------------------------------------------------------- unification */

static bool ground(const aslc_cell *t) {
  for (uint32_t k = 0; k < t->size; ++k) {
    ASLC_LOOP_BOUND(ASLC_BOUND_TERM_CELLS);
    if (t[k].tag == ASLC_FREE) return false;
  }
  return true;
}

void aslc_rt_undo(aslc_cell *vars, aslc_trail *trail, uint32_t mark) {
  while (trail->count > mark) {
    ASLC_LOOP_BOUND(ASLC_BOUND_TRAIL);
    vars[trail->slots[--trail->count]].tag = ASLC_FREE;
  }
}

uint32_t aslc_rt_unify(const aslc_program *p, const aslc_cell *t, const aslc_cell *v, aslc_cell *vars, aslc_trail *trail) {
  /* Each call is at a cell of the value `v`, at most twice (a bound
   * variable hands its value on at the same cell). */
  ASLC_RECURSION_BOUND(ASLC_BOUND_TERM_CALLS);
  if (v->tag == ASLC_FREE) return true; /* an unbound argument matches anything */
  switch (t->tag) {
    case ASLC_ANON: return true;
    case ASLC_VAR: {
      aslc_cell *slot = &vars[t->value];
      /* Bound: its value (ground) matches as a pattern would. */
      if (slot->tag != ASLC_FREE) return aslc_rt_unify(p, slot, v, vars, trail);
      if (v->size > 1u + t->arity || trail->count >= ASLC_TRAIL_MAX) {
        aslc_rt_fault(p, ASLC_FAULT_TERM_TOO_LARGE); /* more than the room the analysis gave it */
        return false;
      }
      if (!ground(v)) {
        aslc_rt_fault(p, ASLC_FAULT_UNSUPPORTED); /* a structure with unbound variables inside */
        return false;
      }
      __builtin_memcpy(slot, v, v->size * sizeof *v);
      trail->slots[trail->count++] = (uint16_t)t->value;
      return true;
    }
    case ASLC_OP:
    case ASLC_FUNCTION: {
      aslc_cell x;
      return aslc_rt_value(p, t, vars, &x) && v->size == 1 && same_atomic(&x, v);
    }
    case ASLC_STRUCT:
    case ASLC_CONS: {
      if (v->tag != t->tag || v->arity != t->arity || v->value != t->value) return false;
      const aslc_cell *a = t + 1, *b = v + 1;
      for (uint32_t k = 0; k < t->arity; ++k) {
        ASLC_LOOP_BOUND(ASLC_BOUND_TERM_CELLS);
        if (!aslc_rt_unify(p, a, b, vars, trail)) return false;
        a += a->size;
        b += b->size;
      }
      return true;
    }
    default: return v->size == 1 && same_atomic(t, v);
  }
}

uint32_t aslc_rt_unify_atomic(const aslc_program *p, const aslc_cell *t, const aslc_cell *v, aslc_cell *vars,
                              aslc_trail *trail) {
  switch (t->tag) {
    case ASLC_ANON: return true;
    case ASLC_VAR: {
      aslc_cell *slot = &vars[t->value];
      /* Bound: to a ground term, which is v only if it is atomic. */
      if (slot->tag != ASLC_FREE) return slot->size == 1 && same_atomic(slot, v);
      if (trail->count >= ASLC_TRAIL_MAX) {
        aslc_rt_fault(p, ASLC_FAULT_TERM_TOO_LARGE);
        return false;
      }
      *slot = *v;
      trail->slots[trail->count++] = (uint16_t)t->value;
      return true;
    }
    case ASLC_OP:
    case ASLC_FUNCTION: {
      aslc_cell x;
      return aslc_rt_value(p, t, vars, &x) && same_atomic(&x, v);
    }
    case ASLC_STRUCT:
    case ASLC_CONS: return false;
    default: return same_atomic(t, v);
  }
}

bool aslc_rt_shares(const aslc_cell *args, uint32_t count, const aslc_cell *vars) {
  uint32_t cells = (uint32_t)(aslc_rt_skip(args, count) - args);
  for (uint32_t a = 0; a < cells; ++a) {
    ASLC_LOOP_BOUND(ASLC_BOUND_ARGUMENTS); /* the cells of a stored argument list */
    if (args[a].tag != ASLC_VAR || vars[args[a].value].tag != ASLC_FREE) continue;
    for (uint32_t b = a + 1; b < cells; ++b) {
      ASLC_LOOP_BOUND(ASLC_BOUND_ARGUMENTS);
      if (args[b].tag == ASLC_VAR && args[b].value == args[a].value) return true;
    }
  }
  return false;
}

uint32_t aslc_rt_unify_args(const aslc_program *p, const aslc_cell *patterns, uint32_t count, const aslc_cell *values,
                            aslc_cell *vars, aslc_trail *trail) {
  uint32_t mark = trail->count;
  for (uint32_t k = 0; k < count; ++k) {
    ASLC_LOOP_BOUND(ASLC_BOUND_ARGUMENTS);
    if (!aslc_rt_unify(p, patterns, values, vars, trail)) {
      aslc_rt_undo(vars, trail, mark);
      return 0;
    }
    patterns += patterns->size;
    values += values->size;
  }
  return 1;
}

/* ------------------------------------------------------------- action arguments */

uint32_t aslc_rt_arg_int(const aslc_program *p, const aslc_cell *pattern, const aslc_cell *vars, int32_t *out) {
  aslc_cell v;
  if (!aslc_rt_value(p, pattern, vars, &v) || v.tag != ASLC_INT) return 0;
  *out = (int32_t)v.value;
  return 1;
}

uint32_t aslc_rt_arg_float(const aslc_program *p, const aslc_cell *pattern, const aslc_cell *vars, float *out) {
  aslc_cell v;
  if (!aslc_rt_value(p, pattern, vars, &v) || !aslc_rt_is_number(&v)) return 0;
  *out = aslc_rt_as_float(&v);
  return 1;
}

uint32_t aslc_rt_arg_text(const aslc_program *p, const aslc_cell *pattern, const aslc_cell *vars, const char **out) {
  aslc_cell v;
  if (!aslc_rt_value(p, pattern, vars, &v)) return 0;
  if (v.tag == ASLC_ATOM) *out = p->atoms[v.value];
  else if (v.tag == ASLC_STRING) *out = p->strings[v.value];
  else return 0;
  return 1;
}

/* ------------------------------------------------------------- relations */

static int compare_text(const char *a, const char *b) {
  while (*a && *a == *b) {
    ASLC_LOOP_BOUND(ASLC_BOUND_TEXT); /* the program's atoms and strings */
    ++a, ++b;
  }
  return (unsigned char)*a - (unsigned char)*b;
}

static bool order(const aslc_program *p, uint32_t op, const aslc_cell *a, const aslc_cell *b) {
  int c;
  if (aslc_rt_is_number(a) && aslc_rt_is_number(b)) {
    if (a->tag == ASLC_INT && b->tag == ASLC_INT) {
      int32_t x = (int32_t)a->value, y = (int32_t)b->value;
      c = x < y ? -1 : x > y;
    } else {
      float x = aslc_rt_as_float(a), y = aslc_rt_as_float(b);
      c = x < y ? -1 : x > y;
    }
  } else if (a->tag == b->tag && a->tag == ASLC_ATOM) {
    c = compare_text(p->atoms[a->value], p->atoms[b->value]);
  } else if (a->tag == b->tag && a->tag == ASLC_STRING) {
    c = compare_text(p->strings[a->value], p->strings[b->value]);
  } else {
    return false;
  }
  switch (op) {
    case ASLC_OP_LT: return c < 0;
    case ASLC_OP_LE: return c <= 0;
    case ASLC_OP_GT: return c > 0;
    default: return c >= 0;
  }
}

static bool is_structure(const aslc_cell *t) { return t->tag == ASLC_STRUCT || t->tag == ASLC_CONS; }

/* One side of `a = b` is a single cell (a variable, a number, an
 * expression): its value, or for an unbound variable the other side's
 * ground value, is unified with the other side. Not inlined, so that its
 * scratch term is on the stack once, not once per nesting level. */
static __attribute__((noinline)) bool unify_single(const aslc_program *p, const aslc_cell *single, const aslc_cell *other,
                                                   aslc_cell *vars, aslc_trail *trail) {
  bool unbound = single->tag == ASLC_VAR && vars[single->value].tag == ASLC_FREE;
  if (unbound && other->tag == ASLC_VAR && other->value == single->value) return true; /* X = X */
  const aslc_cell *source = unbound ? other : single, *target = unbound ? single : other;
  aslc_cell value[ASLC_SCRATCH_CELLS];
  int32_t n = aslc_rt_build(p, source, vars, value, ASLC_SCRATCH_CELLS);
  if (n == -1) aslc_rt_fault(p, ASLC_FAULT_TERM_TOO_LARGE);
  if (n < 0) return false; /* arithmetic on an unbound variable */
  if (!ground(value)) {
    aslc_rt_fault(p, ASLC_FAULT_UNSUPPORTED); /* two unbound variables, or one and an open structure */
    return false;
  }
  return aslc_rt_unify(p, target, value, vars, trail);
}

/* `a = b` where both sides may have unbound variables: structures match
 * argument by argument. */
static bool unify_patterns(const aslc_program *p, const aslc_cell *a, const aslc_cell *b, aslc_cell *vars, aslc_trail *trail) {
  ASLC_RECURSION_BOUND(ASLC_BOUND_TERM_CALLS); /* one call per cell of the patterns */
  if (a->tag == ASLC_ANON || b->tag == ASLC_ANON) return true;
  if (!is_structure(a)) return unify_single(p, a, b, vars, trail);
  if (!is_structure(b)) return unify_single(p, b, a, vars, trail);
  if (a->tag != b->tag || a->arity != b->arity || a->value != b->value) return false;
  const aslc_cell *x = a + 1, *y = b + 1;
  for (uint32_t k = 0; k < a->arity; ++k) {
    ASLC_LOOP_BOUND(ASLC_BOUND_TERM_CELLS); /* each argument is a cell at least */
    if (!unify_patterns(p, x, y, vars, trail)) return false;
    x += x->size;
    y += y->size;
  }
  return true;
}

bool aslc_rt_relation(const aslc_program *p, const aslc_cell *e, aslc_cell *vars, aslc_trail *trail) {
  const aslc_cell *lhs = e + 1, *rhs = e + 1 + e[1].size;
  switch (e->value) {
    case ASLC_OP_UNIFY: {
      uint32_t mark = trail->count;
      bool ok = unify_patterns(p, lhs, rhs, vars, trail);
      if (!ok) aslc_rt_undo(vars, trail, mark);
      return ok;
    }
    case ASLC_OP_EQ:
    case ASLC_OP_NE: {
      aslc_cell a[ASLC_SCRATCH_CELLS], b[ASLC_SCRATCH_CELLS];
      int32_t na = aslc_rt_build(p, lhs, vars, a, ASLC_SCRATCH_CELLS);
      int32_t nb = aslc_rt_build(p, rhs, vars, b, ASLC_SCRATCH_CELLS);
      if (na == -1 || nb == -1) {
        aslc_rt_fault(p, ASLC_FAULT_TERM_TOO_LARGE);
        return false;
      }
      if (na < 0 || nb < 0) return false; /* arithmetic on an unbound variable */
      bool same = ground(a) && ground(b) && aslc_rt_equal(a, b);
      return e->value == ASLC_OP_EQ ? same : !same;
    }
    case ASLC_OP_LT:
    case ASLC_OP_LE:
    case ASLC_OP_GT:
    case ASLC_OP_GE: {
      aslc_cell a, b;
      return aslc_rt_value(p, lhs, vars, &a) && aslc_rt_value(p, rhs, vars, &b) && order(p, e->value, &a, &b);
    }
    default: return false;
  }
}

/* The goals still to prove after the current one. */
typedef struct goals {
  const aslc_cell *goal;
  const struct goals *next;
} goals;

/* Proves `todo` left to right with backtracking: a later goal that fails
 * retries the other side of an earlier `|` ((X = 1 | X = 2) & X > 1 binds
 * 2). The recursion is as deep as the expression is nested. */
static bool solve(const aslc_program *p, const goals *todo, aslc_cell *vars, aslc_trail *trail) {
  ASLC_RECURSION_BOUND(ASLC_BOUND_TEST_CALLS);
  if (!todo) return true;
  const aslc_cell *e = todo->goal;
  if (e->tag != ASLC_OP) return false;
  const aslc_cell *lhs = e + 1, *rhs = e + 1 + e[1].size;
  uint32_t mark = trail->count;
  switch (e->value) {
    case ASLC_OP_AND: {
      goals second = {rhs, todo->next};
      goals first = {lhs, &second};
      return solve(p, &first, vars, trail);
    }
    case ASLC_OP_OR: {
      goals left = {lhs, todo->next}, right = {rhs, todo->next};
      if (solve(p, &left, vars, trail)) return true;
      aslc_rt_undo(vars, trail, mark);
      return solve(p, &right, vars, trail);
    }
    case ASLC_OP_NOT: {
      goals inner = {lhs, 0};
      bool holds = solve(p, &inner, vars, trail);
      aslc_rt_undo(vars, trail, mark); /* negation binds nothing */
      return !holds && solve(p, todo->next, vars, trail);
    }
    default:
      if (aslc_rt_relation(p, e, vars, trail) && solve(p, todo->next, vars, trail)) return true;
      aslc_rt_undo(vars, trail, mark);
      return false;
  }
}

uint32_t aslc_rt_test(const aslc_program *p, const aslc_cell *e, aslc_cell *vars, aslc_trail *trail) {
  goals all = {e, 0};
  return solve(p, &all, vars, trail);
}

/* ------------------------------------------------------------- printing */

typedef struct printer {
  unsigned used;
  char buffer[64];
} printer;

static void flush(printer *out) {
  if (out->used) aslc_hook_write(out->buffer, out->used);
  out->used = 0;
}

static void put(printer *out, const char *text, unsigned length) {
  for (unsigned k = 0; k < length; ++k) {
    ASLC_LOOP_BOUND(ASLC_BOUND_TEXT);
    if (out->used == sizeof out->buffer) flush(out);
    out->buffer[out->used++] = text[k];
  }
}

static void put_text(printer *out, const char *text) {
  unsigned n = 0;
  while (text[n]) {
    ASLC_LOOP_BOUND(ASLC_BOUND_TEXT);
    ++n;
  }
  put(out, text, n);
}

/* Strings are bare at the top level and quoted inside terms, as in Jason. */
static const aslc_cell *print_term(const aslc_program *p, printer *out, const aslc_cell *t, bool top) {
  ASLC_RECURSION_BOUND(ASLC_BOUND_TERM_CALLS); /* one call per cell of the term */
  char number[32];
  switch (t->tag) {
    case ASLC_INT: put(out, number, aslc_format_int((int32_t)t->value, number)); return t + 1;
    case ASLC_FLOAT: put(out, number, aslc_format_float(aslc_rt_as_float(t), number)); return t + 1;
    case ASLC_ATOM: put_text(out, p->atoms[t->value]); return t + 1;
    case ASLC_STRING:
      if (!top) put(out, "\"", 1);
      put_text(out, p->strings[t->value]);
      if (!top) put(out, "\"", 1);
      return t + 1;
    case ASLC_NIL: put(out, "[]", 2); return t + 1;
    case ASLC_STRUCT: {
      put_text(out, p->atoms[t->value]);
      const aslc_cell *arg = t + 1;
      for (uint32_t k = 0; k < t->arity; ++k) {
        ASLC_LOOP_BOUND(ASLC_BOUND_TERM_CELLS);
        put(out, k ? "," : "(", 1);
        arg = print_term(p, out, arg, false);
      }
      if (t->arity) put(out, ")", 1);
      return arg;
    }
    case ASLC_CONS: {
      put(out, "[", 1);
      const aslc_cell *item = t;
      for (;;) {
        ASLC_LOOP_BOUND(ASLC_BOUND_TERM_CELLS); /* a list cell each round */
        item = print_term(p, out, item + 1, false); /* the head; now at the tail */
        if (item->tag == ASLC_CONS) {
          put(out, ",", 1);
          continue;
        }
        if (item->tag != ASLC_NIL) {
          put(out, "|", 1);
          item = print_term(p, out, item, false);
        } else {
          ++item;
        }
        break;
      }
      put(out, "]", 1);
      return item;
    }
    default: put(out, "_", 1); return t + 1; /* an unbound variable */
  }
}

void aslc_rt_print(const aslc_program *p, const aslc_cell *args, uint32_t count, const aslc_cell *vars) {
  printer out;
  out.used = 0;
  aslc_cell value[ASLC_SCRATCH_CELLS];
  for (uint32_t k = 0; k < count; ++k) {
    ASLC_LOOP_BOUND(ASLC_BOUND_ARGUMENTS);
    int32_t n = aslc_rt_build(p, args, vars, value, ASLC_SCRATCH_CELLS);
    if (n == -1) {
      aslc_rt_fault(p, ASLC_FAULT_TERM_TOO_LARGE);
      return;
    }
    if (n < 0) { /* arithmetic on an unbound variable: print it as written */
      value[0].tag = ASLC_FREE;
      value[0].size = 1;
    }
    print_term(p, &out, value, true);
    args += args->size;
  }
  put(&out, "\n", 1);
  flush(&out);
}
