// `aslc analyze --timing MODEL` and `aslc run --stats` on rp2040: the
// agent's worst-case cycles per phase from its object code (timing/), as a
// table and as the JSON `cycles` object.
#pragma once

#include <map>
#include <optional>
#include <ostream>
#include <string>

#include "analysis/Bounds.h"
#include "codegen/AgentModel.h"
#include "codegen/TargetMachine.h"
#include "driver/Json.h"
#include "timing/Latency.h"
#include "timing/LoopBounds.h"
#include "support/Diagnostics.h"

namespace aslc::driver {

// Compiles the agent for rp2040 and bounds its phases; nothing, with
// `error` set, if some code has no bound.
std::optional<timing::LatencyResult> agentLatency(const codegen::AgentModel& model, timing::TimingModel timing,
                                                  codegen::OptLevel opt, std::string& error);

// What the loop-bound marks name, for this agent (runtime/src/loop_bound.h).
timing::Capacities agentCapacities(const codegen::AgentModel& model);

// The cycle budgets the agent declares (`budget cycles(PHASE, N).`),
// checked against the silicon latency of its rp2040 object at `opt`: a
// budget-exceeded error for each phase over its budget, its worst path in a
// note. False if one is exceeded or the code has no latency bound; true,
// with nothing built, if the agent declares none. `silicon`: that latency,
// if the caller has it already.
bool checkCycleBudgets(const analysis::Bounds& bounds, const codegen::AgentModel& model, codegen::OptLevel opt,
                       DiagnosticEngine& diags, const timing::LatencyResult* silicon = nullptr);

// The object's calls outside it with a declared worst case (the
// interface's `[cycles(N)]`), by symbol: their bodies count in the bound and
// in the observed cycles alike.
std::map<std::string, std::uint64_t> declaredCosts(const codegen::AgentModel& model);

void printLatencyText(const timing::LatencyResult& latency, std::ostream& out);

// {"model": ..., "clock_hz": 125000000, "belief_update": {"cycles", "us",
// "drivers", "path"}, ..., "declared": [...], "excluded": [...]}
Json latencyJson(const timing::LatencyResult& latency);

}  // namespace aslc::driver
