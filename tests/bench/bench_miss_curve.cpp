// A miss curve's cost: the eleven fully associative LRU capacities of miss_curves.yaml (16 to
// 16,384 quads) over one stream of lookups, as eleven MemoCaches each looking every key up
// (what cache variants cost before run --variants stacked them) and as one LruStack (what they
// cost now, lru_stack.hpp). Rates are stream lookups per CPU second, all eleven capacities
// answered; compare the two in the same run.
//
// Stream: 2^21 lookups, each with probability 3/4 a repeat of one of the last 32,768 keys
// (nearer ones likelier, so every capacity of the curve sees a different hit rate), else a new key.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "models/cache/lru_stack.hpp"
#include "models/cache/memo_cache.hpp"
#include "models/common/split_mix64.hpp"

namespace {

using blursim::cache::QuadKey;

const std::vector<std::uint32_t> kCapacities = {16,   32,   64,   128,  256,  512,
                                                1024, 2048, 4096, 8192, 16384};

const std::vector<QuadKey>& stream() {
  static const std::vector<QuadKey> keys = [] {
    blursim::SplitMix64 rng(7);
    std::vector<QuadKey> out;
    std::uint32_t fresh = 0;
    for (std::size_t i = 0; i < (std::size_t{1} << 21); ++i) {
      const std::uint64_t r = rng.next();
      if (!out.empty() && (r & 3) != 0) {
        // Depth 2^k · (1 + fraction) for k uniform in 0..14: log-uniform up to 32,768.
        const std::uint64_t k = (r >> 2) % 15;
        const std::uint64_t back = (std::uint64_t{1} << k) + ((r >> 8) & ((1u << k) - 1));
        out.push_back(out[out.size() - 1 - std::min<std::uint64_t>(back - 1, out.size() - 1)]);
      } else {
        ++fresh;
        out.push_back({fresh / 4096, fresh % 4096 / 64, static_cast<std::int32_t>(fresh % 8),
                       static_cast<std::int32_t>(fresh / 8 % 8)});
      }
    }
    return out;
  }();
  return keys;
}

void BM_ElevenMemoCaches(benchmark::State& state) {
  const std::vector<QuadKey>& keys = stream();
  std::uint64_t hits = 0;
  for (auto _ : state) {
    std::vector<blursim::cache::MemoCache> caches;
    for (const std::uint32_t c : kCapacities)
      caches.emplace_back(blursim::cache::MemoCacheConfig{c});
    for (const QuadKey& key : keys)
      for (auto& cache : caches) hits += cache.lookup(key) == blursim::cache::Outcome::hit;
  }
  benchmark::DoNotOptimize(hits);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * keys.size()));
}
BENCHMARK(BM_ElevenMemoCaches)->Unit(benchmark::kMillisecond);

void BM_OneLruStack(benchmark::State& state) {
  const std::vector<QuadKey>& keys = stream();
  std::uint64_t levels = 0;
  for (auto _ : state) {
    blursim::cache::LruStack stack(kCapacities);
    for (const QuadKey& key : keys) levels += stack.access(key).level;
  }
  benchmark::DoNotOptimize(levels);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * keys.size()));
}
BENCHMARK(BM_OneLruStack)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
