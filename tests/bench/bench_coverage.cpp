// 5D coverage tests per second, per test path (2d, time, lens, 5d) and for a mix, on random
// on-screen triangles and samples aimed near them, reported as items_per_second:
//   BM_CoverageTests   the scalar CoverageTester::test, one sample at a time (it stops at the first
//                      edge a sample fails);
//   BM_CoverageBatch   CoverageTester::test_batch, what the rasterizer runs: batches of
//                      kBatchSamples samples per triangle on each vectorised path the CPU has
//                      (isa: 0 sse2, 1 avx, 2 avx2, 3 avx512), every operation of the test on
//                      every lane, so ops_per_test is exact there.
//
// Counters:
//   ops_per_test      float operations one test performs on its path, counted from the algorithm
//                     (the per-sample edge setup of the blurred paths plus the three edge values,
//                     the barycentrics, w and depth);
//   arith_limit_per_s the tests per second this host could reach if it did nothing but those
//                     operations at its measured scalar float throughput (a calibration loop of
//                     independent multiplies and adds in this program, per CPU second): the
//                     arithmetic limit of a scalar implementation (SIMD over samples would raise
//                     it);
//   of_arith_limit    items_per_second / arith_limit_per_s;
//   fma_limit_per_s   the tests per second at this host's measured vector FMA throughput (a
//                     calibration loop of independent 8-wide AVX2 fused multiply-adds, each lane's
//                     counted as two operations, a multiply and an add, as ops_per_test counts
//                     them) and ops_per_test operations per test: the limit of a kernel
//                     vectorised over samples that pairs every multiply with an add (0 on a CPU
//                     without AVX2; a CPU with adders beside its FMA units can pass it);
//   of_fma_limit      items_per_second / fma_limit_per_s (the kernel's target is 0.25);
//   covered_fraction  share of the tests that cover their sample.
// ops_per_test counts a test that runs to the end (covered); a sample rejected at its first or
// second edge does less, so with mostly rejected samples (as in rasterization) of_arith_limit can
// exceed 1: the limit is that of a covered sample, i.e. a lower bound of the true limit.
#include <benchmark/benchmark.h>
#include <immintrin.h>

#include <cstdint>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "models/common/isa.hpp"
#include "models/raster/coverage.hpp"

namespace {

using blursim::geometry::EffectSwitches;
using blursim::geometry::TestPath;
using blursim::raster::CoverageTester;
using blursim::raster::SampleBatch;
using blursim::raster::SampleHit;

constexpr int kTriangles = 256;
constexpr int kSamplesPerTriangle = 16;
constexpr int kBatchSamples = 128;  // about what a tile's walk hands the batch test

struct Work {
  std::vector<CoverageTester> testers;
  std::vector<float> samples;  // x, y, u, v, t per sample
};

Work make_work(int path, std::uint64_t seed, int samples_per_triangle = kSamplesPerTriangle) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> U(0.0f, 1.0f);
  Work w;
  for (int n = 0; n < kTriangles; ++n) {
    const int p = path >= 0 ? path : static_cast<int>(rng() % 4);
    glm::vec4 a[3], b[3];
    const float cx = U(rng) * 1.6f - 0.8f, cy = U(rng) * 1.6f - 0.8f;
    for (int i = 0; i < 3; ++i) {
      const float depth = 1.0f + 3.0f * U(rng);
      a[i] = glm::vec4((cx + 0.2f * (U(rng) - 0.5f)) * depth, (cy + 0.2f * (U(rng) - 0.5f)) * depth,
                       0.5f * depth, depth);
      b[i] = a[i] + glm::vec4(0.3f * (U(rng) - 0.5f), 0.3f * (U(rng) - 0.5f), 0.0f,
                              0.2f * (U(rng) - 0.5f));
    }
    const auto lens = blursim::geometry::make_lens_shear(1.5f, 1.5f, 0.1f, 2.0f);
    const EffectSwitches fx{(p & 1) != 0, (p & 2) != 0, true};
    w.testers.emplace_back(
        blursim::geometry::make_triangle(a[0], a[1], a[2], b[0], b[1], b[2], lens, fx, 0.5f), 0.05f,
        false);
  }
  // Each triangle gets its own samples, uniform over the box its vertices are drawn from (so
  // that a realistic share is covered, as in a tile walk of its bounds).
  for (int n = 0; n < kTriangles; ++n) {
    const glm::vec4 c = w.testers[static_cast<std::size_t>(n)].triangle().open[0];
    const float cx = c.x / c.w, cy = c.y / c.w;
    for (int s = 0; s < samples_per_triangle; ++s) {
      float u, v;
      do {
        u = 2 * U(rng) - 1;
        v = 2 * U(rng) - 1;
      } while (u * u + v * v > 1);
      w.samples.insert(w.samples.end(), {cx + 0.3f * (U(rng) - 0.5f), cy + 0.3f * (U(rng) - 0.5f),
                                         u, v, U(rng) * 0.999f});
    }
  }
  return w;
}

