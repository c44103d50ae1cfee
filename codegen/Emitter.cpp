#include "codegen/Emitter.h"

#include "frontend/StandardLibrary.h"

#include <algorithm>
#include <map>
#include <set>

#include <llvm/IR/Constants.h>
#include <llvm/IR/IRBuilder.h>

namespace aslc::codegen {

using namespace llvm;
using analysis::StepKind;

std::vector<std::string> entryPoints(const AgentModel& model) {
  return {model.name + "_init", model.name + "_step", model.name + "_stats"};
}

std::string actionSymbol(const InterfaceDecl& decl) {
  if (decl.kind != InterfaceDecl::Kind::Internal) return "aslc_action_" + decl.name;
  std::string symbol = "aslc_internal_" + decl.name;
  std::replace(symbol.begin(), symbol.end(), '.', '_');
  return symbol;
}
std::string perceptSymbol(const std::string& name) { return "aslc_percept_" + name; }

namespace {

// Mirrors runtime/src/rt.h.
enum Outcome : std::uint32_t { kContinue, kSuspend, kFail, kHalt, kStop };
constexpr std::uint32_t kFaultTermTooLarge = 5;  // aslc_fault in runtime/include/aslc/agent.h
constexpr std::uint16_t kPlanAtomic = 1;            // ASLC_PLAN_ATOMIC in runtime/src/rt.h
constexpr std::uint32_t kTrailMax = 64;
// The step tables of large agents: aslc_table_op, ASLC_TABLE_COMPILED, ASLC_TABLE_NOT_LISTED.
enum TableOp : std::uint8_t { kCompiled, kNoStep, kPrint, kFailStep, kHaltStep, kConstraint, kAchieve, kAchieveAsync,
                              kAddBeliefStep, kRemoveBeliefStep, kReplaceBeliefStep, kBranchStep };
constexpr std::uint32_t kTableCompiled = 0xFF;
constexpr std::int32_t kTableNotListed = -3;

class Emitter {
 public:
  Emitter(const AgentModel& m, LLVMContext& c, Module& mod) : m_(m), c_(c), mod_(mod), b_(c) {
    i8_ = Type::getInt8Ty(c);
    i16_ = Type::getInt16Ty(c);
    i32_ = Type::getInt32Ty(c);
    ptr_ = PointerType::get(c, 0);
    cell_ = StructType::create(c, {i8_, i8_, i16_, i32_}, "aslc_cell");
    trail_ = StructType::create(c, {i32_, ArrayType::get(i16_, kTrailMax)}, "aslc_trail");
  }

  void run() {
    emitPool();
    emitStorage();
    declareRuntime();
    tables_ = large();
    // External until the runtime is linked in, then internal (internalize).
    emitSelect();
    emitRun();
    emitPerceive();
    emitPower();
    emitFunctions();
    emitActions();
    emitProgram();
    emitExports();
  }

 private:
  // ------------------------------------------------------------ constants

  Constant* u16(std::uint64_t v) { return ConstantInt::get(i16_, v); }
  Constant* u8(std::uint64_t v) { return ConstantInt::get(i8_, v); }
  Constant* u32(std::uint64_t v) { return ConstantInt::get(i32_, v); }

  GlobalVariable* constant(const std::string& name, Constant* init) {
    return new GlobalVariable(mod_, init->getType(), true, GlobalValue::PrivateLinkage, init, m_.name + "." + name);
  }

  void emitPool() {
    std::vector<Constant*> cells;
    for (const Cell& c : m_.pool) {
      cells.push_back(ConstantStruct::get(cell_, {ConstantInt::get(i8_, c.tag), ConstantInt::get(i8_, c.arity), u16(c.size), u32(c.value)}));
    }
    if (cells.empty()) cells.push_back(Constant::getNullValue(cell_));
    poolType_ = ArrayType::get(cell_, cells.size());
    pool_ = constant("pool", ConstantArray::get(poolType_, cells));
  }

  Constant* patternPtr(const PatternRef& ref) {
    return ConstantExpr::getInBoundsGetElementPtr(poolType_, pool_, ArrayRef<Constant*>{u32(0), u32(ref.offset)});
  }

  Constant* stringArray(const std::string& name, const std::vector<std::string>& texts) {
    std::vector<Constant*> ptrs;
    for (std::size_t k = 0; k < texts.size(); ++k) {
      Constant* text = ConstantDataArray::getString(c_, texts[k]);
      ptrs.push_back(constant(name + "." + std::to_string(k), text));
    }
    if (ptrs.empty()) ptrs.push_back(ConstantPointerNull::get(ptr_));
    return constant(name, ConstantArray::get(ArrayType::get(ptr_, ptrs.size()), ptrs));
  }

  // ------------------------------------------------------------ storage

  // One zero-filled .bss object per structure, 4-byte aligned; the sizes
  // are StorageSizes, which the analysis reported.
  GlobalVariable* storage(const std::string& name, std::uint64_t bytes) {
    if (bytes == 0) return nullptr;
    auto* type = ArrayType::get(i32_, bytes / 4);
    auto* g = new GlobalVariable(mod_, type, false, GlobalValue::InternalLinkage, Constant::getNullValue(type),
                                 m_.name + "_" + name);
    g->setAlignment(Align(4));
    return g;
  }

  Constant* orNull(GlobalVariable* g) { return g ? static_cast<Constant*>(g) : ConstantPointerNull::get(ptr_); }

  void emitStorage() {
    StorageSizes sizes = storageSizes(m_);
    state_ = storage("state", sizes.state);
    events_ = storage("events", sizes.events);
    runQueue_ = storage("run_queue", sizes.runQueue);
    intentions_ = storage("intentions", sizes.intentions);
    solver_ = storage("solver", sizes.solver);
    wakeTimes_ = storage("wake_times", sizes.wakeTimes);
    for (std::size_t k = 0; k < m_.predicates.size(); ++k) {
      beliefStores_.push_back(storage("beliefs_" + std::to_string(k), sizes.beliefs[k]));
    }
  }

  // ------------------------------------------------------------ runtime

  Function* declare(const std::string& name, Type* result, std::vector<Type*> params) {
    auto* type = FunctionType::get(result, params, false);
    return cast<Function>(mod_.getOrInsertFunction(name, type).getCallee());
  }

  void declareRuntime() {
    Type* v = Type::getVoidTy(c_);
    rtInit_ = declare("aslc_rt_init", v, {ptr_});
    rtStep_ = declare("aslc_rt_step", i32_, {ptr_});
    rtStats_ = declare("aslc_rt_stats", v, {ptr_, ptr_});
    rtUnifyArgs_ = declare("aslc_rt_unify_args", i32_, {ptr_, ptr_, i32_, ptr_, ptr_, ptr_});
    rtUnifyAtomic_ = declare("aslc_rt_unify_atomic", i32_, {ptr_, ptr_, ptr_, ptr_, ptr_});
    rtUnifyEvent_ = declare("aslc_rt_unify_event", i32_, {ptr_, i32_, ptr_, i32_, ptr_, ptr_, ptr_});
    rtUndo_ = declare("aslc_rt_undo", v, {ptr_, ptr_, i32_});
    loopMark_ = declare(kLoopMarkFunction, v, {i32_});
    rtTest_ = declare("aslc_rt_test", i32_, {ptr_, ptr_, ptr_, ptr_});
    rtArgInt_ = declare("aslc_rt_arg_int", i32_, {ptr_, ptr_, ptr_, ptr_});
    rtArgFloat_ = declare("aslc_rt_arg_float", i32_, {ptr_, ptr_, ptr_, ptr_});
    rtArgText_ = declare("aslc_rt_arg_text", i32_, {ptr_, ptr_, ptr_, ptr_});
    rtPrint_ = declare("aslc_rt_print", v, {ptr_, ptr_, i32_, ptr_});
    rtBeliefMatch_ = declare("aslc_rt_belief_match", i32_, {ptr_, i32_, i32_, i32_, ptr_, i32_, ptr_, ptr_});
    rtAdd_ = declare("aslc_rt_add_belief", i32_, {ptr_, i32_, ptr_, i32_, ptr_, i32_});
    rtRemove_ = declare("aslc_rt_remove_belief", i32_, {ptr_, i32_, ptr_, i32_, ptr_, i32_});
    rtReplace_ = declare("aslc_rt_replace_belief", i32_, {ptr_, i32_, ptr_, i32_, ptr_, i32_});
    rtPercept_ = declare("aslc_rt_percept", v, {ptr_, i32_, i32_, ptr_});
    rtPostGoal_ = declare("aslc_rt_post_goal", i32_, {ptr_, i32_, ptr_, i32_, ptr_, i32_, i32_});
    rtPostGoal0_ = declare("aslc_rt_post_goal0", i32_, {ptr_, i32_, i32_, i32_});
    rtDropAll_ = declare("aslc_rt_drop_all", v, {ptr_, i32_, i32_});
    rtFramesOf_ = declare("aslc_rt_frames_of", i32_, {ptr_, i32_, i32_});
    rtPerceptFlip_ = declare("aslc_rt_percept_flip", v, {ptr_, i32_, i32_, i32_});
    rtFault_ = declare("aslc_rt_fault", v, {ptr_, i32_});
    rtSolverReset_ = declare("aslc_rt_solver_reset", v, {ptr_});
    rtSolverMark_ = declare("aslc_rt_solver_mark", i32_, {ptr_});
    rtSolverCut_ = declare("aslc_rt_solver_cut", v, {ptr_, i32_});
    rtRuleFirst_ = declare("aslc_rt_rule_first", i32_, {ptr_, ptr_, ptr_, ptr_});
    rtRuleNext_ = declare("aslc_rt_rule_next", i32_, {ptr_, ptr_, ptr_});
  }

