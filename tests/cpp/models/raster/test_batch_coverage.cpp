// CoverageTester::test_batch against test(), sample by sample and bit for bit: the rasterizer's
// batch path must decide coverage, back-facing, barycentrics and depth exactly as the scalar test
// does, on every triangle family (static, moving, defocused, behind the camera, crossing w = 0,
// degenerate) and for every batch length (so the lanes past a multiple of the vector width are
// exercised too), on every vectorised path this CPU has (SSE2 4, AVX 8, AVX-512 16 lanes).
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "models/common/isa.hpp"
#include "models/raster/coverage.hpp"
#include "random_geometry.hpp"

namespace blursim::test {
namespace {

bool same_bits(float a, float b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

class BatchCoverage : public ::testing::TestWithParam<Isa> {
 protected:
  void SetUp() override {
    if (GetParam() > detected_isa()) GTEST_SKIP() << "this CPU lacks " << isa_name(GetParam());
    limit_isa(GetParam());
  }
  void TearDown() override { limit_isa(kWidestIsa); }
};

TEST_P(BatchCoverage, EverySampleAsTheScalarTestDecidesIt) {
  GeometryRng rng(2026);
  raster::SampleBatch batch;
  std::size_t covered = 0, back = 0, total = 0;
  for (int n = 0; n < 1500; ++n) {
    const geometry::Triangle5D tri = rng.triangle();
    const bool cull = rng.chance(0.5);
    const raster::CoverageTester tester(tri, 0.05f, cull);
    const std::size_t size = static_cast<std::size_t>(rng.integer(1, 53));
    batch.resize(size);
    batch.size = size;
    for (std::size_t i = 0; i < size; ++i)
      rng.sample(tri, batch.x[i], batch.y[i], batch.u[i], batch.v[i], batch.t[i]);
    tester.test_batch(batch);
    for (std::size_t i = 0; i < size; ++i) {
      raster::SampleHit hit;
      const auto r = tester.test(batch.x[i], batch.y[i], batch.u[i], batch.v[i], batch.t[i], hit);
      const bool is_covered = r == raster::TestResult::covered;
      ASSERT_EQ(batch.covered[i] != 0, is_covered) << "triangle " << n << ", sample " << i;
      ASSERT_EQ(batch.back_facing[i] != 0, r == raster::TestResult::back_facing)
          << "triangle " << n << ", sample " << i;
      ++total;
      if (r == raster::TestResult::back_facing) ++back;
      if (!is_covered) continue;
      ++covered;
      EXPECT_TRUE(same_bits(batch.b0[i], hit.b[0]) && same_bits(batch.b1[i], hit.b[1]) &&
                  same_bits(batch.b2[i], hit.b[2]) && same_bits(batch.depth[i], hit.depth))
          << "triangle " << n << ", sample " << i;
    }
  }
  // The families must have produced both answers in quantity, or the test proves little.
  EXPECT_GT(covered, total / 10);
  EXPECT_GT(back, 0u);
}

INSTANTIATE_TEST_SUITE_P(Isas, BatchCoverage, ::testing::ValuesIn(kAllIsas),
                         [](const auto& p) { return std::string(isa_name(p.param)); });

}  // namespace
}  // namespace blursim::test
