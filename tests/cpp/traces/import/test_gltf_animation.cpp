// Node animation sampled at shutter open and close, against values computed by hand from the
// files' keyframes.
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gltf_fixture.hpp"
#include "tests/cpp/support/command.hpp"
#include "traces/import/gltf_import.hpp"
#include "traces/import/import_error.hpp"

namespace blursim::traces {
namespace {

using ::testing::HasSubstr;

void expect_vec3(glm::vec3 actual, glm::vec3 expected, float tolerance = 1e-5f) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

GltfImportOptions animated(std::uint32_t index, float open, float close) {
  GltfImportOptions options;
  options.animation.kind = AnimationSelection::Kind::index;
  options.animation.index = index;
  options.time_open = open;
  options.time_close = close;
  return options;
}

TEST(GltfAnimation, AnimatedTriangleRotatesAboutZ) {
  // keys at 0, 0.25, 0.5, ...: identity, 90° about z, 180°, ... (LINEAR, slerp)
  const std::string file = test::assets_dir() + "/animated/AnimatedTriangle.gltf";
  const ImportedModel model = import_gltf(file, animated(0, 0.125f, 0.25f));
  ASSERT_EQ(model.meshes.size(), 1u);
  const PosedMesh& mesh = model.meshes[0];
  const float h = std::sqrt(0.5f);
  expect_vec3(mesh.positions_open[1], {h, h, 0.0f}, 1e-3f);          // (1,0,0) turned 45°
  expect_vec3(mesh.positions_close[1], {0.0f, 1.0f, 0.0f}, 1e-3f);   // turned 90°
  expect_vec3(mesh.positions_close[2], {-1.0f, 0.0f, 0.0f}, 1e-3f);  // (0,1,0) turned 90°
  // no animation selected: the rest pose at both times
  const ImportedModel rest = import_gltf(file, {});
  expect_vec3(rest.meshes[0].positions_open[1], {1.0f, 0.0f, 0.0f});
  expect_vec3(rest.meshes[0].positions_close[1], {1.0f, 0.0f, 0.0f});
}

TEST(GltfAnimation, BoxAnimatedTranslatesThenRotatesItsInnerBox) {
  // node 0 translation y: 0 at t=0, 2.52 at t=1.25..2.5; node 2 (mesh 0) rotation: identity until
  // 1.25, 180° about x at 2.5. At t=0.625: +1.26 in y, no rotation. At t=1.875: +2.52, and half
  // of the 180° slerp = 90° about x: (x, y, z) → (x, −z, y).
  const std::string file = test::assets_dir() + "/animated/BoxAnimated.gltf";
  const ImportedModel rest = import_gltf(file, {});
  const ImportedModel moving = import_gltf(file, animated(0, 0.625f, 1.875f));
  ASSERT_EQ(rest.meshes.size(), 2u);
  ASSERT_EQ(moving.meshes.size(), 2u);
  // the scene lists node 3 (outer_box) before node 0, whose grandchild carries inner_box
  ASSERT_EQ(moving.meshes[0].name, "outer_box");
  ASSERT_EQ(moving.meshes[1].name, "inner_box");
  const PosedMesh& inner_rest = rest.meshes[1];
  const PosedMesh& inner = moving.meshes[1];
  ASSERT_EQ(inner.vertex_count(), inner_rest.vertex_count());
  for (std::size_t i = 0; i < inner.vertex_count(); ++i) {
    const glm::vec3 p = inner_rest.positions_open[i];
    expect_vec3(inner.positions_open[i], p + glm::vec3(0.0f, 1.26f, 0.0f), 1e-4f);
    expect_vec3(inner.positions_close[i], {p.x, -p.z + 2.52f, p.y}, 1e-4f);
  }
  // the outer box (node 3) is not animated
  for (std::size_t i = 0; i < moving.meshes[0].vertex_count(); ++i) {
    EXPECT_EQ(moving.meshes[0].positions_open[i], moving.meshes[0].positions_close[i]);
  }
}

TEST(GltfAnimation, SelectionByNameAndUnknownNames) {
  const std::string file = test::assets_dir() + "/animated/Fox.glb";
  GltfImportOptions options;
  options.animation.kind = AnimationSelection::Kind::name;
  options.animation.name = "Walk";
  options.time_open = 0.1f;
  options.time_close = 0.2f;
  const ImportedModel walk = import_gltf(file, options);
  bool moved = false;
  for (std::size_t i = 0; i < walk.meshes[0].vertex_count(); ++i) {
    moved = moved || glm::length(walk.meshes[0].positions_close[i] -
                                 walk.meshes[0].positions_open[i]) > 1e-3f;
  }
  EXPECT_TRUE(moved);
  options.animation.name = "Dance";
  try {
    (void)import_gltf(file, options);
    FAIL() << "expected an ImportError";
  } catch (const ImportError& e) {
    EXPECT_THAT(e.what(), HasSubstr("Dance"));
    EXPECT_THAT(e.what(), HasSubstr("'Walk'"));  // says which names exist
  }
  options.animation.kind = AnimationSelection::Kind::index;
  options.animation.index = 3;
  EXPECT_THROW((void)import_gltf(file, options), ImportError);
}

// Two triangles on their own nodes: node 0 translated by a STEP channel, node 1 by CUBICSPLINE.
std::filesystem::path write_step_and_cubic(const std::filesystem::path& dir) {
  test::GltfBuilder b;
  const int p = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  const int i = b.u16({0, 1, 2}, "SCALAR");
  b.mesh_node(p, i);
  b.mesh_node(p, i);
  const int step_times = b.floats({0.0f, 1.0f, 2.0f}, "SCALAR");
  const int step_values = b.floats({0, 0, 0, 5, 0, 0, 9, 0, 0}, "VEC3");
  const int cubic_times = b.floats({0.0f, 2.0f}, "SCALAR");
  // per key: in-tangent, value, out-tangent (x only)
  const int cubic_values =
      b.floats({0, 0, 0, 1, 0, 0, 3, 0, 0, /**/ 5, 0, 0, 4, 0, 0, 0, 0, 0}, "VEC3");
  b.json()["animations"] = {{
      {"samplers",
       {{{"input", step_times}, {"output", step_values}, {"interpolation", "STEP"}},
        {{"input", cubic_times}, {"output", cubic_values}, {"interpolation", "CUBICSPLINE"}}}},
      {"channels",
       {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}},
        {{"sampler", 1}, {"target", {{"node", 1}, {"path", "translation"}}}}}},
  }};
  return b.write(dir, "step_cubic");
}

