#include "sim/pipeline/raster_loop.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <barrier>
#include <bit>
#include <cstring>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "sim/kernel/threads.hpp"
#include "sim/pipeline/gather_row.hpp"
#include "sim/pipeline/skip_test.hpp"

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
          r.counter("depth.failed", "samples", "covered samples failing the LESS depth test")),
      host_sample_tests(r.counter(
          "sim.host_sample_tests", "tests",
          "of raster.sample_tests, those the simulator ran: the rest lie in pixels whose "
          "per-pixel intervals rule them out, so their outcome (outside) is known untested")),
      host_ste(
          r.value("sim.host_ste", "1",
                  "the simulator's sample test efficiency: samples_covered / host_sample_tests")) {}

void RasterStats::finish() {
  ste.set(sample_tests.value() ? static_cast<double>(samples_covered.value()) /
                                     static_cast<double>(sample_tests.value())
                               : std::numeric_limits<double>::quiet_NaN());
  host_ste.set(host_sample_tests.value() ? static_cast<double>(samples_covered.value()) /
                                               static_cast<double>(host_sample_tests.value())
                                         : std::numeric_limits<double>::quiet_NaN());
}

namespace {

// A chunk sets up at most kChunkTriangles triangles and covers at most kSlotsInFlight sample
// slots (tile pixels × spp; a large triangle's tiles may span several chunks). With two chunks in
// flight, these bound the set-up records (about 1 KB a triangle) and the hits waiting for shading
// (sizeof(Hit), 72 B, a slot at most: 72 MB).
constexpr std::size_t kChunkTriangles = 512;
constexpr std::size_t kSlotsInFlight = std::size_t{1} << 19;

// The first exception of any thread, rethrown on the calling thread once all have stopped.
class FirstError {
 public:
  template <typename Body>
  void run(const Body& body) {
    if (failed()) return;
    try {
      body();
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!error_) error_ = std::current_exception();
      failed_.store(true, std::memory_order_relaxed);
    }
  }
  bool failed() const { return failed_.load(std::memory_order_relaxed); }
  void rethrow() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  std::mutex mutex_;
  std::exception_ptr error_;
  std::atomic<bool> failed_{false};
};

}  // namespace

RasterLoop::RasterLoop(const config::RunConfig& config, const traces::Frame& frame,
                       const geometry::EffectSwitches& effects, SampleBuffers& buffers,
                       RasterStats& stats, std::span<const ShadingLane> lanes,
                       std::span<const ShadingGroup> groups, InFlight* in_flight)
    : c_(config),
      f_(frame),
      buf_(buffers),
      st_(stats),
      lanes_(lanes),
      groups_(groups.begin(), groups.end()),
      viewport_{static_cast<float>(buffers.width), static_cast<float>(buffers.height)},
      effects_(effects),
      lens_(geometry::make_lens_shear(frame.camera.proj_x, frame.camera.proj_y,
                                      frame.camera.lens_radius, frame.camera.focus_distance)),
      t_ref_(static_cast<float>(config.shading.t_ref)),
      tile_size_(static_cast<int>(config.raster.tile_size)),
      order_(config.raster.traversal),
      threads_(std::max(1, kernel::threads())),
      coverage_threads_(std::max(1, threads_ - 1)),
      defer_(lanes.size() == 1 && !lanes[0].mapper->supersample()),
      bin_cols_(config.raster.sort == config::RasterSort::middle
                    ? static_cast<std::uint32_t>(config.cache.unit_tile_px)
                    : 0) {
  for (std::uint32_t di = 0; di < frame.draws.size(); ++di)
    for (std::uint32_t ti = 0; std::size_t{ti} * 3 + 2 < frame.draws[di].indices.size(); ++ti)
      all_triangles_.emplace_back(di, ti);
  if (!binned()) {  // immediate mode: every triangle, once
    band_triangles_.reserve(all_triangles_.size());
    for (std::size_t i = 0; i < all_triangles_.size(); ++i)
      band_triangles_.push_back({static_cast<std::uint32_t>(i), all_triangles_[i].first,
                                 all_triangles_[i].second, true, true});
  }
  // Live at once: the chunk being shaded and the one being set up, each within kChunkTriangles.
  prepared_.resize(std::min(all_triangles_.size(), 2 * kChunkTriangles + 2));
  for (Prepared& p : prepared_) p.shading.resize(groups_.size());
  for (ShadingGroup& g : groups_)
    if (g.stacks && !g.stacks->stacks) g.stacks = nullptr;
  stack_access_.resize(groups_.size());
  stack_helpers_.resize(groups_.size());
  stack_runs_.resize(groups_.size());
  workers_.resize(static_cast<std::size_t>(threads_));
  if (!in_flight) own_in_flight_ = std::make_unique<InFlight>();
  in_flight_ = in_flight ? in_flight : own_in_flight_.get();
  for (auto& c : in_flight_->chunks) {
    c.hits.resize(workers_.size());
    c.group_hits.resize(workers_.size());
  }
  grid_builders_.resize(static_cast<std::size_t>(coverage_threads_));
  for (auto& builders : grid_builders_)
    for (const ShadingGroup& g : groups_) builders.push_back(g.leader->make_grid_builder());
  const auto tile = static_cast<std::size_t>(config.raster.tile_size);
  // Worker::row_slots holds a tile row in 16 bits and a slot of it in 16 (a row has fewer rows
  // than slots): the config's limits (256 px tiles, 64 spp) keep both within them.
  if (tile * buffers.spp > 0x10000)
    throw std::logic_error("RasterLoop: a tile of more than 65536 sample slots per row");
  for (auto& w : workers_) {
    // gather_row's vector stores reach 8 values past the batch's last.
    w.batch.resize(tile * tile * buffers.spp + 8);
    w.row_slots.resize(tile * tile * buffers.spp + 8);
    w.skip_words.resize((tile * buffers.spp + 63) / 64 + 1);
    w.column_of_slot.resize(tile * buffers.spp);
    for (std::size_t slot = 0; slot < w.column_of_slot.size(); ++slot)
      w.column_of_slot[slot] = static_cast<std::uint8_t>(slot / buffers.spp);
    w.columns.resize(tile);
    w.rows.resize(tile);
  }
}

