#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "models/shaders/mip_texture.hpp"
#include "tests/cpp/models/shaders/texture_builders.hpp"

namespace blursim {
namespace {

using test::grey_texture;
using test::sampler_of;
using traces::FilterMode;
using traces::WrapMode;

glm::dvec4 level_mean(const shaders::MipLevel& level) {
  glm::dvec4 sum(0.0);
  for (const glm::vec4& t : level.texels) sum += glm::dvec4(t);
  return sum / static_cast<double>(level.texels.size());
}

traces::Texture random_texture(std::uint32_t w, std::uint32_t h, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  return test::float_texture(w, h, [&](std::uint32_t, std::uint32_t) {
    return glm::vec4(u(rng), u(rng), u(rng), u(rng));
  });
}

TEST(MipChain, LevelSizesHalveDownToOneByOne) {
  const shaders::MipTexture tex(grey_texture(37, 23, [](auto, auto) { return 0.5f; }));
  const std::vector<std::pair<std::uint32_t, std::uint32_t>> sizes = {{37, 23}, {18, 11}, {9, 5},
                                                                      {4, 2},   {2, 1},   {1, 1}};
  ASSERT_EQ(tex.level_count(), sizes.size());
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    EXPECT_EQ(tex.level(k).width, sizes[k].first) << k;
    EXPECT_EQ(tex.level(k).height, sizes[k].second) << k;
    EXPECT_EQ(tex.level(k).texels.size(), std::size_t{sizes[k].first} * sizes[k].second);
  }
  EXPECT_EQ(shaders::MipTexture(grey_texture(1, 1, [](auto, auto) { return 1.0f; })).level_count(),
            1u);
  EXPECT_EQ(
      shaders::MipTexture(grey_texture(256, 1, [](auto, auto) { return 1.0f; })).level_count(), 9u);
}

TEST(MipChain, ConstantTextureStaysConstant) {
  for (const auto& [w, h] : {std::pair{64u, 64u}, {37u, 23u}, {5u, 1u}, {1u, 7u}, {3u, 3u}}) {
    const glm::vec4 c(0.25f, 0.5f, 0.75f, 1.0f);
    const shaders::MipTexture tex(test::float_texture(w, h, [&](auto, auto) { return c; }));
    for (std::size_t k = 0; k < tex.level_count(); ++k) {
      for (const glm::vec4& t : tex.level(k).texels) {
        EXPECT_NEAR(t.r, c.r, 1e-6f);
        EXPECT_NEAR(t.g, c.g, 1e-6f);
        EXPECT_NEAR(t.b, c.b, 1e-6f);
        EXPECT_NEAR(t.a, c.a, 1e-6f);
      }
    }
  }
}

// The area (box) filter conserves the mean exactly, for odd and non-power-of-two sizes too.
TEST(MipChain, EveryLevelKeepsTheMeanOfLevelZero) {
  std::uint32_t seed = 1;
  for (const auto& [w, h] :
       {std::pair{64u, 64u}, {37u, 23u}, {100u, 3u}, {5u, 1u}, {1u, 7u}, {33u, 65u}}) {
    const shaders::MipTexture tex(random_texture(w, h, seed++));
    const glm::dvec4 m0 = level_mean(tex.level(0));
    for (std::size_t k = 1; k < tex.level_count(); ++k) {
      const glm::dvec4 mk = level_mean(tex.level(k));
      for (int c = 0; c < 4; ++c)
        EXPECT_NEAR(mk[c], m0[c], 1e-6) << w << "x" << h << " level " << k;
    }
  }
}

// Odd sizes use the polyphase box: 5 -> 2 gives weights (2, 2, 1)/5 and (1, 2, 2)/5; 3 -> 1 is
// the plain mean of the three.
TEST(MipChain, OddSizesUseExactAreaWeights) {
  const float v[5] = {1.0f, 2.0f, 4.0f, 8.0f, 16.0f};
  const shaders::MipTexture five(grey_texture(5, 1, [&](std::uint32_t x, auto) { return v[x]; }));
  EXPECT_NEAR(five.level(1).texels[0].r, (2 * 1 + 2 * 2 + 1 * 4) / 5.0f, 1e-6f);
  EXPECT_NEAR(five.level(1).texels[1].r, (1 * 4 + 2 * 8 + 2 * 16) / 5.0f, 1e-6f);
  const shaders::MipTexture three(grey_texture(1, 3, [&](auto, std::uint32_t y) { return v[y]; }));
  EXPECT_NEAR(three.level(1).texels[0].r, (1 + 2 + 4) / 3.0f, 1e-6f);
  // Even sizes: the 2×2 box.
  const shaders::MipTexture two(grey_texture(
      2, 2, [](std::uint32_t x, std::uint32_t y) { return static_cast<float>(x + 2 * y); }));
  EXPECT_NEAR(two.level(1).texels[0].r, 1.5f, 1e-6f);
}

TEST(MipLod, FromTheFootprintInTexels) {
  const shaders::MipTexture tex(grey_texture(64, 64, [](auto, auto) { return 1.0f; }));
  const float texel = 1.0f / 64.0f;
  EXPECT_NEAR(tex.lod({texel, 0.0f}, {0.0f, texel}), 0.0f, 1e-6f);
  EXPECT_NEAR(tex.lod({4 * texel, 0.0f}, {0.0f, 4 * texel}), 2.0f, 1e-6f);
  EXPECT_NEAR(tex.lod({0.0f, 4 * texel}, {4 * texel, 0.0f}), 2.0f, 1e-6f);  // swapped axes
  EXPECT_NEAR(tex.lod({texel, 0.0f}, {0.0f, 8 * texel}), 3.0f, 1e-6f);      // the larger axis
  EXPECT_NEAR(tex.lod({3 * texel, 4 * texel}, {0.0f, 0.0f}), std::log2(5.0f), 1e-6f);  // length
  EXPECT_EQ(tex.lod({0.0f, 0.0f}, {0.0f, 0.0f}), shaders::MipTexture::min_lod);
  // Non-square: texels are counted per axis.
  const shaders::MipTexture wide(grey_texture(128, 32, [](auto, auto) { return 1.0f; }));
  EXPECT_NEAR(wide.lod({1.0f / 128, 0.0f}, {0.0f, 1.0f / 32}), 0.0f, 1e-6f);
  EXPECT_NEAR(wide.lod({4.0f / 128, 0.0f}, {0.0f, 4.0f / 32}), 2.0f, 1e-6f);
}

TEST(MipLod, SampleReadsTheSelectedLevels) {
  const shaders::MipTexture tex(random_texture(64, 64, 7));
  const traces::Sampler s = sampler_of(WrapMode::repeat);
  const float texel = 1.0f / 64.0f;
  const glm::vec2 uv(0.3f, 0.7f);
  // 1 texel -> level 0; 4 texels -> level 2.
  const glm::vec4 l0 =
      tex.sample(uv, {texel, 0}, {0, texel}, s, shaders::FilterQuality::bilinear_mip);
  EXPECT_EQ(l0, tex.sample_level(uv, 0, s, FilterMode::linear));
  const glm::vec4 l2 =
      tex.sample(uv, {4 * texel, 0}, {0, 4 * texel}, s, shaders::FilterQuality::bilinear_mip);
  const glm::vec4 ref2 = tex.sample_level(uv, 2, s, FilterMode::linear);
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(l2[c], ref2[c], 1e-6f);
  // λ = 1.5: halfway between levels 1 and 2.
  const float d = std::pow(2.0f, 1.5f) * texel;
  const glm::vec4 l15 = tex.sample(uv, {d, 0}, {0, d}, s, shaders::FilterQuality::bilinear_mip);
  const glm::vec4 ref15 = 0.5f * (tex.sample_level(uv, 1, s, FilterMode::linear) +
                                  tex.sample_level(uv, 2, s, FilterMode::linear));
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(l15[c], ref15[c], 1e-5f);
  // Beyond the chain: the 1×1 level, the texture mean.
  const glm::vec4 top =
      tex.sample(uv, {100.0f, 0}, {0, 100.0f}, s, shaders::FilterQuality::bilinear_mip);
  EXPECT_EQ(top, tex.level(tex.level_count() - 1).texels[0]);
}

TEST(MipLod, MagnificationUsesMagFilterAndMinificationMinFilter) {
  const shaders::MipTexture tex(random_texture(16, 16, 3));
  traces::Sampler s = sampler_of(WrapMode::clamp_to_edge);
  s.mag_filter = FilterMode::nearest;
  s.min_filter = FilterMode::linear;
  const glm::vec2 uv(0.33f, 0.61f);
  const float texel = 1.0f / 16.0f;
  EXPECT_EQ(tex.sample(uv, {0.25f * texel, 0}, {0, 0.25f * texel}, s,
                       shaders::FilterQuality::bilinear_mip),
            tex.sample_level(uv, 0, s, FilterMode::nearest));
  EXPECT_EQ(tex.sample(uv, {2 * texel, 0}, {0, 2 * texel}, s, shaders::FilterQuality::bilinear_mip),
            tex.sample_level(uv, 1, s, FilterMode::linear));
  s.min_filter = FilterMode::nearest;
  EXPECT_EQ(tex.sample(uv, {2 * texel, 0}, {0, 2 * texel}, s, shaders::FilterQuality::bilinear_mip),
            tex.sample_level(uv, 1, s, FilterMode::nearest));
}

TEST(Wrap, TexelIndices) {
  EXPECT_EQ(shaders::wrap_texel_index(-1, 4, WrapMode::repeat), 3);
  EXPECT_EQ(shaders::wrap_texel_index(4, 4, WrapMode::repeat), 0);
  EXPECT_EQ(shaders::wrap_texel_index(-5, 4, WrapMode::repeat), 3);
  EXPECT_EQ(shaders::wrap_texel_index(9, 4, WrapMode::repeat), 1);
  EXPECT_EQ(shaders::wrap_texel_index(-1, 4, WrapMode::clamp_to_edge), 0);
  EXPECT_EQ(shaders::wrap_texel_index(9, 4, WrapMode::clamp_to_edge), 3);
  EXPECT_EQ(shaders::wrap_texel_index(2, 4, WrapMode::clamp_to_edge), 2);
  // Mirrored: ... 1 0 | 0 1 2 3 | 3 2 1 0 | 0 1 ...
  const std::int64_t expected[] = {1, 0, 0, 1, 2, 3, 3, 2, 1, 0, 0, 1};
  for (std::int64_t i = -2; i < 10; ++i) {
    EXPECT_EQ(shaders::wrap_texel_index(i, 4, WrapMode::mirrored_repeat), expected[i + 2]) << i;
  }
}

TEST(Wrap, CoordinatesOutsideTheUnitSquare) {
  const shaders::MipTexture tex(grey_texture(4, 1, [](std::uint32_t x, auto) { return float(x); }));
  const auto at = [&](float u, WrapMode mode) {
    return tex
        .sample_level({u, 0.5f}, 0, sampler_of(mode, FilterMode::nearest), FilterMode::nearest)
        .r;
  };
  EXPECT_EQ(at(1.1f, WrapMode::repeat), 0.0f);
  EXPECT_EQ(at(-0.1f, WrapMode::repeat), 3.0f);
  EXPECT_EQ(at(7.6f, WrapMode::repeat), 2.0f);
  EXPECT_EQ(at(1.1f, WrapMode::clamp_to_edge), 3.0f);
  EXPECT_EQ(at(-5.0f, WrapMode::clamp_to_edge), 0.0f);
  EXPECT_EQ(at(1.1f, WrapMode::mirrored_repeat), 3.0f);
  EXPECT_EQ(at(1.9f, WrapMode::mirrored_repeat), 0.0f);
  EXPECT_EQ(at(-0.1f, WrapMode::mirrored_repeat), 0.0f);
  EXPECT_EQ(at(-0.8f, WrapMode::mirrored_repeat), 3.0f);
  EXPECT_EQ(at(2.3f, WrapMode::mirrored_repeat), 1.0f);
  for (const WrapMode m : {WrapMode::repeat, WrapMode::clamp_to_edge, WrapMode::mirrored_repeat}) {
    EXPECT_TRUE(std::isfinite(at(1e30f, m)));
    EXPECT_TRUE(std::isfinite(at(-1e30f, m)));
  }
  // Bilinear across the edge: repeat blends the last and first texel, clamp does not.
  const shaders::MipTexture two(grey_texture(2, 1, [](std::uint32_t x, auto) { return float(x); }));
  EXPECT_NEAR(two.sample_level({0.0f, 0.5f}, 0, sampler_of(WrapMode::repeat), FilterMode::linear).r,
              0.5f, 1e-6f);
  EXPECT_EQ(
      two.sample_level({0.0f, 0.5f}, 0, sampler_of(WrapMode::clamp_to_edge), FilterMode::linear).r,
      0.0f);
  EXPECT_NEAR(
      two.sample_level({1.0f, 0.5f}, 0, sampler_of(WrapMode::mirrored_repeat), FilterMode::linear)
          .r,
      1.0f, 1e-6f);
}

// A 2×2 texture t00 = 0, t10 = 1, t01 = 2, t11 = 4, read at uv = (0.375, 0.625): in texel space
// (0.75, 1.25) − 0.5 = (0.25, 0.75), so fx = 0.25, fy = 0.75 and
// (1 − fy)((1 − fx)·0 + fx·1) + fy((1 − fx)·2 + fx·4) = 0.0625 + 1.875 = 1.9375.
TEST(Bilinear, WeightsMatchAHandComputation) {
  const float t[2][2] = {{0.0f, 1.0f}, {2.0f, 4.0f}};
  const shaders::MipTexture tex(
      grey_texture(2, 2, [&](std::uint32_t x, std::uint32_t y) { return t[y][x]; }));
  const traces::Sampler s = sampler_of(WrapMode::clamp_to_edge);
  EXPECT_NEAR(tex.sample_level({0.375f, 0.625f}, 0, s, FilterMode::linear).r, 1.9375f, 1e-6f);
  EXPECT_NEAR(tex.sample_level({0.5f, 0.5f}, 0, s, FilterMode::linear).r, 1.75f, 1e-6f);
  EXPECT_EQ(tex.sample_level({0.25f, 0.25f}, 0, s, FilterMode::linear).r, 0.0f);  // a centre
  EXPECT_EQ(tex.sample_level({0.75f, 0.75f}, 0, s, FilterMode::linear).r, 4.0f);
  EXPECT_EQ(tex.sample_level({0.375f, 0.625f}, 0, s, FilterMode::nearest).r, 2.0f);
}

// The brute-force reference: the mean of many bilinear level-0 point samples over the footprint
// parallelogram uv + a·duv_dx + b·duv_dy, a, b ∈ [−½, ½].
float brute_force_footprint_mean(const shaders::MipTexture& tex, glm::vec2 uv, glm::vec2 dx,
                                 glm::vec2 dy, const traces::Sampler& s) {
  constexpr int n = 128;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const float a = (static_cast<float>(i) + 0.5f) / n - 0.5f;
      const float b = (static_cast<float>(j) + 0.5f) / n - 0.5f;
      sum += tex.sample_level(uv + a * dx + b * dy, 0, s, FilterMode::linear).r;
    }
  }
  return static_cast<float>(sum / (n * n));
}

