// The named hard cases, for any camera (the grid tests use 1280×720, the pipeline tests 64×64):
// each function returns the variants of one case. Positions are in units of half the smaller
// screen side, so a case stays on screen at any size; motions that are extreme by themselves
// (1e-6 px, 1e6 px) are absolute.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "hard_scene.hpp"

namespace blursim::hard {

inline HardCamera grid_camera() {
  return HardCamera{1280.0, 720.0, 0.0, 10.0, 0.1};
}

inline double unit(const HardCamera& c) {
  return 0.5 * std::min(c.width, c.height);
}

// A triangle around the screen centre (which it contains), px from the centre.
inline std::array<glm::dvec2, 3> base_triangle(const HardCamera& c) {
  const double u = unit(c);
  return {glm::dvec2{-0.2 * u, -0.25 * u}, glm::dvec2{0.15 * u, -0.2 * u},
          glm::dvec2{-0.05 * u, 0.2 * u}};
}
inline std::array<glm::dvec2, 3> all(glm::dvec2 m) {
  return {m, m, m};
}
inline std::array<double, 3> all(double w) {
  return {w, w, w};
}
inline HardCamera with_lens(HardCamera c, double k, double focus = 10.0) {
  c.coc_scale = k;
  c.focus = focus;
  return c;
}
inline glm::dvec2 unit_vec(double x, double y) {
  return glm::dvec2{x, y} / std::hypot(x, y);
}

// A clip vertex at NDC (x, y) and depth w (x = ndc·w: any w, also 0 or negative).
inline glm::dvec4 clip(double x, double y, double w) {
  return {x * w, y * w, 0.5 * w, w};
}

inline std::vector<HardCase> cases_zero_blur(const HardCamera& cam) {
  const auto t = base_triangle(cam);
  std::vector<HardCase> v;
  v.push_back(from_screen(cam, t, all({0, 0}), all(5.0), all(5.0)));
  HardCase forced = v.back();
  forced.force_moves = true;  // effects.motion = on: moves, by exactly nothing
  v.push_back(forced);
  // A lens, every vertex exactly on the focal plane: φ = 0 exactly, however large the lens.
  for (double k : {400.0, 1e12}) {
    for (double f : {10.0, 3.0, 0.7}) {
      v.push_back(from_screen(with_lens(cam, k, f), t, all({0, 0}), all(f), all(f)));
      HardCase m = v.back();
      m.force_moves = true;
      v.push_back(m);
    }
  }
  return v;
}

inline std::vector<HardCase> cases_speed_tiny(const HardCamera& cam) {
  const auto t = base_triangle(cam);
  std::vector<HardCase> v;
  for (double s : {1e-6, 1e-8, 1e-12}) {
    v.push_back(from_screen(cam, t, all(s * unit_vec(0.6, 0.8)), all(5.0), all(5.0)));
    v.push_back(from_screen(cam, t,
                            {glm::dvec2{s, 0}, glm::dvec2{0, s}, glm::dvec2{-0.1 * s, 0.3 * s}},
                            all(5.0), all(5.0)));
    // Far off screen, where float positions are coarser than the motion.
    const double far = 1e4 * unit(cam) / 360.0;
    v.push_back(from_screen(cam, {glm::dvec2{far, 0}, glm::dvec2{far + 20, 5}, glm::dvec2{far, 30}},
                            all(s * unit_vec(1, -1)), all(5.0), all(5.0)));
  }
  // With depth motion so small it leaves the screen motion below 1e-6 px.
  v.push_back(from_screen(cam, t, all({0, 0}), all(5.0), all(5.0 * (1 + 1e-9))));
  return v;
}

inline std::vector<HardCase> cases_speed_huge(const HardCamera& cam) {
  const auto t = base_triangle(cam);
  std::vector<HardCase> v;
  for (double s : {1e6, 1e7})
    for (glm::dvec2 d : {unit_vec(0.6, -0.8), glm::dvec2{1, 0}, glm::dvec2{0, 1}})
      v.push_back(from_screen(cam, t, all(s * d), all(5.0), all(5.0)));
  // With the depth changing over the shutter too (the vertices' motions differ a little).
  v.push_back(from_screen(cam, t, all(1e6 * unit_vec(1, 2)), all(5.0), all(10.0)));
  // A near-translation: 2265 px per shutter, the vertices' motions 1e-5..1e-4 px apart (a tiny
  // hull far from 0, whose float inside test cancels).
  for (double spread : {1e-4, 3e-5, 1e-5}) {
    const glm::dvec2 m{1997.2558, 1068.4082};
    v.push_back(from_screen(
        cam, t, {m, m + spread * glm::dvec2{-0.3, 0.6}, m + spread * glm::dvec2{1.0, 1.1}},
        all(5.0), all(5.0)));
  }
  return v;
}

inline std::vector<HardCase> cases_coc_tiny(const HardCamera& cam) {
  const auto t = base_triangle(cam);
  std::vector<HardCase> v;
  v.push_back(from_screen(with_lens(cam, 1e-30), t, all({0, 0}), all(20.0), all(20.0)));
  v.push_back(from_screen(with_lens(cam, 1e-30), t, all({0, 0}), all(0.2), all(0.2)));
  // Just off the focal plane: φ = 400·(1/10 − 1/10.0001) ≈ 4e-4 px.
  v.push_back(from_screen(with_lens(cam, 400.0), t, all({0, 0}), all(10.0001), all(10.0001)));
  v.push_back(from_screen(with_lens(cam, 400.0), t, all({0, 0}), {9.9999, 10.0, 10.0001},
                          {9.9999, 10.0, 10.0001}));
  return v;
}

inline std::vector<HardCase> cases_coc_huge(const HardCamera& cam) {
  const auto t = base_triangle(cam);
  std::vector<HardCase> v;
  // φ = k·(1/10 − 1/20) = 0.05·k: 5000 px (beyond a 1280-px screen) and far beyond.
  for (double k : {1e5, 1e12, 1e30}) {
    v.push_back(from_screen(with_lens(cam, k), t, all({0, 0}), all(20.0), all(20.0)));
    v.push_back(from_screen(with_lens(cam, k), t, all({40, 25}), all(20.0), all(20.0)));
  }
  // In front of the focal plane, close to the near plane: φ = −k·(1/0.2 − 1/10).
  v.push_back(from_screen(with_lens(cam, 1e5), t, all({0, 0}), all(0.2), all(0.2)));
  v.push_back(
      from_screen(with_lens(cam, 1e5), t, all({0, 0}), {0.2, 0.15, 0.11}, {0.2, 0.15, 0.11}));
  return v;
}

inline std::vector<HardCase> cases_straddle(const HardCamera& cam) {
  const auto t = base_triangle(cam);
  const HardCamera lens = with_lens(cam, 400.0);
  std::vector<HardCase> v;
  v.push_back(from_screen(lens, t, all({0, 0}), {5, 10, 20}, {5, 10, 20}));
  v.push_back(from_screen(lens, t, all({0, 0}), {5, 20, 20}, {5, 20, 20}));
  v.push_back(from_screen(lens, t, all({0, 0}), {10, 20, 30}, {10, 20, 30}));  // a vertex on it
  v.push_back(from_screen(lens, t, all({0, 0}), {4, 6, 10}, {4, 6, 10}));
  // Crossing the focal plane during the shutter, with motion.
  v.push_back(from_screen(lens, t, all({40, 0}), all(5.0), all(20.0)));
  v.push_back(from_screen(with_lens(cam, 1e12), t, all({40, 0}), all(9.0), all(11.0)));
  return v;
}

inline std::vector<HardCase> cases_opposite_motions(const HardCamera& cam) {
  const auto t = base_triangle(cam);
  const glm::dvec2 c = (t[0] + t[1] + t[2]) / 3.0;
  std::vector<HardCase> v;
  for (double w : {0.5, 0.05, 5.0}) {  // rotation about the centroid, radians per shutter
    std::array<glm::dvec2, 3> mu;
    for (std::size_t i = 0; i < 3; ++i) mu[i] = w * glm::dvec2{-(t[i].y - c.y), t[i].x - c.x};
    v.push_back(from_screen(cam, t, mu, all(5.0), all(5.0)));
  }
  for (double z : {0.5, -0.3, 1e-3}) {  // zoom about the centroid
    std::array<glm::dvec2, 3> mu;
    for (std::size_t i = 0; i < 3; ++i) mu[i] = z * (t[i] - c);
    v.push_back(from_screen(cam, t, mu, all(5.0), all(5.0)));
  }
  // Opposite translations: the hull of the motions is a segment through 0.
  v.push_back(from_screen(cam, t, {glm::dvec2{30, 0}, glm::dvec2{-30, 0}, glm::dvec2{30, 0}},
                          all(5.0), all(5.0)));
  v.push_back(from_screen(cam, t, {glm::dvec2{30, 20}, glm::dvec2{-30, -20}, glm::dvec2{-30, -20}},
                          all(5.0), all(5.0)));
  // A zoom by depth: the triangle contains the screen centre and comes closer (clip x, y kept,
  // w halved), with a lens.
  {
    HardCase z = from_screen(with_lens(cam, 400.0), t, all({0, 0}), all(5.0), all(5.0));
    for (auto& p : z.close) p = {p.x, p.y, 0.5 * p.z, 0.5 * p.w};
    z.has_screen = false;
    v.push_back(z);
  }
  return v;
}

inline std::vector<HardCase> cases_edge_aligned(const HardCamera& cam) {
  const double u = unit(cam);
  std::vector<HardCase> v;
  // An axis-aligned edge and a slanted one; motion exactly along and across each.
  const std::array<glm::dvec2, 3> axis{glm::dvec2{-0.3 * u, 0}, glm::dvec2{0.3 * u, 0},
                                       glm::dvec2{0, 0.25 * u}};
  const auto slanted = base_triangle(cam);
  for (const auto& t : {axis, slanted}) {
    const glm::dvec2 e = glm::normalize(t[1] - t[0]), n{-e.y, e.x};
    for (double s : {40.0, 1e3}) {
      v.push_back(from_screen(cam, t, all(s * e), all(5.0), all(5.0)));
      v.push_back(from_screen(cam, t, all(s * n), all(5.0), all(5.0)));
      v.push_back(from_screen(cam, t, all(-s * n), all(5.0), all(5.0)));
    }
  }
  return v;
}

inline std::vector<HardCase> cases_coincident(const HardCamera& cam) {
  const auto t = base_triangle(cam);
  std::vector<HardCase> v;
  const std::array<glm::dvec2, 3> two{t[0], t[1], t[1]}, three{t[2], t[2], t[2]};
  v.push_back(from_screen(cam, two, all({40, 10}), all(5.0), all(5.0)));
  v.push_back(from_screen(cam, three, all({40, 10}), all(5.0), all(5.0)));
  v.push_back(from_screen(cam, three, all({0, 0}), all(5.0), all(5.0)));
  // Coincident at shutter open only, then apart; coincident motions; with a lens.
  v.push_back(from_screen(cam, two, {glm::dvec2{40, 0}, glm::dvec2{40, 0}, glm::dvec2{60, 30}},
                          all(5.0), all(5.0)));
  v.push_back(from_screen(with_lens(cam, 400.0), two, all({40, 10}), all(20.0), all(20.0)));
  v.push_back(from_screen(with_lens(cam, 400.0), three, all({40, 10}), {20, 20, 20}, {25, 25, 25}));
  return v;
}

inline std::vector<HardCase> cases_slivers(const HardCamera& cam) {
  const double u = unit(cam);
  const glm::dvec2 a{-0.3 * u, -0.1 * u}, b{0.3 * u, 0.1 * u};
  const glm::dvec2 mid = 0.5 * (a + b), n = glm::normalize(glm::dvec2{-(b - a).y, (b - a).x});
  std::vector<HardCase> v;
  for (double h : {0.0, 1e-6, 1e-3}) {
    const std::array<glm::dvec2, 3> t{a, b, mid + h * n};
    v.push_back(from_screen(cam, t, all({40, -10}), all(5.0), all(5.0)));
    v.push_back(from_screen(with_lens(cam, 400.0), t, all({0, 0}), {20, 21, 22}, {20, 21, 22}));
  }
  // Motions along one line through 0, of very different speeds (a receding sliver): the hull is
  // a sliver pointing at 0 from 28 px away, at several angles.
  for (double angle : {0.0, 0.3, 0.921215, 2.0, -1.2}) {
    const glm::dvec2 d{std::cos(angle), std::sin(angle)}, side{-d.y, d.x};
    v.push_back(from_screen(cam, {a, b, mid},
                            {27.8 * d + 1e-3 * side, 451.0 * d, 7e6 * d - 2e-2 * side}, all(5.0),
                            all(5.0)));
  }
  // A needle: one edge 1e-4 px long; and motions whose hull is a sliver (collinear, off 0).
  v.push_back(from_screen(cam, {a, a + glm::dvec2{1e-4, 0}, b}, all({40, 10}), all(5.0), all(5.0)));
  v.push_back(from_screen(cam, {a, b, mid},
                          {glm::dvec2{40, -10}, glm::dvec2{40, 0}, glm::dvec2{40, 10}}, all(5.0),
                          all(5.0)));
  v.push_back(from_screen(cam, {a, b, mid},
                          {glm::dvec2{40, -10}, glm::dvec2{40, 10}, glm::dvec2{40, 1e-6}}, all(5.0),
                          all(5.0)));
  return v;
}

inline std::vector<HardCase> cases_behind_at_open(const HardCamera& cam) {
  std::vector<HardCase> v;
  const double n = cam.near;
  for (double w0 : {-2.0, -1e-3, n, n * (1 - 1e-7)}) {
    // Vertex 0 behind the camera (or on the near plane) at t = 0 only; every other end at w = 5.
    const std::array<glm::dvec4, 3> open{clip(-0.3, 0.2, w0), clip(0.2, 0.25, 5), clip(0, -0.3, 5)};
    const std::array<glm::dvec4, 3> close{clip(-0.2, 0.2, 5), clip(0.3, 0.25, 5),
                                          clip(0.1, -0.3, 5)};
    v.push_back(from_clip(cam, open, close));
    v.push_back(from_clip(with_lens(cam, 400.0), open, close));
  }
  return v;
}

inline std::vector<HardCase> cases_w_zero(const HardCamera& cam) {
  std::vector<HardCase> v;
  const glm::dvec4 at_inf{0.3, -0.2, 0.0, 0.0}, origin{0, 0, 0, 0};
  const std::array<glm::dvec4, 3> moving_open{at_inf, clip(0.2, 0.25, 5), clip(0, -0.3, 5)};
  const std::array<glm::dvec4, 3> moving_close{clip(-0.2, 0.2, 5), clip(0.3, 0.25, 5),
                                               clip(0.1, -0.3, 5)};
  v.push_back(from_clip(cam, moving_open, moving_close));
  v.push_back(from_clip(with_lens(cam, 400.0), moving_open, moving_close));
  // w = 0 at both ends (a static vertex at infinity); the clip-space origin itself.
  const std::array<glm::dvec4, 3> still{at_inf, clip(0.2, 0.25, 5), clip(0, -0.3, 5)};
  v.push_back(from_clip(cam, still, still));
  v.push_back(from_clip(with_lens(cam, 400.0), still, still));
  const std::array<glm::dvec4, 3> zero{origin, clip(0.2, 0.25, 5), clip(0, -0.3, 5)};
  v.push_back(from_clip(with_lens(cam, 400.0), zero, zero));
  v.push_back(from_clip(cam, zero, moving_close));
  HardCamera no_near = cam;
  no_near.near = 0.0;  // near = 0: w = 0 is exactly on it
  v.push_back(from_clip(with_lens(no_near, 400.0), moving_open, moving_close));
  return v;
}

inline std::vector<HardCase> cases_float_limits(const HardCamera& cam) {
  std::vector<HardCase> v;
  const HardCamera lens = with_lens(cam, 400.0);
  // Everything ~1e30 (moderate ratios): an ordinary triangle far along a scaled ray.
  {
    std::array<glm::dvec4, 3> o{clip(-0.2, 0.1, 1e30), clip(0.2, 0.1, 1e30), clip(0, -0.2, 1e30)};
    std::array<glm::dvec4, 3> c{clip(-0.1, 0.1, 1e30), clip(0.3, 0.1, 1e30), clip(0.1, -0.2, 1e30)};
    v.push_back(from_clip(cam, o, c));
    v.push_back(from_clip(lens, o, c));
  }
  // x/w beyond float range on screen (3e38 at w = 1), and a motion of 6e32 px.
  for (double x : {3e38, 1e30}) {
    std::array<glm::dvec4, 3> o{glm::dvec4{x, 0.1, 0.5, 1}, clip(0.2, 0.1, 1), clip(0, -0.2, 1)};
    std::array<glm::dvec4, 3> c{glm::dvec4{x * 0.5, 0.2, 0.5, 1}, clip(0.2, 0.1, 1),
                                clip(0, -0.2, 1)};
    v.push_back(from_clip(cam, o, c));
    v.push_back(from_clip(lens, o, c));
  }
  {
    std::array<glm::dvec4, 3> o{glm::dvec4{1e30, 1e30, 0.5, 1}, glm::dvec4{-1e30, 2e30, 0.5, 1},
                                glm::dvec4{1e30, -3e38, 0.5, 1}};
    std::array<glm::dvec4, 3> c{glm::dvec4{2e30, 1e30, 0.5, 1}, glm::dvec4{-1e30, 3e30, 0.5, 1},
                                glm::dvec4{3e38, -3e38, 0.5, 1}};
    v.push_back(from_clip(cam, o, c));
  }
  // Very far (w = 3e38) and very large lenses.
  {
    std::array<glm::dvec4, 3> o{clip(-0.2, 0.1, 3e38), clip(0.2, 0.1, 3e38), clip(0, -0.2, 3e38)};
    std::array<glm::dvec4, 3> c{clip(-0.1, 0.1, 3e38), clip(0.3, 0.1, 3e38), clip(0.1, -0.2, 3e38)};
    v.push_back(from_clip(lens, o, c));
    v.push_back(from_clip(with_lens(cam, 3e38), o, c));
  }
  // Reference vertices 3e38 px off the centre (valid, finite), moving diagonally: the grid
  // origin, a dot product with a diagonal e∥, is beyond float range.
  for (double s : {3e38, -3e38}) {
    const std::array<glm::dvec2, 3> far{glm::dvec2{s, s}, glm::dvec2{s * 0.999, s},
                                        glm::dvec2{s, s * 0.999}};
    v.push_back(
        from_screen(cam, far, all(std::abs(s) * 1e-3 * unit_vec(1, 1)), all(1.0), all(1.0)));
  }
  const auto t = base_triangle(cam);
  v.push_back(from_screen(with_lens(cam, 3e38), t, all({0, 0}), all(20.0), all(20.0)));
  v.push_back(from_screen(with_lens(cam, 3e38), t, all({40, 0}), all(0.2), all(0.2)));
  v.push_back(from_screen(with_lens(cam, 3e38, 3e38), t, all({40, 0}), all(0.2), all(1e30)));
  // A CoC scale beyond float range (the pipeline's W/2·P00·a overflows for a = 2e37), with a
  // vertex exactly on the focal plane (φ = 0·∞ there).
  v.push_back(from_screen(with_lens(cam, HUGE_VAL), t, all({0, 0}), {10, 20, 30}, {10, 20, 30}));
  v.push_back(from_screen(with_lens(cam, HUGE_VAL), t, all({40, 0}), all(20.0), all(20.0)));
  return v;
}

inline std::vector<HardCase> cases_denormals(const HardCamera& cam) {
  std::vector<HardCase> v;
  const double d = 1e-40;
  // Denormal clip coordinates at w = 1: screen motions of ~1e-37 px.
  {
    std::array<glm::dvec4, 3> o{glm::dvec4{d, -d, 0.5, 1}, glm::dvec4{2 * d, d, 0.5, 1},
                                glm::dvec4{0, 3 * d, 0.5, 1}};
    std::array<glm::dvec4, 3> c{glm::dvec4{3 * d, -d, 0.5, 1}, glm::dvec4{4 * d, d, 0.5, 1},
                                glm::dvec4{2 * d, 3 * d, 0.5, 1}};
    v.push_back(from_clip(cam, o, c));
    v.push_back(from_clip(with_lens(cam, 400.0), o, c));
  }
  // Denormal depths with the near plane at 0 and at a denormal.
  for (double n : {0.0, 1e-41}) {
    HardCamera c0 = cam;
    c0.near = n;
    std::array<glm::dvec4, 3> o{clip(-0.2, 0.1, d), clip(0.2, 0.1, d), clip(0, -0.2, d)};
    std::array<glm::dvec4, 3> c{clip(-0.1, 0.1, d), clip(0.3, 0.1, d), clip(0.1, -0.2, d)};
    v.push_back(from_clip(c0, o, c));
    v.push_back(from_clip(with_lens(c0, 400.0), o, c));
    // Denormal at the open end only: x/w overflows float.
    std::array<glm::dvec4, 3> c1{clip(-0.1, 0.1, 1), clip(0.3, 0.1, 1), clip(0.1, -0.2, 1)};
    v.push_back(from_clip(c0, o, c1));
    v.push_back(from_clip(with_lens(c0, 400.0, d), o, c1));  // and a denormal focus distance
    v.push_back(from_clip(with_lens(c0, d, d), o, o));
  }
  // Denormal lens and motions.
  const auto t = base_triangle(cam);
  v.push_back(from_screen(with_lens(cam, d), t, all({0, 0}), all(20.0), all(20.0)));
  v.push_back(from_screen(cam, t, all({d, -d}), all(5.0), all(5.0)));
  return v;
}

// Inputs an earlier sweep found float bugs with, exactly (hex floats), each with its own camera
// and parameters (the sweep draws them): the regression cases of the fixes in aas_setup.cpp.
inline std::vector<HardCase> cases_found_by_the_sweep() {
  std::vector<HardCase> v;
  auto p = [](float x, float y, float w) { return glm::dvec4{x, y, 0.5 * double(w), w}; };
  // A near-translation far off-axis (2265 px per shutter, the vertices 1e-4 px apart): the
  // inside test's cross(a, b) cancelled and float put 0 inside the hull (d∥ = 1 for 8).
  {
    HardCase c = from_clip(HardCamera{64, 64, 0.00220611076, 718865.487, 10},
                           {p(0x1.68bf3p+12f, -0x1.128028p+10f, 0x1.fc5786p+13f),
                            p(0x1.c1c44cp+12f, -0x1.d0fb34p+10f, 0x1.fc5786p+13f),
                            p(0x1.9541acp+12f, -0x1.71be92p+10f, 0x1.fc5786p+13f)},
                           {p(0x1.f29098p+19f, -0x1.09bad4p+19f, 0x1.fc5786p+13f),
                            p(0x1.f346p+19f, -0x1.0a1bdep+19f, 0x1.fc5af4p+13f),
                            p(0x1.f2e99cp+19f, -0x1.09ea74p+19f, 0x1.fc5784p+13f)});
    c.params.f_shutter = 1.54755f;
    c.params.f_aperture = 0.517326f;
    v.push_back(c);
  }
  // Collinear motions of 28, 451 and 7e6 px (a receding sliver), turned by 0.921215 rad: the
  // hull's three edge signs are noise and float put 0 inside it (d∥ = 1 for 2.76).
  {
    HardCase c = from_clip(HardCamera{64, 64, 0.0, 0.215501213, 0.001},
                           {p(-0x1.c7fe44p-6f, -0x1.666494p-4f, 0x1.b958b4p-3f),
                            p(-0x1.c80d0cp-6f, -0x1.66648cp-4f, 0x1.b958b4p-3f),
                            p(-0x1.c80ad6p-6f, -0x1.6663ep-4f, 0x1.b958b4p-3f)},
                           {p(-0x1.c7fe44p-6f, 0x1.7a2ab4p+1f, 0x1.b958b4p-3f),
                            p(-0x1.c80d18p-6f, 0x1.6f7378p+15f, 0x1.b958cp-3f),
                            p(-0x1.c80ad6p-6f, 0x1.992df8p-4f, 0x1.b958b4p-3f)});
    c.params.f_shutter = 5.04321f;
    c.params.f_aperture = 2.11661f;
    c.params.max_spacing = 64.0f;
    v.push_back(c);
    v.push_back(rotated(c, 0.921215));
  }
  return v;
}

}  // namespace blursim::hard

