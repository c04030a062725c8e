#include "models/raster/coverage.hpp"

#include <cstring>

#include "models/common/isa.hpp"

namespace blursim::raster {
namespace {

bool owner(const glm::vec3& n) {
  return n.x > 0.0f || (n.x == 0.0f && n.y > 0.0f);
}

}  // namespace

CoverageTester::CoverageTester(const geometry::Triangle5D& tri, float near, bool cull_back_faces)
    : tri_(tri), near_(near), cull_(cull_back_faces) {
  for (std::size_t k = 0; k < 3; ++k) {
    delta_[k] = tri_.close[k] - tri_.open[k];
    fixed_clip_[k] = tri_.vertex_at(static_cast<int>(k), tri_.t_fixed);
  }
  if (tri_.path() == geometry::TestPath::static2d) fixed_ = edges_at(0.0f, 0.0f, tri_.t_fixed);
}

TestResult CoverageTester::test_edges(const Edges& e, float x, float y, SampleHit& hit) const {
  // A zero or non-finite orientation (coincident or collinear vertices, overflow) covers nothing.
  if (!(e.orientation != 0.0f) || e.orientation != e.orientation) return TestResult::degenerate;
  std::array<float, 3> f;
  for (std::size_t i = 0; i < 3; ++i) {
    f[i] = e.n[i].x * x + e.n[i].y * y + e.n[i].z;
    if (f[i] < 0.0f || (f[i] == 0.0f && !owner(e.n[i])) || f[i] != f[i]) return TestResult::outside;
  }
  if (cull_ && e.orientation < 0.0f) return TestResult::back_facing;
  const float sum = f[0] + f[1] + f[2];
  if (!(sum > 0.0f)) return TestResult::degenerate;
  const float inv = 1.0f / sum;
  hit.b = {f[0] * inv, f[1] * inv, f[2] * inv};
  hit.w = hit.b[0] * e.w[0] + hit.b[1] * e.w[1] + hit.b[2] * e.w[2];
  if (!(hit.w > near_)) return TestResult::near_clipped;
  hit.depth = (hit.b[0] * e.z[0] + hit.b[1] * e.z[1] + hit.b[2] * e.z[2]) / hit.w;
  if (hit.depth != hit.depth) return TestResult::degenerate;
  return TestResult::covered;
}

}  // namespace blursim::raster

namespace blursim::raster {

void SampleBatch::resize(std::size_t capacity) {
  capacity = (capacity + 15) / 16 * 16;  // test_batch works on groups of up to sixteen
  for (auto* a : {&x, &y, &u, &v, &t, &b0, &b1, &b2, &depth}) a->resize(capacity);
  covered.resize(capacity);
  back_facing.resize(capacity);
}

namespace {

// What the batch kernel reads of a CoverageTester.
struct BatchTriangle {
  geometry::TestPath path;
  const std::array<glm::vec4, 3>& open;
  const std::array<glm::vec4, 3>& delta;
  const std::array<glm::vec4, 3>& fixed_clip;
  const geometry::LensShear& lens;
  float near;
  bool cull;
  const CoverageTester::Edges& fixed;
};

namespace lanes {
#include "models/raster/coverage_lanes.inl"
}  // namespace lanes

// The same kernel compiled for AVX-512 (Foundation with DQ, BW and VL, whose mask-to-vector moves
// GCC needs): width, not operations, since no fused multiply-add is enabled.
#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx512f,avx512dq,avx512bw,avx512vl"))), \
                             apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx512f,avx512dq,avx512bw,avx512vl")
#endif
namespace lanes_avx512 {
#include "models/raster/coverage_lanes.inl"

void test(const BatchTriangle& tri, SampleBatch& batch) {
  test_lanes<16>(tri, batch);
}
}  // namespace lanes_avx512
#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif

void test_sse2(const BatchTriangle& tri, SampleBatch& batch) {
  lanes::test_lanes<4>(tri, batch);
}

// Eight lanes where the CPU has AVX. AVX adds width, not operations: no fused multiply-add (that
// is FMA, not enabled here), so every lane's result is unchanged.
__attribute__((target("avx"))) void test_avx(const BatchTriangle& tri, SampleBatch& batch) {
  lanes::test_lanes<8>(tri, batch);
}

}  // namespace

void CoverageTester::test_batch(SampleBatch& batch) const {
  // The last group's unused lanes compute on zeros, whatever the previous batch left there.
  for (std::size_t i = batch.size; i % 16 != 0; ++i)
    batch.x[i] = batch.y[i] = batch.u[i] = batch.v[i] = batch.t[i] = 0.0f;
  const BatchTriangle tri{tri_.path(), tri_.open, delta_, fixed_clip_,
                          tri_.lens,   near_,     cull_,  fixed_};
  const Isa isa = active_isa();
  if (isa >= Isa::avx512)
    lanes_avx512::test(tri, batch);
  else if (isa >= Isa::avx)
    test_avx(tri, batch);
  else
    test_sse2(tri, batch);
}

}  // namespace blursim::raster
