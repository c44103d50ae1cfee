/* Jason's reasoning cycle over static storage: events in a FIFO ring, one
 * handled per cycle; intentions in a round-robin ring, one formula per cycle;
 * failure handled by the nearest goal with a -!g plan. It mirrors the model
 * the bounds are computed on (analysis/Explorer.cpp) step for step. */
#include "internal.h"
#include "loop_bound.h"

/* ------------------------------------------------------------- storage */

static uint32_t frame_stride(const aslc_program *p) { return 8 + 8 * p->frame_cells; }
static uint32_t event_stride(const aslc_program *p) { return 8 + 8 * p->event_cells; }

static aslc_event *event_at(const aslc_program *p, uint32_t ring_index) {
  return (aslc_event *)(p->events + (ring_index % p->event_capacity) * event_stride(p));
}

static aslc_intention *intention_at(const aslc_program *p, uint32_t index) {
  return (aslc_intention *)(p->intentions + index * (4 + p->stack_capacity * frame_stride(p)));
}

static aslc_frame *frame_at(const aslc_program *p, aslc_intention *i, uint32_t depth) {
  return (aslc_frame *)((uint8_t *)(i + 1) + depth * frame_stride(p));
}

void aslc_rt_fault(const aslc_program *p, aslc_fault fault) {
  aslc_state *s = p->state;
  if (s->status == ASLC_FAULT) return;
  s->status = ASLC_FAULT;
  s->fault = (uint8_t)fault;
  aslc_hook_fault(p->name, fault);
}

static bool stopped(const aslc_program *p) { return p->state->status >= ASLC_HALTED; }

aslc_event *aslc_rt_reserve_event(const aslc_program *p, uint32_t trigger, uint32_t owner, uint32_t drop_to, bool tail) {
  aslc_state *s = p->state;
  if (s->event_count >= p->event_capacity) {
    aslc_rt_fault(p, ASLC_FAULT_EVENTS_FULL);
    return 0;
  }
  aslc_event *e = event_at(p, s->event_head + s->event_count);
  s->event_count++;
  e->trigger = (uint16_t)trigger;
  e->owner = (uint16_t)owner;
  e->drop_to = (uint16_t)drop_to;
  e->tail = tail;
  return e;
}

/* Posts a goal event with its arguments built from `args`; the outcome for
 * the posting intention: it waits (an owner) or goes on. */
static uint32_t post(const aslc_program *p, uint32_t trigger, const aslc_cell *args, uint32_t count,
                     const aslc_cell *vars, uint32_t owner, uint32_t drop_to, bool tail) {
  aslc_cell built[ASLC_SCRATCH_CELLS];
  int32_t n = 0;
  /* A program without event arguments (a constant) links no term code. */
  if (p->event_cells > 0 && count > 0) {
    uint32_t room = p->event_cells < ASLC_SCRATCH_CELLS ? p->event_cells : ASLC_SCRATCH_CELLS;
    n = aslc_rt_build_args(p, args, count, vars, built, room);
    if (n == -2) return ASLC_FAIL; /* arithmetic failed in an argument */
    if (n < 0) return ASLC_STOP;
  }
  aslc_event *e = aslc_rt_reserve_event(p, trigger, owner, drop_to, tail);
  if (!e) return ASLC_STOP;
  if (n > 0) __builtin_memcpy(e->args, built, (uint32_t)n * sizeof(aslc_cell));
  aslc_rt_notice(p, trigger, e->args);
  return owner == ASLC_NONE ? ASLC_CONTINUE : ASLC_SUSPEND;
}

uint32_t aslc_rt_post_goal(const aslc_program *p, uint32_t trigger, const aslc_cell *args, uint32_t count,
                           const aslc_cell *vars, uint32_t owner, uint32_t tail) {
  return post(p, trigger, args, count, vars, owner, ASLC_NONE, tail != 0);
}

uint32_t aslc_rt_post_goal0(const aslc_program *p, uint32_t trigger, uint32_t owner, uint32_t tail) {
  return post(p, trigger, 0, 0, 0, owner, ASLC_NONE, tail != 0);
}

