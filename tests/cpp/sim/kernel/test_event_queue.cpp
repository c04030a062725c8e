#include <gmock/gmock.h>

#include <algorithm>
#include <ostream>
#include <random>
#include <tuple>
#include <vector>

#include "models/common/errors.hpp"
#include "sim/kernel/engine.hpp"
#include "sim/kernel/event_queue.hpp"

namespace blursim::kernel {
namespace {

struct Popped {
  Time time;
  Priority priority;
  std::uint32_t tag;
  bool operator==(const Popped&) const = default;
};
void PrintTo(const Popped& p, std::ostream* os) {
  *os << "{t " << p.time << ", p " << p.priority << ", tag " << p.tag << "}";
}

template <class Queue>
std::vector<Popped> drain(Queue& queue) {
  std::vector<Popped> out;
  while (!queue.empty()) {
    const Event e = queue.pop();
    out.push_back({e.time, e.priority(), e.tag});
  }
  return out;
}

TEST(EventQueue, EarlierTimeFirstWhateverThePriority) {
  EventQueue q;
  q.push(20, 0, nullptr, 1);
  q.push(10, 9, nullptr, 2);
  q.push(30, 0, nullptr, 3);
  EXPECT_EQ(drain(q), (std::vector<Popped>{{10, 9, 2}, {20, 0, 1}, {30, 0, 3}}));
}

TEST(EventQueue, SameTimeLowerPriorityFirst) {
  EventQueue q;
  q.push(5, 3, nullptr, 1);
  q.push(5, 1, nullptr, 2);
  q.push(5, 2, nullptr, 3);
  q.push(5, 0, nullptr, 4);
  EXPECT_EQ(drain(q), (std::vector<Popped>{{5, 0, 4}, {5, 1, 2}, {5, 2, 3}, {5, 3, 1}}));
}

TEST(EventQueue, SameTimeAndPriorityInInsertionOrder) {
  EventQueue q;
  for (std::uint32_t i = 0; i < 100; ++i) q.push(7, 4, nullptr, i);
  const auto popped = drain(q);
  ASSERT_EQ(popped.size(), 100u);
  for (std::uint32_t i = 0; i < 100; ++i) EXPECT_EQ(popped[i].tag, i);
}

// The heap against a stable sort by (time, priority), the definition of the order, with pops
// interleaved with pushes as a simulation does, for several arities.
template <unsigned Arity>
void check_against_stable_sort(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  BasicEventQueue<Arity> q;
  struct Pending {
    Time time;
    Priority priority;
    std::uint32_t tag;
  };
  std::vector<Pending> reference;
  std::vector<Popped> expected, actual;
  std::uint32_t tag = 0;
  Time now = 0;
  for (int round = 0; round < 2000; ++round) {
    const int pushes = static_cast<int>(rng() % 4);
    for (int i = 0; i < pushes; ++i) {
      // Few distinct times and priorities, so ties are common.
      const Time t = now + rng() % 6;
      const auto p = static_cast<Priority>(rng() % 3);
      q.push(t, p, nullptr, tag);
      reference.push_back({t, p, tag++});
    }
    if (rng() % 3 != 0 && !reference.empty()) {
      const auto first = std::min_element(
          reference.begin(), reference.end(), [](const Pending& a, const Pending& b) {
            return std::tie(a.time, a.priority, a.tag) < std::tie(b.time, b.priority, b.tag);
          });
      expected.push_back({first->time, first->priority, first->tag});
      reference.erase(first);
      const Event e = q.pop();
      actual.push_back({e.time, e.priority(), e.tag});
      now = e.time;
    }
  }
  ASSERT_EQ(actual, expected);
}

TEST(EventQueue, MatchesTheDefinitionForEveryArity) {
  check_against_stable_sort<2>(1);
  check_against_stable_sort<3>(2);
  check_against_stable_sort<4>(3);
  check_against_stable_sort<8>(4);
}

class Dummy : public EventTarget {
 public:
  bool on_event(const Event&) override { return true; }
};

TEST(EventQueue, RemovingATargetKeepsTheOthersInOrder) {
  Dummy a, b;
  EventQueue q;
  std::mt19937_64 rng(7);
  std::vector<Popped> expected;
  for (std::uint32_t i = 0; i < 300; ++i) {
    const Time t = rng() % 50;
    const auto p = static_cast<Priority>(rng() % 2);
    const bool is_a = rng() % 3 == 0;
    q.push(t, p, is_a ? &a : &b, i);
    if (!is_a) expected.push_back({t, p, i});
  }
  std::stable_sort(expected.begin(), expected.end(), [](const Popped& x, const Popped& y) {
    return std::tie(x.time, x.priority) < std::tie(y.time, y.priority);
  });
  q.remove_target(&a);
  EXPECT_EQ(q.size(), expected.size());
  EXPECT_EQ(drain(q), expected);
}

class Recorder : public EventTarget {
 public:
  explicit Recorder(Engine& engine) : engine_(engine) {}
  bool on_event(const Event& e) override {
    log.push_back({engine_.now(), e.priority(), e.tag});
    // Events may schedule more events, at the current time too: after this one, and before the
    // queued ones of a higher priority value.
    if (e.tag == 1) engine_.schedule(engine_.now(), *this, 10, 0, 0);
    return true;
  }
  std::vector<Popped> log;

 private:
  Engine& engine_;
};

TEST(Engine, DeliversInOrderAndCounts) {
  Engine engine;
  Recorder r(engine);
  engine.schedule(100, r, 2, 0, 1);
  engine.schedule(100, r, 1, 0, 0);
  engine.schedule(50, r, 3, 0, 5);
  const RunResult result = engine.run();
  EXPECT_EQ(r.log, (std::vector<Popped>{{50, 5, 3}, {100, 0, 1}, {100, 0, 10}, {100, 1, 2}}));
  EXPECT_EQ(result.events, 4u);
  EXPECT_EQ(result.stale_events, 0u);
  EXPECT_FALSE(result.hit_limit);
  EXPECT_EQ(result.end, 100u);
  EXPECT_EQ(engine.events(), 4u);
}

TEST(Engine, StopsAtTheLimitAndResumes) {
  Engine engine;
  Recorder r(engine);
  for (std::uint32_t t = 0; t < 10; ++t) engine.schedule(Time{t} * 10, r, 100 + t);
  RunResult first = engine.run(45);
  EXPECT_TRUE(first.hit_limit);
  EXPECT_EQ(first.events, 5u);
  EXPECT_EQ(first.end, 45u);
  EXPECT_EQ(engine.now(), 45u);
  RunResult second = engine.run();
  EXPECT_FALSE(second.hit_limit);
  EXPECT_EQ(second.events, 5u);
  EXPECT_EQ(engine.events(), 10u);
  EXPECT_EQ(r.log.size(), 10u);
}

TEST(Engine, SchedulingInThePastIsAnInternalError) {
  Engine engine;
  Recorder r(engine);
  engine.schedule(10, r);
  engine.run();
  EXPECT_THROW(engine.schedule(9, r), InternalError);
}

}  // namespace
}  // namespace blursim::kernel
