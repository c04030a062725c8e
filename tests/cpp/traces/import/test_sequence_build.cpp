// Scene sequences (SequenceDescription): frame k of a sequence is frame 0 of the same scene with
// its shutter moved k / frame_rate later and everything that moves moved on to that time; built
// here independently, as a one-frame scene per k, and compared vertex by vertex.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gltf_fixture.hpp"
#include "traces/format/validate.hpp"
#include "traces/import/build_trace.hpp"
#include "traces/import/import_error.hpp"

namespace blursim::traces {
namespace {

using ::testing::HasSubstr;

// A moving camera, a moving sphere and an animated glTF box, with a lens.
SceneDescription moving_scene() {
  SceneDescription scene;
  scene.source = "test";
  scene.camera.position = {0.0f, 1.0f, 6.0f};
  scene.camera.position_close = glm::vec3{0.2f, 1.0f, 5.8f};
  scene.camera.target = {0.0f, 0.0f, 0.0f};
  scene.camera.target_close = glm::vec3{0.1f, 0.0f, 0.0f};
  scene.camera.width = 160;
  scene.camera.height = 90;
  scene.camera.lens.aperture_radius = 0.05f;
  scene.shutter.open_time = 0.1f;
  scene.shutter.close_time = 0.1f + 1.0f / 48.0f;
  InstanceDescription sphere;
  sphere.kind = InstanceDescription::Kind::procedural;
  sphere.shape.kind = ProceduralKind::sphere;
  sphere.shape.tessellation = 6;
  sphere.linear_velocity = {3.0f, 0.0f, -1.0f};
  sphere.transform.translation = {-1.0f, 0.0f, 0.0f};
  scene.instances.push_back(sphere);
  InstanceDescription box;
  box.kind = InstanceDescription::Kind::gltf;
  box.gltf.path = "animated/BoxAnimated.gltf";
  box.gltf.animation.kind = AnimationSelection::Kind::all;
  scene.instances.push_back(box);
  return scene;
}

glm::vec3 on_path(glm::vec3 a, glm::vec3 b, float s, float dt) {
  return a + (b - a) * (s / dt);
}

// Frame 0 of `scene` with the clock moved on by tau: the shutter, the camera along its path,
// the sphere by its velocity (the glTF box follows the shutter times).
SceneDescription moved_on(SceneDescription scene, float tau) {
  const float dt = scene.shutter.close_time - scene.shutter.open_time;
  const CameraDescription c = scene.camera;
  scene.camera.position = on_path(c.position, *c.position_close, tau, dt);
  scene.camera.position_close = on_path(c.position, *c.position_close, tau + dt, dt);
  scene.camera.target = on_path(c.target, *c.target_close, tau, dt);
  scene.camera.target_close = on_path(c.target, *c.target_close, tau + dt, dt);
  scene.shutter.open_time += tau;
  scene.shutter.close_time += tau;
  InstanceDescription& sphere = scene.instances[0];
  sphere.transform.translation += sphere.linear_velocity * tau;
  return scene;
}

void expect_near(glm::vec4 a, glm::vec4 b, float tolerance) {
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(a[i], b[i], tolerance * (1.0f + std::abs(b[i])));
}

TEST(SceneSequence, EachFrameIsTheSceneMovedOnToItsShutter) {
  SceneDescription scene = moving_scene();
  scene.sequence = {4, 30.0f};
  const Trace trace = build_trace(scene, test::assets_dir());
  validate(trace);
  ASSERT_EQ(trace.frames.size(), 4u);
  for (std::uint32_t k = 0; k < 4; ++k) {
    SCOPED_TRACE(k);
    const float tau = static_cast<float>(k / 30.0);
    SceneDescription alone = moved_on(scene, tau);
    alone.sequence = {};
    const Trace expected = build_trace(alone, test::assets_dir());
    const Frame& got = trace.frames[k];
    const Frame& want = expected.frames[0];
    EXPECT_FLOAT_EQ(got.shutter.open_time, scene.shutter.open_time + tau);
    EXPECT_FLOAT_EQ(got.shutter.close_time, scene.shutter.close_time + tau);
    EXPECT_NEAR(got.camera.focus_distance, want.camera.focus_distance, 1e-5f);
    EXPECT_EQ(got.effects.motion, want.effects.motion);
    ASSERT_EQ(got.draws.size(), want.draws.size());
    for (std::size_t d = 0; d < got.draws.size(); ++d) {
      ASSERT_EQ(got.draws[d].vertices.size(), want.draws[d].vertices.size());
      EXPECT_EQ(got.draws[d].indices, want.draws[d].indices);
      for (std::size_t v = 0; v < got.draws[d].vertices.size(); ++v) {
        expect_near(got.draws[d].vertices[v].clip_open, want.draws[d].vertices[v].clip_open, 1e-4f);
        expect_near(got.draws[d].vertices[v].clip_close, want.draws[d].vertices[v].clip_close,
                    1e-4f);
      }
    }
  }
  // Frame 0 is the one-frame scene's, bit for bit.
  SceneDescription one = scene;
  one.sequence = {};
  const Trace single = build_trace(one, test::assets_dir());
  for (std::size_t d = 0; d < single.frames[0].draws.size(); ++d)
    for (std::size_t v = 0; v < single.frames[0].draws[d].vertices.size(); ++v) {
      EXPECT_EQ(trace.frames[0].draws[d].vertices[v].clip_open,
                single.frames[0].draws[d].vertices[v].clip_open);
      EXPECT_EQ(trace.frames[0].draws[d].vertices[v].clip_close,
                single.frames[0].draws[d].vertices[v].clip_close);
    }
}

TEST(SceneSequence, TheAnimationGoesOnPlaying) {
  SceneDescription scene = moving_scene();
  scene.instances.erase(scene.instances.begin());  // the animated box alone
  scene.camera.position_close.reset();
  scene.camera.target_close.reset();
  scene.sequence = {3, 24.0f};
  const Trace trace = build_trace(scene, test::assets_dir());
  // The box's animated part is somewhere else at each frame's shutter open.
  ASSERT_EQ(trace.frames.size(), 3u);
  for (std::size_t k = 1; k < 3; ++k) {
    bool moved = false;
    for (std::size_t d = 0; d < trace.frames[0].draws.size(); ++d)
      for (std::size_t v = 0; v < trace.frames[0].draws[d].vertices.size(); ++v)
        moved = moved || trace.frames[k].draws[d].vertices[v].clip_open !=
                             trace.frames[k - 1].draws[d].vertices[v].clip_open;
    EXPECT_TRUE(moved) << "frame " << k;
    EXPECT_TRUE(trace.frames[k].effects.motion);
  }
}

TEST(SceneSequence, InvalidSequencesAreErrorsThatSayTheFix) {
  SceneDescription scene = moving_scene();
  scene.sequence = {0, 24.0f};
  EXPECT_THAT([&] { (void)build_trace(scene, test::assets_dir()); },
              ::testing::ThrowsMessage<ImportError>(HasSubstr("frames must be within 1..256")));
  scene.sequence = {2, 0.0f};
  EXPECT_THAT([&] { (void)build_trace(scene, test::assets_dir()); },
              ::testing::ThrowsMessage<ImportError>(HasSubstr("frame_rate must be positive")));
  scene.sequence = {2, 60.0f};  // a 1/48 s shutter is longer than a 1/60 s frame
  EXPECT_THAT([&] { (void)build_trace(scene, test::assets_dir()); },
              ::testing::ThrowsMessage<ImportError>(HasSubstr("longer than a frame")));
  // 256 frames of a grid of 2 * 257^2 = 132,098 triangles: more than a trace may hold (2^25),
  // refused after the first frame, before the other 255 are made.
  SceneDescription big = moving_scene();
  big.instances.resize(1);
  big.instances[0].shape.kind = ProceduralKind::grid;
  big.instances[0].shape.tessellation = 257;
  big.sequence = {256, 24.0f};
  EXPECT_THAT([&] { (void)build_trace(big, test::assets_dir()); },
              ::testing::ThrowsMessage<ImportError>(HasSubstr("fewer frames")));
  scene.sequence = {2, 24.0f};
  scene.shutter.close_time = scene.shutter.open_time;  // a moving camera, no time to move in
  EXPECT_THAT([&] { (void)build_trace(scene, test::assets_dir()); },
              ::testing::ThrowsMessage<ImportError>(HasSubstr("no speed")));
}

}  // namespace
}  // namespace blursim::traces