  Type* cType(ValueType t) {
    switch (t) {
      case ValueType::Int: return i32_;
      case ValueType::Float: return Type::getFloatTy(c_);
      default: return ptr_;  // const char *
    }
  }

  // `bool NAME(args)`: C's bool comes back zero-extended.
  Function* interfaceFunction(const std::string& symbol, std::vector<Type*> params) {
    Function* f = declare(symbol, Type::getInt1Ty(c_), std::move(params));
    f->addRetAttr(Attribute::ZExt);
    f->addFnAttr(Attribute::NoUnwind);
    return f;
  }

  // ------------------------------------------------------------ functions

  Function* define(const std::string& name, Type* result, std::vector<Type*> params, bool exported = false) {
    auto* f = Function::Create(FunctionType::get(result, params, false),
                               exported ? GlobalValue::ExternalLinkage : GlobalValue::InternalLinkage, name, mod_);
    f->addFnAttr(Attribute::NoUnwind);  // no unwind tables: a bare-metal link needs none
    f->addFnAttr("frame-pointer", "none");
    return f;
  }

  BasicBlock* block(const char* name) { return BasicBlock::Create(c_, name, fn_); }

  // Per function: the program, the frame's variables and a trail.
  struct Scope {
    Value* program;
    Value* vars;
    Value* trail;
  };

  Value* trailCount(const Scope& s) { return b_.CreateStructGEP(trail_, s.trail, 0); }

  Value* makeTrail() {
    IRBuilder<>::InsertPointGuard guard(b_);
    b_.SetInsertPoint(&fn_->getEntryBlock(), fn_->getEntryBlock().begin());
    Value* trail = b_.CreateAlloca(trail_, nullptr, "trail");
    b_.CreateStore(u32(0), b_.CreateStructGEP(trail_, trail, 0));
    return trail;
  }

  Value* entryAlloca(Type* type, const char* name) {
    IRBuilder<>::InsertPointGuard guard(b_);
    b_.SetInsertPoint(&fn_->getEntryBlock(), fn_->getEntryBlock().begin());
    return b_.CreateAlloca(type, nullptr, name);
  }

  // A search for the first solution of `q`. Control enters at the returned
  // block's `entry`; a solution branches to `success`; when there is none
  // (left) it branches to `failure`. `retry` asks for the next solution:
  // it undoes this goal's bindings first.
  struct Goal {
    BasicBlock* entry;
    BasicBlock* retry;
  };

  Goal emitQuery(const Query& q, const Scope& s, BasicBlock* success, BasicBlock* failure) {
    Goal goal = emitGoal(q, s, success, failure);
    if (q.counts.empty()) return goal;
    // The goal's `.count(Q)` calls first, each time the search reaches it.
    BasicBlock* entry = block("counts");
    b_.SetInsertPoint(entry);
    for (const Query::Count& count : q.counts) emitCount(count, s, false);
    b_.CreateBr(goal.entry);
    return {entry, goal.retry};
  }

  Goal emitGoal(const Query& q, const Scope& s, BasicBlock* success, BasicBlock* failure) {
    switch (q.kind) {
      case Query::Kind::True: {
        BasicBlock* entry = block("true");
        BranchInst::Create(success, entry);
        return {entry, failure};
      }
      case Query::Kind::False: {
        BasicBlock* entry = block("false");
        BranchInst::Create(failure, entry);
        return {entry, failure};
      }
      case Query::Kind::And: {
        BasicBlock* second = block("and.rhs");
        Goal lhs = emitQuery(*q.lhs, s, second, failure);
        Goal rhs = emitQuery(*q.rhs, s, success, lhs.retry);
        BranchInst::Create(rhs.entry, second);
        return {lhs.entry, rhs.retry};
      }
      case Query::Kind::Or: {
        Value* inRight = entryAlloca(Type::getInt1Ty(c_), "or.right");
        BasicBlock* entry = block("or");
        BasicBlock* startRight = block("or.start_right");
        BasicBlock* retry = block("or.retry");
        Goal lhs = emitQuery(*q.lhs, s, success, startRight);
        Goal rhs = emitQuery(*q.rhs, s, success, failure);
        b_.SetInsertPoint(entry);
        b_.CreateStore(b_.getFalse(), inRight);
        b_.CreateBr(lhs.entry);
        b_.SetInsertPoint(startRight);
        b_.CreateStore(b_.getTrue(), inRight);
        b_.CreateBr(rhs.entry);
        b_.SetInsertPoint(retry);
        b_.CreateCondBr(b_.CreateLoad(Type::getInt1Ty(c_), inRight), rhs.retry, lhs.retry);
        return {entry, retry};
      }
      case Query::Kind::Not: {
        // Negation as failure: a solution of the operand is a failure; its
        // bindings are undone either way.
        // A rule call that found a solution leaves its choice points: cut them.
        Value* mark = entryAlloca(i32_, "not.mark");
        Value* solverMark = callsRule(*q.lhs) ? entryAlloca(i32_, "not.solver_mark") : nullptr;
        BasicBlock* entry = block("not");
        BasicBlock* found = block("not.found");
        Goal inner = emitQuery(*q.lhs, s, found, success);
        b_.SetInsertPoint(entry);
        b_.CreateStore(b_.CreateLoad(i32_, trailCount(s)), mark);
        if (solverMark) b_.CreateStore(b_.CreateCall(rtSolverMark_, {s.program}), solverMark);
        b_.CreateBr(inner.entry);
        b_.SetInsertPoint(found);
        b_.CreateCall(rtUndo_, {s.vars, s.trail, b_.CreateLoad(i32_, mark)});
        if (solverMark) b_.CreateCall(rtSolverCut_, {s.program, b_.CreateLoad(i32_, solverMark)});
        b_.CreateBr(failure);
        return {entry, failure};
      }
      case Query::Kind::Test: return emitCalledQuery("test", rtTest_, nullptr, q, s, success, failure);
      case Query::Kind::Belief: return emitBeliefQuery(q, s, success, failure);
      // The solver keeps the call's choice points for the retry.
      case Query::Kind::Rule: return emitCalledQuery("rule", rtRuleFirst_, rtRuleNext_, q, s, success, failure);
      case Query::Kind::Library: return emitLibraryQuery(q, s, success, failure);
      case Query::Kind::Collect: {
        // Holds once, with the result bound; a retry undoes that.
        Value* mark = entryAlloca(i32_, "collect.mark");
        BasicBlock* entry = block("collect");
        BasicBlock* retry = block("collect.retry");
        b_.SetInsertPoint(entry);
        b_.CreateStore(b_.CreateLoad(i32_, trailCount(s)), mark);
        Value* ok = emitBag(*q.library, *q.lhs, q.pattern, s, failure, false);
        b_.CreateCondBr(b_.CreateICmpNE(ok, u32(0)), success, failure);
        b_.SetInsertPoint(retry);
        b_.CreateCall(rtUndo_, {s.vars, s.trail, b_.CreateLoad(i32_, mark)});
        b_.CreateBr(failure);
        return {entry, retry};
      }
      case Query::Kind::Print: {  // prints, and holds once
        BasicBlock* entry = block("print");
        b_.SetInsertPoint(entry);
        b_.CreateCall(rtPrint_, {s.program, patternPtr(q.pattern), u32(q.pattern.count), s.vars});
        b_.CreateBr(success);
        return {entry, failure};
      }
    }
    return {failure, failure};
  }

  // A compiled internal action as a goal: `f(p, args, count, vars, trail)`
  // holds or fails. One that enumerates (CompiledAction::enumerates) is
  // called as f_next with its place in the enumeration, a word on this
  // function's stack: 0 for the first solution, and after one where the
  // next is looked for, or 0 when it was the last. A retry undoes the
  // solution's bindings and, while the word is not 0, asks for the next one:
  // at most as many times as the analysis found solutions.
  Goal emitLibraryQuery(const Query& q, const Scope& s, BasicBlock* success, BasicBlock* failure) {
    const CompiledAction& action = *q.library;
    Value* mark = entryAlloca(i32_, "action.mark");
    Value* state = action.enumerates ? entryAlloca(i32_, "action.state") : nullptr;
    BasicBlock* entry = block("action");
    BasicBlock* retry = block("action.retry");
    std::string name(action.runtime);
    std::vector<Type*> params{ptr_, ptr_, i32_, ptr_, ptr_};
    if (state) params.push_back(ptr_);
    Function* f = declare(state ? name + "_next" : name, i32_, params);
    auto call = [&]() {
      std::vector<Value*> args{s.program, patternPtr(q.pattern), u32(q.pattern.count), s.vars, s.trail};
      if (state) args.push_back(state);
      Value* ok = b_.CreateCall(f, args);
      b_.CreateCondBr(b_.CreateICmpNE(ok, u32(0)), success, failure);
    };
    b_.SetInsertPoint(entry);
    b_.CreateStore(b_.CreateLoad(i32_, trailCount(s)), mark);
    if (state) b_.CreateStore(u32(0), state);
    call();
    b_.SetInsertPoint(retry);
    b_.CreateCall(rtUndo_, {s.vars, s.trail, b_.CreateLoad(i32_, mark)});
    if (!state) {
      b_.CreateBr(failure);
      return {entry, retry};
    }
    BasicBlock* more = block("action.more");
    b_.CreateCondBr(b_.CreateICmpNE(b_.CreateLoad(i32_, state), u32(0)), more, failure);
    b_.SetInsertPoint(more);
    b_.CreateCall(loopMark_, {u32(kLoopConstantMark + q.solutions)});
    call();
    return {entry, retry};
  }

