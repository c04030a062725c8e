#include <gtest/gtest.h>

#include "sim/config/suggest.hpp"

namespace blursim::config {
namespace {

TEST(EditDistance, MatchesHandComputedValues) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("capacity_quads", "capacity_qauds"), 2u);
  EXPECT_EQ(edit_distance("lru", "lur"), 2u);
}

TEST(ClosestKey, PrefersTheSameLeafInAnotherGroup) {
  const std::vector<std::string> known = {"cache.capacity_quads", "cache.ways", "shading.mode"};
  EXPECT_EQ(closest_key("capacity_quads", known), "cache.capacity_quads");
  EXPECT_EQ(closest_key("cache.wyas", known), "cache.ways");
  EXPECT_EQ(closest_key("shading.mdoe", known), "shading.mode");
}

TEST(ClosestKey, NothingWhenFarAway) {
  EXPECT_FALSE(closest_key("banana", {"cache.capacity_quads", "seed"}).has_value());
}

}  // namespace
}  // namespace blursim::config
