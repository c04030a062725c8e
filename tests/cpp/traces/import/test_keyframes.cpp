#include "traces/import/keyframes.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

namespace blursim::traces {
namespace {

KeyframeTrack scalar_track(Interpolation interpolation, std::vector<float> times,
                           std::vector<float> values) {
  KeyframeTrack t;
  t.times = std::move(times);
  t.values = std::move(values);
  t.width = 1;
  t.interpolation = interpolation;
  return t;
}

TEST(Keyframes, LinearInterpolatesAndClampsOutsideTheKeys) {
  const KeyframeTrack t = scalar_track(Interpolation::linear, {1.0f, 3.0f}, {10.0f, 20.0f});
  EXPECT_FLOAT_EQ(sample(t, 2.0f)[0], 15.0f);
  EXPECT_FLOAT_EQ(sample(t, 2.5f)[0], 17.5f);
  EXPECT_FLOAT_EQ(sample(t, 0.0f)[0], 10.0f);  // before the first key: hold
  EXPECT_FLOAT_EQ(sample(t, 9.0f)[0], 20.0f);  // after the last: hold, no looping
}

TEST(Keyframes, StepHoldsTheValueOfTheKeyAtOrBefore) {
  const KeyframeTrack t = scalar_track(Interpolation::step, {0.0f, 1.0f, 2.0f}, {5.0f, 6.0f, 7.0f});
  EXPECT_FLOAT_EQ(sample(t, 0.999f)[0], 5.0f);
  EXPECT_FLOAT_EQ(sample(t, 1.0f)[0], 6.0f);
  EXPECT_FLOAT_EQ(sample(t, 1.5f)[0], 6.0f);
  EXPECT_FLOAT_EQ(sample(t, 2.5f)[0], 7.0f);
}

TEST(Keyframes, CubicSplineIsTheHermiteOfAppendixC) {
  // keys at 0 and 2: (in, value, out) = (0, 1, 3) and (5, 4, 0); interval Δt = 2.
  const KeyframeTrack t =
      scalar_track(Interpolation::cubic_spline, {0.0f, 2.0f}, {0.0f, 1.0f, 3.0f, 5.0f, 4.0f, 0.0f});
  // at s = 0.5: h00 = 0.5, h10 = 0.125·Δt, h01 = 0.5, h11 = −0.125·Δt
  // p = 0.5·1 + 0.25·3 + 0.5·4 − 0.25·5 = 2.0
  EXPECT_FLOAT_EQ(sample(t, 1.0f)[0], 2.0f);
  // at s = 0.25: h00 = 0.84375, h10 = 0.140625·2, h01 = 0.15625, h11 = −0.046875·2
  // p = 0.84375 + 0.84375 + 0.625 − 0.46875 = 1.84375
  EXPECT_FLOAT_EQ(sample(t, 0.5f)[0], 1.84375f);
  EXPECT_FLOAT_EQ(sample(t, 0.0f)[0], 1.0f);  // at the keys: the values, not the tangents
  EXPECT_FLOAT_EQ(sample(t, 2.0f)[0], 4.0f);
}

TEST(Keyframes, RotationSlerpsAlongTheShorterArc) {
  KeyframeTrack t;
  t.times = {0.0f, 1.0f};
  const float h = std::sqrt(0.5f);
  // identity to 90° about z, the second written with the opposite sign (same rotation)
  t.values = {0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, -h, -h};
  t.width = 4;
  t.rotation = true;
  const std::vector<float> q = sample(t, 0.5f);  // 45° about z
  const float sign = q[3] < 0.0f ? -1.0f : 1.0f;
  EXPECT_NEAR(sign * q[2], std::sin(3.14159265f / 8.0f), 1e-6f);
  EXPECT_NEAR(sign * q[3], std::cos(3.14159265f / 8.0f), 1e-6f);
  EXPECT_NEAR(q[0], 0.0f, 1e-7f);
}

TEST(Keyframes, InvalidTracksAreNamed) {
  EXPECT_NE(std::string(keyframe_track_error(scalar_track(Interpolation::linear, {}, {}))), "");
  EXPECT_NE(std::string(keyframe_track_error(
                scalar_track(Interpolation::linear, {1.0f, 1.0f}, {0.0f, 0.0f}))),
            "");
  EXPECT_NE(std::string(keyframe_track_error(
                scalar_track(Interpolation::cubic_spline, {0.0f, 1.0f}, {0.0f, 0.0f}))),
            "");
  EXPECT_EQ(std::string(keyframe_track_error(
                scalar_track(Interpolation::linear, {0.0f, 1.0f}, {0.0f, 2.0f}))),
            "");
}

}  // namespace
}  // namespace blursim::traces
