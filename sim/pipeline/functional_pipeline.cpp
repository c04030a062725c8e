#include "sim/pipeline/functional_pipeline.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <optional>
#include <ostream>
#include <span>

#include "models/cache/sort_last_caches.hpp"
#include "models/common/split_mix64.hpp"
#include "models/geometry/triangle5d.hpp"
#include "models/raster/bounds.hpp"
#include "models/raster/coverage.hpp"
#include "models/raster/sample_pattern.hpp"
#include "models/raster/traversal.hpp"
#include "models/resolve/framebuffer.hpp"
#include "models/shaders/shader.hpp"
#include "models/shading/aas_grid.hpp"
#include "models/shading/aas_setup.hpp"
#include "models/shading/counted_float.hpp"
#include "models/shading/filter_spectrum.hpp"
#include "models/shading/reference_triangle.hpp"
#include "models/shading/shading_grid.hpp"
#include "sim/kernel/errors.hpp"

namespace blursim::pipeline {
namespace {

using config::RunConfig;
using models::Cell;

constexpr float kNoDepth = std::numeric_limits<float>::infinity();

models::EffectSwitches effect_switches(const RunConfig& c, const traces::Frame& f) {
  auto pick = [](config::EffectMode m, bool scene_has) {
    return m == config::EffectMode::on || (m == config::EffectMode::automatic && scene_has);
  };
  models::EffectSwitches e;
  e.motion = pick(c.effects.motion, f.effects.motion);
  e.defocus = pick(c.effects.defocus, f.effects.defocus);
  e.force_general =
      c.effects.motion == config::EffectMode::on || c.effects.defocus == config::EffectMode::on;
  return e;
}

models::PatternSettings pattern_settings(const RunConfig& c, std::uint32_t spp) {
  models::PatternSettings p;
  p.kind = c.sampling.pattern == config::SamplePatternKind::sobol    ? models::PatternKind::sobol
           : c.sampling.pattern == config::SamplePatternKind::random ? models::PatternKind::random
                                                                     : models::PatternKind::jittered;
  p.seed = c.seed;
  p.spp = spp;
  p.shutter = c.sampling.shutter_shape == config::ShutterShapeKind::box
                  ? models::ShutterShape::box
                  : models::ShutterShape::tapered_box;
  p.shutter_taper = static_cast<float>(c.sampling.shutter_taper);
  p.aperture = c.sampling.aperture_shape == config::ApertureShapeKind::disk
                   ? models::ApertureShape::disk
                   : models::ApertureShape::tapered_disk;
  p.aperture_taper = static_cast<float>(c.sampling.aperture_taper);
  p.t_ref = static_cast<float>(c.shading.t_ref);
  return p;
}

// The frame constants of the AAS setup (MODEL.md §5). The CoC scale is the smaller of the two
// axes' so the bound holds on both; with the lens not simulated there is no defocus reduction.
models::AasCamera aas_camera(const traces::Frame& f, const models::Viewport& vp, bool defocus) {
  models::AasCamera cam;
  cam.width = vp.width;
  cam.height = vp.height;
  cam.focus = f.camera.focus_distance > 0.0f ? f.camera.focus_distance : 1.0f;
  cam.near = f.camera.near;
  if (defocus && f.camera.lens_radius > 0.0f)
    cam.coc_scale = std::min(std::fabs(0.5f * vp.width * f.camera.proj_x),
                             std::fabs(0.5f * vp.height * f.camera.proj_y)) *
                    f.camera.lens_radius;
  return cam;
}

models::AasParams aas_params(const RunConfig& c) {
  const models::PatternSettings p = pattern_settings(c, 1);
  const models::FilterBounds b = models::filter_bounds(p.shutter, p.shutter_taper, p.aperture,
                                                       p.aperture_taper, c.aas.epsilon);
  models::AasParams a;
  a.f_shutter = static_cast<float>(b.f_shutter);
  a.f_aperture = static_cast<float>(b.f_aperture);
  a.max_spacing = static_cast<float>(c.aas.max_spacing);
  return a;
}

SortLastConfig cache_config(const RunConfig& c) {
  SortLastConfig s;
  s.units = static_cast<std::uint32_t>(c.cache.raster_units);
  s.tile_px = static_cast<std::uint32_t>(c.cache.unit_tile_px);
  s.cache.capacity = static_cast<std::uint32_t>(c.cache.capacity_quads);
  s.cache.ways = static_cast<std::uint32_t>(c.cache.ways);
  s.cache.policy = c.cache.policy;
  s.cache.seed = c.seed;
  return s;
}

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::hit: return "hit";
    case Outcome::miss: return "miss";
  }
  return "?";
}

