// Time to build a trace from a scene description: real glTF models (a skinned, animated Fox, the
// teapot, the torus knot, moving Kenney props) plus procedural grids at three tessellations, from
// files on disk to clip-space vertices. `ratio_to_copy` is the build time over the time to copy
// the finished trace, measured in the same run: what the builder costs beyond touching its output
// once. Triangles per second are reported as items.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "traces/import/build_trace.hpp"

namespace {

using namespace blursim::traces;

// The shipped models, found from this source file's place in the tree (tests/bench/), or from
// $BLURSIM_ASSETS when the program runs away from its sources.
std::filesystem::path assets_dir() {
  if (const char* dir = std::getenv("BLURSIM_ASSETS")) return dir;
  return std::filesystem::path(__FILE__).parent_path().parent_path().parent_path() / "traces" /
         "assets";
}

InstanceDescription gltf(const std::string& path, glm::vec3 at, glm::vec3 velocity) {
  InstanceDescription instance;
  instance.kind = InstanceDescription::Kind::gltf;
  instance.gltf.path = path;
  instance.transform.translation = at;
  instance.linear_velocity = velocity;
  return instance;
}

InstanceDescription grid(std::uint32_t tessellation, glm::vec3 at) {
  InstanceDescription instance;
  instance.kind = InstanceDescription::Kind::procedural;
  instance.shape.kind = ProceduralKind::grid;
  instance.shape.tessellation = tessellation;
  instance.shape.size = {20.0f, 20.0f};
  instance.transform.translation = at;
  return instance;
}

// 15 k triangles of models plus 2·N² of the grid: 146 k at N = 256, mostly micro-triangles as in
// a subd-like scene.
SceneDescription scene(std::uint32_t grid_tessellation) {
  SceneDescription s;
  s.source = "bench_trace_build";
  s.camera.position = {0.0f, 4.0f, 12.0f};
  s.camera.target = {0.0f, 0.0f, 0.0f};
  s.camera.width = 1280;
  s.camera.height = 720;
  s.camera.lens.aperture_radius = 0.05f;
  InstanceDescription fox = gltf("animated/Fox.glb", {0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f});
  fox.transform.scale = glm::vec3(0.02f);
  fox.gltf.animation.kind = AnimationSelection::Kind::name;
  fox.gltf.animation.name = "Run";
  s.instances.push_back(fox);
  s.instances.push_back(gltf("khronos-vulkan-samples/teapot.gltf", {-3.0f, 0.0f, 0.0f}, {}));
  s.instances.push_back(gltf("khronos-vulkan-samples/torusknot.gltf", {3.0f, 1.0f, 0.0f}, {}));
  for (int i = 0; i < 8; ++i) {
    s.instances.push_back(gltf("kenney/ship/craft_speederD.gltf",
                               {static_cast<float>(i) - 4.0f, 2.0f, -3.0f},
                               {0.0f, 0.0f, 5.0f + static_cast<float>(i)}));
  }
  s.instances.push_back(grid(grid_tessellation, {0.0f, -1.0f, 0.0f}));
  return s;
}

std::size_t triangles(const Trace& trace) {
  std::size_t n = 0;
  for (const Draw& d : trace.frames[0].draws) n += d.indices.size() / 3;
  return n;
}

double seconds_to_copy(const Trace& trace) {
  constexpr int repeats = 5;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < repeats; ++i) {
    Trace copy = trace;
    benchmark::DoNotOptimize(copy.frames.data());
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / repeats;
}

void BM_BuildTrace(benchmark::State& state) {
  const SceneDescription description = scene(static_cast<std::uint32_t>(state.range(0)));
  const std::filesystem::path assets = assets_dir();
  std::size_t built = 0;
  Trace last;
  const auto start = std::chrono::steady_clock::now();
  std::int64_t iterations = 0;
  for (auto _ : state) {
    last = build_trace(description, assets);
    built = triangles(last);
    benchmark::DoNotOptimize(last.frames.data());
    ++iterations;
  }
  const double per_build =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() /
      static_cast<double>(std::max<std::int64_t>(iterations, 1));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(built));
  state.counters["triangles"] = static_cast<double>(built);
  state.counters["ratio_to_copy"] = per_build / seconds_to_copy(last);
}
BENCHMARK(BM_BuildTrace)->Arg(32)->Arg(128)->Arg(256)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