// Float operations of one test on each path, counted from coverage.cpp's algorithm.
double ops_per_test(int path) {
  const double edges = 3 * 4;               // three edge values n·(x, y, 1): 2 mul + 2 add
  const double finish = 2 + 1 + 3 + 5 + 6;  // sum, 1/sum, barycentrics, w, depth (z·b, /w)
  if (path == 0) return edges + finish;
  double setup = 3 * 9 + 5;          // three cross products and the orientation dot
  if (path & 1) setup += 3 * 4 * 2;  // lerp of three vertices (4 components, sub + mul-add)
  if (path & 2) setup += 3 * 2 * 3;  // lens shear of x and y: (w − F), ·k·u, +
  return edges + finish + setup;
}

// Measured scalar float operations per CPU second: 12 independent chains of a multiply and an
// add (kept scalar and in registers by an empty asm barrier, so the compiler cannot vectorise or
// fold them), timed in process CPU time like items_per_second.
double host_flops() {
  static const double flops = [] {
    volatile float seed = 1.0000001f;
    float a[12];
    for (int i = 0; i < 12; ++i) a[i] = seed + static_cast<float>(i);
    const float m = seed, c = 1e-7f;
    constexpr long kIter = 20'000'000;
    const std::clock_t t0 = std::clock();
    for (long k = 0; k < kIter; ++k)
      for (float& x : a) {
        x = x * m + c;
        asm("" : "+x"(x));
      }
    const double s = static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
    float sum = 0;
    for (float x : a) sum += x;
    benchmark::DoNotOptimize(sum);
    return 2.0 * 12 * kIter / s;
  }();
  return flops;
}

// 8-wide FMA lane-operations per CPU second: ten independent accumulator chains hide the FMA
// latency on two FMA ports. Compiled for AVX2 + FMA only here; called only where the CPU has both.
__attribute__((target("avx2,fma"))) double avx2_fma_lanes_per_second() {
  constexpr int kChains = 10;
  constexpr long kIter = 20'000'000;
  __m256 acc[kChains];  // NOLINT(*-avoid-c-arrays): std::array drops __m256's alignment attribute
  for (int i = 0; i < kChains; ++i) acc[i] = _mm256_set1_ps(1.0f + 0.001f * static_cast<float>(i));
  const __m256 m = _mm256_set1_ps(0.9999999f), c = _mm256_set1_ps(1e-7f);
  const std::clock_t t0 = std::clock();
  for (long k = 0; k < kIter; ++k) {
    for (int i = 0; i < kChains; ++i) {
      acc[i] = _mm256_fmadd_ps(acc[i], m, c);
      asm("" : "+x"(acc[i]));
    }
  }
  const double s = static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
  float sum = 0;
  for (const __m256& a : acc) {
    alignas(32) float lanes[8];
    _mm256_store_ps(lanes, a);
    for (float x : lanes) sum += x;
  }
  benchmark::DoNotOptimize(sum);
  return 8.0 * kChains * static_cast<double>(kIter) / s;
}

double host_fma_lanes() {
  static const double lanes = [] {
    __builtin_cpu_init();
    if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma")) return 0.0;
    return avx2_fma_lanes_per_second();
  }();
  return lanes;
}

