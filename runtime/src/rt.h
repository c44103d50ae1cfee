/* The runtime's view of a compiled agent: what codegen/ emits (a constant
 * aslc_program, storage in .bss, the select/run/perceive functions) and the
 * primitives its code calls. Codegen mirrors these layouts
 * (codegen/RuntimeAbi.cpp); keep the two in step.
 *
 * Storage holds no pointers, so its layout is the same on every target:
 * 8-byte cells, 4-byte alignment (docs/bounds.md gives the formulas). */
#ifndef ASLC_RT_H
#define ASLC_RT_H

#include <stdbool.h>
#include <stdint.h>

#include "aslc/agent.h"

#define ASLC_NONE 0xFFFFu

/* ------------------------------------------------------------- terms */

enum aslc_tag {
  ASLC_FREE = 0,   /* an unbound variable slot */
  ASLC_INT = 1,    /* value: int32 */
  ASLC_FLOAT = 2,  /* value: float bits */
  ASLC_ATOM = 3,   /* value: atom index */
  ASLC_STRING = 4, /* value: string index */
  ASLC_STRUCT = 5, /* value: functor atom; `arity` arguments follow */
  ASLC_NIL = 6,    /* [] */
  ASLC_CONS = 7,   /* [head | tail]: two arguments follow */
  /* In patterns (constant terms of the program) only: */
  ASLC_VAR = 8,  /* value: the variable's first cell in the frame; arity: its room beyond that cell
                  (a variable bound to a structure or list holds a copy of it) */
  ASLC_ANON = 9, /* `_` */
  ASLC_OP = 10,  /* value: aslc_op; `arity` operands follow */
  /* In rule bodies and rule calls (queries the runtime's solver runs): */
  ASLC_BELIEF = 11, /* value: predicate; `arity` argument patterns follow */
  ASLC_CALL = 12,   /* value: rule; `arity` argument patterns follow */
  /* In patterns: a call of one of Jason's arithmetic functions, evaluated
   * where an expression is (value: aslc_function; `arity` arguments follow). */
  ASLC_FUNCTION = 13,
  /* In rule bodies: one of Jason's internal actions on lists and terms
   * (value: its id for aslc_agent_action; `arity` argument patterns follow). */
  ASLC_ACTION = 14
};

/* Jason's default arithmetic functions that aslc compiles (math.c). The
 * order is frontend/StandardLibrary.cpp's kFunctions; keep the two in step. */
enum aslc_function {
  ASLC_FN_ABS, ASLC_FN_MAX, ASLC_FN_MIN, ASLC_FN_MAX_LIST, ASLC_FN_MIN_LIST, ASLC_FN_ROUND, ASLC_FN_FLOOR,
  ASLC_FN_CEIL, ASLC_FN_SQRT, ASLC_FN_LOG, ASLC_FN_SIN, ASLC_FN_COS, ASLC_FN_TAN, ASLC_FN_ASIN, ASLC_FN_ACOS,
  ASLC_FN_ATAN, ASLC_FN_E, ASLC_FN_PI, ASLC_FN_SUM, ASLC_FN_AVERAGE, ASLC_FN_MEAN, ASLC_FN_MEDIAN, ASLC_FN_STD_DEV,
  ASLC_FN_LENGTH, ASLC_FN_RANDOM, ASLC_FN_RANDOM_SCALED, ASLC_FN_TIME
};

enum aslc_op {
  ASLC_OP_ADD, ASLC_OP_SUB, ASLC_OP_MUL, ASLC_OP_DIV, ASLC_OP_IDIV, ASLC_OP_MOD, ASLC_OP_POW, ASLC_OP_NEG,
  ASLC_OP_LT, ASLC_OP_LE, ASLC_OP_GT, ASLC_OP_GE, ASLC_OP_EQ, ASLC_OP_NE, ASLC_OP_UNIFY,
  ASLC_OP_AND, ASLC_OP_OR, ASLC_OP_NOT,
  ASLC_OP_TRUE, ASLC_OP_FALSE /* no operands */
};

/* A term is `size` consecutive cells in prefix order. */
typedef struct aslc_cell {
  uint8_t tag;
  uint8_t arity;
  uint16_t size;
  uint32_t value;
} aslc_cell;