// The mean of many bilinear level-0 point samples along the major axis uv + a·major, a ∈ [−½, ½].
float brute_force_line_mean(const shaders::MipTexture& tex, glm::vec2 uv, glm::vec2 major,
                            const traces::Sampler& s) {
  constexpr int n = 4096;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const float a = (static_cast<float>(i) + 0.5f) / n - 0.5f;
    sum += tex.sample_level(uv + a * major, 0, s, FilterMode::linear).r;
  }
  return static_cast<float>(sum / n);
}

TEST(Anisotropic, FootprintProbesAndLod) {
  const shaders::MipTexture tex(grey_texture(64, 64, [](auto, auto) { return 1.0f; }));
  const float texel = 1.0f / 64.0f;
  shaders::AnisotropicFootprint fp = tex.anisotropic_footprint({16 * texel, 0}, {0, texel});
  EXPECT_EQ(fp.probes, 16u);
  EXPECT_NEAR(fp.lod, 0.0f, 1e-6f);
  EXPECT_EQ(fp.major_uv, glm::vec2(16 * texel, 0));
  fp = tex.anisotropic_footprint({0, 2 * texel}, {8 * texel, 0});
  EXPECT_EQ(fp.probes, 4u);
  EXPECT_NEAR(fp.lod, 1.0f, 1e-6f);
  EXPECT_EQ(fp.major_uv, glm::vec2(8 * texel, 0));
  fp = tex.anisotropic_footprint({64 * texel, 0}, {0, texel});  // ratio 64: capped at 16
  EXPECT_EQ(fp.probes, shaders::MipTexture::max_anisotropy);
  EXPECT_NEAR(fp.lod, 2.0f, 1e-6f);
  fp = tex.anisotropic_footprint({3 * texel, 0}, {0, 3 * texel});  // isotropic
  EXPECT_EQ(fp.probes, 1u);
  EXPECT_NEAR(fp.lod, std::log2(3.0f), 1e-6f);
  fp = tex.anisotropic_footprint({0, 0}, {0, 0});
  EXPECT_EQ(fp.probes, 1u);
  EXPECT_EQ(fp.lod, shaders::MipTexture::min_lod);
  fp = tex.anisotropic_footprint({8 * texel, 0}, {0, 0});  // zero minor axis
  EXPECT_EQ(fp.probes, shaders::MipTexture::max_anisotropy);
}

