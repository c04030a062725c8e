// What the timed units exchange. The driver queues each complete triangle's work as records (the
// Feed, in rasterization order); the units consume the records in order as the FIFO items that
// carry only counts reach them, so an item stays small whatever the triangle's size.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

#include "models/cache/memo_cache.hpp"

namespace blursim::pipeline::timed {

// The queued work of complete triangles, consumed in order by the units.
struct TriRecord {
  std::uint32_t setup_cost = 0;
  std::uint32_t aas_job = 0;  // core cycles of its AAS setup on the shader array, 0 for none
  std::uint32_t spans = 0;    // entries of Feed::spans: the raster units owning its tiles
};
struct UnitSpan {
  std::uint32_t unit = 0, tiles = 0;
};
struct TileRecord {
  std::uint32_t tests = 0, covered = 0, passed = 0;
};
struct LookupRecord {
  cache::QuadKey key{};
  std::uint32_t shader_cycles = 0;
  cache::Outcome outcome = cache::Outcome::miss;
  bool keyed = false;  // a quad key (not a supersample lookup)
};

struct Feed {
  std::deque<TriRecord> triangles;
  std::deque<UnitSpan> spans;
  std::vector<std::deque<TileRecord>> tiles;      // per raster unit
  std::vector<std::deque<LookupRecord>> lookups;  // per raster unit
  std::size_t queued() const {
    std::size_t n = triangles.size();
    for (const auto& t : tiles) n += t.size();
    for (const auto& l : lookups) n += l.size();
    return n;
  }
};

// The FIFO items.
struct TriItem {
  std::uint32_t setup_cost = 0, spans = 0, aas_job = 0;
};
// A triangle's AAS setup, sent by setup to the shader array (timing.setup.aas_on: shader_array).
struct SetupJob {
  std::uint32_t cycles = 0;
};
struct TileBatch {
  std::uint32_t tiles = 0;
};
struct DepthItem {
  std::uint32_t covered = 0, passed = 0;
};
struct LookupBatch {
  std::uint32_t lookups = 0;
};
struct QuadItem {
  cache::QuadKey key{};
  std::uint32_t cycles = 0, unit = 0;
  bool keyed = false;
};
struct Completion {
  cache::QuadKey key{};
  bool keyed = false;
};
struct Samples {
  std::uint32_t n = 0;
};

}  // namespace blursim::pipeline::timed
