// Agent model -> LLVM IR: the constant program description the runtime
// reads, the static storage, and the compiled parts of the reasoning cycle
// (plan selection with its context searches, plan bodies as resumable step
// functions, the percept poll), plus the exported P_init / P_step / P_stats.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/Module.h>

#include "codegen/AgentModel.h"

namespace aslc::codegen {

// The agent's module; generate() (TargetMachine.h) sets its target and
// links the runtime into it.
std::unique_ptr<llvm::Module> emitAgent(const AgentModel& model, llvm::LLVMContext& context);

// The object's exported symbols: PREFIX_init, PREFIX_step, PREFIX_stats.
std::vector<std::string> entryPoints(const AgentModel& model);

// A loop-bound mark in the emitted IR (runtime/src/loop_bound.h): a call of
// this function with the mark's kind, which generate() turns into the mark
// on rp2040 and drops elsewhere.
inline constexpr const char* kLoopMarkFunction = "aslc.loop_mark";
// The kind of a mark bounding a loop's rounds by the constant `rounds`
// (added to it), and the kind of the annotation subset search's calls
// (ASLC_BOUND_SUBSET_CALLS).
inline constexpr std::uint32_t kLoopConstantMark = 0x10000;
inline constexpr std::uint32_t kLoopSubsetCallsMark = 12;
inline constexpr std::uint32_t kLoopRuleSolutionsMark = 17;

// The C names of an interface function: aslc_action_NAME,
// aslc_internal_LIB_NAME (`internal LIB.NAME`, each '.' a '_'), aslc_percept_NAME.
std::string actionSymbol(const InterfaceDecl& decl);
std::string perceptSymbol(const std::string& name);

}  // namespace aslc::codegen
