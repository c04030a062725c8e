// The coverage test of MODEL.md §3: 2D-homogeneous edge functions on the lens-sheared clip
// vertices at the sample's (u, v, t), with no division and no clipping, so vertices behind the
// camera and triangles crossing w = 0 during the shutter are handled exactly.
//
// For a sample s = (x_ndc, y_ndc, 1) and sheared vertices qᵢ = (x', y', w):
//   D = det[q0, q1, q2] (the orientation), eᵢ = s · (q_j × q_k) for (i, j, k) cyclic.
// s = Σ λᵢ qᵢ with λᵢ = eᵢ / D; the surface point is s / Σλ, in front of the eye iff Σλ > 0, on
// the triangle iff every λᵢ ≥ 0. So: covered iff D ≠ 0 and every eᵢ has the sign of D (ties by
// the owner rule below), and the interpolated w is beyond the near plane. bᵢ = eᵢ / Σe are the
// perspective-correct barycentrics.
//
// Owner (tie) rule: with n = sign(D)·(q_j × q_k) = (a, b, c), a sample exactly on the edge
// (e = 0) is covered iff a > 0, or a = 0 and b > 0. Two triangles sharing an edge compute exactly
// negated normals (IEEE products commute, differences negate exactly, no FMA contraction), so
// exactly one owns each sample on it: watertight in 5D as in 2D.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "models/geometry/triangle5d.hpp"

namespace blursim::raster {

struct SampleHit {
  std::array<float, 3> b{};  // perspective-correct barycentrics at the sample's (u, v, t)
  float depth = 0.0f;        // z / w
  float w = 0.0f;
};

enum class TestResult : std::uint8_t { covered, outside, back_facing, degenerate, near_clipped };

// Samples for CoverageTester::test_batch, one array per quantity so that the compiler can run
// the test on several samples at once. The caller fills the inputs of samples [0, size).
struct SampleBatch {
  void resize(std::size_t capacity);
  std::size_t size = 0;
  std::vector<float> x, y, u, v, t;                 // in: NDC position, lens point, time
  std::vector<float> b0, b1, b2, depth;             // out: SampleHit::b and depth where covered
  std::vector<std::uint32_t> covered, back_facing;  // out: the TestResult, where it matters
};

class CoverageTester {
 public:
  CoverageTester(const geometry::Triangle5D& tri, float near, bool cull_back_faces);

  // Tests one sample at NDC (x, y) and lens/time (u, v, t).
  TestResult test(float x_ndc, float y_ndc, float u, float v, float t, SampleHit& hit) const {
    if (tri_.path() == geometry::TestPath::static2d) return test_edges(fixed_, x_ndc, y_ndc, hit);
    return test_edges(edges_at(u, v, t), x_ndc, y_ndc, hit);
  }

  // test() on every sample of the batch: covered[i] is 1 iff test() returns covered (b and depth
  // then equal its hit's), back_facing[i] iff it returns back_facing. Bit-identical to test():
  // the same float operations in the same order, only without branches.
  void test_batch(SampleBatch& batch) const;

  const geometry::Triangle5D& triangle() const { return tri_; }

  struct Edges {
    std::array<glm::vec3, 3> n;  // sign-normalised edge normals
    std::array<float, 3> z;      // vertex z (unchanged by the shear)
    std::array<float, 3> w;      // vertex w
    float orientation = 0.0f;    // D, before normalisation
  };
  // The edges at (u, v, t); public for the brute-force tests and benchmarks. Inline: this is the
  // inner loop of the rasterizer.
  Edges edges_at(float u, float v, float t) const {
    Edges e;
    std::array<glm::vec3, 3> q;
    for (std::size_t k = 0; k < 3; ++k) {
      const glm::vec4 p = tri_.moves ? tri_.open[k] + t * delta_[k] : fixed_clip_[k];
      q[k] = tri_.defocused ? geometry::sheared_xyw(p, u, v, tri_.lens) : glm::vec3(p.x, p.y, p.w);
      e.z[k] = p.z;
      e.w[k] = p.w;
    }
    e.n = {glm::cross(q[1], q[2]), glm::cross(q[2], q[0]), glm::cross(q[0], q[1])};
    e.orientation = glm::dot(q[0], e.n[0]);
    if (e.orientation < 0.0f)
      for (auto& n : e.n) n = -n;
    return e;
  }

 private:
  TestResult test_edges(const Edges& e, float x, float y, SampleHit& hit) const;

  geometry::Triangle5D tri_;
  std::array<glm::vec4, 3> delta_;       // close − open: p(t) = open + t·delta (MODEL.md §1)
  std::array<glm::vec4, 3> fixed_clip_;  // positions at t_fixed, when the triangle does not move
  float near_;
  bool cull_;
  Edges fixed_;  // the static 2D path's edges, computed once
};

}  // namespace blursim::raster