uint32_t aslc_rt_frames_of(const aslc_program *p, uint32_t intention, uint32_t trigger) {
  aslc_intention *i = intention_at(p, intention);
  uint32_t held = 0;
  for (uint32_t depth = 0; depth < i->depth; ++depth) {
    ASLC_LOOP_BOUND(ASLC_BOUND_STACK);
    held += p->plans[frame_at(p, i, depth)->plan].trigger == trigger;
  }
  return held;
}

/* Copies `cells` ground cells to a new event (the slots may be the same one
 * when the queue was full: memmove). */
static void repost(const aslc_program *p, const aslc_cell *args, uint32_t cells, uint32_t trigger, uint32_t owner,
                   uint32_t drop_to) {
  if (cells > p->event_cells) {
    aslc_rt_fault(p, ASLC_FAULT_TERM_TOO_LARGE);
    return;
  }
  aslc_event *e = aslc_rt_reserve_event(p, trigger, owner, drop_to, false);
  if (e) __builtin_memmove(e->args, args, cells * sizeof(aslc_cell));
}

/* ------------------------------------------------------------- intentions */

static void release(const aslc_program *p, aslc_intention *i) {
  i->depth = 0;
  i->waiting = 0;
  p->state->intentions_live--;
}

static void dropped(const aslc_program *p, aslc_intention *i) {
  const aslc_plan *bottom = &p->plans[frame_at(p, i, 0)->plan];
  aslc_hook_dropped(p->name, p->atoms[p->triggers[bottom->trigger].name]);
  release(p, i);
}

/* The intention goes to the end of the run queue. */
static void enqueue(const aslc_program *p, uint32_t index) {
  aslc_state *s = p->state;
  p->run_queue[(s->run_head + s->run_count) % p->intention_capacity] = (uint16_t)index;
  s->run_count++;
}

/* A goal's plan has finished: its trigger, under the plan's bindings, is
 * unified with the `!g` or `?g` the frame below waits at, as Jason does
 * (also after a -!g plan). What does not unify binds nothing. */
static void hand_back(const aslc_program *p, const aslc_frame *done, aslc_frame *caller) {
  uint32_t site = caller->site;
  const aslc_plan *plan = &p->plans[done->plan];
  if (site == 0 || site > p->site_count || p->triggers[plan->trigger].kind < ASLC_ADD_GOAL) return; /* a belief plan answers no goal */
  caller->site = 0;
  if (aslc_rt_shares(plan->trigger_args, plan->trigger_arg_count, done->vars)) {
    aslc_rt_fault(p, ASLC_FAULT_UNSUPPORTED);
    return;
  }
  aslc_cell built[ASLC_SCRATCH_CELLS];
  if (aslc_rt_build_args(p, plan->trigger_args, plan->trigger_arg_count, done->vars, built, ASLC_SCRATCH_CELLS) < 0) return;
  aslc_trail trail;
  trail.count = 0;
  const aslc_site *s = &p->sites[site - 1u];
  aslc_rt_unify_args(p, s->args, s->count, built, caller->vars, &trail);
}

/* Pops finished plans (a return costs nothing), each handing its goal's
 * bindings back; an intention whose stack empties is done, otherwise it
 * goes to the end of the queue. */
/* A finished frame, already off the stack (or never on it), leaves: the
 * frames its -!g plan handled go with it, and its goal's bindings go to the
 * frame below. */
static void leave(const aslc_program *p, aslc_intention *i, const aslc_frame *done) {
  uint32_t drop_to = done->drop_to;
  if (drop_to != ASLC_NONE && drop_to < i->depth) i->depth = (uint16_t)drop_to;
  if (p->site_count > 0 && i->depth > 0) hand_back(p, done, frame_at(p, i, i->depth - 1u));
}

static void continue_with(const aslc_program *p, uint32_t index) {
  aslc_intention *i = intention_at(p, index);
  while (i->depth > 0) {
    ASLC_LOOP_BOUND(ASLC_BOUND_STACK); /* each round pops a frame */
    aslc_frame *top = frame_at(p, i, i->depth - 1u);
    if (top->pc < p->plans[top->plan].length) break;
    i->depth--;
    leave(p, i, top); /* the popped frame's cells are intact until a new frame is pushed */
  }
  if (i->depth == 0) {
    release(p, i);
    return;
  }
  enqueue(p, index);
}

