// `blursim run CONFIG.yaml [--set key=value ...] [--out DIR]`: one simulation. Loads the trace
// (or builds it from a scene YAML), renders every frame, and writes config.resolved.yaml,
// image.exr, the optional per-pixel maps and cache trace, then stats.json and stats.csv last,
// so a folder with stats.json is a finished run.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "models/common/isa.hpp"
#include "sim/cli/command_registry.hpp"
#include "sim/config/ineffective_keys.hpp"
#include "sim/config/run_config.hpp"
#include "sim/config/scene_file.hpp"
#include "sim/io/image.hpp"
#include "sim/io/image_compare.hpp"
#include "sim/io/stats_writer.hpp"
#include "sim/kernel/threads.hpp"
#include "sim/pipeline/blur_scale.hpp"
#include "sim/pipeline/functional_pipeline.hpp"
#include "sim/pipeline/memory_estimate.hpp"
#include "sim/pipeline/run_statistics.hpp"
#include "sim/pipeline/timed/timed_pipeline.hpp"
#include "sim/pipeline/timed/timing_params.hpp"
#include "traces/format/reader.hpp"
#include "traces/import/build_trace.hpp"

namespace blursim::cli {
namespace {

struct RunArgs {
  std::string config;
  std::vector<std::string> sets;
  std::string out;
  std::string max_memory;
  int threads = -1;  // -1: not given, the config's host.threads
  std::string isa;   // empty: the widest this CPU has
  bool quiet = false;
  bool strict = false;  // a key that has no effect is an error (exit 2), not a warning
};

bool is_scene_yaml(const std::filesystem::path& p) {
  return p.extension() == ".yaml" || p.extension() == ".yml";
}

// A scene YAML is built here, at the resolution and spp the run asks for, so the projection keeps
// the right aspect ratio. A trace file is read as it is (frame.* then override its viewport).
// The scene's keys that have no effect are added to `warnings`.
traces::Trace load_input(const config::RunConfig& c, std::vector<config::KeyWarning>& warnings) {
  if (!is_scene_yaml(c.scene)) return traces::read_trace(c.scene);
  std::vector<std::string> scene_sets;
  if (c.frame.width > 0) scene_sets.push_back("camera.width=" + std::to_string(c.frame.width));
  if (c.frame.height > 0) scene_sets.push_back("camera.height=" + std::to_string(c.frame.height));
  if (c.frame.spp > 0) scene_sets.push_back("camera.spp=" + std::to_string(c.frame.spp));
  const auto description = config::load_scene(c.scene, scene_sets);
  std::vector<std::string> scene_warnings;
  auto trace = traces::build_trace(description, c.scene.parent_path(), &scene_warnings);
  for (auto& w : scene_warnings) warnings.push_back({"", {}, std::move(w)});
  return trace;
}

class Progress {
 public:
  explicit Progress(bool quiet) : quiet_(quiet), start_(clock::now()), last_(start_) {}
  void report(std::size_t frame, std::size_t frames, double fraction) {
    const auto now = clock::now();
    if (quiet_ || now - last_ < std::chrono::seconds(1) || now - start_ < std::chrono::seconds(2))
      return;
    last_ = now;
    std::fprintf(stderr, "blursim: frame %zu/%zu, %3.0f%% of triangles, %.1f s\n", frame + 1,
                 frames, 100.0 * fraction, seconds());
  }
  double seconds() const { return std::chrono::duration<double>(clock::now() - start_).count(); }