// The shaded colours of recently shaded quads, so that a cache hit can return the colour the
// miss computed. It is only a speed-up of the simulator: shading is a pure function of the key,
// so a quad not found here is shaded again without being counted.
class ColourMemo {
 public:
  ColourMemo() : slots_(1u << 16) {}
  const std::array<glm::vec4, 4>* find(const QuadKey& k) const {
    const Slot& s = slots_[index(k)];
    return s.used && s.key == k ? &s.lanes : nullptr;
  }
  void put(const QuadKey& k, const std::array<glm::vec4, 4>& lanes) {
    Slot& s = slots_[index(k)];
    s = {k, lanes, true};
  }

 private:
  struct Slot {
    QuadKey key;
    std::array<glm::vec4, 4> lanes;
    bool used = false;
  };
  std::size_t index(const QuadKey& k) const { return quad_key_hash(k) & (slots_.size() - 1); }
  std::vector<Slot> slots_;
};

// The distinct quads one triangle looked up (shading.unique_quads): an open-addressing set of
// (qx, qy), emptied per triangle by a new generation rather than by clearing, so that a small
// triangle costs what it inserts, not the table's size.
class QuadSet {
 public:
  QuadSet() : slots_(1024) {}
  void clear() {
    ++generation_;
    size_ = 0;
  }
  void insert(std::int32_t qx, std::int32_t qy) {
    const std::uint64_t key = (std::uint64_t{static_cast<std::uint32_t>(qx)} << 32) |
                              static_cast<std::uint32_t>(qy);
    if (place(key)) ++size_;
    if (2 * size_ > slots_.size()) grow();
  }
  std::size_t size() const { return size_; }

 private:
  struct Slot {
    std::uint64_t key = 0;
    std::uint64_t generation = 0;  // the slot holds a key of this triangle iff = generation_
  };
  // False when the key is already in.
  bool place(std::uint64_t key) {
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = splitmix64_mix(key) & mask;; i = (i + 1) & mask) {
      Slot& s = slots_[i];
      if (s.generation != generation_) {
        s = {key, generation_};
        return true;
      }
      if (s.key == key) return false;
    }
  }
  void grow() {
    std::vector<Slot> old(slots_.size() * 2);
    old.swap(slots_);
    for (const Slot& s : old)
      if (s.generation == generation_) place(s.key);
  }
  std::vector<Slot> slots_;
  std::uint64_t generation_ = 1;
  std::size_t size_ = 0;
};

