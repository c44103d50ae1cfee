#include "analysis/Explorer.h"

#include <algorithm>
#include <cstring>
#include <deque>
#include <functional>
#include <map>
#include <set>

#include "support/ByteSet.h"

namespace aslc::analysis {

namespace {

using u16 = std::uint16_t;
constexpr u16 kNone = 0xFFFF;

struct Frame {
  u16 plan;
  u16 pc;
  u16 dropTo;  // a -!g handler: truncate the stack to this size when it ends
};

struct Intention {
  std::vector<Frame> stack;
  u16 origin = 0;
};

struct Event {
  u16 key = 0;
  u16 origin = 0;
  bool internal = false;  // posted by `owner`, which waits for it
  u16 handlerDrop = kNone;
  Intention owner;
  bool tailCall = false;  // the owner's finished frame goes when the plan is pushed
};

struct State {
  // Vectors, not deques: a state is copied for every successor, and a
  // deque allocates a block even for one element (both stay short).
  std::vector<Event> events;
  std::vector<Intention> queue;  // runnable intentions, head first
  std::vector<Intention> waiting;  // in `.wait`, oldest first
  bool halted = false;          // .stopMAS, or a fault: a full event queue
  std::vector<std::uint8_t> percepts;  // per percept with plans: 0 unknown, 1 false, 2 true

  // Into `w`, which is reused: a state is encoded for every successor.
  void encode(std::vector<u16>& w) const {
    w.clear();
    w.push_back(halted);
    for (std::uint8_t p : percepts) w.push_back(p);
    auto intention = [&](const Intention& i) {
      w.push_back(i.origin);
      w.push_back(static_cast<u16>(i.stack.size()));
      for (const Frame& f : i.stack) w.insert(w.end(), {f.plan, f.pc, f.dropTo});
    };
    w.push_back(static_cast<u16>(events.size()));
    for (const Event& e : events) {
      w.insert(w.end(), {e.key, e.origin, static_cast<u16>(e.internal | (e.tailCall << 1)), e.handlerDrop});
      if (e.internal) intention(e.owner);
    }
    w.push_back(static_cast<u16>(queue.size()));
    for (const Intention& i : queue) intention(i);
    w.push_back(static_cast<u16>(waiting.size()));
    for (const Intention& i : waiting) intention(i);
  }

  // The inverse of encode(): the frontier keeps states encoded (a tenth of
  // the memory of a State, whose deques allocate in blocks).
  static State decode(std::string_view bytes, std::size_t perceptCount) {
    std::vector<u16> w(bytes.size() / sizeof(u16));
    std::memcpy(w.data(), bytes.data(), w.size() * sizeof(u16));
    std::size_t at = 0;
    auto next = [&]() { return w[at++]; };
    auto intention = [&]() {
      Intention i;
      i.origin = next();
      i.stack.resize(next());
      for (Frame& f : i.stack) f = Frame{next(), next(), next()};
      return i;
    };
    State s;
    s.halted = next() != 0;
    for (std::size_t k = 0; k < perceptCount; ++k) s.percepts.push_back(static_cast<std::uint8_t>(next()));
    s.events.resize(next());
    for (Event& e : s.events) {
      e.key = next();
      e.origin = next();
      u16 flags = next();
      e.internal = flags & 1;
      e.tailCall = (flags & 2) != 0;
      e.handlerDrop = next();
      if (e.internal) e.owner = intention();
    }
    s.queue.resize(next());
    for (Intention& i : s.queue) i = intention();
    s.waiting.resize(next());
    for (Intention& i : s.waiting) i = intention();
    return s;
  }
};

}  // namespace

struct Explorer::Impl {
  const Program& program;
  const SourceManager& sources;
  const std::vector<PlanCode>& code;
  std::vector<Origin>& origins;
  const bool someAtomic;  // some plan is atomic
  std::vector<TriggerKey> keys;
  std::map<TriggerKey, u16> keyIds;
  std::vector<std::vector<u16>> keyPlans;  // key id -> plans, source order
  std::map<std::pair<std::size_t, std::size_t>, u16> siteOrigins;  // (plan, pc) -> origin
  struct PerceptKeys {
    u16 add = kNone;     // +p, if a plan reacts to it
    u16 remove = kNone;  // -p
    u16 origin;
  };
  std::vector<PerceptKeys> perceptKeys;
  std::set<Signature> perceptSet;
  Exploration result;
  std::set<std::pair<std::size_t, std::size_t>> racePairs;
  std::optional<unsigned> capacity;
  const std::set<TriggerKey>* limitedGoals = nullptr;
  const std::map<Signature, unsigned>* beliefCounts = nullptr;
  // Per plan, what its steps from a pc on may do (findRaces asks in every
  // state; a plan of 20,000 steps must not be read again in each): the last
  // action, the last belief change, and the last change of each belief.
  struct PlanFacts {
    std::optional<std::size_t> lastAction;
    std::optional<std::size_t> lastChange;
    std::map<Signature, std::size_t> lastChangeOf;
  };
  std::vector<PlanFacts> planFacts;