/* Variables bound while a query runs, so a retry can undo them. */
#define ASLC_TRAIL_MAX 64
typedef struct aslc_trail {
  uint32_t count;
  uint16_t slots[ASLC_TRAIL_MAX];
} aslc_trail;

/* ------------------------------------------------------------- storage */

typedef struct aslc_frame {
  uint16_t plan;
  uint16_t pc;      /* the next step; plan length: finished */
  uint16_t drop_to; /* a -!g plan: the stack shrinks to this depth when it ends */
  union {
    /* The `!g` or `?g` this frame waits at whose goal hands its bindings
     * back: 1 + its index in the program's sites; 0: none. */
    uint16_t site;
    uint16_t loop; /* its former name (a new frame clears it) */
  };
  aslc_cell vars[];
} aslc_frame;

typedef struct aslc_intention {
  uint16_t depth;   /* 0: a free slot */
  uint16_t waiting; /* aslc_waiting: whether it is suspended by .wait, and for what */
  /* `stack_capacity` frames of `frame_stride` bytes follow */
} aslc_intention;

enum aslc_waiting {
  ASLC_WAIT_NONE,
  ASLC_WAIT_TIME,  /* until its wake time (aslc_program's wake_times) */
  ASLC_WAIT_EVENT, /* for an event (.wait({+b(X)})), at most until its wake time */
  ASLC_WAIT_WOKEN  /* its event came: it goes on at the start of the next cycle */
};

typedef struct aslc_event {
  uint16_t trigger;
  uint16_t owner;   /* the intention that waits for it, or ASLC_NONE */
  uint16_t drop_to; /* a -!g event: where the failed goal's frames start */
  uint8_t tail;     /* a tail call: the owner's top frame goes when the plan is pushed */
  uint8_t pad;
  aslc_cell args[];
} aslc_event;

typedef struct aslc_state {
  uint8_t status; /* aslc_status */
  uint8_t fault;  /* aslc_fault */
  uint16_t event_head, event_count;
  uint16_t run_head, run_count; /* the round-robin queue of intention slots */
  uint16_t intentions_live;     /* runnable plus suspended */
  uint16_t beliefs_held;
  uint16_t atomic; /* 1 + the intention whose stack holds an atomic plan; 0: none */
  aslc_stats stats;
  uint32_t random; /* the random generator's state (clock.c), never 0 once seeded */
} aslc_state;

/* ------------------------------------------------------------- the program */

enum aslc_trigger_kind { ASLC_ADD_BELIEF, ASLC_REMOVE_BELIEF, ASLC_ADD_GOAL, ASLC_REMOVE_GOAL, ASLC_ADD_TEST };

typedef struct aslc_trigger {
  uint16_t kind;         /* aslc_trigger_kind */
  uint16_t failure;      /* +!g: the -!g trigger when a -!g plan exists, else ASLC_NONE */
  uint16_t has_plans;    /* some plan is relevant */
  uint16_t name;         /* atom of the predicate, for messages */
} aslc_trigger;

typedef struct aslc_predicate {
  uint16_t arity;
  uint16_t cells;    /* per belief */
  uint16_t capacity; /* beliefs held at most */
  uint16_t name;     /* atom */
  uint16_t add_trigger, remove_trigger; /* ASLC_NONE: no plan is relevant and no plan body makes the change */
  uint8_t negated;
  uint8_t flags;     /* ASLC_PREDICATE_* */
  uint16_t groups;   /* a predicate with rules: groups after the first (solver.c), counted after the beliefs */
  uint32_t *store;   /* the count, then `capacity` beliefs of `cells` cells, then `groups` 32-bit counts */
} aslc_predicate;

/* Its beliefs store their annotations (a list after the arguments, sources
 * included); without this flag each belief has one source, implied: */
#define ASLC_PREDICATE_ANNOTATED 1u
/* ... source(percept); otherwise source(self). */
#define ASLC_PREDICATE_PERCEPT 2u

/* What annotations need, in a program that has any (else p->annotations is null). */
typedef struct aslc_annotations {
  const aslc_cell *self;    /* [source(self)] */
  const aslc_cell *percept; /* [source(percept)] */
  uint32_t source;          /* the atom source */
} aslc_annotations;

