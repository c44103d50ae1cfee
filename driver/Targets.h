// Where the boards, the targets and the host simulations live.
#pragma once

#include <cstdlib>
#include <string>

namespace aslc::driver {

// targets/ of the source tree aslc was built from, unless ASLC_TARGETS_DIR
// names another.
inline std::string targetsDirectory() {
  if (const char* dir = std::getenv("ASLC_TARGETS_DIR")) return dir;
  return ASLC_SOURCE_TARGETS_DIR;
}

}  // namespace aslc::driver