  // Every event goes through here: a full queue is a fault.
  void push(State& s, Event&& e) const {
    if (capacity && s.events.size() >= *capacity) {
      s.halted = true;
      return;
    }
    s.events.push_back(std::move(e));
  }

  Impl(const Program& p, const SourceManager& s, const std::vector<PlanCode>& c, std::vector<Origin>& o)
      : program(p), sources(s), code(c), origins(o),
        someAtomic(std::any_of(c.begin(), c.end(), [](const PlanCode& plan) { return plan.atomic; })) {}

  u16 keyId(const TriggerKey& key) {
    auto [it, inserted] = keyIds.emplace(key, static_cast<u16>(keys.size()));
    if (inserted) {
      keys.push_back(key);
      keyPlans.emplace_back();
    }
    return it->second;
  }

  u16 addOrigin(SourceRange range, std::string what) {
    origins.push_back({range, std::move(what)});
    return static_cast<u16>(origins.size() - 1);
  }

  const std::vector<u16>& plansFor(u16 key) const { return keyPlans[key]; }
  bool hasPlans(const TriggerKey& key) const {
    auto it = keyIds.find(key);
    return it != keyIds.end() && !keyPlans[it->second].empty();
  }

  // ---------------------------------------------------------------- steps

  // Follows jumps and pops finished plans (a finished plan costs nothing).
  // Returns false if the intention has finished.
  bool normalize(Intention& i) const {
    while (!i.stack.empty()) {
      Frame& top = i.stack.back();
      const PlanCode& plan = code[top.plan];
      while (top.pc < plan.steps.size() && plan.steps[top.pc].kind == StepKind::Jump) {
        top.pc = plan.steps[top.pc].targets.front();
      }
      if (top.pc < plan.steps.size()) return true;
      u16 dropTo = top.dropTo;
      i.stack.pop_back();
      if (dropTo != kNone && dropTo < i.stack.size()) i.stack.resize(dropTo);
    }
    return false;
  }

  static void requeue(State& s, Intention&& i) { s.queue.push_back(std::move(i)); }

  void continueWith(State& s, Intention&& i) const {
    if (normalize(i)) requeue(s, std::move(i));
  }

  // A formula failed in `i`: the nearest goal with a -!g plan handles it,
  // on top of the failed frames; with none, the intention is dropped.
  void fail(State& s, Intention&& i) {
    for (std::size_t depth = i.stack.size(); depth-- > 0;) {
      const Frame& f = i.stack[depth];
      if (f.dropTo != kNone) {
        // A running failure plan: the frames it will drop are done with.
        depth = f.dropTo;
        continue;
      }
      const TriggerKey& goal = code[f.plan].trigger;
      if (goal.op != ast::TriggerOp::Add || goal.type != ast::TriggerType::Achieve) continue;
      TriggerKey handler{ast::TriggerOp::Remove, ast::TriggerType::Achieve, goal.signature};
      if (!hasPlans(handler)) continue;
      push(s, Event{keyIds.at(handler), i.origin, true, static_cast<u16>(depth), std::move(i)});
      return;
    }
  }

