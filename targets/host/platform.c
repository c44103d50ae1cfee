/* The harness on the host: stdio, and phase times from the monotonic clock. */
#define _POSIX_C_SOURCE 199309L
#include "platform.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <unistd.h>

void platform_write(int fd, const char *bytes, unsigned length) {
  while (length > 0) {
    ssize_t n = write(fd, bytes, length);
    if (n < 0 && errno == EBADF && fd == PLATFORM_STATS_FD) {
      fd = 2;
      continue;
    }
    if (n <= 0) return;
    bytes += n;
    length -= (unsigned)n;
  }
}

_Noreturn void platform_exit(int status) { exit(status); }

/* Per phase (1 belief update, 2 plan selection, 3 intention step). */
static struct {
  uint64_t count, total_ns, min_ns, max_ns;
} phases[5];
static unsigned current;
static uint64_t started;

static uint64_t now_ns(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (uint64_t)t.tv_sec * 1000000000u + (uint64_t)t.tv_nsec;
}

void platform_phase(unsigned phase) {
  uint64_t t = now_ns();
  if (current > 0 && current < 5) {
    uint64_t spent = t - started;
    phases[current].count++;
    phases[current].total_ns += spent;
    if (spent > phases[current].max_ns) phases[current].max_ns = spent;
    if (phases[current].count == 1 || spent < phases[current].min_ns) phases[current].min_ns = spent;
  }
  current = phase;
  started = t;
}

void platform_phase_report(void) {
  static const char *const names[] = {"", "belief_update", "plan_selection", "intention_execution", "hooks_only"};
  char text[512];
  int used = snprintf(text, sizeof text, ",\"phases_ns\":{");
  for (unsigned k = 1; k < 5; ++k) {
    double avg = phases[k].count ? (double)phases[k].total_ns / (double)phases[k].count : 0.0;
    used += snprintf(text + used, sizeof text - (size_t)used, "%s\"%s\":{\"count\":%llu,\"avg\":%.1f,\"min\":%llu,\"max\":%llu}",
                     k > 1 ? "," : "", names[k], (unsigned long long)phases[k].count, avg,
                     (unsigned long long)phases[k].min_ns, (unsigned long long)phases[k].max_ns);
  }
  used += snprintf(text + used, sizeof text - (size_t)used, "}");
  platform_write(PLATFORM_STATS_FD, text, (unsigned)used);
}