  // A query the runtime answers: `first` finds a solution; a retry undoes
  // the bindings made since and asks `next` for another (none without it).
  Goal emitCalledQuery(const char* name, Function* first, Function* next, const Query& q, const Scope& s,
                       BasicBlock* success, BasicBlock* failure) {
    Value* mark = entryAlloca(i32_, "query.mark");
    BasicBlock* entry = block(name);
    BasicBlock* retry = block("query.retry");
    b_.SetInsertPoint(entry);
    b_.CreateStore(b_.CreateLoad(i32_, trailCount(s)), mark);
    Value* ok = b_.CreateCall(first, {s.program, patternPtr(q.pattern), s.vars, s.trail});
    b_.CreateCondBr(b_.CreateICmpNE(ok, u32(0)), success, failure);
    b_.SetInsertPoint(retry);
    b_.CreateCall(rtUndo_, {s.vars, s.trail, b_.CreateLoad(i32_, mark)});
    if (!next) {
      b_.CreateBr(failure);
      return {entry, retry};
    }
    // Each retry asks for one more solution: at most as many as a rule call has.
    b_.CreateCall(loopMark_, {u32(kLoopRuleSolutionsMark)});
    ok = b_.CreateCall(next, {s.program, s.vars, s.trail});
    b_.CreateCondBr(b_.CreateICmpNE(ok, u32(0)), success, failure);
    return {entry, retry};
  }

  static bool callsRule(const Query& q) {
    return q.kind == Query::Kind::Rule || (q.lhs && callsRule(*q.lhs)) || (q.rhs && callsRule(*q.rhs)) ||
           std::any_of(q.counts.begin(), q.counts.end(), [](const Query::Count& c) { return callsRule(*c.query); });
  }

  // A query that calls rules starts with an empty solver: a query before it
  // may have left choice points.
  void resetSolver(Value* program) {
    if (solver_) b_.CreateCall(rtSolverReset_, {program});
  }

  Goal emitBeliefQuery(const Query& q, const Scope& s, BasicBlock* success, BasicBlock* failure) {
    BasicBlock* entry = block("belief");
    Value* count = nullptr;
    if (q.pattern.count == 0) {  // a proposition: held or not
      b_.SetInsertPoint(entry);
      count = heldCount(q.predicate);
      b_.CreateCondBr(b_.CreateICmpNE(count, u32(0)), success, failure);
      return {entry, failure};
    }
    // Beliefs newest first; each one that unifies is a solution, and with
    // annotations to match each way it unifies is one (Jason's order).
    bool annotated = q.pattern.count > m_.predicates[q.predicate].signature.arity;
    Value* index = entryAlloca(i32_, "belief.index");
    Value* way = annotated ? entryAlloca(i32_, "belief.way") : nullptr;
    Value* mark = entryAlloca(i32_, "belief.mark");
    BasicBlock* test = block("belief.test");
    BasicBlock* match = block("belief.match");
    BasicBlock* next = block("belief.next");
    BasicBlock* retry = block("belief.retry");
    b_.SetInsertPoint(entry);
    b_.CreateStore(u32(0), index);
    if (way) b_.CreateStore(u32(0), way);
    b_.CreateStore(b_.CreateLoad(i32_, trailCount(s)), mark);
    b_.CreateBr(test);
    b_.SetInsertPoint(test);
    Value* i = b_.CreateLoad(i32_, index);
    count = heldCount(q.predicate);
    b_.CreateCondBr(b_.CreateICmpULT(i, count), match, failure);
    b_.SetInsertPoint(match);
    Value* nth = way ? static_cast<Value*>(b_.CreateLoad(i32_, way)) : u32(0);
    Value* ok = b_.CreateCall(rtBeliefMatch_, {s.program, u32(q.predicate), b_.CreateLoad(i32_, index), nth,
                                               patternPtr(q.pattern), u32(q.pattern.count), s.vars, s.trail});
    b_.CreateCondBr(b_.CreateICmpNE(ok, u32(0)), success, next);
    b_.SetInsertPoint(retry);
    b_.CreateCall(rtUndo_, {s.vars, s.trail, b_.CreateLoad(i32_, mark)});
    if (way) {  // the same belief's next way: as many as its subset search finds
      b_.CreateCall(loopMark_, {u32(kLoopSubsetCallsMark)});
      b_.CreateStore(b_.CreateAdd(b_.CreateLoad(i32_, way), u32(1)), way);
      b_.CreateBr(match);
    } else {
      b_.CreateBr(next);
    }
    b_.SetInsertPoint(next);
    // Each round takes the next belief: at most the predicate's capacity.
    b_.CreateCall(loopMark_, {u32(kLoopConstantMark + m_.predicates[q.predicate].capacity)});
    b_.CreateStore(b_.CreateAdd(b_.CreateLoad(i32_, index), u32(1)), index);
    if (way) b_.CreateStore(u32(0), way);
    b_.CreateBr(test);
    return {entry, retry};
  }

  // How many beliefs of predicate k are held: a load from its store (a
  // predicate without storage is never held).
  Value* heldCount(std::uint32_t k) {
    if (!beliefStores_[k]) return u32(0);
    return b_.CreateLoad(i32_, beliefStores_[k], "held");
  }

  Value* varsOf(Value* frame) { return b_.CreateConstInBoundsGEP1_32(i8_, frame, 8, "vars"); }

  void clearVars(Value* vars) {
    if (m_.frameCells) b_.CreateMemSet(vars, ConstantInt::get(i8_, 0), 8 * m_.frameCells, MaybeAlign(4));
  }

  // int32_t select(program, trigger, args, frame): the first applicable
  // plan in source order, its frame's variables bound.
  // A large agent's select and run are split into parts of about this many
  // plans or steps, each a function of its own that the exported function
  // calls: LLVM's CFG simplification and the Thumb backend's constant
  // islands take time that grows faster than a function's size, and one
  // function for 10,000 plans took minutes. An agent that fits one part
  // keeps the single function it always had.
  static constexpr std::size_t kPartSize = 512;

  // A part of the select or run function: internal, never inlined back.
  Function* definePart(const char* base, std::size_t index, Type* result, std::vector<Type*> params) {
    Function* f = define(std::string(base) + ".part" + std::to_string(index), result, std::move(params));
    f->addFnAttr(Attribute::NoInline);
    return f;
  }

  // `ret part(args of fn_)` in a block of its own.
  BasicBlock* callPart(Function* part) {
    BasicBlock* call = block("part");
    b_.SetInsertPoint(call);
    std::vector<Value*> args;
    for (Argument& a : fn_->args()) args.push_back(&a);
    CallInst* result = b_.CreateCall(part, args);
    result->setTailCall();
    b_.CreateRet(result);
    return call;
  }

  // Whether the agent's select or run would take more than one part: then
  // the steps and plans that need no code of their own go to tables the
  // runtime reads (rt.h, runtime/src/table.c), since LLVM spends time on
  // every instruction (a 10,000-step agent took seconds). A smaller agent
  // keeps the code it always had.
  bool large() const {
    std::size_t steps = 0;
    for (const PlanModel& p : m_.plans) steps += std::max<std::size_t>(p.steps.size(), 1);
    return steps > kPartSize || m_.plans.size() > kPartSize;
  }

  // A trigger the select table handles: its plans have no contexts.
  bool tableTrigger(const TriggerModel& t) const {
    if (!tables_ || t.plans.empty()) return false;
    return std::none_of(t.plans.begin(), t.plans.end(), [&](std::uint16_t k) { return m_.plans[k].context != nullptr; });
  }

  // A `u32 starts[n + 1]` table and its element table, `rows(k)` adding
  // the entries of item k.
  template <class Rows>
  std::pair<Constant*, Constant*> rangeTable(const char* name, StructType* type, std::size_t n, Rows rows) {
    std::vector<std::uint32_t> starts;
    std::vector<Constant*> items;
    for (std::size_t k = 0; k < n; ++k) {
      starts.push_back(static_cast<std::uint32_t>(items.size()));
      rows(k, items);
    }
    starts.push_back(static_cast<std::uint32_t>(items.size()));
    Constant* table = items.empty() ? static_cast<Constant*>(ConstantPointerNull::get(ptr_))
                                    : constant(name, ConstantArray::get(ArrayType::get(type, items.size()), items));
    return {constant(std::string(name) + ".starts", ConstantDataArray::get(c_, starts)), table};
  }

