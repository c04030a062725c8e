// `blursim run CONFIG.yaml [--set key=value ...] [--out DIR] [--variants FILE]`: one simulation
// (and any cache variants of it, from the same rasterization). Loads the trace (or builds it
// from a scene YAML), renders every frame, and writes config.resolved.yaml, image.exr, the
// optional per-pixel maps and cache trace, then stats.json and stats.csv last, so a folder with
// stats.json is a finished run.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <span>

#include "models/common/isa.hpp"
#include "sim/cli/command_registry.hpp"
#include "sim/cli/run_variants.hpp"
#include "sim/config/ineffective_keys.hpp"
#include "sim/config/run_config.hpp"
#include "sim/config/scene_file.hpp"
#include "sim/config/shared_raster.hpp"
#include "sim/io/frame_counters.hpp"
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
  int threads = -1;                       // -1: not given, the config's host.threads
  std::string isa;                        // empty: the widest this CPU has
  std::string variants;                   // --variants FILE (run_variants.hpp), or empty
  std::string image_compression = "zip";  // of the image.exr files (io::ExrCompression)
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

// One run's own state: its config, folder, statistics, cache trace and functional timing
// estimate. A process makes the main run and any cache variants (--variants) together.
struct RunState {
  config::RunConfig config;
  std::filesystem::path out;
  stats::Registry registry;
  pipeline::PipelineStats stats{registry};
  // frames.csv: the counters declared so far, the frames' work (the sim.* counters below are the
  // run's), but frame.spp (the first frame's N, not a sum), and in cycle mode the cycles.
  io::FrameCounters frames{registry,
                           {"frame.spp"},
                           config.timing.mode == config::TimingMode::cycle
                               ? std::vector<std::string>{"cycles"}
                               : std::vector<std::string>{}};
  pipeline::SimStats sim = pipeline::declare_sim_stats(registry);
  std::unique_ptr<std::ofstream> cache_trace;
  pipeline::timed::TimingParams timing;
  pipeline::timed::EstimateObserver estimate{timing};

  RunState(config::RunConfig c, std::filesystem::path folder)
      : config(std::move(c)), out(std::move(folder)), timing(config) {}

  // The folder, with a stale stats.json removed (it would mark a half-rewritten folder as
  // finished) and the resolved config written first.
  void prepare_folder() {
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    if (ec)
      throw UsageError("cannot create the output folder " + out.string() + ": " + ec.message());
    std::filesystem::remove(out / "stats.json", ec);
    io::write_file_atomically(out / "config.resolved.yaml", config::resolved_yaml(config));
    if (config.output.cache_trace) {
      cache_trace = std::make_unique<std::ofstream>(out / "cache_trace.csv.tmp");
      *cache_trace << "draw,triangle,qx,qy,unit,set,outcome\n";
    }
  }
  void finish_cache_trace() {
    if (!cache_trace) return;
    cache_trace->close();
    std::filesystem::rename(out / "cache_trace.csv.tmp", out / "cache_trace.csv");
  }
};

// Loads the variants of --variants, each checked against the main run and warned about as a run
// of its own would be (a warning the main run gave already is not repeated).
std::vector<std::unique_ptr<RunState>> load_variants(const RunArgs& args,
                                                     const config::RunConfig& main,
                                                     std::vector<config::KeyWarning> reported) {
  std::vector<std::unique_ptr<RunState>> variants;
  if (args.variants.empty()) return variants;
  const std::vector<VariantSpec> specs = read_variant_specs(args.variants);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    config::FlatValues given;
    config::RunConfig c = config::load_run_config(args.config, specs[i].sets, &given);
    if (const std::string why = config::shared_raster_mismatch(main, c); !why.empty()) {
      throw UsageError("--variants " + args.variants + ": entry " + std::to_string(i) + " (" +
                       specs[i].out.string() + ") cannot share this run's rasterization: " + why +
                       "; run it on its own");
    }
    std::vector<config::KeyWarning> fresh;
    for (config::KeyWarning& w : config::ineffective_keys(c, given)) {
      bool seen = false;
      for (const config::KeyWarning& r : reported) seen = seen || r.str() == w.str();
      if (!seen) {
        fresh.push_back(w);
        reported.push_back(std::move(w));
      }
    }
    config::report_warnings(fresh, args.strict, std::cerr);
    variants.push_back(std::make_unique<RunState>(std::move(c), specs[i].out));
  }
  return variants;
}

