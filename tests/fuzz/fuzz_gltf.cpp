// libFuzzer harness: glTF import (.gltf with its buffers, and .glb) as a scene's glTF instance
// sees it: every scene, node, mesh, skin, morph and animation, posed at two times. An input that
// starts with the binary container's magic "glTF" is a .glb; any other is a .gltf whose JSON runs
// to the first NUL byte and whose remaining bytes are the file buffer.bin beside it.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>

#include "tests/fuzz/fuzz_support.hpp"
#include "traces/import/gltf_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace blursim;
  std::filesystem::path file;
  if (size >= 4 && std::memcmp(data, "glTF", 4) == 0) {
    file = fuzz::write_temp("model.glb", std::span(data, size));
  } else {
    const auto* end = static_cast<const std::uint8_t*>(std::memchr(data, 0, size));
    const std::size_t json = end == nullptr ? size : static_cast<std::size_t>(end - data);
    file = fuzz::write_temp("model.gltf", std::span(data, json));
    const std::size_t rest = json < size ? size - json - 1 : 0;
    fuzz::write_temp("buffer.bin", std::span(data + size - rest, rest));
  }
  fuzz::expect_clean([&] {
    traces::GltfImportOptions options;
    options.animation.kind = traces::AnimationSelection::Kind::all;
    options.time_open = 0.0f;
    options.time_close = 0.5f;
    (void)traces::import_gltf(file, options);
  });
  return 0;
}
