/* Rules: a resumable Prolog-style solver over static stacks. Clauses are
 * tried in source order, goals left to right, depth first, as Jason does.
 * Everything a proof needs lives in the program's solver storage, sized by
 * the analysis: the clauses' variables (an environment per active clause),
 * the goals still to prove (nodes), the choice points and the trail. A
 * proof that needs more (a rule recursing deeper than the analysis assumed)
 * stops the agent with ASLC_FAULT_STACK_FULL; nothing outside the stacks is
 * written. Between first and next a call's choice points stay on the stack,
 * so a compiled query can ask for further solutions. */
#include "internal.h"

enum node_kind {
  NODE_GOAL, /* prove `goal` in `env` */
  NODE_EXIT, /* a clause's body held: unify the call `goal` (in `env`) with the clause head */
  NODE_NOT   /* the operand of a `not` held: cut to choice point `aux`, then fail */
};

typedef struct node {
  uint32_t goal;   /* index into the pool */
  uint16_t env;    /* first cell of the environment, or ASLC_NONE: the caller's variables */
  uint16_t next;   /* the node after this one, or ASLC_NONE: a solution */
  uint8_t kind, pad;
  uint16_t aux;    /* NODE_EXIT: the callee's environment; NODE_NOT: a choice point */
  uint16_t clause; /* NODE_EXIT */
  uint16_t pad2;
} node;

enum choice_kind {
  CHOICE_TOP,    /* where a call from compiled code starts: no more solutions */
  CHOICE_BELIEF, /* the belief `goal` from index `alt`, its annotations' way `solution` */
  CHOICE_CLAUSE, /* the call `goal` from clause `alt` (stored beliefs: from belief `from`, way `solution`) */
  CHOICE_OR,     /* the right side `goal` of a `|` */
  CHOICE_NOT,    /* the operand of a `not` failed: go on with `next` */
  CHOICE_ACTION  /* the internal action `goal`'s next solution, from its state `alt | from << 16` */
};

typedef struct choice {
  uint8_t kind, solution;
  uint16_t alt;
  uint32_t goal;
  uint16_t env, next;
  uint16_t cells, nodes, trail; /* the stack tops to go back to */
  uint16_t from;
} choice;

_Static_assert(sizeof(node) == 16 && sizeof(choice) == 20, "the sizes analysis/Bounds.h assumes");

/* The goal to prove next, when one has been proved. */
typedef struct goal {
  uint32_t at;  /* pool index */
  uint16_t env;
  uint16_t next;
  uint16_t alt;  /* the first belief or clause to try */
  uint16_t from; /* a clause `alt` that is stored beliefs: the first of them to try */
  uint8_t solution; /* the way the first belief tried matches (its annotations: aslc_rt_belief_match) */
} goal;

enum outcome { PROVED, FAILED, NEXT /* `*g` is the next goal */ };

/* One search: the program and the variables of the compiled query; the
 * goal at hand and how its last round ended (search_round). */
typedef struct machine {
  const aslc_program *p;
  aslc_solver *s;
  aslc_cell *vars;
  aslc_trail *trail;
  goal g;
  int outcome;
} machine;

static aslc_cell *cells_of(const machine *m) { return (aslc_cell *)(m->s + 1); }
static node *nodes_of(const machine *m) { return (node *)(cells_of(m) + m->p->solver_cells); }
static choice *choices_of(const machine *m) { return (choice *)(nodes_of(m) + m->p->solver_nodes); }
static uint16_t *trail_of(const machine *m) { return (uint16_t *)(choices_of(m) + m->p->solver_choices); }

static aslc_cell *env_vars(const machine *m, uint16_t env) { return env == ASLC_NONE ? m->vars : cells_of(m) + env; }
static const aslc_cell *at(const machine *m, uint32_t goal) { return m->p->pool + goal; }
static uint32_t index_of(const machine *m, const aslc_cell *goal) { return (uint32_t)(goal - m->p->pool); }

static bool full(const machine *m) {
  aslc_rt_fault(m->p, ASLC_FAULT_STACK_FULL);
  return false;
}

