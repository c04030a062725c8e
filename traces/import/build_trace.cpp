#include "traces/import/build_trace.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <sstream>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include "traces/import/camera_model.hpp"
#include "traces/import/gltf_import.hpp"
#include "traces/import/import_error.hpp"
#include "traces/import/instance_motion.hpp"
#include "traces/import/procedural.hpp"
#include "traces/import/subdivide.hpp"

namespace blursim::traces {
namespace {

constexpr std::uint32_t max_resolution = 16384;
constexpr std::uint32_t max_frames = 256;  // a trace holds every frame in memory while it is built
// Triangles over all frames (about 70 bytes each in memory): about 2.3 GB at most.
constexpr std::uint64_t max_trace_triangles = std::uint64_t{1} << 25;

std::string scene_name(const SceneDescription& scene) {
  return scene.source.empty() ? std::string("scene") : "scene " + scene.source;
}

std::string instance_name(const InstanceDescription& instance, std::size_t index) {
  if (!instance.name.empty()) return instance.name;
  if (instance.kind == InstanceDescription::Kind::gltf) {
    return std::filesystem::path(instance.gltf.path).stem().string() + "#" + std::to_string(index);
  }
  static const char* const kinds[] = {"plane", "grid", "sphere", "torus"};
  return std::string(kinds[static_cast<int>(instance.shape.kind)]) + "#" + std::to_string(index);
}

bool finite(glm::vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void validate(const SceneDescription& scene) {
  const std::string where = scene_name(scene);
  const auto fail = [&](const std::string& what) { throw ImportError(where + ": " + what); };
  const CameraDescription& camera = scene.camera;
  if (camera.width == 0 || camera.height == 0 || camera.width > max_resolution ||
      camera.height > max_resolution) {
    fail("camera resolution " + std::to_string(camera.width) + "x" + std::to_string(camera.height) +
         " must be within 1.." + std::to_string(max_resolution) + " on each axis");
  }
  if (camera.spp == 0 || camera.spp > 4096) fail("camera.spp must be within 1..4096");
  if (!camera.gltf_camera) {
    if (!(camera.vertical_fov_degrees > 0.0f && camera.vertical_fov_degrees < 180.0f)) {
      fail("camera.vertical_fov_degrees must be in (0, 180), got " +
           std::to_string(camera.vertical_fov_degrees));
    }
    if (!(camera.near > 0.0f) || !std::isfinite(camera.near)) {
      fail("camera.near must be positive, got " + std::to_string(camera.near));
    }
    if (!finite(camera.position) || !finite(camera.target) || !finite(camera.up) ||
        (camera.position_close && !finite(*camera.position_close)) ||
        (camera.target_close && !finite(*camera.target_close))) {
      fail("camera positions, targets and up must be finite");
    }
  } else if (camera.gltf_camera->instance >= scene.instances.size() ||
             scene.instances[camera.gltf_camera->instance].kind !=
                 InstanceDescription::Kind::gltf) {
    fail("camera.gltf_camera.instance " + std::to_string(camera.gltf_camera->instance) +
         " is not a glTF instance of the scene");
  }
  const LensDescription& lens = camera.lens;
  if (!(lens.aperture_radius >= 0.0f) || !(lens.focal_length >= 0.0f) || !(lens.f_number >= 0.0f) ||
      !(lens.focus_distance >= 0.0f)) {
    fail("camera.lens values must be non-negative");
  }
  if (lens.aperture_radius == 0.0f && lens.focal_length > 0.0f && lens.f_number == 0.0f) {
    fail("camera.lens.focal_length is given without f_number (radius = focal_length / (2·N))");
  }
  if (!(lens.aperture_taper >= 0.0f && lens.aperture_taper <= 1.0f)) {
    fail("camera.lens.aperture_taper must be in [0, 1]");
  }
  const ShutterDescription& shutter = scene.shutter;
  if (!std::isfinite(shutter.open_time) || !std::isfinite(shutter.close_time) ||
      shutter.close_time < shutter.open_time) {
    fail("shutter.close_time (" + std::to_string(shutter.close_time) +
         ") must be finite and not before shutter.open_time (" + std::to_string(shutter.open_time) +
         ")");
  }
  if (!(shutter.taper >= 0.0f && shutter.taper <= max_shutter_taper)) {
    fail("shutter.taper must be in [0, 0.5] (each ramp at most half the shutter)");
  }
  const SequenceDescription& sequence = scene.sequence;
  if (sequence.frames < 1 || sequence.frames > max_frames) {
    fail("frames must be within 1.." + std::to_string(max_frames) + ", got " +
         std::to_string(sequence.frames));
  }
  if (!(sequence.frame_rate > 0.0f) || !std::isfinite(sequence.frame_rate)) {
    fail("frame_rate must be positive, got " + std::to_string(sequence.frame_rate));
  }
  if (sequence.frames > 1) {
    const double frame_time = 1.0 / static_cast<double>(sequence.frame_rate);
    const double open = static_cast<double>(shutter.close_time - shutter.open_time);
    if (open > frame_time * (1.0 + 1e-6)) {
      fail("the shutter is open for " + std::to_string(open) + " s, longer than a frame (1 / " +
           "frame_rate = " + std::to_string(frame_time) +
           " s); shorten the shutter or lower frame_rate");
    }
    const bool camera_moves =
        (camera.position_close && *camera.position_close != camera.position) ||
        (camera.target_close && *camera.target_close != camera.target);
    if (camera_moves && !camera.gltf_camera && !(shutter.close_time > shutter.open_time)) {
      fail(
          "the camera moves within a shutter of no length, so its path across frames has no "
          "speed; give shutter.close after shutter.open");
    }
  }
  if (!(glm::length(scene.light.direction_to_light) > 0.0f)) {
    fail("light.direction_to_light must not be zero");
  }
  for (std::size_t i = 0; i < scene.instances.size(); ++i) {
    const InstanceDescription& instance = scene.instances[i];
    const std::string name =
        "instance " + std::to_string(i) + " '" + instance_name(instance, i) + "'";
    if (instance.kind == InstanceDescription::Kind::gltf && instance.gltf.path.empty()) {
      fail(name + ": gltf.path is empty");
    }
    if (!finite(instance.transform.translation) || !finite(instance.transform.scale) ||
        !finite(instance.transform.rotation.euler_degrees) || !finite(instance.linear_velocity) ||
        !finite(instance.angular_velocity_axis) ||
        !std::isfinite(instance.angular_velocity_degrees)) {
      fail(name + ": transform and velocities must be finite");
    }
    if (instance.subdivide > max_subdivision_levels) {
      fail(name + ": subdivide must be within 0.." + std::to_string(max_subdivision_levels));
    }
    const glm::vec3 s = instance.transform.scale;
    if (s.x * s.y * s.z == 0.0f) fail(name + ": transform.scale has a zero component");
  }
}

// The geometry of one instance in its own space, shared by every instance of the same source:
// a procedural shape, or a glTF file read once and posed per frame.
struct Source {
  std::shared_ptr<const GltfPoser> poser;  // a glTF instance
  std::shared_ptr<const PosedMesh> shape;  // a procedural instance
  std::size_t first = 0;                   // the first instance with this source
};

std::string source_key(const std::filesystem::path& path, const GltfSource& gltf) {
  std::ostringstream key;
  key << path.lexically_normal().string() << '|'
      << (gltf.scene ? static_cast<long>(*gltf.scene) : -1) << '|'
      << static_cast<int>(gltf.animation.kind) << '|' << gltf.animation.index << '|'
      << gltf.animation.name;
  return key.str();
}

// Trace materials, one per distinct (source material, instance material description).
class MaterialTable {
 public:
  explicit MaterialTable(std::vector<Material>& materials) : materials_(materials) {}

  std::uint32_t add(const std::string& key, Material material) {
    const auto [it, inserted] =
        index_.try_emplace(key, static_cast<std::uint32_t>(materials_.size()));
    if (inserted) materials_.push_back(std::move(material));
    return it->second;
  }

 private:
  std::vector<Material>& materials_;
  std::map<std::string, std::uint32_t> index_;
};

std::string description_key(const MaterialDescription& m) {
  std::ostringstream key;
  key << static_cast<int>(m.shader) << '|' << m.base_color.r << ',' << m.base_color.g << ','
      << m.base_color.b << ',' << m.base_color.a << '|' << m.pattern_frequency << '|'
      << m.alu_ops_per_quad << '|' << m.override_gltf;
  return key.str();
}

Material material_from(const MaterialDescription& description, const std::string& name) {
  Material material;
  material.name = name;
  material.shader = description.shader;
  material.base_color = description.base_color;
  material.pattern_frequency = description.pattern_frequency;
  material.alu_ops_per_quad = description.alu_ops_per_quad;
  return material;
}

struct Views {
  glm::mat4 open{1.0f};
  glm::mat4 close{1.0f};
  Projection projection;
  float focus_distance = 1.0f;  // when the lens gives none
};

// A point of the camera's path s seconds after frame 0's shutter opens: the straight line through
// its positions at frame 0's open (a) and close (b), exact at both ends.
glm::vec3 on_path(glm::vec3 a, const std::optional<glm::vec3>& b, float s, float dt) {
  if (!b || s == 0.0f) return a;
  if (s == dt) return *b;
  return a + (*b - a) * (s / dt);
}

// The views of the frame whose shutter opens `tau` seconds after frame 0's; `models` are the
// glTF instances posed for that frame.
Views camera_views(const SceneDescription& scene,
                   const std::vector<std::shared_ptr<const ImportedModel>>& models, float tau) {
  const CameraDescription& camera = scene.camera;
  const float aspect = static_cast<float>(camera.width) / static_cast<float>(camera.height);
  const float dt = scene.shutter.close_time - scene.shutter.open_time;
  Views views;
  if (camera.gltf_camera) {
    const GltfCameraReference& ref = *camera.gltf_camera;
    const ImportedModel& model = *models[ref.instance];
    const auto found =
        std::find_if(model.cameras.begin(), model.cameras.end(),
                     [&](const ImportedCamera& c) { return c.camera == ref.camera; });
    if (found == model.cameras.end()) {
      throw ImportError(model.file + ": camera " + std::to_string(ref.camera) +
                        " is not carried by any node of the imported scene");
    }
    if (!found->perspective) {
      throw ImportError(model.file + ": camera " + std::to_string(ref.camera) +
                        " is orthographic; blursim's thin lens needs a perspective camera");
    }
    if (!(found->yfov_radians > 0.0f && found->yfov_radians < std::numbers::pi_v<float>) ||
        !(found->znear > 0.0f)) {
      throw ImportError(model.file + ": camera " + std::to_string(ref.camera) +
                        " has an invalid yfov or znear");
    }
    const InstanceDescription& instance = scene.instances[ref.instance];
    views.open = view_from_camera_world(instance_transform(instance, tau) * found->world_open);
    views.close =
        view_from_camera_world(instance_transform(instance, tau + dt) * found->world_close);
    views.projection = perspective(found->yfov_radians, aspect, found->znear);
    views.focus_distance = 1.0f;
    if (lens_radius(camera.lens) > 0.0f && camera.lens.focus_distance == 0.0f) {
      throw ImportError(scene_name(scene) +
                        ": camera.lens.focus_distance is required with a glTF camera and a lens");
    }
    return views;
  }
  const glm::vec3 eye = on_path(camera.position, camera.position_close, tau, dt);
  const glm::vec3 target = on_path(camera.target, camera.target_close, tau, dt);
  views.open = look_at(eye, target, camera.up);
  views.close = look_at(on_path(camera.position, camera.position_close, tau + dt, dt),
                        on_path(camera.target, camera.target_close, tau + dt, dt), camera.up);
  views.projection = perspective(glm::radians(camera.vertical_fov_degrees), aspect, camera.near);
  views.focus_distance = glm::length(target - eye);
  return views;
}

glm::vec3 unit_or(glm::vec3 v, glm::vec3 fallback) {
  const float length = glm::length(v);
  return length > 0.0f && std::isfinite(length) ? v / length : fallback;
}

bool moves(const glm::vec4& a, const glm::vec4& b) {
  const glm::vec4 d = glm::abs(b - a);
  const float change = std::max(std::max(d.x, d.y), std::max(d.z, d.w));
  const glm::vec4 ma = glm::abs(a);
  const glm::vec4 mb = glm::abs(b);
  const float scale = std::max(std::max(std::max(ma.x, ma.y), std::max(ma.z, ma.w)),
                               std::max(std::max(mb.x, mb.y), std::max(mb.z, mb.w)));
  return change > motion_tolerance * scale;
}

// Frame `tau` seconds after frame 0 (its shutter and everything that moves shifted by tau), from
// the instances' sources and the glTF instances posed for it (`models`).
void build_frame(Frame& frame, const SceneDescription& scene, const std::vector<Source>& sources,
                 const std::vector<std::shared_ptr<const ImportedModel>>& models, float tau,
                 std::vector<std::string>* warnings) {
  const float dt = scene.shutter.close_time - scene.shutter.open_time;

  // 1. the camera at both times
  const Views views = camera_views(scene, models, tau);
  const glm::mat4 clip = clip_matrix(views.projection);
  const CameraDescription& camera = scene.camera;
  frame.width = camera.width;
  frame.height = camera.height;
  frame.spp = camera.spp;
  frame.camera.proj_x = views.projection.proj_x;
  frame.camera.proj_y = views.projection.proj_y;
  frame.camera.near = views.projection.near;
  frame.camera.lens_radius = lens_radius(camera.lens);
  frame.camera.focus_distance =
      camera.lens.focus_distance > 0.0f ? camera.lens.focus_distance : views.focus_distance;
  frame.shutter.open_time = scene.shutter.open_time + tau;
  frame.shutter.close_time = scene.shutter.close_time + tau;
  frame.shutter.shape = scene.shutter.shape;
  frame.shutter.taper = scene.shutter.taper;
  frame.shutter.aperture_shape = camera.lens.aperture_shape;
  frame.shutter.aperture_taper = camera.lens.aperture_taper;
  // view-space light, as the camera sees it mid-shutter
  const glm::vec3 to_light = glm::normalize(scene.light.direction_to_light);
  frame.light.direction_to_light =
      unit_or(glm::mat3(views.open) * to_light + glm::mat3(views.close) * to_light,
              glm::mat3(views.open) * to_light);
  frame.light.color = scene.light.color;
  frame.light.ambient = scene.light.ambient;
  frame.background = scene.background;
  frame.effects.defocus = frame.camera.lens_radius > 0.0f;

  // 3. materials, textures and draws
  MaterialTable materials(frame.materials);
  std::map<const ImportedModel*, std::int32_t> texture_offsets;
  bool motion = false;
  for (std::size_t i = 0; i < scene.instances.size(); ++i) {
    const InstanceDescription& instance = scene.instances[i];
    const std::string name = instance_name(instance, i);
    const std::string description = description_key(instance.material);
    const std::uint32_t default_material =
        materials.add("default|" + description, material_from(instance.material, name));

    std::vector<const PosedMesh*> meshes;
    std::vector<std::uint32_t> mesh_materials;
    if (sources[i].shape) {
      meshes.push_back(sources[i].shape.get());
      mesh_materials.push_back(default_material);
    } else {
      const ImportedModel& model = *models[i];
      auto [offset, inserted] = texture_offsets.try_emplace(&model, 0);
      if (inserted) {
        offset->second = static_cast<std::int32_t>(frame.textures.size());
        frame.textures.insert(frame.textures.end(), model.textures.begin(), model.textures.end());
      }
      // A base colour given for a model whose every primitive has its own material does nothing.
      const bool own_materials =
          std::all_of(model.meshes.begin(), model.meshes.end(),
                      [](const PosedMesh& mesh) { return mesh.material >= 0; });
      if (warnings && own_materials && !instance.material.override_gltf &&
          !instance.material.base_color_given_at.empty())
        warnings->push_back(
            instance.material.base_color_given_at + ": `instances[" + std::to_string(i) +
            "].material.base_color` has no effect: every primitive of " + instance.gltf.path +
            " has its own glTF material, which wins; add `override_gltf: true` "
            "to the instance's material to give every primitive this base colour");
      for (const PosedMesh& mesh : model.meshes) {
        meshes.push_back(&mesh);
        if (mesh.material < 0 || instance.material.override_gltf) {
          mesh_materials.push_back(default_material);
          continue;
        }
        const ImportedMaterial& imported = model.materials[static_cast<std::size_t>(mesh.material)];
        Material material = material_from(instance.material, imported.name);
        material.shader = imported.unlit ? ShaderKind::unlit : instance.material.shader;
        material.base_color = imported.base_color;
        material.base_color_texture = imported.texture < 0 ? -1 : imported.texture + offset->second;
        material.sampler = imported.sampler;
        std::ostringstream key;
        key << &model << '|' << mesh.material << '|' << description;
        mesh_materials.push_back(materials.add(key.str(), std::move(material)));
      }
    }

    // The tessellation key: each mesh of the instance subdivided (kept until the draws are made).
    std::vector<PosedMesh> subdivided;
    subdivided.reserve(meshes.size());
    if (instance.subdivide > 0) {
      for (const PosedMesh*& mesh : meshes) {
        try {
          mesh = &subdivided.emplace_back(subdivide(*mesh, instance.subdivide));
        } catch (const ImportError& error) {
          throw ImportError(scene_name(scene) + ": instance " + std::to_string(i) + " '" + name +
                            "': " + error.what());
        }
      }
    }
    const glm::mat4 model_open = instance_transform(instance, tau);
    const glm::mat4 model_close = instance_transform(instance, tau + dt);
    const glm::mat4 to_clip_open = clip * views.open * model_open;
    const glm::mat4 to_clip_close = clip * views.close * model_close;
    // normals: inverse transpose for the (possibly non-uniform) instance scale, then the rigid view
    const glm::mat3 normal_open =
        glm::mat3(views.open) * glm::transpose(glm::inverse(glm::mat3(model_open)));
    const glm::mat3 normal_close =
        glm::mat3(views.close) * glm::transpose(glm::inverse(glm::mat3(model_close)));
    const bool mirrored = glm::determinant(glm::mat3(model_open)) < 0.0f;

    for (std::size_t m = 0; m < meshes.size(); ++m) {
      const PosedMesh& mesh = *meshes[m];
      if (mesh.indices.empty()) continue;
      Draw& draw = frame.draws.emplace_back();
      draw.name = name + "/" + mesh.name;
      draw.material = mesh_materials[m];
      draw.vertices.resize(mesh.vertex_count());
      for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
        Vertex& out = draw.vertices[v];
        out.clip_open = to_clip_open * glm::vec4(mesh.positions_open[v], 1.0f);
        out.clip_close = to_clip_close * glm::vec4(mesh.positions_close[v], 1.0f);
        motion = motion || moves(out.clip_open, out.clip_close);
        // one normal per vertex: the mid-shutter direction of the two poses
        const glm::vec3 n_open = unit_or(normal_open * mesh.normals_open[v], {0.0f, 0.0f, 1.0f});
        const glm::vec3 n_close = unit_or(normal_close * mesh.normals_close[v], n_open);
        out.normal = unit_or(n_open + n_close, n_open);
        if (!mesh.uvs.empty()) out.uv = mesh.uvs[v];
        if (!mesh.colors.empty()) out.color = mesh.colors[v];
      }
      draw.indices = mesh.indices;
      if (mirrored) {
        for (std::size_t k = 0; k + 2 < draw.indices.size(); k += 3) {
          std::swap(draw.indices[k + 1], draw.indices[k + 2]);
        }
      }
    }
  }
  frame.effects.motion = motion;
}

}  // namespace

Trace build_trace(const SceneDescription& scene, const std::filesystem::path& base_dir,
                  std::vector<std::string>* warnings) {
  validate(scene);
  Trace trace;
  trace.source = scene.source;
  const auto in_instance = [&](std::size_t i, const auto& action) {
    try {
      action();
    } catch (const ImportError& error) {
      throw ImportError(scene_name(scene) + ": instance " + std::to_string(i) + " '" +
                        instance_name(scene.instances[i], i) + "': " + error.what());
    }
  };

  // The geometry of every instance in its own space, each distinct source read once.
  std::vector<Source> sources(scene.instances.size());
  std::map<std::string, std::size_t> first_use;  // source key → the first instance using it
  for (std::size_t i = 0; i < scene.instances.size(); ++i) {
    const InstanceDescription& instance = scene.instances[i];
    in_instance(i, [&] {
      sources[i].first = i;
      if (instance.kind == InstanceDescription::Kind::procedural) {
        sources[i].shape = std::make_shared<const PosedMesh>(make_procedural(instance.shape));
        return;
      }
      std::filesystem::path path = instance.gltf.path;
      if (path.is_relative()) path = base_dir / path;
      const std::string key = source_key(path, instance.gltf);
      if (const auto it = first_use.find(key); it != first_use.end()) {
        sources[i] = sources[it->second];
        return;
      }
      GltfImportOptions options;
      options.scene = instance.gltf.scene;
      options.animation = instance.gltf.animation;
      sources[i].poser = std::make_shared<const GltfPoser>(path, options);
      first_use.emplace(key, i);
    });
  }

  // The frames, each with the glTF sources posed at its shutter.
  for (std::uint32_t k = 0; k < scene.sequence.frames; ++k) {
    const auto tau =
        static_cast<float>(static_cast<double>(k) / static_cast<double>(scene.sequence.frame_rate));
    std::vector<std::shared_ptr<const ImportedModel>> models(scene.instances.size());
    for (std::size_t i = 0; i < scene.instances.size(); ++i) {
      if (!sources[i].poser) continue;
      if (sources[i].first != i) {
        models[i] = models[sources[i].first];
        continue;
      }
      in_instance(i, [&] {
        models[i] = std::make_shared<const ImportedModel>(
            sources[i].poser->pose(scene.shutter.open_time + tau, scene.shutter.close_time + tau));
      });
    }
    // A key without effect is reported once, not once per frame.
    build_frame(trace.frames.emplace_back(), scene, sources, models, tau,
                k == 0 ? warnings : nullptr);
    // Every frame holds the same triangles: the first tells what the whole trace would hold.
    if (k == 0) {
      std::uint64_t triangles = 0;
      for (const Draw& draw : trace.frames[0].draws) triangles += draw.indices.size() / 3;
      if (triangles * scene.sequence.frames > max_trace_triangles)
        throw ImportError(scene_name(scene) + ": " + std::to_string(scene.sequence.frames) +
                          " frames of " + std::to_string(triangles) + " triangles would hold " +
                          std::to_string(triangles * scene.sequence.frames) +
                          " triangles; a trace holds at most " +
                          std::to_string(max_trace_triangles) +
                          ": fewer frames, or less tessellation or subdivision");
    }
  }
  return trace;
}

}  // namespace blursim::traces
