// The hard cases of MODEL.md §5 through the whole pipeline in CPS mode (§5.7; 64×64 px, 4 spp):
// every check of render_and_check (finite statistics and pixels, the §8 invariants, the AAS
// spacing histograms equal to the grid-level setups'), and CPS's own: each rate's count is that
// of the rates cps_rate_index gives the grid-level setups; a quarter turn swaps w and h of every
// rate; 4× the motion never makes the cells smaller in total; and without blur CPS shades
// exactly as DS.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>

#include "hard_cases.hpp"
#include "hard_pipeline.hpp"
#include "models/shading/cps_rate.hpp"

namespace blursim::hard {
namespace {

using Rates = std::array<std::uint64_t, shading::kCpsRates.size()>;

Rates counted_rates(const FrameResult& r) {
  Rates out{};
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = r.run.c(("cps.rate_" + std::string(shading::kCpsRates[i].name)).c_str());
  return out;
}

// The rates of the primitives the pipeline set up, from their grid-level float setups.
Rates expected_rates(const FrameResult& r) {
  Rates out{};
  for (const HardCase& c : r.set_up)
    ++out[static_cast<std::size_t>(cps_rate_index(run_setups(c).f))];
  return out;
}

// The same counts with w and h exchanged (1x2 ↔ 2x1, 2x4 ↔ 4x2).
Rates turned(const Rates& r) {
  Rates out{};
  for (std::size_t i = 0; i < r.size(); ++i)
    for (std::size_t j = 0; j < r.size(); ++j)
      if (shading::kCpsRates[j].w == shading::kCpsRates[i].h &&
          shading::kCpsRates[j].h == shading::kCpsRates[i].w)
        out[j] = r[i];
  return out;
}

// Returns the rates counted over the base frames.
Rates run_cps_case(const std::vector<HardCase>& cases, std::uint64_t seed) {
  Rates total{};
  Findings F;
  const CheckOptions opt = what_if_options();
  int frame = 0;
  for (const auto& group : by_camera(cases)) {
    const std::string what = frame_label(frame++, group);
    FrameResult base, quarter, faster;
    render_and_check(hard_frame(group), base, F, opt, seed, what, cps_config());
    EXPECT_EQ(counted_rates(base), expected_rates(base)) << what;
    for (std::size_t i = 0; i < total.size(); ++i) total[i] += counted_rates(base)[i];
    EXPECT_EQ(base.run.c("cps.primitives"), base.set_up.size()) << what;

    std::vector<HardCase> turned_cases;
    for (const auto& c : group) turned_cases.push_back(quarter_turn(c));
    render_and_check(hard_frame(turned_cases), quarter, F, opt, seed + 1, what + " (turned)",
                     cps_config());
    if (base.set_up.size() == quarter.set_up.size()) {
      EXPECT_EQ(counted_rates(quarter), turned(counted_rates(base))) << what << " (turned)";
    }

    std::vector<HardCase> more;
    for (const auto& c : group) more.push_back(motion_scaled(c, 4.0));
    render_and_check(hard_frame(more), faster, F, opt, seed + 2, what + " (motion x4)",
                     cps_config());
    if (base.set_up.size() == faster.set_up.size()) {
      EXPECT_GE(faster.run.registry.get_value("cps.mean_cell_px").value(),
                base.run.registry.get_value("cps.mean_cell_px").value())
          << what << " (motion x4)";
    }
  }
  std::printf("%d frames in CPS mode (and their transforms); grid-level checks: %s", frame,
              F.summary().c_str());
  EXPECT_TRUE(F.ok()) << F.summary();
  return total;
}

std::uint64_t coarse(const Rates& r) {
  std::uint64_t n = 0;
  for (std::size_t i = 1; i < r.size(); ++i) n += r[i];
  return n;
}

#define CPS_CASE(name, cases_fn)                         \
  TEST(HardCps, name) {                                  \
    run_cps_case(cases_fn(pipeline_camera()), __LINE__); \
  }

BLURSIM_HARD_CASE_FAMILIES(CPS_CASE)

// Huge motion and huge CoC: AAS's coarsest spacings, so coarse rates too (the checks above on
// them, not only on the pixel rate).
TEST(HardCps, SpeedTowardsInfinity) {
  EXPECT_GT(coarse(run_cps_case(cases_speed_huge(pipeline_camera()), __LINE__)), 0u);
}
TEST(HardCps, CocLargerThanTheScreen) {
  const Rates r = run_cps_case(cases_coc_huge(pipeline_camera()), __LINE__);
  EXPECT_GT(r[6], 0u) << "4x4 for the primitives at d_max on both axes";
}

// No blur: every primitive at 1x1, which is the 1-px DS grid: exactly DS, image and all.
TEST(HardCps, ZeroMotionAndZeroCoc) {
  run_cps_case(cases_zero_blur(pipeline_camera()), __LINE__);
  expect_zero_blur_shades_as_ds(cps_config(), [](const test::FrameRun& c) {
    EXPECT_EQ(c.c("cps.rate_1x1"), c.c("cps.primitives"));
  });
}

}  // namespace
}  // namespace blursim::hard
