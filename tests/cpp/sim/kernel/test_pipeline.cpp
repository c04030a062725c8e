#include <gmock/gmock.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/kernel/fifo.hpp"
#include "sim/kernel/stages.hpp"
#include "sim/kernel/stats.hpp"
#include "tests/cpp/sim/kernel/kernel_test_support.hpp"

namespace blursim::kernel {
namespace {

using testing::expect_accounts_for;

struct StageSpec {
  Rate rate;
  Cycle latency;
};

struct PipelineSpec {
  Rate source_rate{2, 1};
  StageSpec a{{1, 1}, 5};
  StageSpec b{{1, 3}, 10};
  Rate sink_rate{4, 1};
  FifoConfig f1{16, 1, 2}, f2{16, 2, 1}, f3{16, 1, 1};
  std::uint64_t items = 1000;
  bool reverse_priorities = false;
};

struct LoggedEvent {
  Time time;
  std::uint64_t order;
  std::uint32_t tag, data;
  std::string target;
  bool operator==(const LoggedEvent&) const = default;
};

struct PipelineRun {
  Cycle cycles;
  std::uint64_t events;
  std::vector<Cycle> accounts;  // busy, starved, blocked of source, a, b, sink
  std::vector<int> delivered;
  std::vector<LoggedEvent> log;
  std::vector<std::uint64_t> occupancy;  // of f1, f2, f3 in turn
};

// source -> f1 -> a -> f2 -> b -> f3 -> sink; a adds 1000, b doubles.
PipelineRun run_pipeline(const PipelineSpec& spec, bool log = false) {
  Engine engine;
  const ClockDomain core("core", 1000.0);
  PipelineRun out;
  if (log) {
    engine.set_observer([&out](const Event& e) {
      const auto* unit = dynamic_cast<const Unit*>(e.target);
      out.log.push_back({e.time, e.order, e.tag, e.data, unit ? unit->name() : "?"});
    });
  }
  auto priority = [&](int position) {
    return static_cast<Priority>(spec.reverse_priorities ? 3 - position : position);
  };
  Fifo<int> f1(engine, "fifo.f1", core, spec.f1), f2(engine, "fifo.f2", core, spec.f2),
      f3(engine, "fifo.f3", core, spec.f3);
  Source source(
      engine, "unit.source", core, f1, spec.items, spec.source_rate,
      [](std::uint64_t i) { return static_cast<int>(i); }, priority(0));
  Stage a(
      engine, "unit.a", core, f1, f2, spec.a.rate, spec.a.latency, [](int x) { return x + 1000; },
      priority(1));
  Stage b(
      engine, "unit.b", core, f2, f3, spec.b.rate, spec.b.latency, [](int x) { return 2 * x; },
      priority(2));
  Sink sink(
      engine, "unit.sink", core, f3, spec.sink_rate,
      [&out](int x, Cycle) { out.delivered.push_back(x); }, priority(3));
  engine.run();
  out.cycles = engine.cycles(core);
  out.events = engine.events();
  for (const Unit* u : std::initializer_list<const Unit*>{&source, &a, &b, &sink}) {
    expect_accounts_for(*u, engine);
    out.accounts.insert(out.accounts.end(),
                        {u->busy_cycles(), u->starved_cycles(), u->blocked_cycles()});
  }
  for (const FifoBase* f : {&f1, &f2, &f3}) {
    out.occupancy.insert(out.occupancy.end(), f->occupancy_cycles().begin(),
                         f->occupancy_cycles().end());
  }
  stats::Registry registry;
  EXPECT_NO_THROW(engine.record_stats(registry, core));
  return out;
}

double items_per_cycle(Rate r) {
  return static_cast<double>(r.items) / r.cycles;
}

// The analytic bound of a pipeline with FIFOs deep enough for every stage's credits: the slowest
// stage sets the pace, and an item's trip adds every latency once: max(N / rate) + sum(latency).
TEST(Pipeline, ThreeStagesMatchTheAnalyticBound) {
  for (const bool reverse : {false, true}) {
    PipelineSpec spec;
    spec.reverse_priorities = reverse;
    const PipelineRun run = run_pipeline(spec);
    const double n = static_cast<double>(spec.items);
    const double pace =
        std::max({n / items_per_cycle(spec.source_rate), n / items_per_cycle(spec.a.rate),
                  n / items_per_cycle(spec.b.rate), n / items_per_cycle(spec.sink_rate)});
    const double latencies = static_cast<double>(
        spec.f1.latency + spec.a.latency + spec.f2.latency + spec.b.latency + spec.f3.latency);
    EXPECT_NEAR(static_cast<double>(run.cycles), pace + latencies, 3.0);
    ASSERT_EQ(run.delivered.size(), spec.items);
    for (std::size_t i = 0; i < run.delivered.size(); ++i) {
      ASSERT_EQ(run.delivered[i], 2 * (static_cast<int>(i) + 1000));
    }
    // b, the bottleneck, is busy for its whole share: 3 cycles per item.
    EXPECT_EQ(run.accounts[6], 3 * spec.items);
    // About one step per unit per item: the units waiting on b sleep rather than poll.
    EXPECT_LE(run.events, 4 * spec.items + 16);
  }
}

// Other paces: the bottleneck moves to the source, to a, to the sink.
TEST(Pipeline, TheSlowestStageSetsThePace) {
  PipelineSpec by_source;
  by_source.source_rate = {1, 4};
  PipelineSpec by_a;
  by_a.a = {{1, 5}, 2};
  PipelineSpec by_sink;
  by_sink.sink_rate = {1, 6};
  PipelineSpec fast;  // everything at one per cycle but the source, at two per cycle
  fast.b = {{1, 1}, 10};
  for (const PipelineSpec& spec : {by_source, by_a, by_sink, fast}) {
    const PipelineRun run = run_pipeline(spec);
    const double n = static_cast<double>(spec.items);
    const double pace =
        std::max({n / items_per_cycle(spec.source_rate), n / items_per_cycle(spec.a.rate),
                  n / items_per_cycle(spec.b.rate), n / items_per_cycle(spec.sink_rate)});
    const double latencies = static_cast<double>(
        spec.f1.latency + spec.a.latency + spec.f2.latency + spec.b.latency + spec.f3.latency);
    EXPECT_NEAR(static_cast<double>(run.cycles), pace + latencies, 6.0) << pace;
    EXPECT_EQ(run.delivered.size(), spec.items);
  }
}

TEST(Pipeline, IdenticalRunsGiveIdenticalEventLogs) {
  const PipelineRun first = run_pipeline(PipelineSpec{}, true);
  const PipelineRun second = run_pipeline(PipelineSpec{}, true);
  ASSERT_FALSE(first.log.empty());
  EXPECT_EQ(first.log.size(), first.events);
  EXPECT_EQ(first.log, second.log);
  EXPECT_EQ(first.accounts, second.accounts);
  EXPECT_EQ(first.occupancy, second.occupancy);
}

// Same-cycle steps see each other's FIFO changes only from the next instant, so the order in
// which units at one time are stepped (their priorities) cannot change a result.
TEST(Pipeline, ResultsDoNotDependOnStepOrder) {
  PipelineSpec spec;
  spec.f1 = {2, 1, 1};  // shallow FIFOs: producers and consumers meet in the same cycles
  spec.f2 = {1, 1, 1};
  spec.f3 = {3, 2, 1};
  const PipelineRun forward = run_pipeline(spec, true);
  spec.reverse_priorities = true;
  const PipelineRun reversed = run_pipeline(spec, true);
  EXPECT_NE(forward.log, reversed.log);  // the steps did run in another order
  EXPECT_EQ(forward.cycles, reversed.cycles);
  EXPECT_EQ(forward.accounts, reversed.accounts);
  EXPECT_EQ(forward.occupancy, reversed.occupancy);
  EXPECT_EQ(forward.delivered, reversed.delivered);
}

// The example at the top of sim/kernel/stages.hpp, verbatim: a consumer of one item per 3 cycles
// behind a FIFO of latency 2 takes L + k·N cycles.
TEST(Pipeline, TheHeaderExampleHoldsWhatItSays) {
  Engine engine;
  ClockDomain core("core", 1000.0);
  Fifo<int> link(engine, "fifo.link", core, {.depth = 4, .latency = 2, .bandwidth = 1});
  Source source(engine, "unit.source", core, link, 1000, Rate{1, 1},
                [](std::uint64_t i) { return static_cast<int>(i); });
  Sink sink(engine, "unit.sink", core, link, Rate{1, 3});
  engine.run();
  EXPECT_EQ(engine.cycles(core), 2u + 3u * 1000u);
  EXPECT_EQ(sink.busy_cycles(), 3000u);
  EXPECT_EQ(source.busy_cycles(), 1000u);
  expect_accounts_for(source, engine);
  expect_accounts_for(sink, engine);
}

}  // namespace
}  // namespace blursim::kernel