typedef struct aslc_plan {
  uint16_t length;  /* steps */
  uint16_t trigger;
  const aslc_cell *trigger_args; /* the trigger's arguments as a pattern */
  uint16_t trigger_arg_count;
  uint16_t flags; /* ASLC_PLAN_* */
} aslc_plan;

/* `@l[atomic]`: while an intention's stack holds the plan, no other
 * intention runs and no other event is selected (Jason's atomic intentions). */
#define ASLC_PLAN_ATOMIC 1u

/* The arguments of a `!g` or `?g` formula: a finished goal's trigger is
 * unified with them in the frame that waited (Jason's goal bindings). */
typedef struct aslc_site {
  const aslc_cell *args;
  uint32_t count;
} aslc_site;

/* An initial belief (a predicate) or goal (a trigger) with ground arguments. */
typedef struct aslc_initial {
  uint32_t id;
  uint16_t arg_count;
  uint16_t group; /* a belief: its group among its predicate's rules (aslc_rule), else 0 */
  const aslc_cell *args;
} aslc_initial;

/* A rule's clauses, in belief-base order: clauses[first .. first + count).
 * As in Jason, a predicate's rules live in the belief base beside its
 * beliefs: what is added at run time goes in front, initial beliefs and
 * rules keep source order. So a predicate that also holds beliefs (its
 * `predicate`) has its stored beliefs in groups among the clauses: group 0
 * first (beliefs added at run time and initial beliefs before the first
 * rule), then each run of initial beliefs that follows a rule. The store
 * keeps them in that order, and counts the groups after the first. */
typedef struct aslc_rule {
  uint16_t arity, first, count;
  uint16_t predicate; /* where its beliefs are stored, or ASLC_NONE */
} aslc_rule;

typedef struct aslc_clause {
  const aslc_cell *head; /* the head's argument patterns; null: the stored beliefs of group `vars` */
  const aslc_cell *body; /* a query: ASLC_OP and/or/not/true/false, relations, ASLC_BELIEF, ASLC_CALL */
  uint32_t vars;         /* the clause's variables */
} aslc_clause;

/* The solver's storage (one .bss object, docs/bounds.md): these stack
 * tops, then `solver_cells` cells (the clauses' variables), `solver_nodes`
 * goals still to prove, `solver_choices` choice points and a trail of
 * `solver_cells` 16-bit cell indices. */
typedef struct aslc_solver {
  uint16_t cells, nodes, choices, trail;
} aslc_solver;

typedef struct aslc_program aslc_program;

/* The compiled parts of the cycle, defined by the generated code of the
 * same object (internal symbols after linking, so each agent has its own;
 * direct calls let the optimizer specialize the runtime for the agent). */
/* The plan chosen for an event (its frame filled in), or one of: */
#define ASLC_NO_RELEVANT_PLAN (-1)
#define ASLC_NO_APPLICABLE_PLAN (-2)
int32_t aslc_agent_select(const aslc_program *p, uint32_t trigger, const aslc_cell *args, aslc_frame *out);
/* Internal action `id` of a rule body (frontend/StandardLibrary.cpp's
 * compiled actions, numbered in its order; 0xFFFF: .print and .println,
 * which print a line and hold once) on `count` argument patterns
 * over `vars`: as aslc_rt_ia_NAME_next (library.c), `*state` 0 for the
 * first solution and where the next is, or 0 after the last; an action
 * with one solution leaves it 0. A switch that calls the entries of the
 * actions the rules use directly, so that only those are linked. */
uint32_t aslc_agent_action(const aslc_program *p, uint32_t id, const aslc_cell *args, uint32_t count, aslc_cell *vars,
                           aslc_trail *trail, uint32_t *state);
/* One step of the frame's plan: an aslc_outcome. */
uint32_t aslc_agent_run(const aslc_program *p, uint32_t intention, aslc_frame *frame);
/* Polls the percepts (the belief update). */
void aslc_agent_perceive(const aslc_program *p);
/* x ** y where the runtime evaluates an expression: aslc_rt_power in a
 * program that raises to a power (only such a program links it, and the
 * soft-float double routines it computes in); never called in another. */
