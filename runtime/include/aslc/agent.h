/* The C ABI of an agent object compiled by aslc (docs/abi.md).
 *
 * Every agent object defines, for its symbol prefix P (`--name`, by default
 * the file's base name):
 *   void         P_init(void);                 reset to the initial state
 *   aslc_status  P_step(void);                 one reasoning cycle
 *   void         P_stats(aslc_stats *out);     the maxima observed so far
 * and calls the board's actions and percepts (prototypes in the header that
 * `aslc compile --emit=header` writes) and the hooks below, which the
 * program that links the agent provides. The agent object allocates nothing:
 * all of its state is in its own .bss, sized by the analysis. */
#ifndef ASLC_AGENT_H
#define ASLC_AGENT_H

#include <stdbool.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Fixed-width types, not enums, cross the interface: compilers for ARM
 * disagree on the size of an enum (-fshort-enums). */
typedef uint32_t aslc_status;
enum {
  ASLC_RUNNING = 0, /* there is work left: events or intentions */
  ASLC_IDLE = 1,    /* no events and no intentions (a percept may still wake it) */
  ASLC_HALTED = 2,  /* .stopMAS ran: further steps do nothing */
  ASLC_FAULT = 3    /* a run-time limit was hit; see aslc_hook_fault */
};

typedef uint32_t aslc_phase;
enum {
  ASLC_PHASE_NONE = 0,
  ASLC_PHASE_BELIEF_UPDATE = 1,
  ASLC_PHASE_PLAN_SELECTION = 2,
  ASLC_PHASE_INTENTION = 3
};

typedef uint32_t aslc_fault;
enum {
  ASLC_FAULT_NONE = 0,
  ASLC_FAULT_EVENTS_FULL = 1,     /* the event queue is full */
  ASLC_FAULT_INTENTIONS_FULL = 2, /* no free intention slot */
  ASLC_FAULT_STACK_FULL = 3,      /* an intention stack is full */
  ASLC_FAULT_BELIEFS_FULL = 4,    /* a belief predicate's capacity is reached */
  ASLC_FAULT_TERM_TOO_LARGE = 5,  /* a term does not fit its storage */
  ASLC_FAULT_UNSUPPORTED = 6      /* a value the compiled profile cannot hold yet */
};

/* Observed maxima, under the names `aslc analyze --format json` uses. */
typedef struct aslc_stats {
  uint32_t reasoning_cycles;
  uint16_t intention_stack_depth;
  uint16_t intentions;
  uint16_t events;
  uint16_t beliefs;
} aslc_stats;

/* Hooks the linking program provides. */
void aslc_hook_write(const char *bytes, unsigned length); /* .print output */
void aslc_hook_phase(aslc_phase phase);                    /* a phase starts */
void aslc_hook_fault(const char *agent, aslc_fault fault); /* the agent stopped */
/* An intention was dropped: a failure no -!g plan handles (Jason warns). */
void aslc_hook_dropped(const char *agent, const char *goal);

/* Time and chance: only an agent that uses them calls these (docs/abi.md).
 * The clock: microseconds since the program's epoch, which .time and .date
 * read as UTC time since 1970-01-01; 64 bits, so it never wraps. */
uint64_t aslc_hook_clock(void);
/* Nothing can run before the clock reaches `wake` (every intention waits
 * in .wait): the program may sleep until then, or until a percept may have
 * changed, or return at once. UINT64_MAX: no wait ends by itself. */
void aslc_hook_sleep(uint64_t wake);
/* A seed for the agent's random numbers, asked for at init. */
uint32_t aslc_hook_random_seed(void);

#ifdef __cplusplus
}
#endif

#endif
