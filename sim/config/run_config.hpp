// The typed configuration of one simulation run (`blursim run CONFIG.yaml`). Every field is
// declared with its default, range, unit and meaning in run_schema.cpp; nothing here has a
// default of its own, so there is one place to read them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "sim/config/schema.hpp"

namespace blursim::config {

enum class EffectMode { automatic, on, off };
enum class SamplePatternKind { sobol, random, jittered };
enum class ShutterShapeKind { box, tapered_box };
enum class ApertureShapeKind { disk, tapered_disk };
enum class Traversal { row_major, morton };
enum class ShadingMode { supersample, ds, aas };
enum class PixelFilter { box, tent, gaussian, blackman_harris };
enum class TimingMode { functional, cycle };

struct RunConfig {
  std::filesystem::path scene;
  std::uint64_t seed;
  struct {
    std::int64_t width, height, spp;
  } frame;
  struct {
    EffectMode motion, defocus;
    double aperture_scale, shutter_scale;
  } effects;
  struct {
    SamplePatternKind pattern;
    ShutterShapeKind shutter_shape;
    double shutter_taper;
    ApertureShapeKind aperture_shape;
    double aperture_taper;
  } sampling;
  struct {
    std::int64_t tile_size;
    Traversal traversal;
    bool tile_bounds;
    bool backface_cull;
  } raster;
  struct {
    ShadingMode mode;
    double t_ref;
    double ds_spacing;
  } shading;
  struct {
    double epsilon;
    double max_spacing;
  } aas;
  struct {
    std::int64_t capacity_quads, ways;
    std::string policy;  // a name in ReplacementPolicyRegistry (models/cache)
    std::int64_t raster_units, unit_tile_px;
  } cache;
  struct {
    PixelFilter filter;
    double radius;
  } resolve;
  // The timed model (sim/pipeline/timed/): rates, latencies and FIFO depths of one GPU slice.
  struct {
    TimingMode mode;
    double clock_mhz;
    std::int64_t ia_triangles_per_cycle;
    std::int64_t setup_cycles_per_triangle, setup_alu_width;
    std::int64_t raster_tests_per_cycle;
    std::int64_t depth_samples_per_cycle;
    std::int64_t mapper_lookups_per_cycle, mapper_hit_latency, mapper_pending_limit;
    std::int64_t shader_cores, shader_simd_lanes, shader_latency, shader_quads_in_flight;
    std::int64_t rop_samples_per_cycle;
    std::int64_t fifo_ia_setup, fifo_setup_raster, fifo_raster_depth, fifo_depth_mapper,
        fifo_mapper_shader, fifo_mapper_rop, fifo_latency;
    bool timeline;
    std::int64_t timeline_start, timeline_end;
  } timing;
  struct {
    bool image, heatmap, sample_count_map, cache_trace;
    std::filesystem::path reference_image;
  } output;
};

// The schema of run configs (a function-local static: built once, on first use).
const Schema<RunConfig>& run_schema();

// Loads a run config: `include:` bases, then the file, then --set overrides. Exit code 2 on error.
RunConfig load_run_config(const std::filesystem::path& file,
                          const std::vector<std::string>& overrides = {});

// The resolved config as YAML: every key, defaults filled in, in declaration order. Loading this
// text again gives the same text, byte for byte.
std::string resolved_yaml(const RunConfig& config);

// 64-bit FNV-1a of the resolved YAML, as 16 hex digits: names a configuration in provenance and
// in sweep folders.
std::string config_hash(const RunConfig& config);

}  // namespace blursim::config
