// Loading a .gltf or .glb file with tinygltf, and refusing what the importer cannot handle with
// an error that names the file and the extension: Draco-compressed meshes
// (KHR_draco_mesh_compression), KTX2 / Basis Universal textures (KHR_texture_basisu), and any
// other extension the file lists in extensionsRequired that we do not support.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include <tiny_gltf.h>

namespace blursim::traces::gltf {

struct LoadedModel {
  tinygltf::Model model;
  std::string file;  // the path as given, for error messages
  // Images that could not be decoded, by image index, with the reason. Images are decoded (PNG,
  // JPEG, ... by stb_image) at load time, but a failure only matters if a material uses the image,
  // so it is recorded here and raised by the material import.
  std::map<int, std::string> image_problems;
};

// Extensions a file may list in extensionsRequired and still import correctly: those we
// implement (unlit, quantised attributes) and those whose content the trace does not carry
// (punctual lights: a scene has one directional light of its own; emissive strength).
bool is_supported_required_extension(const std::string& name);

// Throws ImportError if the file cannot be read or parsed, or requires an unsupported extension.
LoadedModel load_gltf(const std::filesystem::path& file);

}  // namespace blursim::traces::gltf