static bool push_node(machine *m, uint8_t kind, uint32_t goal, uint16_t env, uint16_t next, uint16_t *out) {
  aslc_solver *s = m->s;
  if (s->nodes >= m->p->solver_nodes) return full(m);
  node *n = &nodes_of(m)[s->nodes];
  n->kind = kind;
  n->goal = goal;
  n->env = env;
  n->next = next;
  n->aux = ASLC_NONE;
  n->clause = 0;
  *out = s->nodes++;
  return true;
}

static bool push_choice(machine *m, uint8_t kind, uint16_t alt, uint16_t from, uint8_t solution, uint32_t goal,
                        uint16_t env, uint16_t next) {
  aslc_solver *s = m->s;
  if (s->choices >= m->p->solver_choices) return full(m);
  choice *c = &choices_of(m)[s->choices++];
  c->kind = kind;
  c->alt = alt;
  c->from = from;
  c->solution = solution;
  c->goal = goal;
  c->env = env;
  c->next = next;
  c->cells = s->cells;
  c->nodes = s->nodes;
  c->trail = s->trail;
  return true;
}

/* Moves the bindings a primitive made in environment `env` to the trail. */
static bool keep(machine *m, uint16_t env, const aslc_trail *local) {
  aslc_solver *s = m->s;
  for (uint32_t k = 0; k < local->count; ++k) {
    ASLC_LOOP_BOUND(ASLC_BOUND_TRAIL);
    if (s->trail >= m->p->solver_cells) return full(m);
    trail_of(m)[s->trail++] = (uint16_t)(env + local->slots[k]);
  }
  return true;
}

/* Back to the stack tops of choice point `k`, which goes too. */
static void restore(machine *m, uint32_t k) {
  aslc_solver *s = m->s;
  const choice *c = &choices_of(m)[k];
  while (s->trail > c->trail) {
    ASLC_LOOP_BOUND(ASLC_BOUND_SOLVER_CELLS);
    cells_of(m)[trail_of(m)[--s->trail]].tag = ASLC_FREE;
  }
  s->cells = c->cells;
  s->nodes = c->nodes;
  s->choices = (uint16_t)k;
}


/* On backtracking a belief that matched in way `solution` is tried in the
 * next way when its annotations may match in several, else the next
 * belief is: the choice point for that. */
static bool push_next_way(machine *m, uint8_t kind, const goal *g, bool annotated, uint32_t alt, uint32_t from,
                          uint32_t solution, bool more) {
  if (!annotated) return !more || push_choice(m, kind, (uint16_t)alt, (uint16_t)from, 0, g->at, g->env, g->next);
  if (solution >= 255) {
    aslc_rt_fault(m->p, ASLC_FAULT_UNSUPPORTED); /* more ways than a choice point counts */
    return false;
  }
  return push_choice(m, kind, (uint16_t)alt, (uint16_t)from, (uint8_t)(solution + 1), g->at, g->env, g->next);
}

/* belief goal: the first belief from `g->alt` (in way `g->solution`) that
 * unifies. */
static int prove_belief(machine *m, const goal *g) {
  const aslc_cell *e = at(m, g->at);
  const aslc_program *p = m->p;
  uint32_t held = aslc_rt_belief_count(p, e->value);
  if (e->arity == 0) return held ? PROVED : FAILED;
  bool annotated = e->arity > p->predicates[e->value].arity;
  for (uint32_t i = g->alt, way = g->solution; i < held; ++i, way = 0) {
    ASLC_LOOP_BOUND(ASLC_BOUND_BELIEFS);
    aslc_trail local;
    local.count = 0;
    if (!aslc_rt_belief_match(p, e->value, i, way, e + 1, e->arity, env_vars(m, g->env), &local)) continue;
    uint32_t next = annotated ? i : i + 1;
    if (!push_next_way(m, CHOICE_BELIEF, g, annotated, next, 0, way, i + 1 < held)) return FAILED;
    return keep(m, g->env, &local) ? PROVED : FAILED;
  }
  return FAILED;
}

/* Clause `c` of a call is the stored beliefs of a group: the first from
 * `from` that unifies with the call answers it (rt.h, aslc_rule). */
