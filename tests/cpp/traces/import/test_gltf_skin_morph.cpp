// Skinning on the CPU and morph targets at shutter open and close.
#include <gtest/gtest.h>

#include "gltf_fixture.hpp"
#include "tests/cpp/support/command.hpp"
#include "traces/import/gltf_import.hpp"

namespace blursim::traces {
namespace {

void expect_vec3(glm::vec3 actual, glm::vec3 expected, float tolerance = 1e-4f) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

TEST(GltfSkin, SimpleSkinVerticesFollowTheirJoints) {
  // joints: node 1 (translation (0,1,0)) and its child node 2 (rotation about z, 90° at t=1).
  // Both inverse bind matrices are T(−0.5, −1, 0), so J0 = T(−0.5, 0, 0) and
  // J1(t) = T(0,1,0) · R(t) · T(−0.5,−1,0).
  GltfImportOptions options;
  options.animation.kind = AnimationSelection::Kind::index;
  options.animation.index = 0;
  options.time_open = 0.0f;
  options.time_close = 1.0f;
  const ImportedModel model =
      import_gltf(test::assets_dir() + "/basic/SimpleSkin/SimpleSkin.gltf", options);
  ASSERT_EQ(model.meshes.size(), 1u);
  const PosedMesh& mesh = model.meshes[0];
  ASSERT_EQ(mesh.vertex_count(), 10u);
  // vertex 8 = (0, 2, 0), fully on joint 1: at t=1, R90·(−0.5, 1, 0) + (0, 1, 0) = (−1, 0.5, 0)
  expect_vec3(mesh.positions_open[8], {-0.5f, 2.0f, 0.0f});
  expect_vec3(mesh.positions_close[8], {-1.0f, 0.5f, 0.0f}, 2e-3f);  // keys are 0.707, not √½
  // vertex 4 = (0, 1, 0), half on each: 0.5·(−0.5, 1, 0) + 0.5·(0, 0.5, 0)
  expect_vec3(mesh.positions_open[4], {-0.5f, 1.0f, 0.0f});
  expect_vec3(mesh.positions_close[4], {-0.25f, 0.75f, 0.0f}, 2e-3f);
  // vertex 0 = (0, 0, 0), on joint 0 only: does not move
  expect_vec3(mesh.positions_open[0], {-0.5f, 0.0f, 0.0f});
  expect_vec3(mesh.positions_close[0], {-0.5f, 0.0f, 0.0f});
}

TEST(GltfSkin, FoxIsSkinnedAtBothTimes) {
  GltfImportOptions options;
  options.animation.kind = AnimationSelection::Kind::index;
  options.animation.index = 2;  // Run
  options.time_open = 0.0f;
  options.time_close = 0.05f;
  const ImportedModel fox = import_gltf(test::assets_dir() + "/animated/Fox.glb", options);
  const ImportedModel rest = import_gltf(test::assets_dir() + "/animated/Fox.glb", {});
  ASSERT_EQ(fox.meshes.size(), 1u);
  float max_motion = 0.0f;
  float max_pose_change = 0.0f;
  for (std::size_t i = 0; i < fox.meshes[0].vertex_count(); ++i) {
    max_motion = std::max(max_motion, glm::length(fox.meshes[0].positions_close[i] -
                                                  fox.meshes[0].positions_open[i]));
    max_pose_change = std::max(max_pose_change, glm::length(fox.meshes[0].positions_open[i] -
                                                            rest.meshes[0].positions_open[i]));
  }
  EXPECT_GT(max_motion, 0.1f);  // the fox is about 100 units long and runs
  EXPECT_LT(max_motion, 100.0f);
  EXPECT_GT(max_pose_change, 0.1f);  // the first Run frame is not the bind pose
}

// One triangle with two morph targets: target 0 lifts every vertex by +z and bends the normal
// from +z to +y; target 1 moves vertex 0 by +x. Mesh default weights (0.25, 0); an animation
// takes the weights from (0, 0) at t=0 to (1, 0.5) at t=1.
std::filesystem::path write_morph(const std::filesystem::path& dir, bool node_weights) {
  test::GltfBuilder b;
  const int p = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  const int n = b.floats({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
  const int i = b.u16({0, 1, 2}, "SCALAR");
  const int lift = b.floats({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
  const int bend = b.floats({0, 1, -1, 0, 1, -1, 0, 1, -1}, "VEC3");
  const int shift = b.floats({1, 0, 0, 0, 0, 0, 0, 0, 0}, "VEC3");
  b.mesh_node(p, i,
              {{"attributes", {{"POSITION", p}, {"NORMAL", n}}},
               {"targets", {{{"POSITION", lift}, {"NORMAL", bend}}, {{"POSITION", shift}}}}});
  b.json()["meshes"][0]["weights"] = {0.25, 0.0};
  if (node_weights) b.json()["nodes"][0]["weights"] = {0.75, 0.0};
  const int times = b.floats({0.0f, 1.0f}, "SCALAR");
  const int weights = b.floats({0.0f, 0.0f, 1.0f, 0.5f}, "SCALAR");  // 2 targets × 2 keys
  b.json()["animations"] = {{
      {"samplers", {{{"input", times}, {"output", weights}}}},
      {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}}},
  }};
  return b.write(dir, "morph");
}

TEST(GltfMorph, WeightsAtBothTimesBlendPositionsAndNormals) {
  test::TempDir dir;
  const auto file = write_morph(dir.path(), false);
  const ImportedModel rest = import_gltf(file, {});
  expect_vec3(rest.meshes[0].positions_open[0], {0.0f, 0.0f, 0.25f});  // mesh default weights
  expect_vec3(rest.meshes[0].positions_close[1], {1.0f, 0.0f, 0.25f});

  GltfImportOptions options;
  options.animation.kind = AnimationSelection::Kind::all;
  options.time_open = 0.5f;   // weights (0.5, 0.25)
  options.time_close = 1.0f;  // weights (1, 0.5)
  const PosedMesh mesh = import_gltf(file, options).meshes[0];
  expect_vec3(mesh.positions_open[0], {0.25f, 0.0f, 0.5f});
  expect_vec3(mesh.positions_open[1], {1.0f, 0.0f, 0.5f});
  expect_vec3(mesh.positions_close[0], {0.5f, 0.0f, 1.0f});
  expect_vec3(mesh.positions_close[2], {0.0f, 1.0f, 1.0f});
  expect_vec3(mesh.normals_close[0], {0.0f, 1.0f, 0.0f});  // (0,0,1)+(0,1,−1)
  expect_vec3(mesh.normals_open[0], glm::normalize(glm::vec3(0.0f, 0.5f, 0.5f)));
}

TEST(GltfMorph, NodeWeightsOverrideMeshWeights) {
  test::TempDir dir;
  const ImportedModel rest = import_gltf(write_morph(dir.path(), true), {});
  expect_vec3(rest.meshes[0].positions_open[0], {0.0f, 0.0f, 0.75f});
}

}  // namespace
}  // namespace blursim::traces
