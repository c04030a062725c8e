#include "models/shading/aas_setup.hpp"

#include <algorithm>
#include <cmath>

#include "models/shading/counted_float.hpp"

namespace blursim::models {
namespace {

// Unqualified calls find std:: for float and double, and the counting overloads by ADL.
template <class T>
T sqrt_of(T x) {
  using std::sqrt;
  return sqrt(x);
}
template <class T>
T abs_of(T x) {
  using std::abs;
  return abs(x);
}
template <class T>
T min_of(T a, T b) {
  using std::min;
  return min(a, b);
}
template <class T>
T max_of(T a, T b) {
  using std::max;
  return max(a, b);
}
template <class T>
bool finite(T x) {
  using std::isfinite;
  return isfinite(x);
}

template <class T>
T cross(T ax, T ay, T bx, T by) {
  return ax * by - ay * bx;
}

// The point of segment [a, b] nearest to the origin, and its squared distance.
template <class T>
void nearest_on_segment(T ax, T ay, T bx, T by, T& px, T& py, T& dist2) {
  const T dx = bx - ax, dy = by - ay;
  const T dd = dx * dx + dy * dy;
  T t = T(0.0f);
  if (dd > T(0.0f)) t = min_of(max_of(-(ax * dx + ay * dy) / dd, T(0.0f)), T(1.0f));
  px = ax + t * dx;
  py = ay + t * dy;
  dist2 = px * px + py * py;
}

// Clamps a spacing 0.5/ω into [1, d_max] without dividing by a zero or tiny ω.
template <class T>
T spacing_for(T omega, T d_max) {
  const T d = omega * d_max > T(0.5f) ? T(0.5f) / omega : d_max;
  return max_of(d, T(1.0f));
}

}  // namespace

template <class T>
HullNearest<T> hull_nearest_to_origin(const std::array<T, 3>& xs, const std::array<T, 3>& ys) {
  HullNearest<T> out;
  // Inside test: the origin is inside (or on) a non-degenerate triangle iff it is on the inner
  // side of all three edges; cross(b − a, 0 − a) = cross(a, b).
  const T o = cross(xs[1] - xs[0], ys[1] - ys[0], xs[2] - xs[0], ys[2] - ys[0]);
  const T c0 = cross(xs[0], ys[0], xs[1], ys[1]);
  const T c1 = cross(xs[1], ys[1], xs[2], ys[2]);
  const T c2 = cross(xs[2], ys[2], xs[0], ys[0]);
  const bool inside = o > T(0.0f)   ? c0 >= T(0.0f) && c1 >= T(0.0f) && c2 >= T(0.0f)
                      : o < T(0.0f) ? c0 <= T(0.0f) && c1 <= T(0.0f) && c2 <= T(0.0f)
                                    : false;
  if (inside) return out;
  // Outside (or degenerate: a segment or a point): the nearest point is on an edge.
  T best = T(0.0f);
  for (int e = 0; e < 3; ++e) {
    const int a = e, b = (e + 1) % 3;
    T px, py, d2;
    nearest_on_segment(xs[static_cast<std::size_t>(a)], ys[static_cast<std::size_t>(a)],
                       xs[static_cast<std::size_t>(b)], ys[static_cast<std::size_t>(b)], px, py, d2);
    if (e == 0 || d2 < best) {
      best = d2;
      out.x = px;
      out.y = py;
    }
  }
  out.distance = sqrt_of(best);
  return out;
}

template <class T>
T slab_extent(T rho, T cos_theta, T sin_theta, T h) {
  if (rho * cos_theta <= h) return rho;  // the disk's extreme point along e∥ is inside the slab
  // Otherwise the extreme is where the slab's boundary meets the circle.
  return h * cos_theta + sqrt_of(max_of(rho * rho - h * h, T(0.0f))) * sin_theta;
}

template <class T>
AasSetupT<T> aas_setup(const AasPrimitive& prim, const AasCamera& cam, const AasParams& params) {
  AasSetupT<T> out;
  const T near(cam.near);
  const T omega_r(params.pixel_bound);

  // Defocus: φ(w) = k·(1/F − 1/w) is increasing in w, and w over the primitive and the shutter
  // lies in [max(w_min, near), w_max] (w is linear in t per vertex, so its extremes are at the
  // shutter ends; the part nearer than the near plane is never rasterized). The smallest |φ| over
  // that interval is 0 if it straddles the focal plane, else the smaller end.
  out.rho = omega_r;
  if (prim.defocused && cam.coc_scale > 0.0f) {
    T w_min(prim.open[0].w), w_max(prim.open[0].w);
    for (std::size_t i = 0; i < 3; ++i) {
      if (i > 0) {
        w_min = min_of(w_min, T(prim.open[i].w));
        w_max = max_of(w_max, T(prim.open[i].w));
      }
      if (prim.moves) {
        w_min = min_of(w_min, T(prim.close[i].w));
        w_max = max_of(w_max, T(prim.close[i].w));
      }
    }
    const T k(cam.coc_scale), inv_f(1.0f / cam.focus);
    if (w_max > near) {
      const T w_lo = max_of(w_min, near);
      const T phi_lo = k * (inv_f - T(1.0f) / w_lo);
      const T phi_hi = k * (inv_f - T(1.0f) / w_max);
      const bool straddles = phi_lo <= T(0.0f) && phi_hi >= T(0.0f);
      out.phi_min = straddles ? T(0.0f) : min_of(abs_of(phi_lo), abs_of(phi_hi));
      const T f_a(params.f_aperture);
      if (out.phi_min * omega_r > f_a) out.rho = f_a / out.phi_min;
    }
  }
  out.omega_par = out.rho;

  // Motion: per-vertex screen motion over the shutter at the lens centre.
  if (prim.moves) {
    std::array<T, 3> mx{}, my{};
    const T half_w(0.5f * cam.width), half_h(0.5f * cam.height);
    bool usable = true;
    bool any_motion = false;
    for (std::size_t i = 0; i < 3 && usable; ++i) {
      const T w0(prim.open[i].w), w1(prim.close[i].w);
      if (!(w0 > near) || !(w1 > near)) {
        usable = false;
        break;
      }
      const T r0 = T(1.0f) / w0, r1 = T(1.0f) / w1;
      mx[i] = (T(prim.close[i].x) * r1 - T(prim.open[i].x) * r0) * half_w;
      my[i] = (T(prim.open[i].y) * r0 - T(prim.close[i].y) * r1) * half_h;  // screen y is down
      if (!finite(mx[i]) || !finite(my[i])) usable = false;
      any_motion = any_motion || !(mx[i] == T(0.0f)) || !(my[i] == T(0.0f));
    }
    if (!usable) {
      out.motion_fallback = true;
    } else if (any_motion) {
      const HullNearest<T> nearest = hull_nearest_to_origin(mx, my);
      out.s_min = nearest.distance;
      if (!(out.s_min > T(0.0f)) || !finite(out.s_min)) {
        out.s_min = T(0.0f);
        out.isotropic_fallback = true;
      } else {
        out.e_par_x = nearest.x / out.s_min;
        out.e_par_y = nearest.y / out.s_min;
        // The cone around e∥ that holds the hull holds its vertices; every vertex is on the far
        // side of the line through the nearest point, so the half-angle is below 90°.
        T cos_delta(1.0f);
        for (std::size_t i = 0; i < 3; ++i) {
          const T len = sqrt_of(mx[i] * mx[i] + my[i] * my[i]);
          if (len > T(0.0f))  // (a vertex whose motion underflows points along no direction)
            cos_delta = min_of(cos_delta, (mx[i] * out.e_par_x + my[i] * out.e_par_y) / len);
        }
        out.cos_delta = max_of(cos_delta, T(0.0f));
        const T sin_delta = sqrt_of(max_of(T(1.0f) - out.cos_delta * out.cos_delta, T(0.0f)));
        // The shutter's support for speed s is the slab |ω·μ| ≤ f_S, of half-width f_S/s: the
        // slowest motion gives the widest slab. Test before dividing: a tiny s_min means h ≥ ρ.
        const T f_s(params.f_shutter);
        if (out.rho * out.cos_delta * out.s_min > f_s)
          out.omega_par = slab_extent(out.rho, out.cos_delta, sin_delta, f_s / out.s_min);
      }
    }
  }

  const T d_max(params.max_spacing);
  out.d_par = spacing_for(out.omega_par, d_max);
  out.d_perp = spacing_for(out.rho, d_max);
  out.anisotropic = !(out.d_par == out.d_perp);
  if (!out.anisotropic) {  // an isotropic grid needs no rotation: keep it axis-aligned
    out.e_par_x = T(1.0f);
    out.e_par_y = T(0.0f);
  }

  // Origin: the reference triangle's bounding-box corner in the grid frame.
  for (std::size_t i = 0; i < 3; ++i) {
    const T sx(prim.reference_screen[i].x), sy(prim.reference_screen[i].y);
    const T a = sx * out.e_par_x + sy * out.e_par_y;
    const T b = sy * out.e_par_x - sx * out.e_par_y;
    out.origin_par = i == 0 ? a : min_of(out.origin_par, a);
    out.origin_perp = i == 0 ? b : min_of(out.origin_perp, b);
  }
  return out;
}

#define BLURSIM_AAS_INSTANTIATE(T)                                                          \
  template AasSetupT<T> aas_setup<T>(const AasPrimitive&, const AasCamera&, const AasParams&); \
  template HullNearest<T> hull_nearest_to_origin<T>(const std::array<T, 3>&,                   \
                                                    const std::array<T, 3>&);                 \
  template T slab_extent<T>(T, T, T, T);
BLURSIM_AAS_INSTANTIATE(float)
BLURSIM_AAS_INSTANTIATE(double)
BLURSIM_AAS_INSTANTIATE(CountedFloat)
#undef BLURSIM_AAS_INSTANTIATE

}  // namespace blursim::models
