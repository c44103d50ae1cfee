// The worst-case stack of a call of one of the object's functions: its own
// frame plus the deepest of its callees', along the call graph. Frames come
// two independent ways: decoded from the code (what the pushes and sp
// subtractions reach at most on any path) and from LLVM's own record
// (ThumbCode::recordedFrames); the tests check that both give the same.
// Functions outside the object add nothing and are left out, as the
// latency bound leaves out their cycles.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "timing/Latency.h"
#include "timing/ThumbCode.h"

namespace aslc::timing {

// A function's frame in bytes; false with `error` set if it cannot be had.
using FrameBytes = std::function<bool(const Function&, std::uint64_t&, std::string&)>;

// From the decoded prologue: the bytes its pushes and sp subtractions
// take. An error for sp moved in a form not followed (mov sp, add sp, rN)
// or moved down after the prologue.
bool decodedFrameBytes(const Function& f, std::uint64_t& bytes, std::string& error);

// From LLVM's records; an error for a function without one.
FrameBytes recordedFrameBytes(const ThumbCode& code);

struct StackDepth {
  std::uint64_t bytes = 0;
  std::vector<std::string> path;  // the deepest chain of calls, the function first
};

// The worst case below the caller of `function`. A function that calls
// itself counts its frame as often as `recursion` allows; other recursion
// is an error.
bool worstStack(const ThumbCode& code, const std::string& function, const FrameBytes& frame,
                const RecursionBound& recursion, StackDepth& out, std::string& error);

}  // namespace aslc::timing
