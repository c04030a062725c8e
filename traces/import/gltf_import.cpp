#include "traces/import/gltf_import.hpp"

#include <map>

#include "traces/import/gltf_load.hpp"
#include "traces/import/gltf_materials.hpp"
#include "traces/import/gltf_pose.hpp"
#include "traces/import/gltf_primitive.hpp"
#include "traces/import/import_error.hpp"

namespace blursim::traces {
namespace {

std::vector<int> scene_roots(const tinygltf::Model& model, const std::string& file,
                             const std::optional<std::uint32_t>& requested,
                             const std::vector<int>& parents) {
  if (model.scenes.empty()) {
    if (requested && *requested != 0) {
      throw ImportError(file + ": scene " + std::to_string(*requested) +
                        " does not exist (the file has no scenes)");
    }
    std::vector<int> roots;  // no scenes: every root node is drawn
    for (std::size_t i = 0; i < parents.size(); ++i) {
      if (parents[i] < 0) roots.push_back(static_cast<int>(i));
    }
    return roots;
  }
  const std::size_t index = requested                 ? *requested
                            : model.defaultScene >= 0 ? static_cast<std::size_t>(model.defaultScene)
                                                      : 0;
  if (index >= model.scenes.size()) {
    throw ImportError(file + ": scene " + std::to_string(index) + " does not exist (the file has " +
                      std::to_string(model.scenes.size()) + " scenes)");
  }
  for (int node : model.scenes[index].nodes) {
    if (node < 0 || static_cast<std::size_t>(node) >= model.nodes.size()) {
      throw ImportError(file + ": scene " + std::to_string(index) + " lists node " +
                        std::to_string(node) + ", which does not exist");
    }
  }
  return model.scenes[index].nodes;
}

}  // namespace

struct GltfPoser::State {
  State(const std::filesystem::path& path, const GltfImportOptions& options)
      : loaded(gltf::load_gltf(path)),
        materials(gltf::import_materials(loaded.model, loaded.file, loaded.image_problems)),
        rig(loaded.model, loaded.file, options.animation),
        scene(options.scene) {}
  const gltf::LoadedModel loaded;
  const gltf::ImportedMaterials materials;
  const gltf::Rig rig;
  const std::optional<std::uint32_t> scene;
};

GltfPoser::GltfPoser(const std::filesystem::path& file, const GltfImportOptions& options)
    : state_(std::make_shared<const State>(file, options)) {}

ImportedModel GltfPoser::pose(float time_open, float time_close) const {
  const tinygltf::Model& model = state_->loaded.model;
  const std::string& file = state_->loaded.file;
  const gltf::Rig& rig = state_->rig;

  ImportedModel out;
  out.file = file;
  out.materials = state_->materials.materials;
  out.textures = state_->materials.textures;

  const gltf::Rig::Pose open = rig.pose_at(time_open);
  const gltf::Rig::Pose close = rig.pose_at(time_close);

  std::map<int, std::pair<std::vector<glm::mat4>, std::vector<glm::mat4>>> skins;
  // pre-order depth-first walk, children in file order; the Rig has proven the tree acyclic
  std::vector<int> stack;
  const std::vector<int> roots = scene_roots(model, file, state_->scene, rig.parents());
  stack.assign(roots.rbegin(), roots.rend());
  while (!stack.empty()) {
    const auto n = static_cast<std::size_t>(stack.back());
    stack.pop_back();
    const tinygltf::Node& node = model.nodes[n];
    for (auto child = node.children.rbegin(); child != node.children.rend(); ++child) {
      stack.push_back(*child);
    }
    const std::string node_where =
        file + ": node " + std::to_string(n) + (node.name.empty() ? "" : " '" + node.name + "'");
    if (node.camera >= 0) {
      if (static_cast<std::size_t>(node.camera) >= model.cameras.size()) {
        throw ImportError(node_where + ": camera " + std::to_string(node.camera) +
                          " does not exist");
      }
      const tinygltf::Camera& camera = model.cameras[static_cast<std::size_t>(node.camera)];
      ImportedCamera imported;
      imported.camera = static_cast<std::uint32_t>(node.camera);
      imported.name = camera.name;
      imported.world_open = open.global[n];
      imported.world_close = close.global[n];
      imported.perspective = camera.type != "orthographic";
      imported.yfov_radians = static_cast<float>(camera.perspective.yfov);
      imported.znear = static_cast<float>(camera.perspective.znear);
      imported.aspect_ratio = static_cast<float>(camera.perspective.aspectRatio);
      out.cameras.push_back(std::move(imported));
    }
    if (node.mesh < 0) continue;
    if (static_cast<std::size_t>(node.mesh) >= model.meshes.size()) {
      throw ImportError(node_where + ": mesh " + std::to_string(node.mesh) + " does not exist");
    }
    gltf::PrimitivePose pose_open{open.global[n], open.weights[n], nullptr};
    gltf::PrimitivePose pose_close{close.global[n], close.weights[n], nullptr};
    if (node.skin >= 0) {
      auto it = skins.find(node.skin);
      if (it == skins.end()) {
        it =
            skins
                .emplace(node.skin,
                         std::make_pair(gltf::joint_matrices(model, file, node.skin, open.global),
                                        gltf::joint_matrices(model, file, node.skin, close.global)))
                .first;
      }
      pose_open.joints = &it->second.first;
      pose_close.joints = &it->second.second;
    }
    const tinygltf::Mesh& mesh = model.meshes[static_cast<std::size_t>(node.mesh)];
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      const int material = mesh.primitives[p].material;
      if (material >= 0 && static_cast<std::size_t>(material) >= out.materials.size()) {
        throw ImportError(file + ": mesh " + std::to_string(node.mesh) + " primitive " +
                          std::to_string(p) + ": material " + std::to_string(material) +
                          " does not exist");
      }
      const std::uint32_t texcoord =
          material >= 0 ? out.materials[static_cast<std::size_t>(material)].texcoord : 0;
      PosedMesh posed = gltf::pose_primitive(model, file, node.mesh, static_cast<int>(p), texcoord,
                                             pose_open, pose_close);
      if (!node.name.empty()) posed.name = node.name + "/" + posed.name;
      out.meshes.push_back(std::move(posed));
    }
  }
  return out;
}

ImportedModel import_gltf(const std::filesystem::path& file, const GltfImportOptions& options) {
  return GltfPoser(file, options).pose(options.time_open, options.time_close);
}

}  // namespace blursim::traces
