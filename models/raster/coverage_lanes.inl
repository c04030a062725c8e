// The batch coverage test's kernel, Lanes samples at a time (internal to coverage.cpp, which
// includes it twice: once for the SSE2 and AVX paths, once in a region compiled for AVX-512,
// since GCC scalarises 64-byte vectors in code not itself compiled for AVX-512, inlined or not).
//
// GCC's vector extensions compute each lane with the same IEEE single-precision operation as
// scalar code, and no lane sees another. edges_at and test_edges are written out without
// branches: every expression keeps the operand order of glm's cross and dot and of test_edges, so
// the results are the same floats on every path. No header is included here: the file is read
// inside a namespace.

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
template <>
struct Vec<16> {
  using F = float __attribute__((vector_size(64)));
  using I = std::int32_t __attribute__((vector_size(64)));
};

// The helpers pass 32- and 64-byte vectors by value, which GCC warns changes the ABI without AVX
// (AVX-512); they are always inlined, so no call with that ABI exists.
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

template <int Lanes, bool Moves, bool Sheared>
[[gnu::always_inline]] inline void test_lanes(const BatchTriangle& tri, SampleBatch& batch) {
  using F4 = typename Vec<Lanes>::F;
  using I4 = typename Vec<Lanes>::I;
  constexpr bool static2d = !Moves && !Sheared;
  F4 o[3][4], d[3][4], f[3][4];  // vertex k: clip position o + t·d when moving, else f
  for (std::size_t k = 0; k < 3; ++k)
    for (int c = 0; c < 4; ++c) {
      o[k][c] = splat<F4>(tri.open[k][c]);
      d[k][c] = splat<F4>(tri.delta[k][c]);
      f[k][c] = splat<F4>(tri.fixed_clip[k][c]);
    }
  const F4 kx = splat<F4>(tri.lens.kx), ky = splat<F4>(tri.lens.ky);
  const F4 focus = splat<F4>(tri.lens.focus);
  const F4 zero = splat<F4>(0.0f), one = splat<F4>(1.0f), near = splat<F4>(tri.near);
  const I4 cull = (zero == zero) & (tri.cull ? (zero == zero) : (zero != zero));
  const I4 one_bit = -(zero == zero);
  for (std::size_t i = 0; i < batch.size; i += Lanes) {
    F4 qx[3], qy[3], qw[3], z[3], nx[3], ny[3], nz[3], orientation;
    if constexpr (static2d) {
      for (std::size_t k = 0; k < 3; ++k) {
        nx[k] = splat<F4>(tri.fixed.n[k].x), ny[k] = splat<F4>(tri.fixed.n[k].y);
        nz[k] = splat<F4>(tri.fixed.n[k].z);
        z[k] = splat<F4>(tri.fixed.z[k]);
        qw[k] = splat<F4>(tri.fixed.w[k]);
      }
      orientation = splat<F4>(tri.fixed.orientation);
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

template <int Lanes>
[[gnu::always_inline]] inline void test_lanes(const BatchTriangle& tri, SampleBatch& batch) {
  switch (tri.path) {
    case geometry::TestPath::static2d:
      test_lanes<Lanes, false, false>(tri, batch);
      break;
    case geometry::TestPath::time_only:
      test_lanes<Lanes, true, false>(tri, batch);
      break;
    case geometry::TestPath::lens_only:
      test_lanes<Lanes, false, true>(tri, batch);
      break;
    case geometry::TestPath::full5d:
      test_lanes<Lanes, true, true>(tri, batch);
      break;
  }
}
