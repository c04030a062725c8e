// Events per second of the discrete-event kernel (sim/kernel), per CPU second.
//
// EventQueue/<queue>/<pending>: the hold model (pop the first event, push one a small random
// delay later) with a fixed number of pending events, for the kernel's 4-ary heap, binary and
// 8-ary heaps, and std::priority_queue on the same order; `ratio_to_std` is the rate over
// std::priority_queue's at the same size in this run. A timed pipeline keeps about one event per
// unit pending, so the sizes that matter are the small ones.
//
// Pipeline/<shape>/<stages>: whole runs of Source -> stages -> Sink with FIFOs between, every
// event a unit step that moves items through FIFOs (the kernel's real work per event).
// `events_per_s` is the kernel's throughput; `items_per_s` the items delivered per CPU second;
// `of_queue_rate` the events/s over the bare 4-ary heap's at 16 pending events in this run, i.e.
// the share of an event's cost that is the queue rather than the unit and FIFO bookkeeping.
//   balanced:    every stage one item per cycle: every unit busy every cycle;
//   bottleneck:  one stage in the middle at one item per 4 cycles: the others block or starve and
//                sleep, which event skipping makes cheap.
#include <benchmark/benchmark.h>

#include "tests/bench/bench_main.hpp"

#include <cstdint>
#include <ctime>
#include <functional>
#include <map>
#include <memory>
#include <queue>
#include <random>
#include <string>
#include <vector>

#include "sim/kernel/event_queue.hpp"
#include "sim/kernel/fifo.hpp"
#include "sim/kernel/stages.hpp"