// The case families the pipeline's stability suites (test_*pipeline_cases.cpp) each run with
// their own checks, as X(test name, case function): one list, so that a new family reaches every
// shading mode. The families with blur at its limits, and without any, are listed apart for the
// suites that check more on them.
#define BLURSIM_HARD_CASE_FAMILIES(X)                             \
  X(SpeedTowardsZero, cases_speed_tiny)                           \
  X(CocTowardsZero, cases_coc_tiny)                               \
  X(StraddlingTheFocalPlane, cases_straddle)                      \
  X(OppositeVertexMotions, cases_opposite_motions)                \
  X(MotionParallelAndPerpendicularToAnEdge, cases_edge_aligned)   \
  X(CoincidentVertices, cases_coincident)                         \
  X(Slivers, cases_slivers)                                       \
  X(VertexBehindTheCameraAtShutterOpenOnly, cases_behind_at_open) \
  X(VertexExactlyAtWZero, cases_w_zero)                           \
  X(CoordinatesNearTheFloatLimits, cases_float_limits)            \
  X(Denormals, cases_denormals)
#define BLURSIM_HARD_CASE_FAMILIES_HUGE_BLUR(X) \
  X(SpeedTowardsInfinity, cases_speed_huge)     \
  X(CocLargerThanTheScreen, cases_coc_huge)
