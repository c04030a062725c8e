// glTF materials to base-colour materials, and the images they use to rgba8_srgb textures.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "traces/format/trace.hpp"
#include "traces/import/gltf_import.hpp"

namespace blursim::traces::gltf {

struct ImportedMaterials {
  std::vector<ImportedMaterial> materials;  // one per glTF material, same order
  std::vector<Texture> textures;
};

// Throws ImportError when a material's base colour texture is missing, undecodable (the reason
// from image_problems), KTX2 without a fallback, or of an unexpected pixel layout.
ImportedMaterials import_materials(const tinygltf::Model& model, const std::string& file,
                                   const std::map<int, std::string>& image_problems);

// A glTF sampler as a trace sampler (glTF 2.0 §5.26: wrap defaults to REPEAT; filters default to
// linear here). Mipmapped minification filters map to their in-level filter.
Sampler convert_sampler(const tinygltf::Sampler& sampler);

}  // namespace blursim::traces::gltf