// Everything about one frame's sample buffers and shared state.
class FrameRenderer {
 public:
  FrameRenderer(const RunConfig& config, const traces::Frame& frame, PipelineStats& stats,
                std::ostream* cache_trace, WorkObserver* observer)
      : c_(config),
        f_(frame),
        st_(stats),
        cache_trace_(cache_trace),
        observer_(observer),
        W_(frame_dim(config.frame.width, frame.width)),
        H_(frame_dim(config.frame.height, frame.height)),
        spp_(config.frame.spp > 0 ? static_cast<std::uint32_t>(config.frame.spp) : frame.spp),
        viewport_{static_cast<float>(W_), static_cast<float>(H_)},
        effects_(effect_switches(config, frame)),
        lens_(models::make_lens_shear(frame.camera.proj_x, frame.camera.proj_y,
                                      frame.camera.lens_radius, frame.camera.focus_distance)),
        t_ref_(static_cast<float>(config.shading.t_ref)),
        grid_(static_cast<float>(config.shading.ds_spacing)),
        unit_grid_(1.0f),
        active_grid_(&grid_),
        caches_(cache_config(config)) {
    if (config.shading.mode == config::ShadingMode::aas) {
      aas_camera_ = aas_camera(frame, viewport_, effects_.defocus);
      aas_params_ = aas_params(config);
    }
    if (spp_ < 1 || spp_ > 64)
      throw InputError("the trace asks for " + std::to_string(spp_) +
                       " samples per pixel; set frame.spp to 1..64");
    const std::size_t n = std::size_t{W_} * H_ * spp_;
    samples_.resize(n);
    const models::SamplePattern pattern(pattern_settings(config, spp_));
    const models::SampleDims dims{effects_.motion, effects_.defocus};
    for (std::uint32_t y = 0; y < H_; ++y)
      for (std::uint32_t x = 0; x < W_; ++x)
        pattern.pixel_samples(x, y, dims,
                              std::span<models::Sample5D>(&samples_[(std::size_t{y} * W_ + x) * spp_], spp_));
    // The skip test of every triangle and tile reads only the bins, so they are found once here
    // and kept apart from the samples: a skipped sample then costs two bytes of memory traffic.
    bins_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      bins_[i] = {static_cast<std::uint8_t>(models::TriangleBounds::time_bin(samples_[i].t)),
                  static_cast<std::uint8_t>(models::TriangleBounds::lens_bin(samples_[i].u) +
                                            models::kLensBins *
                                                models::TriangleBounds::lens_bin(samples_[i].v))};
    depth_.assign(n, kNoDepth);
    const auto tile = static_cast<std::size_t>(config.raster.tile_size);
    batch_.resize(tile * tile * spp_);
    batch_entries_.resize(tile * tile * spp_);
    colour_.assign(n, glm::vec4(frame.background, 1.0f));
    heat_.assign(std::size_t{W_} * H_, 0.0f);
    counts_.assign(std::size_t{W_} * H_, 0.0f);
    for (const auto& t : frame.textures) textures_.emplace_back(t);
    st_.frames.add(1);
    if (st_.frames.value() == 1) st_.spp.add(spp_);
    st_.pixels.add(std::uint64_t{W_} * H_);
    st_.samples.add(n);
    st_.effects_motion.add(effects_.motion ? 1 : 0);
    st_.effects_defocus.add(effects_.defocus ? 1 : 0);
  }

  void render(const ProgressFn& progress) {
    std::uint64_t total = 0, done = 0;
    for (const auto& d : f_.draws) total += d.indices.size() / 3;
    for (std::uint32_t di = 0; di < f_.draws.size(); ++di) {
      const auto& draw = f_.draws[di];
      for (std::uint32_t ti = 0; ti * 3 + 2 < draw.indices.size(); ++ti) {
        triangle(di, ti);
        if (progress && (++done & 4095) == 0) progress(static_cast<double>(done) / static_cast<double>(total));
      }
    }
    // The cache counters are the caches' own; copy them once per frame.
    const MemoCacheCounters cc = caches_.total_counters();
    st_.cache_hits.add(cc.hits);
    st_.cache_misses.add(cc.misses);
    st_.cache_evictions.add(cc.evictions);
    if (observer_) observer_->frame_done();
  }

  FrameImages images() const {
    FrameImages out;
    out.image = io::Image(W_, H_);
    auto& r = out.image.add_channel("R");
    auto& g = out.image.add_channel("G");
    auto& b = out.image.add_channel("B");
    Framebuffer resolver(W_, H_, filter_spec(), glm::vec4(f_.background, 1.0f));
    for (std::uint32_t y = 0; y < H_; ++y)
      for (std::uint32_t x = 0; x < W_; ++x)
        for (std::uint32_t s = 0; s < spp_; ++s) {
          const std::size_t i = (std::size_t{y} * W_ + x) * spp_ + s;
          resolver.add_sample(static_cast<float>(x) + samples_[i].sx,
                              static_cast<float>(y) + samples_[i].sy, colour_[i]);
        }
    const auto pixels = resolver.resolve();
    for (std::size_t p = 0; p < pixels.size(); ++p) {
      r[p] = pixels[p].r;
      g[p] = pixels[p].g;
      b[p] = pixels[p].b;
    }
    out.heatmap = io::Image(W_, H_);
    out.heatmap.add_channel("invocations") = heat_;
    out.sample_counts = io::Image(W_, H_);
    out.sample_counts.add_channel("samples") = counts_;
    return out;
  }

 private:
  static std::uint32_t frame_dim(std::int64_t configured, std::uint32_t scene) {
    return configured > 0 ? static_cast<std::uint32_t>(configured) : scene;
  }