 private:
  using clock = std::chrono::steady_clock;
  bool quiet_;
  clock::time_point start_, last_;
};

std::filesystem::path frame_file(const std::filesystem::path& dir, const std::string& stem,
                                 std::size_t frame) {
  return dir / (frame == 0 ? stem + ".exr" : stem + "_" + std::to_string(frame) + ".exr");
}

void run(const RunArgs& args) {
  // The memory limit, read before anything slow; checked once the trace is loaded.
  const std::optional<std::uint64_t> memory_limit =
      args.max_memory.empty() ? pipeline::available_memory_bytes()
                              : pipeline::parse_bytes(args.max_memory, "--max-memory");
  const std::string limit_source =
      args.max_memory.empty() ? "the memory available on this machine; --max-memory sets it"
                              : "--max-memory " + args.max_memory;
  Progress progress(args.quiet);
  config::FlatValues given;
  const config::RunConfig c = config::load_run_config(args.config, args.sets, &given);
  // Keys that do nothing where they are set: warned about (or refused with --strict) first.
  config::report_warnings(config::ineffective_keys(c, given), args.strict, std::cerr);
  kernel::set_threads(args.threads >= 0 ? args.threads : static_cast<int>(c.host.threads));
  if (!args.isa.empty()) limit_isa(*parse_isa(args.isa));
  const std::filesystem::path out =
      args.out.empty() ? std::filesystem::path("out") / std::filesystem::path(args.config).stem()
                       : std::filesystem::path(args.out);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw UsageError("cannot create the output folder " + out.string() + ": " + ec.message());
  // A stale stats.json would mark a half-rewritten folder as finished.
  std::filesystem::remove(out / "stats.json", ec);
  io::write_file_atomically(out / "config.resolved.yaml", config::resolved_yaml(c));

  std::vector<config::KeyWarning> scene_warnings;
  traces::Trace trace = load_input(c, scene_warnings);
  config::report_warnings(scene_warnings, args.strict, std::cerr);
  pipeline::scale_blur(trace, c.effects.aperture_scale, c.effects.shutter_scale);
  // Refused before any frame is allocated (exit 2), naming the keys that drive the estimate.
  const pipeline::MemoryEstimate memory = pipeline::estimate_memory(c, trace);
  if (memory_limit) pipeline::refuse_if_too_big(memory, *memory_limit, limit_source);
  stats::Registry registry;
  pipeline::PipelineStats st(registry);
  const pipeline::SimStats sim = pipeline::declare_sim_stats(registry);

  std::unique_ptr<std::ofstream> cache_trace;
  if (c.output.cache_trace) {
    cache_trace = std::make_unique<std::ofstream>(out / "cache_trace.csv.tmp");
    *cache_trace << "draw,triangle,qx,qy,unit,set,outcome\n";
  }
  // Trace-driven timing (sim/pipeline/timed/): in cycle mode the timed model observes the
  // functional work and attaches cycles to it; in functional mode only cycles.estimate's totals.
  const pipeline::timed::TimingParams timing(c);
  pipeline::timed::EstimateObserver estimate(timing);
  std::unique_ptr<pipeline::timed::TimedPipeline> timed;
  pipeline::WorkObserver* observer = &estimate;
  if (c.timing.mode == config::TimingMode::cycle) {
    timed = std::make_unique<pipeline::timed::TimedPipeline>(timing);
    observer = timed.get();
  }
  io::Image first_image;
  pipeline::FrameCarry carry;
  for (std::size_t f = 0; f < trace.frames.size(); ++f) {
    auto images = pipeline::render_frame(
        c, trace.frames[f], st, cache_trace.get(),
        [&](double fraction) { progress.report(f, trace.frames.size(), fraction); }, observer,
        &carry);
    if (c.output.image) io::write_exr(frame_file(out, "image", f), images.image);
    if (c.output.heatmap) io::write_exr(frame_file(out, "shading_heatmap", f), images.heatmap);
    if (c.output.sample_count_map)
      io::write_exr(frame_file(out, "sample_counts", f), images.sample_counts);
    if (f == 0) first_image = std::move(images.image);
  }
  if (cache_trace) {
    cache_trace->close();
    std::filesystem::rename(out / "cache_trace.csv.tmp", out / "cache_trace.csv");
  }
  pipeline::finish_statistics(c, st);
  if (!c.output.reference_image.empty()) {
    const auto error = io::compare_rgb(first_image, io::read_exr(c.output.reference_image),
                                       c.output.reference_image.string());
    st.image.rmse.set(error.rmse);
    st.image.psnr.set(error.psnr);
  }
  pipeline::timed::record_estimate(registry, timed ? timed->totals() : estimate.totals());
  if (timed && c.timing.timeline) timed->write_timeline(out / "timeline.json");
  const double seconds = progress.seconds();
  if (timed) timed->record_stats(registry, seconds);
  sim.wall_seconds.set(seconds);
  sim.peak_rss_bytes.add(io::peak_rss_bytes());
  sim.memory_estimate_bytes.add(memory.bytes);
  sim.threads.add(static_cast<std::uint64_t>(kernel::threads()));
  sim.samples_per_second.set(static_cast<double>(st.frame.samples.value()) / seconds);

  io::Provenance prov = io::current_provenance(config::config_hash(c), c.seed);
  prov.wall_seconds = seconds;
  prov.peak_rss_bytes = io::peak_rss_bytes();
  io::write_stats_csv(out / "stats.csv", registry, prov);
  io::write_stats_json(out / "stats.json", registry, prov);
  if (!args.quiet && timed) {
    std::fprintf(stderr,
                 "blursim: %s done in %.2f s: shading rate %.3f, cache hit rate %.3f, %llu cycles "
                 "(%.4f ms at %.0f MHz), bottleneck %s (%.0f%% busy)\n",
                 out.string().c_str(), seconds, st.shading.rate.value(),
                 st.shading.cache_hit_rate.value(),
                 static_cast<unsigned long long>(timed->cycles()), timed->frame_time_ms(),
                 c.timing.clock_mhz, pipeline::timed::stage_name(timed->bottleneck()),
                 100.0 * timed->bottleneck_share());
  } else if (!args.quiet) {
    std::fprintf(stderr, "blursim: %s done in %.2f s: shading rate %.3f, cache hit rate %.3f\n",
                 out.string().c_str(), seconds, st.shading.rate.value(),
                 st.shading.cache_hit_rate.value());
  }
}

void install(CLI::App& app) {
  auto* cmd = app.add_subcommand("run",
                                 "Simulate a config: render every frame, write statistics "
                                 "and images");
  auto args = std::make_shared<RunArgs>();
  cmd->add_option("CONFIG", args->config, "The run config YAML (see configs/)")->required();
  cmd->add_option("--set", args->sets, "Override a key: --set key.path=value (repeatable)");
  cmd->add_option("--out,-o", args->out, "Output folder (default: out/<config name>)");
  cmd->add_option("--max-memory", args->max_memory,
                  "Refuse the run (exit 2) if its estimated memory exceeds SIZE (e.g. 8G, 512M; "
                  "default: the memory available on this machine)");
  cmd->add_option("--threads", args->threads,
                  "Host threads for the order-independent work (0: one per core; default: the "
                  "config's host.threads, itself one per core by default); every result is the "
                  "same for any count")
      ->check(CLI::Range(0, 1024));
  cmd->add_option("--isa", args->isa,
                  "The widest vectorised paths to run: sse2, avx or avx2 (default: the widest "
                  "this CPU has; a wider one than it has runs the CPU's); every result is the "
                  "same for each")
      ->check(CLI::IsMember({"sse2", "avx", "avx2"}));
  cmd->add_flag("--quiet,-q", args->quiet, "No progress or summary on stderr");
  cmd->add_flag("--strict", args->strict,
                "A config or scene key that has no effect where it is set is an error (exit 2) "
                "instead of a warning");
  cmd->callback([args] { run(*args); });
}

}  // namespace
}  // namespace blursim::cli

BLURSIM_REGISTER_COMMAND("run", 25, blursim::cli::install);
