#include <gmock/gmock.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "models/common/errors.hpp"
#include "sim/kernel/fifo.hpp"
#include "sim/kernel/stages.hpp"
#include "sim/kernel/unit.hpp"
#include "tests/cpp/sim/kernel/kernel_test_support.hpp"

namespace blursim::kernel {
namespace {

using testing::expect_accounts_for;

auto index_item = [](std::uint64_t i) { return static_cast<int>(i); };

// Emits item i at cycle at[i] (or as soon after as the FIFO allows): a unit written directly on
// the Unit API, sleeping on a timed wake-up between items.
class Pulses : public Unit {
 public:
  Pulses(Engine& engine, std::string name, const ClockDomain& clock, Fifo<int>& out,
         std::vector<Cycle> at)
      : Unit(engine, std::move(name), clock), out_(out), at_(std::move(at)) {
    out.set_producer(*this);
  }

 protected:
  Next step(Cycle now) override {
    if (next_ == at_.size()) return done();
    if (at_[next_] > now) return wait_until(State::starved, at_[next_], wake_never);
    if (!out_.can_push()) return wait_for_output(*this, out_);
    out_.push(static_cast<int>(next_++));
    return busy_for(1);
  }

 private:
  Fifo<int>& out_;
  std::vector<Cycle> at_;
  std::size_t next_ = 0;
};

// Two items 10^9 cycles apart: a handful of events, none for the gap.
TEST(Unit, IdleGapsCostNoEvents) {
  Engine engine;
  const ClockDomain core("core", 1000.0);
  Fifo<int> fifo(engine, "fifo", core, {4, 2, 1});
  const Cycle gap = 1'000'000'000;
  Pulses pulses(engine, "pulses", core, fifo, {0, gap});
  std::vector<Cycle> pops;
  Sink sink(engine, "sink", core, fifo, Rate{1, 1}, [&](int, Cycle now) { pops.push_back(now); });
  const RunResult result = engine.run();
  EXPECT_EQ(pops, (std::vector<Cycle>{2, gap + 2}));
  EXPECT_EQ(engine.cycles(core), gap + 3);
  // pulses: push, wait, push, done; sink: wait, pop (then starved), pop (then starved).
  EXPECT_EQ(result.events, 7u);
  EXPECT_EQ(result.stale_events, 0u);
  EXPECT_EQ(pulses.busy_cycles(), 2u);
  EXPECT_EQ(sink.busy_cycles(), 2u);
  EXPECT_EQ(sink.starved_cycles(), gap + 1);
  expect_accounts_for(pulses, engine);
  expect_accounts_for(sink, engine);
  EXPECT_DOUBLE_EQ(engine.frame_time_ms(), static_cast<double>(gap + 3) * 1e-6);
}

// The events a run costs depend on its items, not on the time between them.
TEST(Unit, EventCountIsIndependentOfGapLength) {
  auto events_for_gap = [](Cycle gap) {
    Engine engine;
    const ClockDomain core("core", 1000.0);
    Fifo<int> fifo(engine, "fifo", core, {4, 2, 1});
    std::vector<Cycle> at;
    for (Cycle i = 0; i < 1000; ++i) at.push_back(i * gap);
    Pulses pulses(engine, "pulses", core, fifo, at);
    Sink sink(engine, "sink", core, fifo, Rate{1, 1});
    engine.run();
    EXPECT_EQ(sink.consumed(), 1000u);
    expect_accounts_for(pulses, engine);
    expect_accounts_for(sink, engine);
    return engine.events();
  };
  const std::uint64_t short_gaps = events_for_gap(100);
  EXPECT_EQ(events_for_gap(1'000'000'000), short_gaps);
  EXPECT_LE(short_gaps, 10u * 1000u);
}

// A consumer that goes idle while an item is still in flight (pushed while the consumer was busy,
// so that notification found it not waiting) is woken when the item lands: item i, pushed at 3i,
// is visible and popped at 3i + 5.
TEST(Unit, AWaitResumesForAnItemAlreadyInFlight) {
  Engine engine;
  const ClockDomain core("core", 1000.0);
  Fifo<int> fifo(engine, "fifo", core, {8, 5, 1});
  Source source(engine, "source", core, fifo, 20, Rate{1, 3}, index_item);
  std::vector<Cycle> pops;
  Sink sink(engine, "sink", core, fifo, Rate{1, 1}, [&](int, Cycle now) { pops.push_back(now); });
  engine.run();
  ASSERT_EQ(pops.size(), 20u);
  for (Cycle i = 0; i < 20; ++i) EXPECT_EQ(pops[i], 3 * i + 5);
  EXPECT_EQ(engine.cycles(core), 3 * 19 + 5 + 1);
  EXPECT_EQ(source.busy_cycles(), 3u * 20u);
  expect_accounts_for(source, engine);
  expect_accounts_for(sink, engine);
}

// A 1 GHz producer into a 400 MHz FIFO and consumer: one push per 2.5 ns FIFO cycle, so N items
// end after N + 1 consumer cycles (the first is spent waiting for item 0's latency).
TEST(Unit, UnitsAtDifferentClocksShareOneTimeBase) {
  const std::uint64_t n = 1000;
  Engine engine;
  const ClockDomain fast("core", 1000.0), slow("memory", 400.0);
  Fifo<int> fifo(engine, "fifo", slow, {8, 1, 1});
  Source source(engine, "source", fast, fifo, n, Rate{1, 1}, index_item);
  Sink sink(engine, "sink", slow, fifo, Rate{1, 1});
  engine.run();
  EXPECT_EQ(engine.end_time(), (n + 1) * 2500);
  EXPECT_EQ(engine.cycles(slow), n + 1);
  EXPECT_EQ(engine.cycles(fast), (n + 1) * 5 / 2 + ((n + 1) % 2 != 0 ? 1 : 0));
  EXPECT_DOUBLE_EQ(engine.frame_time_ms(), static_cast<double>(n + 1) * 2.5e-6);
  EXPECT_EQ(sink.consumed(), n);
  EXPECT_EQ(sink.busy_cycles(), n);
  EXPECT_EQ(sink.starved_cycles(), 1u);
  EXPECT_EQ(source.busy_cycles(), n);
  // The producer waits 1.5 of its cycles per item on the FIFO's write port.
  EXPECT_NEAR(static_cast<double>(source.blocked_cycles()), 1.5 * static_cast<double>(n), 2.0);
  EXPECT_EQ(source.total_cycles(), engine.cycles(fast));
  EXPECT_EQ(sink.total_cycles(), engine.cycles(slow));
  expect_accounts_for(source, engine);
  expect_accounts_for(sink, engine);
}

// A fractional period (1500 MHz) against a whole one: the consumer's edges fall between the
// producer's, and the run still accounts every cycle of both clocks.
TEST(Unit, FractionalClocksAccountEveryCycle) {
  const std::uint64_t n = 999;
  Engine engine;
  const ClockDomain shader("shader", 1500.0), core("core", 1000.0);
  Fifo<int> fifo(engine, "fifo", core, {16, 2, 1});
  Source source(engine, "source", shader, fifo, n, Rate{1, 1}, index_item);
  Sink sink(engine, "sink", core, fifo, Rate{1, 1});
  engine.run();
  EXPECT_EQ(sink.consumed(), n);
  // The 1 GHz FIFO and sink are the bottleneck: one item per ns after the 2-cycle latency.
  EXPECT_NEAR(static_cast<double>(engine.cycles(core)), n + 3.0, 2.0);
  expect_accounts_for(source, engine);
  expect_accounts_for(sink, engine);
}

class Impatient : public Unit {
 public:
  using Unit::Unit;
  Next step(Cycle now) override { return wait_until(State::busy, now, wake_never); }
};

TEST(Unit, AWakeUpNotLaterThanTheStepIsAnInternalError) {
  Engine engine;
  const ClockDomain core("core", 1000.0);
  Impatient unit(engine, "impatient", core);
  EXPECT_THROW(engine.run(), InternalError);
}

// Stopping at a cycle limit and resuming gives the run an uninterrupted one gives; at the limit,
// every unit has been accounted up to it.
TEST(Unit, RunsStopAtALimitAndResumeExactly) {
  struct Run {
    Cycle cycles;
    std::uint64_t events;
    std::vector<Cycle> counts;
  };
  auto run = [](bool interrupted) {
    Engine engine;
    const ClockDomain core("core", 1000.0);
    Fifo<int> a(engine, "a", core, {4, 2, 1}), b(engine, "b", core, {3, 1, 2});
    Source source(engine, "source", core, a, 500, Rate{1, 1}, index_item);
    Stage stage(engine, "stage", core, a, b, Rate{2, 3}, 4, [](int x) { return x + 1; });
    Sink sink(engine, "sink", core, b, Rate{1, 2});
    if (interrupted) {
      const RunResult first = engine.run_cycles(core, 300);
      EXPECT_TRUE(first.hit_limit);
      EXPECT_EQ(engine.cycles(core), 300u);
      for (const Unit* u : {static_cast<const Unit*>(&source), static_cast<const Unit*>(&stage),
                            static_cast<const Unit*>(&sink)}) {
        EXPECT_EQ(u->total_cycles(), 300u) << u->name();
      }
    }
    engine.run();
    return Run{engine.cycles(core),
               engine.events(),
               {source.busy_cycles(), source.starved_cycles(), source.blocked_cycles(),
                stage.busy_cycles(), stage.starved_cycles(), stage.blocked_cycles(),
                sink.busy_cycles(), sink.starved_cycles(), sink.blocked_cycles()}};
  };
  const Run whole = run(false), resumed = run(true);
  EXPECT_EQ(resumed.cycles, whole.cycles);
  EXPECT_EQ(resumed.events, whole.events);
  EXPECT_EQ(resumed.counts, whole.counts);
}

// A limit inside a cycle of the FIFO's slower clock: the FIFO's occupancy still accounts every
// one of its cycles, once, and the consumer's run is that of an uninterrupted run.
TEST(Unit, ALimitInsideAnotherClocksCycleResumesCleanly) {
  auto run = [](bool interrupted) {
    Engine engine;
    const ClockDomain fast("core", 1000.0), slow("memory", 400.0);
    Fifo<int> fifo(engine, "fifo", slow, {3, 2, 1});
    Source source(engine, "source", fast, fifo, 300, Rate{1, 1}, index_item);
    Sink sink(engine, "sink", slow, fifo, Rate{1, 2});
    if (interrupted) {
      for (Cycle limit = 101; limit < 1500; limit += 101) engine.run_cycles(fast, limit);
    }
    engine.run();
    std::uint64_t occupancy_total = 0;
    for (const auto c : fifo.occupancy_cycles()) occupancy_total += c;
    EXPECT_EQ(occupancy_total, engine.cycles(slow));
    expect_accounts_for(source, engine);
    expect_accounts_for(sink, engine);
    return std::vector<Cycle>{engine.cycles(slow), sink.busy_cycles(), sink.starved_cycles(),
                              source.busy_cycles(), source.blocked_cycles()};
  };
  EXPECT_EQ(run(true), run(false));
}

// Slices run with advance (no settling between them), one of them ending inside a cycle of the
// slower clock, then a run: every statistic is that of one uninterrupted run.
TEST(Unit, SlicesAdvancedWithoutSettlingEndAsOneRun) {
  auto run = [](bool sliced) {
    Engine engine;
    const ClockDomain fast("core", 1000.0), slow("memory", 400.0);
    Fifo<int> a(engine, "a", fast, {4, 2, 1}), b(engine, "b", slow, {3, 1, 2});
    Source source(engine, "source", fast, a, 400, Rate{1, 1}, index_item);
    Stage stage(engine, "stage", fast, a, b, Rate{2, 3}, 4, [](int x) { return x + 1; });
    Sink sink(engine, "sink", slow, b, Rate{1, 2});
    if (sliced) {
      for (Cycle limit = 7; limit < 1500; limit += 37) {
        const RunResult slice = engine.advance(fast.time_of(limit) + 1);  // inside slow cycles
        EXPECT_TRUE(slice.hit_limit);
      }
    }
    engine.run();
    std::vector<std::uint64_t> all{engine.cycles(slow), engine.events()};
    for (const Unit* u : {static_cast<const Unit*>(&source), static_cast<const Unit*>(&stage),
                          static_cast<const Unit*>(&sink)}) {
      all.insert(all.end(), {u->busy_cycles(), u->starved_cycles(), u->blocked_cycles()});
    }
    for (const FifoBase* f : {static_cast<const FifoBase*>(&a), static_cast<const FifoBase*>(&b)})
      all.insert(all.end(), f->occupancy_cycles().begin(), f->occupancy_cycles().end());
    return all;
  };
  EXPECT_EQ(run(true), run(false));
}

// A unit busy for its last cycles with no event to end them: the run lasts until they end, and
// a limit inside them cuts the run there, to be resumed.
class Finisher : public Unit {
 public:
  using Unit::Unit;
  Next step(Cycle) override { return busy_then(100, done()); }
};

TEST(Unit, CommittedBusyCyclesEndTheRun) {
  {
    Engine engine;
    const ClockDomain core("core", 1000.0);
    Finisher unit(engine, "finisher", core);
    const RunResult result = engine.run();
    EXPECT_EQ(result.events, 1u);
    EXPECT_FALSE(result.hit_limit);
    EXPECT_EQ(engine.cycles(core), 100u);
    EXPECT_EQ(unit.busy_cycles(), 100u);
    EXPECT_EQ(unit.starved_cycles(), 0u);
  }
  {
    Engine engine;
    const ClockDomain core("core", 1000.0);
    Finisher unit(engine, "finisher", core);
    const RunResult first = engine.run_cycles(core, 40);
    EXPECT_TRUE(first.hit_limit);
    EXPECT_EQ(unit.busy_cycles(), 40u);
    EXPECT_EQ(engine.pending(), 0u);
    const RunResult second = engine.run();
    EXPECT_FALSE(second.hit_limit);
    EXPECT_EQ(engine.cycles(core), 100u);
    EXPECT_EQ(unit.busy_cycles(), 100u);
  }
}

}  // namespace
}  // namespace blursim::kernel
