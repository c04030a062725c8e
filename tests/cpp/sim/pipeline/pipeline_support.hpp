// Helpers for the pipeline tests: run configs from text, frames built in the test, runs of the real
// `blursim run` command and the reading of their stats.json and image.exr.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/config/run_config.hpp"
#include "sim/io/image.hpp"
#include "sim/kernel/stats.hpp"
#include "sim/pipeline/functional_pipeline.hpp"
#include "sim/pipeline/pipeline_stats.hpp"
#include "tests/cpp/support/command.hpp"
#include "traces/format/trace.hpp"

namespace blursim::test {

inline std::filesystem::path source_path(const std::string& rel) {
  return std::filesystem::path(BLURSIM_SOURCE_DIR) / rel;
}

// The --set that runs the scene file at `rel` (relative to the source tree).
inline std::string scene_set(const std::string& rel) {
  return "scene=" + source_path(rel).string();
}
// The same for the test scene traces/scenes/tests/NAME.yaml.
inline std::string test_scene_set(const std::string& name) {
  return scene_set("traces/scenes/tests/" + name + ".yaml");
}

// A run config with `yaml` appended to a scene line (the scene is not read by render_frame).
inline config::RunConfig make_config(const std::string& yaml,
                                     const std::vector<std::string>& sets = {}) {
  TempDir dir;
  const auto file = dir / "run.yaml";
  write_text(file, "scene: " + source_path("traces/scenes/tests/static_in_focus.yaml").string() +
                       "\n" + yaml);
  return config::load_run_config(file, sets);
}

// A frame with one unlit material and the given draws.
inline traces::Frame make_frame(std::uint32_t w, std::uint32_t h, std::uint32_t spp) {
  traces::Frame f;
  f.width = w;
  f.height = h;
  f.spp = spp;
  f.camera.near = 0.05f;
  traces::Material m;
  m.name = "flat";
  m.shader = traces::ShaderKind::unlit;
  f.materials.push_back(m);
  return f;
}

inline traces::Vertex vertex(glm::vec4 open, glm::vec4 close, glm::vec4 colour = glm::vec4(1)) {
  traces::Vertex v;
  v.clip_open = open;
  v.clip_close = close;
  v.color = colour;
  return v;
}

// One functional frame through render_frame + finish_statistics; returns the statistics.
struct FrameRun {
  stats::Registry registry;
  pipeline::PipelineStats stats{registry};
  pipeline::FrameImages images;
  std::uint64_t c(const char* name) const { return registry.get_counter(name).value(); }
};

inline void render(const config::RunConfig& c, const traces::Frame& f, FrameRun& run) {
  run.images = pipeline::render_frame(c, f, run.stats, nullptr, {});
  pipeline::finish_statistics(c, run.stats);
}

// `a` followed by `b`: a run's --set overrides with more of them.
inline std::vector<std::string> with(std::vector<std::string> a,
                                     const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// `blursim run CONFIG --set ... --out DIR -q`; fails the test on a non-zero exit code.
inline bool run_command(const std::string& config, const std::vector<std::string>& sets,
                        const std::filesystem::path& out, int expected_exit = 0) {
  std::string args = "run '" + source_path(config).string() + "' -q --out '" + out.string() + "'";
  for (const auto& s : sets) args += " --set '" + s + "'";
  const CommandResult r = run_blursim(args);
  EXPECT_EQ(r.exit_code, expected_exit) << args << "\n" << r.err;
  return r.exit_code == expected_exit;
}

inline nlohmann::json read_json(const std::filesystem::path& file) {
  return nlohmann::json::parse(read_text(file));
}

// A statistic of stats.json by dotted name ("cache.hits"): a number, or null.
inline const nlohmann::json& stat(const nlohmann::json& stats_json, const std::string& dotted) {
  const nlohmann::json* node = &stats_json.at("stats");
  std::size_t start = 0;
  while (true) {
    const auto dot = dotted.find('.', start);
    node = &node->at(dotted.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return *node;
}

inline std::uint64_t count(const nlohmann::json& j, const std::string& dotted) {
  return stat(j, dotted).get<std::uint64_t>();
}

// A grid that chooses its cells from the AAS setup (CPS, texture space) runs AAS's setups: `n`
// primitives in both (n > 0), the same vertex work and spacings; its own setup work is the rest.
inline void expect_runs_the_aas_setups(const nlohmann::json& grid, const nlohmann::json& aas,
                                       std::uint64_t n, const std::string& scene) {
  EXPECT_GT(n, 0u) << scene;
  EXPECT_EQ(n, count(aas, "aas.primitives")) << scene;
  EXPECT_EQ(count(grid, "aas.primitives"), n) << scene;
  EXPECT_EQ(count(grid, "aas.vertex_ops"), count(aas, "aas.vertex_ops")) << scene;
  for (const char* h : {"aas.spacing_par", "aas.spacing_perp"})
    EXPECT_EQ(stat(grid, h), stat(aas, h)) << scene << ' ' << h;
}

// Flattens the "stats" tree to dotted names -> values.
inline void flatten(const nlohmann::json& node, const std::string& prefix,
                    std::vector<std::pair<std::string, nlohmann::json>>& out) {
  if (node.is_object()) {
    for (auto it = node.begin(); it != node.end(); ++it)
      flatten(it.value(), prefix.empty() ? it.key() : prefix + "." + it.key(), out);
  } else {
    out.emplace_back(prefix, node);
  }
}

}  // namespace blursim::test