std::uint64_t RasterLoop::working_set_bytes(std::uint64_t samples) {
  return 2 * std::min<std::uint64_t>(samples, kSlotsInFlight) * sizeof(Hit) +
         (2 * kChunkTriangles + 2) * sizeof(Prepared);
}

std::uint64_t RasterLoop::group_bytes(std::uint64_t samples) {
  return 2 * std::min<std::uint64_t>(samples, kSlotsInFlight) * sizeof(GroupHit);
}

std::uint64_t RasterLoop::cell_bytes(std::uint64_t width, std::uint64_t band_rows) {
  return (2 * kChunkTriangles + 2) * (width + band_rows) * sizeof(raster::LensByTime);
}

void RasterLoop::run_band(std::uint32_t band, const std::function<void(double)>& progress) {
  row_begin_ = band_first_row(band);
  row_end_ = std::min(buf_.height, row_begin_ + buf_.band_rows);
  col_begin_ = 0;
  col_end_ = buf_.width;
  if (binned()) {
    if (band == 0) bin_triangles();
    list_band(band);
  }
  if (columns() == 1) {
    running_ = &band_triangles_;
    run_list(progress);
    return;
  }
  // Sort-middle: the band's bins left to right, each with its own triangles.
  for (std::uint32_t col = 0; col < columns(); ++col) {
    col_begin_ = col * bin_cols_;
    col_end_ = std::min(buf_.width, col_begin_ + bin_cols_);
    list_column(col);
    running_ = &column_triangles_;
    run_list([&](double f) {
      if (progress) progress((col + f) / columns());
    });
  }
}

void RasterLoop::run_list(const std::function<void(double)>& progress) {
  next_triangle_ = next_tile_ = prepared_end_ = 0;
  const std::size_t n = running_->size();
  std::array<Chunk, 2>& chunks = in_flight_->chunks;  // plan_chunk and cover_rows reset them
  const auto report = [&](const Chunk& c) {
    if (progress) progress(static_cast<double>(c.triangles_done) / static_cast<double>(n));
  };
  bool pending = false;  // chunks[(k + 1) % 2] is covered and waits for shading
  for (std::size_t k = 0; next_triangle_ < n || pending; ++k) {
    Chunk& current = chunks[k % 2];
    Chunk& previous = chunks[(k + 1) % 2];
    const bool cover = next_triangle_ < n;
    // The chunk sets up triangles [from, prepared_end_).
    const std::size_t from = prepared_end_;
    if (cover) prepared_end_ = std::min(n, next_triangle_ + kChunkTriangles);
    FirstError error;
    // Stages 1 and 2 of `current`, in sequence on this thread.
    const auto cover_here = [&] {
      for (int c = 0; c < coverage_threads_; ++c) error.run([&] { prepare_stride(c, from); });
      error.run([&] { plan_chunk(current); });
      error.run([&] { cover_rows(current, 0); });
    };
    // The quads stage 3 deferred (ShadingMapper::shade_into), shaded by every thread once its
    // stages are done, then their colours written on this one: before the next iteration sets
    // up triangles in the records theirs refer to.
    std::atomic<std::size_t> next_quad{0};
    const auto shade_deferred = [&] {
      if (defer_) error.run([&] { lanes_[0].mapper->shade_deferred(next_quad); });
    };
    const auto apply_deferred = [&] {
      if (defer_) error.run([&] { lanes_[0].mapper->apply_deferred(); });
    };
    if (threads_ == 1) {
      if (cover) cover_here();
      error.rethrow();
      if (cover) {
        shade_chunk(current);
        shade_deferred();
        apply_deferred();
        error.rethrow();
        report(current);
      }
      continue;
    }
    std::barrier barrier(coverage_threads_);
    std::barrier everyone(threads_);
    std::atomic<bool> planned{false};
    const auto on_thread = [&](int t) {
      if (t == 0) {
        if (pending) error.run([&] { shade_chunk(previous); });
        if (cover) {
          planned.wait(false);
          error.run([&] { cover_rows(current, 0); });
        }
      } else if (cover) {
        const int c = t - 1;
        error.run([&] { prepare_stride(c, from); });
        barrier.arrive_and_wait();
        if (c == 0) {
          error.run([&] { plan_chunk(current); });
          planned.store(true);
          planned.notify_all();
        }
        barrier.arrive_and_wait();
        error.run([&] { cover_rows(current, t); });
      }
      everyone.arrive_and_wait();
      shade_deferred();
    };
    if (!kernel::run_on_threads(threads_, on_thread)) {
      // Fewer threads than asked for (a nested run): the same work, in sequence.
      if (pending) error.run([&] { shade_chunk(previous); });
      if (cover) cover_here();
      shade_deferred();
    }
    apply_deferred();
    error.rethrow();
    if (pending) report(previous);
    pending = cover;
  }
}

