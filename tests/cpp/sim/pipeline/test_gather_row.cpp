// The raster loop's gathering of a tile row's kept samples into the batch: the AVX2 path (when
// the CPU has it) and the scalar one append the same floats and places, in slot order, with the
// screen position of geometry::px_to_ndc_x and px_to_ndc_y, for every spp (the vector path finds
// a slot's pixel column by a float product, the scalar one by division), row lengths that end
// inside a step or a word, and pass bits from none to all.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <vector>

#include "models/common/split_mix64.hpp"
#include "models/geometry/lens.hpp"
#include "sim/pipeline/gather_row.hpp"

namespace blursim::pipeline {
namespace {

struct Batch {
  explicit Batch(std::size_t n) : x(n + 8), y(n + 8), u(n + 8), v(n + 8), t(n + 8), place(n + 8) {}
  BatchColumns columns() {
    return {x.data(), y.data(), u.data(), v.data(), t.data(), place.data()};
  }
  std::vector<float> x, y, u, v, t;
  std::vector<std::uint32_t> place;
};

bool same_bits(float a, float b) {
  return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b);
}

float random_unit(SplitMix64& rng) {
  // Offsets in [0, 1), some at the ends of the range.
  const std::uint64_t r = rng.next();
  if (r % 8 == 0) return 0.0f;
  if (r % 8 == 1) return 0x1.fffffep-1f;
  return static_cast<float>(r >> 40) / static_cast<float>(std::uint64_t{1} << 24);
}

TEST(GatherRow, BothPathsAppendTheSameSamplesInSlotOrder) {
  SplitMix64 rng(11);
  for (std::uint32_t spp = 1; spp <= 64; ++spp) {
    for (const std::size_t pixels : {std::size_t{1}, std::size_t{3}, std::size_t{8}}) {
      const std::size_t slots = pixels * spp;
      std::vector<float> sx(slots + 8), sy(slots + 8), u(slots + 8), v(slots + 8), t(slots + 8);
      for (std::size_t i = 0; i < slots; ++i) {
        sx[i] = random_unit(rng);
        sy[i] = random_unit(rng);
        u[i] = 2.0f * random_unit(rng) - 1.0f;
        v[i] = 2.0f * random_unit(rng) - 1.0f;
        t[i] = random_unit(rng);
      }
      const auto x0 = static_cast<std::uint32_t>(rng.next() % 2000);
      const auto y = static_cast<std::uint32_t>(rng.next() % 1000);
      const RowSamples row{sx.data(), sy.data(), u.data(), v.data(), t.data(), slots,
                           spp,       x0,        y,        2048.0f,  1080.0f};
      for (int trial = 0; trial < 4; ++trial) {
        // No bits, all bits, then random ones; none past the row's end.
        std::vector<std::uint64_t> words((slots + 63) / 64 + 1, 0);
        for (std::size_t i = 0; i < slots; ++i)
          if (trial == 1 || (trial > 1 && rng.next() % 3 == 0)) words[i / 64] |= 1ull << (i % 64);
        const std::uint32_t row_bits = static_cast<std::uint32_t>(trial) << 16;
        Batch fast(slots + 5), slow(slots + 5);
        // Appended after five samples already in the batch.
        const std::size_t fast_m = gather_row(row, words.data(), row_bits, fast.columns(), 5);
        const std::size_t slow_m =
            gather_row_scalar(row, words.data(), row_bits, slow.columns(), 5);
        ASSERT_EQ(fast_m, slow_m) << "spp " << spp;
        std::size_t m = 5;
        for (std::size_t slot = 0; slot < slots; ++slot) {
          if (!((words[slot / 64] >> (slot % 64)) & 1u)) continue;
          ASSERT_LT(m, slow_m);
          const auto column = static_cast<std::uint32_t>(slot / spp);
          // The definition, against the scalar path.
          EXPECT_EQ(slow.place[m], row_bits | slot);
          EXPECT_TRUE(same_bits(
              slow.x[m],
              geometry::px_to_ndc_x(static_cast<float>(x0 + column) + sx[slot], 2048.0f)));
          EXPECT_TRUE(same_bits(slow.y[m],
                                geometry::px_to_ndc_y(static_cast<float>(y) + sy[slot], 1080.0f)));
          EXPECT_TRUE(same_bits(slow.t[m], t[slot]));
          ++m;
        }
        ASSERT_EQ(m, slow_m);
        for (std::size_t j = 5; j < slow_m; ++j) {
          ASSERT_EQ(fast.place[j], slow.place[j]) << "spp " << spp << " sample " << j;
          ASSERT_TRUE(same_bits(fast.x[j], slow.x[j])) << "spp " << spp << " sample " << j;
          ASSERT_TRUE(same_bits(fast.y[j], slow.y[j])) << "spp " << spp << " sample " << j;
          ASSERT_TRUE(same_bits(fast.u[j], slow.u[j]));
          ASSERT_TRUE(same_bits(fast.v[j], slow.v[j]));
          ASSERT_TRUE(same_bits(fast.t[j], slow.t[j]));
        }
      }
    }
  }
}

TEST(GatherRow, TheVectorPathFindsEverySlotsColumn) {
  // A row of 256 pixels (raster.tile_size's limit) at every spp, every slot kept: each slot's x is
  // its own pixel's, which the float product must find at every column boundary.
  for (std::uint32_t spp = 1; spp <= 64; ++spp) {
    const std::size_t slots = std::size_t{256} * spp;
    const std::vector<float> zeros(slots + 8, 0.0f);
    const RowSamples row{
        zeros.data(), zeros.data(), zeros.data(), zeros.data(), zeros.data(), slots, spp, 0, 0,
        256.0f,       1.0f};
    std::vector<std::uint64_t> words((slots + 63) / 64 + 1, ~std::uint64_t{0});
    if (slots % 64) words[slots / 64] = (1ull << (slots % 64)) - 1;
    words.back() = 0;  // past the row
    Batch fast(slots), slow(slots);
    ASSERT_EQ(gather_row(row, words.data(), 0, fast.columns(), 0), slots);
    ASSERT_EQ(gather_row_scalar(row, words.data(), 0, slow.columns(), 0), slots);
    for (std::size_t slot = 0; slot < slots; ++slot) {
      const float x = geometry::px_to_ndc_x(static_cast<float>(slot / spp), 256.0f);
      ASSERT_TRUE(same_bits(slow.x[slot], x)) << "spp " << spp << " slot " << slot;
      ASSERT_TRUE(same_bits(fast.x[slot], x)) << "spp " << spp << " slot " << slot;
    }
  }
}

}  // namespace
}  // namespace blursim::pipeline