  // A goal `!g` for which no plan applies fails: its own -!g plan, if there
  // is one, runs on the intention that posted it (and the caller goes on
  // after `!g`); otherwise the failure goes down the stack.
  void goalFailed(State& s, const TriggerKey& goal, Intention&& owner) {
    TriggerKey handler{ast::TriggerOp::Remove, ast::TriggerType::Achieve, goal.signature};
    if (goal.op == ast::TriggerOp::Add && goal.type == ast::TriggerType::Achieve && hasPlans(handler)) {
      auto keep = static_cast<u16>(owner.stack.size());
      post(s, keyIds.at(handler), std::move(owner), keep);
      return;
    }
    if (goal.op == ast::TriggerOp::Remove) return;  // a failure plan that does not apply: the intention is dropped
    fail(s, std::move(owner));
  }

  void post(State& s, u16 key, Intention&& owner, u16 handlerDrop = kNone) {
    u16 origin = owner.origin;
    push(s, Event{key, origin, true, handlerDrop, std::move(owner)});
  }

  // ---------------------------------------------------------------- a cycle

  // Waits may end at the start of any cycle, several at once, and the
  // runtime puts them back in the order of their slots, which the model
  // does not know: every ordered choice of waiting intentions wakes.
  std::vector<State> wake(const State& s) {
    std::vector<State> out{s};
    if (s.waiting.empty()) return out;
    std::vector<std::size_t> chosen;
    std::function<void(const State&)> extend = [&](const State& from) {
      for (std::size_t k = 0; k < s.waiting.size(); ++k) {
        if (std::find(chosen.begin(), chosen.end(), k) != chosen.end()) continue;
        chosen.push_back(k);
        State t = from;
        continueWith(t, Intention(s.waiting[k]));
        State done = t;
        done.waiting.clear();
        for (std::size_t j = 0; j < s.waiting.size(); ++j) {
          if (std::find(chosen.begin(), chosen.end(), j) == chosen.end()) done.waiting.push_back(s.waiting[j]);
        }
        out.push_back(std::move(done));
        extend(t);
        chosen.pop_back();
      }
    };
    extend(s);
    return out;
  }

  // A percept may change in any cycle; its events alternate (+p after a
  // time without p, -p after a time with it).
  std::vector<State> perceive(const State& s) {
    std::vector<State> out{s};
    for (std::size_t k = 0; k < perceptKeys.size(); ++k) {
      std::size_t n = out.size();
      for (std::size_t j = 0; j < n; ++j) {
        for (bool becomesTrue : {true, false}) {
          std::uint8_t now = out[j].percepts[k];
          if (now == (becomesTrue ? 2 : 1)) continue;  // no change
          State changed = out[j];
          changed.percepts[k] = becomesTrue ? 2 : 1;
          u16 key = becomesTrue ? perceptKeys[k].add : perceptKeys[k].remove;
          if (key != kNone) push(changed, Event{key, perceptKeys[k].origin, false, kNone, {}});
          out.push_back(std::move(changed));
        }
      }
    }
    return out;
  }

  // The -!g that a failed external +!g raises, in an intention of its own.
  bool raiseExternalFailure(State& s, const TriggerKey& key, u16 origin) {
    if (key.op != ast::TriggerOp::Add || key.type != ast::TriggerType::Achieve) return false;
    TriggerKey handler{ast::TriggerOp::Remove, ast::TriggerType::Achieve, key.signature};
    if (!hasPlans(handler)) return false;
    push(s, Event{keyIds.at(handler), origin, false, kNone, {}});
    return true;
  }

  // Jason's atomic intentions: one whose stack holds an atomic plan.
  // (Every state asks: a program without atomic plans skips the scan.)
  bool isAtomic(const Intention& i) const {
    return someAtomic && std::any_of(i.stack.begin(), i.stack.end(), [&](const Frame& f) { return code[f.plan].atomic; });
  }