// Stage 1 on coverage thread c: the chunk's new triangles c, c + C, c + 2C, ...
void RasterLoop::prepare_stride(int c, std::size_t from) {
  for (std::size_t i = from + static_cast<std::size_t>(c); i < prepared_end_;
       i += static_cast<std::size_t>(coverage_threads_)) {
    Prepared& p = prepared(i);
    p.in_band = (*running_)[i];
    prepare(p, grid_builders_[static_cast<std::size_t>(c)]);
  }
}

bool RasterLoop::set_up(Prepared& p) const {
  const auto& draw = f_.draws[p.in_band.draw];
  const auto& vs = draw.vertices;
  const auto& ix = draw.indices;
  const std::size_t first = std::size_t{p.in_band.triangle} * 3;
  const auto& a = vs[ix[first]];
  const auto& b = vs[ix[first + 1]];
  const auto& c = vs[ix[first + 2]];
  p.bounds.reset();
  p.tri = geometry::make_triangle(a.clip_open, b.clip_open, c.clip_open, a.clip_close, b.clip_close,
                                  c.clip_close, lens_, effects_, t_ref_);
  const geometry::Triangle5D& tri = p.tri;
  const float near = f_.camera.near;
  bool all_behind = true;
  for (int i = 0; i < 3; ++i)
    all_behind = all_behind && !(tri.open[static_cast<std::size_t>(i)].w > near) &&
                 !(tri.close[static_cast<std::size_t>(i)].w > near);
  if (all_behind) {
    p.cull = Cull::near;
    return false;
  }
  if (tri.open[0] == tri.open[1] && tri.open[1] == tri.open[2] && tri.close[0] == tri.close[1] &&
      tri.close[1] == tri.close[2]) {
    p.cull = Cull::degenerate;
    return false;
  }
  p.bounds.emplace(tri, near, viewport_, c_.raster.edge_bounds);
  if (p.bounds->pixels().empty()) {
    p.cull = Cull::offscreen;
    return false;
  }
  p.cull = Cull::none;
  return true;
}

namespace {
// Finding a triangle's cells costs about as much as a hundred sample tests with their gathering
// (measured on citadel, where a test the cells spare saved 11 ns), so a triangle gets them only
// if they are expected to spare it more tests than this.
constexpr float kCellsWorthTests = 256.0f;
}  // namespace

// The tests a triangle's cells are expected to spare beside its pixels' time and lens masks.
float RasterLoop::culled_by_cells(const raster::TriangleBounds& b) const {
  const raster::PixelRect& r = b.pixels();
  const float samples = static_cast<float>(r.x1 - r.x0) * static_cast<float>(r.y1 - r.y0) *
                        static_cast<float>(buf_.spp);
  if (samples < kCellsWorthTests) return 0.0f;  // fewer samples than that in all: not worth it
  const raster::TriangleBounds::CellShares shares = b.cell_shares();
  return samples * (shares.separable - shares.cells);
}

// Culling, bounds, the coverage tester, the tiles of one triangle in the band and its shading
// space and grid (with `grids`, this thread's builder).
void RasterLoop::prepare(Prepared& p,
                         std::span<const std::unique_ptr<shading::GridBuilder>> grids) const {
  p.tester.reset();
  p.tiles.clear();
  if (!set_up(p)) return;
  p.tester.emplace(p.tri, f_.camera.near, c_.raster.backface_cull);
  for (std::size_t g = 0; g < groups_.size(); ++g)
    groups_[g].leader->set_up_shading(p.tri, p.in_band.draw, p.in_band.triangle, f_.camera.near,
                                      grids[g].get(), p.shading[g]);
  raster::tiles_in_order(p.bounds->pixels(), tile_size_, order_, p.tiles);
  // A tile lies in one band and one bin: bin_rows and unit_tile_px are multiples of its size.
  if (binned())
    std::erase_if(p.tiles, [&](const raster::Tile& t) {
      return t.y0 < static_cast<int>(row_begin_) || t.y0 >= static_cast<int>(row_end_) ||
             t.x0 < static_cast<int>(col_begin_) || t.x0 >= static_cast<int>(col_end_);
    });
  p.cell_columns.clear();
  p.cell_rows.clear();
  if (p.bounds->finite() && p.tri.moves && p.tri.defocused &&
      culled_by_cells(*p.bounds) >= kCellsWorthTests) {
    const raster::TimeLensBounds cells(p.tri, viewport_);
    if (!cells.valid()) return;
    // The pixels of the bounds in the band (bin).
    const raster::PixelRect& r = p.bounds->pixels();
    p.cells_x0 = std::max(r.x0, static_cast<int>(col_begin_));
    p.cells_y0 = std::max(r.y0, static_cast<int>(row_begin_));
    const int x1 = std::max(p.cells_x0, std::min(r.x1, static_cast<int>(col_end_)));
    const int y1 = std::max(p.cells_y0, std::min(r.y1, static_cast<int>(row_end_)));
    p.cell_columns.resize(static_cast<std::size_t>(x1 - p.cells_x0));
    p.cell_rows.resize(static_cast<std::size_t>(y1 - p.cells_y0));
    cells.columns(p.cells_x0, x1, p.cell_columns.data());
    cells.rows(p.cells_y0, y1, p.cell_rows.data());
  }
}

