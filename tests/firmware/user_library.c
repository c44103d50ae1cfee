/* tests/firmware/check_user_library.py: mylib.dist(A, B, D), D = |A - B|. */
#include "agent.h"

bool aslc_internal_mylib_dist(int32_t arg0, int32_t arg1, int32_t *arg2) {
  *arg2 = arg0 > arg1 ? arg0 - arg1 : arg1 - arg0;
  return true;
}
