#include "sim/pipeline/blur_scale.hpp"

#include <glm/glm.hpp>

namespace blursim::pipeline {
namespace {

void scale_shutter(traces::Frame& frame, float s) {
  const float t_open = 0.5f - 0.5f * s, t_close = 0.5f + 0.5f * s;
  for (auto& draw : frame.draws)
    for (auto& v : draw.vertices) {
      const glm::vec4 open = v.clip_open, close = v.clip_close;
      if (open == close) continue;  // mix(p, p, t) need not round back to p
      v.clip_open = glm::mix(open, close, t_open);
      v.clip_close = glm::mix(open, close, t_close);
    }
  const float open_time = frame.shutter.open_time, close_time = frame.shutter.close_time;
  frame.shutter.open_time = open_time + t_open * (close_time - open_time);
  frame.shutter.close_time = open_time + t_close * (close_time - open_time);
  // s > 0 keeps every moving vertex moving; s = 0 makes both ends the same point exactly.
  if (s == 0.0f) frame.effects.motion = false;
}

}  // namespace

void scale_blur(traces::Trace& trace, double aperture_scale, double shutter_scale) {
  for (auto& frame : trace.frames) {
    if (aperture_scale != 1.0) {
      frame.camera.lens_radius *= static_cast<float>(aperture_scale);
      frame.effects.defocus = frame.camera.lens_radius > 0.0f;
    }
    if (shutter_scale != 1.0) scale_shutter(frame, static_cast<float>(shutter_scale));
  }
}

}  // namespace blursim::pipeline