static int prove_stored(machine *m, const goal *g, const aslc_rule *rule, uint32_t c, uint32_t from, uint32_t way) {
  const aslc_program *p = m->p;
  const aslc_cell *e = at(m, g->at);
  uint32_t first, end;
  aslc_rt_belief_group(p, rule->predicate, p->clauses[rule->first + c].vars, &first, &end);
  /* Called from compiled code: its variables, on its trail (as exit_clause). */
  bool caller = g->env == ASLC_NONE;
  bool annotated = e->arity > p->predicates[rule->predicate].arity;
  for (uint32_t i = from > first ? from : first; i < end; ++i, way = 0) {
    ASLC_LOOP_BOUND(ASLC_BOUND_BELIEFS);
    aslc_trail local;
    local.count = 0;
    if (!aslc_rt_belief_match(p, rule->predicate, i, way, e + 1, e->arity, env_vars(m, g->env),
                              caller ? m->trail : &local)) {
      continue;
    }
    bool more = i + 1 < end || c + 1 < rule->count;
    if (!push_next_way(m, CHOICE_CLAUSE, g, annotated, c, annotated ? i : i + 1, way, more)) return FAILED;
    return caller || keep(m, g->env, &local) ? PROVED : FAILED;
  }
  return FAILED;
}

/* An internal action (aslc_agent_action): its first solution, or on
 * backtracking the next one from where its choice point left it. While it
 * has more, a choice point keeps that place. Not inlined: its trail on the
 * stack would take the caller's frame past what Thumb's `sub sp, #imm`
 * reaches, into a form the stack analysis does not follow. */
__attribute__((noinline)) static int prove_action(machine *m, const goal *g) {
  const aslc_cell *e = at(m, g->at);
  uint32_t state = (uint32_t)g->alt | (uint32_t)g->from << 16;
  aslc_trail local;
  local.count = 0;
  if (!aslc_agent_action(m->p, e->value, e + 1, e->arity, env_vars(m, g->env), &local, &state)) return FAILED;
  if (state != 0 && !push_choice(m, CHOICE_ACTION, (uint16_t)state, (uint16_t)(state >> 16), 0, g->at, g->env, g->next)) {
    return FAILED;
  }
  return keep(m, g->env, &local) ? PROVED : FAILED;
}

/* A call: the first clause from `g->alt` whose head unifies; its body next. */
static int prove_call(machine *m, goal *g) {
  const aslc_program *p = m->p;
  aslc_solver *s = m->s;
  const aslc_cell *e = at(m, g->at);
  const aslc_rule *rule = &p->rules[e->value];
  aslc_cell args[ASLC_SCRATCH_CELLS];
  int32_t n = aslc_rt_build_args(p, e + 1, e->arity, env_vars(m, g->env), args, ASLC_SCRATCH_CELLS);
  if (n < 0) return FAILED; /* too large (faulted) or arithmetic on an unbound variable */
  for (uint32_t c = g->alt, from = g->from; c < rule->count; ++c, from = 0) {
    ASLC_LOOP_BOUND(ASLC_BOUND_CLAUSES);
    const aslc_clause *clause = &p->clauses[rule->first + c];
    if (!clause->head) {
      int stored = prove_stored(m, g, rule, c, from, c == g->alt ? g->solution : 0);
      if (stored != FAILED || p->state->status != ASLC_RUNNING) return stored;
      continue;
    }
    uint16_t env = s->cells;
    if (env + clause->vars > p->solver_cells) {
      full(m);
      return FAILED;
    }
    __builtin_memset(cells_of(m) + env, 0, clause->vars * sizeof(aslc_cell));
    aslc_trail local;
    local.count = 0;
    if (!aslc_rt_unify_args(p, clause->head, rule->arity, args, cells_of(m) + env, &local)) {
      if (p->state->status != ASLC_RUNNING) return FAILED;
      continue;
    }
    if (c + 1 < rule->count && !push_choice(m, CHOICE_CLAUSE, (uint16_t)(c + 1), 0, 0, g->at, g->env, g->next)) return FAILED;
    s->cells = (uint16_t)(env + clause->vars);
    uint16_t exit;
    if (!keep(m, env, &local) || !push_node(m, NODE_EXIT, g->at, g->env, g->next, &exit)) return FAILED;
    nodes_of(m)[exit].aux = env;
    nodes_of(m)[exit].clause = (uint16_t)(rule->first + c);
    g->at = index_of(m, clause->body);
    g->env = env;
    g->next = exit;
    g->alt = 0;
    g->from = 0;
    return NEXT;
  }
  return FAILED;
}

