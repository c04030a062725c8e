// The functional pipeline's work, unit by unit and in rasterization order, for a model that
// attaches time to it (the timed pipeline, MODEL.md §9). The functional driver calls these as it
// goes; with no observer it does no extra work. Every call describes work that was done: the
// observer never changes what is computed, so a timed run's functional statistics equal a
// functional run's.
#pragma once

#include <cstdint>

#include "models/cache/memo_cache.hpp"
#include "models/cache/quad_key.hpp"
#include "models/common/errors.hpp"

namespace blursim::pipeline {

// A triangle through input assembly and setup. `culled`: dropped at setup (near, degenerate,
// off screen), nothing follows. `aas_setup_ops`: the AAS setup's arithmetic (0 in other modes).
struct TriangleWork {
  std::uint32_t draw = 0;
  std::uint32_t triangle = 0;
  bool culled = false;
  std::uint64_t aas_setup_ops = 0;
  std::uint32_t tiles = 0;  // screen tiles the traversal will visit
};

// One screen tile of the current triangle, after its samples were tested: `unit` is the raster
// unit owning the tile (sort-last), the counts are this tile's.
struct TileWork {
  std::uint32_t unit = 0;
  std::int32_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // pixels [x0, x1) × [y0, y1)
  std::uint32_t sample_tests = 0;
  std::uint32_t samples_covered = 0;
  std::uint32_t depth_passed = 0;  // = shading lookups of this tile
};

// One shading lookup (a sample that passed the depth test), in order, with the cache's answer.
// On a miss the quad goes to the shaders at `alu_ops_per_quad` (the draw's material cost). In
// supersample mode every lookup is a miss of one lane, with no key.
struct LookupWork {
  std::uint32_t unit = 0;
  cache::QuadKey key{};
  cache::Outcome outcome = cache::Outcome::miss;
  std::uint32_t alu_ops_per_quad = 0;
  std::uint32_t lanes = 4;  // lanes a miss shades: 4 (a quad), 1 in supersample mode (a sample)
};

class WorkObserver {
 public:
  virtual ~WorkObserver() = default;
  virtual void triangle(const TriangleWork& w) = 0;
  // The lookups of a tile come before the tile itself: the tile is reported once its samples are
  // done, with its counts (a raster unit emits lookups while it walks the tile).
  virtual void lookup(const LookupWork& w) = 0;
  // An observer that only totals lookups (wants_each_lookup false) may be told them in bulk:
  // `lookups` lookups in `unit` of quads costing `alu_ops_per_quad` per lane, `misses` of them
  // misses shading `lanes` lanes each, as that many lookup() calls would tell it.
  virtual bool wants_each_lookup() const { return true; }
  virtual void lookups(std::uint32_t /*unit*/, std::uint64_t /*lookups*/, std::uint64_t /*misses*/,
                       std::uint32_t /*alu_ops_per_quad*/, std::uint32_t /*lanes*/) {
    throw InternalError("an observer that wants each lookup was told them in bulk");
  }
  virtual void tile(const TileWork& w) = 0;
  virtual void frame_done() = 0;
};

}  // namespace blursim::pipeline