void RasterLoop::bin_triangles() {
  static_assert(kBytesPerTriangle >=
                sizeof(all_triangles_[0]) + 3 * sizeof(std::uint32_t) + 2 * sizeof(BandTriangle));
  static_assert(kBytesPerTriangleMiddle >=
                kBytesPerTriangle + 2 * sizeof(std::uint32_t) + sizeof(BandTriangle));
  const std::size_t n = all_triangles_.size();
  const std::uint32_t band_rows = buf_.band_rows;
  first_band_.assign(n, 0);
  last_band_.assign(n, 0);
  if (columns() > 1) {
    first_col_.assign(n, 0);
    last_col_.assign(n, 0);
  }
  // Each triangle writes only its own entries: the same bands for any thread count.
  kernel::parallel_for(n, [&](std::size_t i) {
    Prepared p;
    p.in_band.draw = all_triangles_[i].first;
    p.in_band.triangle = all_triangles_[i].second;
    if (!set_up(p)) return;  // culled: listed in band 0, where its culling is counted
    const raster::PixelRect& r = p.bounds->pixels();
    first_band_[i] = static_cast<std::uint32_t>(r.y0) / band_rows;
    last_band_[i] = static_cast<std::uint32_t>(r.y1 - 1) / band_rows;
    if (columns() > 1) {
      first_col_[i] = static_cast<std::uint32_t>(r.x0) / bin_cols_;
      last_col_[i] = static_cast<std::uint32_t>(r.x1 - 1) / bin_cols_;
    }
  });
  // A stable counting sort by first band: each band's newcomers in draw order.
  band_starts_.assign(std::size_t{bands()} + 2, 0);
  for (std::size_t i = 0; i < n; ++i) ++band_starts_[first_band_[i] + 2];
  for (std::size_t b = 2; b < band_starts_.size(); ++b) band_starts_[b] += band_starts_[b - 1];
  by_first_band_.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    by_first_band_[band_starts_[first_band_[i] + 1]++] = static_cast<std::uint32_t>(i);
  band_starts_.pop_back();  // band b's newcomers now start at band_starts_[b]
  band_triangles_.clear();
}

// The band's triangles in draw order: the previous band's that reach it, merged with those
// that start in it.
void RasterLoop::list_band(std::uint32_t band) {
  std::vector<BandTriangle> next;
  next.reserve(band_triangles_.size() + (band_starts_[band + 1] - band_starts_[band]));
  const auto entry = [&](std::uint32_t i) {
    return BandTriangle{i, all_triangles_[i].first, all_triangles_[i].second,
                        first_band_[i] == band, last_band_[i] == band};
  };
  auto old = band_triangles_.begin();
  const auto skip_finished = [&] {
    while (old != band_triangles_.end() && last_band_[old->index] < band) ++old;
  };
  skip_finished();
  for (std::uint32_t k = band_starts_[band]; k < band_starts_[band + 1]; ++k) {
    const std::uint32_t i = by_first_band_[k];
    for (; old != band_triangles_.end() && old->index < i; ++old, skip_finished())
      next.push_back(entry(old->index));
    next.push_back(entry(i));
  }
  for (; old != band_triangles_.end(); ++old, skip_finished()) next.push_back(entry(old->index));
  band_triangles_.swap(next);
}

// Sort-middle: the band's triangles whose bounds reach column `column` of bins, in draw order;
// the bin is a triangle's first (last) when the band is and the column is its first (last).
void RasterLoop::list_column(std::uint32_t column) {
  column_triangles_.clear();
  for (const BandTriangle& t : band_triangles_)
    if (first_col_[t.index] <= column && column <= last_col_[t.index])
      column_triangles_.push_back({t.index, t.draw, t.triangle,
                                   t.first && first_col_[t.index] == column,
                                   t.last && last_col_[t.index] == column});
}

// The chunk's segments: from where the last chunk stopped, the set-up triangles' tiles in order,
// up to kSlotsInFlight sample slots; and its tiles grouped by tile row for stage 2.
void RasterLoop::plan_chunk(Chunk& chunk) {
  chunk.segments.clear();
  const std::size_t slots_per_tile =
      static_cast<std::size_t>(tile_size_) * static_cast<std::size_t>(tile_size_) * buf_.spp;
  std::size_t slots = 0, tiles_in_chunk = 0;
  while (next_triangle_ < prepared_end_) {
    const std::size_t tiles = prepared(next_triangle_).tiles.size();
    // At least one tile per chunk, however large a tile is.
    const std::size_t room = slots >= kSlotsInFlight ? 0
                             : slots == 0
                                 ? std::max<std::size_t>(1, kSlotsInFlight / slots_per_tile)
                                 : (kSlotsInFlight - slots) / slots_per_tile;
    if (tiles > next_tile_ && room == 0) break;
    const std::size_t end = std::min(tiles, next_tile_ + room);
    chunk.segments.push_back({next_triangle_, next_tile_, end, tiles_in_chunk});
    slots += (end - next_tile_) * slots_per_tile;
    tiles_in_chunk += end - next_tile_;
    if (end < tiles) {
      next_tile_ = end;
      break;
    }
    ++next_triangle_;
    next_tile_ = 0;
  }
  chunk.triangles_done = next_triangle_;
  chunk.results.resize(tiles_in_chunk);
  // A counting sort of the tiles by row, stable: each row keeps the chunk's order.
  const std::size_t rows = (buf_.height + static_cast<std::size_t>(tile_size_) - 1) /
                           static_cast<std::size_t>(tile_size_);
  chunk.row_begin.assign(rows + 2, 0);
  for (const Segment& seg : chunk.segments) {
    const Prepared& p = prepared(seg.triangle);
    for (std::size_t k = seg.tile_begin; k < seg.tile_end; ++k)
      ++chunk.row_begin[static_cast<std::size_t>(p.tiles[k].y0 / tile_size_) + 2];
  }
  for (std::size_t r = 2; r < rows + 2; ++r) chunk.row_begin[r] += chunk.row_begin[r - 1];
  chunk.row_tiles.resize(tiles_in_chunk);
  for (std::size_t si = 0; si < chunk.segments.size(); ++si) {
    const Segment& seg = chunk.segments[si];
    const Prepared& p = prepared(seg.triangle);
    for (std::size_t k = seg.tile_begin; k < seg.tile_end; ++k) {
      auto& at = chunk.row_begin[static_cast<std::size_t>(p.tiles[k].y0 / tile_size_) + 1];
      chunk.row_tiles[at++] = {static_cast<std::uint32_t>(si), static_cast<std::uint32_t>(k)};
    }
  }
  chunk.row_begin.pop_back();  // now row r's tiles start at row_begin[r]
  chunk.next_row.store(0);
}

