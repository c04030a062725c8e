#include "traces/import/gltf_materials.hpp"

#include <algorithm>
#include <cstring>

#include "traces/import/import_error.hpp"

namespace blursim::traces::gltf {
namespace {

WrapMode wrap_of(int wrap) {
  switch (wrap) {
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
      return WrapMode::clamp_to_edge;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
      return WrapMode::mirrored_repeat;
    default:
      return WrapMode::repeat;
  }
}

FilterMode filter_of(int filter) {
  switch (filter) {
    case TINYGLTF_TEXTURE_FILTER_NEAREST:
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR:
      return FilterMode::nearest;
    default:
      return FilterMode::linear;
  }
}

// Expands a decoded image (1 to 4 channels of 8 or 16 bits) to RGBA8, top row first as stb
// decodes it. Grey expands to RGB; missing alpha is opaque; 16-bit keeps the high byte.
Texture to_texture(const tinygltf::Image& image, const std::string& what) {
  if (image.width <= 0 || image.height <= 0 || image.component < 1 || image.component > 4 ||
      (image.bits != 8 && image.bits != 16)) {
    throw ImportError(what + ": unexpected decoded layout (" + std::to_string(image.width) + "×" +
                      std::to_string(image.height) + ", " + std::to_string(image.component) +
                      " channels of " + std::to_string(image.bits) + " bits)");
  }
  const auto width = static_cast<std::size_t>(image.width);
  const auto height = static_cast<std::size_t>(image.height);
  const auto channels = static_cast<std::size_t>(image.component);
  const std::size_t bytes_per_channel = image.bits == 16 ? 2 : 1;
  if (image.image.size() != width * height * channels * bytes_per_channel) {
    throw ImportError(what + ": decoded data has " + std::to_string(image.image.size()) +
                      " bytes, expected " +
                      std::to_string(width * height * channels * bytes_per_channel));
  }
  Texture texture;
  texture.name = !image.name.empty() ? image.name : image.uri;
  texture.width = static_cast<std::uint32_t>(width);
  texture.height = static_cast<std::uint32_t>(height);
  texture.format = TexelFormat::rgba8_srgb;
  texture.texels.resize(width * height * 4);
  const auto channel = [&](std::size_t texel, std::size_t c) -> std::uint8_t {
    const std::size_t at = (texel * channels + c) * bytes_per_channel;
    if (bytes_per_channel == 1) return image.image[at];
    std::uint16_t v;
    std::memcpy(&v, &image.image[at], 2);  // tinygltf stores 16-bit channels in host order
    return static_cast<std::uint8_t>(v >> 8);
  };
  for (std::size_t texel = 0; texel < width * height; ++texel) {
    std::uint8_t* out = &texture.texels[texel * 4];
    if (channels <= 2) {
      out[0] = out[1] = out[2] = channel(texel, 0);
      out[3] = channels == 2 ? channel(texel, 1) : 255;
    } else {
      out[0] = channel(texel, 0);
      out[1] = channel(texel, 1);
      out[2] = channel(texel, 2);
      out[3] = channels == 4 ? channel(texel, 3) : 255;
    }
  }
  return texture;
}

}  // namespace

Sampler convert_sampler(const tinygltf::Sampler& sampler) {
  Sampler s;
  s.wrap_s = wrap_of(sampler.wrapS);
  s.wrap_t = wrap_of(sampler.wrapT);
  s.mag_filter = filter_of(sampler.magFilter);
  s.min_filter = filter_of(sampler.minFilter);
  return s;
}

ImportedMaterials import_materials(const tinygltf::Model& model, const std::string& file,
                                   const std::map<int, std::string>& image_problems) {
  ImportedMaterials out;
  std::map<int, std::int32_t> texture_of_image;  // glTF image → trace texture, shared by materials
  for (std::size_t m = 0; m < model.materials.size(); ++m) {
    const tinygltf::Material& material = model.materials[m];
    const std::string where = file + ": material " + std::to_string(m) +
                              (material.name.empty() ? "" : " '" + material.name + "'");
    ImportedMaterial imported;
    imported.name = material.name.empty() ? "material" + std::to_string(m) : material.name;
    const auto& factor = material.pbrMetallicRoughness.baseColorFactor;
    if (factor.size() == 4) {
      imported.base_color = {static_cast<float>(factor[0]), static_cast<float>(factor[1]),
                             static_cast<float>(factor[2]), static_cast<float>(factor[3])};
    }
    imported.unlit = material.extensions.count("KHR_materials_unlit") != 0;

    const tinygltf::TextureInfo& info = material.pbrMetallicRoughness.baseColorTexture;
    if (info.index >= 0) {
      const std::string texture_where = where + " baseColorTexture " + std::to_string(info.index);
      if (static_cast<std::size_t>(info.index) >= model.textures.size()) {
        throw ImportError(texture_where + " does not exist");
      }
      const tinygltf::Texture& texture = model.textures[static_cast<std::size_t>(info.index)];
      if (texture.source < 0) {
        if (texture.extensions.count("KHR_texture_basisu") != 0) {
          throw ImportError(texture_where +
                            " has only a KTX2 source (KHR_texture_basisu), which this importer "
                            "cannot decode; re-export the model with PNG or JPEG textures");
        }
        throw ImportError(texture_where + " has no image source");
      }
      if (static_cast<std::size_t>(texture.source) >= model.images.size()) {
        throw ImportError(texture_where + ": image " + std::to_string(texture.source) +
                          " does not exist");
      }
      const tinygltf::Image& image = model.images[static_cast<std::size_t>(texture.source)];
      const std::string image_where =
          texture_where + ": image " + std::to_string(texture.source) +
          (image.uri.empty() || image.uri.rfind("data:", 0) == 0 ? "" : " '" + image.uri + "'");
      if (const auto problem = image_problems.find(texture.source);
          problem != image_problems.end()) {
        throw ImportError(image_where + " is unusable: " + problem->second);
      }
      if (image.image.empty()) {
        const bool ktx2 =
            image.mimeType == "image/ktx2" ||
            (image.uri.size() > 5 && image.uri.substr(image.uri.size() - 5) == ".ktx2");
        throw ImportError(image_where + (ktx2 ? " is a KTX2 image (KHR_texture_basisu), which this "
                                                "importer cannot decode"
                                              : " could not be read"));
      }
      auto [it, inserted] = texture_of_image.try_emplace(texture.source, 0);
      if (inserted) {
        it->second = static_cast<std::int32_t>(out.textures.size());
        out.textures.push_back(to_texture(image, image_where));
      }
      imported.texture = it->second;
      imported.texcoord = static_cast<std::uint32_t>(std::max(0, info.texCoord));
      if (texture.sampler >= 0) {
        if (static_cast<std::size_t>(texture.sampler) >= model.samplers.size()) {
          throw ImportError(texture_where + ": sampler " + std::to_string(texture.sampler) +
                            " does not exist");
        }
        imported.sampler =
            convert_sampler(model.samplers[static_cast<std::size_t>(texture.sampler)]);
      }
    }
    out.materials.push_back(std::move(imported));
  }
  return out;
}

}  // namespace blursim::traces::gltf