  PixelFilterSpec filter_spec() const {
    PixelFilterSpec spec;
    spec.kind = c_.resolve.filter == config::PixelFilter::box    ? PixelFilterKind::box
                : c_.resolve.filter == config::PixelFilter::tent ? PixelFilterKind::tent
                : c_.resolve.filter == config::PixelFilter::gaussian
                    ? PixelFilterKind::gaussian
                    : PixelFilterKind::blackman_harris;
    spec.radius = static_cast<float>(c_.resolve.radius);
    return spec;
  }

  // The lanes' attributes at barycentrics b of the draw's triangle.
  QuadLane lane_at(const traces::Draw& draw, std::uint32_t ti, const std::array<float, 3>& b) const {
    QuadLane lane;
    lane.normal = glm::vec3(0.0f);
    lane.uv = glm::vec2(0.0f);
    lane.vertex_color = glm::vec4(0.0f);
    for (int k = 0; k < 3; ++k) {
      const auto& v = draw.vertices[draw.indices[ti * 3 + static_cast<std::uint32_t>(k)]];
      const float w = b[static_cast<std::size_t>(k)];
      lane.normal += w * v.normal;
      lane.uv += w * v.uv;
      lane.vertex_color += w * v.color;
    }
    return lane;
  }

  ShadeContext context_of(const traces::Draw& draw) const {
    ShadeContext ctx;
    ctx.material = &f_.materials[draw.material];
    const std::int32_t tex = ctx.material->base_color_texture;
    ctx.base_texture = tex >= 0 ? &textures_[static_cast<std::size_t>(tex)] : nullptr;
    ctx.light = &f_.light;
    return ctx;
  }

