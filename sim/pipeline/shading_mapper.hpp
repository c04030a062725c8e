// The shading side of the functional pipeline (MODEL.md §4, §6): per triangle, its shading space
// (the reference projection) and its shading grid from the registered grid of shading.mode; per
// sample that passed the depth test, its colour: shaded at its own position (supersample), or
// looked up by quad key in the memoization caches and shaded on a miss (DS, AAS, ...).
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "models/cache/sort_last_caches.hpp"
#include "models/cache/sort_last_stacks.hpp"
#include "models/geometry/triangle5d.hpp"
#include "models/raster/coverage.hpp"
#include "models/shaders/mip_texture.hpp"
#include "models/shaders/shader.hpp"
#include "models/shading/cps_rate.hpp"
#include "models/shading/reference_triangle.hpp"
#include "models/shading/shading_grid_registry.hpp"
#include "sim/config/run_config.hpp"
#include "sim/kernel/stats.hpp"
#include "sim/pipeline/work_observer.hpp"
#include "traces/format/trace.hpp"

namespace blursim::pipeline {

// shading.*, cache.*, aas.*, cps.* and tss.* (MODEL.md §8).
struct ShadingStats {
  explicit ShadingStats(stats::Registry& r);
  // The ratios, once every frame is rendered; `pixels` is frame.pixels (for shading.rate).
  void finish(std::uint64_t pixels);

  stats::Counter& lookups;
  stats::Counter& quads_shaded;
  stats::Counter& invocations;
  stats::Value& rate;
  stats::Counter& unique_quads;
  stats::Value& reshade_factor;
  stats::Counter& helper_lanes;
  stats::Counter& ref_fallbacks;
  stats::Counter& ref_time_moved;

  stats::Counter& cache_hits;
  stats::Counter& cache_misses;
  stats::Counter& cache_evictions;
  stats::Value& cache_hit_rate;

  stats::Counter& aas_primitives;
  stats::Counter& aas_setups;
  stats::Counter& aas_anisotropic;
  stats::Histogram& aas_spacing_par;
  stats::Histogram& aas_spacing_perp;
  stats::Counter& aas_motion_fallbacks;
  stats::Counter& aas_isotropic_fallbacks;
  stats::Counter& aas_setup_ops;
  stats::Counter& aas_vertex_ops;
  stats::Value& aas_setup_ops_per_triangle;

  stats::Counter& cps_primitives;
  std::array<stats::Counter*, shading::kCpsRates.size()> cps_rates{};  // cps.rate_<w>x<h>
  stats::Value& cps_mean_cell_px;

  stats::Counter& tss_primitives;
  stats::Counter& tss_barycentric;
  stats::Distribution& tss_cell_px;
};

// What a mapper shades: every colour (the run's own mapper), or, for a cache variant's
// (functional_pipeline.hpp), only the colours that can depend on the cache: those of a triangle
// with no shading space, whose quads take the attributes of the sample that missed. Elsewhere a
// quad's colour is a function of its key, the same in every variant, so the variant's mapper
// counts what shading would (quads, invocations, helper lanes, heat) and returns no colour; its
// shading.unique_quads, which no cache changes, is not counted either (the main run's is copied).
enum class ColourWork : std::uint8_t { all, cache_dependent };

// Which visit of a triangle a begin_triangle is: binned rendering (raster.bin_rows) visits a
// triangle once per band it reaches, and what is counted per triangle is counted once: its
// grid's setup at the first visit, its distinct quads after the last. `index` counts over the
// frame.
struct TriangleVisit {
  std::uint32_t index = 0;
  bool first = true, last = true;
};

// A mapper's memoization caches kept from one frame of a sequence to the next
// (cache.across_frames: carry), and the draws of the frames before, which the keys' draw counts
// on from: a quad of one frame never hits another frame's, whose shading inputs differ.
struct CarriedCaches {
  std::optional<cache::SortLastCaches> caches;  // made by the first frame's mapper
  std::uint32_t draw_base = 0;
};

// The caches of the cache variants that are fully associative LRU, one capacity each, simulated
// at once as one LRU stack per raster unit (sort_last_stacks.hpp): a lookup then costs one probe
// for all of them, not one per variant. The stage that owns them looks each lookup up in them
// once, in order, and hands every such variant's mapper the access; `draw_base` as in
// CarriedCaches (kept over the frames of a sequence with cache.across_frames: carry).
struct CarriedStacks {
  std::optional<cache::SortLastStacks> stacks;
  std::uint32_t draw_base = 0;
};
// Whether a configuration's caches can be a level of such stacks: fully associative LRU.
bool stackable_caches(const config::RunConfig& config);

// The raster units' caches as the configuration asks (cache.*).
cache::SortLastConfig sort_last_config(const config::RunConfig& config);

// A mapper whose caches are one level of shared stacks (null: its own MemoCaches).
struct StackLevel {
  const cache::SortLastStacks* stacks = nullptr;
  std::uint32_t level = 0;
};

class ShadingMapper {
 public:
  // Throws UsageError when shading.mode names no registered grid.
  ShadingMapper(const config::RunConfig& config, const traces::Frame& frame,
                geometry::Viewport viewport, bool defocus, ShadingStats& stats,
                std::ostream* cache_trace, WorkObserver* observer,
                const std::vector<shaders::MipTexture>& textures,
                ColourWork colours = ColourWork::all, CarriedCaches* carried = nullptr,
                StackLevel stacked = {});
  ~ShadingMapper();