float aslc_agent_power(float x, float y);
/* Function `id` (aslc_function) of `args`, as aslc_rt_function, for the
 * functions the program calls only: a switch that calls their entry points
 * (aslc_rt_fn_NAME, math.c) directly, so that only those are linked. */
uint32_t aslc_agent_function(const aslc_program *p, uint32_t id, const aslc_cell *args, const aslc_cell *list,
                             const aslc_cell *vars, aslc_cell *out);

/* What one intention step did (aslc_agent_run). */
enum aslc_outcome { ASLC_CONTINUE, ASLC_SUSPEND, ASLC_FAIL, ASLC_HALT, ASLC_STOP };

struct aslc_program {
  const char *name;
  aslc_state *state;
  uint8_t *events;
  uint16_t *run_queue;
  uint8_t *intentions;
  uint32_t event_capacity, event_cells;
  uint32_t intention_capacity, stack_capacity, frame_cells;
  uint32_t predicate_count, trigger_count, plan_count;
  uint32_t initial_belief_count, initial_goal_count;
  const aslc_predicate *predicates;
  const aslc_trigger *triggers;
  const aslc_plan *plans;
  const aslc_initial *initial_beliefs;
  const aslc_initial *initial_goals;
  const char *const *atoms;
  const char *const *strings;
  /* Rules (solver.c); a program without rules has none of these. */
  const aslc_cell *pool; /* the constant pool the solver's goals index */
  const aslc_rule *rules;
  const aslc_clause *clauses;
  aslc_solver *solver;
  uint32_t solver_cells, solver_nodes, solver_choices;
  const aslc_site *sites; /* none when no goal binds its caller's variables */
  uint32_t site_count;
  const aslc_annotations *annotations;
  /* Facts about the whole program (ASLC_PROGRAM_*): the code a program
   * cannot reach folds away, and the latency bound leaves it out. */
  uint32_t flags;
  /* A program that calls .wait: per intention slot, the clock's time
   * (aslc_hook_clock) its wait ends at, two 32-bit words, low first; with
   * ASLC_PROGRAM_EVENT_WAITS two more: the pool index of the literal an
   * event must unify with, and its trigger. Else null, and no code reads
   * the clock for waits. */
  uint32_t *wake_times;
};

enum aslc_program_flags {
  ASLC_PROGRAM_EMPTY_PLANS = 1u << 0, /* some plan has no formula */
  ASLC_PROGRAM_FUNCTIONS = 1u << 1,   /* some pattern calls a function (aslc_agent_function) */
  ASLC_PROGRAM_ATOMIC = 1u << 2,      /* some plan is atomic (ASLC_PLAN_ATOMIC) */
  ASLC_PROGRAM_RANDOM = 1u << 3,      /* it draws random numbers: its generator is seeded at init */
  ASLC_PROGRAM_EVENT_WAITS = 1u << 4  /* some .wait waits for an event (wake_times) */
};

/* Java's Math.pow for 32-bit values, computed in doubles and rounded once
 * (math.c): what aslc_agent_power calls in a program with `**`. */
float aslc_rt_power(float x, float y);

/* Function `id` (aslc_function) of `args`, the values of its arguments;
 * `list`: the cells of its list argument (a written list, whose elements
 * are constants or variables over `vars`, or a variable's value), else
 * null. 1 with the result in `out`; 0 where an argument is unbound (the
 * formula fails, as arithmetic on an unbound variable does) or after a
 * fault, where Jason reports an error and leaves the call unevaluated. */
uint32_t aslc_rt_function(const aslc_program *p, uint32_t id, const aslc_cell *args, const aslc_cell *list,
                          const aslc_cell *vars, aslc_cell *out);

/* ------------------------------------------------------------- primitives */

void aslc_rt_init(const aslc_program *p);
aslc_status aslc_rt_step(const aslc_program *p);
void aslc_rt_stats(const aslc_program *p, aslc_stats *out);
void aslc_rt_fault(const aslc_program *p, aslc_fault fault);

/* The intention waits, out of the run queue, until the clock reaches
 * `wake`; the cycle that starts after that wakes it (cycle.c). Returns
 * ASLC_SUSPEND. */
