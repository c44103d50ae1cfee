// Where the board and target descriptions and the environments live.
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

// environments/ (the simulations `aslc run --env NAME` links), unless
// ASLC_ENVIRONMENTS_DIR names another.
inline std::string environmentsDirectory() {
  if (const char* dir = std::getenv("ASLC_ENVIRONMENTS_DIR")) return dir;
  return ASLC_SOURCE_ENVIRONMENTS_DIR;
}

}  // namespace aslc::driver