  void eventStep(State s, std::vector<State>& out) {
    // While an atomic intention can run, no event is selected; an event it
    // waits in is selected before the others.
    if (std::any_of(s.queue.begin(), s.queue.end(), [&](const Intention& i) { return isAtomic(i); })) {
      out.push_back(std::move(s));
      return;
    }
    auto atomicEvent = std::find_if(s.events.begin(), s.events.end(),
                                    [&](const Event& e) { return e.internal && isAtomic(e.owner); });
    if (atomicEvent != s.events.end()) std::rotate(s.events.begin(), atomicEvent, atomicEvent + 1);
    // An external event without plans is discarded and the next one taken
    // in the same cycle: a loop, since thousands may be queued. An external
    // goal without plans fails, and its -!g plan (if any) handles that.
    Event e;
    for (;;) {
      if (s.events.empty()) {
        out.push_back(std::move(s));
        return;
      }
      e = std::move(s.events.front());
      s.events.erase(s.events.begin());
      if (e.internal || !plansFor(e.key).empty()) break;
      if (raiseExternalFailure(s, keys[e.key], e.origin)) {
        out.push_back(std::move(s));
        return;
      }
    }
    const TriggerKey& key = keys[e.key];
    const std::vector<u16>& plans = plansFor(e.key);
    bool isGoal = key.type != ast::TriggerType::Belief;
    if (plans.empty()) {
      State t = s;
      if (isGoal) {
        goalFailed(t, key, std::move(e.owner));
      } else {
        continueWith(t, std::move(e.owner));
      }
      out.push_back(std::move(t));
      return;
    }
    bool someAlwaysApplies = false;
    for (u16 plan : plans) {
      State t = s;
      Frame frame{plan, 0, e.handlerDrop};
      if (e.internal) {
        Intention owner = e.owner;
        if (e.tailCall) owner.stack.pop_back();  // a tail call: the finished frame goes now
        owner.stack.push_back(frame);
        continueWith(t, std::move(owner));
      } else {
        Intention fresh;
        fresh.stack.push_back(frame);
        fresh.origin = e.origin;
        continueWith(t, std::move(fresh));
      }
      out.push_back(std::move(t));
      if (code[plan].alwaysApplies) {
        someAlwaysApplies = true;
        break;
      }
    }
    if (someAlwaysApplies) return;
    // No plan applicable.
    State t = std::move(s);
    if (e.internal) {
      if (isGoal) {
        goalFailed(t, key, std::move(e.owner));
      } else {
        continueWith(t, std::move(e.owner));
      }
    } else {
      raiseExternalFailure(t, key, e.origin);
    }
    out.push_back(std::move(t));
  }