/* ------------------------------------------------------------- .wait */

/* An intention slot's wait (rt.h, wake_times): its wake time, two words,
 * low first; in a program that waits for events, then the pool index of
 * the literal the event must unify with, the event's trigger (with
 * WAIT_ELAPSED: the .wait has a third argument) and the time it started. */
enum { WAIT_WORDS = 2, EVENT_WAIT_WORDS = 6, WAIT_ELAPSED = 1u << 16 };
static uint32_t *wait_of(const aslc_program *p, uint32_t index) {
  return p->wake_times + index * (p->flags & ASLC_PROGRAM_EVENT_WAITS ? EVENT_WAIT_WORDS : WAIT_WORDS);
}

static uint64_t wake_time(const aslc_program *p, uint32_t index) {
  const uint32_t *w = wait_of(p, index);
  return (uint64_t)w[1] << 32 | w[0];
}

uint32_t aslc_rt_wait_until(const aslc_program *p, uint32_t intention, uint64_t wake) {
  uint32_t *w = wait_of(p, intention);
  w[0] = (uint32_t)wake;
  w[1] = (uint32_t)(wake >> 32);
  intention_at(p, intention)->waiting = ASLC_WAIT_TIME;
  return ASLC_SUSPEND;
}

uint32_t aslc_rt_wait_event(const aslc_program *p, uint32_t intention, uint32_t trigger, const aslc_cell *literal,
                            uint64_t timeout, uint32_t elapsed) {
  aslc_rt_wait_until(p, intention, timeout);
  uint32_t *w = wait_of(p, intention);
  uint64_t now = aslc_hook_clock();
  w[2] = (uint32_t)(literal - p->pool);
  w[3] = trigger | (elapsed ? WAIT_ELAPSED : 0u);
  w[4] = (uint32_t)now;
  w[5] = (uint32_t)(now >> 32);
  intention_at(p, intention)->waiting = ASLC_WAIT_EVENT;
  return ASLC_SUSPEND;
}

/* .wait(E, T, Elapsed) has ended: Elapsed, the third pattern after the
 * literal, is unified with the milliseconds it took. */
static void bind_elapsed(const aslc_program *p, uint32_t index) {
  const uint32_t *w = wait_of(p, index);
  uint64_t start = (uint64_t)w[5] << 32 | w[4];
  uint64_t ms = (aslc_hook_clock() - start) / 1000u;
  aslc_cell took = {ASLC_INT, 0, 1, (uint32_t)(ms > INT32_MAX ? INT32_MAX : ms)};
  aslc_intention *i = intention_at(p, index);
  aslc_trail trail;
  trail.count = 0;
  aslc_rt_unify_args(p, aslc_rt_skip(p->pool + w[2], 2), 1, &took, frame_at(p, i, i->depth - 1u)->vars, &trail);
}

void aslc_rt_notice(const aslc_program *p, uint32_t trigger, const aslc_cell *args) {
  if (!(p->flags & ASLC_PROGRAM_EVENT_WAITS)) return;
  for (uint32_t k = 0; k < p->intention_capacity; ++k) {
    ASLC_LOOP_BOUND(ASLC_BOUND_INTENTIONS);
    aslc_intention *i = intention_at(p, k);
    const uint32_t *w = wait_of(p, k);
    if (i->waiting != ASLC_WAIT_EVENT || (w[3] & 0xFFFFu) != trigger) continue;
    const aslc_cell *literal = p->pool + w[2];
    if (literal->arity > 0) {
      /* Jason unifies the waited trigger with the event in the plan's
       * unifier: the bindings stay for the formulas after the .wait. */
      aslc_cell *vars = frame_at(p, i, i->depth - 1u)->vars;
      aslc_trail trail;
      trail.count = 0;
      if (!aslc_rt_unify_args(p, literal + 1, literal->arity, args, vars, &trail)) {
        aslc_rt_undo(vars, &trail, 0);
        continue;
      }
    }
    i->waiting = ASLC_WAIT_WOKEN;
  }
}

static void fail(const aslc_program *p, uint32_t index);

