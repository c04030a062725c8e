#include "traces/format/trace_summary.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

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

namespace {

// The area of a screen triangle within the viewport [0, W] × [0, H] (Sutherland–Hodgman clip
// against the four sides, then the shoelace formula). Each side adds at most one vertex, so the
// polygon stays within a fixed array: no allocation per triangle.
double area_on_screen(const std::array<glm::dvec2, 3>& tri, double width, double height) {
  struct Polygon {
    std::array<glm::dvec2, 8> at;
    std::size_t size = 0;
  };
  const auto shoelace = [](const auto& points, std::size_t n) {
    double twice = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const glm::dvec2 a = points[i], b = points[(i + 1) % n];
      twice += a.x * b.y - b.x * a.y;
    }
    return 0.5 * std::abs(twice);
  };
  // Wholly inside, every side keeps the three vertices as they are.
  const auto in_view = [&](glm::dvec2 p) {
    return p.x >= 0.0 && p.x <= width && p.y >= 0.0 && p.y <= height;
  };
  if (in_view(tri[0]) && in_view(tri[1]) && in_view(tri[2])) return shoelace(tri, tri.size());
  Polygon poly, next;
  std::copy(tri.begin(), tri.end(), poly.at.begin());
  poly.size = tri.size();
  const auto clip = [&](auto inside, auto cross_at) {
    next.size = 0;
    for (std::size_t i = 0; i < poly.size; ++i) {
      const glm::dvec2 a = poly.at[i], b = poly.at[(i + 1) % poly.size];
      if (inside(a)) next.at[next.size++] = a;
      if (inside(a) != inside(b)) next.at[next.size++] = cross_at(a, b);
    }
    std::swap(poly, next);
  };
  const auto at_x = [](double x) {
    return [x](glm::dvec2 a, glm::dvec2 b) {
      return glm::dvec2{x, a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x)};
    };
  };
  const auto at_y = [](double y) {
    return [y](glm::dvec2 a, glm::dvec2 b) {
      return glm::dvec2{a.x + (b.x - a.x) * (y - a.y) / (b.y - a.y), y};
    };
  };
  clip([](glm::dvec2 p) { return p.x >= 0.0; }, at_x(0.0));
  clip([&](glm::dvec2 p) { return p.x <= width; }, at_x(width));
  clip([](glm::dvec2 p) { return p.y >= 0.0; }, at_y(0.0));
  clip([&](glm::dvec2 p) { return p.y <= height; }, at_y(height));
  return shoelace(poly.at, poly.size);
}

}  // namespace

// By selection rather than a sort: each order statistic is one value, whatever the order of
// equal ones.
Quantiles quantiles_of(std::vector<double> values) {
  Quantiles q;
  if (values.empty()) return q;
  const auto index = [&](double p) {
    return static_cast<std::ptrdiff_t>(p * static_cast<double>(values.size() - 1));
  };
  const auto begin = values.begin(), end = values.end();
  const auto mid = begin + index(0.5);
  std::nth_element(begin, mid, end);
  q.p50 = *mid;
  const auto low = begin + index(0.1), high = begin + index(0.9);
  std::nth_element(begin, low, mid);  // the values before mid are the smaller ones
  q.p10 = *low;
  if (high != mid) std::nth_element(mid + 1, high, end);
  q.p90 = *high;
  q.max = *std::max_element(high, end);
  return q;
}

// The (value, area) pairs are sorted together: std::sort makes the same comparisons and moves
// as on an array of indices compared by value, so equal values come in the same order and the
// sum is the same, without a random access per comparison.
double area_median(const std::vector<double>& values, const std::vector<double>& areas) {
  std::vector<std::pair<double, double>> pairs(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) pairs[i] = {values[i], areas[i]};
  std::sort(pairs.begin(), pairs.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  const double total = std::accumulate(areas.begin(), areas.end(), 0.0);
  double sum = 0.0;
  for (const auto& [value, area] : pairs) {
    sum += area;
    if (sum >= 0.5 * total) return value;
  }
  return pairs.empty() ? 0.0 : pairs.back().first;
}

BlurRegime blur_regime(const Frame& frame, std::uint32_t width, std::uint32_t height) {
  BlurRegime regime;
  std::vector<double> motion, coc, area, on_screen;
  const float near = frame.camera.near;
  // What a triangle needs of each vertex, found once per vertex rather than once per triangle
  // that uses it (about six in a mesh): its screen motion, the sum of its two depths and its
  // position at mid-shutter. A triangle then sums its vertices' in their order, as before.
  struct Projected {
    glm::dvec2 mid;
    double moved, w_sum;
    bool in_front;
  };
  std::vector<Projected> at;
  for (const Draw& draw : frame.draws) {
    at.resize(draw.vertices.size());
    for (std::size_t i = 0; i < draw.vertices.size(); ++i) {
      const Vertex& v = draw.vertices[i];
      const glm::dvec2 s0 = screen_position_px(v.clip_open, width, height);
      const glm::dvec2 s1 = screen_position_px(v.clip_close, width, height);
      at[i] = {screen_position_px(0.5f * (v.clip_open + v.clip_close), width, height),
               std::hypot(s1.x - s0.x, s1.y - s0.y),
               static_cast<double>(v.clip_open.w) + static_cast<double>(v.clip_close.w),
               v.clip_open.w > near && v.clip_close.w > near};
    }
    for (std::size_t k = 0; k + 2 < draw.indices.size(); k += 3) {
      std::array<const Projected*, 3> v{};
      bool visible = true;
      for (std::size_t i = 0; i < 3; ++i) {
        const std::uint32_t index = draw.indices[k + i];
        if (index >= draw.vertices.size()) {
          visible = false;
          break;
        }
        v[i] = &at[index];
        visible = visible && v[i]->in_front;
      }
      if (!visible) continue;
      double moved = 0.0, w_sum = 0.0;
      std::array<glm::dvec2, 3> mid{};
      for (std::size_t i = 0; i < 3; ++i) {
        moved += v[i]->moved;
        w_sum += v[i]->w_sum;
        mid[i] = v[i]->mid;
      }
      const double a = 0.5 * std::abs((mid[1].x - mid[0].x) * (mid[2].y - mid[0].y) -
                                      (mid[2].x - mid[0].x) * (mid[1].y - mid[0].y));
      const double blur = std::abs(coc_radius_px(w_sum / 6.0, frame.camera, width));
      if (!std::isfinite(moved) || !std::isfinite(a) || !std::isfinite(blur)) continue;
      motion.push_back(moved / 3.0);
      coc.push_back(blur);
      area.push_back(a);
      on_screen.push_back(area_on_screen(mid, width, height));
    }
  }
  regime.triangles = motion.size();
  regime.motion_px_area_median = area_median(motion, on_screen);
  regime.coc_px_area_median = area_median(coc, on_screen);
  regime.motion_px = quantiles_of(std::move(motion));
  regime.coc_px = quantiles_of(std::move(coc));
  regime.area_px2 = quantiles_of(std::move(area));
  return regime;
}

}  // namespace blursim::traces