  bool supersample() const { return grid_factory_ == nullptr; }
  // Whether shade() returns the sample's colour for the current triangle (ColourWork).
  bool shades_colour() const { return colours_ == ColourWork::all || !ref_; }
  // The raster unit of pixel (px, py) (sort-last: screen tiles interleaved over the units).
  std::uint32_t unit_of(std::uint32_t px, std::uint32_t py) const {
    return cache::sort_last_unit(layout_, px, py);
  }
  // Whether its caches are a level of shared stacks: shade() then takes each lookup's access.
  bool stacked() const { return stacked_.stacks != nullptr; }
  // A stacked mapper's level in its stacks (LruStack::hit).
  std::uint32_t stack_level() const { return stacked_.level; }

  // A triangle's shading space (the reference projection) and its grid, found where it is set
  // up, on any thread: they depend on the triangle alone.
  struct TriangleShading {
    std::optional<shading::ReferenceTriangle> ref;  // none: a fallback
    bool ref_time_moved = false;                    // found at a shutter end, not at t_ref
    std::unique_ptr<shading::ShadingGrid> grid;     // null in supersample mode
    shading::GridSetupReport report;                // the grid's setup
  };
  // A grid builder for one thread's set_up_shading calls (null in supersample mode).
  std::unique_ptr<shading::GridBuilder> make_grid_builder() const;
  // Finds the shading space and grid of `tri`, triangle `triangle` of draw `draw`, with
  // `builder` (one of make_grid_builder's, used by one thread at a time); counts nothing.
  void set_up_shading(const geometry::Triangle5D& tri, std::uint32_t draw, std::uint32_t triangle,
                      float near, shading::GridBuilder* builder, TriangleShading& out) const;
  // A triangle that will be rasterized, with its shading as set_up_shading found it (which must
  // outlive the triangle's shading); counts its setup at its first visit. Returns the counted
  // operations of its grid setup, its vertices' motions included (0 for grids without one, and at
  // a visit but the first).
  std::uint64_t begin_triangle(std::uint32_t draw, std::uint32_t triangle,
                               const TriangleShading& shading, TriangleVisit visit = {});
  // Supersample mode: the colour of a sample that passed the depth test, shaded at its own
  // position (on any thread); then, in order, its count for the current triangle.
  glm::vec4 supersampled_colour(const TriangleShading& shading, std::uint32_t draw,
                                std::uint32_t triangle, const raster::SampleHit& hit) const;
  void count_supersampled(std::size_t pixel, std::vector<float>& heat);

