// Every key of a run config, declared once. Defaults marked [choice] in MODEL.md are ours where
// the papers are silent; the doc strings say why.
#include <cstdio>

#include "models/cache/replacement_policy.hpp"
#include "sim/config/config_loader.hpp"
#include "sim/config/run_config.hpp"

namespace blursim::config {
namespace {

using S = Schema<RunConfig>;

// A choice whose values are the names themselves: the implementations registered by name.
std::vector<std::pair<std::string, std::string>> named_choices(
    const std::vector<std::string>& names) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const std::string& n : names) out.emplace_back(n, n);
  return out;
}

Schema<RunConfig> build() {
  S s;
  s.path("scene", BLURSIM_FIELD(scene),
         {.required = true, .must_exist = true,
          .doc = "the scene to render: a scene YAML (built into a trace on the fly) or a trace "
                 "file (.btrace); relative to this config file"});
  s.integer("seed", BLURSIM_FIELD(seed),
            {.def = 1, .min = 0, .max = std::numeric_limits<std::int64_t>::max(), .unit = "",
             .doc = "seed of every random choice (sample scrambling, random replacement): the same "
                    "config and seed give bit-identical results"});

  s.integer("frame.width", BLURSIM_FIELD(frame.width),
            {.def = 0, .min = 0, .max = 16384, .unit = "px",
             .doc = "viewport width; 0 keeps the scene's (1280 for the bundled scenes). A scene YAML is "
                    "built at this size; a trace file's viewport is resized (stretched if the "
                    "aspect ratio changes)"});
  s.integer("frame.height", BLURSIM_FIELD(frame.height),
            {.def = 0, .min = 0, .max = 16384, .unit = "px",
             .doc = "viewport height; 0 keeps the scene's (720 for the bundled scenes)"});
  s.integer("frame.spp", BLURSIM_FIELD(frame.spp),
            {.def = 0, .min = 0, .max = 64, .unit = "samples",
             .doc = "visibility samples per pixel, 1 to 64; 0 keeps the scene's"});

  const S::ChoiceOptions<EffectMode> effect{
      .names = {{"auto", EffectMode::automatic}, {"on", EffectMode::on}, {"off", EffectMode::off}},
      .def = "auto", .doc = ""};
  auto motion = effect;
  motion.doc = "motion blur: auto simulates it only where vertices move (MODEL.md §10), on forces "
               "the general time-dependent path everywhere (for equivalence tests), off renders "
               "every sample at shading.t_ref";
  s.choice("effects.motion", BLURSIM_FIELD(effects.motion), motion);
  auto defocus = effect;
  defocus.doc = "defocus blur: auto simulates it only where the lens radius is > 0, on forces the "
                "general lens path, off renders through the lens centre";
  s.choice("effects.defocus", BLURSIM_FIELD(effects.defocus), defocus);
  s.real("effects.aperture_scale", BLURSIM_FIELD(effects.aperture_scale),
         {.def = 1.0, .min = 0.0, .max = 16.0, .unit = "1",
          .doc = "what-if: multiplies the trace's lens radius, so every circle of confusion "
                 "scales with it (0: a pinhole, no defocus is simulated; the focus distance is "
                 "kept)"});
  s.real("effects.shutter_scale", BLURSIM_FIELD(effects.shutter_scale),
         {.def = 1.0, .min = 0.0, .max = 16.0, .unit = "1",
          .doc = "what-if: scales the shutter interval about its middle, so every vertex's "
                 "motion over the frame scales with it (motion is linear in clip space, MODEL.md "
                 "§1; 0: the scene frozen at mid-shutter, no motion is simulated)"});

  s.choice("sampling.pattern", BLURSIM_FIELD(sampling.pattern),
           S::ChoiceOptions<SamplePatternKind>{
               .names = {{"sobol", SamplePatternKind::sobol},
                         {"random", SamplePatternKind::random},
                         {"jittered", SamplePatternKind::jittered}},
               .def = "sobol",
               .doc = "[choice] visibility sample pattern: Owen-scrambled Sobol (low discrepancy "
                      "in 5D), uniform random, or jittered strata; decorrelated per pixel"});
  s.choice("sampling.shutter_shape", BLURSIM_FIELD(sampling.shutter_shape),
           S::ChoiceOptions<ShutterShapeKind>{
               .names = {{"box", ShutterShapeKind::box},
                         {"tapered_box", ShutterShapeKind::tapered_box}},
               .def = "box",
               .doc = "[choice] shutter weight S(t): a box (instant open and close) or a box with "
                      "linear ramps of sampling.shutter_taper at each end"});
  s.real("sampling.shutter_taper", BLURSIM_FIELD(sampling.shutter_taper),
         {.def = 0.25, .min = 0.0, .max = 0.5, .unit = "shutter",
          .doc = "[choice] length of each ramp of the tapered shutter, as a fraction of the "
                 "shutter interval"});
  s.choice("sampling.aperture_shape", BLURSIM_FIELD(sampling.aperture_shape),
           S::ChoiceOptions<ApertureShapeKind>{
               .names = {{"disk", ApertureShapeKind::disk},
                         {"tapered_disk", ApertureShapeKind::tapered_disk}},
               .def = "disk",
               .doc = "[choice] aperture weight A(u,v): a uniform disk or a disk whose weight "
                      "falls linearly to 0 over the outer sampling.aperture_taper of the radius"});
  s.real("sampling.aperture_taper", BLURSIM_FIELD(sampling.aperture_taper),
         {.def = 0.25, .min = 0.0, .max = 1.0, .unit = "radius",
          .doc = "[choice] width of the fall-off of the tapered disk, as a fraction of the radius"});

  s.integer("raster.tile_size", BLURSIM_FIELD(raster.tile_size),
            {.def = 8, .min = 1, .max = 256, .unit = "px",
             .doc = "[choice] side of the square screen tiles the rasterizer walks (a power of "
                    "two); cache reuse depends on it"});
  s.choice("raster.traversal", BLURSIM_FIELD(raster.traversal),
           S::ChoiceOptions<Traversal>{
               .names = {{"row_major", Traversal::row_major}, {"morton", Traversal::morton}},
               .def = "row_major",
               .doc = "order of tiles within a triangle's bounds: row by row, or along a Morton "
                      "(Z-order) curve"});
  s.boolean("raster.tile_bounds", BLURSIM_FIELD(raster.tile_bounds),
            {.def = true,
             .doc = "use per-tile time and lens intervals to skip samples that cannot be covered "
                    "(raises raster.ste; never changes coverage)"});
  s.boolean("raster.backface_cull", BLURSIM_FIELD(raster.backface_cull),
            {.def = false,
             .doc = "cull back-facing samples; decided per sample since orientation changes "
                    "during the shutter (MODEL.md §3)"});

  s.choice("shading.mode", BLURSIM_FIELD(shading.mode),
           S::ChoiceOptions<ShadingMode>{
               .names = {{"supersample", ShadingMode::supersample},
                         {"ds", ShadingMode::ds},
                         {"aas", ShadingMode::aas}},
               .def = "ds",
               .doc = "shading grid: supersample (every covered sample shaded, the reference), "
                      "ds (decoupled sampling, Ragan-Kelley et al. 2011: 1-px cells) or aas "
                      "(adaptive anisotropic shading, Vaidyanathan et al. 2012: per-primitive "
                      "motion-aligned cells from the blur's frequency bounds, MODEL.md §5)"});
  s.real("shading.t_ref", BLURSIM_FIELD(shading.t_ref),
         {.def = 0.5, .min = 0.0, .max = 1.0, .unit = "shutter",
          .doc = "[choice] reference time of the shading space, as a fraction of the shutter"});
  s.real("shading.ds_spacing", BLURSIM_FIELD(shading.ds_spacing),
         {.def = 1.0, .min = 0.25, .max = 16.0, .unit = "px",
          .doc = "[choice] cell size of the DS shading grid (a quad is 2×2 cells)"});
  s.real("aas.epsilon", BLURSIM_FIELD(aas.epsilon),
         {.def = 0.1, .min = 1.0e-3, .max = 0.5, .unit = "1",
          .doc = "[choice] spectrum threshold ε: the shutter and aperture bounds f_S, f_A are the "
                 "frequencies beyond which |Ŝ| and |Â| stay below ε (smaller: finer grids, less "
                 "blur of the shading)"});
  s.real("aas.max_spacing", BLURSIM_FIELD(aas.max_spacing),
         {.def = 8.0, .min = 1.0, .max = 64.0, .unit = "px",
          .doc = "[choice] d_max: the coarsest AAS cell spacing on either axis (spacings are "
                 "clamped to [1, d_max] px)"});
  s.integer("cache.capacity_quads", BLURSIM_FIELD(cache.capacity_quads),
            {.def = 1024, .min = 1, .max = 1048576, .unit = "quads",
             .doc = "memoization cache capacity per raster unit, in 2×2 shading quads"});
  s.integer("cache.ways", BLURSIM_FIELD(cache.ways),
            {.def = 0, .min = 0, .max = 1048576, .unit = "ways",
             .doc = "associativity; 0 = fully associative; otherwise capacity_quads must be a "
                    "multiple of it"});
  s.choice("cache.policy", BLURSIM_FIELD(cache.policy),
           S::ChoiceOptions<std::string>{
               .names = named_choices(ReplacementPolicyRegistry::names()),
               .def = "lru",
               .doc = "replacement policy per set: LRU, FIFO, seeded random, or tree pseudo-LRU "
                      "(power-of-two ways)"});
  s.integer("cache.raster_units", BLURSIM_FIELD(cache.raster_units),
            {.def = 1, .min = 1, .max = 64, .unit = "units",
             .doc = "raster units, each with its own cache (sort-last); screen tiles of "
                    "cache.unit_tile_px are interleaved across them"});
  s.integer("cache.unit_tile_px", BLURSIM_FIELD(cache.unit_tile_px),
            {.def = 64, .min = 8, .max = 1024, .unit = "px",
             .doc = "side of the screen tiles distributed over the raster units"});

  s.choice("resolve.filter", BLURSIM_FIELD(resolve.filter),
           S::ChoiceOptions<PixelFilter>{
               .names = {{"box", PixelFilter::box}, {"tent", PixelFilter::tent},
                         {"gaussian", PixelFilter::gaussian},
                         {"blackman_harris", PixelFilter::blackman_harris}},
               .def = "box",
               .doc = "[choice] pixel reconstruction filter R of the resolve (MODEL.md §7)"});
  s.real("resolve.radius", BLURSIM_FIELD(resolve.radius),
         {.def = 0.5, .min = 0.5, .max = 4.0, .unit = "px",
          .doc = "filter radius; 0.5 with box is the 1-px box of MODEL.md §7"});

  // The timed model's defaults describe one slice of a 2012-era GPU: a GPC of an NVIDIA GeForce
  // GTX 680 (Kepler GK104, 1006 MHz: one raster engine of 8 px/clock, 2 SMX = 12 SIMD32 groups,
  // 8 of the chip's 32 ROPs), rounded. The `timing` group is read only when timing.mode is cycle
  // (timing.* costs also give cycles.estimate in both modes).
  s.choice("timing.mode", BLURSIM_FIELD(timing.mode),
           S::ChoiceOptions<TimingMode>{
               .names = {{"functional", TimingMode::functional}, {"cycle", TimingMode::cycle}},
               .def = "functional",
               .doc = "functional: no timed model is built (MODEL.md §10); cycle: the timed model "
                      "attaches cycles to the functional pipeline's work, trace-driven, so every "
                      "functional statistic and the image are identical in both modes"});
  s.real("timing.clock_mhz", BLURSIM_FIELD(timing.clock_mhz),
         {.def = 1000.0, .min = 1.0, .max = 100000.0, .unit = "MHz",
          .doc = "clock of every timed unit (GK104: 1006 MHz); frame_time_ms is at this clock"});
  s.integer("timing.input_assembler.triangles_per_cycle",
            BLURSIM_FIELD(timing.ia_triangles_per_cycle),
            {.def = 1, .min = 1, .max = 64, .unit = "triangles/cycle",
             .doc = "input assembler throughput (a Kepler PolyMorph/raster engine: about one "
                    "triangle per clock per GPC)"});
  s.integer("timing.setup.cycles_per_triangle", BLURSIM_FIELD(timing.setup_cycles_per_triangle),
            {.def = 1, .min = 1, .max = 4096, .unit = "cycles",
             .doc = "setup cycles of a triangle (edge equations, 5D bounds); a culled triangle "
                    "costs one cycle"});
  s.integer("timing.setup.alu_width", BLURSIM_FIELD(timing.setup_alu_width),
            {.def = 16, .min = 1, .max = 4096, .unit = "ops/cycle",
             .doc = "arithmetic operations per cycle of the setup unit's ALU: a triangle's AAS "
                    "setup adds ceil(aas setup ops / alu_width) cycles "
                    "(aas.setup_ops_per_triangle is about 250 on the bundled scenes: +16)"});
  s.integer("timing.rasterizer.sample_tests_per_cycle",
            BLURSIM_FIELD(timing.raster_tests_per_cycle),
            {.def = 32, .min = 1, .max = 4096, .unit = "tests/cycle",
             .doc = "coverage tests per cycle of each raster unit (8 px/clock × 4 samples); a "
                    "tile costs max(1, ceil(tests / rate)) cycles"});
  s.integer("timing.depth.samples_per_cycle", BLURSIM_FIELD(timing.depth_samples_per_cycle),
            {.def = 32, .min = 1, .max = 4096, .unit = "samples/cycle",
             .doc = "early depth tests per cycle of each raster unit's depth unit (8 ZROPs × 4 "
                    "samples); a tile with covered samples costs max(1, ceil(covered / rate))"});
  s.integer("timing.mapper.lookups_per_cycle", BLURSIM_FIELD(timing.mapper_lookups_per_cycle),
            {.def = 8, .min = 1, .max = 4096, .unit = "lookups/cycle",
             .doc = "shading mapper (memoization cache) lookups per cycle of each raster unit"});
  s.integer("timing.mapper.hit_latency", BLURSIM_FIELD(timing.mapper_hit_latency),
            {.def = 4, .min = 0, .max = 4096, .unit = "cycles",
             .doc = "cycles from a hit's lookup, or a shaded quad's return, to its samples "
                    "leaving for the ROP"});
  s.integer("timing.mapper.pending_limit", BLURSIM_FIELD(timing.mapper_pending_limit),
            {.def = 64, .min = 1, .max = 65536, .unit = "quads",
             .doc = "pending entries per raster unit: quads sent to the shaders and not yet "
                    "filled; at the limit a miss stalls the mapper"});
  s.integer("timing.shader.cores", BLURSIM_FIELD(timing.shader_cores),
            {.def = 12, .min = 1, .max = 4096, .unit = "cores",
             .doc = "SIMD cores of the shader array (2 SMX × 6 SIMD32 groups), each shading one "
                    "quad at a time"});
  s.integer("timing.shader.simd_lanes", BLURSIM_FIELD(timing.shader_simd_lanes),
            {.def = 32, .min = 1, .max = 4096, .unit = "lanes",
             .doc = "lanes per core: a quad of `l` lanes (4; 1 in supersample mode) of a material "
                    "of alu_ops_per_quad operations per lane occupies its core for "
                    "ceil(l · alu_ops_per_quad / simd_lanes) cycles"});
  s.integer("timing.shader.latency", BLURSIM_FIELD(timing.shader_latency),
            {.def = 24, .min = 0, .max = 65536, .unit = "cycles",
             .doc = "pipeline latency of a quad beyond its issue cycles (operand fetch, texture "
                    "round trip, write-back)"});
  s.integer("timing.shader.quads_in_flight", BLURSIM_FIELD(timing.shader_quads_in_flight),
            {.def = 256, .min = 1, .max = 65536, .unit = "quads",
             .doc = "quads issued to the shader array and not yet complete; at the limit the "
                    "array stops issuing"});
  s.integer("timing.rop.samples_per_cycle", BLURSIM_FIELD(timing.rop_samples_per_cycle),
            {.def = 16, .min = 1, .max = 4096, .unit = "samples/cycle",
             .doc = "colour samples written per cycle by the ROP shared by the raster units (8 "
                    "ROPs, two samples each per clock with 4× MSAA compression)"});
  s.integer("timing.fifo.ia_setup", BLURSIM_FIELD(timing.fifo_ia_setup),
            {.def = 16, .min = 1, .max = 65536, .unit = "triangles",
             .doc = "depth of the FIFO from the input assembler to setup"});
  s.integer("timing.fifo.setup_raster", BLURSIM_FIELD(timing.fifo_setup_raster),
            {.def = 16, .min = 1, .max = 65536, .unit = "triangles",
             .doc = "depth of each FIFO from setup to a raster unit"});
  s.integer("timing.fifo.raster_depth", BLURSIM_FIELD(timing.fifo_raster_depth),
            {.def = 16, .min = 1, .max = 65536, .unit = "tiles",
             .doc = "depth of each FIFO from a rasterizer to its depth unit"});
  s.integer("timing.fifo.depth_mapper", BLURSIM_FIELD(timing.fifo_depth_mapper),
            {.def = 16, .min = 1, .max = 65536, .unit = "tiles",
             .doc = "depth of each FIFO from a depth unit to its shading mapper"});
  s.integer("timing.fifo.mapper_shader", BLURSIM_FIELD(timing.fifo_mapper_shader),
            {.def = 32, .min = 1, .max = 65536, .unit = "quads",
             .doc = "depth of each FIFO of missed quads from a mapper to the shader array"});
  s.integer("timing.fifo.mapper_rop", BLURSIM_FIELD(timing.fifo_mapper_rop),
            {.def = 16, .min = 1, .max = 65536, .unit = "batches",
             .doc = "depth of each FIFO of hit samples (one batch per mapper cycle) from a "
                    "mapper to the ROP"});
  s.integer("timing.fifo.latency", BLURSIM_FIELD(timing.fifo_latency),
            {.def = 1, .min = 1, .max = 4096, .unit = "cycles",
             .doc = "latency of every FIFO between units"});
  s.boolean("timing.timeline", BLURSIM_FIELD(timing.timeline),
            {.def = false,
             .doc = "cycle mode: write timeline.json (Chrome trace events, opens in Perfetto or "
                    "chrome://tracing): a track per unit with its busy intervals, counters of "
                    "FIFO occupancy and cache hit rate, for cycles [timeline_start, "
                    "timeline_end) and at most 1,000,000 events"});
  s.integer("timing.timeline_start", BLURSIM_FIELD(timing.timeline_start),
            {.def = 0, .min = 0, .max = std::numeric_limits<std::int64_t>::max(), .unit = "cycles",
             .doc = "first cycle of the timeline window"});
  s.integer("timing.timeline_end", BLURSIM_FIELD(timing.timeline_end),
            {.def = 200000, .min = 1, .max = std::numeric_limits<std::int64_t>::max(),
             .unit = "cycles", .doc = "end (exclusive) of the timeline window"});

  s.boolean("output.image", BLURSIM_FIELD(output.image),
            {.def = true, .doc = "write image.exr (resolved linear RGB, 32-bit float)"});
  s.boolean("output.heatmap", BLURSIM_FIELD(output.heatmap),
            {.def = false, .doc = "write shading_heatmap.exr: shader invocations per pixel"});
  s.boolean("output.sample_count_map", BLURSIM_FIELD(output.sample_count_map),
            {.def = false, .doc = "write sample_counts.exr: covered samples per pixel"});
  s.boolean("output.cache_trace", BLURSIM_FIELD(output.cache_trace),
            {.def = false, .doc = "write cache_trace.csv: one line per cache access (key, set, "
                                  "outcome), in order"});
  s.path("output.reference_image", BLURSIM_FIELD(output.reference_image),
         {.required = false, .must_exist = true,
          .doc = "an image.exr to compare with (image.rmse, image.psnr); empty for none"});

  s.check([](const RunConfig& c, const FlatValues& flat, ExitCode code) {
    auto where = [&](const char* key) {
      auto it = flat.find(key);
      return it != flat.end() ? it->second.where : SourceLocation{"(defaults)"};
    };
    if (c.cache.ways > 0 && c.cache.capacity_quads % c.cache.ways != 0)
      throw ConfigError(code, where("cache.ways"), "cache.ways",
                        "cache.capacity_quads (" + std::to_string(c.cache.capacity_quads) +
                            ") must be a multiple of cache.ways (" + std::to_string(c.cache.ways) +
                            "); use 0 for fully associative");
    if (c.cache.policy == "plru") {
      const std::int64_t ways = c.cache.ways == 0 ? c.cache.capacity_quads : c.cache.ways;
      if ((ways & (ways - 1)) != 0)
        throw ConfigError(code, where("cache.policy"), "cache.policy",
                          "tree pseudo-LRU needs a power-of-two number of ways, found " +
                              std::to_string(ways));
    }
    if (c.timing.timeline_end <= c.timing.timeline_start)
      throw ConfigError(code, where("timing.timeline_end"), "timing.timeline_end",
                        "the timeline window [" + std::to_string(c.timing.timeline_start) + ", " +
                            std::to_string(c.timing.timeline_end) +
                            ") is empty; timeline_end must exceed timeline_start");
    const std::int64_t t = c.raster.tile_size;
    if ((t & (t - 1)) != 0)
      throw ConfigError(code, where("raster.tile_size"), "raster.tile_size",
                        "expected a power of two, found " + std::to_string(t));
    // Sort-last: a raster unit walks raster tiles inside the screen tiles it owns, so a raster
    // tile may not span two units' tiles (raster tiles are aligned to multiples of their size).
    if (c.cache.raster_units > 1 && c.cache.unit_tile_px % t != 0)
      throw ConfigError(code, where("cache.unit_tile_px"), "cache.unit_tile_px",
                        "with cache.raster_units > 1 each raster tile must lie in one unit's "
                        "screen tile, so cache.unit_tile_px (" +
                            std::to_string(c.cache.unit_tile_px) +
                            ") must be a multiple of raster.tile_size (" + std::to_string(t) +
                            "); raise unit_tile_px or lower tile_size");
  });
  return s;
}

}  // namespace

const Schema<RunConfig>& run_schema() {
  static const Schema<RunConfig> schema = build();
  return schema;
}

RunConfig load_run_config(const std::filesystem::path& file,
                          const std::vector<std::string>& overrides) {
  return load_config(run_schema(), file, overrides, "config", ExitCode::usage);
}

std::string resolved_yaml(const RunConfig& config) {
  YAML::Emitter out;
  run_schema().emit(config, out);
  return std::string(out.c_str()) + "\n";
}

std::string config_hash(const RunConfig& config) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char ch : resolved_yaml(config)) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace blursim::config
