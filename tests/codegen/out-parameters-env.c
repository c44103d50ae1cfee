/* codegen.out-parameters: the C side of out-parameters.asi, written against
 * the prototypes of `aslc compile --emit=header`. Freestanding (it is linked
 * into the RP2040 firmware as well as the host program): no C library. */
#include "agent.h"

static const int32_t readings[] = {40, 25, 7, 12};
static unsigned next_reading;

/* The next reading; fails once all four are taken. */
bool aslc_action_read_distance(int32_t *arg0) {
  if (next_reading >= sizeof readings / sizeof readings[0]) return false;
  *arg0 = readings[next_reading++];
  return true;
}

/* The length of a name; fails for the empty one. */
bool aslc_action_lookup(const char *arg0, int32_t *arg1) {
  int32_t n = 0;
  while (arg0[n] != '\0') ++n;
  if (n == 0) return false;
  *arg1 = n;
  return true;
}

bool aslc_action_scale(float arg0, float *arg1) {
  *arg1 = arg0 * 2.0f;
  return true;
}

/* mylib.dist(A, B, D): D = |A - B|. */
bool aslc_internal_mylib_dist(int32_t arg0, int32_t arg1, int32_t *arg2) {
  *arg2 = arg0 > arg1 ? arg0 - arg1 : arg1 - arg0;
  return true;
}