  // Where a sample's lookup goes, found on any thread (the same for a run and its cache
  // variants), then, in order, the lookup (shade). Not in supersample mode.
  struct Lookup {
    cache::QuadKey key;
    std::uint32_t lane = 0;  // the sample's lane in the quad (shading::lane_of)
    std::uint32_t unit = 0;  // the raster unit whose cache it goes to
  };
  Lookup lookup_of(const TriangleShading& shading, std::uint32_t draw, std::uint32_t triangle,
                   const raster::SampleHit& hit, std::uint32_t px, std::uint32_t py,
                   glm::vec2 own_position) const;
  // The colour of a sample of the current triangle that passed the depth test, through the
  // caches; `pixel` indexes `heat`. A stacked mapper's caches are `stack_access`, the lookup's
  // access of its stacks (null for any other).
  glm::vec4 shade(const Lookup& lookup, const raster::SampleHit& hit, std::size_t pixel,
                  std::vector<float>& heat, const cache::LruStack::Access* stack_access = nullptr);
  // Whether shade() of a lookup of the current triangle only counts (count_stacked does it): a
  // stacked mapper that shades no colour of it, writes no cache trace and has no observer or one
  // told the lookups in bulk (WorkObserver::wants_each_lookup).
  bool counts_only() const {
    return stacked() && !shades_colour() && !cache_trace_ &&
           (!observer_ || !observer_->wants_each_lookup());
  }
  // shade() when counts_only(), without the calls and the colour path of shade(), which cost a
  // cache variant of the miss curves more than the rest: whether the lookup misses in the
  // mapper's level of the stacks, and what a miss counts (quads, invocations, the heat of
  // `pixel`, helper lanes). The observer is told once per run of lookups (count_observed).
  // `helpers` is the quad's helper lanes, or kHelpersUnknown until a mapper finds them: the
  // stacked mappers of a lookup share its triangle's grid, so one finding serves them all (the
  // lane centres' barycentrics were a third of a citadel miss curve's time, found per variant).
  static constexpr std::uint8_t kHelpersUnknown = 0xFF;
  bool count_stacked(const Lookup& lookup, const cache::LruStack::Access& access, std::size_t pixel,
                     std::vector<float>& heat, std::uint8_t& helpers) {
    if (cache::LruStack::hit(access, stacked_.level)) return false;
    // As access_quad counts a miss (a stacked mapper defers nothing: no pending quad to drop).
    count_shaded_quad(pixel, heat);
    if (helpers == kHelpersUnknown) helpers = helper_lanes_of(lookup.key);
    st_.helper_lanes.add(helpers);
    return true;
  }
  // The observer's share of `lookups` count_stacked calls in `unit`, `misses` of them misses.
  void count_observed(std::uint32_t unit, std::uint64_t lookups, std::uint64_t misses,
                      std::uint32_t lanes = 4) {
    if (observer_ && lookups > 0)
      observer_->lookups(unit, lookups, misses, lane_ops_[draw_->material], lanes);
  }
  // A lookup for an observer that takes them in bulk: counted in a run of lookups of one unit
  // whose misses shade `lanes` lanes, told at the latest by count_lookups.
  void observe_in_bulk(std::uint32_t unit, bool miss, std::uint32_t lanes) {
    if (observed_.lookups > 0 && (observed_.unit != unit || observed_.lanes != lanes))
      flush_observed();
    observed_.unit = unit;
    observed_.lanes = lanes;
    ++observed_.lookups;
    observed_.misses += miss ? 1 : 0;
  }
  void flush_observed() {
    count_observed(observed_.unit, observed_.lookups, observed_.misses, observed_.lanes);
    observed_ = {};
  }
  // shade() with the shading of a missed quad deferred (the run's own mapper, ColourWork::all):
  // the colour goes to `out` at apply_deferred, in the order of the calls. Only the quads of a
  // triangle with a shading space are deferred (theirs are functions of the key).
  void shade_into(const Lookup& lookup, const raster::SampleHit& hit, std::size_t pixel,
                  std::vector<float>& heat, glm::vec4& out);
  // The deferred quads' shading, on any threads at once, each taking the quads it claims from
  // `next`; then, in order, before the deferring triangles' shading (TriangleShading) goes, the
  // colours into their samples and the caches' data arrays.
  void shade_deferred(std::atomic<std::size_t>& next);
  void apply_deferred();
  // Samples that passed the depth test in a tile (shading.lookups), counted once per tile once
  // all its lookups are made; the observer has them by then, before the tile.
  void count_lookups(std::uint32_t n) {
    st_.lookups.add(n);
    flush_observed();
  }
  // The current triangle's distinct quads (shading.unique_quads), after its last visit.
  void end_triangle();
  // The caches' counters into the statistics, once per frame.
  void end_frame();

 private:
  struct QuadSet;

  // The lanes' attributes at barycentrics b of the current triangle, or of `triangle` of `draw`.
  shaders::QuadLane lane_at(const std::array<float, 3>& b) const;
  static shaders::QuadLane lane_at(const traces::Draw& draw, std::uint32_t triangle,
                                   const std::array<float, 3>& b);
  // lane_at's texture coordinates alone, the same floats.
  static glm::vec2 uv_at(const traces::Draw& draw, std::uint32_t triangle,
                         const std::array<float, 3>& b);
  // A triangle's texture coordinates and texels per unit (its base-colour texture's size).
  shading::PrimitiveTexture texture_of(std::uint32_t draw, std::uint32_t triangle) const;
  // What a draw's triangles are shaded with.
  shaders::ShadeContext context_of(std::uint32_t draw) const;
  void count_fallback();
  // A missed quad's colours, counting its helper lanes.
  std::array<glm::vec4, 4> shade_quad_of(const raster::SampleHit& hit, const cache::QuadKey& key);
  // The colours of quad `key` of a triangle with a shading space, and its lanes outside it.
  std::array<glm::vec4, 4> quad_colours_of(const shading::ReferenceTriangle& ref,
                                           const shading::ShadingGrid& grid, std::uint32_t draw,
                                           std::uint32_t triangle, const cache::QuadKey& key,
                                           std::uint32_t& helper_lanes) const;
  // The shading-space barycentrics of quad `key`'s four lane centres, and how many lie outside
  // the triangle (its helper lanes).
  static std::array<std::array<float, 3>, 4> lane_barycentrics(
      const shading::ReferenceTriangle& ref, const shading::ShadingGrid& grid,
      const cache::QuadKey& key, std::uint32_t& outside);
  // The cache access of a lookup and what a miss counts.
  struct Access {
    bool miss = false;
    std::uint32_t entry = 0;
  };
  Access access_quad(const Lookup& lookup, std::size_t pixel, std::vector<float>& heat,
                     const cache::LruStack::Access* stack_access);
  // The data array's entry, grown to hold it (only mappers that shade colours keep one).
  std::array<glm::vec4, 4>& data_of(std::uint32_t unit, std::uint32_t entry);
  // What shade_quad_of counts, without the colours: the helper lanes of quad `key` of the
  // current triangle (which has a shading space).
  std::uint8_t helper_lanes_of(const cache::QuadKey& key) const;
  // A missed quad's shading: one quad, its four invocations, in the heat of `pixel`.
  void count_shaded_quad(std::size_t pixel, std::vector<float>& heat) {
    st_.quads_shaded.add(1);
    st_.invocations.add(4);
    heat[pixel] += 4.0f;
  }

