// libFuzzer harness: a run config YAML with `--set` overrides, loaded as `blursim config check`
// does. The input is the file, then up to eight overrides ("key.path=value"), each after a NUL
// byte. The folder of the file holds base.yaml (the bundled base, naming scene.yaml) and
// scene.yaml (a bundled test scene), so `include:` and `scene:` can resolve. A config that loads
// must give the same resolved YAML when its resolved YAML is loaded again.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sim/config/run_config.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

void prepare_folder() {
  using blursim::fuzz::temp_dir;
  const std::string source = BLURSIM_SOURCE_DIR;
  std::ifstream in(source + "/configs/base.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string base = text.str();
  const std::string scene_line = "../traces/scenes/courtyard.yaml";
  if (auto at = base.find(scene_line); at != std::string::npos)
    base.replace(at, scene_line.size(), "scene.yaml");
  blursim::fuzz::write_temp("base.yaml", base);
  blursim::fuzz::copy_to_temp(source + "/traces/scenes/tests/static_in_focus.yaml", "scene.yaml");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace blursim::config;
  static const bool prepared = (prepare_folder(), true);
  (void)prepared;
  std::vector<std::string> parts = blursim::fuzz::split_at_nul(data, size, 9);
  const auto file = blursim::fuzz::write_temp("config.yaml", parts[0]);
  const std::vector<std::string> overrides(parts.begin() + 1, parts.end());
  blursim::fuzz::expect_clean([&] {
    const RunConfig config = load_run_config(file, overrides);
    const std::string resolved = resolved_yaml(config);
    (void)config_hash(config);
    const auto again = blursim::fuzz::write_temp("resolved.yaml", resolved);
    if (resolved_yaml(load_run_config(again)) != resolved) std::abort();
  });
  return 0;
}