  void intentionStep(State s, std::vector<State>& out) {
    if (s.queue.empty() || s.halted) {
      out.push_back(std::move(s));
      return;
    }
    // An atomic intention runs before the others, which keep their order.
    auto chosen = std::find_if(s.queue.begin(), s.queue.end(), [&](const Intention& q) { return isAtomic(q); });
    if (chosen == s.queue.end()) chosen = s.queue.begin();
    Intention i = std::move(*chosen);
    s.queue.erase(chosen);
    if (!normalize(i)) {
      out.push_back(std::move(s));
      return;
    }
    Frame& top = i.stack.back();
    const Step& step = code[top.plan].steps[top.pc];
    const u16 here = top.pc;
    auto advanced = [&]() {
      Intention next = i;
      next.stack.back().pc = static_cast<u16>(here + 1);
      return next;
    };
    auto emit = [&](auto&& change) {
      State t = s;
      change(t);
      out.push_back(std::move(t));
    };
    auto succeed = [&](State& t) { continueWith(t, advanced()); };
    auto failHere = [&](State& t) { fail(t, Intention(i)); };
    auto eventKey = [&]() { return keyId(*step.event); };

    switch (step.kind) {
      case StepKind::Print:
        emit(succeed);
        return;
      case StepKind::Library:
        if (step.waits) {
          emit([&](State& t) { t.waiting.push_back(advanced()); });
          emit(failHere);  // not a number
          return;
        }
        [[fallthrough]];
      case StepKind::Action:
      case StepKind::Constraint:
        emit(succeed);
        emit(failHere);
        return;
      case StepKind::Fail:
        emit(failHere);
        return;
      case StepKind::Halt:
        emit([&](State& t) { t.halted = true; });
        return;
      case StepKind::Drop:
        emit([&](State& t) {
          if (step.drops & kDropIntentions) {
            t.queue.clear();  // `i` itself is not in it
            t.waiting.clear();
          }
          std::erase_if(t.events, [&](const Event& e) {
            bool goal = keys[e.key].type != ast::TriggerType::Belief;
            return (step.drops & kDropEvents) || (e.internal && (step.drops & kDropIntentions)) ||
                   (goal && (step.drops & kDropGoalEvents));
          });
          succeed(t);
        });
        return;
      case StepKind::Achieve:
        emit([&](State& t) {
          u16 origin = i.origin;
          push(t, Event{eventKey(), origin, true, kNone, advanced(), step.tailCall});
        });
        if (!step.tailCall && limitedGoals->contains(*step.event)) emit(failHere);
        return;
      case StepKind::AchieveAsync:
        emit([&](State& t) {
          push(t, Event{eventKey(), siteOrigins.at({top.plan, here}), false, kNone, {}});
          continueWith(t, advanced());
        });
        return;
      case StepKind::Test:
        emit(succeed);
        if (hasPlans(*step.event)) {
          emit([&](State& t) { post(t, eventKey(), advanced()); });
        } else {
          emit(failHere);
        }
        return;
      case StepKind::AddBelief:
      case StepKind::RemoveBelief:
        emit(succeed);  // no change: the intention goes on
        emit([&](State& t) { post(t, eventKey(), advanced()); });
        return;
      case StepKind::Abolish: {
        // Any number of the predicate's beliefs may match: each removal
        // posts an external event, and the intention goes on.
        auto held = beliefCounts->find(step.event->signature);
        unsigned most = held == beliefCounts->end() || !hasPlans(*step.event) ? 0 : held->second;
        for (unsigned removed = 0; removed <= most; ++removed) {
          emit([&](State& t) {
            for (unsigned k = 0; k < removed; ++k) push(t, Event{eventKey(), siteOrigins.at({top.plan, here}), false, kNone, {}});
            succeed(t);
          });
        }
        return;
      }
      case StepKind::ReplaceBelief: {
        TriggerKey removal{ast::TriggerOp::Remove, ast::TriggerType::Belief, step.event->signature};
        bool removalEvents = hasPlans(removal);
        for (bool removed : {false, true}) {
          if (removed && !removalEvents) continue;
          auto postRemoval = [&](State& t) {
            if (removed) push(t, Event{keyId(removal), siteOrigins.at({top.plan, here}), false, kNone, {}});
          };
          emit([&](State& t) {
            postRemoval(t);
            succeed(t);
          });
          emit([&](State& t) {
            postRemoval(t);
            post(t, eventKey(), advanced());
          });
        }
        return;
      }
      case StepKind::Branch:
        for (u16 target : step.targets) {
          emit([&](State& t) {
            Intention next = i;
            next.stack.back().pc = target;
            continueWith(t, std::move(next));
          });
        }
        return;
      case StepKind::Jump:
        return;  // never the current step: normalize() follows jumps
    }
  }

  // ---------------------------------------------------------------- measures

  // Records the state's measures; false if it cannot happen (see
  // ExplorationLimits::deeperIsInfeasible).
  bool measure(const State& s, const ExplorationLimits& limits) {
    unsigned intentions = static_cast<unsigned>(s.queue.size());
    unsigned deepest = 0;
    const Intention* deepestIntention = nullptr;
    auto look = [&](const Intention& i) {
      if (i.stack.size() > deepest) {
        deepest = static_cast<unsigned>(i.stack.size());
        deepestIntention = &i;
      }
    };
    for (const Intention& i : s.queue) look(i);
    for (const Intention& i : s.waiting) look(i);
    intentions += static_cast<unsigned>(s.waiting.size());
    for (const Event& e : s.events) {
      if (e.internal) {
        ++intentions;
        look(e.owner);
      }
    }
    if (limits.deeperIsInfeasible && deepest > limits.maxStack) return false;
    auto events = static_cast<unsigned>(s.events.size());
    if (intentions > result.intentions) {
      result.intentions = intentions;
      result.intentionOrigins.clear();
      for (const Intention& i : s.queue) result.intentionOrigins.push_back(i.origin);
      for (const Intention& i : s.waiting) result.intentionOrigins.push_back(i.origin);
      for (const Event& e : s.events) {
        if (e.internal) result.intentionOrigins.push_back(e.owner.origin);
      }
      if (intentions > limits.maxMeasure) result.overflow = Exploration::Overflow::Intentions;
    }
    if (events > result.events) {
      result.events = events;
      result.eventOrigins.clear();
      for (const Event& e : s.events) result.eventOrigins.push_back(e.origin);
      if (events > limits.maxMeasure) result.overflow = Exploration::Overflow::Events;
    }
    if (deepest > result.stackDepth) {
      result.stackDepth = deepest;
      result.deepestStack.clear();
      for (const Frame& f : deepestIntention->stack) result.deepestStack.push_back(code[f.plan].planIndex);
      if (deepest > limits.maxStack) result.overflow = Exploration::Overflow::Stack;
    }
    findRaces(s);
    return true;
  }

