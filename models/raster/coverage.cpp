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
  capacity = (capacity + 7) / 8 * 8;  // test_batch works on groups of up to eight
  for (auto* a : {&x, &y, &u, &v, &t, &b0, &b1, &b2, &depth}) a->resize(capacity);
  covered.resize(capacity);
  back_facing.resize(capacity);
}

void CoverageTester::test_batch(SampleBatch& batch) const {
  // The last group's unused lanes compute on zeros, whatever the previous batch left there.
  for (std::size_t i = batch.size; i % 8 != 0; ++i)
    batch.x[i] = batch.y[i] = batch.u[i] = batch.v[i] = batch.t[i] = 0.0f;
  if (active_isa() >= Isa::avx)
    test_batch_avx(batch);
  else
    test_batch_sse2(batch);
}

void CoverageTester::test_batch_sse2(SampleBatch& batch) const {
  switch (tri_.path()) {
    case geometry::TestPath::static2d:
      test_batch_of<4, false, false>(batch);
      break;
    case geometry::TestPath::time_only:
      test_batch_of<4, true, false>(batch);
      break;
    case geometry::TestPath::lens_only:
      test_batch_of<4, false, true>(batch);
      break;
    case geometry::TestPath::full5d:
      test_batch_of<4, true, true>(batch);
      break;
  }
}

// The same code eight lanes wide where the CPU has AVX. AVX adds width, not operations: no
// fused multiply-add (that is FMA, not enabled here), so every lane's result is unchanged.
__attribute__((target("avx"))) void CoverageTester::test_batch_avx(SampleBatch& batch) const {
  switch (tri_.path()) {
    case geometry::TestPath::static2d:
      test_batch_of<8, false, false>(batch);
      break;
    case geometry::TestPath::time_only:
      test_batch_of<8, true, false>(batch);
      break;
    case geometry::TestPath::lens_only:
      test_batch_of<8, false, true>(batch);
      break;
    case geometry::TestPath::full5d:
      test_batch_of<8, true, true>(batch);
      break;
  }
}

