#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <unordered_set>
#include <vector>

#include "models/cache/quad_key.hpp"

namespace blursim {
namespace {

TEST(QuadKey, EqualityComparesEveryField) {
  const cache::QuadKey a{1, 2, 3, 4};
  EXPECT_EQ(a, (cache::QuadKey{1, 2, 3, 4}));
  EXPECT_NE(a, (cache::QuadKey{9, 2, 3, 4}));
  EXPECT_NE(a, (cache::QuadKey{1, 9, 3, 4}));
  EXPECT_NE(a, (cache::QuadKey{1, 2, 9, 4}));
  EXPECT_NE(a, (cache::QuadKey{1, 2, 3, 9}));
  EXPECT_NE((cache::QuadKey{0, 0, 1, 2}), (cache::QuadKey{0, 0, 2, 1}));  // swapped coordinates
  EXPECT_NE((cache::QuadKey{1, 2, 0, 0}),
            (cache::QuadKey{2, 1, 0, 0}));  // swapped primitive halves
}

TEST(QuadKey, HashSeparatesFieldSwapsAndNegativeCoordinates) {
  const std::vector<cache::QuadKey> keys = {
      {0, 0, 0, 0},  {0, 0, 1, 0}, {0, 0, 0, 1}, {0, 1, 0, 0}, {1, 0, 0, 0}, {0, 0, -1, 0},
      {0, 0, 0, -1}, {1, 2, 0, 0}, {2, 1, 0, 0}, {0, 0, 1, 2}, {0, 0, 2, 1}};
  std::unordered_set<std::uint64_t> hashes;
  for (const cache::QuadKey& k : keys) hashes.insert(cache::quad_key_hash(k));
  EXPECT_EQ(hashes.size(), keys.size());
  EXPECT_EQ(std::hash<cache::QuadKey>{}(keys[3]),
            static_cast<std::size_t>(cache::quad_key_hash(keys[3])));
}

// Raster-order keys (neighbouring quads, consecutive triangles) must spread evenly over the sets
// whatever the set count, since set = hash mod sets.
TEST(QuadKey, NeighbouringQuadsSpreadEvenlyOverSets) {
  for (const std::uint64_t sets : {64u, 100u, 1024u}) {
    std::vector<std::uint32_t> per_set(sets, 0);
    std::uint32_t n = 0;
    for (std::uint32_t tri = 0; tri < 16; ++tri) {
      for (std::int32_t qy = 0; qy < 64; ++qy) {
        for (std::int32_t qx = 0; qx < 64; ++qx, ++n) {
          ++per_set[cache::quad_key_hash(cache::QuadKey{0, tri, qx, qy}) % sets];
        }
      }
    }
    const double mean = static_cast<double>(n) / static_cast<double>(sets);
    const auto [lo, hi] = std::minmax_element(per_set.begin(), per_set.end());
    // Binomial sd is sqrt(mean) (8 at sets=1024): 6 sd either way.
    EXPECT_GT(*lo, mean - 6 * std::sqrt(mean)) << sets << " sets";
    EXPECT_LT(*hi, mean + 6 * std::sqrt(mean)) << sets << " sets";
  }
}

}  // namespace
}  // namespace blursim