  // int32_t select(program, trigger, args, frame): the first applicable plan.
  Function* emitSelect() {
    std::vector<Type*> params{ptr_, i32_, ptr_, ptr_};
    // Parts of whole triggers, of about kPartSize plans each.
    std::vector<std::pair<std::size_t, std::size_t>> parts;  // [first, last) triggers
    std::size_t plans = 0;
    for (std::size_t t = 0; t < m_.triggers.size(); ++t) {
      if (tableTrigger(m_.triggers[t])) continue;
      if (parts.empty() || plans >= kPartSize) {
        parts.push_back({t, t});
        plans = 0;
      }
      parts.back().second = t + 1;
      plans += m_.triggers[t].plans.size();
    }
    if (!tables_ && parts.size() <= 1) {
      fn_ = define("aslc_agent_select", i32_, params, true);
      emitSelectBody(0, m_.triggers.size());
      return fn_;
    }
    std::vector<Function*> bodies;
    for (std::size_t k = 0; k < parts.size(); ++k) {
      fn_ = definePart("aslc_agent_select", k, i32_, params);
      emitSelectBody(parts[k].first, parts[k].second);
      bodies.push_back(fn_);
    }
    fn_ = define("aslc_agent_select", i32_, params, true);
    BasicBlock* entry = block("entry");
    BasicBlock* noRelevant = block("no_relevant_plan");
    b_.SetInsertPoint(noRelevant);
    b_.CreateRet(ConstantInt::getSigned(i32_, -1));
    Value* trigger = fn_->getArg(1);
    BasicBlock* test = entry;
    if (tables_) {
      // The table first; the triggers it does not list go to the parts.
      auto* rowTy = StructType::create(c_, {i16_, i16_}, "aslc_table_plan");
      auto [starts, table] = rangeTable("select_table", rowTy, m_.triggers.size(), [&](std::size_t t, std::vector<Constant*>& rows) {
        if (!tableTrigger(m_.triggers[t])) return;
        for (std::uint16_t k : m_.triggers[t].plans) {
          const PlanModel& plan = m_.plans[k];
          rows.push_back(ConstantStruct::get(rowTy, {u16(k), u16(plan.annotatedPredicate ? *plan.annotatedPredicate : kNone)}));
        }
      });
      Function* select = declare("aslc_rt_select_table", i32_, {ptr_, ptr_, ptr_, i32_, ptr_, ptr_});
      test = block("compiled");
      BasicBlock* listed = block("listed");
      b_.SetInsertPoint(entry);
      Value* chosen = b_.CreateCall(select, {fn_->getArg(0), table, starts, trigger, fn_->getArg(2), fn_->getArg(3)});
      b_.CreateCondBr(b_.CreateICmpEQ(chosen, ConstantInt::getSigned(i32_, kTableNotListed)), test, listed);
      b_.SetInsertPoint(listed);
      b_.CreateRet(chosen);
      if (parts.empty()) {
        b_.SetInsertPoint(test);
        b_.CreateBr(noRelevant);
      }
    }
    // The parts are ranges of triggers: compare with each part's end.
    for (std::size_t k = 0; k < parts.size(); ++k) {
      BasicBlock* next = k + 1 < parts.size() ? block("next_part") : noRelevant;
      BasicBlock* call = callPart(bodies[k]);
      b_.SetInsertPoint(test);
      b_.CreateCondBr(b_.CreateICmpULT(trigger, u32(parts[k].second)), call, next);
      test = next;
    }
    return fn_;
  }

  // The body of select for triggers [first, last), in fn_.
  void emitSelectBody(std::size_t first, std::size_t last) {
    Value* program = fn_->getArg(0);
    Value* args = fn_->getArg(2);
    Value* frame = fn_->getArg(3);
    BasicBlock* entry = block("entry");
    BasicBlock* noRelevant = block("no_relevant_plan");
    BasicBlock* noApplicable = block("no_applicable_plan");
    b_.SetInsertPoint(noRelevant);
    b_.CreateRet(ConstantInt::getSigned(i32_, -1));
    b_.SetInsertPoint(noApplicable);
    b_.CreateRet(ConstantInt::getSigned(i32_, -2));
    b_.SetInsertPoint(entry);
    Value* vars = varsOf(frame);
    Scope s{program, vars, makeTrail()};
    resetSolver(program);
    SwitchInst* sw = b_.CreateSwitch(fn_->getArg(1), noRelevant);
    for (std::size_t t = first; t < last; ++t) {
      const TriggerModel& trigger = m_.triggers[t];
      if (trigger.plans.empty() || tableTrigger(trigger)) continue;
      BasicBlock* next = noApplicable;
      // Built last plan first, so each knows where to go when it does not apply.
      for (auto it = trigger.plans.rbegin(); it != trigger.plans.rend(); ++it) {
        const PlanModel& plan = m_.plans[*it];
        BasicBlock* tryPlan = block("try_plan");
        BasicBlock* chosen = block("chosen");
        b_.SetInsertPoint(chosen);
        b_.CreateRet(u32(*it));
        Goal goal = plan.context ? emitQuery(*plan.context, s, chosen, next) : Goal{chosen, next};
        b_.SetInsertPoint(tryPlan);
        clearVars(vars);
        b_.CreateStore(u32(0), trailCount(s));
        if (plan.triggerArgs.count) {
          // A trigger's annotations are a subset of the event's.
          Value* ok = plan.annotatedPredicate
                          ? b_.CreateCall(rtUnifyEvent_, {program, u32(*plan.annotatedPredicate), patternPtr(plan.triggerArgs),
                                                          u32(plan.triggerArgs.count), args, vars, s.trail})
                          : b_.CreateCall(rtUnifyArgs_, {program, patternPtr(plan.triggerArgs), u32(plan.triggerArgs.count),
                                                         args, vars, s.trail});
          b_.CreateCondBr(b_.CreateICmpNE(ok, u32(0)), goal.entry, next);
        } else {
          b_.CreateBr(goal.entry);
        }
        next = tryPlan;
      }
      sw->addCase(cast<ConstantInt>(u32(t)), next);
    }
  }

  // Steps [begin, end) of one plan: a piece of the run function.
  struct StepRange {
    std::size_t plan, begin, end;
  };

  // How the table runs a step: kCompiled for one that needs code (or
  // without tables).
  TableOp tableOp(const StepModel& step) const {
    if (!tables_ || !step.counts.empty()) return kCompiled;
    switch (step.kind) {
      case StepKind::Print: return kPrint;
      case StepKind::Fail: return kFailStep;
      case StepKind::Halt: return kHaltStep;
      case StepKind::Constraint: return kConstraint;
      case StepKind::Achieve: return step.depthLimit != 0 ? kCompiled : kAchieve;  // the table has no depth check
      case StepKind::AchieveAsync: return kAchieveAsync;
      case StepKind::AddBelief: return kAddBeliefStep;
      case StepKind::RemoveBelief: return kRemoveBeliefStep;
      case StepKind::ReplaceBelief: return kReplaceBeliefStep;
      case StepKind::Branch:
        // A test of one relation, as each `elif` is; others search.
        if (step.loop || !step.resetVars.empty() || step.query->kind != Query::Kind::Test) return kCompiled;
        return kBranchStep;
      case StepKind::Jump: return kNoStep;
      default: return kCompiled;
    }
  }

  bool compiledSteps(const PlanModel& plan) const {
    if (!tables_) return true;
    return std::any_of(plan.steps.begin(), plan.steps.end(), [&](const StepModel& s) { return tableOp(s) == kCompiled; });
  }

  // The step table and where each plan's steps start in it (rt.h, aslc_table_step).
  std::pair<Constant*, Constant*> stepTable() {
    auto* rowTy = StructType::create(c_, {i8_, i8_, i16_, i16_, i16_, i16_, i16_, i32_}, "aslc_table_step");
    return rangeTable("step_table", rowTy, m_.plans.size(), [&](std::size_t k, std::vector<Constant*>& rows) {
      for (const StepModel& step : m_.plans[k].steps) {
        TableOp op = tableOp(step);
        bool branch = op == kBranchStep, goal = op == kAchieve || op == kAchieveAsync;
        bool belief = op == kAddBeliefStep || op == kRemoveBeliefStep || op == kReplaceBeliefStep;
        PatternRef args = branch ? step.query->pattern : step.args;
        std::uint32_t site = goal && step.site != kNone ? step.site + 1u : 0;
        rows.push_back(ConstantStruct::get(
            rowTy, {u8(op), u8(op == kAchieve && step.tailCall), u16(branch ? step.onTrue : step.next), u16(step.onFalse),
                    u16(goal || belief ? step.id : 0), u16(site), u16(args.count), u32(args.offset)}));
      }
    });
  }

  // uint32_t run(program, intention, frame): one step of the frame's plan.
  Function* emitRun() {
    std::vector<Type*> params{ptr_, i32_, ptr_};
    // Parts of about kPartSize steps; a longer plan is cut between steps.
    std::vector<std::vector<StepRange>> parts(1);
    std::size_t steps = 0;
    for (std::size_t k = 0; k < m_.plans.size(); ++k) {
      if (!compiledSteps(m_.plans[k])) continue;  // all in the table
      std::size_t size = m_.plans[k].steps.size();
      std::size_t begin = 0;
      do {
        if (steps >= kPartSize) {
          parts.emplace_back();
          steps = 0;
        }
        std::size_t end = std::min(size, begin + (kPartSize - steps));
        parts.back().push_back({k, begin, end});
        steps += std::max<std::size_t>(end - begin, 1);  // an empty plan costs a case too
        begin = end;
      } while (begin < size);
    }
    if (!tables_ && parts.size() <= 1) {
      fn_ = define("aslc_agent_run", i32_, params, true);
      emitRunBody(parts.front());
      return fn_;
    }
    if (parts.front().empty()) parts.clear();  // no step needs code
    std::vector<Function*> bodies;
    for (std::size_t k = 0; k < parts.size(); ++k) {
      fn_ = definePart("aslc_agent_run", k, i32_, params);
      emitRunBody(parts[k]);
      bodies.push_back(fn_);
    }
    fn_ = define("aslc_agent_run", i32_, params, true);
    BasicBlock* entry = block("entry");
    BasicBlock* bad = block("bad_frame");
    b_.SetInsertPoint(bad);
    b_.CreateRet(u32(kStop));
    std::vector<BasicBlock*> calls;
    for (Function* body : bodies) calls.push_back(callPart(body));
    // Each plan goes to its part; a plan cut into several, by its pc.
    std::vector<std::vector<std::pair<std::size_t, std::size_t>>> pieces(m_.plans.size());  // (end pc, part)
    for (std::size_t k = 0; k < parts.size(); ++k) {
      for (const StepRange& r : parts[k]) pieces[r.plan].push_back({r.end, k});
    }
    Value* frame = fn_->getArg(2);
    BasicBlock* dispatch = entry;
    if (tables_) {
      // The table first; a step it does not run goes to the parts.
      auto [starts, table] = stepTable();
      Function* run = declare("aslc_rt_run_table", i32_, {ptr_, ptr_, ptr_, i32_, ptr_});
      dispatch = block("compiled");
      BasicBlock* done = block("done");
      b_.SetInsertPoint(entry);
      Value* outcome = b_.CreateCall(run, {fn_->getArg(0), table, starts, fn_->getArg(1), frame});
      b_.CreateCondBr(b_.CreateICmpEQ(outcome, u32(kTableCompiled)), dispatch, done);
      b_.SetInsertPoint(done);
      b_.CreateRet(outcome);
    }
    b_.SetInsertPoint(dispatch);
    Value* planId = b_.CreateZExt(b_.CreateLoad(i16_, frame), i32_);
    SwitchInst* plans = b_.CreateSwitch(planId, bad);
    for (std::size_t k = 0; k < m_.plans.size(); ++k) {
      if (pieces[k].empty()) continue;  // its steps are all in the table
      if (pieces[k].size() == 1) {
        plans->addCase(cast<ConstantInt>(u32(k)), calls[pieces[k].front().second]);
        continue;
      }
      BasicBlock* test = block("cut_plan");
      plans->addCase(cast<ConstantInt>(u32(k)), test);
      b_.SetInsertPoint(test);
      Value* pc = b_.CreateZExt(b_.CreateLoad(i16_, b_.CreateConstInBoundsGEP1_32(i8_, frame, 2, "pc")), i32_);
      for (std::size_t j = 0; j < pieces[k].size(); ++j) {
        BasicBlock* next = j + 1 < pieces[k].size() ? block("next_piece") : bad;
        b_.CreateCondBr(b_.CreateICmpULT(pc, u32(pieces[k][j].first)), calls[pieces[k][j].second], next);
        b_.SetInsertPoint(next);
      }
    }
    return fn_;
  }