// Two supersampled runs that shade alike would be one run: supersampling has no cache to vary.
void refuse_twin_supersampling(const RunArgs& args, std::span<const RunState* const> runs,
                               const std::vector<std::size_t>& leader) {
  for (std::size_t r = 1; r < runs.size(); ++r)
    if (leader[r] != r && runs[r]->config.shading.mode == shading::kSupersampleMode)
      throw UsageError(
          "--variants " + args.variants + ": entry " + std::to_string(r - 1) + " (" +
          runs[r]->out.string() + ") is supersampled as " +
          (leader[r] == 0 ? std::string("this run") : "entry " + std::to_string(leader[r] - 1)) +
          " is, and supersampling has no cache to vary: drop one of them");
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
  RunState main(config::load_run_config(args.config, args.sets, &given),
                args.out.empty()
                    ? std::filesystem::path("out") / std::filesystem::path(args.config).stem()
                    : std::filesystem::path(args.out));
  const config::RunConfig& c = main.config;
  // Keys that do nothing where they are set: warned about (or refused with --strict) first.
  std::vector<config::KeyWarning> warnings = config::ineffective_keys(c, given);
  config::report_warnings(warnings, args.strict, std::cerr);
  std::vector<std::unique_ptr<RunState>> variants = load_variants(args, c, std::move(warnings));
  // Every run (0: the main run, 1 + v: variant v), and each one's shading-group leader: a cache
  // variant without an image of its own has its leader's.
  std::vector<const RunState*> runs = {&main};
  std::vector<const config::RunConfig*> run_configs = {&c};
  for (const auto& v : variants) {
    runs.push_back(v.get());
    run_configs.push_back(&v->config);
  }
  const std::vector<std::size_t> leader = config::shading_leaders(run_configs);
  refuse_twin_supersampling(args, runs, leader);
  kernel::set_threads(args.threads >= 0 ? args.threads : static_cast<int>(c.host.threads));
  if (!args.isa.empty()) limit_isa(*parse_isa(args.isa));
  main.prepare_folder();
  for (auto& v : variants) v->prepare_folder();

  std::vector<config::KeyWarning> scene_warnings;
  traces::Trace trace = load_input(c, scene_warnings);
  config::report_warnings(scene_warnings, args.strict, std::cerr);
  pipeline::scale_blur(trace, c.effects.aperture_scale, c.effects.shutter_scale);
  // Refused before any frame is allocated (exit 2), naming the keys that drive the estimate.
  pipeline::MemoryEstimate memory = pipeline::estimate_memory(c, trace);
  memory.bytes += pipeline::variants_bytes(c, std::span(run_configs).subspan(1), trace);
  if (memory_limit) pipeline::refuse_if_too_big(memory, *memory_limit, limit_source);

  // Trace-driven timing (sim/pipeline/timed/): in cycle mode the timed model observes the
  // functional work and attaches cycles to it; in functional mode only cycles.estimate's totals.
  std::unique_ptr<pipeline::timed::TimedPipeline> timed;
  pipeline::WorkObserver* observer = &main.estimate;
  if (c.timing.mode == config::TimingMode::cycle) {
    timed = std::make_unique<pipeline::timed::TimedPipeline>(main.timing);
    observer = timed.get();
  }
  std::vector<pipeline::RunVariant> shaded_alongside;
  shaded_alongside.reserve(variants.size());
  for (auto& v : variants)
    shaded_alongside.push_back({&v->config, &v->stats, v->cache_trace.get(), &v->estimate, {}, {}});
  // Frame 0's image of each run, for output.reference_image (a variant's only if its own).
  std::vector<io::Image> first_images(variants.size() + 1);
  pipeline::FrameCarry carry;
  const io::ExrCompression image_compression =
      args.image_compression == "none" ? io::ExrCompression::none : io::ExrCompression::zip;
  // A variant's frame.*, raster.*, ... are the main run's, and a cache variant's distinct quads
  // its leader's (see below), frame by frame too.
  const auto shared_of = [&](std::size_t r) {
    std::vector<io::SharedCounters> shared = {
        {&main.registry, {"frame", "raster", "depth", "sim.host_sample_tests"}}};
    if (leader[r] != r) {
      const RunState& from = leader[r] == 0 ? main : *variants[leader[r] - 1];
      shared.push_back({&from.registry, {"shading.unique_quads"}});
    }
    return shared;
  };
  for (std::size_t f = 0; f < trace.frames.size(); ++f) {
    auto images = pipeline::render_frame(
        c, trace.frames[f], main.stats, main.cache_trace.get(),
        [&](double fraction) { progress.report(f, trace.frames.size(), fraction); }, observer,
        &carry, shaded_alongside);
    // Each leader's image, and the main run's sample-count map, once encoded: a variant without
    // an image of its own gets a copy of its leader's file, the same bytes write_exr would give.
    std::vector<std::optional<std::filesystem::path>> leader_image(variants.size() + 1);
    std::optional<std::filesystem::path> main_counts;
    const auto write_shared = [&](std::optional<std::filesystem::path>& written,
                                  const io::Image& image, const std::filesystem::path& file,
                                  io::ExrCompression compression) {
      if (written) {
        try {  // as write_exr does: into a temporary beside it, renamed once whole
          const std::filesystem::path tmp = file.string() + ".tmp";
          std::filesystem::copy_file(*written, tmp,
                                     std::filesystem::copy_options::overwrite_existing);
          std::filesystem::rename(tmp, file);
        } catch (const std::filesystem::filesystem_error& e) {
          throw InputError("cannot write OpenEXR image " + file.string() + ": " + e.what());
        }
      } else {
        io::write_exr(file, image, compression);
        written = file;
      }
    };
    const auto shaded_image = [&](std::size_t r) -> const io::Image& {
      return r == 0 ? images.image : shaded_alongside[r - 1].image;
    };
    for (std::size_t v = 0; v <= variants.size(); ++v) {
      const RunState& run = v == 0 ? main : *variants[v - 1];
      const io::Image& heatmap = v == 0 ? images.heatmap : shaded_alongside[v - 1].heatmap;
      const io::Image& own = shaded_image(v);
      if (run.config.output.image) {
        const std::filesystem::path file = frame_file(run.out, "image", f);
        if (leader[v] == v)
          write_shared(leader_image[v], own, file, image_compression);
        else if (own.width() > 0)
          io::write_exr(file, own, image_compression);
        else
          write_shared(leader_image[leader[v]], shaded_image(leader[v]), file, image_compression);
      }
      if (run.config.output.heatmap)
        io::write_exr(frame_file(run.out, "shading_heatmap", f), heatmap);
      if (run.config.output.sample_count_map)
        write_shared(main_counts, images.sample_counts, frame_file(run.out, "sample_counts", f),
                     io::ExrCompression::zip);
    }
    std::vector<std::uint64_t> extra;
    if (timed) extra.push_back(timed->cycles());
    main.frames.end_frame(main.registry, extra);
    for (std::size_t v = 1; v <= variants.size(); ++v)
      variants[v - 1]->frames.end_frame(variants[v - 1]->registry, {}, shared_of(v));
    if (f == 0) {
      first_images[0] = std::move(images.image);
      for (std::size_t v = 1; v <= variants.size(); ++v)
        first_images[v] = std::move(shaded_alongside[v - 1].image);  // empty: its leader's
    }
  }
  // Against output.reference_image: a variant with its leader's image has its error too.
  std::vector<std::optional<io::ImageError>> errors(variants.size() + 1);
  if (!c.output.reference_image.empty()) {
    const io::Image reference = io::read_exr(c.output.reference_image);
    for (std::size_t v = 0; v <= variants.size(); ++v)
      if (leader[v] == v || first_images[v].width() > 0)
        errors[v] = io::compare_rgb(first_images[v], reference, c.output.reference_image.string());
      else
        errors[v] = errors[leader[v]];
  }
  if (timed && c.timing.timeline) timed->write_timeline(main.out / "timeline.json");
  const double seconds = progress.seconds();
  for (std::size_t v = 0; v <= variants.size(); ++v) {
    RunState& run = v == 0 ? main : *variants[v - 1];
    pipeline::PipelineStats& st = run.stats;
    run.finish_cache_trace();
    // A variant's frames, samples, tests and depth tests are the main run's, a cache variant's
    // distinct quads its leader's.
    if (v > 0)
      for (const io::SharedCounters& shared : shared_of(v))
        for (const std::string_view group : shared.groups)
          run.registry.add_counters_from(*shared.from, group);
    pipeline::finish_statistics(run.config, st);
    if (errors[v]) {
      st.image.rmse.set(errors[v]->rmse);
      st.image.psnr.set(errors[v]->psnr);
    }
    // A timed run has no variants (config::shared_raster_mismatch).
    pipeline::timed::record_estimate(run.registry, timed ? timed->totals() : run.estimate.totals());
    if (timed) timed->record_stats(run.registry, seconds);
    run.sim.wall_seconds.set(seconds);
    run.sim.peak_rss_bytes.add(io::peak_rss_bytes());
    run.sim.memory_estimate_bytes.add(memory.bytes);
    run.sim.threads.add(static_cast<std::uint64_t>(kernel::threads()));
    run.sim.runs_in_process.add(variants.size() + 1);
    run.sim.samples_per_second.set(static_cast<double>(st.frame.samples.value()) / seconds);

    io::Provenance prov = io::current_provenance(config::config_hash(run.config), run.config.seed);
    prov.wall_seconds = seconds;
    prov.peak_rss_bytes = io::peak_rss_bytes();
    io::write_stats_csv(run.out / "stats.csv", run.registry, prov);
    run.frames.write_csv(run.out / "frames.csv");
    io::write_stats_json(run.out / "stats.json", run.registry, prov);
    if (!args.quiet && timed) {
      std::fprintf(stderr,
                   "blursim: %s done in %.2f s: shading rate %.3f, cache hit rate %.3f, %llu "
                   "cycles (%.4f ms at %.0f MHz), bottleneck %s (%.0f%% busy)\n",
                   run.out.string().c_str(), seconds, st.shading.rate.value(),
                   st.shading.cache_hit_rate.value(),
                   static_cast<unsigned long long>(timed->cycles()), timed->frame_time_ms(),
                   c.timing.clock_mhz, pipeline::timed::stage_name(timed->bottleneck()),
                   100.0 * timed->bottleneck_share());
    } else if (!args.quiet) {
      std::fprintf(stderr, "blursim: %s done in %.2f s: shading rate %.3f, cache hit rate %.3f\n",
                   run.out.string().c_str(), seconds, st.shading.rate.value(),
                   st.shading.cache_hit_rate.value());
    }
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
                  "The widest vectorised paths to run: sse2, avx, avx2 or avx512 (default: the "
                  "widest this CPU has; a wider one than it has runs the CPU's); every result is "
                  "the same for each")
      ->check(CLI::IsMember({"sse2", "avx", "avx2", "avx512"}));
  cmd->add_option(
      "--variants", args->variants,
      "A JSON list of more runs of CONFIG, [{\"out\": DIR, \"set\": [\"key=value\", "
      "...]}, ...], that differ from this one only in their caches (cache.capacity_quads, "
      "cache.ways, cache.policy, cache.across_frames) and shading (shading.mode, "
      "shading.ds_spacing, aas.*), in functional mode: the frames are rasterized "
      "once, runs that shade alike see the same lookups through caches of their own; "
      "every DIR gets what a run of its own would write");
  cmd->add_option("--image-compression", args->image_compression,
                  "How the rendered images (image*.exr) are stored, both lossless: zip (the "
                  "default; a third smaller) or none (written and read several times faster: "
                  "a rendered frame's floats hardly compress); heat maps and sample counts are "
                  "always zip")
      ->check(CLI::IsMember({"zip", "none"}));
  cmd->add_flag("--quiet,-q", args->quiet, "No progress or summary on stderr");
  cmd->add_flag("--strict", args->strict,
                "A config or scene key that has no effect where it is set is an error (exit 2) "
                "instead of a warning");
  cmd->callback([args] { run(*args); });
}

}  // namespace
}  // namespace blursim::cli

BLURSIM_REGISTER_COMMAND("run", 25, blursim::cli::install);