uint32_t aslc_rt_wait_until(const aslc_program *p, uint32_t intention, uint64_t wake);
/* The intention waits for an event of `trigger` whose arguments unify
 * with those of `literal` (a pool term, over its top frame's variables),
 * or until the clock reaches `timeout`, when it fails; with `elapsed`
 * it goes on then, and the pattern after the timeout's, after `literal`,
 * is unified with the milliseconds waited, either way. ASLC_SUSPEND. */
uint32_t aslc_rt_wait_event(const aslc_program *p, uint32_t intention, uint32_t trigger, const aslc_cell *literal,
                            uint64_t timeout, uint32_t elapsed);
/* An event of `trigger` with arguments `args` happened (whether or not a
 * plan is relevant to it): the intentions that wait for it wake at the next
 * cycle, bound by it. */
void aslc_rt_notice(const aslc_program *p, uint32_t trigger, const aslc_cell *args);
/* Time and chance (clock.c). Seeds the generator: the same seed, the same numbers. */
void aslc_rt_seed(const aslc_program *p, uint32_t seed);
/* .wait(ms): an aslc_outcome (the intention is generated code's). */
uint32_t aslc_rt_ia_wait(const aslc_program *p, const aslc_cell *args, uint32_t count, aslc_cell *vars, uint32_t intention);
/* .wait({+b(X)}), .wait({+b(X)}, ms) and .wait({+b(X)}, ms, Elapsed):
 * `args` are the literal, then the timeout and the elapsed time, if any. */
uint32_t aslc_rt_ia_wait_event(const aslc_program *p, uint32_t trigger, const aslc_cell *args, uint32_t count,
                               aslc_cell *vars, uint32_t intention);

/* What generated code calls. Flags and results are uint32_t, never bool,
 * so that IR-level calls need no extension attributes. */

/* Terms. `vars` are the frame's variable slots. */
uint32_t aslc_rt_unify(const aslc_program *p, const aslc_cell *pattern, const aslc_cell *value, aslc_cell *vars, aslc_trail *trail);
/* Unifies a pattern with one atomic value (an action's `out` argument with
 * what the C code wrote): a variable binds or compares, an expression
 * compares its value, a structure or list fails. No recursion, so its cost
 * is that of one cell, not of the largest term. */
uint32_t aslc_rt_unify_atomic(const aslc_program *p, const aslc_cell *pattern, const aslc_cell *value, aslc_cell *vars,
                              aslc_trail *trail);
/* Unifies `count` argument patterns with `count` ground values. */
uint32_t aslc_rt_unify_args(const aslc_program *p, const aslc_cell *patterns, uint32_t count, const aslc_cell *values,
                            aslc_cell *vars, aslc_trail *trail);
void aslc_rt_undo(aslc_cell *vars, aslc_trail *trail, uint32_t mark);
/* A relational expression or `=` (binds), evaluated now. */
uint32_t aslc_rt_test(const aslc_program *p, const aslc_cell *expression, aslc_cell *vars, aslc_trail *trail);
/* Evaluates an argument to one value cell: numbers, atoms, strings, bound variables. */
uint32_t aslc_rt_value(const aslc_program *p, const aslc_cell *pattern, const aslc_cell *vars, aslc_cell *out);
/* An action's argument as a C value; 0 if it has another type or is unbound. */
uint32_t aslc_rt_arg_int(const aslc_program *p, const aslc_cell *pattern, const aslc_cell *vars, int32_t *out);
uint32_t aslc_rt_arg_float(const aslc_program *p, const aslc_cell *pattern, const aslc_cell *vars, float *out);
uint32_t aslc_rt_arg_text(const aslc_program *p, const aslc_cell *pattern, const aslc_cell *vars, const char **out);
/* .print and .println alike: the arguments, then the end of the line. */
void aslc_rt_print(const aslc_program *p, const aslc_cell *args, uint32_t count, const aslc_cell *vars);

/* Beliefs. */
uint32_t aslc_rt_belief_count(const aslc_program *p, uint32_t predicate);
/* Unifies belief `index` of `predicate` with the `count` argument patterns
 * (one more than its arity: the last is a list of annotations it must
 * have). Annotations may unify in several ways: `solution` picks which, in
 * Jason's order, from 0; a query tries 1, 2, ... until one fails. */