// Stripes 8 texels wide along v (rows), along u (columns) or along a diagonal. The anisotropic
// read follows the brute-force mean along the major axis of the footprint closely, and the mean
// over the whole footprint parallelogram up to the reconstruction across the minor axis (bilinear
// at the probes' level, which only shows on a stripe edge, v = 7.5 texels, where the line mean is
// not a fair reference either). A long, thin footprint laid along the stripes keeps
// them, where the isotropic read blurs them towards grey.
TEST(Anisotropic, AveragesAlongTheMajorAxisLikeABruteForceFootprintMean) {
  const auto rows = [](std::uint32_t, std::uint32_t y) { return (y / 8) % 2 == 0 ? 1.0f : 0.0f; };
  const auto cols = [](std::uint32_t x, std::uint32_t) { return (x / 8) % 2 == 0 ? 1.0f : 0.0f; };
  const auto diag = [](std::uint32_t x, std::uint32_t y) {
    return ((x + y) / 8) % 2 == 0 ? 1.0f : 0.0f;
  };
  const shaders::MipTexture row_tex(grey_texture(64, 64, rows));
  const shaders::MipTexture col_tex(grey_texture(64, 64, cols));
  const shaders::MipTexture diag_tex(grey_texture(64, 64, diag));
  const traces::Sampler s = sampler_of(WrapMode::repeat);
  const float texel = 1.0f / 64.0f;
  struct Case {
    const shaders::MipTexture* tex;
    glm::vec2 dx, dy;    // texels
    bool along_stripes;  // the isotropic read must then blur where the anisotropic one keeps
  };
  const Case cases[] = {
      {&row_tex, {16, 0}, {0, 1}, true},         // footprint along the stripes
      {&row_tex, {0, 1}, {12, 0}, true},         // the same, major axis in y
      {&row_tex, {32, 0}, {0, 2}, true},         // 16 probes at λ = 1
      {&col_tex, {0.5f, 0}, {0, 16}, true},      // column stripes, footprint along v
      {&row_tex, {0, 16}, {1, 0}, false},        // across the stripes: averages them
      {&diag_tex, {8, -8}, {0.7f, 0.7f}, true},  // diagonal stripes, diagonal footprint
  };
  int index = 0;
  for (const Case& c : cases) {
    for (const float v_texels : {4.0f, 12.0f, 2.0f, 7.5f}) {
      SCOPED_TRACE("case " + std::to_string(index) + " v " + std::to_string(v_texels));
      const glm::vec2 uv =
          c.tex == &col_tex ? glm::vec2(v_texels * texel, 0.5f) : glm::vec2(0.5f, v_texels * texel);
      const glm::vec2 dx = c.dx * texel;
      const glm::vec2 dy = c.dy * texel;
      const float aniso = c.tex->sample(uv, dx, dy, s, shaders::FilterQuality::anisotropic).r;
      const float line =
          brute_force_line_mean(*c.tex, uv, c.tex->anisotropic_footprint(dx, dy).major_uv, s);
      const float area = brute_force_footprint_mean(*c.tex, uv, dx, dy, s);
      const float iso = c.tex->sample(uv, dx, dy, s, shaders::FilterQuality::bilinear_mip).r;
      const bool stripe_edge = v_texels == 7.5f;
      if (!stripe_edge) {
        EXPECT_NEAR(aniso, line, 0.01f);
      }
      EXPECT_NEAR(aniso, area, stripe_edge ? 0.13f : 0.01f);
      if (c.along_stripes && !stripe_edge) {
        EXPECT_GT(std::fabs(iso - area), 0.25f);
      }
    }
    ++index;
  }
}