// Stage 2 on any thread: claims rows of tiles until none is left, and covers each row's tiles
// in order.
void RasterLoop::cover_rows(Chunk& chunk, int thread) {
  Worker& w = workers_[static_cast<std::size_t>(thread)];
  std::vector<Hit>& hits = chunk.hits[static_cast<std::size_t>(thread)];
  std::vector<GroupHit>& group_hits = chunk.group_hits[static_cast<std::size_t>(thread)];
  hits.clear();
  group_hits.clear();
  const std::size_t rows = chunk.row_begin.size() - 1;
  for (std::size_t r = chunk.next_row.fetch_add(1); r < rows; r = chunk.next_row.fetch_add(1))
    for (std::size_t i = chunk.row_begin[r]; i < chunk.row_begin[r + 1]; ++i) {
      const RowTile& rt = chunk.row_tiles[i];
      const Segment& seg = chunk.segments[rt.segment];
      const Prepared& p = prepared(seg.triangle);
      TileResult& result = chunk.results[seg.result_begin + (rt.tile - seg.tile_begin)];
      result = cover_tile(p, p.tiles[rt.tile], w, hits, group_hits);
      result.thread = static_cast<std::uint32_t>(thread);
    }
}

RasterLoop::TileResult RasterLoop::cover_tile(const Prepared& p, const raster::Tile& tile,
                                              Worker& w, std::vector<Hit>& hits,
                                              std::vector<GroupHit>& group_hits) {
  const std::uint32_t tested = gather_tile(tile, tile_masks(p, tile, w), w);
  const auto m = static_cast<std::uint32_t>(w.batch.size);
  const raster::SampleBatch& batch = w.batch;
  p.tester->test_batch(w.batch);
  // Counted in locals: the stores to the buffers may alias members, which the compiler would
  // then update in memory on every sample.
  std::uint32_t covered = 0, backfacing = 0, depth_failed = 0;
  float* const depth_buffer = buf_.depth.data();
  float* const counts = buf_.counts.data();
  const ShadingMapper& mapper = *groups_[0].leader;
  const bool supersample = mapper.supersample();
  const std::size_t hit_begin = hits.size();
  const auto x0 = static_cast<std::uint32_t>(tile.x0), y0 = static_cast<std::uint32_t>(tile.y0);
  for (std::size_t j = 0; j < m; ++j) backfacing += batch.back_facing[j];
  // Most tested samples are not covered: eight flags at a time are skipped in one test (the
  // batch holds whole groups, test_batch's lanes past m included, which only cost a look).
  static_assert(sizeof(batch.covered[0]) == 4);
  for (std::size_t group = 0; group < m; group += 8) {
    std::array<std::uint64_t, 4> flags;
    std::memcpy(flags.data(), &batch.covered[group], sizeof(flags));
    if ((flags[0] | flags[1] | flags[2] | flags[3]) == 0) continue;
    for (std::size_t j = group; j < std::min<std::size_t>(group + 8, m); ++j) {
      if (!batch.covered[j]) continue;
      const std::uint32_t slot = w.row_slots[j] & 0xFFFFu;
      const std::uint32_t px = x0 + w.column_of_slot[slot];
      const std::uint32_t py = y0 + (w.row_slots[j] >> 16);
      const std::size_t sample = buf_.first_sample(x0, py) + slot;
      ++covered;
      counts[buf_.pixel_index(px, py)] += 1.0f;
      const float depth = batch.depth[j];
      if (!(depth < depth_buffer[sample])) {
        ++depth_failed;
        continue;
      }
      depth_buffer[sample] = depth;
      Hit& hit = hits.emplace_back(
          Hit{sample, px, py, batch.b0[j], batch.b1[j], batch.b2[j], depth, {}, {}});
      if (supersample) {
        hit.colour = mapper.supersampled_colour(p.shading[0], p.in_band.draw, p.in_band.triangle,
                                                sample_hit_of(hit));
      } else {
        hit.lookup = mapper.lookup_of(
            p.shading[0], p.in_band.draw, p.in_band.triangle, sample_hit_of(hit), px, py,
            {static_cast<float>(px) + buf_.sx[sample], static_cast<float>(py) + buf_.sy[sample]});
      }
    }
  }
  // The other groups' lookups (or colours) of the same hits, in a loop of their own: in the one
  // above they cost every tested sample a register.
  for (std::size_t h = hit_begin; groups_.size() > 1 && h < hits.size(); ++h) {
    const Hit& hit = hits[h];
    for (std::size_t g = 1; g < groups_.size(); ++g) {
      const ShadingMapper& leader = *groups_[g].leader;
      GroupHit& more = group_hits.emplace_back();
      if (leader.supersample())
        more.colour = leader.supersampled_colour(p.shading[g], p.in_band.draw, p.in_band.triangle,
                                                 sample_hit_of(hit));
      else
        more.lookup = leader.lookup_of(p.shading[g], p.in_band.draw, p.in_band.triangle,
                                       sample_hit_of(hit), hit.px, hit.py,
                                       {static_cast<float>(hit.px) + buf_.sx[hit.sample],
                                        static_cast<float>(hit.py) + buf_.sy[hit.sample]});
    }
  }
  const std::uint32_t slots = static_cast<std::uint32_t>(tile.x1 - tile.x0) *
                              static_cast<std::uint32_t>(tile.y1 - tile.y0) * buf_.spp;
  TileResult result{};
  result.hit_begin = hit_begin;
  result.sample_tests = tested;
  result.skipped = slots - tested;
  result.covered = covered;
  result.backfacing = backfacing;
  result.depth_failed = depth_failed;
  result.depth_passed = static_cast<std::uint32_t>(hits.size() - hit_begin);
  result.host_tests = m;
  return result;
}