/* Waits that have ended put their intentions back, at the start of a cycle
 * as in Jason (the timer's runAtBeginOfNextCycle, also after the event it
 * waited for); a finished plan is popped then, as after any formula. A
 * wait for an event that did not come in time fails (Jason's
 * wait_timeout), but for one with a third argument, which goes on. */
static void wake_up(const aslc_program *p) {
  uint64_t now = aslc_hook_clock();
  for (uint32_t k = 0; k < p->intention_capacity; ++k) {
    ASLC_LOOP_BOUND(ASLC_BOUND_INTENTIONS);
    aslc_intention *i = intention_at(p, k);
    uint16_t waiting = i->waiting;
    if (waiting == ASLC_WAIT_NONE || (waiting != ASLC_WAIT_WOKEN && wake_time(p, k) > now)) continue;
    i->waiting = ASLC_WAIT_NONE;
    bool elapsed = waiting != ASLC_WAIT_TIME && (wait_of(p, k)[3] & WAIT_ELAPSED);
    if (elapsed) bind_elapsed(p, k);
    if (waiting == ASLC_WAIT_EVENT && !elapsed) fail(p, k);
    else continue_with(p, k);
  }
}

/* With no event and no intention to run, every intention waits: the
 * program learns when the first wait ends. */
static void sleep_if_waiting(const aslc_program *p) {
  aslc_state *s = p->state;
  if (s->status != ASLC_RUNNING || s->event_count > 0 || s->run_count > 0 || s->intentions_live == 0) return;
  uint64_t earliest = UINT64_MAX;
  for (uint32_t k = 0; k < p->intention_capacity; ++k) {
    ASLC_LOOP_BOUND(ASLC_BOUND_INTENTIONS);
    uint16_t waiting = intention_at(p, k)->waiting;
    if (waiting == ASLC_WAIT_WOKEN) return; /* its event came: it goes on in the next cycle */
    if (waiting != ASLC_WAIT_NONE && wake_time(p, k) < earliest) earliest = wake_time(p, k);
  }
  aslc_hook_sleep(earliest); /* UINT64_MAX: the waits end by events or never */
}

/* A formula failed: the nearest goal with a -!g plan handles it on top of
 * the failed frames; with none the intention is dropped. */
static void fail(const aslc_program *p, uint32_t index) {
  aslc_intention *i = intention_at(p, index);
  for (uint32_t depth = i->depth; depth-- > 0;) {
    ASLC_LOOP_BOUND(ASLC_BOUND_STACK); /* depth only falls */
    aslc_frame *f = frame_at(p, i, depth);
    if (f->drop_to != ASLC_NONE) { /* a running -!g plan: what it drops is done with */
      depth = f->drop_to;
      continue;
    }
    const aslc_plan *plan = &p->plans[f->plan];
    const aslc_trigger *goal = &p->triggers[plan->trigger];
    if (goal->kind != ASLC_ADD_GOAL || goal->failure == ASLC_NONE) continue;
    uint32_t posted = post(p, goal->failure, plan->trigger_args, plan->trigger_arg_count, f->vars, index, depth, false);
    if (posted == ASLC_FAIL) dropped(p, i); /* its arguments cannot be built: nothing can handle it */
    return;
  }
  dropped(p, i);
}

/* An internal goal event found no applicable plan. */
static void goal_failed(const aslc_program *p, uint32_t trigger, const aslc_cell *args, uint32_t owner) {
  const aslc_trigger *t = &p->triggers[trigger];
  if (t->kind == ASLC_ADD_GOAL && t->failure != ASLC_NONE) {
    repost(p, args, p->event_cells, t->failure, owner, intention_at(p, owner)->depth);
  } else if (t->kind == ASLC_REMOVE_GOAL) {
    dropped(p, intention_at(p, owner)); /* a failure plan that does not apply */
  } else {
    fail(p, owner);
  }
}

static uint32_t new_intention(const aslc_program *p) {
  for (uint32_t k = 0; k < p->intention_capacity; ++k) {
    ASLC_LOOP_BOUND(ASLC_BOUND_INTENTIONS);
    if (intention_at(p, k)->depth == 0) {
      p->state->intentions_live++;
      return k;
    }
  }
  aslc_rt_fault(p, ASLC_FAULT_INTENTIONS_FULL);
  return ASLC_NONE;
}

