#include "traces/import/gltf_load.hpp"

#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <memory>
#include <utility>

#include <stb/stb_image.h>

#include "traces/import/import_error.hpp"

namespace blursim::traces::gltf {
namespace {

// The 12-byte file identifier of KTX 2.0 («KTX 20»\r\n\x1A\n).
constexpr std::array<unsigned char, 12> ktx2_identifier = {0xAB, 0x4B, 0x54, 0x58, 0x20, 0x32,
                                                           0x30, 0xBB, 0x0D, 0x0A, 0x1A, 0x0A};

// The largest image the importer decodes: 256 MiB of pixels (8192 x 8192 RGBA at 8 bits).
constexpr std::uint64_t kMaxDecodedImageBytes = std::uint64_t{256} << 20;
// Decoded pixels at most this many times the image's bytes: above deflate's best ratio (1032:1),
// which bounds PNG, and above baseline and progressive JPEG's (one Huffman bit at least per 8x8
// block and component: at most 1024:1 with 4:2:0 chroma), so no real image is refused by it.
constexpr std::uint64_t kMaxImageExpansion = 1100;

// Why an image's header rules it out before decoding, or empty. stb_image allocates its output
// (and its inflate buffer) at the size the header claims before it reads a pixel, so a few bytes
// claiming 20000 x 20000 pixels would have it allocate gigabytes, and a truncated JPEG would be
// decoded in full from zeros.
std::string oversized_image(const unsigned char* bytes, const int size) {
  int width = 0;
  int height = 0;
  int channels = 0;
  if (stbi_info_from_memory(bytes, size, &width, &height, &channels) != 1) return {};
  const std::uint64_t channel_bytes = stbi_is_16_bit_from_memory(bytes, size) == 1 ? 2 : 1;
  const std::uint64_t decoded = static_cast<std::uint64_t>(width) *
                                static_cast<std::uint64_t>(height) *
                                static_cast<std::uint64_t>(channels) * channel_bytes;
  const std::string claim = "its header claims " + std::to_string(width) + " x " +
                            std::to_string(height) + " pixels of " + std::to_string(channels) +
                            " channels (" + std::to_string(decoded >> 20) + " MiB decoded)";
  if (decoded > kMaxDecodedImageBytes) {
    return claim + ", more than the importer decodes (256 MiB); scale the texture down";
  }
  if (decoded > kMaxImageExpansion * static_cast<std::uint64_t>(size)) {
    return claim + " from " + std::to_string(size) +
           " bytes, more than any PNG or JPEG expands to; the image is corrupt or truncated";
  }
  return {};
}

struct ImageLoadContext {
  tinygltf::Model* model = nullptr;  // the model tinygltf is filling in (buffers come first)
  std::map<int, std::string>* problems = nullptr;
};

// Our image callback: never fails the whole load (an unused undecodable image is harmless), and
// checks an embedded image's buffer view before the bytes are read, which tinygltf does not.
bool load_image(tinygltf::Image* image, const int index, std::string* /*err*/, std::string* warn,
                int required_width, int required_height, const unsigned char* bytes, int size,
                void* user_data) {
  auto& context = *static_cast<ImageLoadContext*>(user_data);
  auto& problems = *context.problems;
  if (image->bufferView >= 0) {
    const auto& views = context.model->bufferViews;
    const auto& buffers = context.model->buffers;
    const auto view_index = static_cast<std::size_t>(image->bufferView);
    const bool in_bounds = [&] {
      if (view_index >= views.size()) return false;
      const auto& view = views[view_index];
      if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= buffers.size()) return false;
      const std::size_t buffer_size = buffers[static_cast<std::size_t>(view.buffer)].data.size();
      return view.byteOffset <= buffer_size && view.byteLength <= buffer_size - view.byteOffset;
    }();
    if (!in_bounds) {
      problems[index] = "its buffer view " + std::to_string(image->bufferView) +
                        " lies outside the file's buffers";
      return true;
    }
  }
  if (size < 0 || bytes == nullptr) {
    problems[index] = "it has no data";
    return true;
  }
  if (static_cast<std::size_t>(size) >= ktx2_identifier.size() &&
      std::memcmp(bytes, ktx2_identifier.data(), ktx2_identifier.size()) == 0) {
    problems[index] =
        "it is a KTX2 image (KHR_texture_basisu), which this importer cannot decode; re-export "
        "the model with PNG or JPEG textures";
    return true;
  }
  if (std::string why = oversized_image(bytes, size); !why.empty()) {
    problems[index] = std::move(why);
    return true;
  }
  std::string decode_error;
  if (!tinygltf::LoadImageData(image, index, &decode_error, warn, required_width, required_height,
                               bytes, size, nullptr)) {
    problems[index] = "it could not be decoded (PNG and JPEG are supported): " + decode_error;
  }
  return true;
}

bool starts_with_glb_magic(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  return in.gcount() == 4 && std::memcmp(magic, "glTF", 4) == 0;
}

void check_required_extensions(const LoadedModel& loaded) {
  for (const std::string& name : loaded.model.extensionsRequired) {
    if (is_supported_required_extension(name)) continue;
    if (name == "KHR_draco_mesh_compression") {
      throw ImportError(loaded.file +
                        ": requires KHR_draco_mesh_compression (Draco-compressed meshes), which "
                        "this importer cannot decode; re-export the model without Draco "
                        "compression");
    }
    if (name == "KHR_texture_basisu") {
      throw ImportError(loaded.file +
                        ": requires KHR_texture_basisu (KTX2 / Basis Universal textures), which "
                        "this importer cannot decode; re-export the model with PNG or JPEG "
                        "textures");
    }
    throw ImportError(loaded.file + ": requires the glTF extension " + name +
                      ", which this importer does not support");
  }
}

}  // namespace

bool is_supported_required_extension(const std::string& name) {
  return name == "KHR_materials_unlit" || name == "KHR_mesh_quantization" ||
         name == "KHR_lights_punctual" || name == "KHR_materials_emissive_strength";
}

LoadedModel load_gltf(const std::filesystem::path& file) {
  LoadedModel loaded;
  loaded.file = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw ImportError(loaded.file + ": no such glTF file");
  }
  // the image callback checks buffer views against the model tinygltf is filling in
  ImageLoadContext context{&loaded.model, &loaded.image_problems};
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&load_image, &context);
  std::string error;
  std::string warning;
  const bool binary = starts_with_glb_magic(file);
  const bool ok = binary ? loader.LoadBinaryFromFile(&loaded.model, &error, &warning, loaded.file)
                         : loader.LoadASCIIFromFile(&loaded.model, &error, &warning, loaded.file);
  if (!ok) {
    while (!error.empty() && (error.back() == '\n' || error.back() == ' ')) error.pop_back();
    throw ImportError(loaded.file + ": not a readable glTF 2.0 " + (binary ? "binary" : "JSON") +
                      " file: " + (error.empty() ? std::string("unknown error") : error));
  }
  check_required_extensions(loaded);
  return loaded;
}

}  // namespace blursim::traces::gltf
