// The typed configuration of one simulation run (`blursim run CONFIG.yaml`). Each key is declared
// once, in the lists below: its field here and its schema entry (default, range, unit, meaning)
// come from the same line (sim/config/config_keys.hpp); run_schema.cpp adds the checks that
// involve several keys. Enumerations belong to the models and traces that use them, with their
// names tables; names of registered implementations (shading grids, replacement policies, pixel
// filters) come from their registries, so a new one needs no edit here.
#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "models/raster/sample_pattern.hpp"
#include "models/raster/traversal.hpp"
#include "models/shading/aas_setup.hpp"
#include "sim/config/config_keys.hpp"
#include "sim/config/schema.hpp"
#include "traces/format/trace.hpp"

namespace blursim::config {

// Whether a blur effect is simulated (MODEL.md §10).
enum class EffectMode { automatic, on, off };
enum class TimingMode { functional, cycle };
// Where the timed model runs a triangle's AAS setup (MODEL.md §9).
enum class AasSetupUnit { shader_array, setup_alu };
// What the memoization caches keep from one frame of a sequence to the next (MODEL.md §6).
enum class CacheAcrossFrames { flush, carry };
// The order the raster units see the frame's work (MODEL.md §3): triangle by triangle (sort-last,
// immediate mode) or bin by bin of the units' screen tiles (sort-middle).
enum class RasterSort { last, middle };

#define BLURSIM_ROOT_KEYS(KEY)                                                             \
  KEY(path, std::filesystem::path, scene, "scene", .required = true, .must_exist = true,   \
      .doc =                                                                               \
          "the scene to render: a scene YAML (built into a trace on the fly) or a trace "  \
          "file (.btrace); relative to this config file")                                  \
  KEY(integer, std::uint64_t, seed, "seed", .def = 1, .min = 0,                            \
      .max = std::numeric_limits<std::int64_t>::max(), .unit = "",                         \
      .doc =                                                                               \
          "seed of every random choice (sample scrambling, random replacement): the same " \
          "config and seed give bit-identical results")

#define BLURSIM_FRAME_KEYS(KEY)                                                                    \
  KEY(integer, std::int64_t, width, "frame.width", .def = 0, .min = 0, .max = 16384, .unit = "px", \
      .doc =                                                                                       \
          "viewport width; 0 keeps the scene's (1280 for the bundled scenes). A scene "            \
          "YAML is built at this size; a trace file's viewport is resized (stretched if "          \
          "the aspect ratio changes)")                                                             \
  KEY(integer, std::int64_t, height, "frame.height", .def = 0, .min = 0, .max = 16384,             \
      .unit = "px", .doc = "viewport height; 0 keeps the scene's (720 for the bundled scenes)")    \
  KEY(integer, std::int64_t, spp, "frame.spp", .def = 0, .min = 0, .max = 64, .unit = "samples",   \
      .doc = "visibility samples per pixel, 1 to 64; 0 keeps the scene's")

#define BLURSIM_EFFECTS_KEYS(KEY)                                                                  \
  KEY(choice, EffectMode, motion, "effects.motion", .names = effect_mode_names(), .def = "auto",   \
      .doc =                                                                                       \
          "motion blur: auto simulates it only where vertices move (MODEL.md §10), on "           \
          "forces the general time-dependent path everywhere (for equivalence tests), off "        \
          "renders every sample at shading.t_ref")                                                 \
  KEY(choice, EffectMode, defocus, "effects.defocus", .names = effect_mode_names(), .def = "auto", \
      .doc =                                                                                       \
          "defocus blur: auto simulates it only where the lens radius is > 0, on forces "          \
          "the general lens path, off renders through the lens centre")                            \
  KEY(real, double, aperture_scale, "effects.aperture_scale", .def = 1.0, .min = 0.0, .max = 16.0, \
      .unit = "1",                                                                                 \
      .doc =                                                                                       \
          "what-if: multiplies the trace's lens radius, so every circle of confusion "             \
          "scales with it (0: a pinhole, no defocus is simulated; the focus distance is "          \
          "kept)")                                                                                 \
  KEY(real, double, shutter_scale, "effects.shutter_scale", .def = 1.0, .min = 0.0, .max = 16.0,   \
      .unit = "1",                                                                                 \
      .doc =                                                                                       \
          "what-if: scales the shutter interval about its middle, so every vertex's "              \
          "motion over the frame scales with it (motion is linear in clip space, "                 \
          "MODEL.md §1; 0: the scene frozen at mid-shutter, no motion is simulated)")

#define BLURSIM_SAMPLING_KEYS(KEY)                                                                \
  KEY(choice, raster::PatternKind, pattern, "sampling.pattern",                                   \
      .names = choice_names(raster::pattern_kind_names), .def = "sobol",                          \
      .doc =                                                                                      \
          "[choice] visibility sample pattern: Owen-scrambled Sobol (low discrepancy in "         \
          "5D), uniform random, or jittered strata; decorrelated per pixel")                      \
  KEY(choice, std::optional<traces::ShutterShape>, shutter_shape, "sampling.shutter_shape",       \
      .names = scene_or(traces::shutter_shape_names), .def = "scene",                             \
      .doc =                                                                                      \
          "shutter weight S(t): scene takes the trace's own shape and taper (what the "           \
          "scene YAML's shutter.shape says); box (instant open and close) or tapered_box "        \
          "(linear ramps of sampling.shutter_taper at each end) override it")                     \
  KEY(real, double, shutter_taper, "sampling.shutter_taper", .def = 0.25, .min = 0.0, .max = 0.5, \
      .unit = "shutter",                                                                          \
      .doc =                                                                                      \
          "[choice] length of each ramp of the tapered shutter, as a fraction of the "            \
          "shutter interval")                                                                     \
  KEY(choice, std::optional<traces::ApertureShape>, aperture_shape, "sampling.aperture_shape",    \
      .names = scene_or(traces::aperture_shape_names), .def = "scene",                            \
      .doc =                                                                                      \
          "aperture weight A(u,v): scene takes the trace's own shape and taper (the "             \
          "scene YAML's lens.aperture_shape); disk (uniform) or tapered_disk (weight "            \
          "falling linearly to 0 over the outer sampling.aperture_taper of the radius) "          \
          "override it")                                                                          \
  KEY(real, double, aperture_taper, "sampling.aperture_taper", .def = 0.25, .min = 0.0,           \
      .max = 1.0, .unit = "radius",                                                               \
      .doc =                                                                                      \
          "[choice] width of the fall-off of the tapered disk, as a fraction of the "             \
          "radius")

#define BLURSIM_RASTER_KEYS(KEY)                                                              \
  KEY(integer, std::int64_t, tile_size, "raster.tile_size", .def = 8, .min = 1, .max = 256,   \
      .unit = "px",                                                                           \
      .doc =                                                                                  \
          "[choice] side of the square screen tiles the rasterizer walks (a power of "        \
          "two); cache reuse depends on it")                                                  \
  KEY(choice, raster::TileOrder, traversal, "raster.traversal",                               \
      .names = choice_names(raster::tile_order_names), .def = "row_major",                    \
      .doc =                                                                                  \
          "order of tiles within a triangle's bounds: row by row, or along a Morton "         \
          "(Z-order) curve")                                                                  \
  KEY(boolean, bool, tile_bounds, "raster.tile_bounds", .def = true,                          \
      .doc =                                                                                  \
          "use per-tile time and lens intervals to skip samples that cannot be covered "      \
          "(raises raster.ste; never changes coverage)")                                      \
  KEY(boolean, bool, edge_bounds, "raster.edge_bounds", .def = false,                         \
      .doc =                                                                                  \
          "also skip, per tile and time bin, the samples that one of three half-planes "      \
          "holding the triangle over the bin and the whole lens rules out (hyperplane "       \
          "culling; raises raster.ste; never changes coverage)")                              \
  KEY(boolean, bool, backface_cull, "raster.backface_cull", .def = false,                     \
      .doc =                                                                                  \
          "cull back-facing samples; decided per sample since orientation changes during "    \
          "the shutter (MODEL.md §3)")                                                        \
  KEY(integer, std::int64_t, bin_rows, "raster.bin_rows", .def = 0, .min = 0, .max = 1 << 20, \
      .unit = "px",                                                                           \
      .doc =                                                                                  \
          "binned rendering: the frame in full-width bins of this many rows (a multiple "     \
          "of raster.tile_size), each rasterized, shaded and resolved before the next "       \
          "with the triangles that overlap it in draw order, so that only one bin's "         \
          "samples are held (MODEL.md §3); the caches see the lookups bin by bin. 0: the "   \
          "whole frame at once (immediate mode)")                                             \
  KEY(choice, RasterSort, sort, "raster.sort",                                                \
      .names = {{"last", RasterSort::last}, {"middle", RasterSort::middle}}, .def = "last",   \
      .doc =                                                                                  \
          "when the raster units get a triangle: last (as it comes, each unit walking the "   \
          "triangle's tiles in the screen tiles it owns) or middle (a binning pass lists "    \
          "every triangle in each cache.unit_tile_px square it reaches, then each square "    \
          "runs its triangles in draw order: a tiled, Larrabee-style pipeline; MODEL.md §3)")

#define BLURSIM_SHADING_KEYS(KEY)                                                                  \
  KEY(choice, std::string, mode, "shading.mode", .names = shading_mode_names(), .def = "ds",       \
      .doc =                                                                                       \
          "shading grid: supersample (every covered sample shaded, the reference), ds "            \
          "(decoupled sampling, Ragan-Kelley et al. 2011: 1-px cells) or aas (adaptive "           \
          "anisotropic shading, Vaidyanathan et al. 2012: per-primitive motion-aligned cells "     \
          "from the blur's frequency bounds, MODEL.md §5), aas_split (AAS with its bounds per "   \
          "sub-triangle of a large primitive, §5.6), cps (coarse pixel shading, Vaidyanathan et " \
          "al. 2014: per primitive the coarsest of 7 screen-aligned rates, 1x1 to 4x4 px, that "   \
          "keeps what AAS keeps, §5.7), texture_space (texel cells of the primitive's texture "   \
          "coordinates, per axis and lookup the coarsest power of two that keeps what the pixel "  \
          "and AAS's bounds leave, §5.8); "                                                       \
          "every registered grid is listed")                                                       \
  KEY(real, double, t_ref, "shading.t_ref", .def = 0.5, .min = 0.0, .max = 1.0, .unit = "shutter", \
      .doc =                                                                                       \
          "[choice] reference time of the shading space, as a fraction of the shutter, in "        \
          "[0, 1)")                                                                                \
  KEY(real, double, ds_spacing, "shading.ds_spacing", .def = 1.0, .min = 0.25, .max = 16.0,        \
      .unit = "px", .doc = "[choice] cell size of the DS shading grid (a quad is 2×2 cells)")

#define BLURSIM_AAS_KEYS(KEY)                                                                   \
  KEY(real, double, epsilon, "aas.epsilon", .def = 0.1, .min = 1.0e-3, .max = 0.5, .unit = "1", \
      .doc =                                                                                    \
          "[choice] spectrum threshold ε: the shutter and aperture bounds f_S, f_A are "       \
          "the frequencies beyond which |Ŝ| and |Â| stay below ε (smaller: finer grids, "    \
          "less blur of the shading)")                                                          \
  KEY(real, double, max_spacing, "aas.max_spacing", .def = 8.0, .min = 1.0, .max = 64.0,        \
      .unit = "px",                                                                             \
      .doc =                                                                                    \
          "[choice] d_max: the coarsest AAS cell spacing on either axis (spacings are "         \
          "clamped to [1, d_max] px)")                                                          \
  KEY(choice, shading::AasDirection, direction, "aas.direction",                                \
      .names = {{"nearest", shading::AasDirection::nearest},                                    \
                {"mean", shading::AasDirection::mean}},                                         \
      .def = "mean",                                                                            \
      .doc =                                                                                    \
          "[choice] the direction the grid follows and the motion bound is taken about: "       \
          "nearest (of the hull of vertex motions' point nearest to 0: the tightest bound) or " \
          "mean (of the mean vertex motion: about half the operations; MODEL.md §5.3)")         \
  KEY(choice, shading::AasOrigin, origin, "aas.origin",                                         \
      .names = {{"corner", shading::AasOrigin::corner},                                         \
                {"vertex", shading::AasOrigin::vertex},                                         \
                {"screen", shading::AasOrigin::screen}},                                        \
      .def = "corner",                                                                          \
      .doc =                                                                                    \
          "[choice] where an AAS grid's cells start: corner (the reference triangle's "         \
          "bounding-box corner in the grid's frame, so quads are whole there), vertex (one "    \
          "cell before vertex 0 on both axes: a triangle within a cell of it is one quad) or "  \
          "screen (the screen's origin, as DS's grid: no operations; MODEL.md §5.4)")           \
  KEY(real, double, split_px, "aas.split_px", .def = 32.0, .min = 4.0, .max = 4096.0,           \
      .unit = "px",                                                                             \
      .doc =                                                                                    \
          "[choice] aas_split: the longest reference edge of a sub-triangle; a longer "         \
          "primitive is cut into n × n sub-triangles (n at most 32), each with its own AAS "   \
          "bounds and grid (MODEL.md §5.6)")

#define BLURSIM_CACHE_KEYS(KEY)                                                                    \
  KEY(integer, std::int64_t, capacity_quads, "cache.capacity_quads", .def = 1024, .min = 1,        \
      .max = 1048576, .unit = "quads",                                                             \
      .doc = "memoization cache capacity per raster unit, in 2×2 shading quads")                   \
  KEY(integer, std::int64_t, ways, "cache.ways", .def = 0, .min = 0, .max = 1048576,               \
      .unit = "ways",                                                                              \
      .doc =                                                                                       \
          "associativity; 0 = fully associative; otherwise capacity_quads must be a "              \
          "multiple of it")                                                                        \
  KEY(choice, std::string, policy, "cache.policy", .names = replacement_policy_names(),            \
      .def = "lru",                                                                                \
      .doc =                                                                                       \
          "replacement policy per set: LRU, FIFO, seeded random, or tree pseudo-LRU "              \
          "(power-of-two ways); every registered policy is listed")                                \
  KEY(integer, std::int64_t, raster_units, "cache.raster_units", .def = 1, .min = 1, .max = 64,    \
      .unit = "units",                                                                             \
      .doc =                                                                                       \
          "raster units, each with its own cache (sort-last); screen tiles of "                    \
          "cache.unit_tile_px are interleaved across them")                                        \
  KEY(integer, std::int64_t, unit_tile_px, "cache.unit_tile_px", .def = 64, .min = 8, .max = 1024, \
      .unit = "px", .doc = "side of the screen tiles distributed over the raster units")           \
  KEY(choice, CacheAcrossFrames, across_frames, "cache.across_frames",                             \
      .names = {{"flush", CacheAcrossFrames::flush}, {"carry", CacheAcrossFrames::carry}},         \
      .def = "flush",                                                                              \
      .doc =                                                                                       \
          "between the frames of a sequence: flush (every frame starts with empty caches) or "     \
          "carry (the entries and replacement state stay; no quad of one frame hits another's, "   \
          "whose shading inputs differ, so the old entries only take space until replaced)")

#define BLURSIM_RESOLVE_KEYS(KEY)                                                                 \
  KEY(choice, std::string, filter, "resolve.filter", .names = pixel_filter_names(), .def = "box", \
      .doc = "[choice] pixel reconstruction filter R of the resolve (MODEL.md §7)")               \
  KEY(real, double, radius, "resolve.radius", .def = 0.5, .min = 0.5, .max = 4.0, .unit = "px",   \
      .doc = "filter radius; 0.5 with box is the 1-px box of MODEL.md §7")

#define BLURSIM_TIMING_KEYS(KEY)                                                                  \
  KEY(choice, TimingMode, mode, "timing.mode",                                                    \
      .names = {{"functional", TimingMode::functional}, {"cycle", TimingMode::cycle}},            \
      .def = "functional",                                                                        \
      .doc =                                                                                      \
          "functional: no timed model is built (MODEL.md §10); cycle: the timed model "          \
          "attaches cycles to the functional pipeline's work, trace-driven, so every "            \
          "functional statistic and the image are identical in both modes")                       \
  KEY(real, double, clock_mhz, "timing.clock_mhz", .def = 1000.0, .min = 1.0, .max = 100000.0,    \
      .unit = "MHz",                                                                              \
      .doc = "clock of every timed unit (GK104: 1006 MHz); frame_time_ms is at this clock")       \
  KEY(integer, std::uint32_t, ia_rate, "timing.input_assembler.triangles_per_cycle", .def = 1,    \
      .min = 1, .max = 64, .unit = "triangles/cycle",                                             \
      .doc =                                                                                      \
          "input assembler throughput (a Kepler PolyMorph/raster engine: about one "              \
          "triangle per clock per GPC)")                                                          \
  KEY(integer, std::uint32_t, setup_cycles, "timing.setup.cycles_per_triangle", .def = 1,         \
      .min = 1, .max = 4096, .unit = "cycles",                                                    \
      .doc =                                                                                      \
          "setup cycles of a triangle (edge equations, 5D bounds); a culled triangle "            \
          "costs one cycle")                                                                      \
  KEY(choice, AasSetupUnit, aas_setup_on, "timing.setup.aas_on",                                  \
      .names = {{"shader_array", AasSetupUnit::shader_array},                                     \
                {"setup_alu", AasSetupUnit::setup_alu}},                                          \
      .def = "shader_array",                                                                      \
      .doc =                                                                                      \
          "where a triangle's AAS setup runs: shader_array (a programmable per-triangle stage, "  \
          "each triangle a lane of a full SIMD batch: ceil(ops / timing.shader.simd_lanes) "      \
          "core cycles, its latency hidden) or setup_alu (the setup unit's own ALU, "             \
          "timing.setup.alu_width ops a cycle)")                                                  \
  KEY(integer, std::uint32_t, setup_alu_width, "timing.setup.alu_width", .def = 16, .min = 1,     \
      .max = 4096, .unit = "ops/cycle",                                                           \
      .doc =                                                                                      \
          "with timing.setup.aas_on: setup_alu, arithmetic operations per cycle of the setup "    \
          "unit's ALU: a triangle's AAS setup adds ceil(aas setup ops / alu_width) cycles "       \
          "(aas.setup_ops_per_triangle is 138-214 on the bundled scenes: +9 to +14)")             \
  KEY(integer, std::uint32_t, raster_rate, "timing.rasterizer.sample_tests_per_cycle", .def = 32, \
      .min = 1, .max = 4096, .unit = "tests/cycle",                                               \
      .doc =                                                                                      \
          "coverage tests per cycle of each raster unit (8 px/clock × 4 samples); a tile "       \
          "costs max(1, ceil(tests / rate)) cycles")                                              \
  KEY(integer, std::uint32_t, depth_rate, "timing.depth.samples_per_cycle", .def = 32, .min = 1,  \
      .max = 4096, .unit = "samples/cycle",                                                       \
      .doc =                                                                                      \
          "early depth tests per cycle of each raster unit's depth unit (8 ZROPs × 4 "           \
          "samples); a tile with covered samples costs max(1, ceil(covered / rate))")             \
  KEY(integer, std::uint32_t, mapper_rate, "timing.mapper.lookups_per_cycle", .def = 8, .min = 1, \
      .max = 4096, .unit = "lookups/cycle",                                                       \
      .doc = "shading mapper (memoization cache) lookups per cycle of each raster unit")          \
  KEY(integer, std::uint32_t, hit_latency, "timing.mapper.hit_latency", .def = 4, .min = 0,       \
      .max = 4096, .unit = "cycles",                                                              \
      .doc =                                                                                      \
          "cycles from a hit's lookup, or a shaded quad's return, to its samples leaving "        \
          "for the ROP")                                                                          \
  KEY(integer, std::uint32_t, pending_limit, "timing.mapper.pending_limit", .def = 64, .min = 1,  \
      .max = 65536, .unit = "quads",                                                              \
      .doc =                                                                                      \
          "pending entries per raster unit: quads sent to the shaders and not yet "               \
          "filled; at the limit a miss stalls the mapper")                                        \
  KEY(integer, std::uint32_t, shader_cores, "timing.shader.cores", .def = 12, .min = 1,           \
      .max = 4096, .unit = "cores",                                                               \
      .doc =                                                                                      \
          "SIMD cores of the shader array (2 SMX × 6 SIMD32 groups), each shading one "          \
          "quad at a time")                                                                       \
  KEY(integer, std::uint32_t, simd_lanes, "timing.shader.simd_lanes", .def = 32, .min = 1,        \
      .max = 4096, .unit = "lanes",                                                               \
      .doc =                                                                                      \
          "lanes per core: a quad of `l` lanes (4; 1 in supersample mode) of a material "         \
          "of alu_ops_per_quad operations per lane occupies its core for ceil(l · "              \
          "alu_ops_per_quad / simd_lanes) cycles")                                                \
  KEY(integer, std::uint32_t, shader_alu_ops, "timing.shader.alu_ops", .def = 0, .min = 0,        \
      .max = 1048576, .unit = "ops/lane",                                                         \
      .doc =                                                                                      \
          "ALU operations of a lane of every material, for a shader-cost what-if; 0: each "       \
          "material's own: its scene's alu_ops_per_quad, or when that is 0 (the default) its "    \
          "program's operations counted from the code plus timing.shader.texture_fetch_ops per "  \
          "texture fetch (MODEL.md §4.1)")                                                        \
  KEY(integer, std::uint32_t, texture_fetch_ops, "timing.shader.texture_fetch_ops", .def = 24,    \
      .min = 0, .max = 65536, .unit = "ops/fetch",                                                \
      .doc =                                                                                      \
          "[choice] the ALU issue slots a lane's texture fetch costs the shader array in a "      \
          "material's counted cost: a trilinear fetch is two bilinear taps, and a Kepler SMX "    \
          "has 192 ALU lanes to 16 texture units (NVIDIA GK104 whitepaper, 2012): 2 × 12")        \
  KEY(integer, std::uint32_t, shader_latency, "timing.shader.latency", .def = 24, .min = 0,       \
      .max = 65536, .unit = "cycles",                                                             \
      .doc =                                                                                      \
          "pipeline latency of a quad beyond its issue cycles (operand fetch, texture "           \
          "round trip, write-back)")                                                              \
  KEY(integer, std::uint32_t, quads_in_flight, "timing.shader.quads_in_flight", .def = 256,       \
      .min = 1, .max = 65536, .unit = "quads",                                                    \
      .doc =                                                                                      \
          "quads issued to the shader array and not yet complete; at the limit the array "        \
          "stops issuing")                                                                        \
  KEY(integer, std::uint32_t, rop_rate, "timing.rop.samples_per_cycle", .def = 16, .min = 1,      \
      .max = 4096, .unit = "samples/cycle",                                                       \
      .doc =                                                                                      \
          "colour samples written per cycle by the ROP shared by the raster units (8 "            \
          "ROPs, two samples each per clock with 4× MSAA compression)")                           \
  KEY(integer, std::uint32_t, fifo_ia_setup, "timing.fifo.ia_setup", .def = 16, .min = 1,         \
      .max = 65536, .unit = "triangles",                                                          \
      .doc = "depth of the FIFO from the input assembler to setup")                               \
  KEY(integer, std::uint32_t, fifo_setup_raster, "timing.fifo.setup_raster", .def = 16, .min = 1, \
      .max = 65536, .unit = "triangles", .doc = "depth of each FIFO from setup to a raster unit") \
  KEY(integer, std::uint32_t, fifo_raster_depth, "timing.fifo.raster_depth", .def = 16, .min = 1, \
      .max = 65536, .unit = "tiles",                                                              \
      .doc = "depth of each FIFO from a rasterizer to its depth unit")                            \
  KEY(integer, std::uint32_t, fifo_depth_mapper, "timing.fifo.depth_mapper", .def = 16, .min = 1, \
      .max = 65536, .unit = "tiles",                                                              \
      .doc = "depth of each FIFO from a depth unit to its shading mapper")                        \
  KEY(integer, std::uint32_t, fifo_setup_shader, "timing.fifo.setup_shader", .def = 16, .min = 1, \
      .max = 65536, .unit = "triangles",                                                          \
      .doc = "depth of the FIFO of AAS setups from setup to the shader array")                    \
  KEY(integer, std::uint32_t, fifo_mapper_shader, "timing.fifo.mapper_shader", .def = 32,         \
      .min = 1, .max = 65536, .unit = "quads",                                                    \
      .doc = "depth of each FIFO of missed quads from a mapper to the shader array")              \
  KEY(integer, std::uint32_t, fifo_mapper_rop, "timing.fifo.mapper_rop", .def = 16, .min = 1,     \
      .max = 65536, .unit = "batches",                                                            \
      .doc =                                                                                      \
          "depth of each FIFO of hit samples (one batch per mapper cycle) from a mapper "         \
          "to the ROP")                                                                           \
  KEY(integer, std::uint32_t, fifo_latency, "timing.fifo.latency", .def = 1, .min = 1,            \
      .max = 4096, .unit = "cycles", .doc = "latency of every FIFO between units")                \
  KEY(boolean, bool, timeline, "timing.timeline", .def = false,                                   \
      .doc =                                                                                      \
          "cycle mode: write timeline.json (Chrome trace events, opens in Perfetto or "           \
          "chrome://tracing): a track per unit with its busy intervals, counters of FIFO "        \
          "occupancy and cache hit rate, for cycles [timeline_start, timeline_end) and "          \
          "at most 1,000,000 events")                                                             \
  KEY(integer, std::uint64_t, timeline_start, "timing.timeline_start", .def = 0, .min = 0,        \
      .max = std::numeric_limits<std::int64_t>::max(), .unit = "cycles",                          \
      .doc = "first cycle of the timeline window")                                                \
  KEY(integer, std::uint64_t, timeline_end, "timing.timeline_end", .def = 200000, .min = 1,       \
      .max = std::numeric_limits<std::int64_t>::max(), .unit = "cycles",                          \
      .doc = "end (exclusive) of the timeline window")

#define BLURSIM_OUTPUT_KEYS(KEY)                                                                 \
  KEY(boolean, bool, image, "output.image", .def = true,                                         \
      .doc = "write image.exr (resolved linear RGB, 32-bit float)")                              \
  KEY(boolean, bool, heatmap, "output.heatmap", .def = false,                                    \
      .doc = "write shading_heatmap.exr: shader invocations per pixel")                          \
  KEY(boolean, bool, sample_count_map, "output.sample_count_map", .def = false,                  \
      .doc = "write sample_counts.exr: covered samples per pixel")                               \
  KEY(boolean, bool, cache_trace, "output.cache_trace", .def = false,                            \
      .doc = "write cache_trace.csv: one line per cache access (key, set, outcome), in order")   \
  KEY(path, std::filesystem::path, reference_image, "output.reference_image", .required = false, \
      .must_exist = true,                                                                        \
      .doc = "an image.exr to compare with (image.rmse, image.psnr); empty for none")

// How the host runs the simulation: these change no result, so they are left out of the config
// hash (two configs that differ only here name the same run).
#define BLURSIM_HOST_KEYS(KEY)                                                                \
  KEY(integer, std::int64_t, threads, "host.threads", .def = 0, .min = 0, .max = 1024,        \
      .unit = "threads",                                                                      \
      .doc =                                                                                  \
          "host threads for the parallel work (sample pattern, triangle setup, coverage and " \
          "depth); 0 = one per core (or OMP_NUM_THREADS); `run --threads` overrides it, and " \
          "sweeps pass their own share of the cores")

// The timed model's defaults describe one slice of a 2012-era GPU: a GPC of an NVIDIA GeForce
// GTX 680 (Kepler GK104, 1006 MHz: one raster engine of 8 px/clock, 2 SMX = 12 SIMD32 groups,
// 8 of the chip's 32 ROPs), rounded. The `timing` group is read only when timing.mode is cycle
// (its costs also give cycles.estimate in both modes).
struct RunConfig {
  BLURSIM_CONFIG_FIELDS(BLURSIM_ROOT_KEYS)
  struct Frame {
    BLURSIM_CONFIG_FIELDS(BLURSIM_FRAME_KEYS)
  } frame;
  struct Effects {
    BLURSIM_CONFIG_FIELDS(BLURSIM_EFFECTS_KEYS)
  } effects;
  struct Sampling {
    BLURSIM_CONFIG_FIELDS(BLURSIM_SAMPLING_KEYS)
  } sampling;
  struct Raster {
    BLURSIM_CONFIG_FIELDS(BLURSIM_RASTER_KEYS)
  } raster;
  struct Shading {
    BLURSIM_CONFIG_FIELDS(BLURSIM_SHADING_KEYS)
  } shading;
  struct Aas {
    BLURSIM_CONFIG_FIELDS(BLURSIM_AAS_KEYS)
  } aas;
  struct Cache {
    BLURSIM_CONFIG_FIELDS(BLURSIM_CACHE_KEYS)
  } cache;
  struct Resolve {
    BLURSIM_CONFIG_FIELDS(BLURSIM_RESOLVE_KEYS)
  } resolve;
  // The timed model (sim/pipeline/timed/): rates, latencies and FIFO depths of one GPU slice.
  struct Timing {
    BLURSIM_CONFIG_FIELDS(BLURSIM_TIMING_KEYS)
  } timing;
  struct Output {
    BLURSIM_CONFIG_FIELDS(BLURSIM_OUTPUT_KEYS)
  } output;
  struct Host {
    BLURSIM_CONFIG_FIELDS(BLURSIM_HOST_KEYS)
  } host;
};

// The schema of run configs (a function-local static: built once, on first use).
const Schema<RunConfig>& run_schema();

// Loads a run config: `include:` bases, then the file, then --set overrides. Exit code 2 on error.
// `given`, when not null, receives the keys the files and overrides gave (not the defaults).
RunConfig load_run_config(const std::filesystem::path& file,
                          const std::vector<std::string>& overrides = {},
                          FlatValues* given = nullptr);

// Every key at its default (the required scene left empty): what the timed model's
// parameters are when no config is given (`blursim info`).
RunConfig default_run_config();

// The resolved config as YAML: every key, defaults filled in, in declaration order. Loading this
// text again gives the same text, byte for byte.
std::string resolved_yaml(const RunConfig& config);

// 64-bit FNV-1a of the resolved YAML with host.* at its defaults, as 16 hex digits: names a
// configuration in provenance and in sweep folders.
std::string config_hash(const RunConfig& config);

}  // namespace blursim::config