/* Jason's drop_all_*: no event is produced and no failure plan runs; the
 * intention that asks goes on (it is off the run queue while it runs). */
void aslc_rt_drop_all(const aslc_program *p, uint32_t current, uint32_t what) {
  aslc_state *s = p->state;
  uint32_t kept = 0;
  for (uint32_t k = 0; k < s->event_count; ++k) {
    ASLC_LOOP_BOUND(ASLC_BOUND_EVENTS);
    aslc_event *e = event_at(p, s->event_head + k);
    bool internal = e->owner != ASLC_NONE;
    bool goal = p->triggers[e->trigger].kind >= ASLC_ADD_GOAL;
    if ((what & ASLC_DROP_EVENTS) || (internal && (what & ASLC_DROP_INTENTIONS)) || (goal && (what & ASLC_DROP_GOAL_EVENTS))) {
      if (internal && intention_at(p, e->owner)->depth > 0) release(p, intention_at(p, e->owner));
      continue;
    }
    if (kept != k) __builtin_memcpy(event_at(p, s->event_head + kept), e, event_stride(p));
    kept++;
  }
  s->event_count = (uint16_t)kept;
  if (!(what & ASLC_DROP_INTENTIONS)) return;
  for (uint32_t k = 0; k < p->intention_capacity; ++k) {
    ASLC_LOOP_BOUND(ASLC_BOUND_INTENTIONS);
    if (k != current && intention_at(p, k)->depth > 0) release(p, intention_at(p, k));
  }
  s->run_count = 0;
}

/* ------------------------------------------------------------- atomic intentions */

/* Jason's atomic intentions: while an intention's stack holds an atomic
 * plan, it is selected before every other intention, and no event is
 * selected but the one it waits in (which goes first). At most one
 * intention is atomic: no other runs, and no other event starts a plan,
 * until it has finished its atomic plans. `state->atomic` names it. */

static bool holds_atomic_plan(const aslc_program *p, aslc_intention *i) {
  for (uint32_t depth = 0; depth < i->depth; ++depth) {
    ASLC_LOOP_BOUND(ASLC_BOUND_STACK);
    if (p->plans[frame_at(p, i, depth)->plan].flags & ASLC_PLAN_ATOMIC) return true;
  }
  return false;
}

/* After a phase: none is atomic once the atomic intention has finished its
 * atomic plans (or was dropped). */
static void update_atomic(const aslc_program *p) {
  aslc_state *s = p->state;
  if (s->atomic != 0 && !holds_atomic_plan(p, intention_at(p, s->atomic - 1u))) s->atomic = 0;
}

/* Moves intention `index` to the head of the run queue, the others keeping
 * their order; false if it is not queued (it waits in an event). */
static bool run_first(const aslc_program *p, uint32_t index) {
  aslc_state *s = p->state;
  for (uint32_t k = 0; k < s->run_count; ++k) {
    ASLC_LOOP_BOUND(ASLC_BOUND_INTENTIONS);
    uint16_t *slot = &p->run_queue[(s->run_head + k) % p->intention_capacity];
    if (*slot != index) continue;
    for (uint32_t j = k; j > 0; --j) {
      ASLC_LOOP_BOUND(ASLC_BOUND_INTENTIONS);
      p->run_queue[(s->run_head + j) % p->intention_capacity] = p->run_queue[(s->run_head + j - 1u) % p->intention_capacity];
    }
    p->run_queue[s->run_head] = (uint16_t)index;
    return true;
  }
  return false;
}

/* Moves the event intention `owner` waits in to the head of the queue, the
 * others keeping their order; `held` has room for one event. */
static void event_first(const aslc_program *p, uint32_t owner, uint32_t *held) {
  aslc_state *s = p->state;
  for (uint32_t k = 0; k < s->event_count; ++k) {
    ASLC_LOOP_BOUND(ASLC_BOUND_EVENTS);
    if (event_at(p, s->event_head + k)->owner != owner) continue;
    __builtin_memcpy(held, event_at(p, s->event_head + k), event_stride(p));
    for (uint32_t j = k; j > 0; --j) {
      ASLC_LOOP_BOUND(ASLC_BOUND_EVENTS);
      __builtin_memcpy(event_at(p, s->event_head + j), event_at(p, s->event_head + j - 1u), event_stride(p));
    }
    __builtin_memcpy(event_at(p, s->event_head), held, event_stride(p));
    return;
  }
}

