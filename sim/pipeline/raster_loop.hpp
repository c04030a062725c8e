// The raster side of the functional pipeline (MODEL.md §3): per triangle, culling, conservative
// bounds and the tiles in traversal order; per tile, the samples the per-tile time and lens
// intervals cannot rule out, tested together (the 5D coverage test), then the early depth test;
// then, in the order of the walk, the shading mapper for each sample that passed, as the
// memoization cache must see them.
//
// The frame's triangles are handled in chunks that flow through four stages (MODEL.md §3):
//   1. setup of the chunk's triangles, in parallel (each writes only its own record), their
//      shading space and grid included (ShadingMapper::set_up_shading);
//   2. coverage and depth of the chunk's tiles, in parallel by tile rows: a thread claims a
//      screen row of tiles and walks its tiles in the chunk's order, so every sample sees its
//      depth tests in triangle order whichever thread takes the row; and, for each sample that
//      passes, where its lookup goes (ShadingMapper::lookup_of, a function of the triangle);
//   3. on the calling thread, the chunk's triangles and tiles in order: statistics, the observer,
//      and the lookups of the samples that passed, exactly as a serial loop would; with one
//      shading lane (no variants) the quads that miss are only listed, with the samples that
//      wait for them (ShadingMapper::shade_into);
//   4. on every thread, the listed quads' shading, each a function of its key; then, on the
//      calling thread, every sample's colour in the order of stage 3.
// With T > 1 threads, the calling thread runs stage 3 of chunk k while the other T − 1 set up and
// cover chunk k + 1 (stages 1 and 2 write depth and counts, stage 3 heat, stage 4 colour), then
// claims rows of chunk k + 1 too; then all shade chunk k's quads. So every statistic, image and
// cache trace is identical for any thread count.
//
// Binned rendering (raster.bin_rows > 0) runs this band by band of full-width rows: a binning
// pass sets up every triangle once to find the bands its bounds reach, then each band sees those
// triangles in draw order, each set up again and walking only its tiles in the band (a binned GPU
// sets a triangle up again per bin). Each triangle is counted once (raster.triangles, culling,
// its grid's setup, shading.unique_quads) however many bands it reaches.
#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <unordered_map>
#include <utility>
#include <vector>

#include <glm/vec4.hpp>

#include "models/geometry/triangle5d.hpp"
#include "models/raster/bounds.hpp"
#include "models/raster/coverage.hpp"
#include "models/raster/time_lens_bounds.hpp"
#include "models/raster/traversal.hpp"
#include "sim/config/run_config.hpp"
#include "sim/kernel/stats.hpp"
#include "sim/pipeline/sample_buffers.hpp"
#include "sim/pipeline/shading_mapper.hpp"
#include "sim/pipeline/skip_test.hpp"
#include "sim/pipeline/work_observer.hpp"
#include "traces/format/trace.hpp"

namespace blursim::pipeline {

// raster.* and depth.* (MODEL.md §8).
struct RasterStats {
  explicit RasterStats(stats::Registry& r);
  void finish();  // raster.ste

  stats::Counter& triangles;
  stats::Counter& culled_near;
  stats::Counter& culled_offscreen;
  stats::Counter& culled_degenerate;
  stats::Counter& tiles;
  stats::Counter& sample_tests;
  stats::Counter& samples_skipped;
  stats::Counter& samples_covered;
  stats::Counter& samples_backfacing;
  stats::Counter& tests_2d;
  stats::Counter& tests_time;
  stats::Counter& tests_lens;
  stats::Counter& tests_5d;
  stats::Value& ste;

  stats::Counter& depth_passed;
  stats::Counter& depth_failed;

  // What the simulator itself ran (MODEL.md §3, host culling): no result depends on these.
  stats::Counter& host_sample_tests;
  stats::Value& host_ste;
};

// The samples whose final colour in a cache variant differs from its leader's (ColourWork),
// by sample index: a later triangle that shades a sample alike in both removes its entry. Keys
// are unique, so applying them in any order gives the same colours. A bit per sample index up to
// the largest listed says which are listed, so that the many samples a variant shades alike
// after its first difference cost no hash lookup each.
class ColourOverrides {
 public:
  void set(std::size_t sample, glm::vec4 colour) {
    if (sample >= listed_.size()) listed_.resize(std::max(2 * listed_.size(), sample + 1), false);
    listed_[sample] = true;
    colours_[sample] = colour;
  }
  void erase(std::size_t sample) {
    if (sample >= listed_.size() || !listed_[sample]) return;
    listed_[sample] = false;
    colours_.erase(sample);
  }
  bool empty() const { return colours_.empty(); }
  void clear() {
    for (const auto& entry : colours_) listed_[entry.first] = false;
    colours_.clear();
  }
  auto begin() const { return colours_.begin(); }
  auto end() const { return colours_.end(); }