  // The body of run for the plans' step ranges `ranges`, in fn_.
  void emitRunBody(const std::vector<StepRange>& ranges) {
    Value* program = fn_->getArg(0);
    Value* intention = fn_->getArg(1);
    Value* frame = fn_->getArg(2);
    BasicBlock* entry = block("entry");
    BasicBlock* bad = block("bad_frame");
    b_.SetInsertPoint(bad);
    b_.CreateRet(u32(kStop));
    b_.SetInsertPoint(entry);
    Scope s{program, varsOf(frame), makeTrail()};
    Value* pcPtr = b_.CreateConstInBoundsGEP1_32(i8_, frame, 2, "pc");
    sitePtr_ = b_.CreateConstInBoundsGEP1_32(i8_, frame, 6, "site");
    Value* planId = b_.CreateZExt(b_.CreateLoad(i16_, frame), i32_);
    SwitchInst* plans = b_.CreateSwitch(planId, bad);
    for (const StepRange& r : ranges) {
      const PlanModel& plan = m_.plans[r.plan];
      BasicBlock* planBlock = block("plan");
      plans->addCase(cast<ConstantInt>(u32(r.plan)), planBlock);
      b_.SetInsertPoint(planBlock);
      Value* pc = b_.CreateZExt(b_.CreateLoad(i16_, pcPtr), i32_);
      SwitchInst* steps = b_.CreateSwitch(pc, bad);
      for (std::size_t pcValue = r.begin; pcValue < r.end; ++pcValue) {
        const StepModel& step = plan.steps[pcValue];
        if (step.kind == StepKind::Jump || tableOp(step) != kCompiled) continue;  // never a current step, or in the table
        BasicBlock* stepBlock = block("step");
        steps->addCase(cast<ConstantInt>(u32(pcValue)), stepBlock);
        b_.SetInsertPoint(stepBlock);
        emitStep(step, s, intention, pcPtr);
      }
    }
  }

  void setPc(Value* pcPtr, std::uint16_t pc) { b_.CreateStore(u16(pc), pcPtr); }

  // `!g` and `?g` posted to the goal's plans: the frame waits at its site, if
  // the goal may bind its variables (runtime/src/cycle.c hands them back).
  // Returns the outcome of posting.
  Value* postGoal(const StepModel& step, const Scope& s, Value* owner, Value* tail) {
    if (step.site != kNone) b_.CreateStore(u16(step.site + 1u), sitePtr_);
    if (step.args.count == 0) return b_.CreateCall(rtPostGoal0_, {s.program, u32(step.id), owner, tail});
    return b_.CreateCall(rtPostGoal_, {s.program, u32(step.id), patternPtr(step.args), u32(step.args.count), s.vars, owner, tail});
  }

  // The formula fails (the step returns FAIL) unless `ok`, a runtime
  // primitive's result, is non-zero; code after this runs when it is.
  void failUnless(Value* ok) {
    BasicBlock* holds = block("holds");
    BasicBlock* fails = block("fails");
    if (ok->getType() != Type::getInt1Ty(c_)) ok = b_.CreateICmpNE(ok, u32(0));
    b_.CreateCondBr(ok, holds, fails);
    b_.SetInsertPoint(fails);
    b_.CreateRet(u32(kFail));
    b_.SetInsertPoint(holds);
  }

  void retOutcome(Value* pcPtr, std::uint16_t pc, Outcome outcome) {
    setPc(pcPtr, pc);
    b_.CreateRet(u32(outcome));
  }

  void emitStep(const StepModel& step, const Scope& s, Value* intention, Value* pcPtr) {
    Value* p = s.program;
    for (const Query::Count& count : step.counts) emitCount(count, s, true);
    switch (step.kind) {
      case StepKind::Print:
        b_.CreateCall(rtPrint_, {p, patternPtr(step.args), u32(step.args.count), s.vars});
        return retOutcome(pcPtr, step.next, kContinue);
      case StepKind::Fail: b_.CreateRet(u32(kFail)); return;
      case StepKind::Halt: b_.CreateRet(u32(kHalt)); return;
      case StepKind::Drop:
        b_.CreateCall(rtDropAll_, {p, intention, u32(step.id)});
        return retOutcome(pcPtr, step.next, kContinue);
      case StepKind::Constraint: {
        b_.CreateStore(u32(0), trailCount(s));
        failUnless(b_.CreateCall(rtTest_, {p, patternPtr(step.args), s.vars, s.trail}));
        return retOutcome(pcPtr, step.next, kContinue);
      }
      case StepKind::Library: {
        if (step.query) return emitCollect(step, s, pcPtr);
        if (step.library->suspends && step.id != kNone) {
          // .wait for an event: uint32_t f(p, trigger, args, count, vars, intention), an outcome.
          Function* f = declare("aslc_rt_ia_wait_event", i32_, {ptr_, i32_, ptr_, i32_, ptr_, i32_});
          setPc(pcPtr, step.next);
          b_.CreateRet(b_.CreateCall(f, {p, u32(step.id), patternPtr(step.args), u32(step.args.count), s.vars, intention}));
          return;
        }
        if (step.library->suspends) {
          // uint32_t f(p, args, count, vars, intention): an outcome; the intention goes on after it.
          Function* f = declare(std::string(step.library->runtime), i32_, {ptr_, ptr_, i32_, ptr_, i32_});
          setPc(pcPtr, step.next);
          b_.CreateRet(b_.CreateCall(f, {p, patternPtr(step.args), u32(step.args.count), s.vars, intention}));
          return;
        }
        // uint32_t f(p, args, count, vars, trail): 1 if it held (its outputs bound), else 0.
        Function* f = declare(std::string(step.library->runtime), i32_, {ptr_, ptr_, i32_, ptr_, ptr_});
        b_.CreateStore(u32(0), trailCount(s));
        failUnless(b_.CreateCall(f, {p, patternPtr(step.args), u32(step.args.count), s.vars, s.trail}));
        return retOutcome(pcPtr, step.next, kContinue);
      }
      case StepKind::Action: return emitAction(step, s, pcPtr);
      case StepKind::Achieve:
      case StepKind::AchieveAsync: {
        if (step.depthLimit != 0) {
          Value* held = b_.CreateCall(rtFramesOf_, {p, intention, u32(step.id)});
          failUnless(b_.CreateICmpULT(held, u32(step.depthLimit)));
        }
        setPc(pcPtr, step.next);
        bool waits = step.kind == StepKind::Achieve;
        Value* owner = waits ? intention : u32(kNone);
        b_.CreateRet(postGoal(step, s, owner, u32(waits && step.tailCall)));
        return;
      }
      case StepKind::AddBelief:
      case StepKind::RemoveBelief:
      case StepKind::ReplaceBelief: {
        setPc(pcPtr, step.next);
        Function* f = step.kind == StepKind::AddBelief ? rtAdd_ : step.kind == StepKind::RemoveBelief ? rtRemove_ : rtReplace_;
        b_.CreateRet(b_.CreateCall(f, {p, u32(step.id), patternPtr(step.args), u32(step.args.count), s.vars, intention}));
        return;
      }
      case StepKind::Abolish: {
        // The intention goes on: the removals' events are external.
        setPc(pcPtr, step.next);
        Function* abolish = declare("aslc_rt_abolish", i32_, {ptr_, i32_, ptr_, i32_, ptr_});
        b_.CreateRet(b_.CreateCall(abolish, {p, u32(step.id), patternPtr(step.args), u32(step.args.count), s.vars}));
        return;
      }
      case StepKind::Test:
      case StepKind::Branch: {
        if (step.loop) return emitFor(step, *step.loop, s, pcPtr);
        BasicBlock* yes = block("yes");
        BasicBlock* no = block("no");
        BasicBlock* here = b_.GetInsertBlock();
        Goal goal = emitQuery(*step.query, s, yes, no);
        b_.SetInsertPoint(here);
        b_.CreateStore(u32(0), trailCount(s));
        if (callsRule(*step.query)) resetSolver(p);
        for (std::uint32_t slot : step.resetVars) {
          b_.CreateStore(ConstantInt::get(i8_, kFree), b_.CreateConstInBoundsGEP1_32(i8_, s.vars, 8 * slot));
        }
        b_.CreateBr(goal.entry);
        b_.SetInsertPoint(yes);
        retOutcome(pcPtr, step.kind == StepKind::Branch ? step.onTrue : step.next, kContinue);
        b_.SetInsertPoint(no);
        if (step.kind == StepKind::Branch) return retOutcome(pcPtr, step.onFalse, kContinue);
        if (step.id == kNone) {
          b_.CreateRet(u32(kFail));
          return;
        }
        // Unanswered: the +?g plans answer it on this intention, which waits.
        setPc(pcPtr, step.next);
        b_.CreateRet(postGoal(step, s, intention, u32(0)));
        return;
      }
      case StepKind::Jump: return;
    }
  }