uint32_t aslc_rt_belief_match(const aslc_program *p, uint32_t predicate, uint32_t index, uint32_t solution,
                              const aslc_cell *args, uint32_t count, aslc_cell *vars, aslc_trail *trail);
/* The same for a belief event and a plan's trigger. */
uint32_t aslc_rt_unify_event(const aslc_program *p, uint32_t predicate, const aslc_cell *patterns, uint32_t count,
                             const aslc_cell *values, aslc_cell *vars, aslc_trail *trail);
/* Body formulas: return an aslc_outcome (CONTINUE or SUSPEND, or STOP on a fault). */
uint32_t aslc_rt_add_belief(const aslc_program *p, uint32_t predicate, const aslc_cell *args, uint32_t count,
                            aslc_cell *vars, uint32_t intention);
uint32_t aslc_rt_remove_belief(const aslc_program *p, uint32_t predicate, const aslc_cell *args, uint32_t count,
                               aslc_cell *vars, uint32_t intention);
uint32_t aslc_rt_replace_belief(const aslc_program *p, uint32_t predicate, const aslc_cell *args, uint32_t count,
                                aslc_cell *vars, uint32_t intention);
/* A percept seen now (present, with its arguments as ground cells) or not. */
void aslc_rt_percept(const aslc_program *p, uint32_t predicate, uint32_t present, const aslc_cell *args);

/* The same for a percept without arguments: called only when it changed.
 * `reacts`: whether some plan has a trigger for it (0 lets the inlined call
 * shrink to a store and a count). */
void aslc_rt_percept_flip(const aslc_program *p, uint32_t predicate, uint32_t present, uint32_t reacts);

/* Goals: `!g` (owner waits; tail call flag) and `!!g` (owner ASLC_NONE).
 * post_goal0 is the same for a goal without arguments. */
uint32_t aslc_rt_post_goal0(const aslc_program *p, uint32_t trigger, uint32_t owner, uint32_t tail);
/* Jason's .drop_all_intentions, .drop_all_desires and .drop_all_events, run
 * by intention `current`, which goes on: `what` is ASLC_DROP_* bits. */
enum aslc_drop {
  ASLC_DROP_INTENTIONS = 1u,  /* every other intention, and the events they wait in */
  ASLC_DROP_GOAL_EVENTS = 2u, /* the events for goals (+!g, -!g, +?g) */
  ASLC_DROP_EVENTS = 4u       /* every event; an intention waiting in one goes too */
};
void aslc_rt_drop_all(const aslc_program *p, uint32_t current, uint32_t what);
/* How many frames of plans for `trigger` the intention holds: a goal with a
 * declared depth fails where it is posted once that many are there. */
uint32_t aslc_rt_frames_of(const aslc_program *p, uint32_t intention, uint32_t trigger);
uint32_t aslc_rt_post_goal(const aslc_program *p, uint32_t trigger, const aslc_cell *args, uint32_t count,
                           const aslc_cell *vars, uint32_t owner, uint32_t tail);

/* Rules. A compiled query solves a rule call with first/next (next after
 * undoing what the previous solution bound); the solver keeps the call's
 * choice points between the two, above those of calls made before it. A
 * query starts with reset; a `not` that proved its operand cuts the choice
 * points made since its mark. */
void aslc_rt_solver_reset(const aslc_program *p);
uint32_t aslc_rt_solver_mark(const aslc_program *p);
void aslc_rt_solver_cut(const aslc_program *p, uint32_t mark);
/* `call` is an ASLC_CALL pattern over `vars`; binds them to a solution. */
uint32_t aslc_rt_rule_first(const aslc_program *p, const aslc_cell *call, aslc_cell *vars, aslc_trail *trail);
uint32_t aslc_rt_rule_next(const aslc_program *p, aslc_cell *vars, aslc_trail *trail);

/* .findall, .setof and .count (library.c): the generated code runs the
 * query through all its solutions, adding each one's instance of the
 * template to a bag on the C stack, then binds the last argument from it. */
#define ASLC_BAG_CELLS 32
typedef struct aslc_bag {
  uint32_t count; /* solutions */
  uint32_t used;  /* cells of the instances, one after another */
  aslc_cell cells[ASLC_BAG_CELLS];
} aslc_bag;
/* Adds the instance of `term` (null: counts the solution only); 0 after a
 * fault (it does not fit, or its arithmetic failed). */
