// An independent, double-precision coverage reference for the 5D coverage tests (MODEL.md §1, §3).
//
// The thin lens as a camera: lens point (u, v) sees the sample through the primary ray
//   X(τ) = O + τ·d,  O = (u·kx·F, v·ky·F, 0),  d = (x_ndc − u·kx, y_ndc − v·ky, 1)
// in (x, y, w) clip coordinates. (Its lens-sheared image x' = x + u·kx·(w − F) is τ·(x_ndc, y_ndc,
// 1): the ray is exactly the set of points whose sheared projection is the sample.) The parameter τ
// is the clip w of the point. The sample sees the triangle iff the ray meets it at barycentrics β ≥
// 0 with τ > near, which we solve with a Möller–Trumbore style 3×3 system in double precision.
//
// Independently, `band` reports how close the sample is to a decision boundary, from the
// homogeneous edge values det[q_j, q_k, s] of the sheared vertices q, each relative to the float
// magnitudes that entered it, and the orientation and near-plane margins. A float implementation
// may legitimately disagree with this reference only inside that band.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "models/geometry/triangle5d.hpp"

namespace blursim::test {

struct Vec3d {
  double x = 0, y = 0, z = 0;
};
inline Vec3d operator-(Vec3d a, Vec3d b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline Vec3d cross(Vec3d a, Vec3d b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double dot(Vec3d a, Vec3d b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline double norm(Vec3d a) {
  return std::sqrt(dot(a, a));
}

struct RefSample {
  double x_ndc, y_ndc, u, v, t;
};

struct RefResult {
  bool covered = false;
  std::array<double, 3> b{};  // barycentrics of the hit point (valid when covered)
  double w = 0;               // clip w of the hit point
  double depth = 0;           // z / w
  // Relative distances to the decision boundaries (edges, orientation, near plane); the smallest
  // is `margin`. A float test may differ from this reference only where margin is tiny.
  double margin = 0;
  double orientation = 0;  // det[q0, q1, q2] in double
};

// The vertex i of the triangle in double, at the time the triangle is evaluated at.
inline std::array<double, 4> ref_vertex(const geometry::Triangle5D& tri, int i, double t) {
  const auto k = static_cast<std::size_t>(i);
  const double tt = tri.moves ? t : static_cast<double>(tri.t_fixed);
  const glm::vec4 a = tri.open[k], b = tri.close[k];
  std::array<double, 4> p{};
  for (int c = 0; c < 4; ++c)
    p[static_cast<std::size_t>(c)] =
        static_cast<double>(a[c]) * (1.0 - tt) + static_cast<double>(b[c]) * tt;
  return p;
}

// Reference coverage of `tri` at `s`, with the near plane and back-face culling.
inline RefResult reference_cover(const geometry::Triangle5D& tri, const RefSample& s, double near,
                                 bool cull_back_faces) {
  const bool lens = tri.defocused;
  const double kx = lens ? static_cast<double>(tri.lens.kx) : 0.0;
  const double ky = lens ? static_cast<double>(tri.lens.ky) : 0.0;
  const double F = static_cast<double>(tri.lens.focus);
  const double u = lens ? s.u : 0.0, v = lens ? s.v : 0.0;

  std::array<Vec3d, 3> p;       // unsheared (x, y, w)
  std::array<Vec3d, 3> q;       // sheared (x', y', w)
  std::array<double, 3> z{};    // clip z
  std::array<double, 3> mag{};  // float magnitude of each sheared vertex, for the band
  for (int i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const auto v4 = ref_vertex(tri, i, s.t);
    p[k] = {v4[0], v4[1], v4[3]};
    z[k] = v4[2];
    q[k] = {v4[0] + u * kx * (v4[3] - F), v4[1] + v * ky * (v4[3] - F), v4[3]};
    const auto& a = tri.open[k];
    const auto& b = tri.close[k];
    auto m = [](float x0, float x1) { return std::fabs(double{x0}) + std::fabs(double{x1}); };
    const double mw = m(a.w, b.w);
    const double mx = m(a.x, b.x) + std::fabs(u * kx) * (mw + F);
    const double my = m(a.y, b.y) + std::fabs(v * ky) * (mw + F);
    mag[k] = std::sqrt(mx * mx + my * my + mw * mw);
  }

  RefResult r;
  // Band: homogeneous edge values relative to their float magnitudes.
  const Vec3d sv{s.x_ndc, s.y_ndc, 1.0};
  const double ns = norm(sv);
  const double D = dot(q[0], cross(q[1], q[2]));
  r.orientation = D;
  double margin = std::fabs(D) / (mag[0] * mag[1] * mag[2] + 1e-300);
  for (int i = 0; i < 3; ++i) {
    const auto j = static_cast<std::size_t>((i + 1) % 3), k = static_cast<std::size_t>((i + 2) % 3);
    const double e = dot(sv, cross(q[j], q[k]));
    margin = std::min(margin, std::fabs(e) / (ns * mag[j] * mag[k] + 1e-300));
  }

  // The primary ray of lens point (u, v) and the triangle p0 p1 p2 in (x, y, w).
  const Vec3d O{u * kx * F, v * ky * F, 0.0};
  const Vec3d d{s.x_ndc - u * kx, s.y_ndc - v * ky, 1.0};
  const Vec3d e1 = p[1] - p[0], e2 = p[2] - p[0];
  const Vec3d h = cross(d, e2);
  const double det = dot(e1, h);  // = −det[e1, e2, d]... zero when the ray is parallel
  const double wmax = std::max({std::fabs(p[0].z), std::fabs(p[1].z), std::fabs(p[2].z)});
  if (det == 0.0) {
    r.margin = 0.0;
    return r;
  }
  const Vec3d o = O - p[0];
  const double b1 = dot(o, h) / det;
  const Vec3d qv = cross(o, e1);
  const double b2 = dot(d, qv) / det;
  const double tau = dot(e2, qv) / det;
  const double b0 = 1.0 - b1 - b2;
  margin = std::min(margin, std::fabs(tau - near) / (wmax + near));
  r.margin = margin;
  r.b = {b0, b1, b2};
  r.w = tau;
  if (!(b0 >= 0 && b1 >= 0 && b2 >= 0 && tau > near)) return r;
  // Orientation of the sheared triangle as seen by this sample: det[q0, q1, q2] (sign only).
  if (D == 0.0) return r;
  if (cull_back_faces && D < 0.0) return r;
  r.covered = true;
  r.depth = (b0 * z[0] + b1 * z[1] + b2 * z[2]) / tau;
  return r;
}

// The homogeneous reference of MODEL.md §3 (λ = Cramer's solution of s = Σλᵢqᵢ), used only to
// cross-check the ray form above: covered iff λ ≥ 0, Σλ > 0 and w = 1/Σλ > near.
inline bool homogeneous_cover(const geometry::Triangle5D& tri, const RefSample& s, double near) {
  const bool lens = tri.defocused;
  const double kx = lens ? static_cast<double>(tri.lens.kx) : 0.0;
  const double ky = lens ? static_cast<double>(tri.lens.ky) : 0.0;
  const double F = static_cast<double>(tri.lens.focus);
  const double u = lens ? s.u : 0.0, v = lens ? s.v : 0.0;
  std::array<Vec3d, 3> q;
  for (int i = 0; i < 3; ++i) {
    const auto v4 = ref_vertex(tri, i, s.t);
    q[static_cast<std::size_t>(i)] = {v4[0] + u * kx * (v4[3] - F), v4[1] + v * ky * (v4[3] - F),
                                      v4[3]};
  }
  const Vec3d sv{s.x_ndc, s.y_ndc, 1.0};
  const double D = dot(q[0], cross(q[1], q[2]));
  if (D == 0.0) return false;
  const double l0 = dot(sv, cross(q[1], q[2])) / D;
  const double l1 = dot(sv, cross(q[2], q[0])) / D;
  const double l2 = dot(sv, cross(q[0], q[1])) / D;
  const double sum = l0 + l1 + l2;
  return l0 >= 0 && l1 >= 0 && l2 >= 0 && sum > 0 && 1.0 / sum > near;
}

}  // namespace blursim::test