namespace {

namespace k = blursim::kernel;

// This thread's CPU time: other jobs on a shared host inflate wall time far more than CPU time.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Delays in ps as a pipeline's are: mostly the next cycle or a few, sometimes far.
std::vector<k::Time> delay_table() {
  std::mt19937_64 rng(42);
  std::vector<k::Time> delays(4096);
  for (auto& d : delays) {
    const std::uint64_t r = rng() % 100;
    d = 1000 * (r < 70 ? 1 : r < 95 ? 1 + rng() % 16 : 1 + rng() % 10000);
  }
  return delays;
}

struct StdQueue {
  struct Later {
    bool operator()(const k::Event& a, const k::Event& b) const { return k::runs_before(b, a); }
  };
  std::priority_queue<k::Event, std::vector<k::Event>, Later> queue;
  std::uint64_t sequence = 0;
  void push(k::Time t, k::Priority p, k::EventTarget* target) {
    queue.push({t, (std::uint64_t{p} << k::Event::kSequenceBits) | sequence++, target, 0, 0});
  }
  k::Event pop() {
    const k::Event e = queue.top();
    queue.pop();
    return e;
  }
};

template <class Queue>
struct HeapQueue {
  Queue queue;
  void push(k::Time t, k::Priority p, k::EventTarget* target) { queue.push(t, p, target); }
  k::Event pop() { return queue.pop(); }
};

std::map<std::size_t, double>& std_rates() {
  static std::map<std::size_t, double> rates;
  return rates;
}
double& heap4_rate_at_16() {
  static double rate = 0.0;
  return rate;
}

template <class Queue>
void hold(benchmark::State& state, std::size_t pending, bool is_std, bool is_heap4) {
  const std::vector<k::Time> delays = delay_table();
  Queue q;
  std::size_t next_delay = 0;
  for (std::size_t i = 0; i < pending; ++i) {
    q.push(delays[next_delay++ % delays.size()], static_cast<k::Priority>(i % 4), nullptr);
  }
  const double start = thread_cpu_seconds();
  for (auto _ : state) {
    const k::Event e = q.pop();
    q.push(e.time + delays[next_delay++ & 4095], e.priority(), e.target);
    benchmark::DoNotOptimize(e);
  }
  const double rate = static_cast<double>(state.iterations()) / (thread_cpu_seconds() - start);
  state.counters["events_per_s"] = rate;
  if (is_std) std_rates()[pending] = rate;  // the last (reported) call wins
  if (is_heap4 && pending == 16) heap4_rate_at_16() = rate;
  if (std_rates().count(pending) != 0) state.counters["ratio_to_std"] = rate / std_rates()[pending];
}

// One pipeline run: source -> `stages` stages -> sink, FIFOs of depth 8 and latency 2.
struct PipelineOutcome {
  std::uint64_t events;
  std::uint64_t items;
};
PipelineOutcome run_pipeline(int stages, bool bottleneck, std::uint64_t items) {
  k::Engine engine;
  const k::ClockDomain core("core", 1000.0);
  std::vector<std::unique_ptr<k::Fifo<std::uint32_t>>> fifos;
  for (int i = 0; i <= stages; ++i) {
    fifos.push_back(std::make_unique<k::Fifo<std::uint32_t>>(engine, "fifo.f" + std::to_string(i),
                                                             core, k::FifoConfig{8, 2, 1}));
  }
  auto add = [](std::uint32_t x) { return x + 1; };
  using StageUnit = k::Stage<std::uint32_t, std::uint32_t, decltype(add)>;
  std::vector<std::unique_ptr<StageUnit>> units;
  k::Source source(engine, "unit.source", core, *fifos[0], items, k::Rate{1, 1},
                   [](std::uint64_t i) { return static_cast<std::uint32_t>(i); });
  for (int i = 0; i < stages; ++i) {
    const k::Rate rate = bottleneck && i == stages / 2 ? k::Rate{1, 4} : k::Rate{1, 1};
    units.push_back(std::make_unique<StageUnit>(engine, "unit.s" + std::to_string(i), core,
                                                *fifos[i], *fifos[i + 1], rate, 3, add));
  }
  std::uint64_t checksum = 0;
  k::Sink sink(engine, "unit.sink", core, *fifos[stages], k::Rate{1, 1},
               [&checksum](std::uint32_t x, k::Cycle) { checksum += x; });
  const k::RunResult result = engine.run();
  benchmark::DoNotOptimize(checksum);
  return {result.events, sink.consumed()};
}

void pipeline(benchmark::State& state, int stages, bool bottleneck) {
  const std::uint64_t items = 200'000;
  std::uint64_t events = 0, delivered = 0;
  const double start = thread_cpu_seconds();
  for (auto _ : state) {
    const PipelineOutcome outcome = run_pipeline(stages, bottleneck, items);
    events += outcome.events;
    delivered += outcome.items;
  }
  const double elapsed = thread_cpu_seconds() - start;
  const double rate = static_cast<double>(events) / elapsed;
  state.counters["events_per_s"] = rate;
  state.counters["items_per_s"] = static_cast<double>(delivered) / elapsed;
  state.counters["events_per_item"] = static_cast<double>(events) / static_cast<double>(delivered);
  if (heap4_rate_at_16() > 0.0) state.counters["of_queue_rate"] = rate / heap4_rate_at_16();
}

void register_all() {
  for (const std::size_t pending : {16u, 256u, 4096u, 65536u}) {
    const std::string size = "/" + std::to_string(pending);
    benchmark::RegisterBenchmark(("EventQueue/std_priority_queue" + size).c_str(), hold<StdQueue>,
                                 pending, true, false);
    benchmark::RegisterBenchmark(("EventQueue/heap2" + size).c_str(),
                                 hold<HeapQueue<k::BasicEventQueue<2>>>, pending, false, false);
    benchmark::RegisterBenchmark(("EventQueue/heap4" + size).c_str(),
                                 hold<HeapQueue<k::BasicEventQueue<4>>>, pending, false, true);
    benchmark::RegisterBenchmark(("EventQueue/heap8" + size).c_str(),
                                 hold<HeapQueue<k::BasicEventQueue<8>>>, pending, false, false);
  }
  for (const bool bottleneck : {false, true}) {
    for (const int stages : {1, 8, 32}) {
      const std::string name = std::string("Pipeline/") + (bottleneck ? "bottleneck" : "balanced") +
                               "/" + std::to_string(stages);
      benchmark::RegisterBenchmark(name.c_str(), pipeline, stages, bottleneck)
          ->Unit(benchmark::kMillisecond);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  return blursim::bench::run_benchmarks(argc, argv, register_all);
}
