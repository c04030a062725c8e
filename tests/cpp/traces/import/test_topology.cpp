#include "traces/import/topology.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace blursim::traces {
namespace {

using ::testing::ElementsAre;

TEST(Topology, StripAlternatesSoEveryTriangleKeepsTheWinding) {
  // glTF 2.0 §3.7.2.1: p_i = {v_i, v_{i+(1+i%2)}, v_{i+(2-i%2)}}
  EXPECT_THAT(strip_to_list({10, 11, 12, 13, 14}),
              ElementsAre(10, 11, 12, /**/ 11, 13, 12, /**/ 12, 13, 14));
}

TEST(Topology, FanPivotsOnTheFirstVertex) {
  // p_i = {v_{i+1}, v_{i+2}, v_0}
  EXPECT_THAT(fan_to_list({7, 1, 2, 3}), ElementsAre(1, 2, 7, /**/ 2, 3, 7));
}

TEST(Topology, FewerThanThreeVerticesGiveNoTriangles) {
  EXPECT_TRUE(strip_to_list({}).empty());
  EXPECT_TRUE(strip_to_list({1, 2}).empty());
  EXPECT_TRUE(fan_to_list({1, 2}).empty());
}

TEST(Topology, CountsAreNMinusTwo) {
  std::vector<std::uint32_t> v(100);
  for (std::uint32_t i = 0; i < 100; ++i) v[i] = i;
  EXPECT_EQ(strip_to_list(v).size(), 3u * 98u);
  EXPECT_EQ(fan_to_list(v).size(), 3u * 98u);
}

}  // namespace
}  // namespace blursim::traces