 private:
  std::unordered_map<std::size_t, glm::vec4> colours_;
  std::vector<bool> listed_;
};

// The lanes that shade alike (config::same_shading): the first of them, the leader, finds each
// triangle's shading space and grid and each sample's lookup (or, in supersample mode, colour)
// for all of them, and shades every colour into `colour`, per held sample (group 0's are the
// frame's, SampleBuffers::colour); the others are its cache variants. `stacks` holds the caches
// of its stacked lanes (ShadingMapper::stacked), if any: the loop looks every lookup of the
// group up in them once, before those lanes shade it.
struct ShadingGroup {
  ShadingMapper* leader = nullptr;
  kernel::FrameVector<glm::vec4>* colour = nullptr;
  CarriedStacks* stacks = nullptr;
};

// Where stage 3 sends the samples that passed the depth test: a shading mapper, the observer of
// its work (or null), the heat map it counts into and its shading group. A group's first lane is
// its leader; any other lane of it is a cache variant (functional_pipeline.hpp) that sees the same
// lookups in the same order with caches of its own, and lists in `overrides` the samples whose
// colour it shaded otherwise than the leader.
struct ShadingLane {
  ShadingMapper* mapper = nullptr;
  WorkObserver* observer = nullptr;
  std::vector<float>* heat = nullptr;
  ColourOverrides* overrides = nullptr;  // null for a leader
  std::uint32_t group = 0;
};

class RasterLoop {
 public:
  struct InFlight;  // the chunks in flight (below)

  // `lanes` holds one lane at least, the first being group 0's leader; `groups` one group at
  // least, each led by its first lane. The loop refers to `lanes`, so it must outlive the loop.
  // `in_flight`: the chunks to reuse (null: the loop's own).
  RasterLoop(const config::RunConfig& config, const traces::Frame& frame,
             const geometry::EffectSwitches& effects, SampleBuffers& buffers, RasterStats& stats,
             std::span<const ShadingLane> lanes, std::span<const ShadingGroup> groups,
             InFlight* in_flight = nullptr);

  // The bands of buffers.band_rows rows the frame is rendered in: one in immediate mode.
  std::uint32_t bands() const { return (buf_.height + buf_.band_rows - 1) / buf_.band_rows; }
  // The bins of a band, side by side: sort-middle's squares (raster.sort: middle), else one.
  std::uint32_t columns() const { return bin_cols_ ? (buf_.width + bin_cols_ - 1) / bin_cols_ : 1; }
  // Whether the frame is binned at all (bands of rows, or sort-middle's squares).
  bool binned() const { return bands() > 1 || columns() > 1; }
  std::uint32_t band_first_row(std::uint32_t band) const { return band * buf_.band_rows; }
  // Rasterizes the triangles that reach band `band` (all of them in immediate mode), draw by
  // draw, shading the samples that pass the depth test through the mappers; in sort-middle, bin
  // by bin of the band, left to right, each bin's triangles draw by draw. Bands go in order,
  // each once, with the buffers holding its rows (SampleBuffers::hold_rows). `progress` (if set)
  // gets the fraction of the band done.
  void run_band(std::uint32_t band, const std::function<void(double)>& progress);

  // The most the loop holds besides the sample buffers, for a frame of `samples` visibility
  // samples: the hits of the two chunks in flight and the set-up triangles (memory_estimate.hpp).
  static std::uint64_t working_set_bytes(std::uint64_t samples);
  // What each shading group but the first adds to it: its lookups (or colours) of those hits.
  static std::uint64_t group_bytes(std::uint64_t samples);
  // The most the set-up triangles' host masks (Prepared::cell_columns, cell_rows) hold in a band
  // `width` pixels wide and `band_rows` high: a mask per pixel column and row of each.
  static std::uint64_t cell_bytes(std::uint64_t width, std::uint64_t band_rows);
  // The most the loop keeps per triangle of the frame: its entry in the frame's list and, in
  // binned rendering, its bands and its entries in two band lists; in sort-middle also its
  // columns and its entry in a bin's list.
  static constexpr std::uint64_t kBytesPerTriangle = 64;        // checked in bin_triangles
  static constexpr std::uint64_t kBytesPerTriangleMiddle = 88;  // the same
  static std::uint64_t bytes_per_triangle(const config::RunConfig& c) {
    return c.raster.sort == config::RasterSort::middle ? kBytesPerTriangleMiddle
                                                       : kBytesPerTriangle;
  }