  void unbind(const Scope& s, const std::vector<std::uint32_t>& slots) {
    for (std::uint32_t slot : slots) {
      b_.CreateStore(ConstantInt::get(i8_, kFree), b_.CreateConstInBoundsGEP1_32(i8_, s.vars, 8 * slot));
    }
  }

  Value* cellAt(const Scope& s, Value* index) { return b_.CreateInBoundsGEP(cell_, s.vars, index); }

  // A `for` head. Before the loop starts it finds every solution of the
  // query and keeps them (Jason's semantics: later belief changes do not
  // change the iterations); each time, it binds the next one and enters the
  // body, or, with none left, leaves the loop and forgets them.
  void emitFor(const StepModel& step, const LoopModel& loop, const Scope& s, Value* pcPtr) {
    Value* p = s.program;
    Value* state = b_.CreateConstInBoundsGEP1_32(cell_, s.vars, loop.offset, "for.state");
    Value* nextPtr = state;  // the next solution + 1; 0: not started
    Value* countPtr = b_.CreateConstInBoundsGEP1_32(i32_, state, 1, "for.count");
    BasicBlock* collect = block("for.collect");
    BasicBlock* collected = block("for.collected");
    BasicBlock* iterate = block("for.iterate");
    b_.CreateCondBr(b_.CreateICmpNE(b_.CreateLoad(i32_, nextPtr), u32(0)), iterate, collect);

    // A solution: each stored variable's room, one after another.
    auto keep = [&](Value* base, bool toSolution) {
      std::uint32_t at = 0;
      for (const LoopModel::Stored& v : loop.stored) {
        Value* solution = cellAt(s, b_.CreateAdd(base, u32(at)));
        Value* variable = cellAt(s, u32(v.offset));
        b_.CreateMemCpy(toSolution ? solution : variable, MaybeAlign(4), toSolution ? variable : solution, MaybeAlign(4), 8 * v.cells);
        at += v.cells;
      }
    };
    b_.SetInsertPoint(collect);
    b_.CreateStore(u32(0), countPtr);
    emitAllSolutions(*step.query, s, step.resetVars, collected, [&] {
      Value* count = b_.CreateLoad(i32_, countPtr);
      BasicBlock* room = block("for.room");
      BasicBlock* full = block("for.full");
      b_.CreateCondBr(b_.CreateICmpULT(count, u32(loop.capacity)), room, full);
      b_.SetInsertPoint(full);
      b_.CreateCall(rtFault_, {p, u32(kFaultTermTooLarge)});
      b_.CreateRet(u32(kStop));
      b_.SetInsertPoint(room);
      keep(b_.CreateAdd(u32(loop.offset + 1), b_.CreateMul(count, u32(loop.solutionCells))), true);
      b_.CreateStore(b_.CreateAdd(count, u32(1)), countPtr);
    });

    b_.SetInsertPoint(collected);
    b_.CreateStore(u32(1), nextPtr);
    b_.CreateBr(iterate);

    b_.SetInsertPoint(iterate);
    Value* index = b_.CreateSub(b_.CreateLoad(i32_, nextPtr), u32(1));
    unbind(s, step.resetVars);
    BasicBlock* more = block("for.more");
    BasicBlock* done = block("for.done");
    b_.CreateCondBr(b_.CreateICmpULT(index, b_.CreateLoad(i32_, countPtr)), more, done);
    b_.SetInsertPoint(more);
    keep(b_.CreateAdd(u32(loop.offset + 1), b_.CreateMul(index, u32(loop.solutionCells))), false);
    b_.CreateStore(b_.CreateAdd(index, u32(2)), nextPtr);
    retOutcome(pcPtr, step.onTrue, kContinue);
    b_.SetInsertPoint(done);
    b_.CreateStore(u32(0), nextPtr);
    retOutcome(pcPtr, step.onFalse, kContinue);
  }

  // Every solution of `q`, for a formula that takes them all (a `for`
  // head, .findall): from the current block, `each` emits what a solution
  // does, under its bindings; the search then retries, and goes to `done`
  // (the query's bindings undone) when no solution is left. A search of
  // its own (`fresh`) starts with an empty trail and solver and `unbound`
  // unbound; one inside a query keeps the bindings and choice points of
  // the goals before it (it leaves none of its own: it runs to its end).
  template <class Each>
  void emitAllSolutions(const Query& q, const Scope& s, const std::vector<std::uint32_t>& unbound, BasicBlock* done,
                        Each&& each, bool fresh = true) {
    BasicBlock* here = b_.GetInsertBlock();
    BasicBlock* found = block("all.found");
    Goal goal = emitQuery(q, s, found, done);
    b_.SetInsertPoint(here);
    if (fresh) {
      b_.CreateStore(u32(0), trailCount(s));
      if (callsRule(q)) resetSolver(s.program);
      unbind(s, unbound);
    }
    b_.CreateBr(goal.entry);
    b_.SetInsertPoint(found);
    each();
    b_.CreateBr(goal.retry);
  }

  // .findall, .setof and .count: each solution of `searched` adds its
  // instance of the template (.count: nothing but the count) to a bag on
  // the C stack, from which the runtime then binds the result (rt.h,
  // aslc_bag); `args` are the template and the result. From the current
  // block, a search of its own (`fresh`, a step) or within a query; gives
  // whether the result was bound, or goes to `fault` when an instance does
  // not fit (the runtime has stopped the agent).
  Value* emitBag(const CompiledAction& action, const Query& searched, PatternRef args, const Scope& s, BasicBlock* fault,
                 bool fresh) {
    constexpr std::uint32_t kBagCells = 32;  // ASLC_BAG_CELLS
    // One bag serves every such search of the function at the same depth
    // (one runs at a time): a bag each would make the frame large. One
    // inside the query of another has one of its own.
    Value*& bag = bags_[{fn_, bagDepth_}];
    if (!bag) bag = entryAlloca(ArrayType::get(i32_, 2 + 2 * kBagCells), "bag");
    b_.CreateMemSet(bag, u8(0), 8, MaybeAlign(4));
    bool counts = args.count == 1;
    Value* instance = counts ? static_cast<Value*>(ConstantPointerNull::get(ptr_)) : patternPtr({args.offset, 1});
    Value* result = patternPtr({args.offset + (counts ? 0 : m_.pool[args.offset].size), 1});
    Function* add = declare("aslc_rt_bag_add", i32_, {ptr_, ptr_, ptr_, ptr_});
    BasicBlock* done = block("bag.done");
    ++bagDepth_;
    emitAllSolutions(searched, s, {}, done, [&] {
      BasicBlock* added = block("bag.added");
      b_.CreateCondBr(b_.CreateICmpNE(b_.CreateCall(add, {s.program, instance, s.vars, bag}), u32(0)), added, fault);
      b_.SetInsertPoint(added);
    }, fresh);
    --bagDepth_;
    b_.SetInsertPoint(done);
    if (fresh) b_.CreateStore(u32(0), trailCount(s));
    Function* bind = declare(std::string(action.runtime), i32_, {ptr_, ptr_, ptr_, ptr_, ptr_});
    return b_.CreateCall(bind, {s.program, result, bag, s.vars, s.trail});
  }

  // The step of a .findall, .setof or .count.
  void emitCollect(const StepModel& step, const Scope& s, Value* pcPtr) {
    BasicBlock* fault = block("bag.fault");
    Value* ok = emitBag(*step.library, *step.query, step.args, s, fault, true);
    BasicBlock* bound = block("bag.bound");
    b_.CreateCondBr(b_.CreateICmpNE(ok, u32(0)), bound, fault);
    b_.SetInsertPoint(fault);
    b_.CreateRet(u32(kFail));
    b_.SetInsertPoint(bound);
    retOutcome(pcPtr, step.next, kContinue);
  }

  // The function .count(Q) where its step runs (`fresh`), or where a
  // context's search reaches its formula: the solutions of Q, counted, as an
  // int in the call's frame cell.
  void emitCount(const Query::Count& count, const Scope& s, bool fresh) {
    Value* n = entryAlloca(i32_, "count");
    b_.CreateStore(u32(0), n);
    BasicBlock* done = block("count.done");
    emitAllSolutions(*count.query, s, {}, done, [&] { b_.CreateStore(b_.CreateAdd(b_.CreateLoad(i32_, n), u32(1)), n); },
                     fresh);
    b_.SetInsertPoint(done);
    storeValueCell(ValueType::Int, b_.CreateLoad(i32_, n), cellAt(s, u32(count.cell)));
  }

