// End-to-end functional frames (render_frame + finish_statistics) of a procedural scene at
// 320x180, 16 spp: a tessellated floor through a thin lens and a field of moving quads, so every
// test path and the memoization cache are exercised. Reported as samples per second
// (items_per_second) at cache capacities of 64 and 4096 quads; after both have run, the ratio of
// their rates and of their quads shaded is printed.
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>

#include "sim/config/run_config.hpp"
#include "sim/kernel/stats.hpp"
#include "sim/pipeline/functional_pipeline.hpp"
#include "sim/pipeline/pipeline_stats.hpp"
#include "traces/format/trace.hpp"

namespace {

using namespace blursim;

traces::Frame procedural_frame() {
  traces::Frame f;
  f.width = 320;
  f.height = 180;
  f.spp = 16;
  f.camera = {1.2f, 1.2f * 16.0f / 9.0f, 0.05f, 0.08f, 3.0f};
  f.effects = {true, true};
  traces::Material m;
  m.shader = traces::ShaderKind::pattern;
  m.pattern_frequency = 8.0f;
  f.materials.push_back(m);
  auto add = [](traces::Draw& d, glm::vec4 o, glm::vec4 c, glm::vec2 uv) {
    traces::Vertex v;
    v.clip_open = o;
    v.clip_close = c;
    v.uv = uv;
    d.vertices.push_back(v);
  };
  // The floor: a 24x24 grid receding from w = 1.5 to 8, static, defocused.
  traces::Draw floor;
  constexpr int n = 24;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const float a = static_cast<float>(i) / n, b = static_cast<float>(j) / n;
      const float w = 1.5f + 6.5f * b;
      const glm::vec4 p((a * 2 - 1) * 1.8f * w / 2.5f, -0.6f * 1.2f * 2.0f, 0.9f * w, w);
      add(floor, p, p, {a * 4, b * 4});
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<std::uint32_t>(j * (n + 1) + i);
      floor.indices.insert(floor.indices.end(), {k, k + 1, k + n + 2, k, k + n + 2, k + n + 1});
    }
  f.draws.push_back(floor);
  // 200 moving quads at random depths.
  traces::Draw movers;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> U(0, 1);
  for (int q = 0; q < 200; ++q) {
    const float w = 1.0f + 6.0f * U(rng), cx = (U(rng) * 2 - 1) * w,
                cy = (U(rng) * 1.4f - 0.4f) * w;
    const float s = 0.15f * w * (0.5f + U(rng)), dx = (U(rng) - 0.5f) * 0.6f * w,
                dy = (U(rng) - 0.5f) * 0.2f * w;
    const auto base = static_cast<std::uint32_t>(movers.vertices.size());
    for (int c = 0; c < 4; ++c) {
      const glm::vec4 o(cx + ((c & 1) ? s : -s), cy + ((c & 2) ? s : -s), 0.9f * w, w);
      add(movers, o, o + glm::vec4(dx, dy, 0, 0),
          {static_cast<float>(c & 1), static_cast<float>(c >> 1)});
    }
    movers.indices.insert(movers.indices.end(),
                          {base, base + 1, base + 3, base, base + 3, base + 2});
  }
  f.draws.push_back(movers);
  return f;
}

config::RunConfig config_with_capacity(int capacity) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("blursim-bench-frame-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "unused_scene.yaml") << "{}\n";  // render_frame takes the frame directly
  std::ofstream(dir / "run.yaml")
      << "scene: unused_scene.yaml\nframe: {spp: 16}\ncache: {capacity_quads: " << capacity
      << "}\n";
  auto c = config::load_run_config(dir / "run.yaml");
  std::filesystem::remove_all(dir);
  return c;
}

std::map<int, std::pair<double, std::uint64_t>> results;  // capacity -> (samples/s, quads shaded)

void BM_FunctionalFrame(benchmark::State& state) {
  const int capacity = static_cast<int>(state.range(0));
  const traces::Frame frame = procedural_frame();
  const config::RunConfig c = config_with_capacity(capacity);
  std::uint64_t samples = 0, shaded = 0, lookups = 0, hits = 0;
  for (auto _ : state) {
    stats::Registry registry;
    pipeline::PipelineStats st(registry);
    auto images = pipeline::render_frame(c, frame, st, nullptr, {});
    pipeline::finish_statistics(c, st);
    benchmark::DoNotOptimize(images);
    samples += st.frame.samples.value();
    shaded = st.shading.quads_shaded.value();
    lookups = st.shading.lookups.value();
    hits = st.shading.cache_hits.value();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(samples));
  state.counters["quads_shaded"] = static_cast<double>(shaded);
  state.counters["hit_rate"] =
      lookups ? static_cast<double>(hits) / static_cast<double>(lookups) : 0.0;
  state.counters["samples_per_s"] =
      benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsRate);
  results[capacity] = {0.0, shaded};
}

BENCHMARK(BM_FunctionalFrame)
    ->ArgName("capacity")
    ->Arg(64)
    ->Arg(4096)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs) {
      const auto it = r.counters.find("samples_per_s");
      const auto cap = r.benchmark_name().find("capacity:4096") != std::string::npos ? 4096 : 64;
      if (it != r.counters.end() && r.run_type == Run::RT_Iteration) rates_[cap] = it->second.value;
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    if (rates_.count(64) && rates_.count(4096) && rates_[64] > 0)
      std::printf(
          "samples/s ratio capacity 4096 : 64 = %.3f; quads shaded ratio 4096 : 64 = %.3f\n",
          rates_[4096] / rates_[64],
          results[64].second
              ? static_cast<double>(results[4096].second) / static_cast<double>(results[64].second)
              : 0.0);
  }

 private:
  std::map<int, double> rates_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