 private:
  enum class Cull : std::uint8_t { none, near, degenerate, offscreen };
  // A triangle of the band (or bin): `index` counts over the frame; `first`/`last`: the band
  // (bin) is the first or the last it reaches (both in immediate mode).
  struct BandTriangle {
    std::uint32_t index = 0, draw = 0, triangle = 0;
    bool first = true, last = true;
  };
  // A triangle after setup (stage 1).
  struct Prepared {
    BandTriangle in_band;
    Cull cull = Cull::none;
    geometry::Triangle5D tri;
    std::optional<raster::TriangleBounds> bounds;  // refers to `tri`: Prepared never moves
    std::optional<raster::CoverageTester> tester;
    // With motion and defocus, the host's per-pixel masks (MODEL.md §3, host culling) from the
    // triangle's cells (TimeLensBounds), per pixel column from cells_x0 and row from cells_y0 of
    // the band (bin): empty without.
    std::vector<raster::LensByTime> cell_columns, cell_rows;
    int cells_x0 = 0, cells_y0 = 0;
    std::vector<raster::Tile> tiles;  // in traversal order, those in the band
    // Per shading group: the triangle's shading space and grid (refer to nothing of Prepared's).
    std::vector<ShadingMapper::TriangleShading> shading;
  };
  // A run of one triangle's tiles, [tile_begin, tile_end); `triangle` counts over the frame.
  // Their results are the chunk's results[result_begin, result_begin + tile_end − tile_begin).
  struct Segment {
    std::size_t triangle, tile_begin, tile_end, result_begin;
  };
  // A sample that passed the depth test (stage 2), to be shaded in stage 3: where its lookup
  // goes, or in supersample mode its colour.
  struct Hit {
    std::size_t sample;
    std::uint32_t px, py;
    float b0, b1, b2, depth;
    ShadingMapper::Lookup lookup;
    glm::vec4 colour;
  };
  // A hit's lookup, or colour, in a shading group but the first.
  struct GroupHit {
    ShadingMapper::Lookup lookup;
    glm::vec4 colour;
  };
  static raster::SampleHit sample_hit_of(const Hit& hit) {
    raster::SampleHit sample_hit;
    sample_hit.b = {hit.b0, hit.b1, hit.b2};
    sample_hit.depth = hit.depth;
    return sample_hit;
  }
  // What stage 2 found in one tile; its hits are hits[hit_begin, hit_begin + depth_passed) of
  // the output of the thread that covered it.
  struct TileResult {
    std::size_t hit_begin;
    std::uint32_t thread;
    std::uint32_t sample_tests, skipped, covered, backfacing, depth_failed, depth_passed;
    std::uint32_t host_tests;  // of sample_tests, those the simulator ran
  };
  // A tile of the chunk, as a tile row lists it.
  struct RowTile {
    std::uint32_t segment, tile;
  };
  struct Chunk {
    std::vector<Segment> segments;
    std::vector<TileResult> results;  // per tile, in chunk order
    // The chunk's tiles grouped by screen tile row, in chunk order within each row: row r's are
    // row_tiles[row_begin[r], row_begin[r + 1]).
    std::vector<RowTile> row_tiles;
    std::vector<std::size_t> row_begin;
    std::atomic<std::size_t> next_row{0};  // rows are claimed in order by any thread
    std::vector<std::vector<Hit>> hits;    // per thread
    // Per thread, with more than one shading group: each hit's in groups 1, 2, ..., in order.
    std::vector<std::vector<GroupHit>> group_hits;
    std::size_t triangles_done = 0;  // triangles wholly done once the chunk is shaded
  };

 public:
  // The two chunks in flight. A run keeps them from frame to frame (FrameCarry): their hits
  // reach tens of MB (working_set_bytes), which a loop's own chunks would allocate and fault in
  // again at every frame (three quarters of a citadel run's page faults).
  struct InFlight {
    std::array<Chunk, 2> chunks;
  };

 private:
  // One thread's scratch.
  struct Worker {
    raster::SampleBatch batch;  // a tile's samples to test
    // Where batch's samples are: each one's tile row (high 16 bits) and slot in it (low 16:
    // pixel column × spp + sample), from which a covered sample's index and pixel are found
    // (cover_tile; most tested samples are not covered).
    std::vector<std::uint32_t> row_slots;
    std::vector<std::uint64_t> skip_words;  // a tile row's skip-test bits (skip_test.hpp)
    // A tile row's sample slot -> its pixel's column in the tile (raster.tile_size <= 256).
    std::vector<std::uint8_t> column_of_slot;
    // The host's per-pixel masks of the tile (MODEL.md §3, host culling): pixel (x0 + i, y0 + j)
    // keeps the bins of both columns[i] and rows[j] (PixelMasks).
    std::vector<raster::LensByTime> columns, rows;
  };
  // The masks of a tile: the modelled rasterizer's per-tile intervals and, when the host refines
  // them per pixel, the tile's pixel columns' and rows' masks (PixelMasks).
  struct TileMasks {
    SkipMasks tile;
    bool per_pixel = false;
    const raster::LensByTime* columns = nullptr;
    const raster::LensByTime* rows = nullptr;
  };

