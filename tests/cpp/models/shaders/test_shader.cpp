#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "models/shaders/pattern.hpp"
#include "models/shaders/shader.hpp"
#include "tests/cpp/models/shaders/texture_builders.hpp"

namespace blursim {
namespace {

void expect_vec4_near(glm::vec4 a, glm::vec4 b, float tolerance) {
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(a[c], b[c], tolerance) << "component " << c;
}

traces::Material material(traces::ShaderKind kind, glm::vec4 base = glm::vec4(1.0f)) {
  traces::Material m;
  m.shader = kind;
  m.base_color = base;
  m.sampler = test::sampler_of(traces::WrapMode::repeat);
  return m;
}

TEST(Shader, UnlitMultipliesBaseTextureAndVertexColour) {
  const shaders::MipTexture tex(
      test::float_texture(8, 8, [](auto, auto) { return glm::vec4(0.5f, 0.25f, 1.0f, 0.8f); }));
  const traces::Material m = material(traces::ShaderKind::unlit, {0.5f, 1.0f, 0.25f, 1.0f});
  shaders::ShadeInput in;
  in.uv = {0.3f, 0.6f};
  in.vertex_color = {1.0f, 0.5f, 1.0f, 0.5f};
  in.duv_dx = {1.0f / 8, 0};
  in.duv_dy = {0, 1.0f / 8};
  shaders::ShadeContext ctx{&m, &tex, nullptr, shaders::FilterQuality::bilinear_mip};
  expect_vec4_near(shaders::shade(in, ctx), {0.25f, 0.125f, 0.25f, 0.4f}, 1e-6f);
  ctx.base_texture = nullptr;  // untextured
  expect_vec4_near(shaders::shade(in, ctx), {0.5f, 0.5f, 0.25f, 0.5f}, 1e-6f);
  // The normal and the light play no part.
  in.normal = {0, 0, -1};
  expect_vec4_near(shaders::shade(in, ctx), {0.5f, 0.5f, 0.25f, 0.5f}, 1e-6f);
}

// n = (0, 0, 2) -> n̂ = (0, 0, 1); l̂ = (0, 0.6, 0.8): n̂·l̂ = 0.8. Irradiance = 0.1 + (1, 0.9,
// 0.8)·0.8 = (0.9, 0.82, 0.74); × base (0.5, 0.5, 0.5) = (0.45, 0.41, 0.37), alpha 0.7 from the
// base.
TEST(Shader, LambertMatchesAHandComputation) {
  const traces::Material m = material(traces::ShaderKind::lambert, {0.5f, 0.5f, 0.5f, 0.7f});
  traces::DirectionalLight light;
  light.direction_to_light = {0.0f, 0.6f, 0.8f};
  light.color = {1.0f, 0.9f, 0.8f};
  light.ambient = glm::vec3(0.1f);
  shaders::ShadeInput in;
  in.normal = {0.0f, 0.0f, 2.0f};
  const shaders::ShadeContext ctx{&m, nullptr, &light, shaders::FilterQuality::bilinear_mip};
  expect_vec4_near(shaders::shade(in, ctx), {0.45f, 0.41f, 0.37f, 0.7f}, 1e-6f);
  // Facing away: ambient only.
  in.normal = {0.0f, -0.6f, -0.8f};
  expect_vec4_near(shaders::shade(in, ctx), {0.05f, 0.05f, 0.05f, 0.7f}, 1e-6f);
  // A non-unit light direction is normalised too.
  light.direction_to_light = {0.0f, 3.0f, 4.0f};
  in.normal = {0.0f, 0.0f, 0.5f};
  expect_vec4_near(shaders::shade(in, ctx), {0.45f, 0.41f, 0.37f, 0.7f}, 1e-6f);
}

TEST(Shader, ZeroOrBrokenNormalFallsBackToFacingTheViewer) {
  const traces::Material m = material(traces::ShaderKind::lambert, glm::vec4(1.0f));
  traces::DirectionalLight light;
  light.direction_to_light = {0.0f, 0.6f, 0.8f};
  const shaders::ShadeContext ctx{&m, nullptr, &light, shaders::FilterQuality::bilinear_mip};
  shaders::ShadeInput facing;
  facing.normal = {0, 0, 1};
  const glm::vec4 expected = shaders::shade(facing, ctx);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (const glm::vec3 n : {glm::vec3(0.0f), glm::vec3(1e-40f, 0, 0), glm::vec3(nan, 0, 1),
                            glm::vec3(0, 1, nan), glm::vec3(inf, 0, 0)}) {
    shaders::ShadeInput in;
    in.normal = n;
    expect_vec4_near(shaders::shade(in, ctx), expected, 0.0f);
  }
  // Huge but finite normals are normalised without overflow.
  shaders::ShadeInput huge;
  huge.normal = {0, 0, 3e38f};
  expect_vec4_near(shaders::shade(huge, ctx), expected, 1e-6f);
  EXPECT_EQ(shaders::normalize_or(glm::vec3(0.0f), glm::vec3(1, 0, 0)), glm::vec3(1, 0, 0));
}

TEST(Shader, PatternIsTheBoxFilteredPatternLitLikeLambert) {
  traces::Material m = material(traces::ShaderKind::pattern, {0.8f, 0.6f, 0.4f, 1.0f});
  m.pattern_frequency = 10.0f;
  traces::DirectionalLight light;
  light.direction_to_light = {0.0f, 0.0f, 1.0f};
  light.color = glm::vec3(0.5f);
  light.ambient = glm::vec3(0.25f);
  const shaders::ShadeContext ctx{&m, nullptr, &light, shaders::FilterQuality::bilinear_mip};
  shaders::ShadeInput in;
  in.uv = {0.025f, 0.025f};  // a peak of the pattern
  in.duv_dx = {0.01f, 0.002f};
  in.duv_dy = {-0.003f, 0.02f};
  const float p = shaders::pattern_box_filtered(in.uv, {0.013f, 0.022f}, 10.0f);
  expect_vec4_near(shaders::shade(in, ctx),
                   {0.8f * 0.75f * p, 0.6f * 0.75f * p, 0.4f * 0.75f * p, 1.0f}, 1e-6f);
  // A coarser shading grid (bigger derivatives) shades a blurrier value: nearer the mean 0.5.
  float previous = 1.0f;
  for (const float scale : {0.0f, 1.0f, 2.0f, 4.0f}) {
    shaders::ShadeInput coarse = in;
    coarse.duv_dx *= scale;
    coarse.duv_dy *= scale;
    const float value = shaders::shade(coarse, ctx).r / (0.8f * 0.75f);
    EXPECT_LT(std::fabs(value - 0.5f), previous) << scale;
    previous = std::fabs(value - 0.5f);
  }
  EXPECT_LT(previous, 0.1f);
}

// The shader keeps the box factors of the last footprint it filtered with (a quad's lanes share
// one). Under a light that leaves the pattern alone (irradiance exactly 1), every lane shades the
// bits of the filter computed afresh, in an order that keeps, then changes, one extent, the
// other, both, or the frequency; NaN, signed-zero and negative extents included.
TEST(Shader, PatternReusesAFootprintsBoxFactorsExactly) {
  traces::Material m = material(traces::ShaderKind::pattern);
  traces::DirectionalLight light;
  light.color = glm::vec3(0.0f);
  light.ambient = glm::vec3(1.0f);
  const shaders::ShadeContext ctx{&m, nullptr, &light, shaders::FilterQuality::bilinear_mip};
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const glm::vec2 derivs[] = {{0.01f, 0.002f}, {0.01f, 0.002f}, {0.01f, 0.3f}, {0.2f, 0.3f},
                              {-0.2f, 0.3f},   {0.0f, -0.0f},   {nan, 0.03f},  {nan, 0.03f}};
  int lanes = 0;
  for (const float frequency : {10.0f, 10.0f, 3.0f, 64.0f}) {
    m.pattern_frequency = frequency;
    for (const glm::vec2 dx : derivs) {
      for (int k = 0; k < 3; ++k, ++lanes) {
        shaders::ShadeInput lane;
        lane.uv = {0.3f + 0.01f * static_cast<float>(lanes), 0.6f - dx.y};
        lane.duv_dx = dx;
        const float p = shaders::pattern_box_filtered(
            lane.uv, shaders::pattern_footprint(lane.duv_dx, lane.duv_dy), frequency);
        EXPECT_EQ(std::bit_cast<std::uint32_t>(shaders::shade(lane, ctx).r),
                  std::bit_cast<std::uint32_t>(p))
            << "lane " << lanes << ": frequency " << frequency << ", du/dx " << dx.x << ", dv/dx "
            << dx.y;
      }
    }
  }
}

TEST(Shader, NullMaterialAndLightUseTheDefaults) {
  shaders::ShadeInput in;
  in.normal = {0, 0, 1};
  in.vertex_color = {0.5f, 0.5f, 0.5f, 1.0f};
  // Default material: lambert, white; default light: from +z, white, ambient 0.1.
  expect_vec4_near(shaders::shade(in, shaders::ShadeContext{}), {0.55f, 0.55f, 0.55f, 1.0f}, 1e-6f);
}

TEST(Shader, QuadDerivativesAreTheLaneDifferences) {
  // uv affine over the quad: uv = (0.1, 0.2) + x·(0.01, 0.002) + y·(−0.003, 0.02).
  std::array<shaders::QuadLane, 4> lanes{};
  const glm::vec2 o(0.1f, 0.2f), ex(0.01f, 0.002f), ey(-0.003f, 0.02f);
  for (std::size_t k = 0; k < 4; ++k) {
    const float x = (k & 1) != 0 ? 1.0f : 0.0f;  // lane order (0,0), (1,0), (0,1), (1,1)
    const float y = (k & 2) != 0 ? 1.0f : 0.0f;
    lanes[k].uv = o + x * ex + y * ey;
  }
  const shaders::QuadDerivatives d = shaders::quad_derivatives(lanes);
  EXPECT_NEAR(d.duv_dx.x, ex.x, 1e-7f);
  EXPECT_NEAR(d.duv_dx.y, ex.y, 1e-7f);
  EXPECT_NEAR(d.duv_dy.x, ey.x, 1e-7f);
  EXPECT_NEAR(d.duv_dy.y, ey.y, 1e-7f);
  traces::Material m = material(traces::ShaderKind::pattern);
  m.pattern_frequency = 7.0f;
  const shaders::ShadeContext ctx{&m, nullptr, nullptr, shaders::FilterQuality::bilinear_mip};
  const std::array<glm::vec4, 4> out = shaders::shade_quad(lanes, ctx);
  for (std::size_t k = 0; k < 4; ++k) {
    shaders::ShadeInput in;
    in.normal = lanes[k].normal;
    in.uv = lanes[k].uv;
    in.vertex_color = lanes[k].vertex_color;
    in.duv_dx = d.duv_dx;
    in.duv_dy = d.duv_dy;
    EXPECT_EQ(out[k], shaders::shade(in, ctx));
  }
}

TEST(Shader, NoNanForDegenerateInputs) {
  const shaders::MipTexture tex(test::grey_texture(
      16, 16, [](std::uint32_t x, std::uint32_t y) { return static_cast<float>((x ^ y) & 1); }));
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const glm::vec2 derivs[] = {{0, 0}, {1e30f, 1e30f}, {inf, -inf}, {nan, 0}};
  const glm::vec3 normals[] = {glm::vec3(0.0f), {nan, nan, nan}, {inf, 0, 0}, {0, 0, 1e-45f}};
  traces::DirectionalLight zero_light;
  zero_light.direction_to_light = glm::vec3(0.0f);
  for (const traces::ShaderKind kind :
       {traces::ShaderKind::unlit, traces::ShaderKind::lambert, traces::ShaderKind::pattern}) {
    traces::Material m = material(kind);
    m.pattern_frequency = 12.0f;
    for (const shaders::FilterQuality q :
         {shaders::FilterQuality::bilinear_mip, shaders::FilterQuality::anisotropic}) {
      const std::array<const traces::DirectionalLight*, 2> lights = {nullptr, &zero_light};
      for (const traces::DirectionalLight* light : lights) {
        const shaders::ShadeContext ctx{&m, &tex, light, q};
        for (const glm::vec2 d : derivs) {
          for (const glm::vec3 n : normals) {
            shaders::ShadeInput in;
            in.normal = n;
            in.uv = {0.3f, 0.4f};
            in.duv_dx = d;
            in.duv_dy = d;
            const glm::vec4 c = shaders::shade(in, ctx);
            for (int k = 0; k < 4; ++k) ASSERT_TRUE(std::isfinite(c[k]));
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace blursim
