/* Time and chance: .wait(ms), the clock's readings (.time, .date,
 * system.time) and random numbers (.random, math.random,
 * .set_random_seed), from the program's hooks (docs/abi.md): the clock,
 * in microseconds, and a seed for a generator of the runtime's own.
 * Jason draws from java.util.Random, whose sequence no 32-bit board
 * reproduces; this one gives the same numbers for the same seed. The
 * internal actions have library.c's form; the functions math.c's. */
#include "internal.h"

/* ------------------------------------------------------------- values */

/* Java's (long) cast of a number, within 32 bits. */
static int32_t whole_of(const aslc_cell *c) {
  return c->tag == ASLC_INT ? (int32_t)c->value : aslc_rt_float_to_int(aslc_rt_as_float(c));
}

/* The value of argument k (an unbound variable is a FREE cell); false if
 * it has no single-cell value, which these actions never take. */
static bool value_at(const aslc_program *p, const aslc_cell *args, uint32_t k, const aslc_cell *vars, aslc_cell *out) {
  aslc_cell built[ASLC_SCRATCH_CELLS];
  int32_t n = aslc_rt_build(p, aslc_rt_skip(args, k), vars, built, ASLC_SCRATCH_CELLS);
  if (n == -1) aslc_rt_fault(p, ASLC_FAULT_TERM_TOO_LARGE);
  if (n <= 0) return false;
  *out = built[0];
  return true;
}

static bool bind(const aslc_program *p, const aslc_cell *arg, aslc_cell value, aslc_cell *vars, aslc_trail *trail) {
  return aslc_rt_unify(p, arg, &value, vars, trail) != 0;
}

static bool bind_int(const aslc_program *p, const aslc_cell *args, uint32_t k, int32_t n, aslc_cell *vars,
                     aslc_trail *trail) {
  return bind(p, aslc_rt_skip(args, k), aslc_rt_int_cell(n), vars, trail);
}

/* ------------------------------------------------------------- the clock */

/* The clock's time `.wait`'s argument k ends at, in `wake`: after that many
 * ms (Java's (long) of the number); UINT64_MAX for a negative time, which
 * never ends, as in Jason, whose timer is then never set. An aslc_outcome: CONTINUE, or FAIL for an unbound
 * variable, STOP after a fault (no number: an event or a formula bound to
 * a variable, which is not compiled). */
static uint32_t deadline(const aslc_program *p, const aslc_cell *args, uint32_t k, aslc_cell *vars, uint64_t *wake) {
  aslc_cell ms;
  if (!value_at(p, args, k, vars, &ms)) return p->state->status == ASLC_FAULT ? ASLC_STOP : ASLC_FAIL;
  if (!aslc_rt_is_number(&ms)) {
    aslc_rt_fault(p, ASLC_FAULT_UNSUPPORTED);
    return ASLC_STOP;
  }
  int32_t wait = whole_of(&ms);
  *wake = wait < 0 ? UINT64_MAX : aslc_hook_clock() + (uint64_t)wait * 1000u;
  return ASLC_CONTINUE;
}

/* .wait(ms): the intention waits until then. */
uint32_t aslc_rt_ia_wait(const aslc_program *p, const aslc_cell *args, uint32_t count, aslc_cell *vars,
                         uint32_t intention) {
  (void)count;
  uint64_t wake;
  uint32_t outcome = deadline(p, args, 0, vars, &wake);
  return outcome == ASLC_CONTINUE ? aslc_rt_wait_until(p, intention, wake) : outcome;
}

uint32_t aslc_rt_ia_wait_event(const aslc_program *p, uint32_t trigger, const aslc_cell *args, uint32_t count,
                               aslc_cell *vars, uint32_t intention) {
  uint64_t timeout = UINT64_MAX;
  uint32_t outcome = count > 1 ? deadline(p, args, 1, vars, &timeout) : ASLC_CONTINUE;
  return outcome == ASLC_CONTINUE ? aslc_rt_wait_event(p, intention, trigger, args, timeout, count > 2) : outcome;
}

