// libFuzzer harness: a scene YAML with overrides, loaded and built into a trace as `blursim trace
// build` does. The input is the file, then up to eight overrides ("key.path=value"), each after a
// NUL byte. The folder of the file holds cube.gltf and cube.bin (a bundled model), so glTF
// instances can resolve. A scene whose frames would hold more than 2^16 triangles in all (its
// shapes, subdivisions and frames) is only loaded, not built: such scenes are valid and
// legitimately take longer than a fuzzing run's time limit.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/config/scene_file.hpp"
#include "tests/fuzz/fuzz_support.hpp"
#include "traces/format/validate.hpp"
#include "traces/format/writer.hpp"
#include "traces/import/build_trace.hpp"

namespace {

constexpr std::uint64_t kMaxBuiltTriangles = 1u << 16;

// The triangles the trace would hold over all its frames: the procedural shapes' (and the
// bundled cube's 12 for a glTF instance), each times 4 per subdivision level.
std::uint64_t built_triangles(const blursim::traces::SceneDescription& scene) {
  using blursim::traces::InstanceDescription;
  using blursim::traces::ProceduralKind;
  std::uint64_t total = 0;
  for (const auto& instance : scene.instances) {
    const std::uint64_t n = instance.shape.tessellation;
    std::uint64_t triangles = 12;
    if (instance.kind == InstanceDescription::Kind::procedural) {
      switch (instance.shape.kind) {
        case ProceduralKind::plane:
          triangles = 2;
          break;
        case ProceduralKind::grid:
          triangles = 2 * n * n;
          break;
        case ProceduralKind::sphere:
        case ProceduralKind::torus:
          triangles = 4 * n * n;
          break;
      }
    }
    total += triangles << (2 * std::min<std::uint32_t>(instance.subdivide, 16));
  }
  return total * scene.sequence.frames;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace blursim;
  static const bool prepared = [] {
    const std::string assets = std::string(BLURSIM_SOURCE_DIR) + "/traces/assets/basic/cube/";
    fuzz::copy_to_temp(assets + "cube.gltf", "cube.gltf");
    fuzz::copy_to_temp(assets + "cube.bin", "cube.bin");
    return true;
  }();
  (void)prepared;
  std::vector<std::string> parts = fuzz::split_at_nul(data, size, 9);
  const auto file = fuzz::write_temp("scene.yaml", parts[0]);
  const std::vector<std::string> overrides(parts.begin() + 1, parts.end());
  fuzz::expect_clean([&] {
    const traces::SceneDescription scene = config::load_scene(file, overrides);
    if (scene.instances.size() > 64 || built_triangles(scene) > kMaxBuiltTriangles) return;
    const traces::Trace trace = traces::build_trace(scene, fuzz::temp_dir());
    traces::validate(trace, file.string());
    (void)traces::encode_trace(trace, traces::WriteOptions{.compress = false});
  });
  return 0;
}
