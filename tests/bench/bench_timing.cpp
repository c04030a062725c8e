// The timed model's speed: the courtyard scene built at 160x90, 4 spp, rendered in functional
// mode and in cycle mode (the functional work plus the timed units). Cycle mode reports simulated
// cycles and kernel events per wall-clock second; after both have run, the cycle : functional
// wall-time ratio (the timed model's overhead) is printed.
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "sim/config/run_config.hpp"
#include "sim/config/scene_file.hpp"
#include "sim/kernel/stats.hpp"
#include "sim/pipeline/functional_pipeline.hpp"
#include "sim/pipeline/pipeline_stats.hpp"
#include "sim/pipeline/timed/timed_pipeline.hpp"
#include "sim/pipeline/timed/timing_params.hpp"
#include "traces/import/build_trace.hpp"

namespace {

using namespace blursim;

// tests/bench/bench_timing.cpp -> the source tree's root.
const std::filesystem::path kScene =
    std::filesystem::path(__FILE__).parent_path().parent_path().parent_path() /
    "traces/scenes/courtyard.yaml";

const traces::Trace& scene_trace() {
  static const traces::Trace trace = [] {
    const auto description =
        config::load_scene(kScene, {"camera.width=160", "camera.height=90", "camera.spp=4"});
    return traces::build_trace(description, kScene.parent_path());
  }();
  return trace;
}

config::RunConfig run_config(const char* mode) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("blursim-bench-timing-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "run.yaml") << "scene: " << kScene.string()
                                  << "\nframe: {width: 160, height: 90, spp: 4}\n"
                                  << "timing: {mode: " << mode << "}\n";
  auto c = config::load_run_config(dir / "run.yaml");
  std::filesystem::remove_all(dir);
  return c;
}

double seconds_per_frame[2] = {0.0, 0.0};  // functional, cycle

void BM_Frame(benchmark::State& state) {
  const bool cycle = state.range(0) == 1;
  const traces::Trace& trace = scene_trace();
  const config::RunConfig c = run_config(cycle ? "cycle" : "functional");
  const pipeline::timed::TimingParams params(c);
  double cycles = 0, events = 0, wall = 0;
  std::uint64_t frames = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    stats::Registry registry;
    pipeline::PipelineStats st(registry);
    pipeline::timed::EstimateObserver estimate(params);
    std::unique_ptr<pipeline::timed::TimedPipeline> timed;
    if (cycle) timed = std::make_unique<pipeline::timed::TimedPipeline>(params);
    pipeline::WorkObserver* observer =
        timed ? static_cast<pipeline::WorkObserver*>(timed.get()) : &estimate;
    for (const auto& frame : trace.frames) {
      auto images = pipeline::render_frame(c, frame, st, nullptr, {}, observer);
      benchmark::DoNotOptimize(images);
      ++frames;
    }
    if (timed) {
      cycles += static_cast<double>(timed->cycles());
      events += static_cast<double>(timed->events());
    }
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  seconds_per_frame[cycle ? 1 : 0] = wall / static_cast<double>(frames);
  if (cycle) {
    state.counters["sim_cycles_per_s"] = benchmark::Counter(cycles, benchmark::Counter::kIsRate);
    state.counters["events_per_s"] = benchmark::Counter(events, benchmark::Counter::kIsRate);
    state.counters["cycles_per_frame"] = cycles / static_cast<double>(frames);
  }
}

BENCHMARK(BM_Frame)->ArgName("cycle")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (seconds_per_frame[0] > 0 && seconds_per_frame[1] > 0)
    std::printf("wall time per frame: functional %.4f s, cycle %.4f s; cycle : functional = %.3f\n",
                seconds_per_frame[0], seconds_per_frame[1],
                seconds_per_frame[1] / seconds_per_frame[0]);
  return 0;
}
