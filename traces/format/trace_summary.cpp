#include "traces/format/trace_summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace blursim::traces {

glm::dvec2 screen_position_px(const glm::vec4& clip, std::uint32_t width, std::uint32_t height) {
  const double w = clip.w;
  return {(clip.x / w * 0.5 + 0.5) * width, (0.5 - clip.y / w * 0.5) * height};
}

double coc_radius_px(double w, const Camera& camera, std::uint32_t width) {
  return 0.5 * width * camera.proj_x * camera.lens_radius * (1.0 / camera.focus_distance - 1.0 / w);
}

FrameSummary summarize(const Frame& frame) {
  FrameSummary summary;
  summary.draws = frame.draws.size();
  const float near = frame.camera.near;
  double motion_sum = 0.0;
  double coc_min = std::numeric_limits<double>::infinity();
  double coc_max = 0.0;
  for (const Draw& draw : frame.draws) {
    summary.triangles += draw.indices.size() / 3;
    summary.vertices += draw.vertices.size();
    for (const Vertex& v : draw.vertices) {
      const bool open_visible = v.clip_open.w > near;
      const bool close_visible = v.clip_close.w > near;
      if (open_visible && close_visible) {
        const glm::dvec2 s0 = screen_position_px(v.clip_open, frame.width, frame.height);
        const glm::dvec2 s1 = screen_position_px(v.clip_close, frame.width, frame.height);
        const double moved = std::hypot(s1.x - s0.x, s1.y - s0.y);
        ++summary.motion.vertices;
        motion_sum += moved;
        summary.motion.max_px = std::max(summary.motion.max_px, moved);
      }
      for (const auto& [visible, w] :
           {std::pair{open_visible, v.clip_open.w}, std::pair{close_visible, v.clip_close.w}}) {
        if (!visible) continue;
        const double radius = std::abs(coc_radius_px(w, frame.camera, frame.width));
        ++summary.coc.positions;
        coc_min = std::min(coc_min, radius);
        coc_max = std::max(coc_max, radius);
      }
    }
  }
  if (summary.motion.vertices > 0) {
    summary.motion.mean_px = motion_sum / static_cast<double>(summary.motion.vertices);
  }
  if (summary.coc.positions > 0) {
    summary.coc.min_px = coc_min;
    summary.coc.max_px = coc_max;
  }
  return summary;
}

}  // namespace blursim::traces
