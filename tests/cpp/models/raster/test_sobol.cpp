// The 5D Sobol sequence and its Owen scrambling (models/raster/sample_sobol.hpp).
#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <vector>

#include "models/common/split_mix64.hpp"
#include "models/raster/sample_sobol.hpp"

namespace blursim::raster {
namespace {

double unit(std::uint32_t bits) {
  return static_cast<double>(bits) * 0x1p-32;
}

// Points 0..7 in direct (index-bit) order, worked out by hand from the Joe–Kuo initial values:
// v₁..v₃ = (1/2, 1/4, 1/8), (1/2, 3/4, 5/8), (1/2, 3/4, 3/8), (1/2, 3/4, 1/8), (1/2, 1/4, 1/8).
TEST(Sobol, FirstPointsMatchTheSequence) {
  const double expected[sobol_dimensions][8] = {
      {0, 0.5, 0.25, 0.75, 0.125, 0.625, 0.375, 0.875},
      {0, 0.5, 0.75, 0.25, 0.625, 0.125, 0.375, 0.875},
      {0, 0.5, 0.75, 0.25, 0.375, 0.875, 0.625, 0.125},
      {0, 0.5, 0.75, 0.25, 0.125, 0.625, 0.875, 0.375},
      {0, 0.5, 0.25, 0.75, 0.125, 0.625, 0.375, 0.875},
  };
  for (unsigned d = 0; d < sobol_dimensions; ++d) {
    for (std::uint32_t i = 0; i < 8; ++i) {
      EXPECT_EQ(unit(raster::sobol_uint(i, d)), expected[d][i]) << "dim " << d << " point " << i;
    }
  }
}

// The same points in Gray-code order (point n = direct point n ⊕ n>>1), as other Sobol
// generators list them: the first three dimensions of the first eight points.
TEST(Sobol, GrayCodeOrderMatchesPublishedListing) {
  const double expected[8][3] = {{0, 0, 0},
                                 {0.5, 0.5, 0.5},
                                 {0.75, 0.25, 0.25},
                                 {0.25, 0.75, 0.75},
                                 {0.375, 0.375, 0.625},
                                 {0.875, 0.875, 0.125},
                                 {0.625, 0.125, 0.875},
                                 {0.125, 0.625, 0.375}};
  for (std::uint32_t n = 0; n < 8; ++n) {
    for (unsigned d = 0; d < 3; ++d) {
      EXPECT_EQ(unit(raster::sobol_uint(n ^ (n >> 1), d)), expected[n][d]) << "point " << n;
    }
  }
}

// Direction numbers m_k (v_k = m_k / 2^k) from the recurrence: for x + 1 (dimension 1) they are
// the rows of Pascal's triangle mod 2; for x² + x + 1 (dimension 2) 1, 3, 3, 9, 29.
TEST(Sobol, DirectionNumbersFollowTheRecurrence) {
  const auto m = [](unsigned d, unsigned k) {  // k ≥ 1
    return detail::sobol_matrices[d][k - 1] >> (sobol_bits - k);
  };
  const std::uint32_t pascal[8] = {1, 3, 5, 15, 17, 51, 85, 255};
  for (unsigned k = 1; k <= 8; ++k) EXPECT_EQ(m(1, k), pascal[k - 1]) << k;
  const std::uint32_t dim2[5] = {1, 3, 3, 9, 29};
  for (unsigned k = 1; k <= 5; ++k) EXPECT_EQ(m(2, k), dim2[k - 1]) << k;
  for (unsigned d = 0; d < sobol_dimensions; ++d) {
    for (unsigned k = 1; k <= sobol_bits; ++k) {
      EXPECT_EQ(m(d, k) & 1u, 1u) << "m_k must be odd: dim " << d << " k " << k;
      EXPECT_LT(static_cast<std::uint64_t>(m(d, k)), std::uint64_t{1} << k);
    }
  }
}

// Every elementary interval of area 2^-k (2^a × 2^(k−a) cells, for every a) holds exactly one of
// the 2^k points: the (0,k,2)-net property.
void expect_02_net(const std::vector<std::uint32_t>& x, const std::vector<std::uint32_t>& y,
                   unsigned k, const char* what) {
  ASSERT_EQ(x.size(), std::size_t{1} << k);
  for (unsigned a = 0; a <= k; ++a) {
    std::vector<int> count(x.size(), 0);
    for (std::size_t i = 0; i < x.size(); ++i) {
      const std::uint64_t cx = static_cast<std::uint64_t>(x[i]) >> (32 - a);
      const std::uint64_t cy = static_cast<std::uint64_t>(y[i]) >> (32 - (k - a));
      ++count[(cx << (k - a)) | cy];
    }
    for (std::size_t c = 0; c < count.size(); ++c) {
      ASSERT_EQ(count[c], 1) << what << ": k " << k << ", intervals 2^" << a << " x 2^" << (k - a)
                             << ", cell " << c;
    }
  }
}

void expect_blocks_are_nets(std::uint32_t seed_x, std::uint32_t seed_y, bool scrambled,
                            const char* what) {
  for (unsigned k = 0; k <= 12; ++k) {
    const std::uint32_t n = 1u << k;
    for (const std::uint32_t block : {0u, 1u, 5u}) {
      std::vector<std::uint32_t> x(n);
      std::vector<std::uint32_t> y(n);
      for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t index = block * n + i;
        x[i] = raster::sobol_uint(index, 0);
        y[i] = raster::sobol_uint(index, 1);
        if (scrambled) {
          x[i] = raster::owen_scramble(x[i], seed_x);
          y[i] = raster::owen_scramble(y[i], seed_y);
        }
      }
      expect_02_net(x, y, k, what);
    }
  }
}

TEST(Sobol, AlignedBlocksOfTheFirstTwoDimensionsAre02Nets) {
  expect_blocks_are_nets(0, 0, false, "unscrambled");
}

TEST(Sobol, OwenScramblingKeepsThe02NetProperty) {
  for (std::uint64_t s = 0; s < 8; ++s) {
    const auto seed_x = static_cast<std::uint32_t>(splitmix64_mix(2 * s + 1));
    const auto seed_y = static_cast<std::uint32_t>(splitmix64_mix(2 * s + 2));
    expect_blocks_are_nets(seed_x, seed_y, true, "scrambled");
  }
}

// A nested (Owen) scramble: two inputs whose first difference is at bit p (from the most
// significant) give outputs that agree above bit p and differ at bit p. This is exactly what a
// permutation of the binary tree of intervals does, and it makes the scramble a bijection.
TEST(Sobol, OwenScrambleIsANestedPermutation) {
  std::uint64_t state = 12345;
  for (int trial = 0; trial < 2000; ++trial) {
    state = splitmix64_mix(state + SplitMix64::golden_gamma);
    const auto x = static_cast<std::uint32_t>(state);
    const auto seed = static_cast<std::uint32_t>(state >> 32);
    const std::uint32_t lower = static_cast<std::uint32_t>(splitmix64_mix(state));
    for (unsigned p = 0; p < 32; ++p) {
      const std::uint32_t bit = 1u << (31 - p);
      const std::uint32_t below = bit - 1;
      const std::uint32_t y = ((x ^ bit) & ~below) | (lower & below);
      const std::uint32_t fx = raster::owen_scramble(x, seed);
      const std::uint32_t fy = raster::owen_scramble(y, seed);
      const std::uint32_t diff = fx ^ fy;
      ASSERT_EQ(diff & ~below & ~bit, 0u) << "prefix changed, p " << p;
      ASSERT_NE(diff & bit, 0u) << "bit p not kept distinct, p " << p;
    }
  }
}

TEST(Sobol, OwenScrambleFlipsTheLeadingBitsWithTheSeed) {
  // Across seeds, the top bit of the scrambled 0 is 1 about half the time, and the top 4 bits
  // take all 16 values: the scramble really moves points between intervals.
  int ones = 0;
  std::set<std::uint32_t> top4;
  for (std::uint64_t s = 0; s < 1024; ++s) {
    const std::uint32_t v = raster::owen_scramble(0, static_cast<std::uint32_t>(splitmix64_mix(s)));
    ones += static_cast<int>(v >> 31);
    top4.insert(v >> 28);
  }
  EXPECT_GT(ones, 512 - 100);
  EXPECT_LT(ones, 512 + 100);
  EXPECT_EQ(top4.size(), 16u);
  EXPECT_EQ(raster::owen_scramble(0x12345678u, 0), raster::owen_scramble(0x12345678u, 0));
}

TEST(Sobol, ReverseBits) {
  EXPECT_EQ(raster::reverse_bits32(1u), 0x80000000u);
  EXPECT_EQ(raster::reverse_bits32(0x80000000u), 1u);
  EXPECT_EQ(raster::reverse_bits32(0x0000f00du), 0xb00f0000u);
  EXPECT_EQ(raster::reverse_bits32(raster::reverse_bits32(0xdeadbeefu)), 0xdeadbeefu);
}

}  // namespace
}  // namespace blursim::raster