  void triangle(std::uint32_t di, std::uint32_t ti) {
    const auto& draw = f_.draws[di];
    const auto& vs = draw.vertices;
    const auto& ix = draw.indices;
    const auto& a = vs[ix[ti * 3]];
    const auto& b = vs[ix[ti * 3 + 1]];
    const auto& c = vs[ix[ti * 3 + 2]];
    st_.triangles.add(1);
    const models::Triangle5D tri =
        models::make_triangle(a.clip_open, b.clip_open, c.clip_open, a.clip_close, b.clip_close,
                              c.clip_close, lens_, effects_, t_ref_);
    const float near = f_.camera.near;
    bool all_behind = true;
    for (int i = 0; i < 3; ++i)
      all_behind = all_behind && !(tri.open[static_cast<std::size_t>(i)].w > near) &&
                   !(tri.close[static_cast<std::size_t>(i)].w > near);
    TriangleWork work{di, ti, true, 0, 0};
    if (all_behind) {
      st_.culled_near.add(1);
      if (observer_) observer_->triangle(work);
      return;
    }
    if (tri.open[0] == tri.open[1] && tri.open[1] == tri.open[2] && tri.close[0] == tri.close[1] &&
        tri.close[1] == tri.close[2]) {
      st_.culled_degenerate.add(1);
      if (observer_) observer_->triangle(work);
      return;
    }
    const models::TriangleBounds bounds(tri, near, viewport_);
    if (bounds.pixels().empty()) {
      st_.culled_offscreen.add(1);
      if (observer_) observer_->triangle(work);
      return;
    }
    const models::CoverageTester tester(tri, near, c_.raster.backface_cull);
    Reference ref = reference_for(tri, near);
    active_grid_ = &grid_;
    last_setup_ops_ = 0;
    if (c_.shading.mode == config::ShadingMode::aas) set_up_aas_grid(tri, ref);
    const ShadeContext ctx = context_of(draw);
    models::tiles_in_order(bounds.pixels(), static_cast<int>(c_.raster.tile_size),
                           c_.raster.traversal == config::Traversal::morton
                               ? models::TileOrder::morton
                               : models::TileOrder::row_major,
                           tiles_);
    stats::Counter& path_tests = tri.path() == models::TestPath::static2d ? st_.tests_2d
                                 : tri.path() == models::TestPath::time_only ? st_.tests_time
                                 : tri.path() == models::TestPath::lens_only ? st_.tests_lens
                                                                             : st_.tests_5d;
    if (observer_) {
      work.culled = false;
      work.aas_setup_ops = last_setup_ops_;
      work.tiles = static_cast<std::uint32_t>(tiles_.size());
      observer_->triangle(work);
    }
    triangle_quads_.clear();
    bool counted_fallback = false;
    for (const auto& tile : tiles_) {
      st_.tiles.add(1);
      TileWork tile_work{observer_ ? caches_.unit_of(static_cast<std::uint32_t>(tile.x0),
                                                     static_cast<std::uint32_t>(tile.y0))
                                   : 0u,
                         tile.x0, tile.y0, tile.x1, tile.y1, 0, 0, 0};
      std::uint32_t tmask = ~0u, umask = ~0u, vmask = ~0u;
      if (c_.raster.tile_bounds) {
        const float x0 = static_cast<float>(tile.x0), y0 = static_cast<float>(tile.y0);
        const float x1 = static_cast<float>(tile.x1), y1 = static_cast<float>(tile.y1);
        tmask = bounds.time_mask(x0, y0, x1, y1);
        umask = bounds.lens_u_mask(x0, x1);
        vmask = bounds.lens_v_mask(y0, y1);
      }
      // Bit u + kLensBins·v: both lens bins of a sample may be covered, one shift per sample.
      std::uint64_t uvmask = 0;
      for (int v = 0; v < models::kLensBins; ++v)
        if ((vmask >> v) & 1u)
          uvmask |= std::uint64_t{umask & ((1u << models::kLensBins) - 1)}
                    << (models::kLensBins * v);
      // Counted here and added once per tile: the registry's counters are memory the compiler
      // must update on every sample, as the stores to the sample buffers may alias them.
      std::uint32_t backfacing = 0, depth_failed = 0;
      // The tile's samples that pass the skip test are tested together (test_batch), then
      // handled one by one in the order of the walk, as the cache must see them.
      const std::uint32_t m = gather_tile(tile, tmask, uvmask);
      const std::uint32_t skipped = static_cast<std::uint32_t>(tile.x1 - tile.x0) *
                                        static_cast<std::uint32_t>(tile.y1 - tile.y0) * spp_ -
                                    m;
      tile_work.sample_tests = m;
      tester.test_batch(batch_);
      for (std::size_t j = 0; j < m; ++j) {
        backfacing += batch_.back_facing[j];
        if (!batch_.covered[j]) continue;
        const BatchEntry& entry = batch_entries_[j];
        const std::size_t si = entry.sample;
        const std::size_t pixel = entry.pixel;
        ++tile_work.samples_covered;
        counts_[pixel] += 1.0f;
        const float depth = batch_.depth[j];
        if (!(depth < depth_[si])) {
          ++depth_failed;
          continue;
        }
        ++tile_work.depth_passed;
        depth_[si] = depth;
        if (!ref.valid && !counted_fallback) {
          st_.ref_fallbacks.add(1);
          counted_fallback = true;
        }
        models::SampleHit hit;
        hit.b = {batch_.b0[j], batch_.b1[j], batch_.b2[j]};
        hit.depth = depth;
        const std::uint32_t px = entry.px, py = entry.py;
        const models::Sample5D& smp = samples_[si];
        colour_[si] = c_.shading.mode == config::ShadingMode::supersample
                          ? shade_sample(draw, ti, ref, hit, ctx)
                          : shade_through_cache(
                                draw, di, ti, ref, hit, ctx, px, py,
                                {static_cast<float>(px) + smp.sx, static_cast<float>(py) + smp.sy},
                                pixel);
      }
      st_.samples_skipped.add(skipped);
      st_.sample_tests.add(tile_work.sample_tests);
      path_tests.add(tile_work.sample_tests);
      st_.samples_backfacing.add(backfacing);
      st_.samples_covered.add(tile_work.samples_covered);
      st_.depth_failed.add(depth_failed);
      st_.depth_passed.add(tile_work.depth_passed);
      st_.lookups.add(tile_work.depth_passed);
      if (observer_) observer_->tile(tile_work);
    }
    // Keys name their primitive, so the frame's distinct keys are the sum over triangles.
    st_.unique_quads.add(triangle_quads_.size());
  }