// The mean operations of a test on `path` (-1: the mix of all four).
double mean_ops_per_test(int path) {
  if (path >= 0) return ops_per_test(path);
  double ops = 0;
  for (int p = 0; p < 4; ++p) ops += ops_per_test(p) / 4;
  return ops;
}

std::string path_label(int path) {
  return path < 0 ? "mix" : blursim::geometry::test_path_name(static_cast<TestPath>(path));
}

// items_per_second from `tests` tests, ops_per_test, and the FMA limit with the share reached.
void count_tests(benchmark::State& state, int path, double tests) {
  state.SetItemsProcessed(static_cast<std::int64_t>(tests));
  const double ops = mean_ops_per_test(path);
  state.counters["ops_per_test"] = ops;
  const double fma_limit = 2.0 * host_fma_lanes() / ops;
  state.counters["fma_limit_per_s"] = fma_limit;
  state.counters["of_fma_limit"] =
      benchmark::Counter(fma_limit > 0 ? tests / fma_limit : 0.0, benchmark::Counter::kIsRate);
}

void BM_CoverageTests(benchmark::State& state) {
  const int path = static_cast<int>(state.range(0));  // -1: a mix of all paths
  const Work w = make_work(path, 42);
  std::size_t covered = 0, round = 0;
  SampleHit hit;
  for (auto _ : state) {
    const float* p = &w.samples[5 * round];
    for (const auto& t : w.testers) {
      covered += t.test(p[0], p[1], p[2], p[3], p[4], hit) == blursim::raster::TestResult::covered;
      p += 5 * kSamplesPerTriangle;
    }
    round = round + 1 == kSamplesPerTriangle ? 0 : round + 1;
    benchmark::DoNotOptimize(covered);
    benchmark::DoNotOptimize(hit);
  }
  const double tests =
      static_cast<double>(state.iterations()) * static_cast<double>(w.testers.size());
  count_tests(state, path, tests);
  const double limit = host_flops() / mean_ops_per_test(path);
  state.counters["arith_limit_per_s"] = limit;
  state.counters["of_arith_limit"] = benchmark::Counter(tests / limit, benchmark::Counter::kIsRate);
  state.counters["covered_fraction"] = static_cast<double>(covered) / tests;
  state.SetLabel(path_label(path));
}

BENCHMARK(BM_CoverageTests)->ArgName("path")->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Arg(-1);

void BM_CoverageBatch(benchmark::State& state) {
  const int path = static_cast<int>(state.range(0));
  const auto isa = static_cast<blursim::Isa>(state.range(1));
  if (isa > blursim::detected_isa()) {
    state.SkipWithError("this CPU lacks the instruction set");
    return;
  }
  blursim::limit_isa(isa);
  const Work w = make_work(path, 42, kBatchSamples);
  std::vector<SampleBatch> batches(w.testers.size());
  for (std::size_t n = 0; n < batches.size(); ++n) {
    SampleBatch& b = batches[n];
    b.resize(kBatchSamples);
    b.size = kBatchSamples;
    for (std::size_t i = 0; i < kBatchSamples; ++i) {
      const float* p = &w.samples[5 * (n * kBatchSamples + i)];
      b.x[i] = p[0], b.y[i] = p[1], b.u[i] = p[2], b.v[i] = p[3], b.t[i] = p[4];
    }
  }
  std::uint64_t covered = 0;
  for (auto _ : state) {
    for (std::size_t n = 0; n < batches.size(); ++n) {
      w.testers[n].test_batch(batches[n]);
      covered += batches[n].covered[n % kBatchSamples];
    }
    benchmark::DoNotOptimize(covered);
  }
  blursim::limit_isa(blursim::kWidestIsa);
  count_tests(state, path,
              static_cast<double>(state.iterations()) * static_cast<double>(batches.size()) *
                  kBatchSamples);
  state.SetLabel(path_label(path) + " " + std::string(blursim::isa_name(isa)));
}

BENCHMARK(BM_CoverageBatch)->ArgNames({"path", "isa"})->ArgsProduct({{0, 3, -1}, {0, 1, 2, 3}});

}  // namespace

BENCHMARK_MAIN();
