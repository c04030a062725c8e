// Small traces that exercise every field of the format, and a bitwise comparison of two traces.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

#include "traces/format/trace.hpp"

namespace blursim::traces::test {

inline Vertex make_vertex(glm::vec4 open, glm::vec4 close) {
  Vertex v;
  v.clip_open = open;
  v.clip_close = close;
  return v;
}

inline Texture make_texture(std::string name, std::uint32_t width, std::uint32_t height,
                            TexelFormat format) {
  Texture t;
  t.name = std::move(name);
  t.width = width;
  t.height = height;
  t.format = format;
  const std::size_t texel = format == TexelFormat::rgba32f ? 16 : 4;
  t.texels.resize(std::size_t{width} * height * texel);
  if (format == TexelFormat::rgba32f) {
    for (std::size_t i = 0; i < t.texels.size() / 4; ++i) {
      const float value = 0.25f * static_cast<float>(i) - 1.0f;
      std::memcpy(t.texels.data() + 4 * i, &value, 4);
    }
  } else {
    for (std::size_t i = 0; i < t.texels.size(); ++i)
      t.texels[i] = static_cast<std::uint8_t>(i * 37);
  }
  return t;
}

// A draw of `triangles` triangles in a strip-like fan, with motion and some awkward floats.
inline Draw make_draw(std::string name, std::uint32_t material, std::uint32_t triangles) {
  Draw d;
  d.name = std::move(name);
  d.material = material;
  for (std::uint32_t i = 0; i < triangles + 2; ++i) {
    const float x = 0.1f * static_cast<float>(i);
    Vertex v = make_vertex({x, -x, 0.5f, 1.0f + x}, {x + 0.05f, -x, 0.5f, 1.1f + x});
    v.normal = {0.0f, std::sin(x), std::cos(x)};
    v.uv = {x, 1.0f - x};
    v.color = {1.0f, 0.5f, 0.25f, 1.0f};
    d.vertices.push_back(v);
  }
  for (std::uint32_t t = 0; t < triangles; ++t)
    d.indices.insert(d.indices.end(), {0, t + 1, t + 2});
  // Values a text format would lose: negative zero, a denormal, w behind the camera (valid).
  d.vertices[0].clip_open.z = -0.0f;
  d.vertices[0].uv.x = std::numeric_limits<float>::denorm_min();
  d.vertices[1].clip_close.w = -0.5f;
  d.vertices[1].clip_open.y = 1.0f / 3.0f;
  return d;
}

inline Frame make_frame(std::uint32_t seed) {
  Frame f;
  f.width = 64 + seed;
  f.height = 48;
  f.spp = 16;
  f.camera = {1.5f, 2.0f, 0.1f, 0.05f, 3.0f};
  f.shutter = {0.0f,
               1.0f / 48.0f,
               traces::ShutterShape::tapered_box,
               0.2f,
               traces::ApertureShape::tapered_disk,
               0.1f};
  f.light = {{0.0f, 0.6f, 0.8f}, {1.0f, 0.9f, 0.8f}, {0.05f, 0.05f, 0.1f}};
  f.effects = {true, seed % 2 == 0};
  f.background = {0.1f, 0.2f, 0.3f};
  f.textures.push_back(make_texture("albedo", 4, 3, TexelFormat::rgba8_srgb));
  f.textures.push_back(make_texture("hdr", 2, 5, TexelFormat::rgba32f));
  Material unlit;
  unlit.name = "unlit";
  unlit.shader = ShaderKind::unlit;
  unlit.base_color = {0.9f, 0.8f, 0.7f, 1.0f};
  unlit.base_color_texture = 0;
  unlit.sampler = {WrapMode::clamp_to_edge, WrapMode::mirrored_repeat, FilterMode::nearest,
                   FilterMode::linear};
  Material lambert;
  lambert.name = "lambert";
  lambert.base_color_texture = 1;
  Material pattern;
  pattern.name = "checker stripes";
  pattern.shader = ShaderKind::pattern;
  pattern.pattern_frequency = 37.5f;
  pattern.alu_ops_per_quad = 300;
  f.materials = {unlit, lambert, pattern};
  f.draws.push_back(make_draw("floor", 0, 4));
  f.draws.push_back(make_draw("", 2, 1));
  f.draws.push_back(make_draw("wheel", 1, 7 + seed));
  return f;
}

inline Trace make_sample_trace() {
  Trace t;
  t.source = "scenes/sample.yaml";
  t.frames = {make_frame(0), make_frame(1)};
  Frame empty;  // a frame with nothing to draw is valid
  empty.width = 8;
  empty.height = 8;
  t.frames.push_back(empty);
  return t;
}

template <typename T>
void expect_bits(const T& a, const T& b, const std::string& what) {
  static_assert(std::is_trivially_copyable_v<T>);
  EXPECT_EQ(0, std::memcmp(&a, &b, sizeof(T))) << what;
}

inline void expect_same(const Trace& a, const Trace& b) {
  EXPECT_EQ(a.source, b.source);
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (std::size_t f = 0; f < a.frames.size(); ++f) {
    const Frame& x = a.frames[f];
    const Frame& y = b.frames[f];
    const std::string at = "frame " + std::to_string(f);
    EXPECT_EQ(x.width, y.width) << at;
    EXPECT_EQ(x.height, y.height) << at;
    EXPECT_EQ(x.spp, y.spp) << at;
    expect_bits(x.camera, y.camera, at + " camera");
    expect_bits(x.shutter, y.shutter, at + " shutter");
    expect_bits(x.light, y.light, at + " light");
    EXPECT_EQ(x.effects.motion, y.effects.motion) << at;
    EXPECT_EQ(x.effects.defocus, y.effects.defocus) << at;
    expect_bits(x.background, y.background, at + " background");
    ASSERT_EQ(x.textures.size(), y.textures.size()) << at;
    for (std::size_t t = 0; t < x.textures.size(); ++t) {
      EXPECT_EQ(x.textures[t].name, y.textures[t].name);
      EXPECT_EQ(x.textures[t].width, y.textures[t].width);
      EXPECT_EQ(x.textures[t].height, y.textures[t].height);
      EXPECT_EQ(x.textures[t].format, y.textures[t].format);
      EXPECT_EQ(x.textures[t].texels, y.textures[t].texels);
    }
    ASSERT_EQ(x.materials.size(), y.materials.size()) << at;
    for (std::size_t m = 0; m < x.materials.size(); ++m) {
      const Material& p = x.materials[m];
      const Material& q = y.materials[m];
      EXPECT_EQ(p.name, q.name);
      EXPECT_EQ(p.shader, q.shader);
      expect_bits(p.base_color, q.base_color, "base_color");
      EXPECT_EQ(p.base_color_texture, q.base_color_texture);
      expect_bits(p.sampler, q.sampler, "sampler");
      expect_bits(p.pattern_frequency, q.pattern_frequency, "pattern_frequency");
      EXPECT_EQ(p.alu_ops_per_quad, q.alu_ops_per_quad);
    }
    ASSERT_EQ(x.draws.size(), y.draws.size()) << at;
    for (std::size_t d = 0; d < x.draws.size(); ++d) {
      const Draw& p = x.draws[d];
      const Draw& q = y.draws[d];
      EXPECT_EQ(p.name, q.name);
      EXPECT_EQ(p.material, q.material);
      EXPECT_EQ(p.indices, q.indices);
      ASSERT_EQ(p.vertices.size(), q.vertices.size());
      EXPECT_EQ(
          0, std::memcmp(p.vertices.data(), q.vertices.data(), p.vertices.size() * sizeof(Vertex)))
          << at << " draw " << d << " vertices differ bitwise";
    }
  }
}

}  // namespace blursim::traces::test
