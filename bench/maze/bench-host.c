/* Host benchmark of the maze agent on the stub maze: the whole job (20
 * episodes of 50 intersections) run REPEAT times; prints the median
 * nanoseconds per reasoning cycle. The hooks do nothing, so only the
 * agent and the stub's actions and percepts are measured. */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "agent.h"

void stub_maze_reset(void);

void aslc_hook_write(const char *bytes, unsigned length) { (void)bytes, (void)length; }
void aslc_hook_phase(aslc_phase phase) { (void)phase; }
void aslc_hook_fault(const char *agent, aslc_fault fault) {
  fprintf(stderr, "fault %u in %s\n", (unsigned)fault, agent);
  exit(3);
}
void aslc_hook_dropped(const char *agent, const char *goal) { (void)agent, (void)goal; }
uint64_t aslc_hook_clock(void) { return 0; }
void aslc_hook_sleep(uint64_t wake) { (void)wake; }
uint32_t aslc_hook_random_seed(void) { return 1; }

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec * 1e9 + (double)t.tv_nsec;
}

static int compare(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

int main(int argc, char **argv) {
  int repeat = argc > 1 ? atoi(argv[1]) : 51;
  if (repeat < 1 || repeat > 1000) repeat = 51;
  double per_cycle[1000];
  unsigned long cycles = 0;
  for (int r = 0; r < repeat; ++r) {
    stub_maze_reset();
    maze_init();
    cycles = 0;
    double start = now();
    while (maze_step() == ASLC_RUNNING) ++cycles;
    ++cycles;
    per_cycle[r] = (now() - start) / (double)cycles;
  }
  qsort(per_cycle, (size_t)repeat, sizeof per_cycle[0], compare);
  printf("{\"reasoning_cycles\":%lu,\"runs\":%d,\"median_ns_per_cycle\":%.2f,\"min_ns_per_cycle\":%.2f}\n", cycles,
         repeat, per_cycle[repeat / 2], per_cycle[0]);
  return 0;
}
