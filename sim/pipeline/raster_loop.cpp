#include "sim/pipeline/raster_loop.hpp"

#include <bit>
#include <limits>

#include "models/raster/bounds.hpp"

namespace blursim::pipeline {

RasterStats::RasterStats(stats::Registry& r)
    : triangles(r.counter("raster.triangles", "triangles", "triangles submitted")),
      culled_near(r.counter("raster.triangles_culled.near", "triangles",
                            "every vertex at or behind the near plane at both shutter ends")),
      culled_offscreen(r.counter("raster.triangles_culled.offscreen", "triangles",
                                 "conservative bounds outside the viewport")),
      culled_degenerate(r.counter("raster.triangles_culled.degenerate", "triangles",
                                  "coincident vertices at both shutter ends (zero area always)")),
      tiles(r.counter("raster.tiles", "tiles", "screen tiles visited by the traversal")),
      sample_tests(r.counter("raster.sample_tests", "tests", "coverage tests of samples")),
      samples_skipped(
          r.counter("raster.samples_skipped", "samples",
                    "samples skipped untested by the per-tile time and lens intervals")),
      samples_covered(r.counter("raster.samples_covered", "samples", "coverage tests that hit")),
      samples_backfacing(
          r.counter("raster.samples_backfacing", "samples",
                    "covered samples culled as back-facing (per-sample orientation)")),
      tests_2d(
          r.counter("raster.tests_by_path.2d", "tests", "tests of static, in-focus triangles")),
      tests_time(r.counter("raster.tests_by_path.time", "tests", "tests with motion only")),
      tests_lens(r.counter("raster.tests_by_path.lens", "tests", "tests with defocus only")),
      tests_5d(r.counter("raster.tests_by_path.5d", "tests", "tests with motion and defocus")),
      ste(r.value("raster.ste", "1", "sample test efficiency: samples_covered / sample_tests")),
      depth_passed(
          r.counter("depth.passed", "samples", "covered samples nearer than the depth buffer")),
      depth_failed(
          r.counter("depth.failed", "samples", "covered samples failing the LESS depth test")) {}

void RasterStats::finish() {
  ste.set(sample_tests.value() ? static_cast<double>(samples_covered.value()) /
                                     static_cast<double>(sample_tests.value())
                               : std::numeric_limits<double>::quiet_NaN());
}

RasterLoop::RasterLoop(const config::RunConfig& config, const traces::Frame& frame,
                       const geometry::EffectSwitches& effects, SampleBuffers& buffers,
                       RasterStats& stats, ShadingMapper& mapper, WorkObserver* observer)
    : c_(config),
      f_(frame),
      buf_(buffers),
      st_(stats),
      mapper_(mapper),
      observer_(observer),
      viewport_{static_cast<float>(buffers.width), static_cast<float>(buffers.height)},
      effects_(effects),
      lens_(geometry::make_lens_shear(frame.camera.proj_x, frame.camera.proj_y,
                                      frame.camera.lens_radius, frame.camera.focus_distance)),
      t_ref_(static_cast<float>(config.shading.t_ref)),
      order_(config.raster.traversal) {
  const auto tile = static_cast<std::size_t>(config.raster.tile_size);
  batch_.resize(tile * tile * buffers.spp);
  batch_entries_.resize(tile * tile * buffers.spp);
}

void RasterLoop::triangle(std::uint32_t di, std::uint32_t ti) {
  const auto& draw = f_.draws[di];
  const auto& vs = draw.vertices;
  const auto& ix = draw.indices;
  const std::size_t first = std::size_t{ti} * 3;
  const auto& a = vs[ix[first]];
  const auto& b = vs[ix[first + 1]];
  const auto& c = vs[ix[first + 2]];
  st_.triangles.add(1);
  const geometry::Triangle5D tri =
      geometry::make_triangle(a.clip_open, b.clip_open, c.clip_open, a.clip_close, b.clip_close,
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
  const raster::TriangleBounds bounds(tri, near, viewport_);
  if (bounds.pixels().empty()) {
    st_.culled_offscreen.add(1);
    if (observer_) observer_->triangle(work);
    return;
  }
  const raster::CoverageTester tester(tri, near, c_.raster.backface_cull);
  const std::uint64_t setup_ops = mapper_.begin_triangle(di, ti, tri, near);
  raster::tiles_in_order(bounds.pixels(), static_cast<int>(c_.raster.tile_size), order_, tiles_);
  stats::Counter& path_tests = tri.path() == geometry::TestPath::static2d    ? st_.tests_2d
                               : tri.path() == geometry::TestPath::time_only ? st_.tests_time
                               : tri.path() == geometry::TestPath::lens_only ? st_.tests_lens
                                                                             : st_.tests_5d;
  if (observer_) {
    work.culled = false;
    work.aas_setup_ops = setup_ops;
    work.tiles = static_cast<std::uint32_t>(tiles_.size());
    observer_->triangle(work);
  }
  const std::uint32_t spp = buf_.spp;
  for (const auto& tile : tiles_) {
    st_.tiles.add(1);
    TileWork tile_work{observer_ ? mapper_.unit_of(static_cast<std::uint32_t>(tile.x0),
                                                   static_cast<std::uint32_t>(tile.y0))
                                 : 0u,
                       tile.x0,
                       tile.y0,
                       tile.x1,
                       tile.y1,
                       0,
                       0,
                       0};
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
    for (int v = 0; v < raster::kLensBins; ++v)
      if ((vmask >> v) & 1u)
        uvmask |= std::uint64_t{umask & ((1u << raster::kLensBins) - 1)} << (raster::kLensBins * v);
    // Counted here and added once per tile: the registry's counters are memory the compiler
    // must update on every sample, as the stores to the sample buffers may alias them.
    std::uint32_t backfacing = 0, depth_failed = 0;
    // The tile's samples that pass the skip test are tested together (test_batch), then
    // handled one by one in the order of the walk, as the cache must see them.
    const std::uint32_t m = gather_tile(tile, tmask, uvmask);
    const std::uint32_t skipped = static_cast<std::uint32_t>(tile.x1 - tile.x0) *
                                      static_cast<std::uint32_t>(tile.y1 - tile.y0) * spp -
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
      buf_.counts[pixel] += 1.0f;
      const float depth = batch_.depth[j];
      if (!(depth < buf_.depth[si])) {
        ++depth_failed;
        continue;
      }
      ++tile_work.depth_passed;
      buf_.depth[si] = depth;
      raster::SampleHit hit;
      hit.b = {batch_.b0[j], batch_.b1[j], batch_.b2[j]};
      hit.depth = depth;
      const raster::Sample5D& smp = buf_.samples[si];
      buf_.colour[si] = mapper_.shade(
          hit, entry.px, entry.py,
          {static_cast<float>(entry.px) + smp.sx, static_cast<float>(entry.py) + smp.sy}, pixel,
          buf_.heat);
    }
    st_.samples_skipped.add(skipped);
    st_.sample_tests.add(tile_work.sample_tests);
    path_tests.add(tile_work.sample_tests);
    st_.samples_backfacing.add(backfacing);
    st_.samples_covered.add(tile_work.samples_covered);
    st_.depth_failed.add(depth_failed);
    st_.depth_passed.add(tile_work.depth_passed);
    mapper_.count_lookups(tile_work.depth_passed);
    if (observer_) observer_->tile(tile_work);
  }
  mapper_.end_triangle();
}

// Puts the tile's samples that pass the skip test into batch_, in the order of the walk (pixels
// row by row, samples in order), and returns how many. Out of line so that its few values stay
// in registers (inlined, the masks were reloaded from the stack per sample).
[[gnu::noinline]] std::uint32_t RasterLoop::gather_tile(const raster::Tile& tile,
                                                        std::uint32_t tmask, std::uint64_t uvmask) {
  const SampleBins* const bins = buf_.bins.data();
  const raster::Sample5D* const samples = buf_.samples.data();
  BatchEntry* const entries = batch_entries_.data();
  float* const xs = batch_.x.data();
  float* const ys = batch_.y.data();
  float* const us = batch_.u.data();
  float* const vs = batch_.v.data();
  float* const ts = batch_.t.data();
  const std::uint32_t spp = buf_.spp;
  const std::size_t width = buf_.width;
  std::size_t m = 0;
  for (int py = tile.y0; py < tile.y1; ++py)
    for (int px = tile.x0; px < tile.x1; ++px) {
      const std::size_t pixel = static_cast<std::size_t>(py) * width + static_cast<std::size_t>(px);
      const std::size_t first = pixel * spp;
      const SampleBins* const b = bins + first;
      // Without branches: which samples pass the skip test is close to random.
      std::uint64_t active = 0;
      for (std::uint32_t s = 0; s < spp; ++s)
        active |= std::uint64_t{((tmask >> b[s].t) & (uvmask >> b[s].uv)) & 1u} << s;
      const float fx = static_cast<float>(px), fy = static_cast<float>(py);
      for (; active; active &= active - 1) {
        const std::size_t si = first + static_cast<std::size_t>(std::countr_zero(active));
        const raster::Sample5D& smp = samples[si];
        entries[m] = {si, pixel, static_cast<std::uint32_t>(px), static_cast<std::uint32_t>(py)};
        xs[m] = fx + smp.sx;
        ys[m] = fy + smp.sy;
        us[m] = smp.u;
        vs[m] = smp.v;
        ts[m] = smp.t;
        ++m;
      }
    }
  const float width_f = viewport_.width, height_f = viewport_.height;
  for (std::size_t j = 0; j < m; ++j) {
    xs[j] = geometry::px_to_ndc_x(xs[j], width_f);
    ys[j] = geometry::px_to_ndc_y(ys[j], height_f);
  }
  batch_.size = m;
  return static_cast<std::uint32_t>(m);
}

}  // namespace blursim::pipeline
