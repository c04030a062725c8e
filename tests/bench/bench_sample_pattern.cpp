// Visibility samples per second of each sample pattern at 16 spp, for the dimension sets a frame
// can ask for (2D, motion only, defocus only, 5D) and with the tapered shapes (whose aperture warp
// runs a Newton iteration per sample). `ratio_to_random_2d` is this rate over the random pattern's
// 2D rate measured in the same run (the cheapest pattern: one hash per coordinate). Pixels are
// visited in raster order over a 256×256 window; rates are per CPU second.
#include <benchmark/benchmark.h>

#include "tests/bench/bench_main.hpp"

#include <ctime>
#include <string>
#include <vector>

#include "models/raster/sample_pattern.hpp"

namespace {

using blursim::raster::PatternKind;
using blursim::raster::PatternSettings;
using blursim::raster::Sample5D;
using blursim::raster::SampleDims;
using blursim::raster::SamplePattern;
using blursim::traces::ApertureShape;
using blursim::traces::ShutterShape;

// This thread's CPU time: other jobs on a shared host inflate wall time far more than CPU time.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double& random_2d_rate() {
  static double rate = 0.0;
  return rate;
}

void samples_per_second(benchmark::State& state, PatternSettings settings, SampleDims dims,
                        bool baseline) {
  const SamplePattern pattern(settings);
  std::vector<Sample5D> out(settings.spp);
  std::uint32_t pixel = 0;
  const double start = thread_cpu_seconds();
  for (auto _ : state) {
    pattern.pixel_samples(pixel & 255u, (pixel >> 8) & 255u, dims, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    ++pixel;
  }
  const double elapsed = thread_cpu_seconds() - start;
  const double rate = static_cast<double>(state.iterations()) * settings.spp / elapsed;
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * settings.spp);
  state.counters["samples_per_s"] = rate;
  if (baseline) random_2d_rate() = rate;  // the last (reported) call wins
  if (random_2d_rate() > 0.0) state.counters["ratio_to_random_2d"] = rate / random_2d_rate();
}

void register_all() {
  struct Dims {
    const char* name;
    SampleDims dims;
  };
  const Dims dim_sets[] = {{"2d", {false, false}},
                           {"motion", {true, false}},
                           {"defocus", {false, true}},
                           {"5d", {true, true}}};
  // The baseline first, so that every later benchmark can report its ratio.
  for (const PatternKind kind : {PatternKind::random, PatternKind::sobol, PatternKind::jittered}) {
    const std::string kind_name = kind == PatternKind::sobol    ? "sobol"
                                  : kind == PatternKind::random ? "random"
                                                                : "jittered";
    for (const bool tapered : {false, true}) {
      for (const Dims& d : dim_sets) {
        if (tapered && !(d.dims.time && d.dims.lens)) continue;  // shapes only matter in 5D
        PatternSettings settings;
        settings.kind = kind;
        settings.spp = 16;
        settings.seed = 1;
        if (tapered) {
          settings.shutter = ShutterShape::tapered_box;
          settings.shutter_taper = 0.25f;
          settings.aperture = ApertureShape::tapered_disk;
          settings.aperture_taper = 0.5f;
        }
        const std::string name =
            "SamplePattern/" + kind_name + "/spp16/" + d.name + (tapered ? "_tapered" : "");
        const bool baseline =
            kind == PatternKind::random && !tapered && !d.dims.time && !d.dims.lens;
        benchmark::RegisterBenchmark(name.c_str(), samples_per_second, settings, d.dims, baseline);
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  return blursim::bench::run_benchmarks(argc, argv, register_all);
}
