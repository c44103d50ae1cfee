/* What an environment may define besides the actions and percepts: the
 * harness calls these around the run (it has do-nothing defaults, so an
 * environment file needs none of them). */
#ifndef ASLC_ENVIRONMENT_H
#define ASLC_ENVIRONMENT_H

#include <stdbool.h>

void environment_start(void);    /* before the agent's init */
bool environment_complete(void); /* after each cycle: true ends the run (the maze robot stopped) */
void environment_end(void);      /* after the last cycle */

#endif
