// glTF 2.0 import: every mesh primitive of every node of one scene, posed at shutter open and
// close (node animation, skins on the CPU, morph targets), with base-colour materials and their
// textures, and the scene's cameras. Errors are ImportError naming the file and the element.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "traces/format/trace.hpp"
#include "traces/import/posed_mesh.hpp"
#include "traces/import/scene_description.hpp"

namespace blursim::traces {

struct ImportedMaterial {
  std::string name;
  glm::vec4 base_color{1.0f};  // baseColorFactor, linear RGBA
  std::int32_t texture = -1;   // baseColorTexture: index into ImportedModel::textures
  std::uint32_t texcoord = 0;  // its TEXCOORD_n set
  Sampler sampler;             // its sampler (glTF defaults: repeat, linear)
  bool unlit = false;          // KHR_materials_unlit
};

struct ImportedCamera {
  std::uint32_t camera = 0;  // index into the file's `cameras`
  std::string name;
  glm::mat4 world_open{1.0f};   // the camera node's global transform at shutter open
  glm::mat4 world_close{1.0f};  // ... and close; the camera looks down its local −z, +y up
  bool perspective = true;
  float yfov_radians = 0.0f;
  float znear = 0.0f;
  float aspect_ratio = 0.0f;  // 0 = not given
};

struct ImportedModel {
  std::string file;
  std::vector<PosedMesh> meshes;  // one per primitive per node, in the scene's world space
  std::vector<ImportedMaterial> materials;  // PosedMesh::material indexes this
  std::vector<Texture> textures;            // only the images base colours use, rgba8_srgb
  std::vector<ImportedCamera> cameras;      // one per scene node that carries a camera
};

struct GltfImportOptions {
  std::optional<std::uint32_t> scene;  // default: the file's `scene`, else 0
  AnimationSelection animation;
  float time_open = 0.0f;  // animation clock, seconds
  float time_close = 0.0f;
};

ImportedModel import_gltf(const std::filesystem::path& file, const GltfImportOptions& options);

// A glTF file read, checked and its materials imported once, then posed at any shutter (each
// frame of a sequence): pose(a, b) equals import_gltf with time_open a and time_close b.
class GltfPoser {
 public:
  // Throws what import_gltf throws for the file, its materials and its animation.
  GltfPoser(const std::filesystem::path& file, const GltfImportOptions& options);
  ImportedModel pose(float time_open, float time_close) const;

 private:
  struct State;
  std::shared_ptr<const State> state_;
};

}  // namespace blursim::traces
