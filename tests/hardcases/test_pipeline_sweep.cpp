// The seeded random sweep through the whole pipeline: frames of a few hundred random extreme
// triangles (hard_random.hpp) rendered in AAS mode at 64×64 px, 4 spp, through render_and_check
// with each aas.direction, and in texture-space mode with texture coordinates (every statistic and
// pixel finite, the MODEL §8 invariants of finish_statistics, the spacing histograms in [1, d_max]
// and equal to the grid-level setups, every grid-level check on those).
#include <gtest/gtest.h>

#include <cstdio>

#include "hard_pipeline.hpp"
#include "hard_random.hpp"

namespace blursim::hard {
namespace {

std::vector<HardCase> random_triangles(ExtremeRng& rng, const HardCamera& cam, int n) {
  std::vector<HardCase> v;
  while (static_cast<int>(v.size()) < n) {
    HardCase c = rng.chance(0.6) ? rng.screen_case(cam) : rng.clip_case(cam);
    c.cam = cam;  // one camera per frame
    if (representable(c)) v.push_back(c);
  }
  return v;
}

TEST(HardPipelineSweep, RandomExtremeFramesStayFiniteAndConsistent) {
  ExtremeRng rng(77001);
  Findings F;
  CheckOptions opt;
  opt.continuity_pairs = 1;
  const HardCamera cameras[] = {
      {64, 64, 0.0, 10.0, 0.05},    // pinhole
      {64, 64, 400.0, 10.0, 0.05},  // a lens
      {64, 64, 3e25, 0.02, 1e-3},   // a huge lens, a near focal plane and near plane
  };
  long set_up = 0, triangles = 0;
  for (std::size_t k = 0; k < std::size(cameras); ++k) {
    const auto cases = random_triangles(rng, cameras[k], 128);
    opt.angles = {rng.uniform(-kPi, kPi)};
    for (const auto direction : {shading::AasDirection::mean, shading::AasDirection::nearest}) {
      FrameResult r;
      render_and_check(hard_frame(cases), r, F, opt, 31 * k, "random frame " + std::to_string(k),
                       direction);
      set_up += static_cast<long>(r.set_up.size());
      triangles += r.run.c("raster.triangles");
    }
    // Texture space on the same triangles, with texture coordinates from their positions.
    FrameResult t;
    render_and_check(textured(hard_frame(cases)), t, F, opt, 31 * k,
                     "random frame " + std::to_string(k) + " (texture space)", tss_config());
    EXPECT_EQ(t.run.c("tss.primitives"), t.set_up.size());
  }
  std::printf("pipeline sweep: %ld triangles, %ld given an AAS grid; %s", triangles, set_up,
              F.summary().c_str());
  EXPECT_TRUE(F.ok()) << F.summary();
  EXPECT_GT(set_up, 60);  // the extremes do reach the AAS setup, not only the culling
}

}  // namespace
}  // namespace blursim::hard