TEST(GltfAnimation, StepHoldsAndCubicSplineFollowsTheHermite) {
  test::TempDir dir;
  const auto file = write_step_and_cubic(dir.path());
  const ImportedModel model = import_gltf(file, animated(0, 0.5f, 1.0f));
  ASSERT_EQ(model.meshes.size(), 2u);
  // STEP: 0 until t=1, then 5
  expect_vec3(model.meshes[0].positions_open[0], {0.0f, 0.0f, 0.0f});
  expect_vec3(model.meshes[0].positions_close[0], {5.0f, 0.0f, 0.0f});
  // CUBICSPLINE on [0, 2] (keyframes_test derives these): 1.84375 at s = 0.25, 2 at s = 0.5
  expect_vec3(model.meshes[1].positions_open[0], {1.84375f, 0.0f, 0.0f});
  expect_vec3(model.meshes[1].positions_close[0], {2.0f, 0.0f, 0.0f});
  expect_vec3(model.meshes[1].positions_close[1], {3.0f, 0.0f, 0.0f});
}

TEST(GltfAnimation, BadChannelsAreErrorsNotCrashes) {
  test::TempDir dir;
  test::GltfBuilder b = test::one_triangle();
  const int times = b.floats({1.0f, 0.5f}, "SCALAR");  // decreasing
  const int values = b.floats({0, 0, 0, 1, 1, 1}, "VEC3");
  b.json()["animations"] = {{
      {"samplers", {{{"input", times}, {"output", values}, {"interpolation", "LINEAR"}}}},
      {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}}},
  }};
  const auto file = b.write(dir.path(), "bad_times");
  try {
    (void)import_gltf(file, animated(0, 0.0f, 1.0f));
    FAIL() << "expected an ImportError";
  } catch (const ImportError& e) {
    EXPECT_THAT(e.what(), HasSubstr("bad_times.gltf"));
    EXPECT_THAT(e.what(), HasSubstr("animation 0 channel 0"));
    EXPECT_THAT(e.what(), HasSubstr("increasing"));
  }
}

}  // namespace
}  // namespace blursim::traces