  // An action or user internal action: the in arguments converted to C
  // values, an `out` one the address of a local (0 until the C code writes
  // it); when the call succeeds, each out argument unifies with the value
  // written, as Jason's does with the feedback of an operation: a variable
  // is bound, a value must be equal or the action fails.
  void emitAction(const StepModel& step, const Scope& s, Value* pcPtr) {
    const InterfaceDecl& decl = *step.action;
    std::vector<Type*> params;
    for (std::size_t k = 0; k < decl.params.size(); ++k) params.push_back(decl.isOutput(k) ? ptr_ : cType(decl.params[k]));
    Function* action = interfaceFunction(actionSymbol(decl), params);
    std::vector<Value*> args;
    std::vector<std::pair<std::size_t, PatternRef>> outs;  // parameter, argument pattern
    std::uint32_t offset = step.args.offset;
    for (std::size_t k = 0; k < decl.params.size(); ++k) {
      PatternRef one{offset, 1};
      offset += m_.pool[offset].size;
      Value* slot = entryAlloca(cType(decl.params[k]), "arg");
      if (decl.isOutput(k)) {
        b_.CreateStore(Constant::getNullValue(cType(decl.params[k])), slot);
        args.push_back(slot);
        outs.emplace_back(k, one);
        continue;
      }
      Function* convert = decl.params[k] == ValueType::Int ? rtArgInt_ : decl.params[k] == ValueType::Float ? rtArgFloat_ : rtArgText_;
      failUnless(b_.CreateCall(convert, {s.program, patternPtr(one), s.vars, slot}));
      args.push_back(b_.CreateLoad(params[k], slot));
    }
    CallInst* result = b_.CreateCall(action, args);
    result->addRetAttr(Attribute::ZExt);
    failUnless(result);
    if (!outs.empty()) b_.CreateStore(u32(0), trailCount(s));
    for (const auto& [k, pattern] : outs) {
      Value* cell = entryAlloca(cell_, "out.cell");
      storeValueCell(decl.params[k], b_.CreateLoad(cType(decl.params[k]), args[k]), cell);
      failUnless(b_.CreateCall(rtUnifyAtomic_, {s.program, patternPtr(pattern), cell, s.vars, s.trail}));
    }
    retOutcome(pcPtr, step.next, kContinue);
  }

  // An int or float C value as a ground cell (INT or FLOAT) at `cell`.
  void storeValueCell(ValueType type, Value* value, Value* cell) {
    bool isFloat = type == ValueType::Float;
    b_.CreateStore(ConstantStruct::get(cell_, {ConstantInt::get(i8_, isFloat ? kFloat : kInt), ConstantInt::get(i8_, 0), u16(1), u32(0)}), cell);
    if (isFloat) value = b_.CreateBitCast(value, i32_);
    b_.CreateStore(value, b_.CreateStructGEP(cell_, cell, 3));
  }

  // Whether a plan has a trigger for a change of this belief.
  bool reacts(const PredicateModel& pred) const {
    auto has = [&](std::uint16_t t) { return t != kNone && (m_.triggers[t].hasPlans || m_.triggers[t].waited); };
    return has(pred.addTrigger) || has(pred.removeTrigger);
  }

  // float aslc_agent_power(x, y), x ** y where the runtime evaluates an
  // expression (rt.h): aslc_rt_power in a program that raises to a power,
  // so that only such a program links it (and the double routines it
  // computes with); no `**` reaches it in another. A direct call, which the
  // latency analysis follows (a pointer in the program it could not).
  void emitPower() {
    Type* f32 = Type::getFloatTy(c_);
    fn_ = define("aslc_agent_power", f32, {f32, f32}, true);
    b_.SetInsertPoint(block("entry"));
    bool raises = std::any_of(m_.pool.begin(), m_.pool.end(), [](const auto& c) { return c.tag == kOp && c.value == kPow; });
    if (!raises) {
      b_.CreateRet(ConstantFP::getNaN(f32));
      return;
    }
    Function* power = declare("aslc_rt_power", f32, {f32, f32});
    b_.CreateRet(b_.CreateCall(power, {fn_->getArg(0), fn_->getArg(1)}));
  }

  // void perceive(program): polls each percept the agent reads.
  Function* emitPerceive() {
    fn_ = define("aslc_agent_perceive", Type::getVoidTy(c_), {ptr_}, true);
    Value* program = fn_->getArg(0);
    b_.SetInsertPoint(block("entry"));
    for (std::size_t k = 0; k < m_.predicates.size(); ++k) {
      const PredicateModel& pred = m_.predicates[k];
      if (!pred.percept) continue;
      const InterfaceDecl& decl = *pred.percept;
      std::vector<Type*> params(decl.params.size(), ptr_);
      Function* percept = interfaceFunction(perceptSymbol(decl.name), params);
      std::vector<Value*> outs;
      for (ValueType t : decl.params) outs.push_back(entryAlloca(cType(t), "percept.arg"));
      CallInst* present = b_.CreateCall(percept, outs);
      present->addRetAttr(Attribute::ZExt);
      if (outs.empty()) {
        // A proposition: the common case costs a load and a compare (its
        // count is 0 or 1, so it compares with the percept's 0 or 1 as is).
        BasicBlock* changed = block("percept.changed");
        BasicBlock* next = block("percept.next");
        Value* now = b_.CreateZExt(present, i32_);
        b_.CreateCondBr(b_.CreateICmpNE(heldCount(static_cast<std::uint32_t>(k)), now), changed, next);
        b_.SetInsertPoint(changed);
        b_.CreateCall(rtPerceptFlip_, {program, u32(k), now, u32(reacts(pred) ? 1 : 0)});
        b_.CreateBr(next);
        b_.SetInsertPoint(next);
        continue;
      }
      // The values as ground cells: INT or FLOAT, one each.
      ArrayType* cellsType = ArrayType::get(cell_, outs.size());
      Value* cells = entryAlloca(cellsType, "percept.cells");
      for (std::size_t a = 0; a < outs.size(); ++a) {
        Value* cell = b_.CreateConstInBoundsGEP2_32(cellsType, cells, 0, a);
        storeValueCell(decl.params[a], b_.CreateLoad(cType(decl.params[a]), outs[a]), cell);
      }
      b_.CreateCall(rtPercept_, {program, u32(k), b_.CreateZExt(present, i32_), cells});
    }
    b_.CreateRetVoid();
    return fn_;
  }

  // ------------------------------------------------------------ the description

  void emitProgram() {
    auto* predicateTy = StructType::create(c_, {i16_, i16_, i16_, i16_, i16_, i16_, i8_, i8_, i16_, ptr_}, "aslc_predicate");
    auto* triggerTy = StructType::create(c_, {i16_, i16_, i16_, i16_}, "aslc_trigger");
    auto* planTy = StructType::create(c_, {i16_, i16_, ptr_, i16_, i16_}, "aslc_plan");
    auto* initialTy = StructType::create(c_, {i32_, i16_, i16_, ptr_}, "aslc_initial");
    auto* ruleTy = StructType::create(c_, {i16_, i16_, i16_, i16_}, "aslc_rule");
    auto* clauseTy = StructType::create(c_, {ptr_, ptr_, i32_}, "aslc_clause");
    auto* siteTy = StructType::create(c_, {ptr_, i32_}, "aslc_site");

    std::vector<Constant*> predicates;
    for (std::size_t k = 0; k < m_.predicates.size(); ++k) {
      const PredicateModel& p = m_.predicates[k];
      bool negated = !p.signature.name.empty() && p.signature.name[0] == '~';
      predicates.push_back(ConstantStruct::get(
          predicateTy, {u16(p.signature.arity), u16(p.cells), u16(p.capacity), u16(p.nameAtom), u16(p.addTrigger),
                        u16(p.removeTrigger), u8(negated), u8((p.annotated ? 1 : 0) | (p.percept ? 2 : 0)), u16(p.groups),
                        orNull(beliefStores_[k])}));
    }
    std::vector<Constant*> triggers;
    for (const TriggerModel& t : m_.triggers) {
      triggers.push_back(ConstantStruct::get(triggerTy, {u16(t.kind), u16(t.failure), u16(t.hasPlans), u16(t.nameAtom)}));
    }
    std::vector<Constant*> plans;
    for (const PlanModel& p : m_.plans) {
      plans.push_back(ConstantStruct::get(planTy, {u16(p.steps.size()), u16(p.trigger), patternPtr(p.triggerArgs),
                                                   u16(p.triggerArgs.count), u16(p.atomic ? kPlanAtomic : 0)}));
    }
    auto initials = [&](const std::vector<InitialModel>& list) {
      std::vector<Constant*> out;
      for (const InitialModel& i : list) {
        out.push_back(ConstantStruct::get(initialTy, {u32(i.id), u16(i.args.count), u16(i.group), patternPtr(i.args)}));
      }
      return out;
    };
    std::vector<Constant*> rules, clauses;
    for (const RuleModel& r : m_.rules) {
      rules.push_back(ConstantStruct::get(ruleTy, {u16(r.signature.arity), u16(r.first), u16(r.count), u16(r.predicate)}));
    }
    for (const ClauseModel& c : m_.clauses) {
      // Stored beliefs: no head, and the group where the variables go.
      Constant* none = ConstantPointerNull::get(ptr_);
      clauses.push_back(c.storedGroup ? ConstantStruct::get(clauseTy, {none, none, u32(*c.storedGroup)})
                                      : ConstantStruct::get(clauseTy, {patternPtr(c.head), patternPtr(c.body), u32(c.variables)}));
    }
    std::vector<Constant*> sites;
    for (const PatternRef& site : m_.sites) sites.push_back(ConstantStruct::get(siteTy, {patternPtr(site), u32(site.count)}));
    auto array = [&](const char* name, StructType* type, std::vector<Constant*> items) -> Constant* {
      if (items.empty()) return ConstantPointerNull::get(ptr_);
      return constant(name, ConstantArray::get(ArrayType::get(type, items.size()), items));
    };
    Constant* fields[] = {
        constant("name", ConstantDataArray::getString(c_, m_.name)),
        orNull(state_), orNull(events_), orNull(runQueue_), orNull(intentions_),
        u32(m_.eventCapacity), u32(m_.eventCells), u32(m_.intentionCapacity), u32(m_.stackCapacity), u32(m_.frameCells),
        u32(m_.predicates.size()), u32(m_.triggers.size()), u32(m_.plans.size()),
        u32(m_.initialBeliefs.size()), u32(m_.initialGoals.size()),
        array("predicates", predicateTy, predicates), array("triggers", triggerTy, triggers),
        array("plans", planTy, plans), array("initial_beliefs", initialTy, initials(m_.initialBeliefs)),
        array("initial_goals", initialTy, initials(m_.initialGoals)),
        stringArray("atoms", m_.atoms), stringArray("strings", m_.strings),
        pool_, array("rules", ruleTy, rules), array("clauses", clauseTy, clauses), orNull(solver_),
        u32(m_.solver.cells), u32(m_.solver.nodes), u32(m_.solver.choices),
        array("sites", siteTy, sites), u32(m_.sites.size()), annotations(), u32(programFlags()),
        orNull(wakeTimes_),
    };
    std::vector<Type*> types;
    for (Constant* f : fields) types.push_back(f->getType());
    auto* programTy = StructType::create(c_, types, "aslc_program");
    program_ = constant("program", ConstantStruct::get(programTy, fields));
  }