  // Puts the tile's samples that pass the skip test into batch_, in the order of the walk
  // (pixels row by row, samples in order), and returns how many. Apart from triangle() so that
  // its few values stay in registers (inlined, the masks were reloaded from the stack per sample).
  [[gnu::noinline]] std::uint32_t gather_tile(const models::Tile& tile, std::uint32_t tmask, std::uint64_t uvmask) {
    const SampleBins* const bins = bins_.data();
    const models::Sample5D* const samples = samples_.data();
    BatchEntry* const entries = batch_entries_.data();
    float* const xs = batch_.x.data();
    float* const ys = batch_.y.data();
    float* const us = batch_.u.data();
    float* const vs = batch_.v.data();
    float* const ts = batch_.t.data();
    const std::uint32_t spp = spp_;
    std::size_t m = 0;
    for (int py = tile.y0; py < tile.y1; ++py)
      for (int px = tile.x0; px < tile.x1; ++px) {
        const std::size_t pixel = static_cast<std::size_t>(py) * W_ + static_cast<std::size_t>(px);
        const std::size_t first = pixel * spp;
        const SampleBins* const b = bins + first;
        // Without branches: which samples pass the skip test is close to random.
        std::uint64_t active = 0;
        for (std::uint32_t s = 0; s < spp; ++s)
          active |= std::uint64_t{((tmask >> b[s].t) & (uvmask >> b[s].uv)) & 1u} << s;
        const float fx = static_cast<float>(px), fy = static_cast<float>(py);
        for (; active; active &= active - 1) {
          const std::size_t si = first + static_cast<std::size_t>(std::countr_zero(active));
          const models::Sample5D& smp = samples[si];
          entries[m] = {si, pixel, static_cast<std::uint32_t>(px), static_cast<std::uint32_t>(py)};
          xs[m] = fx + smp.sx;
          ys[m] = fy + smp.sy;
          us[m] = smp.u;
          vs[m] = smp.v;
          ts[m] = smp.t;
          ++m;
        }
      }
    const float width = viewport_.width, height = viewport_.height;
    for (std::size_t j = 0; j < m; ++j) {
      xs[j] = models::px_to_ndc_x(xs[j], width);
      ys[j] = models::px_to_ndc_y(ys[j], height);
    }
    batch_.size = m;
    return static_cast<std::uint32_t>(m);
  }

  // The reference projection of MODEL.md §4: at t_ref, else at a shutter end where every vertex
  // is beyond the near plane (moving triangles only), else none (fallback).
  struct Reference {
    models::ReferenceTriangle tri;
    bool valid;
  };
  Reference reference_for(const models::Triangle5D& tri, float near) {
    models::ReferenceTriangle r(tri, t_ref_, near, viewport_);
    if (r.valid() || !tri.moves) return {r, r.valid()};
    for (float t : {0.0f, 1.0f}) {
      models::ReferenceTriangle alt(tri, t, near, viewport_);
      if (alt.valid()) {
        st_.ref_time_moved.add(1);
        return {alt, true};
      }
    }
    return {r, false};
  }

  // The per-primitive AAS grid (MODEL.md §5), computed in counted float so its cost is reported.
  // A primitive left at 1-px spacings gets the pixel-aligned DS grid, so an unblurred primitive
  // shades exactly as in DS; one without a usable shading space keeps it too (a ref fallback).
  void set_up_aas_grid(const models::Triangle5D& tri, const Reference& ref) {
    active_grid_ = &unit_grid_;
    if (!ref.valid) return;
    models::AasPrimitive prim;
    prim.open = tri.open;
    prim.close = tri.close;
    prim.moves = tri.moves;
    prim.defocused = tri.defocused;
    prim.reference_screen = ref.tri.screen_vertices();
    const std::uint64_t ops_before = models::counted_float_ops();
    const models::AasSetupT<float> setup =
        models::to_float(models::aas_setup<models::CountedFloat>(prim, aas_camera_, aas_params_));
    last_setup_ops_ = models::counted_float_ops() - ops_before;
    st_.aas_setup_ops.add(last_setup_ops_);
    st_.aas_primitives.add(1);
    st_.aas_spacing_par.sample(setup.d_par);
    st_.aas_spacing_perp.sample(setup.d_perp);
    if (setup.anisotropic) st_.aas_anisotropic.add(1);
    if (setup.motion_fallback) st_.aas_motion_fallbacks.add(1);
    if (setup.isotropic_fallback) st_.aas_isotropic_fallbacks.add(1);
    if (setup.d_par == 1.0f && setup.d_perp == 1.0f) return;
    aas_grid_.emplace(setup);
    active_grid_ = &*aas_grid_;
  }

