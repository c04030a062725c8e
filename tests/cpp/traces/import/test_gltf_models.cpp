// The shipped models import with the triangle counts their own accessors give. The expected
// counts are computed here independently with tinygltf: walk the scene's node tree and add
// index count / 3 of every primitive of every mesh a node instances.
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include "gltf_fixture.hpp"
#include "traces/import/gltf_import.hpp"

namespace blursim::traces {
namespace {

std::size_t node_triangles(const tinygltf::Model& model, int node) {
  const tinygltf::Node& n = model.nodes[static_cast<std::size_t>(node)];
  std::size_t triangles = 0;
  if (n.mesh >= 0) {
    for (const auto& p : model.meshes[static_cast<std::size_t>(n.mesh)].primitives) {
      const int accessor = p.indices >= 0 ? p.indices : p.attributes.at("POSITION");
      triangles += model.accessors[static_cast<std::size_t>(accessor)].count / 3;
    }
  }
  for (int child : n.children) triangles += node_triangles(model, child);
  return triangles;
}

std::size_t expected_triangles(const std::string& file) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  const bool binary = file.size() > 4 && file.substr(file.size() - 4) == ".glb";
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, file)
                         : loader.LoadASCIIFromFile(&model, &err, &warn, file);
  EXPECT_TRUE(ok) << err;
  std::size_t triangles = 0;
  const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
  for (int root : model.scenes[static_cast<std::size_t>(scene)].nodes) {
    triangles += node_triangles(model, root);
  }
  return triangles;
}

std::size_t imported_triangles(const ImportedModel& model) {
  std::size_t triangles = 0;
  for (const PosedMesh& mesh : model.meshes) triangles += mesh.triangle_count();
  return triangles;
}

class ShippedModel : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedModel, TriangleCountMatchesItsAccessors) {
  const std::string file = test::assets_dir() + "/" + GetParam();
  const ImportedModel model = import_gltf(file, {});
  EXPECT_EQ(imported_triangles(model), expected_triangles(file));
  for (const PosedMesh& mesh : model.meshes) {
    ASSERT_EQ(mesh.positions_close.size(), mesh.vertex_count());
    ASSERT_EQ(mesh.normals_open.size(), mesh.vertex_count());
    ASSERT_TRUE(mesh.uvs.empty() || mesh.uvs.size() == mesh.vertex_count());
    for (std::uint32_t index : mesh.indices) ASSERT_LT(index, mesh.vertex_count());
    for (const glm::vec3& n : mesh.normals_open) ASSERT_NEAR(glm::length(n), 1.0f, 1e-3f);
    ASSERT_LT(mesh.material, static_cast<std::int32_t>(model.materials.size()));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Assets, ShippedModel,
    ::testing::Values("animated/AnimatedTriangle.gltf", "animated/BoxAnimated.gltf",
                      "animated/animations.gltf", "animated/Fox.glb",
                      "DepthOfFieldExample/DepthOfFieldExample.glb", "basic/cube/cube.gltf",
                      "basic/sphere/sphere.gltf", "basic/torus/torus.gltf",
                      "basic/CornellBox/CornellBox.glb", "basic/SimpleSkin/SimpleSkin.gltf",
                      "kenney/AlienCake/alien.glb", "kenney/AlienCake/cakeBirthday.glb",
                      "kenney/AlienCake/tile.glb", "kenney/ship/craft_speederD.gltf",
                      "khronos-vulkan-samples/teapot.gltf", "khronos-vulkan-samples/torusknot.gltf",
                      "khronos-vulkan-samples/geosphere.gltf",
                      "khronos-vulkan-samples/primitives/primitives.gltf"));

TEST(ShippedModels, KnownTriangleCounts) {
  // from the models' sources (traces/assets/CREDITS.md)
  const auto count = [](const char* path) {
    return imported_triangles(import_gltf(test::assets_dir() + "/" + path, {}));
  };
  EXPECT_EQ(count("animated/Fox.glb"), 576u);
  EXPECT_EQ(count("khronos-vulkan-samples/teapot.gltf"), 9128u);
  EXPECT_EQ(count("khronos-vulkan-samples/torusknot.gltf"), 2880u);
  EXPECT_EQ(count("basic/cube/cube.gltf"), 12u);
  EXPECT_EQ(count("animated/AnimatedTriangle.gltf"), 1u);
}

TEST(ShippedModels, FoxHasItsBaseColourTextureAndSampler) {
  const ImportedModel fox = import_gltf(test::assets_dir() + "/animated/Fox.glb", {});
  ASSERT_EQ(fox.textures.size(), 1u);
  const Texture& texture = fox.textures[0];
  EXPECT_GT(texture.width, 0u);
  EXPECT_GT(texture.height, 0u);
  EXPECT_EQ(texture.format, TexelFormat::rgba8_srgb);
  EXPECT_EQ(texture.texels.size(), std::size_t{texture.width} * texture.height * 4);
  ASSERT_EQ(fox.meshes.size(), 1u);
  ASSERT_GE(fox.meshes[0].material, 0);
  EXPECT_EQ(fox.materials[static_cast<std::size_t>(fox.meshes[0].material)].texture, 0);
  EXPECT_EQ(fox.meshes[0].uvs.size(), fox.meshes[0].vertex_count());
}

TEST(ShippedModels, GeosphereCarriesItsPerspectiveCamera) {
  const ImportedModel model =
      import_gltf(test::assets_dir() + "/khronos-vulkan-samples/geosphere.gltf", {});
  ASSERT_EQ(model.cameras.size(), 1u);
  EXPECT_TRUE(model.cameras[0].perspective);
  EXPECT_GT(model.cameras[0].yfov_radians, 0.0f);
  EXPECT_GT(model.cameras[0].znear, 0.0f);
}

}  // namespace
}  // namespace blursim::traces
