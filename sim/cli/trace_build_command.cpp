// `blursim trace build SCENE.yaml --out FILE [--set key=value ...] [--no-compress]`: builds a draw
// trace from a scene YAML (glTF models and procedural shapes, camera path, lens, motion).
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include "sim/cli/command_registry.hpp"
#include "sim/config/scene_file.hpp"
#include "traces/format/writer.hpp"
#include "traces/import/build_trace.hpp"

namespace blursim::cli {
namespace {

struct BuildArgs {
  std::string scene;
  std::string out;
  std::vector<std::string> sets;
  bool no_compress = false;
};

void install(CLI::App& app) {
  CLI::App* parent = app.get_subcommand("trace");
  auto* cmd = parent->add_subcommand("build", "Build a draw trace from a scene YAML");
  auto args = std::make_shared<BuildArgs>();
  cmd->add_option("SCENE", args->scene, "The scene YAML (traces/scenes/*.yaml)")->required();
  cmd->add_option("--out,-o", args->out, "The trace file to write (.btrace)")->required();
  cmd->add_option("--set", args->sets, "Override a scene key: --set camera.width=320 (repeatable)");
  cmd->add_flag("--no-compress", args->no_compress, "Store chunks uncompressed (no zstd)");
  cmd->callback([args] {
    const auto start = std::chrono::steady_clock::now();
    const std::filesystem::path scene_file(args->scene);
    const auto description = config::load_scene(scene_file, args->sets);
    std::vector<std::string> warnings;
    const auto trace = traces::build_trace(description, scene_file.parent_path(), &warnings);
    for (const auto& w : warnings) std::fprintf(stderr, "blursim: warning: %s\n", w.c_str());
    traces::WriteOptions options;
    options.compress = !args->no_compress;
    traces::write_trace(trace, args->out, options);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::uint64_t triangles = 0;
    for (const auto& frame : trace.frames)
      for (const auto& draw : frame.draws) triangles += draw.indices.size() / 3;
    std::fprintf(stdout, "%s: %llu triangles, %llu bytes, built in %.2f s\n", args->out.c_str(),
                 static_cast<unsigned long long>(triangles),
                 static_cast<unsigned long long>(std::filesystem::file_size(args->out)), seconds);
  });
}

}  // namespace
}  // namespace blursim::cli

BLURSIM_REGISTER_COMMAND("trace build", 31, blursim::cli::install);
