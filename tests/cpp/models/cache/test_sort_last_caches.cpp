// Sort-last banks: tile interleaving over raster units and per-unit caches.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "models/cache/sort_last_caches.hpp"
#include "models/common/errors.hpp"
#include "tests/cpp/models/cache/access_streams.hpp"

namespace blursim {
namespace {

cache::SortLastConfig bank(std::uint32_t units, std::uint32_t tile_px,
                           std::uint32_t row_shift = 1) {
  cache::SortLastConfig c;
  c.units = units;
  c.tile_px = tile_px;
  c.row_shift = row_shift;
  c.cache.capacity = 64;
  c.cache.ways = 4;
  return c;
}

TEST(SortLastCaches, TilesInterleaveByTheDocumentedFormula) {
  const cache::SortLastCaches four(bank(4, 8));
  EXPECT_EQ(four.unit_of(0, 0), 0u);
  EXPECT_EQ(four.unit_of(7, 7), 0u);  // same tile
  EXPECT_EQ(four.unit_of(8, 0), 1u);  // next tile right
  EXPECT_EQ(four.unit_of(0, 8), 1u);  // next tile row, shifted by one
  EXPECT_EQ(four.unit_of(31, 0), 3u);
  EXPECT_EQ(four.unit_of(32, 0), 0u);                  // wraps
  EXPECT_EQ(four.unit_of(16, 24), 1u);                 // (2 + 3) mod 4
  const cache::SortLastCaches blocks(bank(4, 16, 2));  // 2×2 blocks of tiles cover the four units
  EXPECT_EQ(blocks.unit_of(0, 0), 0u);
  EXPECT_EQ(blocks.unit_of(16, 0), 1u);
  EXPECT_EQ(blocks.unit_of(0, 16), 2u);
  EXPECT_EQ(blocks.unit_of(16, 16), 3u);
}

TEST(SortLastCaches, AdjacentTilesBelongToDifferentUnits) {
  for (std::uint32_t units = 2; units <= 8; ++units) {
    const cache::SortLastCaches b(bank(units, 4));
    std::vector<std::uint32_t> tiles_per_unit(units, 0);
    for (std::uint32_t ty = 0; ty < 16; ++ty) {
      for (std::uint32_t tx = 0; tx < 16; ++tx) {
        const std::uint32_t u = b.unit_of(tx * 4, ty * 4);
        ++tiles_per_unit[u];
        EXPECT_NE(u, b.unit_of(tx * 4 + 4, ty * 4));
        EXPECT_NE(u, b.unit_of(tx * 4, ty * 4 + 4));
      }
    }
    for (const std::uint32_t n : tiles_per_unit) EXPECT_GE(n, 256 / units - 1);  // balanced
  }
}

TEST(SortLastCaches, EachUnitHasItsOwnCache) {
  cache::SortLastCaches b(bank(2, 8));
  const cache::QuadKey key{0, 0, 4, 0};  // a quad straddling two tiles: shaded by both units
  ASSERT_NE(b.unit_of(7, 0), b.unit_of(8, 0));
  EXPECT_EQ(b.lookup(7, 0, key), cache::Outcome::miss);
  EXPECT_EQ(b.lookup(8, 0, key), cache::Outcome::miss);
  EXPECT_EQ(b.lookup(6, 1, key), cache::Outcome::hit);
  EXPECT_EQ(b.lookup(9, 1, key), cache::Outcome::hit);
  const cache::MemoCacheCounters total = b.total_counters();
  EXPECT_EQ(total.misses, 2u);
  EXPECT_EQ(total.hits, 2u);
  EXPECT_EQ(total.lookups, 4u);
  EXPECT_EQ(b.unit_cache(0).counters().misses + b.unit_cache(1).counters().misses, 2u);
}

TEST(SortLastCaches, OneUnitIsOneCache) {
  cache::SortLastConfig cfg = bank(1, 8);
  cache::SortLastCaches b(cfg);
  cache::MemoCacheConfig plain = cfg.cache;
  plain.seed = b.unit_cache(0).config().seed;
  cache::MemoCache single(plain);
  const auto stream = test::uniform_stream(5000, 200, 3);
  for (std::size_t i = 0; i < stream.size(); ++i) {
    const auto px = static_cast<std::uint32_t>(i % 97), py = static_cast<std::uint32_t>(i % 89);
    ASSERT_EQ(b.lookup(px, py, stream[i]), single.lookup(stream[i]));
  }
  EXPECT_EQ(b.total_counters(), single.counters());
}

TEST(SortLastCaches, UnitsDrawDifferentRandomSequences) {
  cache::SortLastConfig cfg = bank(2, 8);
  cfg.cache.policy = "random";
  const cache::SortLastCaches b(cfg);
  EXPECT_NE(b.unit_cache(0).config().seed, b.unit_cache(1).config().seed);
}

TEST(SortLastCaches, RejectsBadBanks) {
  EXPECT_THROW(cache::SortLastCaches(bank(0, 8)), UsageError);
  EXPECT_THROW(cache::SortLastCaches(bank(cache::SortLastConfig::max_units + 1, 8)), UsageError);
  EXPECT_THROW(cache::SortLastCaches(bank(2, 0)), UsageError);
  cache::SortLastConfig bad = bank(2, 8);
  bad.cache.ways = 5;
  EXPECT_THROW(cache::SortLastCaches{bad}, UsageError);
}

}  // namespace
}  // namespace blursim