// The lens masks as bits u + kLensBins·v (SampleBins::uv): a sample is kept iff both its lens
// bins are, in one shift.
static_assert(raster::kLensBins == 8, "a lens mask holds one byte per v bin");
namespace {
std::uint64_t lens_bits(std::uint32_t u_mask, std::uint32_t v_mask) {
  const std::uint64_t u_bytes = std::uint64_t{u_mask & 0xFFu} * 0x0101010101010101u;
  std::uint64_t v_bytes = 0;
  for (int v = 0; v < raster::kLensBins; ++v)
    if ((v_mask >> v) & 1u) v_bytes |= std::uint64_t{0xFF} << (raster::kLensBins * v);
  return u_bytes & v_bytes;
}

// Bit for bit: a variant's colour against the main run's (ColourWork).
bool same_bits(const glm::vec4 a, const glm::vec4 b) {
  for (int i = 0; i < 4; ++i)
    if (std::bit_cast<std::uint32_t>(a[i]) != std::bit_cast<std::uint32_t>(b[i])) return false;
  return true;
}

// Per time bin, `lens` where `time` keeps the bin, else nothing: separable masks as a table.
raster::LensByTime by_time(std::uint32_t time, std::uint32_t lens) {
  static_assert(raster::kTimeBins == 16);
  raster::LensByTime m;
#if defined(__SSE2__)
  // Byte k holds time's byte k / 8; it is kept iff its bit k % 8 is set.
  const __m128i bit = _mm_set1_epi64x(0x8040201008040201);
  const std::uint64_t low = std::uint64_t{time & 0xFFu} * 0x0101010101010101u;
  const std::uint64_t high = std::uint64_t{(time >> 8) & 0xFFu} * 0x0101010101010101u;
  const __m128i spread = _mm_set_epi64x(static_cast<long long>(high), static_cast<long long>(low));
  const __m128i kept = _mm_cmpeq_epi8(_mm_and_si128(spread, bit), bit);
  const __m128i bytes = _mm_and_si128(kept, _mm_set1_epi8(static_cast<char>(lens & 0xFFu)));
  std::memcpy(m.data(), &bytes, sizeof(bytes));
#else
  for (std::size_t k = 0; k < m.size(); ++k)
    m[k] = static_cast<std::uint8_t>((time >> k) & 1u ? lens & 0xFFu : 0u);
#endif
  return m;
}
}  // namespace

// The modelled per-tile intervals (raster.tile_bounds) and edge planes (raster.edge_bounds)
// and, for a triangle with motion or defocus and finite bounds, the host's per-pixel ones: the
// same boxes against each pixel instead of the whole tile, or with both motion and defocus its
// cells (TimeLensBounds), which keep each time bin's lens bins apart. A pixel's masks only drop
// tests whose outcome is known: the sample cannot be covered.
RasterLoop::TileMasks RasterLoop::tile_masks(const Prepared& p, const raster::Tile& tile,
                                             Worker& w) const {
  const raster::TriangleBounds& b = *p.bounds;
  TileMasks masks;
  const float tx0 = static_cast<float>(tile.x0), ty0 = static_cast<float>(tile.y0);
  const float tx1 = static_cast<float>(tile.x1), ty1 = static_cast<float>(tile.y1);
  if (c_.raster.tile_bounds) {
    masks.tile = {b.time_mask(tx0, ty0, tx1, ty1),
                  lens_bits(b.lens_u_mask(tx0, tx1), b.lens_v_mask(ty0, ty1))};
  }
  masks.tile.time &= b.edge_time_mask(tx0, ty0, tx1, ty1);  // all bits without edge_bounds
  masks.per_pixel = b.finite() && (p.tri.moves || p.tri.defocused);
  if (!masks.per_pixel) return masks;
  if (!p.cell_columns.empty()) {  // the triangle's cells, found once for all its tiles
    masks.columns = &p.cell_columns[static_cast<std::size_t>(tile.x0 - p.cells_x0)];
    masks.rows = &p.cell_rows[static_cast<std::size_t>(tile.y0 - p.cells_y0)];
    return masks;
  }
  for (int x = tile.x0; x < tile.x1; ++x) {
    const float x0 = static_cast<float>(x), x1 = static_cast<float>(x + 1);
    w.columns[static_cast<std::size_t>(x - tile.x0)] =
        by_time(b.time_mask_x(x0, x1), b.lens_u_mask(x0, x1));
  }
  for (int y = tile.y0; y < tile.y1; ++y) {
    const float y0 = static_cast<float>(y), y1 = static_cast<float>(y + 1);
    w.rows[static_cast<std::size_t>(y - tile.y0)] =
        by_time(b.time_mask_y(y0, y1), b.lens_v_mask(y0, y1));
  }
  masks.columns = w.columns.data();
  masks.rows = w.rows.data();
  return masks;
}

