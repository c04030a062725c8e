// Helpers for the timing tests: frames of full-screen quads, functional and timed renders of the
// same frame, and comparisons of whole statistics registries and images.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "sim/pipeline/timed/timed_pipeline.hpp"
#include "sim/pipeline/timed/timing_params.hpp"
#include "tests/cpp/sim/pipeline/pipeline_support.hpp"

namespace blursim::test {

// Two triangles covering NDC [x0, x1] × [y0, y1] at depth z (w = 1), of material `material`.
inline traces::Draw screen_rect(float x0, float y0, float x1, float y1, float z,
                                std::uint32_t material, glm::vec4 motion = glm::vec4(0)) {
  traces::Draw d;
  d.name = "rect";
  d.material = material;
  const glm::vec4 p[4] = {{x0, y0, z, 1}, {x1, y0, z, 1}, {x1, y1, z, 1}, {x0, y1, z, 1}};
  for (int i = 0; i < 4; ++i) {
    auto v = vertex(p[i], p[i] + motion, glm::vec4(0.2f * static_cast<float>(i), 0.5f, 0.7f, 1));
    v.uv = glm::vec2(p[i].x, p[i].y);
    d.vertices.push_back(v);
  }
  d.indices = {0, 1, 2, 0, 2, 3};
  return d;
}

// A frame of a full-screen rectangle of alu_ops per lane, plus `extra` smaller overlapping ones
// (some moving), each of its own material cost.
inline traces::Frame test_frame(std::uint32_t w, std::uint32_t h, std::uint32_t spp,
                                std::uint32_t alu_ops, int extra = 0) {
  traces::Frame f = make_frame(w, h, spp);
  f.materials[0].alu_ops_per_quad = alu_ops;
  f.draws.push_back(screen_rect(-1, -1, 1, 1, 0.9f, 0));
  for (int k = 0; k < extra; ++k) {
    traces::Material m = f.materials[0];
    m.alu_ops_per_quad = 16u + 40u * static_cast<std::uint32_t>(k);
    f.materials.push_back(m);
    const float s = 0.15f * static_cast<float>(k);
    const glm::vec4 motion = k % 2 ? glm::vec4(0.3f, 0.1f, 0, 0) : glm::vec4(0);
    if (k % 2) f.effects.motion = true;
    f.draws.push_back(screen_rect(-0.8f + s, -0.7f + s, 0.1f + s, 0.4f + s,
                                  0.5f - 0.05f * static_cast<float>(k),
                                  static_cast<std::uint32_t>(f.materials.size() - 1), motion));
  }
  return f;
}

struct TimedFrameRun : FrameRun {
  std::unique_ptr<pipeline::timed::TimedPipeline> model;
};

inline void render_timed(const config::RunConfig& c, const traces::Frame& f, TimedFrameRun& run,
                         int frames = 1) {
  run.model = std::make_unique<pipeline::timed::TimedPipeline>(pipeline::timed::TimingParams(c));
  for (int i = 0; i < frames; ++i)
    run.images = pipeline::render_frame(c, f, run.stats, nullptr, {}, run.model.get());
  pipeline::finish_statistics(c, run.stats);
}

inline bool same_double(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0;
}

// Every statistic of `a` is in `b` with the same value (bit for bit).
inline void expect_same_statistics(const stats::Registry& a, const stats::Registry& b) {
  for (const auto& d : a.descriptors()) {
    ASSERT_TRUE(b.contains(d.name)) << d.name;
    switch (d.kind) {
      case stats::Kind::counter:
        EXPECT_EQ(a.get_counter(d.name).value(), b.get_counter(d.name).value()) << d.name;
        break;
      case stats::Kind::value:
        EXPECT_TRUE(same_double(a.get_value(d.name).value(), b.get_value(d.name).value()))
            << d.name;
        break;
      case stats::Kind::distribution:
        EXPECT_EQ(a.get_distribution(d.name).count(), b.get_distribution(d.name).count()) << d.name;
        EXPECT_TRUE(same_double(a.get_distribution(d.name).sum(), b.get_distribution(d.name).sum()))
            << d.name;
        break;
      case stats::Kind::histogram:
        EXPECT_EQ(a.get_histogram(d.name).buckets(), b.get_histogram(d.name).buckets()) << d.name;
        EXPECT_TRUE(same_double(a.get_histogram(d.name).summary().sum(),
                                b.get_histogram(d.name).summary().sum()))
            << d.name;
        break;
    }
  }
}

inline void expect_same_image(const io::Image& a, const io::Image& b) {
  ASSERT_EQ(a.channel_names(), b.channel_names());
  for (const auto& name : a.channel_names()) {
    const auto& x = a.channel(name);
    const auto& y = b.channel(name);
    ASSERT_EQ(x.size(), y.size());
    EXPECT_EQ(std::memcmp(x.data(), y.data(), x.size() * sizeof(float)), 0) << "channel " << name;
  }
}

}  // namespace blursim::test
