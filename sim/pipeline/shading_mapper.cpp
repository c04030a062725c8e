#include "sim/pipeline/shading_mapper.hpp"

#include <limits>
#include <ostream>
#include <string>

#include "models/common/errors.hpp"
#include "models/common/split_mix64.hpp"
#include "models/shaders/shader_cost.hpp"
#include "sim/pipeline/model_settings.hpp"

namespace blursim::pipeline {

ShadingStats::ShadingStats(stats::Registry& r)
    : lookups(r.counter("shading.lookups", "samples",
                        "shading requests: samples that passed the depth test")),
      quads_shaded(r.counter("shading.quads_shaded", "quads",
                             "2×2 quads sent to the shaders (cache misses; in supersample mode, "
                             "shaded samples / 4 rounded up)")),
      invocations(r.counter("shading.invocations", "lanes",
                            "shader invocations = 4·quads_shaded (supersample: shaded samples)")),
      rate(r.value("shading.rate", "invocations/px", "shading.invocations / frame.pixels")),
      unique_quads(r.counter("shading.unique_quads", "quads", "distinct quad keys requested")),
      reshade_factor(r.value("shading.reshade_factor", "1",
                             "quads_shaded / unique_quads: 1 means no quad was shaded twice")),
      helper_lanes(r.counter("shading.helper_lanes", "lanes",
                             "shaded lanes whose cell centre lies outside the primitive")),
      ref_fallbacks(r.counter("shading.ref_fallbacks", "triangles",
                              "triangles with a vertex behind the near plane at every reference "
                              "time: shaded at each sample's own position")),
      ref_time_moved(r.counter("shading.ref_time_moved", "triangles",
                               "triangles whose reference time moved from t_ref to a shutter end "
                               "because a vertex was behind the near plane at t_ref")),
      cache_hits(r.counter("cache.hits", "lookups", "lookups that found a valid entry")),
      cache_misses(
          r.counter("cache.misses", "lookups", "lookups that allocated and shaded a quad")),
      cache_evictions(r.counter("cache.evictions", "entries", "valid entries replaced")),
      cache_hit_rate(r.value("cache.hit_rate", "1", "hits / lookups")),
      aas_primitives(
          r.counter("aas.primitives", "triangles",
                    "triangles whose AAS setup ran (aas and aas_split modes, and cps, which "
                    "takes its rates from it; not culled before shading)")),
      aas_setups(r.counter("aas.setups", "setups",
                           "AAS setups run: one per triangle, and in aas_split one per "
                           "sub-triangle of a triangle it cuts")),
      aas_anisotropic(r.counter("aas.anisotropic", "triangles",
                                "AAS triangles whose spacings differ along and across the motion "
                                "(their grid follows the motion direction; aas_split: any of its "
                                "sub-triangles')")),
      aas_spacing_par(r.histogram("aas.spacing_par", "px",
                                  "AAS cell spacing d∥ along the motion, per triangle (aas_split: "
                                  "the mean over its sub-triangles)",
                                  1.0, 65.0, 128)),
      aas_spacing_perp(
          r.histogram("aas.spacing_perp", "px",
                      "AAS cell spacing d⊥ across the motion, per triangle (aas_split: "
                      "the mean over its sub-triangles)",
                      1.0, 65.0, 128)),
      aas_motion_fallbacks(r.counter("aas.motion_fallbacks", "triangles",
                                     "moving AAS triangles with a vertex at or behind the near "
                                     "plane at t = 0 or 1: no motion reduction (aas_split: in any "
                                     "sub-triangle)")),
      aas_isotropic_fallbacks(r.counter("aas.isotropic_fallbacks", "triangles",
                                        "moving AAS triangles whose hull of vertex motions "
                                        "contains 0 (rotation, zoom): no common direction, no "
                                        "motion reduction (aas_split: in any sub-triangle)")),
      aas_setup_ops(r.counter("aas.setup_ops", "operations",
                              "arithmetic operations of the AAS setup (+ − × ÷ √ min max abs "
                              "compare), summed over triangles (and their sub-triangles)")),
      aas_vertex_ops(r.counter("aas.vertex_ops", "operations",
                               "arithmetic operations of the AAS triangles' vertex motions (the "
                               "per-vertex input of the setup, as a vertex shader outputs motion "
                               "vectors), counted for each triangle's three vertices")),
      aas_setup_ops_per_triangle(r.value("aas.setup_ops_per_triangle", "operations/triangle",
                                         "aas.setup_ops / aas.primitives (the paper quotes "
                                         "about 100)")),
      cps_primitives(r.counter("cps.primitives", "triangles",
                               "triangles given a coarse pixel rate (cps mode; not culled before "
                               "shading)")),
      cps_mean_cell_px(r.value("cps.mean_cell_px", "px",
                               "Σ w·h·cps.rate_<w>x<h> / cps.primitives: the mean cell area of a "
                               "CPS triangle (1: every one at the pixel rate, as DS)")),
      tss_primitives(r.counter("tss.primitives", "triangles",
                               "triangles given a texture-space grid (texture_space mode; not "
                               "culled before shading)")),
      tss_barycentric(r.counter("tss.barycentric", "triangles",
                                "texture-space triangles on their barycentric parameterization "
                                "(their texture coordinates span no area)")),
      tss_cell_px(r.distribution("tss.cell_px", "px",
                                 "a texture-space triangle's cell area on the screen at its "
                                 "reference centroid, |det dx/dp|·2^(Lu+Lv) with that point's "
                                 "levels (0 where dp/dx is singular)")) {
  for (std::size_t i = 0; i < shading::kCpsRates.size(); ++i) {
    const shading::CpsRate& cps = shading::kCpsRates[i];
    cps_rates[i] = &r.counter("cps.rate_" + std::string(cps.name), "triangles",
                              "CPS triangles shaded at " + std::to_string(cps.w) + " × " +
                                  std::to_string(cps.h) + " px per cell");
  }
}

namespace {

double ratio(std::uint64_t a, std::uint64_t b) {
  return b ? static_cast<double>(a) / static_cast<double>(b)
           : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

void ShadingStats::finish(std::uint64_t pixels) {
  rate.set(ratio(invocations.value(), pixels));
  reshade_factor.set(ratio(quads_shaded.value(), unique_quads.value()));
  aas_setup_ops_per_triangle.set(ratio(aas_setup_ops.value(), aas_primitives.value()));
  std::uint64_t cell_px = 0;
  for (std::size_t i = 0; i < shading::kCpsRates.size(); ++i)
    cell_px += cps_rates[i]->value() *
               static_cast<std::uint64_t>(shading::kCpsRates[i].w * shading::kCpsRates[i].h);
  cps_mean_cell_px.set(ratio(cell_px, cps_primitives.value()));
  cache_hit_rate.set(ratio(cache_hits.value(), lookups.value()));
}

// The distinct quads one triangle looked up (shading.unique_quads): an open-addressing set of
// (qx, qy), emptied per triangle by a new generation rather than by clearing, so that a small
// triangle costs what it inserts, not the table's size.
struct ShadingMapper::QuadSet {
  QuadSet() : slots(1024) {}
  void clear() {
    ++generation;
    size = 0;
  }
  void insert(std::int32_t qx, std::int32_t qy) {
    insert_key((std::uint64_t{static_cast<std::uint32_t>(qx)} << 32) |
               static_cast<std::uint32_t>(qy));
  }
  void insert_key(std::uint64_t key) {
    if (place(key)) ++size;
    if (2 * size > slots.size()) grow();
  }
  // This triangle's keys, in slot order.
  std::vector<std::uint64_t> keys() const {
    std::vector<std::uint64_t> out;
    out.reserve(size);
    for (const Slot& s : slots)
      if (s.generation == generation) out.push_back(s.key);
    return out;
  }

  struct Slot {
    std::uint64_t key = 0;
    std::uint64_t generation = 0;  // the slot holds a key of this triangle iff = generation
  };
  // False when the key is already in.
  bool place(std::uint64_t key) {
    const std::size_t mask = slots.size() - 1;
    for (std::size_t i = splitmix64_mix(key) & mask;; i = (i + 1) & mask) {
      Slot& s = slots[i];
      if (s.generation != generation) {
        s = {key, generation};
        return true;
      }
      if (s.key == key) return false;
    }
  }
  void grow() {
    std::vector<Slot> old(slots.size() * 2);
    old.swap(slots);
    for (const Slot& s : old)
      if (s.generation == generation) place(s.key);
  }
  std::vector<Slot> slots;
  std::uint64_t generation = 1;
  std::size_t size = 0;
};

namespace {

const char* outcome_name(cache::Outcome o) {
  switch (o) {
    case cache::Outcome::hit:
      return "hit";
    case cache::Outcome::miss:
      return "miss";
  }
  return "?";
}

shading::GridFactory grid_factory(const config::RunConfig& c) {
  if (c.shading.mode == shading::kSupersampleMode) return nullptr;
  const auto* entry = shading::ShadingGridRegistry::find(c.shading.mode);
  if (!entry)
    throw UsageError("shading.mode: no shading grid is registered as `" + c.shading.mode + "`");
  return entry->factory;
}

}  // namespace

cache::SortLastConfig sort_last_config(const config::RunConfig& c) {
  cache::SortLastConfig s;
  s.units = static_cast<std::uint32_t>(c.cache.raster_units);
  s.tile_px = static_cast<std::uint32_t>(c.cache.unit_tile_px);
  s.cache.capacity = static_cast<std::uint32_t>(c.cache.capacity_quads);
  s.cache.ways = static_cast<std::uint32_t>(c.cache.ways);
  s.cache.policy = c.cache.policy;
  s.cache.seed = c.seed;
  return s;
}

bool stackable_caches(const config::RunConfig& c) {
  return c.cache.policy == "lru" && (c.cache.ways == 0 || c.cache.ways == c.cache.capacity_quads);
}

ShadingMapper::ShadingMapper(const config::RunConfig& config, const traces::Frame& frame,
                             geometry::Viewport viewport, bool defocus, ShadingStats& stats,
                             std::ostream* cache_trace, WorkObserver* observer,
                             const std::vector<shaders::MipTexture>& textures,
                             const ColourWork colours, CarriedCaches* carried,
                             const StackLevel stacked)
    : f_(frame),
      st_(stats),
      cache_trace_(cache_trace),
      observer_(observer),
      bulk_observer_(observer && !observer->wants_each_lookup()),
      colours_(colours),
      viewport_(viewport),
      t_ref_(static_cast<float>(config.shading.t_ref)),
      grid_factory_(grid_factory(config)),
      grid_settings_(grid_frame_settings(config, frame, viewport, defocus)),
      carried_(carried ? carried : &own_caches_),
      layout_(sort_last_config(config)),
      stacked_(stacked),
      caches_(stacked.stacks     ? nullptr
              : carried_->caches ? &*carried_->caches
                                 : &carried_->caches.emplace(layout_)),
      counted_before_(stacked.stacks ? stacked.stacks->total_counters(stacked.level)
                                     : caches_->total_counters()),
      quad_colours_(layout_.units),
      pending_quad_(layout_.units),
      triangle_quads_(std::make_unique<QuadSet>()),
      textures_(textures) {
  // Each material's cost per lane for the timing model (MODEL.md §4.1, §9.3): its own, or its
  // program's counted operations and texture fetches.
  const std::uint32_t fetch_ops = config.timing.texture_fetch_ops;
  for (const traces::Material& m : frame.materials) {
    if (m.alu_ops_per_quad > 0) {
      lane_ops_.push_back(m.alu_ops_per_quad);
      continue;
    }
    const shaders::ShaderCost c = shaders::shader_cost(m, m.base_color_texture >= 0);
    lane_ops_.push_back(c.alu_ops + c.texture_fetches * fetch_ops);
  }
}

ShadingMapper::~ShadingMapper() = default;

std::unique_ptr<shading::GridBuilder> ShadingMapper::make_grid_builder() const {
  return grid_factory_ ? grid_factory_(grid_settings_) : nullptr;
}

void ShadingMapper::set_up_shading(const geometry::Triangle5D& tri, std::uint32_t draw,
                                   std::uint32_t triangle, float near,
                                   shading::GridBuilder* builder, TriangleShading& out) const {
  // The reference projection of MODEL.md §4: at t_ref, else at a shutter end where every vertex
  // is beyond the near plane (moving triangles only), else none (fallback).
  out.ref.emplace(tri, t_ref_, near, viewport_);
  out.ref_time_moved = false;
  if (!out.ref->valid() && tri.moves) {
    for (float t : {0.0f, 1.0f}) {
      shading::ReferenceTriangle alt(tri, t, near, viewport_);
      if (alt.valid()) {
        out.ref_time_moved = true;
        out.ref.emplace(alt);
        break;
      }
    }
  }
  if (!out.ref->valid()) out.ref.reset();
  out.report = {};
  if (!builder) {
    out.grid = nullptr;
    return;
  }
  out.grid =
      builder->grid_for(tri, out.ref ? &*out.ref : nullptr, texture_of(draw, triangle), out.report)
          .clone();
}

shading::PrimitiveTexture ShadingMapper::texture_of(std::uint32_t draw,
                                                    std::uint32_t triangle) const {
  const traces::Draw& d = f_.draws[draw];
  shading::PrimitiveTexture t;
  for (std::uint32_t k = 0; k < 3; ++k) t.uv[k] = d.vertices[d.indices[triangle * 3 + k]].uv;
  const std::int32_t tex = f_.materials[d.material].base_color_texture;
  if (tex >= 0) {
    const traces::Texture& texture = f_.textures[static_cast<std::size_t>(tex)];
    t.texels = {static_cast<float>(texture.width), static_cast<float>(texture.height)};
  }
  return t;
}

std::uint64_t ShadingMapper::begin_triangle(std::uint32_t di, std::uint32_t ti,
                                            const TriangleShading& shading, TriangleVisit visit) {
  draw_ = &f_.draws[di];
  draw_index_ = di;
  triangle_ = ti;
  visit_ = visit;
  if (visit.first) {
    counted_fallback_ = false;
    triangle_quads_->clear();
  } else {
    const auto it = parked_.find(visit.index);
    if (it == parked_.end())
      throw InternalError("a triangle visited again that was never left for later");
    triangle_quads_->clear();
    for (const std::uint64_t key : it->second.quads) triangle_quads_->insert_key(key);
    counted_fallback_ = it->second.counted_fallback;
    parked_.erase(it);
  }
  ref_ = shading.ref ? &*shading.ref : nullptr;
  grid_ = shading.grid.get();
  if (visit.first && shading.ref_time_moved) st_.ref_time_moved.add(1);
  const shading::GridSetupReport& report = shading.report;
  std::uint64_t ops = 0;
  if (report.ran && visit.first) {
    ops = report.ops + report.vertex_ops;  // the timed model runs both on its setup job
    st_.aas_setup_ops.add(report.ops);
    st_.aas_vertex_ops.add(report.vertex_ops);
    st_.aas_primitives.add(1);
    st_.aas_setups.add(report.setups);
    st_.aas_spacing_par.sample(report.d_par());
    st_.aas_spacing_perp.sample(report.d_perp());
    if (report.anisotropic) st_.aas_anisotropic.add(1);
    if (report.motion_fallback) st_.aas_motion_fallbacks.add(1);
    if (report.isotropic_fallback) st_.aas_isotropic_fallbacks.add(1);
  }
  if (report.cps_rate >= 0 && visit.first) {
    const auto rate = static_cast<std::size_t>(report.cps_rate);
    st_.cps_primitives.add(1);
    st_.cps_rates[rate]->add(1);
  }
  if (report.texture_space && visit.first) {
    st_.tss_primitives.add(1);
    if (report.barycentric) st_.tss_barycentric.add(1);
    st_.tss_cell_px.sample(report.cell_px);
  }
  ctx_ = context_of(di);
  return ops;
}

shaders::ShadeContext ShadingMapper::context_of(std::uint32_t draw) const {
  shaders::ShadeContext ctx;
  ctx.material = &f_.materials[f_.draws[draw].material];
  const std::int32_t tex = ctx.material->base_color_texture;
  ctx.base_texture = tex >= 0 ? &textures_[static_cast<std::size_t>(tex)] : nullptr;
  ctx.light = &f_.light;
  return ctx;
}

void ShadingMapper::end_triangle() {
  flush_observed();  // empty after count_lookups; this catches a path that does not call it
  if (!visit_.last) {
    parked_[visit_.index] = {triangle_quads_->keys(), counted_fallback_};
    return;
  }
  // Keys name their primitive, so the frame's distinct keys are the sum over triangles.
  st_.unique_quads.add(triangle_quads_->size);
}

void ShadingMapper::end_frame() {
  // The cache counters are the caches' own; copy this frame's once.
  const cache::MemoCacheCounters cc =
      stacked() ? stacked_.stacks->total_counters(stacked_.level) : caches_->total_counters();
  st_.cache_hits.add(cc.hits - counted_before_.hits);
  st_.cache_misses.add(cc.misses - counted_before_.misses);
  st_.cache_evictions.add(cc.evictions - counted_before_.evictions);
  counted_before_ = cc;
  carried_->draw_base += static_cast<std::uint32_t>(f_.draws.size());
}

shaders::QuadLane ShadingMapper::lane_at(const std::array<float, 3>& b) const {
  return lane_at(*draw_, triangle_, b);
}

shaders::QuadLane ShadingMapper::lane_at(const traces::Draw& draw, std::uint32_t triangle,
                                         const std::array<float, 3>& b) {
  shaders::QuadLane lane;
  lane.normal = glm::vec3(0.0f);
  lane.uv = glm::vec2(0.0f);
  lane.vertex_color = glm::vec4(0.0f);
  for (int k = 0; k < 3; ++k) {
    const auto& v = draw.vertices[draw.indices[triangle * 3 + static_cast<std::uint32_t>(k)]];
    const float w = b[static_cast<std::size_t>(k)];
    lane.normal += w * v.normal;
    lane.uv += w * v.uv;
    lane.vertex_color += w * v.color;
  }
  return lane;
}

glm::vec2 ShadingMapper::uv_at(const traces::Draw& draw, std::uint32_t triangle,
                               const std::array<float, 3>& b) {
  glm::vec2 uv(0.0f);
  for (int k = 0; k < 3; ++k) {
    const auto& v = draw.vertices[draw.indices[triangle * 3 + static_cast<std::uint32_t>(k)]];
    uv += b[static_cast<std::size_t>(k)] * v.uv;
  }
  return uv;
}

void ShadingMapper::count_supersampled(std::size_t pixel, std::vector<float>& heat) {
  count_fallback();
  st_.invocations.add(1);
  heat[pixel] += 1.0f;
  if (bulk_observer_)
    observe_in_bulk(0, true, 1);
  else if (observer_)
    observer_->lookup(
        LookupWork{0, cache::QuadKey{}, cache::Outcome::miss, lane_ops_[draw_->material], 1});
}

void ShadingMapper::count_fallback() {
  if (!ref_ && !counted_fallback_) {
    st_.ref_fallbacks.add(1);
    counted_fallback_ = true;
  }
}

// Supersampled shading (the reference): the sample's own surface point, with the derivatives of
// the 2×2 lanes at x₀, x₀ + (1, 0), x₀ + (0, 1) and x₀ + (1, 1) of shading space: one pixel along
// x and y, as a quad's are one cell.
glm::vec4 ShadingMapper::supersampled_colour(const TriangleShading& shading, std::uint32_t draw,
                                             std::uint32_t triangle,
                                             const raster::SampleHit& hit) const {
  const traces::Draw& d = f_.draws[draw];
  std::array<shaders::QuadLane, 4> lanes;
  lanes[0] = lane_at(d, triangle, hit.b);
  lanes[1] = lanes[2] = lanes[3] = lanes[0];
  if (shading.ref) {
    // The other lanes only give the derivatives of the texture coordinates.
    const glm::vec2 x0 = shading.ref->shading_position(hit.b);
    bool inside = false;
    lanes[1].uv = uv_at(d, triangle, shading.ref->barycentrics_at(x0 + glm::vec2(1, 0), inside));
    lanes[2].uv = uv_at(d, triangle, shading.ref->barycentrics_at(x0 + glm::vec2(0, 1), inside));
    lanes[3].uv = uv_at(d, triangle, shading.ref->barycentrics_at(x0 + glm::vec2(1, 1), inside));
  }
  shaders::ShadeInput in;
  in.normal = lanes[0].normal;
  in.uv = lanes[0].uv;
  in.vertex_color = lanes[0].vertex_color;
  const shaders::QuadDerivatives derivatives = shaders::quad_derivatives(lanes);
  in.duv_dx = derivatives.duv_dx;
  in.duv_dy = derivatives.duv_dy;
  return shaders::shade(in, context_of(draw));
}

// Decoupled sampling: the sample's shading-space point picks a cell of the primitive's grid;
// its quad is looked up in the memoization cache and shaded on a miss.
ShadingMapper::Lookup ShadingMapper::lookup_of(const TriangleShading& shading, std::uint32_t draw,
                                               std::uint32_t triangle, const raster::SampleHit& hit,
                                               std::uint32_t px, std::uint32_t py,
                                               glm::vec2 own_position) const {
  const glm::vec2 x0 = shading.ref ? shading.ref->shading_position(hit.b) : own_position;
  const shading::Cell cell = shading.grid->cell_of(x0);
  // unit_of divides: once per lookup, not once per use.
  return {shading::quad_key(draw, triangle, cell),
          static_cast<std::uint32_t>(shading::lane_of(cell)), unit_of(px, py)};
}

ShadingMapper::Access ShadingMapper::access_quad(const Lookup& lookup, std::size_t pixel,
                                                 std::vector<float>& heat,
                                                 const cache::LruStack::Access* stack_access) {
  // The key the caches see: its draw counted over the frames that share the caches (0 more when
  // each frame has its own).
  cache::QuadKey key = lookup.key;
  key.draw += carried_->draw_base;
  const std::uint32_t unit = lookup.unit;
  if (stacked() != (stack_access != nullptr))
    throw InternalError("a stacked mapper's lookup without its stack access, or the reverse");
  const auto [outcome, entry] =
      stack_access ? cache::MemoCache::Access{cache::LruStack::hit(*stack_access, stacked_.level)
                                                  ? cache::Outcome::hit
                                                  : cache::Outcome::miss,
                                              stack_access->slot}
                   : caches_->unit_cache(unit).access(key);
  if (cache_trace_) {
    // Stacked caches are fully associative: one set.
    *cache_trace_ << key.draw << ',' << key.triangle << ',' << key.qx << ',' << key.qy << ','
                  << unit << ',' << (stack_access ? 0u : caches_->unit_cache(unit).set_of(key))
                  << ',' << outcome_name(outcome) << '\n';
  }
  if (bulk_observer_) {
    observe_in_bulk(unit, outcome == cache::Outcome::miss, 4);
  } else if (observer_) {
    observer_->lookup(LookupWork{unit, key, outcome, lane_ops_[draw_->material], 4});
  }
  if (outcome == cache::Outcome::miss) {
    // The triangle's distinct quads (shading.unique_quads): a key's first lookup misses (keys
    // name their triangle and frame, so no other lookup put it in the cache), so the keys that
    // miss are all the keys it looks up, and a hit adds none.
    if (colours_ == ColourWork::all) triangle_quads_->insert(key.qx, key.qy);
    count_shaded_quad(pixel, heat);
    // The entry's new quad, not one deferred before, is what it holds from now on.
    std::vector<std::uint32_t>& pending = pending_quad_[unit];
    if (entry < pending.size()) pending[entry] = 0;
  }
  return {outcome == cache::Outcome::miss, entry};
}

std::array<glm::vec4, 4>& ShadingMapper::data_of(std::uint32_t unit, std::uint32_t entry) {
  std::vector<std::array<glm::vec4, 4>>& colours = quad_colours_[unit];
  if (entry >= colours.size())
    colours.resize(std::min<std::size_t>(
        std::max<std::size_t>(2 * colours.size(), entry + 1),
        stacked() ? stacked_.stacks->slots() : caches_->unit_cache(unit).config().capacity));
  return colours[entry];
}

glm::vec4 ShadingMapper::shade(const Lookup& lookup, const raster::SampleHit& hit,
                               std::size_t pixel, std::vector<float>& heat,
                               const cache::LruStack::Access* stack_access) {
  count_fallback();
  const bool colour = shades_colour();
  const Access a = access_quad(lookup, pixel, heat, stack_access);
  if (a.miss) {
    if (!colour) {
      st_.helper_lanes.add(helper_lanes_of(lookup.key));
      return {};
    }
    data_of(lookup.unit, a.entry) = shade_quad_of(hit, lookup.key);
  }
  // A hit of a quad whose colours were not shaded (ColourWork) is one of a triangle with a
  // shading space too: keys name their triangle.
  if (!colour) return {};
  return quad_colours_[lookup.unit][a.entry][lookup.lane];
}

void ShadingMapper::shade_into(const Lookup& lookup, const raster::SampleHit& hit,
                               std::size_t pixel, std::vector<float>& heat, glm::vec4& out) {
  // Every colour goes to its sample at apply_deferred, in order: a later sample of the same
  // pixel may cover this one.
  if (!ref_) {  // a quad of no shading space takes the hit's colour
    deferred_samples_.push_back({&out, kNoQuad, 0, shade(lookup, hit, pixel, heat)});
    return;
  }
  const Access a = access_quad(lookup, pixel, heat, nullptr);
  std::vector<std::uint32_t>& pending = pending_quad_[lookup.unit];
  if (a.miss) {
    (void)data_of(lookup.unit, a.entry);  // filled at apply_deferred
    deferred_.push_back({ref_, grid_, draw_index_, triangle_, lookup.unit, a.entry, lookup.key});
    if (a.entry >= pending.size()) pending.resize(quad_colours_[lookup.unit].size(), 0);
    pending[a.entry] = static_cast<std::uint32_t>(deferred_.size());
  }
  if (a.entry < pending.size() && pending[a.entry] != 0)
    deferred_samples_.push_back({&out, pending[a.entry] - 1, lookup.lane, {}});
  else
    deferred_samples_.push_back(
        {&out, kNoQuad, 0, quad_colours_[lookup.unit][a.entry][lookup.lane]});
}

void ShadingMapper::shade_deferred(std::atomic<std::size_t>& next) {
  for (std::size_t i = next.fetch_add(1); i < deferred_.size(); i = next.fetch_add(1)) {
    DeferredQuad& q = deferred_[i];
    q.colours = quad_colours_of(*q.ref, *q.grid, q.draw, q.triangle, q.key, q.helper_lanes);
  }
}

void ShadingMapper::apply_deferred() {
  for (const DeferredSample& s : deferred_samples_)
    *s.out = s.quad == kNoQuad ? s.colour : deferred_[s.quad].colours[s.lane];
  for (std::size_t i = 0; i < deferred_.size(); ++i) {
    const DeferredQuad& q = deferred_[i];
    st_.helper_lanes.add(q.helper_lanes);
    std::uint32_t& pending = pending_quad_[q.unit][q.entry];
    if (pending != i + 1) continue;  // the entry was refilled since: a later quad's
    quad_colours_[q.unit][q.entry] = q.colours;
    pending = 0;
  }
  deferred_.clear();
  deferred_samples_.clear();
}

std::uint8_t ShadingMapper::helper_lanes_of(const cache::QuadKey& key) const {
  std::uint32_t outside = 0;
  (void)lane_barycentrics(*ref_, *grid_, key, outside);
  return static_cast<std::uint8_t>(outside);
}

std::array<glm::vec4, 4> ShadingMapper::shade_quad_of(const raster::SampleHit& hit,
                                                      const cache::QuadKey& key) {
  if (ref_) {
    std::uint32_t helpers = 0;
    const auto colours = quad_colours_of(*ref_, *grid_, draw_index_, triangle_, key, helpers);
    st_.helper_lanes.add(helpers);
    return colours;
  }
  // No usable shading space: every lane takes the attributes of the sample that missed.
  std::array<shaders::QuadLane, 4> lanes;
  lanes.fill(lane_at(hit.b));
  return shaders::shade_quad(lanes, ctx_);
}

std::array<glm::vec4, 4> ShadingMapper::quad_colours_of(const shading::ReferenceTriangle& ref,
                                                        const shading::ShadingGrid& grid,
                                                        std::uint32_t draw, std::uint32_t triangle,
                                                        const cache::QuadKey& key,
                                                        std::uint32_t& helper_lanes) const {
  const traces::Draw& d = f_.draws[draw];
  const auto b = lane_barycentrics(ref, grid, key, helper_lanes);
  std::array<shaders::QuadLane, 4> lanes;
  for (std::size_t l = 0; l < 4; ++l) lanes[l] = lane_at(d, triangle, b[l]);
  const shading::Footprint* f = grid.prefilter();
  if (!f) return shaders::shade_quad(lanes, context_of(draw));
  // The texture coordinates' change across the footprint, from lane 0's centre.
  const glm::vec2 c = grid.cell_center(shading::lane_cell(key.qx, key.qy, 0));
  bool inside = false;
  const glm::vec2 uv_a = uv_at(d, triangle, ref.barycentrics_at(c + f->a, inside));
  const glm::vec2 uv_b = uv_at(d, triangle, ref.barycentrics_at(c + f->b, inside));
  return shaders::shade_quad(lanes, context_of(draw), {uv_a - lanes[0].uv, uv_b - lanes[0].uv});
}

std::array<std::array<float, 3>, 4> ShadingMapper::lane_barycentrics(
    const shading::ReferenceTriangle& ref, const shading::ShadingGrid& grid,
    const cache::QuadKey& key, std::uint32_t& outside) {
  std::array<std::array<float, 3>, 4> b;
  outside = 0;
  for (int l = 0; l < 4; ++l) {
    bool inside = false;
    b[static_cast<std::size_t>(l)] =
        ref.barycentrics_at(grid.cell_center(shading::lane_cell(key.qx, key.qy, l)), inside);
    if (!inside) ++outside;
  }
  return b;
}

}  // namespace blursim::pipeline