static uint64_t milliseconds(void) { return aslc_hook_clock() / 1000u; }

/* .time(H, M, S) and .time(H, M, S, MS): the time of day, UTC. */
uint32_t aslc_rt_ia_time(const aslc_program *p, const aslc_cell *args, uint32_t count, aslc_cell *vars,
                         aslc_trail *trail) {
  uint32_t of_day = (uint32_t)(milliseconds() % 86400000u);
  bool holds = bind_int(p, args, 0, (int32_t)(of_day / 3600000u), vars, trail) &&
               bind_int(p, args, 1, (int32_t)(of_day / 60000u % 60u), vars, trail) &&
               bind_int(p, args, 2, (int32_t)(of_day / 1000u % 60u), vars, trail);
  if (holds && count == 4) holds = bind_int(p, args, 3, (int32_t)(of_day % 1000u), vars, trail);
  return holds;
}

/* .date(Y, M, D): the day, UTC; the civil calendar from the days since
 * 1970-01-01 (the proleptic Gregorian one, in 400-year eras from
 * 0000-03-01). */
uint32_t aslc_rt_ia_date(const aslc_program *p, const aslc_cell *args, uint32_t count, aslc_cell *vars,
                         aslc_trail *trail) {
  (void)count;
  uint32_t days = (uint32_t)(milliseconds() / 86400000u) + 719468u; /* since 0000-03-01 */
  uint32_t era = days / 146097u, day_of_era = days % 146097u;
  uint32_t year_of_era = (day_of_era - day_of_era / 1460u + day_of_era / 36524u - day_of_era / 146096u) / 365u;
  uint32_t day_of_year = day_of_era - (365u * year_of_era + year_of_era / 4u - year_of_era / 100u);
  uint32_t shifted_month = (5u * day_of_year + 2u) / 153u; /* from March */
  uint32_t day = day_of_year - (153u * shifted_month + 2u) / 5u + 1u;
  uint32_t month = shifted_month < 10u ? shifted_month + 3u : shifted_month - 9u;
  uint32_t year = year_of_era + era * 400u + (month <= 2u);
  return bind_int(p, args, 0, (int32_t)year, vars, trail) && bind_int(p, args, 1, (int32_t)month, vars, trail) &&
         bind_int(p, args, 2, (int32_t)day, vars, trail);
}

/* system.time: Jason's milliseconds; an int while 32 bits hold them (24.8
 * days from the epoch), then, as other values beyond 32 bits, a fault. */
uint32_t aslc_rt_fn_time(const aslc_program *p, const aslc_cell *args, const aslc_cell *list, const aslc_cell *vars,
                         aslc_cell *out) {
  (void)args, (void)list, (void)vars;
  uint64_t ms = milliseconds();
  if (ms > INT32_MAX) {
    aslc_rt_fault(p, ASLC_FAULT_UNSUPPORTED);
    return 0;
  }
  *out = (aslc_cell){ASLC_INT, 0, 1, (uint32_t)ms};
  return 1;
}

/* ------------------------------------------------------------- chance */

/* A seed spread over all 32 bits (MurmurHash3's finalizer), never 0,
 * which xorshift would keep. */
void aslc_rt_seed(const aslc_program *p, uint32_t seed) {
  seed ^= seed >> 16;
  seed *= 0x85EBCA6Bu;
  seed ^= seed >> 13;
  seed *= 0xC2B2AE35u;
  seed ^= seed >> 16;
  p->state->random = seed ? seed : 0x6D2B79F5u;
}

/* Marsaglia's xorshift32: period 2^32 - 1, three shifts a number. */
static uint32_t next_random(const aslc_program *p) {
  uint32_t x = p->state->random;
  x ^= x << 13;
  x ^= x >> 17;
  x ^= x << 5;
  p->state->random = x;
  return x;
}

/* Uniform in [0, 1): the top 24 bits, exact in a float. */
static float next_unit(const aslc_program *p) { return (float)(next_random(p) >> 8) * 0x1p-24f; }

