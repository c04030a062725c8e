// Small textures for the shader tests, built in memory.
#pragma once

#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "traces/format/trace.hpp"

namespace blursim::test {

// An rgba32f texture whose texel (x, y) is f(x, y).
inline traces::Texture float_texture(
    std::uint32_t w, std::uint32_t h,
    const std::function<glm::vec4(std::uint32_t, std::uint32_t)>& f) {
  traces::Texture t;
  t.name = "test_" + std::to_string(w) + "x" + std::to_string(h);
  t.width = w;
  t.height = h;
  t.format = traces::TexelFormat::rgba32f;
  t.texels.resize(std::size_t{w} * h * 16);
  for (std::uint32_t y = 0; y < h; ++y) {
    for (std::uint32_t x = 0; x < w; ++x) {
      const glm::vec4 c = f(x, y);
      const float rgba[4] = {c.r, c.g, c.b, c.a};
      std::memcpy(t.texels.data() + (std::size_t{y} * w + x) * 16, rgba, sizeof rgba);
    }
  }
  return t;
}

// A grey rgba32f texture: r = g = b = f(x, y), a = 1.
inline traces::Texture grey_texture(std::uint32_t w, std::uint32_t h,
                                    const std::function<float(std::uint32_t, std::uint32_t)>& f) {
  return float_texture(w, h, [&](std::uint32_t x, std::uint32_t y) {
    const float v = f(x, y);
    return glm::vec4(v, v, v, 1.0f);
  });
}

inline traces::Sampler sampler_of(traces::WrapMode wrap,
                                  traces::FilterMode filter = traces::FilterMode::linear) {
  traces::Sampler s;
  s.wrap_s = wrap;
  s.wrap_t = wrap;
  s.mag_filter = filter;
  s.min_filter = filter;
  return s;
}

}  // namespace blursim::test
