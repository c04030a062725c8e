// The raster loop's skip test on a run of samples: the AVX2 path (when the CPU has it) and the
// scalar one set exactly the bits of the definition, for every length and word boundary.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "models/common/split_mix64.hpp"
#include "sim/pipeline/skip_test.hpp"

namespace blursim::pipeline {
namespace {

TEST(SkipTest, BothPathsSetExactlyTheBitsOfTheDefinition) {
  SplitMix64 rng(7);
  for (std::size_t n : {0u, 1u, 7u, 8u, 9u, 63u, 64u, 65u, 128u, 200u, 512u}) {
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<SampleBins> bins(n);
      for (auto& b : bins)
        b = {static_cast<std::uint8_t>(rng.next() % 16),
             static_cast<std::uint8_t>(rng.next() % 64)};
      const auto tmask = static_cast<std::uint32_t>(rng.next() & 0xffff);
      const std::uint64_t uvmask = trial == 0 ? ~std::uint64_t{0} : rng.next() & rng.next();
      const std::size_t words = (n + 63) / 64 + 1;
      std::vector<std::uint64_t> fast(words, ~std::uint64_t{0}), slow(words, ~std::uint64_t{0});
      skip_test(bins.data(), n, tmask, uvmask, fast.data());
      skip_test_scalar(bins.data(), n, tmask, uvmask, slow.data());
      for (std::size_t i = 0; i < n; ++i) {
        const bool expected = ((tmask >> bins[i].t) & 1u) && ((uvmask >> bins[i].uv) & 1u);
        ASSERT_EQ(((fast[i / 64] >> (i % 64)) & 1u) != 0, expected) << "n " << n << " i " << i;
        ASSERT_EQ(((slow[i / 64] >> (i % 64)) & 1u) != 0, expected) << "n " << n << " i " << i;
      }
      // The rest of the last word is cleared.
      if (n % 64 != 0) {
        EXPECT_EQ(fast[n / 64] >> (n % 64), 0u);
        EXPECT_EQ(slow[n / 64] >> (n % 64), 0u);
      }
    }
  }
}

TEST(SkipTest, BitRangeReadsAcrossWords) {
  const std::uint64_t words[3] = {0xF0F0F0F0F0F0F0F0ull, 0x0123456789ABCDEFull, 0};
  for (std::size_t first = 0; first < 128; ++first)
    for (unsigned count : {1u, 5u, 16u, 33u, 64u}) {
      if (first + count > 192) continue;
      std::uint64_t expected = 0;
      for (unsigned k = 0; k < count; ++k)
        expected |= ((words[(first + k) / 64] >> ((first + k) % 64)) & 1u) << k;
      EXPECT_EQ(bit_range(words, first, count), expected) << first << " " << count;
    }
}

}  // namespace
}  // namespace blursim::pipeline