/* A clause's body held: its head, as now bound, answers the call. */
static bool exit_clause(machine *m, const node *n) {
  const aslc_program *p = m->p;
  const aslc_clause *clause = &p->clauses[n->clause];
  const aslc_cell *call = at(m, n->goal);
  aslc_cell *callee = cells_of(m) + n->aux;
  if (aslc_rt_shares(clause->head, call->arity, callee)) {
    aslc_rt_fault(p, ASLC_FAULT_UNSUPPORTED);
    return false;
  }
  aslc_cell values[ASLC_SCRATCH_CELLS];
  if (aslc_rt_build_args(p, clause->head, call->arity, callee, values, ASLC_SCRATCH_CELLS) < 0) return false;
  if (n->env == ASLC_NONE) return aslc_rt_unify_args(p, call + 1, call->arity, values, m->vars, m->trail);
  aslc_trail local;
  local.count = 0;
  return aslc_rt_unify_args(p, call + 1, call->arity, values, cells_of(m) + n->env, &local) && keep(m, n->env, &local);
}

/* Goes back to the newest choice point: its goal is `*g`, to be proved
 * (NEXT), or already proved (PROVED: a `not` whose operand failed). FAILED
 * when it is the call's CHOICE_TOP, which goes too: no more solutions. */
static int backtrack(machine *m, goal *g) {
  uint32_t k = m->s->choices - 1u;
  choice c = choices_of(m)[k];
  restore(m, k);
  if (c.kind == CHOICE_TOP) return FAILED;
  g->at = c.goal;
  g->env = c.env;
  g->next = c.next;
  g->alt = c.alt;
  g->from = c.from;
  g->solution = c.solution;
  return c.kind == CHOICE_NOT ? PROVED : NEXT;
}

/* One step on goal `*g`: a primitive is proved or fails; a connective or a
 * call makes `*g` the goal it starts with (NEXT). */
static int prove(machine *m, goal *g) {
  const aslc_program *p = m->p;
  aslc_solver *s = m->s;
  const aslc_cell *e = at(m, g->at);
  const aslc_cell *lhs = e + 1;
  uint16_t n;
  int outcome = NEXT;
  switch (e->tag) {
    case ASLC_BELIEF: outcome = prove_belief(m, g); break;
    case ASLC_CALL: outcome = prove_call(m, g); break;
    case ASLC_ACTION: outcome = prove_action(m, g); break;
    case ASLC_OP:
      switch (e->value) {
        case ASLC_OP_TRUE: outcome = PROVED; break;
        case ASLC_OP_FALSE: outcome = FAILED; break;
        case ASLC_OP_AND:
          if (!push_node(m, NODE_GOAL, index_of(m, lhs + lhs->size), g->env, g->next, &n)) return FAILED;
          g->at = index_of(m, lhs);
          g->next = n;
          break;
        case ASLC_OP_OR:
          if (!push_choice(m, CHOICE_OR, 0, 0, 0, index_of(m, lhs + lhs->size), g->env, g->next)) return FAILED;
          g->at = index_of(m, lhs);
          break;
        case ASLC_OP_NOT: {
          uint16_t mark = s->choices;
          if (!push_choice(m, CHOICE_NOT, 0, 0, 0, 0, g->env, g->next) || !push_node(m, NODE_NOT, 0, g->env, ASLC_NONE, &n)) {
            return FAILED;
          }
          nodes_of(m)[n].aux = mark;
          g->at = index_of(m, lhs);
          g->next = n;
          break;
        }
        default: {
          aslc_trail local;
          local.count = 0;
          outcome = aslc_rt_relation(p, e, env_vars(m, g->env), &local) && keep(m, g->env, &local) ? PROVED : FAILED;
        }
      }
      break;
    default: outcome = FAILED;
  }
  g->alt = 0;
  g->from = 0;
  g->solution = 0;
  return outcome;
}

