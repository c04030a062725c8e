// Supersampled shading (MODEL.md §4): each covered sample is shaded at its own surface point with
// the derivatives of one pixel of shading space, and the heat map counts its invocations as the
// other modes count theirs.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "pipeline_support.hpp"

namespace blursim::test {
namespace {

// A screen-filling quad at depth 0.5 whose uv runs over [0, 1] across the frame, unlit, with
// `texture` as its base colour (or none).
traces::Frame textured_screen(std::uint32_t size, std::uint32_t spp,
                              const traces::Texture* texture) {
  traces::Frame f = make_frame(size, size, spp);
  if (texture) {
    f.textures.push_back(*texture);
    f.materials[0].base_color_texture = 0;
  }
  traces::Draw d;
  const auto corner = [](float x, float y) {
    traces::Vertex v = vertex({x, y, 0.5f, 1.0f}, {x, y, 0.5f, 1.0f});
    v.uv = {0.5f * (x + 1.0f), 0.5f * (1.0f - y)};
    return v;
  };
  d.vertices = {corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1)};
  d.indices = {0, 1, 2, 0, 2, 3};
  f.draws.push_back(d);
  return f;
}

// A checker of single texels, black and white, linear: its level 1 is 0.5 everywhere.
traces::Texture checker(std::uint32_t size) {
  traces::Texture t;
  t.name = "checker";
  t.width = t.height = size;
  t.format = traces::TexelFormat::rgba32f;
  t.texels.resize(std::size_t{size} * size * 4 * sizeof(float));
  auto* texels = reinterpret_cast<float*>(t.texels.data());
  for (std::uint32_t y = 0; y < size; ++y)
    for (std::uint32_t x = 0; x < size; ++x) {
      const float v = ((x + y) & 1u) ? 1.0f : 0.0f;
      float* texel = texels + (std::size_t{y} * size + x) * 4;
      texel[0] = texel[1] = texel[2] = v;
      texel[3] = 1.0f;
    }
  return t;
}

// Two texels per pixel along x and along y: one pixel's footprint is two texels, mip level 1,
// which is 0.5 everywhere. A footprint that is not one pixel along both axes (the fourth lane
// of the derivatives' quad equal to the first, as before) reads level 0.5 and lets the checker
// through.
TEST(SupersampleShading, FiltersATextureAtOnePixelsFootprint) {
  const traces::Texture texture = checker(64);
  const config::RunConfig c = make_config("shading: {mode: supersample}\n");
  FrameRun run;
  render(c, textured_screen(32, 4, &texture), run);
  const std::vector<float>& red = run.images.image.channel("R");
  float worst = 0.0f;
  for (float v : red) worst = std::max(worst, std::abs(v - 0.5f));
  EXPECT_LT(worst, 1e-3f) << "a pixel's colour strays " << worst << " from level 1's 0.5";
}

// Σ over the heat map = shading.invocations in every mode: 4 a missed quad, 1 a supersample.
TEST(SupersampleShading, TheHeatMapHoldsEveryModesInvocations) {
  for (const char* mode : {"supersample", "ds", "aas"}) {
    SCOPED_TRACE(mode);
    const config::RunConfig c = make_config(std::string("shading: {mode: ") + mode + "}\n");
    FrameRun run;
    render(c, textured_screen(24, 4, nullptr), run);
    const std::vector<float>& heat = run.images.heatmap.channel("invocations");
    const double sum = std::accumulate(heat.begin(), heat.end(), 0.0);
    EXPECT_GT(sum, 0.0);
    EXPECT_EQ(sum, static_cast<double>(run.c("shading.invocations")));
  }
}

}  // namespace
}  // namespace blursim::test