// Stage 3, on the calling thread: the chunk's segments in order, as a serial loop would.
void RasterLoop::shade_chunk(const Chunk& chunk) {
  for (const Segment& seg : chunk.segments) {
    const Prepared& p = prepared(seg.triangle);
    if (seg.tile_begin == 0) {
      if (p.in_band.first) st_.triangles.add(1);
      TriangleWork work{p.in_band.draw, p.in_band.triangle, true, 0, 0};
      if (p.cull != Cull::none) {
        (p.cull == Cull::near         ? st_.culled_near
         : p.cull == Cull::degenerate ? st_.culled_degenerate
                                      : st_.culled_offscreen)
            .add(1);
        for (const ShadingLane& lane : lanes_)
          if (lane.observer) lane.observer->triangle(work);
        continue;
      }
      for (const ShadingLane& lane : lanes_) {
        const std::uint64_t setup_ops =
            lane.mapper->begin_triangle(p.in_band.draw, p.in_band.triangle, p.shading[lane.group],
                                        {p.in_band.index, p.in_band.first, p.in_band.last});
        if (lane.observer) {
          work.culled = false;
          work.aas_setup_ops = setup_ops;
          work.tiles = static_cast<std::uint32_t>(p.tiles.size());
          lane.observer->triangle(work);
        }
      }
    }
    const geometry::TestPath path = p.tri.path();
    stats::Counter& path_tests = path == geometry::TestPath::static2d    ? st_.tests_2d
                                 : path == geometry::TestPath::time_only ? st_.tests_time
                                 : path == geometry::TestPath::lens_only ? st_.tests_lens
                                                                         : st_.tests_5d;
    for (std::size_t k = seg.tile_begin; k < seg.tile_end; ++k) {
      const raster::Tile& tile = p.tiles[k];
      const TileResult& r = chunk.results[seg.result_begin + (k - seg.tile_begin)];
      const std::vector<Hit>& hits = chunk.hits[r.thread];
      st_.tiles.add(1);
      // Lane by lane: each mapper sees the tile's hits in the walk's order, each hit's lookup
      // found in stage 2 for all lanes of its group; a leader's colours are its group's (group
      // 0's the frame's), a cache variant's differ only where it says so (ColourWork).
      if (groups_.size() == 1 && lanes_[0].mapper->supersample()) {
        for (std::size_t h = r.hit_begin; h < r.hit_begin + r.depth_passed; ++h) {
          const Hit& hit = hits[h];
          lanes_[0].mapper->count_supersampled(buf_.pixel_index(hit.px, hit.py), *lanes_[0].heat);
          buf_.colour[hit.sample] = hit.colour;
        }
      } else if (defer_) {
        for (std::size_t h = r.hit_begin; h < r.hit_begin + r.depth_passed; ++h) {
          const Hit& hit = hits[h];
          lanes_[0].mapper->shade_into(hit.lookup, sample_hit_of(hit),
                                       buf_.pixel_index(hit.px, hit.py), *lanes_[0].heat,
                                       buf_.colour[hit.sample]);
        }
      } else {
        shade_lanes(hits, chunk.group_hits[r.thread], r);
      }
      st_.samples_skipped.add(r.skipped);
      st_.sample_tests.add(r.sample_tests);
      st_.host_sample_tests.add(r.host_tests);
      path_tests.add(r.sample_tests);
      st_.samples_backfacing.add(r.backfacing);
      st_.samples_covered.add(r.covered);
      st_.depth_failed.add(r.depth_failed);
      st_.depth_passed.add(r.depth_passed);
      for (const ShadingLane& lane : lanes_) {
        lane.mapper->count_lookups(r.depth_passed);
        if (lane.observer)
          lane.observer->tile({lane.mapper->unit_of(static_cast<std::uint32_t>(tile.x0),
                                                    static_cast<std::uint32_t>(tile.y0)),
                               tile.x0, tile.y0, tile.x1, tile.y1, r.sample_tests, r.covered,
                               r.depth_passed});
      }
    }
    if (seg.tile_end == p.tiles.size())
      for (const ShadingLane& lane : lanes_) lane.mapper->end_triangle();
  }
}