/* .random(X): a number in [0, 1). .random(X, N): the first of the N numbers
 * Jason would give on backtracking (all of them when N is 0), so one; none
 * when (int) N < 0. .random(L, X) and .random(L, X, N): an element of L
 * drawn the same way; [] has none. As Jason checks: X must be unbound, N a
 * number, or the action fails. */
uint32_t aslc_rt_ia_random(const aslc_program *p, const aslc_cell *args, uint32_t count, aslc_cell *vars,
                           aslc_trail *trail) {
  aslc_cell first, second, third;
  if (!value_at(p, args, 0, vars, &first)) return 0;
  if (first.tag != ASLC_CONS && first.tag != ASLC_NIL) {
    if (first.tag != ASLC_FREE) return 0;
    if (count == 2 && (!value_at(p, args, 1, vars, &second) || !aslc_rt_is_number(&second) || whole_of(&second) < 0)) return 0;
    return bind(p, args, aslc_rt_float_cell(next_unit(p)), vars, trail);
  }
  if (!value_at(p, args, 1, vars, &second) || second.tag != ASLC_FREE) return 0;
  if (count == 3 && (!value_at(p, args, 2, vars, &third) || !aslc_rt_is_number(&third) || whole_of(&third) < 0)) return 0;
  aslc_cell list[ASLC_SCRATCH_CELLS];
  int32_t n = aslc_rt_build(p, args, vars, list, ASLC_SCRATCH_CELLS);
  if (n <= 0) return 0;
  /* The elements, each after its CONS cell; at most 16 in 32 cells. */
  const aslc_cell *items[ASLC_SCRATCH_CELLS / 2];
  uint32_t elements = 0;
  for (const aslc_cell *t = list; t->tag == ASLC_CONS; t = t + 1 + t[1].size) {
    ASLC_LOOP_CONSTANT(ASLC_SCRATCH_CELLS / 2);
    items[elements++] = t + 1;
  }
  if (elements == 0) return 0;
  const aslc_cell *chosen = items[(next_random(p) >> 8) * elements >> 24];
  for (uint32_t k = 0; k < chosen->size; ++k) {
    ASLC_LOOP_BOUND(ASLC_BOUND_TERM_CELLS);
    if (chosen[k].tag != ASLC_FREE) continue;
    aslc_rt_fault(p, ASLC_FAULT_UNSUPPORTED); /* Jason would share the variable: a ground copy cannot */
    return 0;
  }
  return aslc_rt_unify(p, aslc_rt_skip(args, 1), chosen, vars, trail) != 0;
}

/* .set_random_seed(S): the numbers that follow are those of seed S (Java's
 * (long) of it, within 32 bits). */
uint32_t aslc_rt_ia_set_random_seed(const aslc_program *p, const aslc_cell *args, uint32_t count, aslc_cell *vars,
                                    aslc_trail *trail) {
  (void)count, (void)trail;
  aslc_cell seed;
  if (!value_at(p, args, 0, vars, &seed) || !aslc_rt_is_number(&seed)) return 0;
  aslc_rt_seed(p, (uint32_t)whole_of(&seed));
  return 1;
}

/* math.random: in [0, 1); math.random(N): that times N, or, as Jason does
 * when N is no number, the number alone. */
uint32_t aslc_rt_fn_random(const aslc_program *p, const aslc_cell *args, const aslc_cell *list, const aslc_cell *vars,
                           aslc_cell *out) {
  (void)args, (void)list, (void)vars;
  *out = aslc_rt_float_cell(next_unit(p));
  return 1;
}

uint32_t aslc_rt_fn_random_scaled(const aslc_program *p, const aslc_cell *args, const aslc_cell *list,
                                  const aslc_cell *vars, aslc_cell *out) {
  (void)list, (void)vars;
  float unit = next_unit(p);
  *out = aslc_rt_float_cell(aslc_rt_is_number(&args[0]) ? unit * aslc_rt_as_float(&args[0]) : unit);
  return 1;
}
