// Golden results of small runs (tests/golden/README.md): a subset of stats.json (counts, compared
// exactly) and an 8×8-block average of image.exr as text (per-value |Δ| ≤ 1e-5). With
// BLURSIM_UPDATE_GOLDEN=1 the files are rewritten from the current build instead.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "pipeline_support.hpp"
#include "tests/cpp/support/command.hpp"

namespace blursim::test {
namespace {

constexpr int kBlock = 8;
constexpr double kImageTolerance = 1e-5;

// Results of the model, not of the traversal's efficiency: raster.tiles, raster.sample_tests and
// raster.samples_skipped change whenever the bounds get tighter, without changing any result, so
// they are left out.
const char* const kStats[] = {"frame.pixels",
                              "frame.samples",
                              "raster.triangles",
                              "raster.triangles_culled.near",
                              "raster.triangles_culled.offscreen",
                              "raster.triangles_culled.degenerate",
                              "raster.samples_covered",
                              "depth.passed",
                              "depth.failed",
                              "shading.lookups",
                              "shading.quads_shaded",
                              "shading.unique_quads",
                              "shading.helper_lanes",
                              "shading.ref_fallbacks",
                              "cache.hits",
                              "cache.misses",
                              "cache.evictions"};

struct GoldenCase {
  const char* name;
  std::vector<std::string> sets;              // on top of configs/quick.yaml
  std::vector<const char*> extra_stats = {};  // pinned on top of kStats
  friend void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.name; }
};

std::vector<GoldenCase> cases() {
  return {{"quick", {}},
          {"motion_only",
           {test_scene_set("motion_only"), "frame.width=96", "frame.height=64", "frame.spp=4"}},
          {"defocus_only",
           {test_scene_set("defocus_only"), "frame.width=96", "frame.height=64", "frame.spp=4"}},
          // An AAS run with a small cache: the grid setup, its counted cost and the spacings.
          {"aas_motion",
           {test_scene_set("motion_only"), "frame.width=96", "frame.height=64", "frame.spp=4",
            "shading.mode=aas", "cache.capacity_quads=64"},
           {"aas.primitives", "aas.anisotropic", "aas.setup_ops", "aas.vertex_ops",
            "aas.motion_fallbacks", "aas.isotropic_fallbacks"}},
          // The same with the bound about the hull's nearest direction (aas.direction: nearest).
          {"aas_nearest_motion",
           {test_scene_set("motion_only"), "frame.width=96", "frame.height=64", "frame.spp=4",
            "shading.mode=aas", "aas.direction=nearest", "cache.capacity_quads=64"},
           {"aas.primitives", "aas.anisotropic", "aas.setup_ops", "aas.vertex_ops",
            "aas.motion_fallbacks", "aas.isotropic_fallbacks"}},
          // AAS with its bounds per sub-triangle on courtyard's dolly (big triangles, diverging
          // motions), cut where the cut needs fewer quads.
          {"aas_split_courtyard",
           {scene_set("traces/scenes/courtyard.yaml"), "frame.width=96", "frame.height=64",
            "frame.spp=4", "shading.mode=aas_split", "cache.capacity_quads=64"},
           {"aas.primitives", "aas.setups", "aas.anisotropic", "aas.setup_ops", "aas.vertex_ops",
            "aas.motion_fallbacks", "aas.isotropic_fallbacks"}},
          // Coarse pixel shading on courtyard, at 320x180 where its dolly is fast enough for
          // coarse rates: the rates (cps.*) and their quads.
          {"cps_courtyard",
           {scene_set("traces/scenes/courtyard.yaml"), "frame.width=320", "frame.height=180",
            "frame.spp=4", "shading.mode=cps", "cache.capacity_quads=64"},
           {"aas.primitives", "aas.setup_ops", "cps.primitives", "cps.rate_1x1", "cps.rate_1x2",
            "cps.rate_2x1", "cps.rate_2x2", "cps.rate_2x4", "cps.rate_4x2", "cps.rate_4x4"}},
          // Texture-space shading on courtyard (textured, a dolly): texel cells at each lookup's
          // level, their quads, and the setup with the band and the Jacobian.
          {"tss_courtyard",
           {scene_set("traces/scenes/courtyard.yaml"), "frame.width=160", "frame.height=90",
            "frame.spp=4", "shading.mode=texture_space", "cache.capacity_quads=64"},
           {"aas.primitives", "aas.setup_ops", "tss.primitives", "tss.barycentric"}},
          // A cycle-level run: the timed model's total.
          {"cycle_motion",
           {test_scene_set("motion_only"), "frame.width=96", "frame.height=64", "frame.spp=4",
            "timing.mode=cycle"},
           {"cycles.total"}}};
}

std::string stats_text(const nlohmann::json& j, const GoldenCase& c) {
  std::ostringstream s;
  for (const char* k : kStats) s << k << ' ' << count(j, k) << '\n';
  for (const char* k : c.extra_stats) s << k << ' ' << count(j, k) << '\n';
  return s.str();
}

// Block means of R, G, B: a header "width height block" then one "r,g,b" line per block, rows
// top to bottom.
std::string image_text(const io::Image& img) {
  const int W = static_cast<int>(img.width()), H = static_cast<int>(img.height());
  const int bw = (W + kBlock - 1) / kBlock, bh = (H + kBlock - 1) / kBlock;
  std::ostringstream s;
  s << bw << ' ' << bh << ' ' << kBlock << '\n';
  const std::vector<float>* ch[3] = {&img.channel("R"), &img.channel("G"), &img.channel("B")};
  char buf[128];
  for (int by = 0; by < bh; ++by)
    for (int bx = 0; bx < bw; ++bx) {
      double sum[3] = {0, 0, 0};
      int n = 0;
      for (int y = by * kBlock; y < std::min(H, (by + 1) * kBlock); ++y)
        for (int x = bx * kBlock; x < std::min(W, (bx + 1) * kBlock); ++x, ++n)
          for (int c = 0; c < 3; ++c) sum[c] += (*ch[c])[static_cast<std::size_t>(y * W + x)];
      std::snprintf(buf, sizeof buf, "%.9g,%.9g,%.9g\n", sum[0] / n, sum[1] / n, sum[2] / n);
      s << buf;
    }
  return s.str();
}

std::vector<double> numbers(const std::string& text) {
  std::vector<double> v;
  std::string cleaned = text;
  for (char& c : cleaned)
    if (c == ',') c = ' ';
  std::istringstream in(cleaned);
  double x;
  while (in >> x) v.push_back(x);
  return v;
}

bool updating() {
  const char* e = std::getenv("BLURSIM_UPDATE_GOLDEN");
  return e && std::string(e) == "1";
}

class Golden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(Golden, MatchesTheStoredResults) {
  const GoldenCase& c = GetParam();
  TempDir dir;
  ASSERT_TRUE(run_command("configs/quick.yaml", c.sets, dir.path()));
  const auto j = read_json(dir / "stats.json");
  const std::string stats = stats_text(j, c);
  const std::string image = image_text(io::read_exr(dir / "image.exr"));
  const auto folder = source_path("tests/golden") / c.name;
  if (updating()) {
    write_text(folder / "stats.txt", stats);
    write_text(folder / "image.csv", image);
    std::printf("updated %s\n", folder.string().c_str());
    return;
  }
  ASSERT_TRUE(std::filesystem::exists(folder / "stats.txt"))
      << folder
      << " has no golden files; run with BLURSIM_UPDATE_GOLDEN=1 (tests/golden/README.md)";
  // Counts: exact, line by line so that a failure names the statistic.
  std::istringstream want(read_text(folder / "stats.txt")), got(stats);
  std::string wl, gl;
  while (std::getline(want, wl)) {
    ASSERT_TRUE(std::getline(got, gl)) << "missing " << wl;
    EXPECT_EQ(gl, wl) << c.name;
  }
  // Image blocks: |Δ| ≤ 1e-5.
  const auto a = numbers(read_text(folder / "image.csv")), b = numbers(image);
  ASSERT_EQ(a.size(), b.size()) << c.name << ": image size";
  ASSERT_GE(a.size(), 3u);
  ASSERT_EQ(a[0], b[0]);
  ASSERT_EQ(a[1], b[1]);
  int bad = 0;
  for (std::size_t i = 3; i < a.size(); ++i)
    if (!(std::fabs(a[i] - b[i]) <= kImageTolerance) && ++bad <= 5)
      ADD_FAILURE() << c.name << ": block value " << (i - 3) << " is " << b[i] << ", golden "
                    << a[i];
  EXPECT_EQ(bad, 0) << c.name;
}

INSTANTIATE_TEST_SUITE_P(Scenes, Golden, ::testing::ValuesIn(cases()),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace blursim::test
