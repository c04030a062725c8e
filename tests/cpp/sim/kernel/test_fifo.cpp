#include <gmock/gmock.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "models/common/errors.hpp"
#include "sim/kernel/fifo.hpp"
#include "sim/kernel/stages.hpp"
#include "sim/kernel/stats.hpp"
#include "tests/cpp/sim/kernel/kernel_test_support.hpp"

namespace blursim::kernel {
namespace {

using testing::ceil_div;
using testing::expect_accounts_for;

auto index_item = [](std::uint64_t i) { return static_cast<int>(i); };

// A source and a sink far faster than the FIFO, so the FIFO's bandwidth, latency and depth alone
// set the time: N items at bandwidth B take ceil(N / B) cycles to push and the last is visible L
// cycles after its push; the sink's last busy cycle ends one cycle after its last pop.
TEST(Fifo, LatencyAndBandwidthSetTheTime) {
  for (const std::uint32_t latency : {1u, 2u, 7u}) {
    for (const std::uint32_t bandwidth : {1u, 3u, 4u}) {
      for (const std::uint64_t n : {1ull, 10ull, 1001ull}) {
        Engine engine;
        const ClockDomain core("core", 1000.0);
        // D = B (L + 1) slots: L cycles in flight plus the cycle of the pop, at B per cycle.
        Fifo<int> fifo(engine, "fifo", core, {bandwidth * (latency + 1), latency, bandwidth});
        Source source(engine, "source", core, fifo, n, Rate{64, 1}, index_item);
        std::vector<int> seen;
        Sink sink(engine, "sink", core, fifo, Rate{64, 1},
                  [&seen](int item, Cycle) { seen.push_back(item); });
        engine.run();
        SCOPED_TRACE(::testing::Message() << "L " << latency << " B " << bandwidth << " N " << n);
        EXPECT_EQ(engine.cycles(core), ceil_div(n, bandwidth) + latency);
        EXPECT_EQ(sink.last_pop_cycle(), ceil_div(n, bandwidth) - 1 + latency);
        ASSERT_EQ(seen.size(), n);
        for (std::uint64_t i = 0; i < n; ++i) ASSERT_EQ(seen[i], static_cast<int>(i));
        EXPECT_EQ(source.busy_cycles(), ceil_div(n, bandwidth));
        EXPECT_EQ(source.blocked_cycles(), 0u);
        EXPECT_EQ(sink.busy_cycles(), ceil_div(n, bandwidth));
        EXPECT_EQ(sink.starved_cycles(), latency);
        expect_accounts_for(source, engine);
        expect_accounts_for(sink, engine);
        // At the end of a cycle: the items of the last L cycles' pushes (the oldest were just
        // popped).
        EXPECT_EQ(fifo.max_occupancy(),
                  std::min<std::uint64_t>(n, std::uint64_t{bandwidth} * latency));
      }
    }
  }
}

// With fewer slots than B (L + 1), a slot carries one item every L + 1 cycles: D / (L + 1) items
// per cycle.
TEST(Fifo, DepthBelowTheLatencyBandwidthProductLimitsThroughput) {
  const std::uint32_t latency = 3, bandwidth = 4, depth = 6;
  const std::uint64_t n = 1500;
  Engine engine;
  const ClockDomain core("core", 1000.0);
  Fifo<int> fifo(engine, "fifo", core, {depth, latency, bandwidth});
  Source source(engine, "source", core, fifo, n, Rate{64, 1}, index_item);
  Sink sink(engine, "sink", core, fifo, Rate{64, 1});
  engine.run();
  const double expected = static_cast<double>(n) * (latency + 1) / depth + latency;
  EXPECT_NEAR(static_cast<double>(engine.cycles(core)), expected, latency + 2.0);
  EXPECT_EQ(sink.consumed(), n);
  EXPECT_GT(source.blocked_cycles(), 0u);
  expect_accounts_for(source, engine);
  expect_accounts_for(sink, engine);
}

// The reference model of a fast producer (one item per cycle) into a consumer of one item every k
// cycles through a FIFO of depth D and latency L, by the FIFO's rules: the consumer pops item j
// when it is free and the item is visible; the producer pushes item i when the pop of item i - D
// is over (a slot frees after the instant of its pop).
struct BackpressureReference {
  std::vector<Cycle> push, pop;
  Cycle end;
};
BackpressureReference reference(std::uint64_t n, std::uint32_t depth, std::uint32_t latency,
                                std::uint32_t k) {
  BackpressureReference r;
  for (std::uint64_t i = 0; i < n; ++i) {
    Cycle p = i == 0 ? 0 : r.push[i - 1] + 1;
    if (i >= depth) p = std::max(p, r.pop[i - depth] + 1);
    r.push.push_back(p);
    Cycle s = p + latency;
    if (i > 0) s = std::max(s, r.pop[i - 1] + k);
    r.pop.push_back(s);
  }
  r.end = r.pop.back() + k;
  return r;
}

TEST(Fifo, BackpressureBlocksTheProducerAsTheFormulaSays) {
  for (const std::uint32_t depth : {1u, 2u, 4u, 16u}) {
    for (const std::uint32_t latency : {1u, 3u}) {
      for (const std::uint32_t k : {1u, 2u, 5u}) {
        // Either unit may be stepped first in a shared cycle: results must not change.
        for (const bool consumer_first : {false, true}) {
          const std::uint64_t n = 2000;
          Engine engine;
          const ClockDomain core("core", 1000.0);
          Fifo<int> fifo(engine, "fifo", core, {depth, latency, 1});
          const Priority producer_priority = consumer_first ? 1 : 0;
          Source source(engine, "source", core, fifo, n, Rate{1, 1}, index_item, producer_priority);
          std::vector<Cycle> pops;
          Sink sink(
              engine, "sink", core, fifo, Rate{1, k},
              [&pops](int, Cycle now) { pops.push_back(now); },
              static_cast<Priority>(1 - producer_priority));
          engine.run();
          SCOPED_TRACE(::testing::Message() << "D " << depth << " L " << latency << " k " << k
                                            << (consumer_first ? " consumer first" : ""));
          const BackpressureReference ref = reference(n, depth, latency, k);
          EXPECT_EQ(pops, ref.pop);
          EXPECT_EQ(engine.cycles(core), ref.end);
          EXPECT_EQ(source.busy_cycles(), n);
          EXPECT_EQ(source.blocked_cycles(), ref.push.back() + 1 - n);
          EXPECT_EQ(sink.busy_cycles(), k * n);
          expect_accounts_for(source, engine);
          expect_accounts_for(sink, engine);
          // A consumer that never starves after its first item runs at 1/k: L + k·N in total, and
          // the producer waits for it (k - 1) cycles of every k once the FIFO has filled.
          if (depth * k >= latency + 1 && k > 1) {
            EXPECT_EQ(engine.cycles(core), latency + k * n);
            const double blocked_share =
                static_cast<double>(source.blocked_cycles()) / (static_cast<double>(k * n));
            // The fill at the start and the drain at the end are worth about D + L cycles.
            EXPECT_NEAR(blocked_share, (k - 1.0) / k, (depth + latency + 3.0) / n);
          }
        }
      }
    }
  }
}

// One item in a FIFO of latency 3: occupancy 1 for cycles 0-2, popped in cycle 3, then 0 until
// the sink's busy cycle ends at 4. The histogram's weights are cycles and sum to the run.
TEST(Fifo, OccupancyIsTimeWeighted) {
  Engine engine;
  const ClockDomain core("core", 1000.0);
  Fifo<int> fifo(engine, "fifo.link", core, {4, 3, 1});
  Source source(engine, "unit.source", core, fifo, 1, Rate{1, 1}, index_item);
  Sink sink(engine, "unit.sink", core, fifo, Rate{1, 1});
  engine.run();
  EXPECT_EQ(engine.cycles(core), 4u);
  EXPECT_EQ(fifo.occupancy_cycles(), (std::vector<std::uint64_t>{1, 3, 0, 0, 0}));
  EXPECT_DOUBLE_EQ(fifo.mean_occupancy(), 0.75);

  stats::Registry registry;
  engine.record_stats(registry, core);
  const auto& h = registry.get_histogram("fifo.link.occupancy");
  EXPECT_EQ(h.buckets(), (std::vector<std::uint64_t>{1, 3, 0, 0, 0}));
  EXPECT_EQ(h.summary().count(), 4u);
  EXPECT_DOUBLE_EQ(h.summary().mean(), 0.75);
  EXPECT_EQ(registry.get_counter("fifo.link.pushes").value(), 1u);
  EXPECT_EQ(registry.get_counter("fifo.link.full_cycles").value(), 0u);
  EXPECT_EQ(registry.get_counter("cycles.total").value(), 4u);
  EXPECT_DOUBLE_EQ(registry.get_value("frame_time_ms").value(), 4e-6);
  EXPECT_EQ(registry.get_counter("unit.sink.busy").value(), 1u);
  EXPECT_EQ(registry.get_counter("unit.sink.starved").value(), 3u);
  EXPECT_DOUBLE_EQ(registry.get_value("unit.sink.utilization").value(), 0.25);
  EXPECT_EQ(registry.get_counter("unit.source.busy").value(), 1u);
}

// In steady backpressure the FIFO is full most of the time and the histogram shows it.
TEST(Fifo, OccupancyUnderBackpressureSumsToTheRun) {
  Engine engine;
  const ClockDomain core("core", 1000.0);
  Fifo<int> fifo(engine, "fifo", core, {8, 1, 1});
  Source source(engine, "source", core, fifo, 1000, Rate{1, 1}, index_item);
  Sink sink(engine, "sink", core, fifo, Rate{1, 4});
  engine.run();
  std::uint64_t total = 0;
  for (const auto c : fifo.occupancy_cycles()) total += c;
  EXPECT_EQ(total, engine.cycles(core));
  EXPECT_GT(fifo.occupancy_cycles()[8], engine.cycles(core) * 7 / 10);
  EXPECT_GT(fifo.mean_occupancy(), 7.0);
  EXPECT_EQ(fifo.pushes(), 1000u);
  EXPECT_EQ(fifo.pops(), 1000u);
}

class Manual : public Unit {
 public:
  using Unit::Unit;
  Next step(Cycle) override { return done(); }
};

TEST(Fifo, MisuseIsReported) {
  Engine engine;
  const ClockDomain core("core", 1000.0);
  EXPECT_THROW(Fifo<int>(engine, "f", core, {0, 1, 1}), UsageError);
  EXPECT_THROW(Fifo<int>(engine, "f", core, {1, 0, 1}), UsageError);
  EXPECT_THROW(Fifo<int>(engine, "f", core, {1, 1, 0}), UsageError);
  Fifo<int> fifo(engine, "f", core, {1, 1, 1});
  EXPECT_THROW(fifo.pop(), InternalError);
  EXPECT_THROW(static_cast<void>(fifo.front()), InternalError);
  fifo.push(1);
  EXPECT_TRUE(fifo.full());
  EXPECT_FALSE(fifo.can_push());
  EXPECT_FALSE(fifo.head_visible());  // never in the instant of its push
  EXPECT_THROW(fifo.push(2), InternalError);
  Manual a(engine, "a", core), b(engine, "b", core);
  fifo.set_producer(a);
  EXPECT_THROW(fifo.set_producer(b), InternalError);
}

}  // namespace
}  // namespace blursim::kernel
