#include "traces/import/keyframes.hpp"

#include <algorithm>
#include <cmath>

namespace blursim::traces {
namespace {

std::vector<float> value_at(const KeyframeTrack& track, std::size_t key) {
  // cubic_spline keyframes are (in-tangent, value, out-tangent): the value is the middle one
  const std::size_t stride = track.interpolation == Interpolation::cubic_spline ? 3 : 1;
  const std::size_t begin = (key * stride + (stride == 3 ? 1 : 0)) * track.width;
  return {track.values.begin() + static_cast<std::ptrdiff_t>(begin),
          track.values.begin() + static_cast<std::ptrdiff_t>(begin + track.width)};
}

void normalize(std::vector<float>& q) {
  float length_squared = 0.0f;
  for (float c : q) length_squared += c * c;
  if (length_squared > 0.0f) {
    const float inverse = 1.0f / std::sqrt(length_squared);
    for (float& c : q) c *= inverse;
  }
}

// Spherical linear interpolation of unit quaternions along the shorter arc (Appendix C).
std::vector<float> slerp(std::vector<float> a, std::vector<float> b, float s) {
  normalize(a);
  normalize(b);
  float d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  if (d < 0.0f) {
    for (float& c : b) c = -c;
    d = -d;
  }
  std::vector<float> out(4);
  if (d > 0.9995f) {  // nearly parallel: sin(θ) → 0, so lerp and renormalise
    for (std::size_t i = 0; i < 4; ++i) out[i] = a[i] + s * (b[i] - a[i]);
  } else {
    const float theta = std::acos(d);
    const float wa = std::sin((1.0f - s) * theta) / std::sin(theta);
    const float wb = std::sin(s * theta) / std::sin(theta);
    for (std::size_t i = 0; i < 4; ++i) out[i] = wa * a[i] + wb * b[i];
  }
  normalize(out);
  return out;
}

}  // namespace

const char* keyframe_track_error(const KeyframeTrack& track) {
  if (track.times.empty()) return "the sampler has no keyframes";
  if (track.width == 0) return "the sampler output has no components";
  if (track.rotation && track.width != 4) return "a rotation output must have 4 components";
  const std::size_t per_key = track.interpolation == Interpolation::cubic_spline ? 3 : 1;
  if (track.values.size() != track.times.size() * per_key * track.width) {
    return per_key == 3 ? "CUBICSPLINE output count must be 3 × the input count × the width"
                        : "output count must equal input count × the width";
  }
  for (std::size_t i = 0; i < track.times.size(); ++i) {
    if (!std::isfinite(track.times[i])) return "keyframe times must be finite";
    if (i > 0 && !(track.times[i] > track.times[i - 1])) {
      return "keyframe times must be strictly increasing";
    }
  }
  for (float v : track.values) {
    if (!std::isfinite(v)) return "keyframe values must be finite";
  }
  return "";
}

std::vector<float> sample(const KeyframeTrack& track, float t) {
  const std::vector<float>& times = track.times;
  if (t <= times.front()) return value_at(track, 0);
  if (t >= times.back()) return value_at(track, times.size() - 1);
  // the keyframe interval [k, k+1) that holds t
  const auto upper = std::upper_bound(times.begin(), times.end(), t);
  const auto k = static_cast<std::size_t>(upper - times.begin()) - 1;
  if (track.interpolation == Interpolation::step) return value_at(track, k);

  const float interval = times[k + 1] - times[k];
  const float s = (t - times[k]) / interval;
  std::vector<float> out(track.width);
  if (track.interpolation == Interpolation::linear) {
    const std::vector<float> a = value_at(track, k);
    const std::vector<float> b = value_at(track, k + 1);
    if (track.rotation) return slerp(a, b, s);
    for (std::size_t i = 0; i < track.width; ++i) out[i] = a[i] + s * (b[i] - a[i]);
    return out;
  }
  // CUBICSPLINE (Appendix C): p(s) = (2s³−3s²+1)·v_k + (s³−2s²+s)·Δt·b_k + (−2s³+3s²)·v_k+1
  //                                 + (s³−s²)·Δt·a_k+1, b = out-tangent, a = in-tangent
  const std::size_t w = track.width;
  const float* key0 = track.values.data() + 3 * k * w;
  const float* key1 = track.values.data() + 3 * (k + 1) * w;
  const float s2 = s * s;
  const float s3 = s2 * s;
  const float h00 = 2.0f * s3 - 3.0f * s2 + 1.0f;
  const float h10 = (s3 - 2.0f * s2 + s) * interval;
  const float h01 = -2.0f * s3 + 3.0f * s2;
  const float h11 = (s3 - s2) * interval;
  for (std::size_t i = 0; i < w; ++i) {
    const float v0 = key0[w + i];
    const float out_tangent0 = key0[2 * w + i];
    const float in_tangent1 = key1[i];
    const float v1 = key1[w + i];
    out[i] = h00 * v0 + h10 * out_tangent0 + h01 * v1 + h11 * in_tangent1;
  }
  if (track.rotation) normalize(out);
  return out;
}

}  // namespace blursim::traces