  // An intention about to act while an event waits whose plans' contexts
  // read what the act may change: a percept (any action may move the
  // environment) or a belief the intention adds or removes.
  void findRaces(const State& s) {
    for (const Intention& actor : s.queue) {
      if (actor.stack.empty()) continue;
      const Frame& f = actor.stack.back();
      const PlanFacts& facts = planFacts[f.plan];
      bool acts = facts.lastAction && *facts.lastAction >= f.pc;
      if (!acts && !(facts.lastChange && *facts.lastChange >= f.pc)) continue;
      auto changes = [&](const Signature& read) {
        auto it = facts.lastChangeOf.find(read);
        return it != facts.lastChangeOf.end() && it->second >= f.pc;
      };
      for (const Event& e : s.events) {
        if (e.origin == actor.origin) continue;
        for (u16 reading : plansFor(e.key)) {
          for (const Signature& read : code[reading].contextReads) {
            bool moved = (acts && perceptSet.contains(read)) || changes(read);
            if (moved && racePairs.insert({actor.origin, e.origin}).second) {
              result.races.push_back({actor.origin, e.origin, code[reading].planIndex, read});
            }
          }
        }
      }
    }
  }

  // ---------------------------------------------------------------- setup

  State initialState() {
    State s;
    const ast::Agent& agent = program.agent();
    // +b events for initial beliefs, newest first, only where a plan is
    // relevant; a belief stated twice is one belief and one event.
    std::set<std::string_view> posted;
    for (std::size_t k = agent.beliefs.size(); k-- > 0;) {
      auto sig = signatureOf(*agent.beliefs[k].literal);
      if (!sig || !posted.insert(sources.text(agent.beliefs[k].literal->range)).second) continue;
      TriggerKey key{ast::TriggerOp::Add, ast::TriggerType::Belief, *sig};
      if (!hasPlans(key)) continue;
      u16 origin = addOrigin(agent.beliefs[k].range, "initial belief " + sig->str());
      push(s, Event{keyId(key), origin, false, kNone, {}});
    }
    for (const ast::InitialGoal& g : agent.initialGoals) {
      auto sig = signatureOf(*g.literal);
      if (!sig) continue;
      u16 origin = addOrigin(g.range, "initial goal !" + sig->name);
      push(s, Event{keyId({ast::TriggerOp::Add, ast::TriggerType::Achieve, *sig}), origin, false, kNone, {}});
    }
    return s;
  }