uint32_t aslc_rt_bag_add(const aslc_program *p, const aslc_cell *term, const aslc_cell *vars, aslc_bag *bag);
/* Unify `out` with the instances as a list in order (.findall), sorted in
 * Jason's order without duplicates (.setof), or with their count (.count). */
uint32_t aslc_rt_bag_list(const aslc_program *p, const aslc_cell *out, const aslc_bag *bag, aslc_cell *vars,
                          aslc_trail *trail);
uint32_t aslc_rt_bag_set(const aslc_program *p, const aslc_cell *out, const aslc_bag *bag, aslc_cell *vars,
                         aslc_trail *trail);
uint32_t aslc_rt_bag_count(const aslc_program *p, const aslc_cell *out, const aslc_bag *bag, aslc_cell *vars,
                           aslc_trail *trail);
/* .abolish(b(..)[..]): removes every belief of `predicate` the pattern (its
 * arguments, and annotations it must have, as a query's) unifies with, each
 * posting its -b event as an external one, without annotations (Jason's
 * Agent.abolish). An aslc_outcome: CONTINUE, or STOP after a fault. */
uint32_t aslc_rt_abolish(const aslc_program *p, uint32_t predicate, const aslc_cell *args, uint32_t count,
                         aslc_cell *vars);

/* ------------------------------------------------------------- step tables */

/* A large agent (codegen/Emitter.cpp) keeps the steps that are one runtime
 * call with constant arguments in a table instead of code, and its plans
 * without contexts in a select table: LLVM's time grows with the code, and
 * compiling 10,000 such steps took seconds. Only such an agent links this
 * (table.c). */
enum aslc_table_op {
  ASLC_STEP_COMPILED,   /* the generated code runs it */
  ASLC_STEP_NONE,       /* never a current step (a jump) */
  ASLC_STEP_PRINT,      /* print(args, count); next */
  ASLC_STEP_FAIL,
  ASLC_STEP_HALT,
  ASLC_STEP_CONSTRAINT, /* test(args) or fail; next */
  ASLC_STEP_ACHIEVE,    /* post `id`, the intention waits (`tail`: a tail call) */
  ASLC_STEP_ACHIEVE_ASYNC,
  ASLC_STEP_ADD_BELIEF, /* of predicate `id` */
  ASLC_STEP_REMOVE_BELIEF,
  ASLC_STEP_REPLACE_BELIEF,
  ASLC_STEP_BRANCH      /* test(args): next if it holds, else `other` */
};

typedef struct aslc_table_step {
  uint8_t op; /* aslc_table_op */
  uint8_t tail;
  uint16_t next, other;
  uint16_t id;
  uint16_t site; /* a goal that hands its bindings back: 1 + its site; else 0 */
  uint16_t count;
  uint32_t args; /* the arguments' first cell in p->pool */
} aslc_table_step;

/* A plan the select table tries: its trigger's arguments are unified as in
 * aslc_rt_unify_event for an annotated belief `predicate`, else as in
 * aslc_rt_unify_args. */
typedef struct aslc_table_plan {
  uint16_t plan;
  uint16_t predicate; /* ASLC_NONE: not annotated */
} aslc_table_plan;

/* What the table functions return for what the generated code does. */
#define ASLC_TABLE_COMPILED 0xFFu
#define ASLC_TABLE_NOT_LISTED (-3)

/* Runs the frame's current step from `steps`, where plan k's steps are
 * [starts[k], starts[k + 1]): an aslc_outcome, or ASLC_TABLE_COMPILED. */
uint32_t aslc_rt_run_table(const aslc_program *p, const aslc_table_step *steps, const uint32_t *starts,
                           uint32_t intention, aslc_frame *frame);
/* Selects among trigger t's plans plans[starts[t], starts[t + 1]) as
 * aslc_agent_select does; ASLC_TABLE_NOT_LISTED when there are none. */
int32_t aslc_rt_select_table(const aslc_program *p, const aslc_table_plan *plans, const uint32_t *starts,
                             uint32_t trigger, const aslc_cell *args, aslc_frame *out);

#endif