// Stage 3's lanes for one tile's hits, when there is more than one or the one is not deferred.
void RasterLoop::shade_lanes(const std::vector<Hit>& hits, const std::vector<GroupHit>& group_hits,
                             const TileResult& r) {
  const std::size_t more = groups_.size() - 1;  // group hits per hit
  const auto group_hit = [&](std::size_t h, std::uint32_t g) -> const GroupHit& {
    return group_hits[h * more + g - 1];
  };
  const auto lookup_of = [&](std::size_t h, std::uint32_t g) -> const ShadingMapper::Lookup& {
    return g == 0 ? hits[h].lookup : group_hit(h, g).lookup;
  };
  for (std::uint32_t g = 0; g < groups_.size(); ++g) {
    CarriedStacks* const stacks = groups_[g].stacks;
    if (!stacks) continue;
    // Once for every stacked lane of the group.
    std::vector<cache::LruStack::Access>& access = stack_access_[g];
    std::vector<UnitRun>& runs = stack_runs_[g];
    access.clear();
    runs.clear();
    for (std::size_t h = r.hit_begin; h < r.hit_begin + r.depth_passed; ++h) {
      const ShadingMapper::Lookup& lookup = lookup_of(h, g);
      cache::QuadKey key = lookup.key;
      key.draw += stacks->draw_base;
      if (runs.empty() || runs.back().unit != lookup.unit)
        runs.push_back({static_cast<std::uint32_t>(access.size()), lookup.unit});
      access.push_back(stacks->stacks->access(lookup.unit, key));
    }
    stack_helpers_[g].assign(r.depth_passed, ShadingMapper::kHelpersUnknown);
  }
  for (const ShadingLane& lane : lanes_) {
    const std::uint32_t g = lane.group;
    glm::vec4* const colours = groups_[g].colour->data();
    if (lane.mapper->supersample()) {  // a leader: supersampling has no cache to vary
      for (std::size_t h = r.hit_begin; h < r.hit_begin + r.depth_passed; ++h) {
        const Hit& hit = hits[h];
        lane.mapper->count_supersampled(buf_.pixel_index(hit.px, hit.py), *lane.heat);
        colours[hit.sample] = g == 0 ? hit.colour : group_hit(h, g).colour;
      }
      continue;
    }
    const bool compare = lane.overrides && lane.mapper->shades_colour();
    const bool stacked = lane.mapper->stacked();
    if (lane.mapper->counts_only()) {
      // The observer is told each run of one unit's lookups (a tile's are all one unit's). A hit
      // costs a look at its stack level; only a miss counts more. In locals, as the counting's
      // stores could otherwise alias them and have them reloaded at every lookup.
      ShadingMapper& mapper = *lane.mapper;
      const std::uint32_t level = mapper.stack_level();
      const cache::LruStack::Access* const access = stack_access_[g].data();
      std::uint8_t* const helpers = stack_helpers_[g].data();
      std::vector<float>& heat = *lane.heat;
      const std::vector<UnitRun>& runs = stack_runs_[g];
      for (std::size_t k = 0; k < runs.size(); ++k) {
        const std::size_t begin = runs[k].begin;
        const std::size_t end = k + 1 < runs.size() ? runs[k + 1].begin : r.depth_passed;
        std::uint64_t misses = 0;
        for (std::size_t i = begin; i < end; ++i) {
          if (cache::LruStack::hit(access[i], level)) continue;
          const std::size_t h = r.hit_begin + i;
          misses +=
              mapper.count_stacked(lookup_of(h, g), access[i],
                                   buf_.pixel_index(hits[h].px, hits[h].py), heat, helpers[i]);
        }
        mapper.count_observed(runs[k].unit, end - begin, misses);
      }
      // Its colours are its leader's again; only erased here, so an empty list stays empty.
      if (!lane.overrides->empty())
        for (std::size_t h = r.hit_begin; h < r.hit_begin + r.depth_passed; ++h)
          lane.overrides->erase(hits[h].sample);
      continue;
    }
    for (std::size_t h = r.hit_begin; h < r.hit_begin + r.depth_passed; ++h) {
      const Hit& hit = hits[h];
      const glm::vec4 colour =
          lane.mapper->shade(lookup_of(h, g), sample_hit_of(hit), buf_.pixel_index(hit.px, hit.py),
                             *lane.heat, stacked ? &stack_access_[g][h - r.hit_begin] : nullptr);
      if (!lane.overrides) {
        colours[hit.sample] = colour;
      } else if (compare && !same_bits(colour, colours[hit.sample])) {
        lane.overrides->set(hit.sample, colour);
      } else {
        lane.overrides->erase(hit.sample);
      }
    }
  }
}

// Counts the tile's samples that pass the modelled skip test and puts those that also pass the
// host's per-pixel one into the worker's batch, in the order of the walk (pixels row by row,
// samples in order). Out of line so that its few values stay in registers (inlined, the masks
// were reloaded from the stack per sample).
[[gnu::noinline]] std::uint32_t RasterLoop::gather_tile(const raster::Tile& tile,
                                                        const TileMasks& masks, Worker& w) const {
  const SampleBins* const bins = buf_.bins.data();
  const BatchColumns batch{w.batch.x.data(), w.batch.y.data(), w.batch.u.data(),
                           w.batch.v.data(), w.batch.t.data(), w.row_slots.data()};
  const std::uint32_t spp = buf_.spp;
  std::uint64_t* const words = w.skip_words.data();
  const auto x0 = static_cast<std::uint32_t>(tile.x0);
  const std::size_t slots = static_cast<std::size_t>(tile.x1 - tile.x0) * spp;
  std::size_t m = 0;
  std::uint32_t modelled = 0;
  for (int py = tile.y0; py < tile.y1; ++py) {
    // The tile row's samples are consecutive: one skip test for all of them, whose kept ones
    // then join the batch.
    const auto y = static_cast<std::uint32_t>(py);
    const std::size_t first = buf_.first_sample(x0, y);
    const PixelMasks pixel_masks{masks.columns, masks.rows + (py - tile.y0)};
    modelled += skip_test(bins + first, slots, spp, masks.tile,
                          masks.per_pixel ? &pixel_masks : nullptr, words);
    const RowSamples row{buf_.sx.data() + first,
                         buf_.sy.data() + first,
                         buf_.u.data() + first,
                         buf_.v.data() + first,
                         buf_.t.data() + first,
                         slots,
                         spp,
                         x0,
                         y,
                         viewport_.width,
                         viewport_.height};
    m = gather_row(row, words, static_cast<std::uint32_t>(py - tile.y0) << 16, batch, m);
  }
  w.batch.size = m;
  return modelled;
}

}  // namespace blursim::pipeline
