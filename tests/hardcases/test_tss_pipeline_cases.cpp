// The hard cases of MODEL.md §5 through the whole pipeline in texture-space mode (§5.8; 64×64
// px, 4 spp): every check of render_and_check (finite statistics and pixels, the §8 invariants,
// the AAS spacing histograms equal to the grid-level setups'), on the cases' own vertices (no
// texture coordinates: the barycentric parameterization) and again with texture coordinates
// from their positions (a sheared, perspective texel lattice); and texture space's own checks:
// every primitive set up is counted, the blur never makes the cells at a primitive's centre
// finer than with no spacing reduced (d_max = 1), and without blur a texture of 1 texel per pixel
// along the screen's axes shades as DS does (up to samples within float rounding of a pixel's
// edge).
#include <gtest/gtest.h>

#include <cstdio>

#include "hard_cases.hpp"
#include "hard_pipeline.hpp"

namespace blursim::hard {
namespace {

double mean_cell(const FrameResult& r) {
  return r.run.registry.get_distribution("tss.cell_px").mean();
}

void run_tss_case(const std::vector<HardCase>& cases, std::uint64_t seed) {
  Findings F;
  const CheckOptions opt = what_if_options();
  int frame = 0;
  for (const auto& group : by_camera(cases)) {
    const std::string what = frame_label(frame++, group);
    for (const bool with_uv : {false, true}) {
      const std::string which = what + (with_uv ? " (texture coordinates)" : " (barycentric)");
      const traces::Frame f = with_uv ? textured(hard_frame(group)) : hard_frame(group);
      FrameResult base, unblurred;
      render_and_check(f, base, F, opt, seed, which, tss_config());
      EXPECT_EQ(base.run.c("tss.primitives"), base.set_up.size()) << which;
      if (!with_uv) {
        EXPECT_EQ(base.run.c("tss.barycentric"), base.set_up.size()) << which;
      }
      // The same frame with no spacing reduced: the same references, a band no smaller, so at
      // each primitive's centre cells no coarser.
      render_and_check(f, unblurred, F, opt, seed, which + " (d_max 1)", tss_config(true));
      if (!base.set_up.empty()) {
        EXPECT_GE(mean_cell(base), mean_cell(unblurred)) << which;
      }
    }
  }
  std::printf(
      "%d frames in texture-space mode (barycentric and textured, d_max 8 and 1); "
      "grid-level checks: %s",
      frame, F.summary().c_str());
  EXPECT_TRUE(F.ok()) << F.summary();
}

#define TSS_CASE(name, cases_fn)                         \
  TEST(HardTss, name) {                                  \
    run_tss_case(cases_fn(pipeline_camera()), __LINE__); \
  }

BLURSIM_HARD_CASE_FAMILIES(TSS_CASE)
BLURSIM_HARD_CASE_FAMILIES_HUGE_BLUR(TSS_CASE)
TSS_CASE(ZeroMotionAndZeroCoc, cases_zero_blur)

// No blur, one depth, texture coordinates = pixel coordinates (no texture: 1 texel per unit):
// 1-texel cells are 1-px cells, so the lookups, quads and image are DS's but for the few samples
// whose shading position lies within float rounding of a pixel's edge.
TEST(HardTss, OneTexelPerPixelShadesAsDs) {
  traces::Frame f = test::make_frame(kFramePx, kFramePx, kFrameSpp);
  traces::Draw d;
  const float w = 3.0f;
  for (const glm::vec2 s :
       {glm::vec2{2.0f, 3.0f}, glm::vec2{62.0f, 6.0f}, glm::vec2{10.0f, 61.0f},
        glm::vec2{62.0f, 6.0f}, glm::vec2{60.0f, 60.0f}, glm::vec2{10.0f, 61.0f}}) {
    const glm::vec4 clip{(s.x / 32.0f - 1.0f) * w, (1.0f - s.y / 32.0f) * w, 0.5f * w, w};
    d.indices.push_back(static_cast<std::uint32_t>(d.vertices.size()));
    d.vertices.push_back(test::vertex(clip, clip, glm::vec4(0.8f, 0.4f, 0.2f, 1.0f)));
    d.vertices.back().uv = s;
  }
  f.draws.push_back(d);
  const config::RunConfig ds =
      test::make_config("frame: {width: 64, height: 64, spp: 4}\nshading: {mode: ds}\n");
  test::FrameRun t, r;
  test::render(tss_config(), f, t);
  test::render(ds, f, r);
  EXPECT_EQ(t.c("tss.primitives"), 2u);
  EXPECT_EQ(t.c("tss.barycentric"), 0u);
  EXPECT_NEAR(t.registry.get_distribution("tss.cell_px").mean(), 1.0, 1e-4);
  EXPECT_EQ(t.c("shading.lookups"), r.c("shading.lookups"));
  const double quads = static_cast<double>(r.c("shading.quads_shaded"));
  EXPECT_GT(quads, 500.0);
  EXPECT_NEAR(static_cast<double>(t.c("shading.quads_shaded")), quads, 0.005 * quads);
  EXPECT_NEAR(static_cast<double>(t.c("shading.unique_quads")),
              static_cast<double>(r.c("shading.unique_quads")), 0.005 * quads);
  double diff = 0.0;
  std::size_t n = 0;
  for (const char* ch : {"R", "G", "B"}) {
    const auto& a = t.images.image.channel(ch);
    const auto& b = r.images.image.channel(ch);
    for (std::size_t i = 0; i < a.size(); ++i, ++n) diff += std::fabs(a[i] - b[i]);
  }
  EXPECT_LT(diff / static_cast<double>(n), 1e-4);
}

}  // namespace
}  // namespace blursim::hard