namespace {

// Lanes samples at a time: GCC's vector extensions compute each lane with the same IEEE
// single-precision operation as scalar code, and no lane sees another. Everything is inlined
// into test_batch_sse2 or test_batch_avx, so it is compiled for the CPU each of those targets.
template <int Lanes>
struct Vec;
template <>
struct Vec<4> {
  using F = float __attribute__((vector_size(16)));
  using I = std::int32_t __attribute__((vector_size(16)));
};
template <>
struct Vec<8> {
  using F = float __attribute__((vector_size(32)));
  using I = std::int32_t __attribute__((vector_size(32)));
};

// The helpers pass 32-byte vectors by value, which GCC warns changes the ABI without AVX; they
// are always inlined, so no call with that ABI exists.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
template <class V>
[[gnu::always_inline]] inline V load(const float* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <class V>
[[gnu::always_inline]] inline void store(void* p, V v) {
  std::memcpy(p, &v, sizeof v);
}
template <class V>
[[gnu::always_inline]] inline V splat(float s) {
  V v;
  for (std::size_t i = 0; i < sizeof v / sizeof s; ++i) v[i] = s;
  return v;
}

}  // namespace

// edges_at and test_edges written out for Lanes samples without branches: every expression
// keeps the operand order of glm's cross and dot and of test_edges, so the results are the same
// floats.
template <int Lanes, bool Moves, bool Sheared>
[[gnu::always_inline]] inline void CoverageTester::test_batch_of(SampleBatch& batch) const {
  using F4 = typename Vec<Lanes>::F;
  using I4 = typename Vec<Lanes>::I;
  constexpr bool static2d = !Moves && !Sheared;
  F4 o[3][4], d[3][4], f[3][4];  // vertex k: clip position o + t·d when moving, else f
  for (std::size_t k = 0; k < 3; ++k)
    for (int c = 0; c < 4; ++c) {
      o[k][c] = splat<F4>(tri_.open[k][c]);
      d[k][c] = splat<F4>(delta_[k][c]);
      f[k][c] = splat<F4>(fixed_clip_[k][c]);
    }
  const F4 kx = splat<F4>(tri_.lens.kx), ky = splat<F4>(tri_.lens.ky);
  const F4 focus = splat<F4>(tri_.lens.focus);
  const F4 zero = splat<F4>(0.0f), one = splat<F4>(1.0f), near = splat<F4>(near_);
  const I4 cull = (zero == zero) & (cull_ ? (zero == zero) : (zero != zero));
  const I4 one_bit = -(zero == zero);
  for (std::size_t i = 0; i < batch.size; i += Lanes) {
    F4 qx[3], qy[3], qw[3], z[3], nx[3], ny[3], nz[3], orientation;
    if constexpr (static2d) {
      for (std::size_t k = 0; k < 3; ++k) {
        nx[k] = splat<F4>(fixed_.n[k].x), ny[k] = splat<F4>(fixed_.n[k].y);
        nz[k] = splat<F4>(fixed_.n[k].z);
        z[k] = splat<F4>(fixed_.z[k]);
        qw[k] = splat<F4>(fixed_.w[k]);
      }
      orientation = splat<F4>(fixed_.orientation);
    } else {
      const F4 t = load<F4>(&batch.t[i]);
      const F4 u = load<F4>(&batch.u[i]);
      const F4 v = load<F4>(&batch.v[i]);
      for (std::size_t k = 0; k < 3; ++k) {
        F4 p[4];
        for (int c = 0; c < 4; ++c) p[c] = Moves ? o[k][c] + t * d[k][c] : f[k][c];
        if constexpr (Sheared) {
          const F4 dist = p[3] - focus;
          qx[k] = p[0] + u * kx * dist;
          qy[k] = p[1] + v * ky * dist;
        } else {
          qx[k] = p[0], qy[k] = p[1];
        }
        qw[k] = p[3];
        z[k] = p[2];
      }
      for (std::size_t k = 0; k < 3; ++k) {  // n[k] = cross(q[k+1], q[k+2])
        const std::size_t a = (k + 1) % 3, b = (k + 2) % 3;
        nx[k] = qy[a] * qw[b] - qy[b] * qw[a];
        ny[k] = qw[a] * qx[b] - qw[b] * qx[a];
        nz[k] = qx[a] * qy[b] - qx[b] * qy[a];
      }
      orientation = qx[0] * nx[0] + qy[0] * ny[0] + qw[0] * nz[0];
      const I4 flip = orientation < zero;
      for (std::size_t k = 0; k < 3; ++k) {
        nx[k] = flip ? -nx[k] : nx[k];
        ny[k] = flip ? -ny[k] : ny[k];
        nz[k] = flip ? -nz[k] : nz[k];
      }
    }
    const F4 x = load<F4>(&batch.x[i]), y = load<F4>(&batch.y[i]);
    I4 inside = (orientation != zero) & (orientation == orientation);
    F4 e[3];
    for (std::size_t k = 0; k < 3; ++k) {
      e[k] = nx[k] * x + ny[k] * y + nz[k];
      const I4 owns = (nx[k] > zero) | ((nx[k] == zero) & (ny[k] > zero));
      inside &= ~((e[k] < zero) | ((e[k] == zero) & ~owns) | (e[k] != e[k]));
    }
    const I4 back = inside & cull & (orientation < zero);
    const F4 sum = e[0] + e[1] + e[2];
    const F4 inv = one / sum;
    const F4 b0 = e[0] * inv, b1 = e[1] * inv, b2 = e[2] * inv;
    const F4 w = b0 * qw[0] + b1 * qw[1] + b2 * qw[2];
    const F4 depth = (b0 * z[0] + b1 * z[1] + b2 * z[2]) / w;
    store(&batch.b0[i], b0);
    store(&batch.b1[i], b1);
    store(&batch.b2[i], b2);
    store(&batch.depth[i], depth);
    store(&batch.covered[i],
          inside & ~back & (sum > zero) & (w > near) & (depth == depth) & one_bit);
    store(&batch.back_facing[i], back & one_bit);
  }
}
#pragma GCC diagnostic pop

}  // namespace blursim::raster