/* ------------------------------------------------------------- the cycle */

/* Selects a plan for the oldest event. Events no plan is relevant to that
 * start no intention (and raise no -!g) are discarded, and the next one is
 * taken. */
static void event_step(const aslc_program *p) {
  aslc_state *s = p->state;
  uint32_t frame_words = frame_stride(p) / 4;
  uint32_t chosen[frame_words];
  aslc_frame *scratch = (aslc_frame *)chosen;
  /* Room for an event only where some plan is atomic (at the top: a
   * variable-length array in an inner block would move sp in a loop). */
  uint32_t held[(p->flags & ASLC_PROGRAM_ATOMIC) ? event_stride(p) / 4 : 1];
  if ((p->flags & ASLC_PROGRAM_ATOMIC) && s->atomic != 0) {
    if (run_first(p, s->atomic - 1u)) return; /* the atomic intention can run: no event is selected */
    event_first(p, s->atomic - 1u, held);
  }
  while (s->event_count > 0 && !stopped(p)) {
    ASLC_LOOP_BOUND(ASLC_BOUND_EVENTS); /* each round takes an event; only a discarded one loops */
    aslc_event *e = event_at(p, s->event_head);
    uint32_t trigger = e->trigger, owner = e->owner, drop_to = e->drop_to;
    bool tail = e->tail;
    int32_t plan = aslc_agent_select(p, trigger, e->args, scratch);
    s->event_head = (uint16_t)((s->event_head + 1u) % p->event_capacity);
    s->event_count--;
    if (stopped(p)) return;
    if (plan >= 0) {
      bool empty = (p->flags & ASLC_PROGRAM_EMPTY_PLANS) && p->plans[plan].length == 0;
      if (empty && owner == ASLC_NONE) return; /* a new intention that would end at once: none starts */
      uint32_t index = owner != ASLC_NONE ? owner : new_intention(p);
      if (index == ASLC_NONE) return;
      aslc_intention *i = intention_at(p, index);
      if (tail) i->depth--; /* the finished caller's frame goes now */
      scratch->plan = (uint16_t)plan;
      scratch->pc = 0;
      scratch->drop_to = (uint16_t)drop_to;
      scratch->loop = 0;
      if (empty) {
        /* An empty plan is finished already: it never takes a stack slot
         * (the analysis counts none for it). */
        leave(p, i, scratch);
        continue_with(p, index);
        return;
      }
      if (i->depth >= p->stack_capacity) {
        aslc_rt_fault(p, ASLC_FAULT_STACK_FULL);
        return;
      }
      __builtin_memcpy(frame_at(p, i, i->depth), scratch, frame_stride(p));
      i->depth++;
      if ((p->flags & ASLC_PROGRAM_ATOMIC) && (p->plans[plan].flags & ASLC_PLAN_ATOMIC)) s->atomic = (uint16_t)(index + 1u);
      enqueue(p, index); /* the new plan starts at its first formula */
      return;
    }
    const aslc_trigger *t = &p->triggers[trigger];
    bool goal = t->kind >= ASLC_ADD_GOAL;
    if (owner != ASLC_NONE) {
      if (goal) goal_failed(p, trigger, e->args, owner);
      else continue_with(p, owner); /* a belief event nothing handles: the intention goes on */
      return;
    }
    /* An external goal that fails outright (no plan relevant, or none
     * applicable) raises -!g in a new intention, as in Jason. */
    if (t->kind == ASLC_ADD_GOAL && t->failure != ASLC_NONE) {
      repost(p, e->args, p->event_cells, t->failure, ASLC_NONE, ASLC_NONE);
      return;
    }
    if (plan == ASLC_NO_RELEVANT_PLAN) continue;
    return;
  }
}

