#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "models/common/errors.hpp"
#include "models/shaders/mip_texture.hpp"
#include "models/shaders/srgb.hpp"

namespace blursim {
namespace {

TEST(Srgb, KnownValues) {
  EXPECT_EQ(shaders::srgb_to_linear(0.0), 0.0);
  EXPECT_NEAR(shaders::srgb_to_linear(1.0), 1.0, 1e-15);
  // The linear segment: c / 12.92.
  EXPECT_NEAR(shaders::srgb_to_linear(0.04), 0.04 / 12.92, 1e-15);
  // 0.5 encoded -> ((0.5 + 0.055) / 1.055)^2.4 = 0.214041...
  EXPECT_NEAR(shaders::srgb_to_linear(0.5), 0.21404114048223255, 1e-12);
  // The two segments meet (continuous to ~1e-8 at the 0.04045 knee).
  EXPECT_NEAR(shaders::srgb_to_linear(0.04045), std::pow((0.04045 + 0.055) / 1.055, 2.4), 1e-7);
}

TEST(Srgb, EightBitTable) {
  EXPECT_EQ(shaders::srgb8_to_linear(0), 0.0f);
  EXPECT_EQ(shaders::srgb8_to_linear(255), 1.0f);
  EXPECT_NEAR(shaders::srgb8_to_linear(10), 10.0 / 255.0 / 12.92,
              1e-9);  // 0.0392 <= 0.04045: linear part
  EXPECT_NEAR(shaders::srgb8_to_linear(128), 0.21586050011389923, 1e-7);
  EXPECT_NEAR(shaders::srgb8_to_linear(188), 0.5028864580325687, 1e-7);
  for (int i = 1; i < 256; ++i) {
    EXPECT_LT(shaders::srgb8_to_linear(static_cast<std::uint8_t>(i - 1)),
              shaders::srgb8_to_linear(static_cast<std::uint8_t>(i)));
  }
}

TEST(Srgb, RoundTrip) {
  for (int i = 0; i <= 1000; ++i) {
    const double c = i / 1000.0;
    EXPECT_NEAR(shaders::linear_to_srgb(shaders::srgb_to_linear(c)), c, 1e-12);
  }
}

TEST(Srgb, TextureDecodeAppliesTheEotfToColourOnly) {
  traces::Texture t;
  t.name = "one";
  t.width = 1;
  t.height = 1;
  t.format = traces::TexelFormat::rgba8_srgb;
  t.texels = {128, 10, 255, 128};
  const shaders::MipTexture tex(t);
  const glm::vec4 c = tex.level(0).texels[0];
  EXPECT_NEAR(c.r, 0.21586050f, 1e-7f);
  EXPECT_NEAR(c.g, 10.0f / 255.0f / 12.92f, 1e-9f);
  EXPECT_EQ(c.b, 1.0f);
  EXPECT_NEAR(c.a, 128.0f / 255.0f, 1e-7f);  // alpha is linear
}

TEST(Srgb, BadTexturesAreRejected) {
  traces::Texture t;
  t.name = "short";
  t.width = 2;
  t.height = 2;
  t.texels.resize(15);
  EXPECT_THROW(shaders::MipTexture{t}, InternalError);
  t.width = 0;
  t.texels.clear();
  EXPECT_THROW(shaders::MipTexture{t}, InternalError);
}

}  // namespace
}  // namespace blursim
