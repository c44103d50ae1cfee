/* The program of codegen.two-agents: agents 'a' (agent-a.asl) and 'b'
 * (agent-b.asl), compiled for the host with --name a and --name b, linked
 * together. Both generated headers are included: they must coexist.
 *
 * It steps a, then b, in turns; an agent that is no longer running is not
 * stepped again. .print output goes to stdout as the agents write it; a
 * fault or a dropped intention is printed too (neither should happen). At
 * the end, one line per agent: its status, the steps it took and its
 * observed maxima. Exit status 0 when both became idle, 1 otherwise. */
#include "a.h"
#include "b.h"

#include <stdio.h>

static unsigned phases;

void aslc_hook_write(const char *bytes, unsigned length) { fwrite(bytes, 1, length, stdout); }
void aslc_hook_phase(aslc_phase phase) {
  (void)phase;
  ++phases;
}
void aslc_hook_fault(const char *agent, aslc_fault fault) { printf("fault: %s %u\n", agent, (unsigned)fault); }
void aslc_hook_dropped(const char *agent, const char *goal) { printf("dropped: %s %s\n", agent, goal); }
/* Neither agent waits or draws random numbers. */
uint64_t aslc_hook_clock(void) { return 0; }
void aslc_hook_sleep(uint64_t wake) { (void)wake; }
uint32_t aslc_hook_random_seed(void) { return 1; }

static const char *status_name(aslc_status status) {
  switch (status) {
    case ASLC_RUNNING: return "running";
    case ASLC_IDLE: return "idle";
    case ASLC_HALTED: return "halted";
    case ASLC_FAULT: return "fault";
    default: return "unknown status";
  }
}

static void report(const char *name, aslc_status status, unsigned steps, const aslc_stats *s) {
  printf("%s: %s after %u steps; stats: %u cycles, stack %u, intentions %u, events %u, beliefs %u\n", name,
         status_name(status), steps, (unsigned)s->reasoning_cycles, (unsigned)s->intention_stack_depth,
         (unsigned)s->intentions, (unsigned)s->events, (unsigned)s->beliefs);
}

int main(void) {
  a_init();
  b_init();
  aslc_status sa = ASLC_RUNNING, sb = ASLC_RUNNING;
  unsigned na = 0, nb = 0;
  for (unsigned round = 0; round < 1000 && (sa == ASLC_RUNNING || sb == ASLC_RUNNING); ++round) {
    if (sa == ASLC_RUNNING) {
      sa = a_step();
      ++na;
    }
    if (sb == ASLC_RUNNING) {
      sb = b_step();
      ++nb;
    }
  }
  aslc_stats stats;
  a_stats(&stats);
  report("a", sa, na, &stats);
  b_stats(&stats);
  report("b", sb, nb, &stats);
  if (phases == 0) printf("no phase hook was called\n");
  return sa == ASLC_IDLE && sb == ASLC_IDLE ? 0 : 1;
}
