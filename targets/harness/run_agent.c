/* Runs one compiled agent until it is idle or halted: what `aslc run` links
 * with the agent object and an environment. Build with -DASLC_AGENT=name
 * -DASLC_MAX_CYCLES=N and the agent's generated header as "agent.h".
 *
 * Exit status: 0 idle or halted, or the environment ended the run
 * (environment.h); 3 fault, 4 ASLC_MAX_CYCLES reached.
 * The last line on the stats stream (platform.h) is "aslc-stats {JSON}":
 * the observed maxima, which `aslc run` turns into its --stats file and
 * summary. */
#include "agent.h"
#include "environment.h"
#include "platform.h"

#define GLUE2(a, b) a##b
#define GLUE(a, b) GLUE2(a, b)
#define AGENT_INIT GLUE(ASLC_AGENT, _init)
#define AGENT_STEP GLUE(ASLC_AGENT, _step)
#define AGENT_STATS GLUE(ASLC_AGENT, _stats)

static unsigned text_length(const char *s) {
  unsigned n = 0;
  while (s[n]) ++n;
  return n;
}

static void err(const char *s) { platform_write(2, s, text_length(s)); }
static void stat(const char *s) { platform_write(PLATFORM_STATS_FD, s, text_length(s)); }

static void stat_number(uint32_t v) {
  char digits[12];
  unsigned n = sizeof digits;
  do {
    digits[--n] = (char)('0' + v % 10);
    v /= 10;
  } while (v);
  platform_write(PLATFORM_STATS_FD, digits + n, sizeof digits - n);
}

void aslc_hook_write(const char *bytes, unsigned length) { platform_write(1, bytes, length); }
void aslc_hook_phase(aslc_phase phase) { platform_phase((unsigned)phase); }

void aslc_hook_fault(const char *agent, aslc_fault fault) {
  static const char *const what[] = {"none", "the event queue is full", "no intention slot is free",
                                     "an intention stack is full", "a belief capacity is reached",
                                     "a term does not fit its storage", "a value the compiled profile cannot hold yet"};
  err("aslc: agent '");
  err(agent);
  err("' stopped with a fault: ");
  err(fault <= ASLC_FAULT_UNSUPPORTED ? what[fault] : "unknown");
  err("\n");
}

void aslc_hook_dropped(const char *agent, const char *goal) {
  err("aslc: warning: agent '");
  err(agent);
  err("' dropped an intention: no failure plan handles the failure under goal '");
  err(goal);
  err("'\n");
}

/* Simulated time, so that a run is the same on every target: the clock
 * starts at 0 (1970-01-01 00:00 UTC), a reasoning cycle takes
 * CYCLE_MICROSECONDS, and a sleep (every intention waits in .wait) jumps to
 * the wake-up. Random numbers start from a fixed seed. */
#define CYCLE_MICROSECONDS 100u
static uint64_t simulated_clock;

uint64_t aslc_hook_clock(void) { return simulated_clock; }

void aslc_hook_sleep(uint64_t wake) {
  if (wake != UINT64_MAX && wake > simulated_clock) simulated_clock = wake;
}

uint32_t aslc_hook_random_seed(void) { return 1; }

static void member(const char *name, uint32_t value, int last) {
  stat("\"");
  stat(name);
  stat("\":");
  stat_number(value);
  if (!last) stat(",");
}

/* An environment defines these only if it needs them. */
__attribute__((weak)) void environment_start(void) {}
__attribute__((weak)) bool environment_complete(void) { return false; }
__attribute__((weak)) void environment_end(void) {}

int main(void) {
  /* Phase 4 measures a phase with nothing in it: what the hooks themselves
   * cost, which is inside every phase's figure (its minimum: the first
   * calls of a clock may be slow). */
  for (int k = 0; k < 16; ++k) {
    aslc_hook_phase(4);
    aslc_hook_phase(ASLC_PHASE_NONE);
  }
  environment_start();
  AGENT_INIT();
  aslc_status status = ASLC_RUNNING;
  uint32_t cycles = 0;
  bool complete = false;
  while (status == ASLC_RUNNING && cycles < (uint32_t)ASLC_MAX_CYCLES && !complete) {
    status = AGENT_STEP();
    simulated_clock += CYCLE_MICROSECONDS;
    ++cycles;
    complete = environment_complete();
  }
  environment_end();
  aslc_stats stats;
  AGENT_STATS(&stats);
  stat("aslc-stats {");
  member("status", (uint32_t)status, 0);
  member("environment_complete", complete, 0);
  member("reasoning_cycles", stats.reasoning_cycles, 0);
  member("intention_stack_depth", stats.intention_stack_depth, 0);
  member("intentions", stats.intentions, 0);
  member("events", stats.events, 0);
  member("beliefs", stats.beliefs, 1);
  platform_phase_report();
  stat("}\n");
  if (status == ASLC_FAULT) platform_exit(3);
  if (status == ASLC_RUNNING && !complete) platform_exit(4);
  platform_exit(0);
}