/* `*g` was proved: on with what follows it. SOLVED at the end of the
 * query, NEXT with the goal to prove next, FAILED when a `not` or a
 * clause's exit fails. */
enum { SOLVED = NEXT + 1 };
static int proceed(machine *m, goal *g) {
  for (;;) {
    ASLC_LOOP_BOUND(ASLC_BOUND_SOLVER_NODES); /* one node of the stack each round */
    if (g->next == ASLC_NONE) return SOLVED;
    node n = nodes_of(m)[g->next];
    if (n.kind == NODE_GOAL) {
      g->at = n.goal;
      g->env = n.env;
      g->next = n.next;
      g->alt = 0;
      g->from = 0;
      g->solution = 0;
      return NEXT;
    }
    if (n.kind == NODE_NOT) {
      restore(m, n.aux); /* the operand held: the `not` fails */
      return FAILED;
    }
    if (!exit_clause(m, &n)) return FAILED;
    g->next = n.next;
  }
}

/* One round of the search: back to the newest choice point if the last
 * round failed, then one goal proved or tried, then what follows it.
 * The search's state lives in `m` between rounds, and a round is a
 * function of its own, so that the search loop (run) has one entry,
 * whatever the optimizer threads within a round: the latency analysis
 * needs loops it can bound. */
enum round { ROUND_ON, ROUND_SOLVED, ROUND_DONE };
__attribute__((noinline)) static int search_round(machine *m) {
  int outcome = m->outcome;
  if (outcome == FAILED && (outcome = backtrack(m, &m->g)) == FAILED) return ROUND_DONE;
  if (outcome == NEXT) outcome = prove(m, &m->g);
  if (outcome == PROVED) outcome = proceed(m, &m->g);
  m->outcome = outcome == SOLVED ? FAILED : outcome; /* after a solution, the next one is found by backtracking */
  return outcome == SOLVED ? ROUND_SOLVED : ROUND_ON;
}

/* The search from the newest choice point on: true at a solution, false
 * when no choice point is left above the call's CHOICE_TOP (which is then
 * gone). It starts by backtracking: aslc_rt_rule_first pushes its goal as
 * a choice point. */
static bool run(machine *m) {
  const aslc_program *p = m->p;
  m->outcome = FAILED;
  for (;;) {
    ASLC_LOOP_BOUND(ASLC_BOUND_SOLVER_STEPS); /* one goal proved or retried each round */
    if (p->state->status != ASLC_RUNNING) return false;
    int round = search_round(m);
    if (round != ROUND_ON) return round == ROUND_SOLVED;
  }
}

static machine machine_of(const aslc_program *p, aslc_cell *vars, aslc_trail *trail) {
  machine m = {p, p->solver, vars, trail, {0, ASLC_NONE, ASLC_NONE, 0, 0, 0}, 0};
  return m;
}

void aslc_rt_solver_reset(const aslc_program *p) {
  aslc_solver *s = p->solver;
  s->cells = s->nodes = s->choices = s->trail = 0;
}

uint32_t aslc_rt_solver_mark(const aslc_program *p) { return p->solver->choices; }

void aslc_rt_solver_cut(const aslc_program *p, uint32_t mark) {
  machine m = machine_of(p, 0, 0);
  if (p->solver->choices > mark) restore(&m, mark);
}

uint32_t aslc_rt_rule_first(const aslc_program *p, const aslc_cell *call, aslc_cell *vars, aslc_trail *trail) {
  machine m = machine_of(p, vars, trail);
  /* The call is proved from a choice point of its own, popped before any
   * other is pushed: it takes no more room than CHOICE_TOP's neighbour. */
  if (!push_choice(&m, CHOICE_TOP, 0, 0, 0, 0, ASLC_NONE, ASLC_NONE) ||
      !push_choice(&m, CHOICE_OR, 0, 0, 0, index_of(&m, call), ASLC_NONE, ASLC_NONE)) { /* as a `|`'s right side */
    return false;
  }
  return run(&m);
}

uint32_t aslc_rt_rule_next(const aslc_program *p, aslc_cell *vars, aslc_trail *trail) {
  machine m = machine_of(p, vars, trail);
  return run(&m);
}