  Prepared& prepared(std::size_t triangle) { return prepared_[triangle % prepared_.size()]; }
  // Culling and bounds; false when the triangle is culled.
  bool set_up(Prepared& p) const;
  void prepare(Prepared& p, std::span<const std::unique_ptr<shading::GridBuilder>> grids) const;
  float culled_by_cells(const raster::TriangleBounds& b) const;
  // Binned rendering: the bands (and sort-middle's columns) each triangle reaches, found once
  // (first_band_, last_band_, first_col_, last_col_); band `band`'s triangles from the previous
  // band's (band_triangles_), and a column's of the band's (column_triangles_).
  void bin_triangles();
  void list_band(std::uint32_t band);
  void list_column(std::uint32_t column);
  // The chunks of the triangles in `running_`, through stages 1 to 4.
  void run_list(const std::function<void(double)>& progress);
  void prepare_stride(int c, std::size_t from);
  void plan_chunk(Chunk& chunk);
  void cover_rows(Chunk& chunk, int thread);
  TileResult cover_tile(const Prepared& p, const raster::Tile& tile, Worker& w,
                        std::vector<Hit>& hits, std::vector<GroupHit>& group_hits);
  TileMasks tile_masks(const Prepared& p, const raster::Tile& tile, Worker& w) const;
  // Returns the samples the modelled rasterizer tests; w.batch.size of them are put in the batch.
  std::uint32_t gather_tile(const raster::Tile& tile, const TileMasks& masks, Worker& w) const;
  void shade_chunk(const Chunk& chunk);
  void shade_lanes(const std::vector<Hit>& hits, const std::vector<GroupHit>& group_hits,
                   const TileResult& r);

  const config::RunConfig& c_;
  const traces::Frame& f_;
  SampleBuffers& buf_;
  RasterStats& st_;
  std::span<const ShadingLane> lanes_;
  std::vector<ShadingGroup> groups_;  // their stacks null when empty
  // Per group with stacks: the tile's hits' accesses of them, and their quads' helper lanes once
  // a lane finds them.
  std::vector<std::vector<cache::LruStack::Access>> stack_access_;
  std::vector<std::vector<std::uint8_t>> stack_helpers_;
  // And where each run of one unit's lookups among them begins.
  struct UnitRun {
    std::uint32_t begin, unit;
  };
  std::vector<std::vector<UnitRun>> stack_runs_;
  geometry::Viewport viewport_;
  geometry::EffectSwitches effects_;
  geometry::LensShear lens_;
  float t_ref_;
  int tile_size_;
  raster::TileOrder order_;
  int threads_;           // all threads: the calling thread shades while the others cover
  int coverage_threads_;  // those that set up the next chunk meanwhile: threads_ − 1, at least 1
  // Whether stage 3 defers the shading of missed quads to all threads (one lane, not supersample:
  // a variant compares its colours with its leader's, or shades a group's, as it goes).
  bool defer_;

  std::vector<std::pair<std::uint32_t, std::uint32_t>> all_triangles_;  // (draw, triangle)
  std::vector<BandTriangle> band_triangles_;                            // the band's, in draw order
  std::vector<BandTriangle> column_triangles_;  // sort-middle: the bin's, in draw order
  const std::vector<BandTriangle>* running_ = &band_triangles_;  // the list run_list runs
  std::uint32_t row_begin_ = 0, row_end_ = 0;                    // the band's rows
  std::uint32_t bin_cols_ = 0;  // sort-middle: a bin's width (cache.unit_tile_px); 0: the frame's
  std::uint32_t col_begin_ = 0, col_end_ = 0;  // the bin's columns
  // Binned rendering: per triangle, the bands its bounds reach (culled ones: band 0 only), and
  // the triangles in order of their first band, band b's at [band_starts_[b], band_starts_[b+1]).
  std::vector<std::uint32_t> first_band_, last_band_, by_first_band_, band_starts_;
  std::vector<std::uint32_t> first_col_, last_col_;  // sort-middle: the bins' columns reached
  std::vector<Prepared> prepared_;                   // a ring: triangle i at i mod its size
  std::size_t next_triangle_ = 0, next_tile_ = 0;    // where the next chunk starts
  std::size_t prepared_end_ = 0;  // triangles set up so far, or being set up by the chunk
  std::vector<Worker> workers_;   // per thread
  std::unique_ptr<InFlight> own_in_flight_;  // when the caller keeps none
  InFlight* in_flight_;
  // Per coverage thread, per shading group: the grid builder of its stage 1 (null in supersample
  // mode).
  std::vector<std::vector<std::unique_ptr<shading::GridBuilder>>> grid_builders_;
};

}  // namespace blursim::pipeline