  // Supersampled shading (the reference): the sample's own surface point, 1-px derivatives.
  glm::vec4 shade_sample(const traces::Draw& draw, std::uint32_t ti, const Reference& ref,
                         const models::SampleHit& hit, const ShadeContext& ctx) {
    st_.invocations.add(1);
    if (observer_) observer_->lookup(LookupWork{0, QuadKey{}, Outcome::miss, ctx.material->alu_ops_per_quad, 1});
    std::array<QuadLane, 4> lanes;
    lanes[0] = lane_at(draw, ti, hit.b);
    lanes[1] = lanes[2] = lanes[3] = lanes[0];
    if (ref.valid) {
      const glm::vec2 x0 = ref.tri.shading_position(hit.b);
      bool inside = false;
      lanes[1] = lane_at(draw, ti, ref.tri.barycentrics_at(x0 + glm::vec2(1, 0), inside));
      lanes[2] = lane_at(draw, ti, ref.tri.barycentrics_at(x0 + glm::vec2(0, 1), inside));
    }
    ShadeInput in;
    in.normal = lanes[0].normal;
    in.uv = lanes[0].uv;
    in.vertex_color = lanes[0].vertex_color;
    const QuadDerivatives d = quad_derivatives(lanes);
    in.duv_dx = d.duv_dx;
    in.duv_dy = d.duv_dy;
    return shade(in, ctx);
  }

  // Decoupled sampling: the sample's shading-space point picks a cell of the DS grid; its quad is
  // looked up in the memoization cache and shaded on a miss.
  glm::vec4 shade_through_cache(const traces::Draw& draw, std::uint32_t di, std::uint32_t ti,
                                const Reference& ref, const models::SampleHit& hit,
                                const ShadeContext& ctx, std::uint32_t px, std::uint32_t py,
                                glm::vec2 own_position, std::size_t pixel) {
    const glm::vec2 x0 = ref.valid ? ref.tri.shading_position(hit.b) : own_position;
    const Cell cell = active_grid_->cell_of(x0);
    const QuadKey key = models::quad_key(di, ti, cell);
    triangle_quads_.insert(key.qx, key.qy);
    // unit_of divides: once per lookup, not once per use.
    const std::uint32_t unit = caches_.unit_of(px, py);
    const Outcome outcome = caches_.unit_cache(unit).lookup(key);
    if (cache_trace_) {
      *cache_trace_ << key.draw << ',' << key.triangle << ',' << key.qx << ',' << key.qy << ','
                    << unit << ',' << caches_.unit_cache(unit).set_of(key) << ','
                    << outcome_name(outcome) << '\n';
    }
    if (observer_)
      observer_->lookup(LookupWork{unit, key, outcome,
                                   ctx.material->alu_ops_per_quad, 4});
    const std::array<glm::vec4, 4>* lanes = memo_.find(key);
    if (outcome == Outcome::miss) {
      st_.quads_shaded.add(1);
      st_.invocations.add(4);
      heat_[pixel] += 4.0f;
    }
    if (outcome == Outcome::miss || !lanes) {
      const auto shaded = shade_quad_of(draw, ti, ref, hit, key, ctx, outcome == Outcome::miss);
      memo_.put(key, shaded);
      lanes = memo_.find(key);
    }
    return (*lanes)[static_cast<std::size_t>(models::lane_of(cell))];
  }

  std::array<glm::vec4, 4> shade_quad_of(const traces::Draw& draw, std::uint32_t ti,
                                         const Reference& ref, const models::SampleHit& hit,
                                         const QuadKey& key, const ShadeContext& ctx, bool count) {
    std::array<QuadLane, 4> lanes;
    for (int l = 0; l < 4; ++l) {
      if (ref.valid) {
        bool inside = false;
        const auto b = ref.tri.barycentrics_at(
            active_grid_->cell_center(models::lane_cell(key.qx, key.qy, l)), inside);
        lanes[static_cast<std::size_t>(l)] = lane_at(draw, ti, b);
        if (count && !inside) st_.helper_lanes.add(1);
      } else {
        // No usable shading space: every lane takes the attributes of the sample that missed.
        lanes[static_cast<std::size_t>(l)] = lane_at(draw, ti, hit.b);
      }
    }
    return shade_quad(lanes, ctx);
  }

