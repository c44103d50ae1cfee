// The latency analysis (timing/): its cycle tables against the manual's
// reading and rp2040js's measured count, its coverage of the code aslc
// emits, and its errors.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <unistd.h>

#include "codegen/Emitter.h"
#include "driver/Generate.h"
#include "driver/Latency.h"
#include "driver/Pipeline.h"
#include "timing/ControlFlow.h"
#include "timing/CycleTable.h"
#include "timing/Latency.h"
#include "timing/LoopBounds.h"
#include "timing/StackDepth.h"
#include "timing/ThumbCode.h"

namespace aslc::timing {
namespace {

namespace fs = std::filesystem;

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The rp2040 object of an agent, as `aslc compile --target rp2040` makes it.
bool compileAgent(const std::string& path, const std::vector<std::string>& interfaces, std::string& object,
                  Capacities* capacities = nullptr) {
  SourceManager sources;
  struct Ignore : DiagnosticConsumer {
    void handle(const Diagnostic&) override {}
  } ignore;
  DiagnosticEngine diags(ignore);
  driver::Frontend front;
  driver::runFrontend(path, interfaces, {}, false, analysis::Target::Rp2040, sources, diags, front);
  if (!front.bounds || !front.bounds->complete || diags.hasErrors()) return false;
  auto model = codegen::lowerAgent(*front.program, *front.bounds, "agent", diags);
  if (!model) return false;
  std::string error;
  if (!driver::generateCode(*model, analysis::Target::Rp2040, codegen::OptLevel::Os, codegen::OutputKind::Object, object,
                            error)) {
    return false;
  }
  if (capacities) *capacities = driver::agentCapacities(*model);
  return true;
}

TEST(CycleTables, BothModelsHaveTheSameFormsOnceEach) {
  std::set<std::string_view> silicon, emulator;
  for (const CycleRow& row : cycleTable(TimingModel::Silicon)) EXPECT_TRUE(silicon.insert(row.opcode).second) << row.opcode;
  for (const CycleRow& row : cycleTable(TimingModel::Emulator)) EXPECT_TRUE(emulator.insert(row.opcode).second) << row.opcode;
  EXPECT_EQ(silicon, emulator);
  EXPECT_GT(silicon.size(), 70u);
}

// The silicon table reads the manual conservatively; rp2040js counts no
// instruction slower than it.
TEST(CycleTables, SiliconIsNeverFasterThanTheEmulator) {
  for (const CycleRow& e : cycleTable(TimingModel::Emulator)) {
    const CycleRow* s = findRow(TimingModel::Silicon, e.opcode);
    ASSERT_NE(s, nullptr) << e.opcode;
    EXPECT_GE(s->base, e.base) << e.opcode;
    EXPECT_GE(s->taken, e.taken) << e.opcode;
    EXPECT_GE(s->perRegister, e.perRegister) << e.opcode;
    EXPECT_GE(s->lrPcCount, e.lrPcCount) << e.opcode;
    EXPECT_GE(s->pcExtra, e.pcExtra) << e.opcode;
  }
}

// Figures of the Cortex-M0+ TRM's Table 3-1 checked one by one against the
// silicon table: push {r4-r7, lr} 1+N = 6, pop {r4, pc} 3+N with pc
// counted = 5, a taken conditional branch 2, bl 3, a load 2.
TEST(CycleTables, SiliconRowsGiveTheManualsFigures) {
  Instruction push;
  push.opcode = "tPUSH";
  push.listRegisters = 4;
  push.listHasLrOrPc = true;
  EXPECT_EQ(cyclesOf(*findRow(TimingModel::Silicon, "tPUSH"), push).fallThrough, 6u);
  Instruction pop;
  pop.opcode = "tPOP";
  pop.listRegisters = 1;
  pop.listHasLrOrPc = true;
  pop.writesPc = true;
  EXPECT_EQ(cyclesOf(*findRow(TimingModel::Silicon, "tPOP"), pop).fallThrough, 5u);
  Instruction branch;
  EXPECT_EQ(cyclesOf(*findRow(TimingModel::Silicon, "tBcc"), branch).taken, 2u);
  EXPECT_EQ(cyclesOf(*findRow(TimingModel::Silicon, "tBcc"), branch).fallThrough, 1u);
  EXPECT_EQ(cyclesOf(*findRow(TimingModel::Silicon, "tBL"), branch).fallThrough, 3u);
  EXPECT_EQ(cyclesOf(*findRow(TimingModel::Silicon, "tLDRi"), branch).fallThrough, 2u);
}

// forms.S, assembled and run in rp2040js: the cycles the emulator counts
// for phase 1 (bl forms and the whole call) equal the emulator table's sum
// over the decoded object, so a row that disagrees with rp2040js fails.
TEST(CycleTables, EmulatorTableMatchesRp2040js) {
  fs::path dir = fs::temp_directory_path() / ("aslc-timing-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::string rp2040 = std::string(ASLC_TEST_ROOT) + "/targets/rp2040";
  std::string forms = std::string(ASLC_TEST_ROOT) + "/tests/timing/forms.S";
  std::string gcc = std::string(ASLC_ARM_GCC) + " -mcpu=cortex-m0plus -mthumb -Os -ffreestanding -nostdlib -I" + rp2040;
  std::string object = (dir / "forms.o").string(), elf = (dir / "forms.elf").string(), phases = (dir / "phases.json").string();
  ASSERT_EQ(std::system((gcc + " -c " + forms + " -o " + object).c_str()), 0);
  ASSERT_EQ(std::system((gcc + " -T " + rp2040 + "/rp2040.ld " + rp2040 + "/crt0.c " + rp2040 + "/semihosting.c " + object +
                         " -o " + elf)
                            .c_str()),
            0);
  ASSERT_EQ(std::system((std::string(ASLC_NODE) + " " + rp2040 + "/run.mjs " + elf + " --phases " + phases).c_str()), 0);
  std::string report = readFile(phases);
  auto at = report.find("\"max_cycles\":");
  ASSERT_NE(at, std::string::npos) << report;
  std::uint64_t measured = std::strtoull(report.c_str() + at + 13, nullptr, 10);

  ThumbCode code;
  std::string error;
  ASSERT_TRUE(decodeThumbObject(readFile(object), code, error)) << error;
  LatencyRequest request;
  request.model = TimingModel::Emulator;
  std::uint64_t cycles = 0;
  ASSERT_TRUE(computeFunctionCycles(code, "forms", request, cycles, error)) << error;
  std::uint64_t bl = findRow(TimingModel::Emulator, "tBL")->base;
  EXPECT_EQ(cycles + bl, measured);
  // The same code under the silicon table takes longer (lr and pc in push
  // and pop count there).
  request.model = TimingModel::Silicon;
  std::uint64_t silicon = 0;
  ASSERT_TRUE(computeFunctionCycles(code, "forms", request, silicon, error)) << error;
  EXPECT_GT(silicon, cycles);
  fs::remove_all(dir);
}

// Every instruction of every test agent's object has a row in both tables.
// The objects of the maze agent, the conformance programs and the bounds
// tests (those that compile), decoded: every instruction has a row in both
// cycle tables, and every function's frame decoded from its prologue is
// the frame LLVM recorded for it (.stack_sizes), the stack bound's two
// ways. One test for both: compiling the agents is most of its time.
// Every instruction of every test agent has a row in both tables, every
// decoded frame is LLVM's record of it, and every loop mark has one place:
// where it stands at a block boundary between loops, its recorded depth
// (the loops around it in the optimized code) matches one side, and
// elsewhere it matches the loops the analysis finds around its block.
TEST(TestAgents, EveryInstructionFrameAndLoopMarkIsAccountedFor) {
  std::vector<std::pair<std::string, std::vector<std::string>>> agents;
  std::string root = ASLC_TEST_ROOT;
  agents.push_back({root + "/examples/maze/maze.asl", {root + "/targets/pololu-3pi-2040/pololu-3pi-2040.asi"}});
  for (const char* folder : {"/tests/conformance", "/tests/bounds"}) {
    for (const auto& entry : fs::directory_iterator(root + folder)) {
      if (entry.path().extension() == ".asl") agents.push_back({entry.path().string(), {}});
    }
  }
  std::size_t compiled = 0, instructions = 0, functions = 0, withFrame = 0, marks = 0;
  std::set<std::string> missing;
  for (const auto& [path, interfaces] : agents) {
    std::string object, error;
    if (!compileAgent(path, interfaces, object)) continue;  // some bounds tests are errors on purpose
    ++compiled;
    ThumbCode code;
    ASSERT_TRUE(decodeThumbObject(object, code, error)) << path << ": " << error;
    for (const Function& f : code.functions) {
      for (const Instruction& i : f.code) {
        ++instructions;
        for (TimingModel model : {TimingModel::Silicon, TimingModel::Emulator}) {
          if (!findRow(model, i.opcode)) missing.insert(i.opcode + " (" + i.text + ") in " + path);
        }
      }
      ++functions;
      std::uint64_t decoded = 0;
      ASSERT_TRUE(decodedFrameBytes(f, decoded, error)) << path << ": " << error;
      auto recorded = code.recordedFrames.find(f.name);
      ASSERT_NE(recorded, code.recordedFrames.end()) << path << ": no record for " << f.name;
      EXPECT_EQ(decoded, recorded->second) << path << ": " << f.name;
      if (decoded > 0) ++withFrame;
      ControlFlow flow;
      auto phaseCall = [](const Instruction& i) { return i.flow == Instruction::Flow::Call && i.callee == "aslc_hook_phase"; };
      if (!buildControlFlow(f, phaseCall, flow, error)) continue;  // the analysis reports such code itself
      for (const LoopMark& mark : code.loopMarks) {
        MarkPlace place = placeOfMark(f, flow, mark);
        if (!place.block) continue;
        ++marks;
        EXPECT_FALSE(place.ambiguous) << path << ": the mark at " << f.name << "+" << (mark.address - f.address);
        EXPECT_EQ(loopDepth(flow, *place.block), mark.depth)
            << path << ": the mark at " << f.name << "+" << (mark.address - f.address) << " (kind " << mark.kind << ")";
      }
    }
  }
  EXPECT_GT(marks, 1000u);
  EXPECT_GT(compiled, 50u);
  EXPECT_GT(instructions, 10000u);
  for (const std::string& m : missing) ADD_FAILURE() << "no cycle row for " << m;
  EXPECT_GT(functions, 1000u);
  EXPECT_GT(withFrame, functions / 2);  // most functions push something
}

// The step's latency of a conformance case under the emulator table, its
// loops bounded by their marks, its recursions too if `recursionMarks`.
bool fileLatency(const std::string& path, bool recursionMarks, std::string& error) {
  std::string object;
  Capacities capacities;
  if (!compileAgent(path, {}, object, &capacities)) {
    error = "does not compile";
    return false;
  }
  ThumbCode code;
  if (!decodeThumbObject(object, code, error)) return false;
  LatencyRequest request;
  request.stepFunction = "agent_step";
  request.loopBound = markedLoopBound(code, capacities);
  if (recursionMarks) request.recursionBound = markedRecursionBound(code, capacities);
  LatencyResult result;
  return computeLatency(code, request, result, error);
}

bool caseLatency(const std::string& name, bool recursionMarks, std::string& error) {
  return fileLatency(std::string(ASLC_TEST_ROOT) + "/tests/conformance/" + name + ".asl", recursionMarks, error);
}

// What has no bound is an error naming the functions: without the
// recursion marks, the subset search of annotation lists calls itself with
// no bound.
TEST(Latency, RecursionWithoutABoundIsAnErrorNamingTheFunctions) {
  std::string error;
  EXPECT_TRUE(caseLatency("80-annotations", true, error)) << error;
  EXPECT_FALSE(caseLatency("80-annotations", false, error));
  EXPECT_NE(error.find("recursion has no bound: "), std::string::npos) << error;
  EXPECT_NE(error.find(" -> "), std::string::npos) << error;
}

// A condition's search (terms.c's solve) is bounded by its calls for the
// program's expressions: with `|` each side retries the rest.
TEST(Latency, ConditionSearchIsBoundedByItsExpressions) {
  std::string error;
  EXPECT_TRUE(caseLatency("08-constraint-bind", true, error)) << error;
}

// A recursion with a mark is bounded (the term printer of 01-print-int);
// without the recursion marks it is not.
TEST(Latency, MarkedRecursionIsBounded) {
  std::string error;
  EXPECT_TRUE(caseLatency("01-print-int", true, error)) << error;
  EXPECT_FALSE(caseLatency("01-print-int", false, error));
  EXPECT_NE(error.find("recursion has no bound: "), std::string::npos) << error;
}

// Each call, in an agent of its own (`before`, the call, `after`), has a
// latency bound.
template <std::size_t N>
void expectEachBounded(const std::string& name, const std::string& before, const char* const (&calls)[N],
                       const std::string& after) {
  fs::path dir = fs::temp_directory_path() / ("aslc-timing-" + name + "-" + std::to_string(getpid()));
  fs::create_directories(dir);
  for (const char* call : calls) {
    fs::path agent = dir / "agent.asl";
    std::ofstream(agent) << before << call << after;
    std::string error;
    EXPECT_TRUE(fileLatency(agent.string(), true, error)) << call << ": " << error;
  }
  fs::remove_all(dir);
}

// Every internal action on lists and terms (runtime/src/library.c) is
// bounded, one agent each, in an agent without strings: there LLVM once
// dropped the string case of the term order (aslc_rt_compare) as
// undefined, leaving a jump-table entry into data.
TEST(Latency, EveryLibraryActionIsBounded) {
  const char* calls[] = {
      ".length(L, N); .print(N)", ".member(X, L); .print(X)", ".nth(1, L, X); .nth(I, L, b); .print(X, I)",
      ".concat(L, L, R); .print(R)", ".reverse(L, R); .print(R)", ".empty(L); .print(e)",
      ".max(L, X); .print(X)", ".min(L, X); .print(X)", ".sort(L, R); .print(R)",
      ".delete(a, L, R); .delete(1, L, S); .delete(0, 2, L, T); .print(R, S, T)",
      ".atom(L); .number(L); .string(L); .structure(L); .literal(L); .list(L); .ground(L); .print(t)",
      ".range(X, 1, 3); .range(2, 1, 3, 1); .print(X)", ".sublist(S, L); .print(S)", ".prefix(S, L); .print(S)",
      ".suffix(S, L); .print(S)", ".union(L, L, S); .print(S)", ".intersection(L, L, S); .print(S)",
      ".difference(L, L, S); .print(S)"};
  expectEachBounded("library", "!go.\n+!go <- L = [a, b, f(c), 1]; ", calls, ".\n");
}

// The queries of the belief base: .findall, .setof and .count over beliefs
// and a rule, and .abolish with a -b plan.
TEST(Latency, EveryQueryActionIsBounded) {
  const char* calls[] = {".findall(X, b(X), L); .print(L)", ".setof(X, b(X) & X > 1, L); .print(L)",
                         ".count(r(_), N); .print(N)", ".findall(f(X), r(X) & not b(3), L); .print(L)",
                         ".abolish(b(_)); .print(done)"};
  expectEachBounded("queries", "b(1).\nb(2).\nr(X) :- b(X).\n!go.\n+!go <- ", calls, ".\n-b(X) <- .print(X).\n");
}

// The same in an annotated agent without strings: merging annotations
// orders them with aslc_rt_compare.
TEST(Latency, AnnotatedAgentWithoutStringsIsBounded) {
  fs::path dir = fs::temp_directory_path() / ("aslc-timing-annotated-" + std::to_string(getpid()));
  fs::create_directories(dir);
  fs::path agent = dir / "agent.asl";
  std::ofstream(agent) << "b(1)[x].\n!go.\n+!go <- +b(1)[y]; +b(1)[a(2)]; ?b(1)[A]; .print(A).\n";
  std::string error;
  EXPECT_TRUE(fileLatency(agent.string(), true, error)) << error;
  fs::remove_all(dir);
}

// Without the marks' capacities, the maze agent's loops have no bound, and
// the error names the loop's function.
TEST(Latency, ALoopWithoutABoundIsAnErrorNamingTheFunction) {
  std::string root = ASLC_TEST_ROOT, object;
  ASSERT_TRUE(compileAgent(root + "/examples/maze/maze.asl", {root + "/targets/pololu-3pi-2040/pololu-3pi-2040.asi"}, object));
  ThumbCode code;
  std::string error;
  ASSERT_TRUE(decodeThumbObject(object, code, error)) << error;
  EXPECT_GE(code.loopMarks.size(), 4u);  // cycle.c's four loops of the step, at least
  LatencyRequest request;
  request.stepFunction = "agent_step";
  request.loopBound = markedLoopBound(code, {});
  request.recursionBound = markedRecursionBound(code, {});
  LatencyResult result;
  EXPECT_FALSE(computeLatency(code, request, result, error));
  EXPECT_NE(error.find("the loop at '"), std::string::npos) << error;
  EXPECT_NE(error.find("has no bound: its mark names "), std::string::npos) << error;  // and which capacity
}

}  // namespace
}  // namespace aslc::timing
