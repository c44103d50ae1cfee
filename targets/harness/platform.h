/* What the agent harness needs from the machine it runs on: output, the
 * end of the run, phase marks and (where there is one) a clock. */
#ifndef ASLC_PLATFORM_H
#define ASLC_PLATFORM_H

#include <stdint.h>

/* The run's statistics go to file descriptor 3 where the program's
 * runner opened one (aslc run does), else to stderr. */
#define PLATFORM_STATS_FD 3

void platform_write(int fd, const char *bytes, unsigned length); /* 1 stdout, 2 stderr, 3 stats */
_Noreturn void platform_exit(int status);
void platform_phase(unsigned phase); /* an aslc_phase starts */
/* The phase times the platform measured, as JSON members on the stats
 * stream (nothing if none). */
void platform_phase_report(void);

#endif