TEST(Sampling, NoNanForDegenerateDerivativesOrCoordinates) {
  const shaders::MipTexture tex(random_texture(37, 23, 11));
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const glm::vec2 derivs[] = {{0, 0},      {1e-30f, 0}, {1e30f, -1e30f}, {inf, 0},
                              {-inf, inf}, {nan, 0},    {nan, nan},      {1.0f / 37, 0}};
  const glm::vec2 uvs[] = {{0.3f, 0.4f}, {1e30f, -1e30f}, {inf, 0}, {nan, 0.5f}, {-3.7f, 12.1f}};
  for (const WrapMode m : {WrapMode::repeat, WrapMode::clamp_to_edge, WrapMode::mirrored_repeat}) {
    for (const FilterMode f : {FilterMode::nearest, FilterMode::linear}) {
      const traces::Sampler s = sampler_of(m, f);
      for (const glm::vec2 uv : uvs) {
        for (const glm::vec2 dx : derivs) {
          for (const glm::vec2 dy : derivs) {
            for (const shaders::FilterQuality q :
                 {shaders::FilterQuality::bilinear_mip, shaders::FilterQuality::anisotropic}) {
              const glm::vec4 c = tex.sample(uv, dx, dy, s, q);
              for (int k = 0; k < 4; ++k) {
                ASSERT_TRUE(std::isfinite(c[k])) << uv.x << " " << dx.x << " " << dy.x;
                ASSERT_GE(c[k], 0.0f);
                ASSERT_LE(c[k], 1.0f);
              }
            }
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace blursim
