// The skip bins of the sample buffers: the AVX2 path (when the CPU has it) gives each sample
// TriangleBounds::time_bin of its time and lens_bin of its u and v, as the scalar path does, for
// values across the bins, on their boundaries, at the ends of the ranges and beyond them (within
// what converts to an int: a sample's values never leave [-1, 1]).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "models/common/split_mix64.hpp"
#include "models/raster/bounds.hpp"
#include "sim/pipeline/sample_buffers.hpp"

namespace blursim::pipeline {
namespace {

TEST(SampleBins, BothPathsGiveTheBinsOfTheDefinition) {
  SplitMix64 rng(5);
  std::vector<float> special = {0.0f, -0.0f, 1.0f, -1.0f, 0x1.fffffep-1f, -0x1.fffffep-1f,
                                2.0f, -2.0f, 1e6f, -1e6f};
  for (int k = 0; k <= 16; ++k) {  // every bin boundary and its neighbours
    const float b = static_cast<float>(k) / 16.0f;
    for (const float x : {b, 2.0f * b - 1.0f})
      special.insert(special.end(), {x, std::nextafter(x, -2.0f), std::nextafter(x, 2.0f)});
  }
  const auto value = [&](bool lens) {
    const std::uint64_t r = rng.next();
    if (r % 4 == 0) return special[(r >> 8) % special.size()];
    const float unit = static_cast<float>(r >> 40) / static_cast<float>(std::uint64_t{1} << 24);
    return lens ? 2.0f * unit - 1.0f : unit;
  };
  for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{8},
                              std::size_t{13}, std::size_t{1000}}) {
    std::vector<float> t(n), u(n), v(n);
    for (std::size_t i = 0; i < n; ++i) t[i] = value(false), u[i] = value(true), v[i] = value(true);
    std::vector<SampleBins> fast(n), slow(n);
    bins_of(t.data(), u.data(), v.data(), n, fast.data());
    bins_of_scalar(t.data(), u.data(), v.data(), n, slow.data());
    for (std::size_t i = 0; i < n; ++i) {
      using raster::TriangleBounds;
      ASSERT_EQ(slow[i].t, TriangleBounds::time_bin(t[i]));
      ASSERT_EQ(slow[i].uv, TriangleBounds::lens_bin(u[i]) + 8 * TriangleBounds::lens_bin(v[i]));
      ASSERT_EQ(fast[i].t, slow[i].t) << "t " << t[i];
      ASSERT_EQ(fast[i].uv, slow[i].uv) << "u " << u[i] << " v " << v[i];
    }
  }
}

}  // namespace
}  // namespace blursim::pipeline