/* The intention at the head of the queue runs one formula. */
static void intention_step(const aslc_program *p) {
  aslc_state *s = p->state;
  if (s->run_count == 0) return;
  if ((p->flags & ASLC_PROGRAM_ATOMIC) && s->atomic != 0) run_first(p, s->atomic - 1u); /* it runs before the others */
  uint32_t index = p->run_queue[s->run_head];
  s->run_head = (uint16_t)((s->run_head + 1u) % p->intention_capacity);
  s->run_count--;
  aslc_intention *i = intention_at(p, index);
  uint32_t outcome = aslc_agent_run(p, index, frame_at(p, i, i->depth - 1u));
  if (stopped(p)) return; /* a fault while the formula ran: nothing more happens */
  switch (outcome) {
    case ASLC_CONTINUE: continue_with(p, index); return;
    case ASLC_SUSPEND: return; /* it waits in the event it posted */
    case ASLC_FAIL: fail(p, index); return;
    case ASLC_HALT: s->status = ASLC_HALTED; return;
    default: return; /* a fault, already reported */
  }
}

/* The maxima, at the points where the bounds analysis measures them. */
static void observe(const aslc_program *p) {
  aslc_state *s = p->state;
  aslc_stats *m = &s->stats;
  /* Only event_step's push deepens a stack, and it queues that intention
   * last: checking the last one queued sees every new maximum. */
  if (s->run_count > 0) {
    uint32_t last = p->run_queue[(s->run_head + s->run_count - 1u) % p->intention_capacity];
    uint16_t depth = intention_at(p, last)->depth;
    if (depth > m->intention_stack_depth) m->intention_stack_depth = depth;
  }
  if (s->intentions_live > m->intentions) m->intentions = s->intentions_live;
  if (s->event_count > m->events) m->events = s->event_count;
  if (s->beliefs_held > m->beliefs) m->beliefs = s->beliefs_held;
}

static aslc_status status_of(const aslc_program *p) {
  aslc_state *s = p->state;
  if (s->status != ASLC_RUNNING) return (aslc_status)s->status;
  return s->event_count == 0 && s->intentions_live == 0 ? ASLC_IDLE : ASLC_RUNNING;
}

void aslc_rt_init(const aslc_program *p) {
  aslc_state *s = p->state;
  __builtin_memset(s, 0, sizeof *s);
  for (uint32_t k = 0; k < p->intention_capacity; ++k) {
    intention_at(p, k)->depth = 0;
    intention_at(p, k)->waiting = 0;
  }
  if (p->flags & ASLC_PROGRAM_RANDOM) aslc_rt_seed(p, aslc_hook_random_seed());
  for (uint32_t k = 0; k < p->predicate_count; ++k) {
    if (p->predicates[k].store) p->predicates[k].store[0] = 0;
  }
  s->status = ASLC_RUNNING;
  aslc_rt_add_initial_beliefs(p);
  for (uint32_t k = 0; k < p->initial_goal_count && !stopped(p); ++k) {
    const aslc_initial *g = &p->initial_goals[k];
    uint32_t cells = 0;
    for (uint32_t a = 0; a < g->arg_count; ++a) cells += g->args[cells].size;
    repost(p, g->args, cells, g->id, ASLC_NONE, ASLC_NONE);
  }
  observe(p);
}

aslc_status aslc_rt_step(const aslc_program *p) {
  aslc_state *s = p->state;
  if (stopped(p)) return (aslc_status)s->status;
  s->stats.reasoning_cycles++;
  aslc_hook_phase(ASLC_PHASE_BELIEF_UPDATE);
  if (p->wake_times) wake_up(p);
  aslc_agent_perceive(p);
  aslc_hook_phase(ASLC_PHASE_NONE);
  observe(p);
  if (!stopped(p)) {
    aslc_hook_phase(ASLC_PHASE_PLAN_SELECTION);
    event_step(p);
    if (p->flags & ASLC_PROGRAM_ATOMIC) update_atomic(p);
    aslc_hook_phase(ASLC_PHASE_NONE);
    observe(p);
  }
  if (!stopped(p)) {
    aslc_hook_phase(ASLC_PHASE_INTENTION);
    intention_step(p);
    if (p->flags & ASLC_PROGRAM_ATOMIC) update_atomic(p);
    aslc_hook_phase(ASLC_PHASE_NONE);
    observe(p);
  }
  if (p->wake_times) sleep_if_waiting(p);
  return status_of(p);
}

void aslc_rt_stats(const aslc_program *p, aslc_stats *out) { *out = p->state->stats; }
