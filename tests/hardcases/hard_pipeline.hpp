// The whole pipeline in AAS, CPS or texture-space mode on hard cases: frames of 64×64 px at 4 spp
// built in the test from HardCases (each over a static background triangle, so that the ratio
// statistics have non-zero denominators wherever the camera lets anything be seen), rendered with
// render_frame and finished with finish_statistics (which throws on a violated MODEL.md §8
// invariant), then checked:
//  - every statistic the registry holds is finite, but a ratio of nothing (0/0: a frame in which
//    no sample is covered, under a lens whose CoC is beyond 1e20 px), which finish_statistics
//    reports as NaN (null in stats.json), and image.rmse and image.psnr, documented as null
//    without a reference image; every pixel of the image, the heat map and the sample-count map
//    is finite;
//  - the AAS spacing histograms are within [1, d_max], and are exactly those of the grid-level
//    setups of the primitives the pipeline sets up (which every check of hard_checks.hpp then
//    runs on, with the pipeline's camera and f_S, f_A).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "hard_cases.hpp"
#include "hard_checks.hpp"
#include "models/raster/bounds.hpp"
#include "models/raster/sample_pattern.hpp"
#include "models/shading/filter_spectrum.hpp"
#include "sim/pipeline/model_settings.hpp"
#include "tests/cpp/sim/pipeline/pipeline_support.hpp"

