#include "timing/StackDepth.h"

#include <algorithm>
#include <map>
#include <optional>

namespace aslc::timing {

bool decodedFrameBytes(const Function& f, std::uint64_t& bytes, std::string& error) {
  // The prologue: the pushes and sp subtractions before the first
  // instruction that leaves straight-line code. After it sp only comes back
  // up (epilogues), which the check below holds to.
  std::int64_t depth = 0;
  std::size_t k = 0;
  for (; k < f.code.size() && f.code[k].flow == Instruction::Flow::Next; ++k) {
    if (f.code[k].stackAdjust < 0) break;
    depth += f.code[k].stackAdjust;
  }
  for (const Instruction& i : f.code) {
    if (i.writtenRegisters & (1u << 13)) {
      error = "'" + f.name + "' moves sp in a form the stack analysis does not follow: " + i.text;
      return false;
    }
  }
  for (; k < f.code.size(); ++k) {
    if (f.code[k].stackAdjust > 0) {
      error = "'" + f.name + "' moves sp down after its prologue: " + f.code[k].text;
      return false;
    }
  }
  bytes = static_cast<std::uint64_t>(depth);
  return true;
}

FrameBytes recordedFrameBytes(const ThumbCode& code) {
  return [&code](const Function& f, std::uint64_t& bytes, std::string& error) {
    auto record = code.recordedFrames.find(f.name);
    if (record == code.recordedFrames.end()) {
      error = "no stack size record for '" + f.name + "'";
      return false;
    }
    bytes = record->second;
    return true;
  };
}

namespace {

class StackWalk {
 public:
  StackWalk(const ThumbCode& code, const FrameBytes& frame, const RecursionBound& recursion)
      : code_(code), frame_(frame), recursion_(recursion) {}

  bool depthOf(const Function& f, StackDepth& out, std::string& error) {
    if (auto done = done_.find(f.name); done != done_.end()) {
      out = done->second;
      return true;
    }
    if (std::find(active_.begin(), active_.end(), f.name) != active_.end()) {
      std::string chain;
      for (const std::string& caller : active_) chain += caller + " -> ";
      error = "recursion has no stack bound: " + chain + f.name;
      return false;
    }
    std::uint64_t own = 0;
    if (!frame_(f, own, error)) return false;
    std::uint64_t copies = 1;  // frames of f on the stack at once
    active_.push_back(f.name);
    StackDepth deepest;  // of the callees
    for (const Instruction& i : f.code) {
      if (i.flow == Instruction::Flow::IndirectCall) {
        error = "'" + f.name + "' calls through a register: " + i.text;
        return false;
      }
      if (i.flow != Instruction::Flow::Call && i.flow != Instruction::Flow::TailCall) continue;
      const Function* callee = code_.find(i.callee);
      if (!callee) continue;  // outside the object
      if (callee == &f) {
        auto bound = recursion_ ? recursion_(f) : std::nullopt;
        if (!bound) {
          error = "recursion has no stack bound: " + f.name + " -> " + f.name;
          return false;
        }
        copies = std::max<std::uint64_t>(copies, *bound);
        continue;
      }
      StackDepth inner;
      if (!depthOf(*callee, inner, error)) return false;
      if (inner.bytes > deepest.bytes || deepest.path.empty()) deepest = inner;
    }
    active_.pop_back();
    out.bytes = copies * own + deepest.bytes;
    out.path = {f.name};
    out.path.insert(out.path.end(), deepest.path.begin(), deepest.path.end());
    done_[f.name] = out;
    return true;
  }

 private:
  const ThumbCode& code_;
  const FrameBytes& frame_;
  const RecursionBound& recursion_;
  std::map<std::string, StackDepth> done_;
  std::vector<std::string> active_;
};

}  // namespace

bool worstStack(const ThumbCode& code, const std::string& function, const FrameBytes& frame,
                const RecursionBound& recursion, StackDepth& out, std::string& error) {
  const Function* f = code.find(function);
  if (!f) {
    error = "no function '" + function + "' in the object";
    return false;
  }
  StackWalk walk(code, frame, recursion);
  return walk.depthOf(*f, out, error);
}

}  // namespace aslc::timing
