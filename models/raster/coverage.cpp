#include "models/raster/coverage.hpp"


namespace blursim::models {
namespace {

bool owner(const glm::vec3& n) { return n.x > 0.0f || (n.x == 0.0f && n.y > 0.0f); }

}  // namespace

CoverageTester::CoverageTester(const Triangle5D& tri, float near, bool cull_back_faces)
    : tri_(tri), near_(near), cull_(cull_back_faces) {
  for (std::size_t k = 0; k < 3; ++k) {
    delta_[k] = tri_.close[k] - tri_.open[k];
    fixed_clip_[k] = tri_.vertex_at(static_cast<int>(k), tri_.t_fixed);
  }
  if (tri_.path() == TestPath::static2d) fixed_ = edges_at(0.0f, 0.0f, tri_.t_fixed);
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

}  // namespace blursim::models