  // rt.h's ASLC_PROGRAM_* facts.
  std::uint32_t programFlags() const {
    constexpr std::uint32_t kEmptyPlans = 1u << 0, kFunctions = 1u << 1, kAtomic = 1u << 2, kRandom = 1u << 3,
                            kEventWaits = 1u << 4;
    bool empty = std::any_of(m_.plans.begin(), m_.plans.end(), [](const PlanModel& p) { return p.steps.empty(); });
    bool calls = std::any_of(m_.pool.begin(), m_.pool.end(), [](const Cell& c) { return c.tag == kFunction; });
    bool atomic = std::any_of(m_.plans.begin(), m_.plans.end(), [](const PlanModel& p) { return p.atomic; });
    return (empty ? kEmptyPlans : 0) | (calls ? kFunctions : 0) | (atomic ? kAtomic : 0) | (drawsRandom() ? kRandom : 0) |
           (m_.eventWaits ? kEventWaits : 0);
  }

  // The agent draws random numbers (.random, math.random) or seeds them.
  bool drawsRandom() const {
    for (const Cell& c : m_.pool) {
      if (c.tag == kFunction && compiledFunctions()[c.value].runtimeName.starts_with("random")) return true;
    }
    for (const PlanModel& plan : m_.plans) {
      for (const StepModel& step : plan.steps) {
        if (step.library && (step.library->name == ".random" || step.library->name == ".set_random_seed")) return true;
      }
    }
    return false;
  }

  // The program's function dispatcher (rt.h, aslc_agent_function): a
  // switch over the functions it calls, each a direct call of its runtime
  // entry point, so that only those are linked (and the latency analysis
  // sees only them); none for a program that calls none.
  // The values of the pool's cells of one tag: the ids a dispatcher serves.
  std::set<std::uint32_t> poolValues(CellTag tag) const {
    std::set<std::uint32_t> values;
    for (const Cell& c : m_.pool) {
      if (c.tag == tag) values.insert(c.value);
    }
    return values;
  }

  // A dispatcher `uint32_t name(program, id, ...)`: a switch over the id
  // (its second parameter) with `cases` cases to add; any other id returns 0.
  SwitchInst* defineDispatcher(const char* name, std::vector<Type*> params, std::size_t cases, Function*& out) {
    out = define(name, i32_, std::move(params), true);
    auto* entry = BasicBlock::Create(c_, "entry", out);
    auto* none = BasicBlock::Create(c_, "none", out);
    b_.SetInsertPoint(none);
    b_.CreateRet(u32(0));  // no other id is in the program's pool
    b_.SetInsertPoint(entry);
    return b_.CreateSwitch(out->getArg(1), none, static_cast<unsigned>(cases));
  }

  void emitFunctions() {
    std::set<std::uint32_t> called = poolValues(kFunction);
    std::vector<Type*> entryParams = {ptr_, ptr_, ptr_, ptr_, ptr_};  // p, args, list, vars, out
    IRBuilder<>::InsertPointGuard guard(b_);
    Function* dispatcher = nullptr;
    SwitchInst* sw = defineDispatcher("aslc_agent_function", {ptr_, i32_, ptr_, ptr_, ptr_, ptr_}, called.size(), dispatcher);
    auto* arg = dispatcher->arg_begin();
    std::vector<Value*> forwarded = {arg++};
    for (++arg; arg != dispatcher->arg_end(); ++arg) forwarded.push_back(arg);
    for (std::uint32_t f : called) {
      auto* body = BasicBlock::Create(c_, "fn", dispatcher);
      sw->addCase(cast<ConstantInt>(u32(f)), body);
      b_.SetInsertPoint(body);
      std::string name = "aslc_rt_fn_" + std::string(compiledFunctions()[f].runtimeName);
      b_.CreateRet(b_.CreateCall(declare(name, i32_, entryParams), forwarded));
    }
  }

  // The rule bodies' internal actions (rt.h, aslc_agent_action): a switch
  // over the actions they use, each a direct call of its runtime entry
  // (the _next one of an action that enumerates), as emitFunctions does.
  void emitActions() {
    std::set<std::uint32_t> used = poolValues(kAction);
    IRBuilder<>::InsertPointGuard guard(b_);
    Function* dispatcher = nullptr;
    SwitchInst* sw = defineDispatcher("aslc_agent_action", {ptr_, i32_, ptr_, i32_, ptr_, ptr_, ptr_}, used.size(), dispatcher);
    // Not inlined into the solver, which keeps the actions' terms off its frame.
    dispatcher->addFnAttr(Attribute::NoInline);
    std::vector<Value*> args;
    for (Argument& a : dispatcher->args()) args.push_back(&a);
    for (std::uint32_t id : used) {
      auto* body = BasicBlock::Create(c_, "action", dispatcher);
      sw->addCase(cast<ConstantInt>(u32(id)), body);
      b_.SetInsertPoint(body);
      if (id == kPrintGoalId) {  // .print, .println: one line, one solution
        b_.CreateCall(rtPrint_, {args[0], args[2], args[3], args[4]});
        b_.CreateRet(u32(1));
        continue;
      }
      const CompiledAction& action = compiledActions()[id];
      // p, args, count, vars, trail (and the state): the id is the switch's.
      std::vector<Value*> forwarded{args[0], args[2], args[3], args[4], args[5]};
      std::vector<Type*> params{ptr_, ptr_, i32_, ptr_, ptr_};
      std::string name(action.runtime);
      if (action.enumerates) {
        forwarded.push_back(args[6]);
        params.push_back(ptr_);
        name += "_next";
      }
      b_.CreateRet(b_.CreateCall(declare(name, i32_, params), forwarded));
    }
  }

  // The implied annotation lists and the atom `source` (rt.h, aslc_annotations).
  Constant* annotations() {
    if (!m_.annotations) return ConstantPointerNull::get(ptr_);
    auto* type = StructType::create(c_, {ptr_, ptr_, i32_}, "aslc_annotations");
    return constant("annotations", ConstantStruct::get(type, {patternPtr(m_.annotations->self), patternPtr(m_.annotations->percept),
                                                              u32(m_.annotations->sourceAtom)}));
  }

  void emitExports() {
    const std::vector<std::string> names = entryPoints(m_);
    Function* init = define(names[0], Type::getVoidTy(c_), {}, true);
    fn_ = init;
    b_.SetInsertPoint(block("entry"));
    b_.CreateCall(rtInit_, {program_});
    b_.CreateRetVoid();
    Function* step = define(names[1], i32_, {}, true);
    fn_ = step;
    b_.SetInsertPoint(block("entry"));
    b_.CreateRet(b_.CreateCall(rtStep_, {program_}));
    Function* stats = define(names[2], Type::getVoidTy(c_), {ptr_}, true);
    fn_ = stats;
    b_.SetInsertPoint(block("entry"));
    b_.CreateCall(rtStats_, {program_, stats->getArg(0)});
    b_.CreateRetVoid();
  }

  const AgentModel& m_;
  LLVMContext& c_;
  Module& mod_;
  IRBuilder<> b_;
  Function* fn_ = nullptr;
  bool tables_ = false;  // large(): simple steps and plans in tables
  Type *i8_, *i16_, *i32_;
  PointerType* ptr_;
  StructType *cell_, *trail_;
  ArrayType* poolType_ = nullptr;
  GlobalVariable* pool_ = nullptr;
  GlobalVariable* program_ = nullptr;
  Value* sitePtr_ = nullptr;  // in run(): the frame's site field
  std::map<std::pair<Function*, unsigned>, Value*> bags_;  // emitBag's bags, per function and depth
  unsigned bagDepth_ = 0;  // how many searches of .findall, .setof, .count the code being emitted is in
  GlobalVariable *state_ = nullptr, *events_ = nullptr, *runQueue_ = nullptr, *intentions_ = nullptr, *solver_ = nullptr,
                 *wakeTimes_ = nullptr;
  std::vector<GlobalVariable*> beliefStores_;
  Function *rtInit_, *rtStep_, *rtStats_, *rtUnifyAtomic_, *rtUnifyArgs_, *rtUnifyEvent_, *rtUndo_, *rtTest_, *rtArgInt_, *rtArgFloat_, *rtArgText_,
      *rtPrint_, *rtBeliefMatch_, *rtAdd_, *rtRemove_, *rtReplace_, *rtPercept_, *rtPostGoal_,
      *rtPostGoal0_, *rtDropAll_, *rtFramesOf_, *rtPerceptFlip_, *rtFault_, *rtSolverReset_, *rtSolverMark_, *rtSolverCut_, *rtRuleFirst_, *rtRuleNext_,
      *loopMark_;
};

}  // namespace

std::unique_ptr<Module> emitAgent(const AgentModel& model, LLVMContext& context) {
  auto module = std::make_unique<Module>(model.name, context);
  Emitter(model, context, *module).run();
  return module;
}

}  // namespace aslc::codegen
