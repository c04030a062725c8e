// The trace builder: clip space with w = view depth, projection scales, lens radius, motion from
// animation, velocities and the camera path, the effects flags, materials and textures.
#include "traces/import/build_trace.hpp"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <glm/trigonometric.hpp>

#include "gltf_fixture.hpp"
#include "tests/cpp/support/command.hpp"
#include "traces/format/validate.hpp"
#include "traces/import/import_error.hpp"

namespace blursim::traces {
namespace {

using ::testing::HasSubstr;

InstanceDescription plane_at(glm::vec3 translation) {
  InstanceDescription plane;
  plane.kind = InstanceDescription::Kind::procedural;
  plane.shape.kind = ProceduralKind::plane;
  plane.shape.size = {2.0f, 2.0f};
  plane.transform.translation = translation;
  plane.transform.rotation.euler_degrees = {90.0f, 0.0f, 0.0f};  // the xz plane turned to face +z
  return plane;
}

SceneDescription still_scene() {
  SceneDescription scene;
  scene.source = "test";
  scene.camera.position = {0.0f, 0.0f, 5.0f};
  scene.camera.target = {0.0f, 0.0f, 0.0f};
  scene.camera.width = 200;
  scene.camera.height = 100;
  scene.camera.vertical_fov_degrees = 60.0f;
  scene.camera.near = 0.5f;
  scene.instances.push_back(plane_at({0.0f, 0.0f, -1.0f}));
  return scene;
}

TEST(BuildTrace, ClipWIsViewDepthAndProjectionScalesFollowTheFov) {
  const Trace trace = build_trace(still_scene(), ".");
  validate(trace);
  ASSERT_EQ(trace.frames.size(), 1u);
  const Frame& frame = trace.frames[0];
  const float tan_half = std::tan(glm::radians(30.0f));
  EXPECT_NEAR(frame.camera.proj_y, 1.0f / tan_half, 1e-5f);
  EXPECT_NEAR(frame.camera.proj_x, 1.0f / (2.0f * tan_half), 1e-5f);  // aspect 200/100
  EXPECT_EQ(frame.camera.near, 0.5f);
  ASSERT_EQ(frame.draws.size(), 1u);
  const Draw& draw = frame.draws[0];
  ASSERT_EQ(draw.vertices.size(), 4u);
  ASSERT_EQ(draw.indices.size(), 6u);
  for (const Vertex& v : draw.vertices) {
    // the plane is at z = −1, the camera at z = 5 looking down −z: depth 6
    EXPECT_NEAR(v.clip_open.w, 6.0f, 1e-5f);
    EXPECT_NEAR(v.clip_open.z, 6.0f - 0.5f, 1e-5f);  // z = d − near, so z/w = 1 − near/d
    EXPECT_NEAR(std::abs(v.clip_open.x), frame.camera.proj_x * 1.0f, 1e-5f);  // x_view = ±1
    EXPECT_NEAR(std::abs(v.clip_open.y), frame.camera.proj_y * 1.0f, 1e-5f);
    EXPECT_EQ(v.clip_open, v.clip_close);
    EXPECT_NEAR(v.normal.z, 1.0f, 1e-5f);  // facing the camera, in view space
  }
  EXPECT_FALSE(frame.effects.motion);
  EXPECT_FALSE(frame.effects.defocus);
  EXPECT_EQ(trace.source, "test");
}

TEST(BuildTrace, FrontFacesAreCounterClockwiseOnScreen) {
  const Frame frame = build_trace(still_scene(), ".").frames[0];
  const Draw& draw = frame.draws[0];
  for (std::size_t i = 0; i < draw.indices.size(); i += 3) {
    const auto ndc = [&](std::uint32_t k) {
      const glm::vec4 c = draw.vertices[k].clip_open;
      return glm::vec2(c.x / c.w, c.y / c.w);
    };
    const glm::vec2 a = ndc(draw.indices[i]), b = ndc(draw.indices[i + 1]),
                    c = ndc(draw.indices[i + 2]);
    EXPECT_GT((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x), 0.0f);
  }
}

TEST(BuildTrace, KnownPointsAtKnownDepthsThroughAnOffsetCamera) {
  SceneDescription scene = still_scene();
  scene.camera.position = {3.0f, 4.0f, 0.0f};
  scene.camera.target = {3.0f, 4.0f, -10.0f};  // looking down −z from (3,4,0)
  scene.instances[0] = plane_at({3.0f, 4.0f, -7.5f});
  const Frame frame = build_trace(scene, ".").frames[0];
  for (const Vertex& v : frame.draws[0].vertices) EXPECT_NEAR(v.clip_open.w, 7.5f, 1e-5f);
  EXPECT_NEAR(frame.camera.focus_distance, 10.0f, 1e-5f);  // default: the target distance
}

TEST(BuildTrace, LinearVelocityMovesClipPositionsAndSetsMotion) {
  SceneDescription scene = still_scene();
  scene.shutter.open_time = 1.0f;
  scene.shutter.close_time = 1.5f;
  scene.instances[0].linear_velocity = {0.0f, 0.0f,
                                        2.0f};  // towards the camera, 1 unit per shutter
  const Frame frame = build_trace(scene, ".").frames[0];
  for (const Vertex& v : frame.draws[0].vertices) {
    EXPECT_NEAR(v.clip_open.w, 6.0f, 1e-5f);
    EXPECT_NEAR(v.clip_close.w, 5.0f, 1e-5f);
  }
  EXPECT_TRUE(frame.effects.motion);
  EXPECT_EQ(frame.shutter.open_time, 1.0f);
  EXPECT_EQ(frame.shutter.close_time, 1.5f);
}

TEST(BuildTrace, AngularVelocityTurnsAboutTheInstanceOrigin) {
  SceneDescription scene = still_scene();
  scene.shutter.close_time = 1.0f;
  InstanceDescription& plane = scene.instances[0];
  plane.transform.rotation.euler_degrees = {0.0f, 0.0f, 0.0f};  // lying in xz at z = −1
  plane.angular_velocity_axis = {0.0f, 1.0f, 0.0f};
  plane.angular_velocity_degrees = 90.0f;  // a quarter turn over the shutter
  const Frame frame = build_trace(scene, ".").frames[0];
  // local corner (1, 0, 1) is at world (1, 0, 0), depth 5, at open; R_y(90°) takes the offset
  // (1, 0, 1) from the instance origin (0, 0, −1) to (1, 0, −1): world (1, 0, −2), depth 7
  const Vertex* corner = nullptr;
  for (const Vertex& v : frame.draws[0].vertices) {
    if (std::abs(v.clip_open.w - 5.0f) < 1e-4f && v.clip_open.x > 0.0f) corner = &v;
  }
  ASSERT_NE(corner, nullptr);
  EXPECT_NEAR(corner->clip_close.w, 7.0f, 1e-4f);
  EXPECT_NEAR(corner->clip_close.x, frame.camera.proj_x * 1.0f, 1e-4f);
  EXPECT_TRUE(frame.effects.motion);
}

TEST(BuildTrace, CameraPathAloneIsMotion) {
  SceneDescription scene = still_scene();
  scene.camera.position_close = glm::vec3(0.2f, 0.0f, 5.0f);
  scene.camera.target_close = glm::vec3(0.2f, 0.0f, 0.0f);
  const Frame frame = build_trace(scene, ".").frames[0];
  EXPECT_TRUE(frame.effects.motion);
  for (const Vertex& v : frame.draws[0].vertices) {
    EXPECT_NEAR(v.clip_close.x - v.clip_open.x, -0.2f * frame.camera.proj_x, 1e-5f);
  }
}

TEST(BuildTrace, LensRadiusFromApertureOrFocalLengthAndFNumber) {
  SceneDescription scene = still_scene();
  scene.camera.lens.focal_length = 0.05f;
  scene.camera.lens.f_number = 2.0f;
  scene.camera.lens.focus_distance = 6.0f;
  Frame frame = build_trace(scene, ".").frames[0];
  EXPECT_NEAR(frame.camera.lens_radius, 0.0125f, 1e-7f);  // 0.05 / (2·2)
  EXPECT_EQ(frame.camera.focus_distance, 6.0f);
  EXPECT_TRUE(frame.effects.defocus);
  EXPECT_FALSE(frame.effects.motion);
  scene.camera.lens.aperture_radius = 0.1f;  // wins over focal length / N
  frame = build_trace(scene, ".").frames[0];
  EXPECT_EQ(frame.camera.lens_radius, 0.1f);
  scene.camera.lens.aperture_shape = traces::ApertureShape::tapered_disk;
  scene.camera.lens.aperture_taper = 0.3f;
  scene.shutter.shape = traces::ShutterShape::tapered_box;
  scene.shutter.taper = 0.2f;
  frame = build_trace(scene, ".").frames[0];
  EXPECT_EQ(frame.shutter.aperture_shape, traces::ApertureShape::tapered_disk);
  EXPECT_EQ(frame.shutter.aperture_taper, 0.3f);
  EXPECT_EQ(frame.shutter.shape, traces::ShutterShape::tapered_box);
  EXPECT_EQ(frame.shutter.taper, 0.2f);
}

InstanceDescription gltf_instance(const std::string& path) {
  InstanceDescription instance;
  instance.kind = InstanceDescription::Kind::gltf;
  instance.gltf.path = path;
  return instance;
}

TEST(BuildTrace, AnimatedGltfGivesMotionStaticGltfDoesNot) {
  SceneDescription scene = still_scene();
  scene.instances = {gltf_instance("animated/BoxAnimated.gltf")};
  scene.shutter.open_time = 0.5f;
  scene.shutter.close_time = 0.6f;
  EXPECT_FALSE(build_trace(scene, test::assets_dir()).frames[0].effects.motion);  // no animation
  scene.instances[0].gltf.animation.kind = AnimationSelection::Kind::all;
  const Trace trace = build_trace(scene, test::assets_dir());
  EXPECT_TRUE(trace.frames[0].effects.motion);
  validate(trace);
}

TEST(BuildTrace, MaterialsTexturesAndSharedSources) {
  SceneDescription scene = still_scene();
  scene.camera.position = {0.0f, 50.0f, 300.0f};
  scene.camera.target = {0.0f, 40.0f, 0.0f};
  scene.instances = {gltf_instance("animated/Fox.glb"), gltf_instance("animated/Fox.glb"),
                     gltf_instance("kenney/AlienCake/tile.glb")};
  scene.instances[1].transform.translation = {100.0f, 0.0f, 0.0f};
  scene.instances[0].material.shader = ShaderKind::pattern;
  scene.instances[0].material.alu_ops_per_quad = 200;
  InstanceDescription grid;
  grid.shape.kind = ProceduralKind::grid;
  grid.shape.tessellation = 32;
  grid.material.base_color = {0.2f, 0.4f, 0.6f, 1.0f};
  scene.instances.push_back(grid);
  const Trace trace = build_trace(scene, test::assets_dir());
  validate(trace);
  const Frame& frame = trace.frames[0];
  EXPECT_EQ(frame.textures.size(), 1u);  // one fox texture, shared by both instances
  ASSERT_EQ(frame.draws.size(), 5u);     // fox, fox, the tile's 2 primitives, the grid
  const Material& fox0 = frame.materials[frame.draws[0].material];
  const Material& fox1 = frame.materials[frame.draws[1].material];
  EXPECT_EQ(fox0.shader, ShaderKind::pattern);
  EXPECT_EQ(fox0.alu_ops_per_quad, 200u);
  EXPECT_EQ(fox0.base_color_texture, 0);
  EXPECT_EQ(fox1.shader, ShaderKind::lambert);
  EXPECT_EQ(fox1.base_color_texture, 0);
  EXPECT_EQ(frame.materials[frame.draws[2].material].shader, ShaderKind::lambert);
  EXPECT_NE(frame.draws[2].material, frame.draws[3].material);  // the tile's dirt and foliage
  const Material& grid_material = frame.materials[frame.draws[4].material];
  EXPECT_EQ(grid_material.base_color, glm::vec4(0.2f, 0.4f, 0.6f, 1.0f));
  EXPECT_EQ(grid_material.base_color_texture, -1);
  EXPECT_EQ(frame.draws[4].indices.size(), 3u * 2u * 32u * 32u);
  EXPECT_THAT(frame.draws[0].name, HasSubstr("Fox"));
}

TEST(BuildTrace, MaterialOverrideReplacesGltfMaterials) {
  SceneDescription scene = still_scene();
  scene.instances = {gltf_instance("animated/Fox.glb")};
  scene.instances[0].material.override_gltf = true;
  scene.instances[0].material.base_color = {1.0f, 0.0f, 0.0f, 1.0f};
  const Frame frame = build_trace(scene, test::assets_dir()).frames[0];
  const Material& m = frame.materials[frame.draws[0].material];
  EXPECT_EQ(m.base_color, glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
  EXPECT_EQ(m.base_color_texture, -1);
}

TEST(BuildTrace, MirroredInstanceKeepsFrontFacesCounterClockwise) {
  SceneDescription scene = still_scene();
  scene.instances[0].transform.scale = {-1.0f, 1.0f, 1.0f};
  const Draw draw = build_trace(scene, ".").frames[0].draws[0];
  for (std::size_t i = 0; i < draw.indices.size(); i += 3) {
    const auto ndc = [&](std::uint32_t k) {
      const glm::vec4 c = draw.vertices[k].clip_open;
      return glm::vec2(c.x / c.w, c.y / c.w);
    };
    const glm::vec2 a = ndc(draw.indices[i]), b = ndc(draw.indices[i + 1]),
                    c = ndc(draw.indices[i + 2]);
    EXPECT_GT((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x), 0.0f);
  }
}

// A triangle at the origin and a camera node 10 units away looking at it: along +z with the
// identity rotation (a glTF camera looks down its local −z), or along +x turned 90° about y.
std::filesystem::path write_camera_scene(const std::filesystem::path& dir, bool turned) {
  test::GltfBuilder b = test::one_triangle();
  nlohmann::json camera_node = {{"camera", 0}};
  if (turned) {
    camera_node["translation"] = {10.0, 0.0, 0.0};
    camera_node["rotation"] = {0.0, std::sqrt(0.5), 0.0, std::sqrt(0.5)};
  } else {
    camera_node["translation"] = {0.0, 0.0, 10.0};
  }
  b.json()["nodes"].push_back(camera_node);
  b.json()["cameras"] = {{{"type", "perspective"},
                          {"perspective", {{"yfov", 0.8}, {"znear", 0.25}, {"aspectRatio", 1.5}}}}};
  return b.write(dir, turned ? "turned_camera" : "camera");
}

TEST(BuildTrace, GltfCameraGivesTheView) {
  test::TempDir dir;
  for (bool turned : {false, true}) {
    SCOPED_TRACE(turned);
    SceneDescription scene = still_scene();
    scene.instances = {gltf_instance(write_camera_scene(dir.path(), turned).string())};
    scene.instances[0].transform.translation = {0.0f, 0.0f, -5.0f};  // moves camera and triangle
    scene.camera.gltf_camera = GltfCameraReference{0, 0};
    const Trace trace = build_trace(scene, ".");
    validate(trace);
    const Frame& frame = trace.frames[0];
    EXPECT_NEAR(frame.camera.proj_y, 1.0f / std::tan(0.4f), 1e-5f);
    EXPECT_NEAR(frame.camera.proj_x, frame.camera.proj_y / 2.0f, 1e-5f);  // the scene's 200×100
    EXPECT_NEAR(frame.camera.near, 0.25f, 1e-7f);
    const Vertex& origin = frame.draws[0].vertices[0];
    EXPECT_NEAR(origin.clip_open.w, 10.0f, 1e-4f);
    EXPECT_NEAR(origin.clip_open.x, 0.0f, 1e-4f);
    EXPECT_NEAR(origin.clip_open.y, 0.0f, 1e-4f);
    // vertex 1 = (1, 0, 0): to the right of the camera on +z; 1 unit nearer to the one on +x
    const Vertex& x1 = frame.draws[0].vertices[1];
    if (turned) {
      EXPECT_NEAR(x1.clip_open.w, 9.0f, 1e-4f);
    } else {
      EXPECT_NEAR(x1.clip_open.x, frame.camera.proj_x, 1e-4f);
    }
  }
  SceneDescription geosphere = still_scene();
  geosphere.instances = {gltf_instance("khronos-vulkan-samples/geosphere.gltf")};
  geosphere.camera.gltf_camera = GltfCameraReference{0, 0};
  validate(build_trace(geosphere, test::assets_dir()));
  geosphere.camera.gltf_camera = GltfCameraReference{0, 5};
  EXPECT_THROW((void)build_trace(geosphere, test::assets_dir()), ImportError);
}

TEST(BuildTrace, UnlitGltfMaterialsGetTheUnlitShader) {
  test::TempDir dir;
  test::GltfBuilder b = test::one_triangle();
  b.json()["meshes"][0]["primitives"][0]["material"] = 0;
  b.json()["materials"] = {
      {{"extensions", {{"KHR_materials_unlit", nlohmann::json::object()}}},
       {"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 0.25, 1.0, 1.0}}}}}};
  b.json()["extensionsUsed"] = {"KHR_materials_unlit"};
  b.json()["extensionsRequired"] = {"KHR_materials_unlit"};
  SceneDescription scene = still_scene();
  scene.instances = {gltf_instance(b.write(dir.path(), "unlit").string())};
  const Frame frame = build_trace(scene, ".").frames[0];
  const Material& m = frame.materials[frame.draws[0].material];
  EXPECT_EQ(m.shader, ShaderKind::unlit);
  EXPECT_EQ(m.base_color, glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
}

TEST(BuildTrace, InvalidDescriptionsAreErrorsThatNameTheField) {
  const auto message = [](const SceneDescription& scene) -> std::string {
    try {
      (void)build_trace(scene, test::assets_dir());
    } catch (const ImportError& e) {
      return e.what();
    }
    return "no error";
  };
  SceneDescription scene = still_scene();
  scene.camera.width = 0;
  EXPECT_THAT(message(scene), HasSubstr("resolution"));
  scene = still_scene();
  scene.shutter.close_time = -1.0f;
  EXPECT_THAT(message(scene), HasSubstr("shutter.close_time"));
  scene = still_scene();
  scene.camera.target = scene.camera.position;
  EXPECT_THAT(message(scene), HasSubstr("coincide"));
  scene = still_scene();
  scene.camera.lens.focal_length = 0.05f;
  EXPECT_THAT(message(scene), HasSubstr("f_number"));
  scene = still_scene();
  scene.instances.push_back(gltf_instance("animated/NoSuchModel.gltf"));
  EXPECT_THAT(message(scene), HasSubstr("NoSuchModel.gltf"));
  EXPECT_THAT(message(scene), HasSubstr("instance 1"));
  scene = still_scene();
  scene.instances[0].shape.kind = ProceduralKind::sphere;
  scene.instances[0].shape.tessellation = 0;
  EXPECT_THAT(message(scene), HasSubstr("tessellation"));
}

}  // namespace
}  // namespace blursim::traces
