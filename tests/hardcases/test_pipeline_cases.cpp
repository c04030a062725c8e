// The hard cases of MODEL.md §5 through the whole pipeline in AAS mode (64×64 px, 4 spp): each
// case's variants, grouped by camera into frames over a background, rendered as they are, turned
// a quarter (exact in float: the spacing histograms must be identical), with 4× the motion and
// 2× the lens (the largest spacing and, for the same primitives, the spacing sum never shrink);
// every frame through render_and_check (finite statistics and pixels, MODEL §8 invariants,
// histograms in [1, d_max] equal to the grid-level setups, every grid-level check on those).
#include <gtest/gtest.h>

#include <cstdio>

#include "hard_cases.hpp"
#include "hard_pipeline.hpp"

namespace blursim::hard {
namespace {

std::vector<HardCase> map(const std::vector<HardCase>& v, HardCase (*f)(const HardCase&)) {
  std::vector<HardCase> out;
  for (const auto& c : v) out.push_back(f(c));
  return out;
}

const stats::Histogram& hist(const FrameResult& r, const char* name) {
  return r.run.registry.get_histogram(name);
}

// Renders every frame of the case and its transforms; returns the base frames' results.
void run_pipeline_case(const std::vector<HardCase>& cases, std::uint64_t seed) {
  Findings F;
  CheckOptions opt;
  opt.continuity_pairs = 4;
  opt.angles = {0.7, -2.1};
  int frame = 0;
  for (const auto& group : by_camera(cases)) {
    const std::string what = frame_label(frame++, group);
    FrameResult base, turned, faster;
    render_and_check(hard_frame(group), base, F, opt, seed, what);
    render_and_check(hard_frame(map(group, quarter_turn)), turned, F, opt, seed + 1,
                     what + " (turned)");
    if (base.set_up.size() == turned.set_up.size())
      for (const char* h : {"aas.spacing_par", "aas.spacing_perp"}) {
        EXPECT_EQ(hist(base, h).buckets(), hist(turned, h).buckets()) << what << h;
        EXPECT_EQ(hist(base, h).summary().sum(), hist(turned, h).summary().sum()) << what << h;
      }
    // More blur: 4× the motion, and 2× the lens.
    std::vector<HardCase> more;
    for (const auto& c : group) more.push_back(motion_scaled(c, 4.0));
    render_and_check(hard_frame(more), faster, F, opt, seed + 2, what + " (motion x4)");
    auto never_finer = [&](const FrameResult& a, const FrameResult& b, const std::string& how) {
      for (const char* h : {"aas.spacing_par", "aas.spacing_perp"}) {
        EXPECT_GE(hist(b, h).summary().max(), hist(a, h).summary().max() * (1 - kRel))
            << what << how << h;
        if (a.set_up.size() == b.set_up.size()) {
          EXPECT_GE(hist(b, h).summary().sum(), hist(a, h).summary().sum() * (1 - kRel))
              << what << how << h;
        }
      }
    };
    never_finer(base, faster, " motion x4: ");
    if (group.front().cam.coc_scale > 0.0) {
      std::vector<HardCase> wider = group;
      for (auto& c : wider) c.cam.coc_scale *= 2.0;
      FrameResult lens;
      render_and_check(hard_frame(wider), lens, F, opt, seed + 3, what + " (lens x2)");
      never_finer(base, lens, " lens x2: ");
    }
  }
  std::printf("%d frames (and their transforms); grid-level checks of the primitives set up: %s",
              frame, F.summary().c_str());
  EXPECT_TRUE(F.ok()) << F.summary();
}

#define PIPELINE_CASE(name, cases_fn)                         \
  TEST(HardPipeline, name) {                                  \
    run_pipeline_case(cases_fn(pipeline_camera()), __LINE__); \
  }

BLURSIM_HARD_CASE_FAMILIES(PIPELINE_CASE)
BLURSIM_HARD_CASE_FAMILIES_HUGE_BLUR(PIPELINE_CASE)

// No blur: d = 1 exactly for every primitive, so AAS shades exactly what DS does (MODEL §8:
// with no blur, DS shades what per-pixel quad shading would), image and all.
TEST(HardPipeline, ZeroMotionAndZeroCoc) {
  run_pipeline_case(cases_zero_blur(pipeline_camera()), __LINE__);
  expect_zero_blur_shades_as_ds(aas_config(), [](const test::FrameRun& a) {
    EXPECT_EQ(a.registry.get_histogram("aas.spacing_par").summary().max(), 1.0);
    EXPECT_EQ(a.registry.get_histogram("aas.spacing_perp").summary().max(), 1.0);
  });
}

}  // namespace
}  // namespace blursim::hard
