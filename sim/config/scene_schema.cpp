// Every key of a scene YAML, declared once, and the mapping onto traces::SceneDescription.
#include <cmath>

#include "sim/config/config_loader.hpp"
#include "sim/config/scene_file.hpp"

namespace blursim::config {
namespace {

using traces::ProceduralKind;
using traces::ShaderKind;

enum class ShapeChoice { none, plane, grid, sphere, torus };

// The YAML's own shape: one field per key, converted to SceneDescription after validation.
struct InstanceFile {
  std::string name;
  std::filesystem::path gltf;
  std::int64_t gltf_scene;
  std::string animation;
  struct {
    ShapeChoice kind;
    std::int64_t tessellation;
    glm::vec2 size;
    double radius, major_radius, minor_radius;
  } shape;
  struct {
    glm::vec3 translation, rotation, scale;
    std::optional<glm::vec4> quaternion;
  } transform;
  glm::vec3 velocity;
  struct {
    glm::vec3 axis;
    double degrees_per_second;
  } angular_velocity;
  struct {
    ShaderKind shader;
    glm::vec4 base_color;
    double pattern_frequency;
    std::int64_t alu_ops_per_quad;
    bool override_gltf;
  } material;
};

struct SceneFile {
  std::string description;
  std::vector<InstanceFile> instances;
  struct {
    glm::vec3 position, target, up;
    std::optional<glm::vec3> position_close, target_close;
    double fov_degrees, near;
    std::int64_t width, height, spp;
    struct {
      std::int64_t instance, camera;
    } gltf;
  } camera;
  struct {
    double aperture_radius, focal_length, f_number, focus_distance, aperture_taper;
    traces::ApertureShape aperture_shape;
  } lens;
  struct {
    double open, close, taper;
    traces::ShutterShape shape;
  } shutter;
  struct {
    glm::vec3 direction, color, ambient;
  } light;
  glm::vec3 background;
};

constexpr double kBig = 1.0e7;  // scene units: bounds that keep float arithmetic meaningful

Schema<InstanceFile> build_instance_schema() {
  Schema<InstanceFile> s;
  s.text("name", BLURSIM_FIELD(name),
         {.def = "", .doc = "prefix of the draw names; empty: the file stem or the shape kind"});
  s.path("gltf", BLURSIM_FIELD(gltf),
         {.required = false,
          .must_exist = true,
          .doc = "a .gltf or .glb model, relative to the scene file; give this or shape.kind"});
  s.integer("gltf_scene", BLURSIM_FIELD(gltf_scene),
            {.def = -1,
             .min = -1,
             .max = 1 << 20,
             .unit = "",
             .doc = "glTF scene index; -1: the file's default scene"});
  s.text("animation", BLURSIM_FIELD(animation),
         {.def = "none",
          .doc = "glTF animation sampled at shutter open and close: none (rest pose), all, an "
                 "index, or a name"});
  s.choice("shape.kind", BLURSIM_FIELD(shape.kind),
           Schema<InstanceFile>::ChoiceOptions<ShapeChoice>{
               .names = {{"none", ShapeChoice::none},
                         {"plane", ShapeChoice::plane},
                         {"grid", ShapeChoice::grid},
                         {"sphere", ShapeChoice::sphere},
                         {"torus", ShapeChoice::torus}},
               .def = "none",
               .doc = "procedural shape (instead of gltf): plane, grid (N×N quads), UV sphere or "
                      "torus"});
  s.integer("shape.tessellation", BLURSIM_FIELD(shape.tessellation),
            {.def = 16,
             .min = 1,
             .max = 2048,
             .unit = "segments",
             .doc = "segments per side (grid), rings (sphere), tube segments (torus); large "
                    "values give micro-triangles"});
  s.vector("shape.size", BLURSIM_FIELD(shape.size),
           {.def = {1.0, 1.0}, .unit = "units", .doc = "plane and grid extent along x and z"});
  s.real("shape.radius", BLURSIM_FIELD(shape.radius),
         {.def = 0.5, .min = 1e-6, .max = kBig, .unit = "units", .doc = "sphere radius"});
  s.real("shape.major_radius", BLURSIM_FIELD(shape.major_radius),
         {.def = 0.5,
          .min = 1e-6,
          .max = kBig,
          .unit = "units",
          .doc = "torus: distance from its centre to the centre of the tube"});
  s.real("shape.minor_radius", BLURSIM_FIELD(shape.minor_radius),
         {.def = 0.2, .min = 1e-6, .max = kBig, .unit = "units", .doc = "torus: tube radius"});
  s.vector("transform.translation", BLURSIM_FIELD(transform.translation),
           {.def = {0, 0, 0}, .unit = "units", .doc = "position at shutter open"});
  s.vector("transform.rotation", BLURSIM_FIELD(transform.rotation),
           {.def = {0, 0, 0},
            .unit = "degrees",
            .doc = "Euler angles about world x, then y, then z, at shutter open"});
  s.vector("transform.quaternion", BLURSIM_FIELD(transform.quaternion),
           {.def = {0, 0, 0, 1},
            .unit = "",
            .doc = "rotation as a quaternion (x, y, z, w); wins over transform.rotation"});
  s.vector("transform.scale", BLURSIM_FIELD(transform.scale),
           {.def = {1, 1, 1}, .unit = "", .doc = "scale along x, y, z"});
  s.vector(
      "velocity", BLURSIM_FIELD(velocity),
      {.def = {0, 0, 0}, .unit = "units/s", .doc = "linear velocity added to any glTF animation"});
  s.vector(
      "angular_velocity.axis", BLURSIM_FIELD(angular_velocity.axis),
      {.def = {0, 1, 0}, .unit = "", .doc = "world axis of the spin, through the instance origin"});
  s.real("angular_velocity.degrees_per_second", BLURSIM_FIELD(angular_velocity.degrees_per_second),
         {.def = 0.0, .min = -kBig, .max = kBig, .unit = "degrees/s", .doc = "spin rate"});
  s.choice("material.shader", BLURSIM_FIELD(material.shader),
           Schema<InstanceFile>::ChoiceOptions<ShaderKind>{
               .names = choice_names(traces::shader_kind_names),
               .def = "lambert",
               .doc = "shader: unlit, lambert (directional light), or pattern (procedural "
                      "high-frequency stripes with a known box-filtered value)"});
  s.vector("material.base_color", BLURSIM_FIELD(material.base_color),
           {.def = {0.8, 0.8, 0.8, 1.0},
            .unit = "linear RGBA",
            .doc = "base colour of procedural shapes and of glTF primitives without a material"});
  s.real(
      "material.pattern_frequency", BLURSIM_FIELD(material.pattern_frequency),
      {.def = 8.0, .min = 0.0, .max = 1e6, .unit = "cycles/uv", .doc = "pattern shader frequency"});
  s.integer("material.alu_ops_per_quad", BLURSIM_FIELD(material.alu_ops_per_quad),
            {.def = 64,
             .min = 1,
             .max = 1 << 20,
             .unit = "ops",
             .doc = "shading cost per quad, for the shader-array timing model"});
  s.boolean("material.override_gltf", BLURSIM_FIELD(material.override_gltf),
            {.def = false, .doc = "give every glTF primitive this material"});
  s.check([](const InstanceFile& i, const FlatValues& flat, ExitCode code) {
    const bool has_gltf = !i.gltf.empty();
    const bool has_shape = i.shape.kind != ShapeChoice::none;
    if (has_gltf == has_shape) {
      auto it = flat.find(has_gltf ? "shape.kind" : "gltf");
      const SourceLocation where = it != flat.end() ? it->second.where
                                   : flat.empty()   ? SourceLocation{"(scene)"}
                                                    : flat.begin()->second.where;
      throw ConfigError(code, where, "gltf",
                        has_gltf ? "an instance has either `gltf` or `shape.kind`, not both"
                                 : "an instance needs `gltf: model.glb` or `shape: {kind: grid}`");
    }
  });
  return s;
}

const Schema<InstanceFile>& instance_schema() {
  static const Schema<InstanceFile> s = build_instance_schema();
  return s;
}

Schema<SceneFile> build_scene_schema() {
  Schema<SceneFile> s;
  s.text("description", BLURSIM_FIELD(description),
         {.def = "", .doc = "free text about the scene"});
  s.records("instances", BLURSIM_FIELD(instances), instance_schema(),
            "the objects of the scene: glTF models or procedural shapes, each with a transform "
            "and motion");
  s.vector("camera.position", BLURSIM_FIELD(camera.position),
           {.def = {0, 1, 5}, .unit = "units", .doc = "eye position at shutter open"});
  s.vector("camera.target", BLURSIM_FIELD(camera.target),
           {.def = {0, 0, 0}, .unit = "units", .doc = "point looked at, at shutter open"});
  s.vector("camera.position_close", BLURSIM_FIELD(camera.position_close),
           {.def = {0, 0, 0}, .unit = "units", .doc = "eye position at shutter close"});
  s.vector("camera.target_close", BLURSIM_FIELD(camera.target_close),
           {.def = {0, 0, 0}, .unit = "units", .doc = "point looked at, at shutter close"});
  s.vector("camera.up", BLURSIM_FIELD(camera.up),
           {.def = {0, 1, 0}, .unit = "", .doc = "up vector"});
  s.real(
      "camera.fov_degrees", BLURSIM_FIELD(camera.fov_degrees),
      {.def = 45.0, .min = 1.0, .max = 170.0, .unit = "degrees", .doc = "vertical field of view"});
  s.real("camera.near", BLURSIM_FIELD(camera.near),
         {.def = 0.1, .min = 1e-6, .max = kBig, .unit = "units", .doc = "near plane (view depth)"});
  s.integer("camera.width", BLURSIM_FIELD(camera.width),
            {.def = 1280, .min = 1, .max = 16384, .unit = "px", .doc = "image width"});
  s.integer("camera.height", BLURSIM_FIELD(camera.height),
            {.def = 720, .min = 1, .max = 16384, .unit = "px", .doc = "image height"});
  s.integer("camera.spp", BLURSIM_FIELD(camera.spp),
            {.def = 16, .min = 1, .max = 64, .unit = "samples", .doc = "samples per pixel"});
  s.integer("camera.gltf.instance", BLURSIM_FIELD(camera.gltf.instance),
            {.def = -1,
             .min = -1,
             .max = 1 << 20,
             .unit = "",
             .doc = "use a glTF camera of this instance (index into instances); -1: the camera "
                    "keys above"});
  s.integer(
      "camera.gltf.camera", BLURSIM_FIELD(camera.gltf.camera),
      {.def = 0, .min = 0, .max = 1 << 20, .unit = "", .doc = "index into the file's cameras"});
  s.real("lens.aperture_radius", BLURSIM_FIELD(lens.aperture_radius),
         {.def = 0.0,
          .min = 0.0,
          .max = kBig,
          .unit = "units",
          .doc = "thin-lens aperture radius; 0: from focal_length and f_number, or a pinhole"});
  s.real("lens.focal_length", BLURSIM_FIELD(lens.focal_length),
         {.def = 0.0,
          .min = 0.0,
          .max = kBig,
          .unit = "units",
          .doc = "focal length (0.05 = 50 mm in metres); radius = focal_length / (2 f_number)"});
  s.real("lens.f_number", BLURSIM_FIELD(lens.f_number),
         {.def = 0.0, .min = 0.0, .max = 1e4, .unit = "", .doc = "f-number N"});
  s.real("lens.focus_distance", BLURSIM_FIELD(lens.focus_distance),
         {.def = 0.0,
          .min = 0.0,
          .max = kBig,
          .unit = "units",
          .doc = "view depth in focus; 0: the distance from the camera to its target"});
  s.choice("lens.aperture_shape", BLURSIM_FIELD(lens.aperture_shape),
           Schema<SceneFile>::ChoiceOptions<traces::ApertureShape>{
               .names = choice_names(traces::aperture_shape_names),
               .def = "disk",
               .doc = "aperture weight shape recorded in the trace"});
  s.real(
      "lens.aperture_taper", BLURSIM_FIELD(lens.aperture_taper),
      {.def = 0.0, .min = 0.0, .max = 1.0, .unit = "radius", .doc = "tapered disk fall-off width"});
  s.real(
      "shutter.open", BLURSIM_FIELD(shutter.open),
      {.def = 0.0, .min = -kBig, .max = kBig, .unit = "s", .doc = "shutter open, animation clock"});
  s.real("shutter.close", BLURSIM_FIELD(shutter.close),
         {.def = 1.0 / 48.0,
          .min = -kBig,
          .max = kBig,
          .unit = "s",
          .doc = "shutter close (default: a 180° shutter at 24 frames per second)"});
  s.choice("shutter.shape", BLURSIM_FIELD(shutter.shape),
           Schema<SceneFile>::ChoiceOptions<traces::ShutterShape>{
               .names = choice_names(traces::shutter_shape_names),
               .def = "box",
               .doc = "shutter weight shape recorded in the trace"});
  s.real("shutter.taper", BLURSIM_FIELD(shutter.taper),
         {.def = 0.0, .min = 0.0, .max = 0.5, .unit = "shutter", .doc = "tapered box ramp length"});
  s.vector("light.direction", BLURSIM_FIELD(light.direction),
           {.def = {0.3, 1.0, 0.5}, .unit = "", .doc = "world direction towards the light"});
  s.vector("light.color", BLURSIM_FIELD(light.color),
           {.def = {1, 1, 1}, .unit = "linear RGB", .doc = "light colour"});
  s.vector("light.ambient", BLURSIM_FIELD(light.ambient),
           {.def = {0.1, 0.1, 0.1}, .unit = "linear RGB", .doc = "ambient light"});
  s.vector("background", BLURSIM_FIELD(background),
           {.def = {0, 0, 0}, .unit = "linear RGB", .doc = "colour where nothing is drawn"});
  s.check([](const SceneFile& f, const FlatValues& flat, ExitCode code) {
    auto where = [&](const char* key) {
      auto it = flat.find(key);
      return it != flat.end() ? it->second.where : SourceLocation{"(scene)"};
    };
    if (f.shutter.close < f.shutter.open)
      throw ConfigError(code, where("shutter.close"), "shutter.close",
                        "the shutter closes before it opens");
    if (f.instances.empty())
      throw ConfigError(code, where("instances"), "instances",
                        "a scene needs at least one instance");
    if (f.camera.gltf.instance >= static_cast<std::int64_t>(f.instances.size()))
      throw ConfigError(code, where("camera.gltf.instance"), "camera.gltf.instance",
                        "there are only " + std::to_string(f.instances.size()) + " instances");
  });
  return s;
}

const Schema<SceneFile>& scene_schema() {
  static const Schema<SceneFile> s = build_scene_schema();
  return s;
}

traces::AnimationSelection animation_of(const std::string& text) {
  traces::AnimationSelection a;
  if (text == "none") return a;
  if (text == "all") {
    a.kind = traces::AnimationSelection::Kind::all;
  } else if (!text.empty() && text.find_first_not_of("0123456789") == std::string::npos &&
             text.size() < 9) {
    a.kind = traces::AnimationSelection::Kind::index;
    a.index = static_cast<std::uint32_t>(std::stoul(text));
  } else {
    a.kind = traces::AnimationSelection::Kind::name;
    a.name = text;
  }
  return a;
}

traces::InstanceDescription to_description(const InstanceFile& f) {
  traces::InstanceDescription d;
  d.name = f.name;
  if (!f.gltf.empty()) {
    d.kind = traces::InstanceDescription::Kind::gltf;
    d.gltf.path = f.gltf.string();
    if (f.gltf_scene >= 0) d.gltf.scene = static_cast<std::uint32_t>(f.gltf_scene);
    d.gltf.animation = animation_of(f.animation);
  } else {
    d.kind = traces::InstanceDescription::Kind::procedural;
    static constexpr ProceduralKind kinds[] = {ProceduralKind::plane, ProceduralKind::plane,
                                               ProceduralKind::grid, ProceduralKind::sphere,
                                               ProceduralKind::torus};
    d.shape.kind = kinds[static_cast<int>(f.shape.kind)];
    d.shape.tessellation = static_cast<std::uint32_t>(f.shape.tessellation);
    d.shape.size = f.shape.size;
    d.shape.radius = static_cast<float>(f.shape.radius);
    d.shape.major_radius = static_cast<float>(f.shape.major_radius);
    d.shape.minor_radius = static_cast<float>(f.shape.minor_radius);
  }
  d.transform.translation = f.transform.translation;
  d.transform.rotation.euler_degrees = f.transform.rotation;
  d.transform.rotation.quaternion = f.transform.quaternion;
  d.transform.scale = f.transform.scale;
  d.linear_velocity = f.velocity;
  d.angular_velocity_axis = f.angular_velocity.axis;
  d.angular_velocity_degrees = static_cast<float>(f.angular_velocity.degrees_per_second);
  d.material.shader = f.material.shader;
  d.material.base_color = f.material.base_color;
  d.material.pattern_frequency = static_cast<float>(f.material.pattern_frequency);
  d.material.alu_ops_per_quad = static_cast<std::uint32_t>(f.material.alu_ops_per_quad);
  d.material.override_gltf = f.material.override_gltf;
  return d;
}

traces::SceneDescription to_description(const SceneFile& f, const std::filesystem::path& file) {
  traces::SceneDescription d;
  d.source = file.filename().string();
  for (const auto& i : f.instances) d.instances.push_back(to_description(i));
  auto& c = d.camera;
  c.position = f.camera.position;
  c.target = f.camera.target;
  c.position_close = f.camera.position_close;
  c.target_close = f.camera.target_close;
  c.up = f.camera.up;
  c.vertical_fov_degrees = static_cast<float>(f.camera.fov_degrees);
  c.near = static_cast<float>(f.camera.near);
  if (f.camera.gltf.instance >= 0)
    c.gltf_camera = traces::GltfCameraReference{static_cast<std::uint32_t>(f.camera.gltf.instance),
                                                static_cast<std::uint32_t>(f.camera.gltf.camera)};
  c.width = static_cast<std::uint32_t>(f.camera.width);
  c.height = static_cast<std::uint32_t>(f.camera.height);
  c.spp = static_cast<std::uint32_t>(f.camera.spp);
  c.lens.aperture_radius = static_cast<float>(f.lens.aperture_radius);
  c.lens.focal_length = static_cast<float>(f.lens.focal_length);
  c.lens.f_number = static_cast<float>(f.lens.f_number);
  c.lens.focus_distance = static_cast<float>(f.lens.focus_distance);
  c.lens.aperture_shape = f.lens.aperture_shape;
  c.lens.aperture_taper = static_cast<float>(f.lens.aperture_taper);
  d.shutter.open_time = static_cast<float>(f.shutter.open);
  d.shutter.close_time = static_cast<float>(f.shutter.close);
  d.shutter.shape = f.shutter.shape;
  d.shutter.taper = static_cast<float>(f.shutter.taper);
  d.light.direction_to_light = f.light.direction;
  d.light.color = f.light.color;
  d.light.ambient = f.light.ambient;
  d.background = f.background;
  return d;
}

}  // namespace

const std::vector<KeyInfo>& scene_keys() {
  static const std::vector<KeyInfo> keys = scene_schema().describe();
  return keys;
}

traces::SceneDescription load_scene(const std::filesystem::path& file,
                                    const std::vector<std::string>& overrides) {
  const SceneFile f = load_config(scene_schema(), file, overrides, "scene", ExitCode::bad_input);
  return to_description(f, file);
}

}  // namespace blursim::config