  void prepare(const std::vector<Signature>& percepts) {
    for (const PlanCode& plan : code) keyPlans[keyId(plan.trigger)].push_back(static_cast<u16>(&plan - code.data()));
    planFacts.resize(code.size());
    for (const PlanCode& plan : code) {
      PlanFacts& facts = planFacts[&plan - code.data()];
      for (std::size_t pc = 0; pc < plan.steps.size(); ++pc) {
        const Step& step = plan.steps[pc];
        if (step.kind == StepKind::Action) facts.lastAction = pc;
        bool changesBelief = step.kind == StepKind::AddBelief || step.kind == StepKind::RemoveBelief ||
                             step.kind == StepKind::ReplaceBelief || step.kind == StepKind::Abolish;
        if (changesBelief && step.event) {
          facts.lastChange = pc;
          facts.lastChangeOf[step.event->signature] = pc;
        }
        if (step.event) keyId(*step.event);
        if (step.kind == StepKind::AchieveAsync) {
          siteOrigins[{&plan - code.data(), pc}] = addOrigin(step.range, "!!" + step.event->signature.name);
        } else if (step.kind == StepKind::ReplaceBelief) {
          siteOrigins[{&plan - code.data(), pc}] = addOrigin(step.range, "-+" + step.event->signature.name);
        } else if (step.kind == StepKind::Abolish) {
          siteOrigins[{&plan - code.data(), pc}] = addOrigin(step.range, ".abolish(" + step.event->signature.name + ")");
        }
      }
    }
    perceptSet.insert(percepts.begin(), percepts.end());
    if (!capacity) return;  // see ExplorationLimits::eventCapacity
    for (const Signature& p : percepts) {
      TriggerKey add{ast::TriggerOp::Add, ast::TriggerType::Belief, p};
      TriggerKey remove{ast::TriggerOp::Remove, ast::TriggerType::Belief, p};
      if (!hasPlans(add) && !hasPlans(remove)) continue;
      PerceptKeys perceptKey;
      if (hasPlans(add)) perceptKey.add = keyId(add);
      if (hasPlans(remove)) perceptKey.remove = keyId(remove);
      perceptKey.origin = addOrigin({}, "percept " + p.str());
      perceptKeys.push_back(perceptKey);
    }
  }
};

ExplorationBudget& explorationBudget() {
  static ExplorationBudget budget;
  return budget;
}

Explorer::Explorer(const Program& program, const SourceManager& sources, std::vector<Signature> percepts)
    : program_(program), sources_(sources), percepts_(std::move(percepts)) {
  const ast::Agent& agent = program.agent();
  for (std::size_t i = 0; i < agent.plans.size(); ++i) {
    auto key = keyOf(agent.plans[i].trigger);
    if (key) code_.push_back(compilePlan(agent.plans[i], i, *key, program.groundArguments(), program.interface()));
  }
}

Exploration Explorer::run(const ExplorationLimits& limits) {
  origins_.clear();
  Impl impl(program_, sources_, code_, origins_);
  impl.capacity = limits.eventCapacity;
  impl.limitedGoals = &limits.limitedGoals;
  impl.beliefCounts = &limits.beliefCounts;
  impl.prepare(percepts_);
  State initial = impl.initialState();
  initial.percepts.assign(impl.perceptKeys.size(), 0);

  // The frontier holds the offsets of states in `seen`.
  ByteSet seen;
  std::deque<std::size_t> frontier;
  std::vector<u16> encoding;
  auto remember = [&](const State& s) {
    s.encode(encoding);
    auto [offset, added] =
        seen.insert({reinterpret_cast<const char*>(encoding.data()), encoding.size() * sizeof(u16)});
    if (added) frontier.push_back(offset);
  };
  impl.measure(initial, limits);
  remember(initial);
  const std::size_t perceptCount = initial.percepts.size();
  while (!frontier.empty() && impl.result.overflow == Exploration::Overflow::None) {
    if (seen.size() >= limits.maxStates || seen.bytes() >= limits.maxStoredBytes) {
      impl.result.overflow = Exploration::Overflow::States;
      break;
    }
    State s = State::decode(seen.at(frontier.front()), perceptCount);
    frontier.pop_front();
    if (s.halted) continue;
    for (State& woken : impl.wake(s)) {
      for (State& perceived : impl.perceive(woken)) {
        if (!impl.measure(perceived, limits)) continue;
        std::vector<State> afterEvent;
        impl.eventStep(std::move(perceived), afterEvent);
        for (State& a : afterEvent) {
          if (!impl.measure(a, limits)) continue;
          std::vector<State> afterStep;
          impl.intentionStep(std::move(a), afterStep);
          for (State& b : afterStep) {
            if (impl.measure(b, limits)) remember(b);
          }
        }
      }
    }
  }
  impl.result.states = seen.size();
  impl.result.storedBytes = seen.bytes();
  return impl.result;
}

}  // namespace aslc::analysis
