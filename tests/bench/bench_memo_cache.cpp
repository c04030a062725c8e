// Lookups per second of the memoization cache, for every policy, fully associative and 16-way, at
// capacities 64 .. 2^20 quads. Lookups are O(1) in the capacity, so `ratio_to_c64` (this rate over
// the rate at capacity 64 with the same policy and associativity, measured in the same run) should
// stay near 1; what remains at 2^20 is the host's memory hierarchy (the cache's tables outgrow
// the host's caches), not the model's algorithm.
//
// Stream: 75% repeats of one of the last 64 new keys (neighbouring samples revisiting quads), 25%
// uniform draws from a pool of 2·capacity keys, so each capacity sees a similar mix of hits and
// evicting misses. Rates are per CPU second.
#include <benchmark/benchmark.h>

#include "tests/bench/bench_main.hpp"

#include <ctime>
#include <map>
#include <memory>
#include <string>
#include <utility>

#include "models/cache/memo_cache.hpp"
#include "models/common/split_mix64.hpp"

namespace {

using blursim::cache::MemoCache;
using blursim::cache::MemoCacheConfig;
using blursim::cache::Outcome;
using blursim::cache::QuadKey;

// Generated as it is consumed, so the stream is long enough to cycle a 2^20-quad cache; the
// generator's cost is the same at every capacity.
class KeyStream {
 public:
  explicit KeyStream(std::uint32_t capacity) : pool_(2ull * capacity) {}

  QuadKey next() {
    const std::uint64_t r = rng_.next();
    if ((r & 3) != 0) return recent_[(r >> 2) & 63];
    const std::uint64_t i = (r >> 8) % pool_;
    const QuadKey key{0, static_cast<std::uint32_t>(i / 64), static_cast<std::int32_t>(i % 8),
                      static_cast<std::int32_t>(i / 8 % 8)};
    recent_[head_++ & 63] = key;
    return key;
  }

 private:
  std::uint64_t pool_;
  blursim::SplitMix64 rng_{2024};
  QuadKey recent_[64] = {};
  std::uint32_t head_ = 0;
};

// One warmed-up cache and its stream, kept across the repeated calls Google Benchmark makes for
// one benchmark and replaced when the next benchmark starts (a 2^20-quad cache is tens of MB).
struct Workload {
  std::string name;
  std::unique_ptr<MemoCache> cache;
  std::unique_ptr<KeyStream> stream;
};

Workload& workload(const std::string& name, const MemoCacheConfig& config) {
  static Workload current;
  if (current.name != name) {
    current.cache.reset();
    current.name = name;
    current.cache = std::make_unique<MemoCache>(config);
    current.stream = std::make_unique<KeyStream>(config.capacity);
    // Until full and in steady state: every fourth access draws from the pool.
    for (std::uint64_t i = 0; i < 16ull * config.capacity + 100000; ++i) {
      current.cache->lookup(current.stream->next());
    }
  }
  return current;
}

// This thread's CPU time: other jobs on a shared host inflate wall time far more than CPU time.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::map<std::pair<std::string, std::uint32_t>, double>& baseline_rates() {
  static std::map<std::pair<std::string, std::uint32_t>, double> rates;
  return rates;
}

void lookups(benchmark::State& state, std::string name, MemoCacheConfig config) {
  Workload& w = workload(name, config);
  MemoCache& cache = *w.cache;
  KeyStream& stream = *w.stream;
  const std::uint64_t hits_before = cache.counters().hits;
  const double start = thread_cpu_seconds();
  for (auto _ : state) benchmark::DoNotOptimize(cache.lookup(stream.next()));
  const double elapsed = thread_cpu_seconds() - start;

  const auto n = static_cast<double>(state.iterations());
  const double rate = n / elapsed;
  state.counters["lookups_per_s"] = rate;
  state.counters["hit_rate"] = static_cast<double>(cache.counters().hits - hits_before) / n;
  auto& baselines = baseline_rates();
  const auto key = std::make_pair(config.policy, config.ways);
  if (config.capacity == 64) baselines[key] = rate;  // the last (reported) call wins
  if (baselines.count(key) != 0) state.counters["ratio_to_c64"] = rate / baselines[key];
}

void register_all() {
  for (const std::string& policy : blursim::cache::ReplacementPolicyRegistry::names()) {
    for (const std::uint32_t ways : {0u, 16u}) {
      for (const std::uint32_t capacity : {64u, 1024u, 16384u, 1u << 20}) {
        MemoCacheConfig config;
        config.capacity = capacity;
        config.ways = ways;
        config.policy = policy;
        config.seed = 1;
        const std::string name = "MemoCacheLookup/" + policy +
                                 (ways == 0 ? "/fully_assoc" : "/16way") + "/C" +
                                 std::to_string(capacity);
        benchmark::RegisterBenchmark(name.c_str(), lookups, name, config);
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  return blursim::bench::run_benchmarks(argc, argv, register_all);
}
