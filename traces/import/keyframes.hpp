// Sampling a glTF animation sampler's keyframes at one time (glTF 2.0 §3.11 and Appendix C):
// STEP, LINEAR (spherical linear for rotations) and CUBICSPLINE (cubic Hermite with the stored
// in- and out-tangents scaled by the keyframe interval). Pure functions, no tinygltf.
#pragma once

#include <cstddef>
#include <vector>

namespace blursim::traces {

enum class Interpolation { step, linear, cubic_spline };

// A track: `width` floats per keyframe value (3 for translation, 4 for a rotation quaternion
// (x,y,z,w), the morph-target count for weights). For cubic_spline every keyframe stores three
// values in the order in-tangent, value, out-tangent.
struct KeyframeTrack {
  std::vector<float> times;   // strictly increasing, seconds
  std::vector<float> values;  // times.size() · width (· 3 for cubic_spline)
  std::size_t width = 0;
  Interpolation interpolation = Interpolation::linear;
  bool rotation = false;  // quaternion output: slerp for LINEAR, normalised results
};

// The track's value at time t; before the first keyframe it holds the first value, after the
// last the last (the glTF rule: no extrapolation, no looping). Precondition: the track is valid
// (see keyframe_track_error).
std::vector<float> sample(const KeyframeTrack& track, float t);

// Empty if the track is usable, else what is wrong with it (for an error message).
const char* keyframe_track_error(const KeyframeTrack& track);

}  // namespace blursim::traces
