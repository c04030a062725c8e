#include "models/raster/coverage.hpp"

#include <glm/geometric.hpp>

namespace blursim::models {
namespace {

bool owner(const glm::vec3& n) { return n.x > 0.0f || (n.x == 0.0f && n.y > 0.0f); }

}  // namespace

CoverageTester::CoverageTester(const Triangle5D& tri, float near, bool cull_back_faces)
    : tri_(tri), near_(near), cull_(cull_back_faces) {
  if (tri_.path() == TestPath::static2d) fixed_ = edges_at(0.0f, 0.0f, tri_.t_fixed);
}

CoverageTester::Edges CoverageTester::edges_at(float u, float v, float t) const {
  Edges e;
  std::array<glm::vec3, 3> q;
  for (int i = 0; i < 3; ++i) {
    const glm::vec4 p = tri_.vertex_at(i, t);
    const auto k = static_cast<std::size_t>(i);
    q[k] = tri_.defocused ? sheared_xyw(p, u, v, tri_.lens) : glm::vec3(p.x, p.y, p.w);
    e.z[k] = p.z;
    e.w[k] = p.w;
  }
  e.n = {glm::cross(q[1], q[2]), glm::cross(q[2], q[0]), glm::cross(q[0], q[1])};
  e.orientation = glm::dot(q[0], e.n[0]);
  if (e.orientation < 0.0f)
    for (auto& n : e.n) n = -n;
  for (std::size_t i = 0; i < 3; ++i) e.owns[i] = owner(e.n[i]);
  return e;
}

TestResult CoverageTester::test_edges(const Edges& e, float x, float y, SampleHit& hit) const {
  // A zero or non-finite orientation (coincident or collinear vertices, overflow) covers nothing.
  if (!(e.orientation != 0.0f) || e.orientation != e.orientation) return TestResult::degenerate;
  std::array<float, 3> f;
  for (std::size_t i = 0; i < 3; ++i) {
    f[i] = e.n[i].x * x + e.n[i].y * y + e.n[i].z;
    if (f[i] < 0.0f || (f[i] == 0.0f && !e.owns[i]) || f[i] != f[i]) return TestResult::outside;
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