namespace blursim::hard {

inline constexpr std::uint32_t kFramePx = 64, kFrameSpp = 4;

inline HardCamera pipeline_camera() {
  return HardCamera{64.0, 64.0, 0.0, 10.0, 0.05};
}

// AAS at 64×64 px, 4 spp, with the default direction (mean) or the nearest one.
inline const config::RunConfig& aas_config(
    shading::AasDirection direction = shading::AasDirection::mean) {
  static const config::RunConfig mean = test::make_config(
      "frame: {width: 64, height: 64, spp: 4}\nshading: {mode: aas}\naas: {max_spacing: 8}\n");
  static const config::RunConfig nearest = test::make_config(
      "frame: {width: 64, height: 64, spp: 4}\nshading: {mode: aas}\n"
      "aas: {max_spacing: 8, direction: nearest}\n");
  return direction == shading::AasDirection::mean ? mean : nearest;
}

// CPS at the same size (MODEL.md §5.7): the AAS setups, then a screen-aligned rate each.
inline const config::RunConfig& cps_config() {
  static const config::RunConfig cps = test::make_config(
      "frame: {width: 64, height: 64, spp: 4}\nshading: {mode: cps}\naas: {max_spacing: 8}\n");
  return cps;
}

// Texture space (MODEL.md §5.8) at the same size; with d_max = 1 no blur reduces any spacing (the
// band is the pixel's box cut by two slabs of 1 px).
inline const config::RunConfig& tss_config(bool unblurred = false) {
  static const config::RunConfig tss = test::make_config(
      "frame: {width: 64, height: 64, spp: 4}\nshading: {mode: texture_space}\n"
      "aas: {max_spacing: 8}\n");
  static const config::RunConfig pixel = test::make_config(
      "frame: {width: 64, height: 64, spp: 4}\nshading: {mode: texture_space}\n"
      "aas: {max_spacing: 1}\n");
  return unblurred ? pixel : tss;
}

// The frame with texture coordinates from each vertex's open position: (x/w, y/w) in 8 units
// per NDC unit (an 8 × 8 repeat of a 1 × 1 texture over the screen, turned by the projection).
inline traces::Frame textured(traces::Frame f) {
  for (auto& d : f.draws)
    for (auto& v : d.vertices) {
      const float w = v.clip_open.w;
      v.uv =
          w != 0.0f
              ? glm::vec2(v.clip_open.x / w, v.clip_open.y / w + 0.25f * v.clip_open.x / w) * 8.0f
              : glm::vec2(0.0f);
    }
  return f;
}

// The f_S, f_A and d_max the pipeline's AAS grid uses for this config and frame.
inline shading::AasParams pipeline_params(const config::RunConfig& c, const traces::Frame& f) {
  return shading::aas_params(pipeline::grid_frame_settings(c, f, {}, false));
}

// The cases of one frame share its camera; the frame's lens radius a gives the pipeline's CoC
// scale min(W/2·P00, H/2·P11)·a = 32·a (P00 = P11 = 1), exactly the cases' coc_scale.
inline traces::Frame hard_frame(const std::vector<HardCase>& cases) {
  const HardCamera& cam = cases.front().cam;
  traces::Frame f = test::make_frame(kFramePx, kFramePx, kFrameSpp);
  f.camera.near = static_cast<float>(cam.near);
  f.camera.focus_distance = static_cast<float>(cam.focus);
  f.camera.lens_radius = static_cast<float>(cam.coc_scale / (0.5 * cam.width));
  f.effects.defocus = f.camera.lens_radius > 0.0f;
  // The background: static and behind everything (z/w = 0.99), on the focal plane (no CoC)
  // unless that is too near (then at 1e-3 or twice the near plane) or too far for its clip
  // coordinates, 4·F, to be floats (then at F/16, where its CoC is 15·k/F, as small as k/F).
  traces::Draw background;
  double F = std::max(cam.focus, std::max(1e-3, 2.0 * cam.near));
  if (F > 1e37) F = cam.focus / 16.0;
  for (glm::dvec2 p : {glm::dvec2{-4, -4}, glm::dvec2{8, -4}, glm::dvec2{-4, 8}}) {
    const glm::vec4 v = to_float(glm::dvec4{p.x * F, p.y * F, 0.99 * F, F});
    background.indices.push_back(static_cast<std::uint32_t>(background.vertices.size()));
    background.vertices.push_back(test::vertex(v, v, glm::vec4(0.2f, 0.3f, 0.4f, 1.0f)));
  }
  f.draws.push_back(background);
  traces::Draw d;
  for (std::size_t k = 0; k < cases.size(); ++k)
    for (std::size_t i = 0; i < 3; ++i) {
      const glm::vec4 o = to_float(cases[k].open[i]), c = to_float(cases[k].close[i]);
      f.effects.motion = f.effects.motion || o != c;
      d.indices.push_back(static_cast<std::uint32_t>(d.vertices.size()));
      d.vertices.push_back(test::vertex(o, c, glm::vec4(0.9f, 0.5f - 0.1f * float(i), 0.1f, 1.0f)));
    }
  f.draws.push_back(d);
  return f;
}

// The cases in runs of the same camera: each run is one frame.
inline bool same_camera(const HardCamera& a, const HardCamera& b) {
  return a.width == b.width && a.height == b.height && a.coc_scale == b.coc_scale &&
         a.focus == b.focus && a.near == b.near;
}

inline std::vector<std::vector<HardCase>> by_camera(const std::vector<HardCase>& cases) {
  std::vector<std::vector<HardCase>> groups;
  for (const auto& c : cases) {
    if (groups.empty() || !same_camera(groups.back().front().cam, c.cam)) groups.emplace_back();
    groups.back().push_back(c);
  }
  return groups;
}

// How a frame of the suites is named in their messages: its number and its first case.
inline std::string frame_label(int frame, const std::vector<HardCase>& group) {
  return "frame " + std::to_string(frame) + "\n" + describe(group.front());
}

// The checks of the what-if grids' suites (CPS, texture space): two continuity pairs and one
// turn, fewer than AAS's own suite runs, since they share its setup.
inline CheckOptions what_if_options() {
  CheckOptions opt;
  opt.continuity_pairs = 2;
  opt.angles = {0.7};
  return opt;
}

// The primitives the pipeline sets up an AAS grid for, in its order, as its set_up_aas_grid
// builds them (culled near / degenerate / off screen, no valid reference: none).
inline std::vector<HardCase> primitives_set_up(const traces::Frame& f, const config::RunConfig& c,
                                               const shading::AasParams& params) {
  std::vector<HardCase> out;
  const geometry::Viewport vp{float(kFramePx), float(kFramePx)};
  const geometry::LensShear lens = geometry::make_lens_shear(
      f.camera.proj_x, f.camera.proj_y, f.camera.lens_radius, f.camera.focus_distance);
  geometry::EffectSwitches fx;
  fx.motion = f.effects.motion;
  fx.defocus = f.effects.defocus;
  const auto t_ref = static_cast<float>(c.shading.t_ref);
  const float near = f.camera.near;
  for (const auto& draw : f.draws)
    for (std::size_t t = 0; t + 2 < draw.indices.size(); t += 3) {
      const auto& a = draw.vertices[draw.indices[t]];
      const auto& b = draw.vertices[draw.indices[t + 1]];
      const auto& e = draw.vertices[draw.indices[t + 2]];
      const geometry::Triangle5D tri =
          geometry::make_triangle(a.clip_open, b.clip_open, e.clip_open, a.clip_close, b.clip_close,
                                  e.clip_close, lens, fx, t_ref);
      bool all_behind = true;
      for (std::size_t i = 0; i < 3; ++i)
        all_behind = all_behind && !(tri.open[i].w > near) && !(tri.close[i].w > near);
      if (all_behind) continue;
      if (tri.open[0] == tri.open[1] && tri.open[1] == tri.open[2] &&
          tri.close[0] == tri.close[1] && tri.close[1] == tri.close[2])
        continue;
      if (raster::TriangleBounds(tri, near, vp).pixels().empty()) continue;
      bool valid = shading::ReferenceTriangle(tri, t_ref, near, vp).valid();
      for (float tt : {0.0f, 1.0f})
        valid = valid || (tri.moves && shading::ReferenceTriangle(tri, tt, near, vp).valid());
      if (!valid) continue;
      HardCase h;
      h.cam = HardCamera{double(kFramePx), double(kFramePx),
                         tri.defocused ? 32.0 * double(f.camera.lens_radius) : 0.0,
                         f.camera.focus_distance > 0.0f ? double(f.camera.focus_distance) : 1.0,
                         double(near)};
      h.params = params;
      for (std::size_t i = 0; i < 3; ++i) {
        h.open[i] = glm::dvec4(tri.open[i]);
        h.close[i] = glm::dvec4(tri.close[i]);
      }
      h.force_moves = tri.moves;  // build() then sets moves = tri.moves (open ≠ close, or forced)
      out.push_back(h);
    }
  return out;
}

struct FrameResult {
  test::FrameRun run;
  std::vector<HardCase> set_up;  // the primitives given an AAS grid
};

// The ratios finish_statistics sets, with the counter they divide by: a ratio of nothing (0/0,
// a frame where no sample is tested or shaded, or no primitive set up) is reported as NaN, which
// stats.json writes as null. Every other value must be finite, but image.rmse and image.psnr,
// documented as null without a reference image (never given here).
inline const char* null_when_zero(const std::string& value) {
  if (value == "raster.ste") return "raster.sample_tests";
  if (value == "shading.rate") return "frame.pixels";
  if (value == "shading.reshade_factor") return "shading.unique_quads";
  if (value == "aas.setup_ops_per_triangle") return "aas.primitives";
  if (value == "cps.mean_cell_px") return "cps.primitives";
  if (value == "cache.hit_rate") return "shading.lookups";
  return nullptr;
}

// Renders and checks one frame with config `c` (AAS or CPS); grid-level checks of every
// primitive set up go into F.
inline void render_and_check(const traces::Frame& f, FrameResult& r, Findings& F,
                             const CheckOptions& opt, std::uint64_t seed, const std::string& what,
                             const config::RunConfig& c) {
  ASSERT_NO_THROW(test::render(c, f, r.run)) << what;  // finish_statistics checks MODEL §8
  const stats::Registry& reg = r.run.registry;
  for (const auto& d : reg.descriptors()) {
    switch (d.kind) {
      case stats::Kind::counter:
        break;  // integers
      case stats::Kind::value: {
        if (d.name == "image.rmse" || d.name == "image.psnr") break;
        const double v = reg.get_value(d.name).value();
        const char* denominator = null_when_zero(d.name);
        if (denominator != nullptr && reg.get_counter(denominator).value() == 0) {
          EXPECT_TRUE(std::isnan(v)) << what << ": " << d.name << " of nothing is null";
          ++F.undefined_ratios;
        } else {
          EXPECT_TRUE(std::isfinite(v)) << what << ": " << d.name << " = " << v;
        }
        break;
      }
      case stats::Kind::distribution: {
        const auto& x = reg.get_distribution(d.name);
        for (double v : {x.sum(), x.min(), x.max(), x.mean(), x.stddev()})
          EXPECT_TRUE(std::isfinite(v)) << what << ": " << d.name;
        break;
      }
      case stats::Kind::histogram: {
        const auto& h = reg.get_histogram(d.name);
        const auto& x = h.summary();
        for (double v : {x.sum(), x.min(), x.max(), x.mean(), x.stddev()})
          EXPECT_TRUE(std::isfinite(v)) << what << ": " << d.name;
        break;
      }
    }
  }
  auto finite_image = [&](const io::Image& im, const char* which) {
    for (const auto& name : im.channel_names()) {
      long bad = 0;
      for (float v : im.channel(name)) bad += !std::isfinite(v);
      EXPECT_EQ(bad, 0) << what << ": " << which << " channel " << name;
    }
  };
  finite_image(r.run.images.image, "image");
  finite_image(r.run.images.heatmap, "heat map");
  finite_image(r.run.images.sample_counts, "sample counts");

  // The spacing histograms: within the clamps, and exactly the grid-level setups'.
  const shading::AasParams params = pipeline_params(c, f);
  r.set_up = primitives_set_up(f, c, params);
  const double d_max = params.max_spacing;
  stats::Histogram par(1.0, 65.0, 128), perp(1.0, 65.0, 128);
  for (std::size_t k = 0; k < r.set_up.size(); ++k) {
    const Setups s = run_setups(r.set_up[k]);
    par.sample(s.f.d_par);
    perp.sample(s.f.d_perp);
    check_case(r.set_up[k], seed + 7919 * k, opt, F);
  }
  EXPECT_EQ(r.run.c("aas.primitives"), r.set_up.size()) << what;
  for (const auto& [name, want] :
       {std::pair{"aas.spacing_par", &par}, std::pair{"aas.spacing_perp", &perp}}) {
    const stats::Histogram& got = reg.get_histogram(name);
    EXPECT_EQ(got.underflow(), 0u) << what << ": " << name;
    EXPECT_EQ(got.overflow(), 0u) << what << ": " << name;
    EXPECT_GE(got.summary().min(), 1.0) << what << ": " << name;
    EXPECT_LE(got.summary().max(), d_max) << what << ": " << name;
    EXPECT_EQ(got.buckets(), want->buckets()) << what << ": " << name;
    EXPECT_EQ(got.summary().sum(), want->summary().sum()) << what << ": " << name;
    EXPECT_EQ(got.summary().count(), want->summary().count()) << what << ": " << name;
  }
}

inline void render_and_check(const traces::Frame& f, FrameResult& r, Findings& F,
                             const CheckOptions& opt, std::uint64_t seed, const std::string& what,
                             shading::AasDirection direction = shading::AasDirection::mean) {
  render_and_check(f, r, F, opt, seed, what, aas_config(direction));
}

// Without blur a grid mode `c` (AAS, CPS) shades exactly as DS: every zero-blur frame rendered
// in both, the shading and cache counters and the image equal; `also` checks the mode's own
// statistics of each frame.
template <typename Also>
void expect_zero_blur_shades_as_ds(const config::RunConfig& c, const Also& also) {
  const config::RunConfig ds =
      test::make_config("frame: {width: 64, height: 64, spp: 4}\nshading: {mode: ds}\n");
  for (const auto& group : by_camera(cases_zero_blur(pipeline_camera()))) {
    const traces::Frame f = hard_frame(group);
    test::FrameRun g, d;
    test::render(c, f, g);
    test::render(ds, f, d);
    also(g);
    for (const char* k : {"shading.lookups", "shading.quads_shaded", "shading.unique_quads",
                          "shading.helper_lanes", "cache.hits", "cache.misses"})
      EXPECT_EQ(g.c(k), d.c(k)) << k;
    for (const char* ch : {"R", "G", "B"})
      EXPECT_EQ(g.images.image.channel(ch), d.images.image.channel(ch)) << ch;
  }
}

// A quarter turn about the screen centre of a square viewport, exact in float: clip (x, y) →
// (y, −x) (screen positions and motions turn by 90°).
inline HardCase quarter_turn(const HardCase& c) {
  HardCase r = c;
  r.has_screen = false;
  for (auto* p : {&r.open, &r.close})
    for (auto& v : *p) v = {v.y, -v.x, v.z, v.w};
  return r;
}

}  // namespace blursim::hard