  const traces::Frame& f_;
  ShadingStats& st_;
  std::ostream* cache_trace_;
  WorkObserver* observer_;
  // The observer takes lookups in bulk (WorkObserver::wants_each_lookup): a virtual call per
  // run of lookups (observe_in_bulk) instead of one per lookup.
  bool bulk_observer_;
  struct ObservedRun {
    std::uint32_t unit = 0, lanes = 4;
    std::uint64_t lookups = 0, misses = 0;
  } observed_;
  ColourWork colours_;
  geometry::Viewport viewport_;
  float t_ref_;
  shading::GridFactory grid_factory_ = nullptr;  // shading.mode's; null in supersample mode
  shading::GridFrameSettings grid_settings_;
  CarriedCaches own_caches_;  // for this frame alone, unless carried
  CarriedCaches* carried_;    // own_caches_ or the sequence's
  cache::SortLastConfig layout_;
  StackLevel stacked_;
  cache::SortLastCaches* caches_;            // null when stacked
  cache::MemoCacheCounters counted_before_;  // the carried caches' counts at this frame's start
  // Per raster unit, its cache's data array: the shaded colours of the quad each entry holds
  // (MemoCache::Access::entry), grown as entries are first used.
  std::vector<std::vector<std::array<glm::vec4, 4>>> quad_colours_;
  // Deferred shading (shade_into): the quads to shade, the samples waiting for them, and per
  // unit and entry the quad (index + 1) it will hold, 0 for none.
  struct DeferredQuad {
    const shading::ReferenceTriangle* ref;
    const shading::ShadingGrid* grid;
    std::uint32_t draw, triangle, unit, entry;
    cache::QuadKey key;
    std::array<glm::vec4, 4> colours{};
    std::uint32_t helper_lanes = 0;
  };
  // A sample's colour: deferred_[quad]'s lane, or `colour` when quad is kNoQuad.
  static constexpr std::uint32_t kNoQuad = ~std::uint32_t{0};
  struct DeferredSample {
    glm::vec4* out;
    std::uint32_t quad, lane;
    glm::vec4 colour;
  };
  std::vector<DeferredQuad> deferred_;
  std::vector<DeferredSample> deferred_samples_;
  std::vector<std::vector<std::uint32_t>> pending_quad_;
  std::unique_ptr<QuadSet> triangle_quads_;  // this triangle's requests
  // What a triangle that reaches later bins leaves for its next visit, by TriangleVisit::index:
  // its distinct quads as a list (8 bytes a quad, not the set's table: sort-middle parks every
  // triangle that crosses a square), put back into the set when it returns.
  struct Parked {
    std::vector<std::uint64_t> quads;
    bool counted_fallback = false;
  };
  std::unordered_map<std::uint32_t, Parked> parked_;
  // The frame's decoded textures, shared by the frame's mappers (render_frame decodes them).
  const std::vector<shaders::MipTexture>& textures_;
  std::vector<std::uint32_t> lane_ops_;  // per material: a lane's operations (timing model)

  // The current triangle.
  const traces::Draw* draw_ = nullptr;
  std::uint32_t draw_index_ = 0, triangle_ = 0;
  shaders::ShadeContext ctx_;
  const shading::ReferenceTriangle* ref_ = nullptr;  // its shading space, if it has one
  const shading::ShadingGrid* grid_ = nullptr;
  bool counted_fallback_ = false;
  TriangleVisit visit_;
};

}  // namespace blursim::pipeline
