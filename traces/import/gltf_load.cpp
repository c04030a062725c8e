#include "traces/import/gltf_load.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <memory>
#include <utility>

#include "traces/import/image_check.hpp"
#include "traces/import/import_error.hpp"

namespace blursim::traces::gltf {
namespace {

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
  if (std::string why = image_problem({bytes, static_cast<std::size_t>(size)}); !why.empty()) {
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

// Our file reader for tinygltf (the model, its buffers and images): only regular files, read at
// their size on disk. tinygltf's own reader takes the size from seeking to the end, which for a
// folder ("uri": "/") is 2^63 − 1 bytes, and allocates that.
bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                     void* /*user_data*/) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    if (err) *err += "'" + path + "' is not a regular file\n";
    return false;
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  if (ec || !in) {
    if (err) *err += "cannot read '" + path + "'\n";
    return false;
  }
  out->resize(static_cast<std::size_t>(size));
  in.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(size));
  if (in.gcount() != static_cast<std::streamsize>(size)) {
    if (err) *err += "'" + path + "' was cut short while it was read\n";
    return false;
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
  loader.SetFsCallbacks({&tinygltf::FileExists, &tinygltf::ExpandFilePath, &read_whole_file,
                         &tinygltf::WriteWholeFile, nullptr});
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
