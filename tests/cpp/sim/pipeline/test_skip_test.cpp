// The raster loop's skip test on a run of samples: the AVX2 path (when the CPU has it) and the
// scalar one set exactly the bits and return the count of the definition, with and without
// per-pixel masks (a lens byte per time bin of each pixel column and of the row), for several spp
// (pixels sharing an AVX2 step or not) and word boundaries.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "models/common/split_mix64.hpp"
#include "sim/pipeline/skip_test.hpp"

namespace blursim::pipeline {
namespace {

bool passes(SampleBins b, SkipMasks m) {
  return ((m.time >> b.t) & 1u) != 0 && ((m.lens >> b.uv) & 1u) != 0;
}

// Bins u = uv % 8 and v = uv / 8 of time bin t, in the column's and the row's byte of t.
bool passes(SampleBins b, const raster::LensByTime& column, const raster::LensByTime& row) {
  return ((column[b.t] >> (b.uv % 8)) & 1u) != 0 && ((row[b.t] >> (b.uv / 8)) & 1u) != 0;
}

TEST(SkipTest, BothPathsSetExactlyTheBitsAndCountOfTheDefinition) {
  SplitMix64 rng(7);
  for (std::uint32_t spp : {1u, 3u, 4u, 8u, 16u, 24u, 64u}) {
    for (std::size_t pixels_in_row : {1u, 2u, 5u, 8u}) {
      for (int trial = 0; trial < 20; ++trial) {
        const std::size_t n = pixels_in_row * spp;
        std::vector<SampleBins> bins(n);
        for (auto& b : bins)
          b = {static_cast<std::uint8_t>(rng.next() % 16),
               static_cast<std::uint8_t>(rng.next() % 64)};
        const auto random_masks = [&] {
          return SkipMasks{
              // Trials 0 and 1 keep every bin (as a static triangle's masks do, 16 time bits).
              static_cast<std::uint32_t>(rng.next() & 0xffff) | (trial == 0   ? ~0u
                                                                 : trial == 1 ? 0xffffu
                                                                              : 0u),
              trial <= 1 ? ~std::uint64_t{0} : rng.next() | rng.next()};
        };
        const SkipMasks tile = random_masks();
        // Per time bin, random lens bytes, some empty and some full.
        const auto random_table = [&] {
          raster::LensByTime m;
          for (auto& byte : m) {
            const std::uint64_t r = rng.next();
            byte = static_cast<std::uint8_t>(r % 4 == 0 ? 0 : r % 4 == 1 ? 0xFF : r >> 8);
          }
          return m;
        };
        std::vector<raster::LensByTime> columns(pixels_in_row);
        for (auto& m : columns) m = random_table();
        const raster::LensByTime row = random_table();
        const PixelMasks pixels{columns.data(), &row};
        const std::size_t words = (n + 63) / 64 + 1;
        for (const PixelMasks* own : std::vector<const PixelMasks*>{nullptr, &pixels}) {
          std::vector<std::uint64_t> fast(words, ~std::uint64_t{0}), slow(words, ~std::uint64_t{0});
          const std::uint32_t fast_count = skip_test(bins.data(), n, spp, tile, own, fast.data());
          const std::uint32_t slow_count =
              skip_test_scalar(bins.data(), n, spp, tile, own, slow.data());
          std::uint32_t count = 0;
          for (std::size_t i = 0; i < n; ++i) {
            count += passes(bins[i], tile) ? 1u : 0u;
            const bool expected =
                passes(bins[i], tile) && (!own || passes(bins[i], columns[i / spp], row));
            ASSERT_EQ(((fast[i / 64] >> (i % 64)) & 1u) != 0, expected)
                << "spp " << spp << " n " << n << " i " << i;
            ASSERT_EQ(((slow[i / 64] >> (i % 64)) & 1u) != 0, expected)
                << "spp " << spp << " n " << n << " i " << i;
          }
          EXPECT_EQ(fast_count, count) << "spp " << spp << " n " << n;
          EXPECT_EQ(slow_count, count) << "spp " << spp << " n " << n;
          // The rest of the last word is cleared.
          if (n % 64 != 0) {
            EXPECT_EQ(fast[n / 64] >> (n % 64), 0u);
            EXPECT_EQ(slow[n / 64] >> (n % 64), 0u);
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace blursim::pipeline