  const RunConfig& c_;
  const traces::Frame& f_;
  PipelineStats& st_;
  std::ostream* cache_trace_;
  WorkObserver* observer_;
  std::uint64_t last_setup_ops_ = 0;  // the current triangle's AAS setup operations
  std::uint32_t W_, H_, spp_;
  models::Viewport viewport_;
  models::EffectSwitches effects_;
  models::LensShear lens_;
  float t_ref_;
  models::DsGrid grid_;       // the DS grid of shading.ds_spacing
  models::DsGrid unit_grid_;  // AAS: the 1-px DS grid for unreduced primitives
  std::optional<models::AasGrid> aas_grid_;
  const models::ShadingGrid* active_grid_;  // the current triangle's grid
  models::AasCamera aas_camera_;
  models::AasParams aas_params_;
  SortLastCaches caches_;
  ColourMemo memo_;
  std::vector<MipTexture> textures_;
  struct SampleBins {
    std::uint8_t t;   // TriangleBounds::time_bin
    std::uint8_t uv;  // lens_bin(u) + kLensBins · lens_bin(v)
  };
  std::vector<models::Sample5D> samples_;
  std::vector<SampleBins> bins_;
  models::SampleBatch batch_;             // a tile's samples to test
  struct BatchEntry {
    std::size_t sample;  // index in samples_
    std::size_t pixel;
    std::uint32_t px, py;
  };
  std::vector<BatchEntry> batch_entries_;  // where batch_'s samples are
  std::vector<float> depth_;
  std::vector<glm::vec4> colour_;
  std::vector<float> heat_;
  std::vector<float> counts_;
  std::vector<models::Tile> tiles_;
  QuadSet triangle_quads_;  // this triangle's requests, for shading.unique_quads
};

}  // namespace

FrameImages render_frame(const RunConfig& config, const traces::Frame& frame, PipelineStats& stats,
                         std::ostream* cache_trace, const ProgressFn& progress,
                         WorkObserver* observer) {
  const std::uint64_t invocations_before = stats.invocations.value();
  FrameRenderer renderer(config, frame, stats, cache_trace, observer);
  renderer.render(progress);
  if (config.shading.mode == config::ShadingMode::supersample)  // one invocation per sample
    stats.quads_shaded.add((stats.invocations.value() - invocations_before + 3) / 4);
  return renderer.images();
}

void finish_statistics(const RunConfig& config, PipelineStats& s) {
  auto ratio = [](std::uint64_t a, std::uint64_t b) {
    return b ? static_cast<double>(a) / static_cast<double>(b)
             : std::numeric_limits<double>::quiet_NaN();
  };
  s.ste.set(ratio(s.samples_covered.value(), s.sample_tests.value()));
  s.rate.set(ratio(s.invocations.value(), s.pixels.value()));
  s.reshade_factor.set(ratio(s.quads_shaded.value(), s.unique_quads.value()));
  s.aas_setup_ops_per_triangle.set(ratio(s.aas_setup_ops.value(), s.aas_primitives.value()));
  s.cache_hit_rate.set(ratio(s.cache_hits.value(), s.lookups.value()));
  s.image_rmse.set(std::numeric_limits<double>::quiet_NaN());
  s.image_psnr.set(std::numeric_limits<double>::quiet_NaN());

  // The invariants of MODEL.md §8: a violation is a bug in blursim (exit code 1).
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw InternalError("statistics invariant violated: " + what);
  };
  require(s.samples_covered.value() == s.depth_passed.value() + s.depth_failed.value(),
          "samples_covered = depth.passed + depth.failed");
  require(s.lookups.value() == s.depth_passed.value(), "shading.lookups = depth.passed");
  require(s.sample_tests.value() + s.samples_skipped.value() >= s.samples_covered.value(),
          "covered samples were tested");
  if (config.shading.mode != config::ShadingMode::supersample) {
    require(s.cache_hits.value() + s.cache_misses.value() == s.lookups.value(),
            "cache.hits + cache.misses = shading.lookups");
    require(s.quads_shaded.value() == s.cache_misses.value(), "quads_shaded = cache.misses");
    require(s.unique_quads.value() <= s.quads_shaded.value(), "unique_quads <= quads_shaded");
    require(s.invocations.value() == 4 * s.quads_shaded.value(), "invocations = 4·quads_shaded");
  } else {
    require(s.invocations.value() == s.lookups.value(), "supersample: invocations = lookups");
  }
}

}  // namespace blursim::pipeline
