// Small glTF files written by the tests themselves: STEP / CUBICSPLINE channels, morph targets,
// strips and fans, bad modes, unsupported extensions and damaged accessors, which no shipped
// model has. A builder appends typed arrays to one .bin buffer and describes them as accessors.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace blursim::test {

inline void write_bytes(const std::filesystem::path& file, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(file, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

class GltfBuilder {
 public:
  GltfBuilder() {
    json_["asset"] = {{"version", "2.0"}};
    json_["accessors"] = nlohmann::json::array();
    json_["bufferViews"] = nlohmann::json::array();
  }

  nlohmann::json& json() { return json_; }

  // A float accessor of `type` ("SCALAR", "VEC3", ...); returns its index.
  int floats(const std::vector<float>& values, const std::string& type) {
    return add(values.data(), values.size() * sizeof(float), 5126, type,
               count_of(values.size(), type));
  }
  int u16(const std::vector<std::uint16_t>& values, const std::string& type) {
    return add(values.data(), values.size() * sizeof(std::uint16_t), 5123, type,
               count_of(values.size(), type));
  }
  int u32(const std::vector<std::uint32_t>& values, const std::string& type) {
    return add(values.data(), values.size() * sizeof(std::uint32_t), 5125, type,
               count_of(values.size(), type));
  }

  // A node with a one-primitive mesh; returns the node index. `extra` is merged into the
  // primitive (mode, targets, ...).
  int mesh_node(int position_accessor, int index_accessor,
                nlohmann::json extra = nlohmann::json::object()) {
    nlohmann::json primitive = {{"attributes", {{"POSITION", position_accessor}}}};
    if (index_accessor >= 0) primitive["indices"] = index_accessor;
    primitive.update(extra);
    json_["meshes"].push_back({{"primitives", nlohmann::json::array({primitive})}});
    json_["nodes"].push_back({{"mesh", json_["meshes"].size() - 1}});
    return static_cast<int>(json_["nodes"].size() - 1);
  }

  // Writes NAME.gltf and NAME.bin into `dir`; the scene lists every node that is no one's child.
  std::filesystem::path write(const std::filesystem::path& dir, const std::string& name) {
    if (!json_.contains("scenes")) {
      std::vector<bool> is_child(json_["nodes"].size(), false);
      for (const auto& node : json_["nodes"]) {
        if (node.contains("children")) {
          for (const auto& c : node["children"]) is_child[c.get<std::size_t>()] = true;
        }
      }
      nlohmann::json roots = nlohmann::json::array();
      for (std::size_t i = 0; i < is_child.size(); ++i) {
        if (!is_child[i]) roots.push_back(i);
      }
      json_["scenes"] = nlohmann::json::array({{{"nodes", roots}}});
      json_["scene"] = 0;
    }
    json_["buffers"] =
        nlohmann::json::array({{{"uri", name + ".bin"}, {"byteLength", bin_.size()}}});
    write_bytes(dir / (name + ".bin"), bin_);
    const std::filesystem::path file = dir / (name + ".gltf");
    std::ofstream(file) << json_.dump(2);
    return file;
  }

 private:
  static std::size_t count_of(std::size_t values, const std::string& type) {
    const std::size_t width = type == "SCALAR" ? 1
                              : type == "VEC2" ? 2
                              : type == "VEC3" ? 3
                              : type == "VEC4" ? 4
                              : type == "MAT4" ? 16
                                               : 1;
    return values / width;
  }

  int add(const void* data, std::size_t bytes, int component_type, const std::string& type,
          std::size_t count) {
    while (bin_.size() % 4 != 0) bin_.push_back(0);
    const std::size_t offset = bin_.size();
    bin_.resize(offset + bytes);
    std::memcpy(bin_.data() + offset, data, bytes);
    json_["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}});
    json_["accessors"].push_back({{"bufferView", json_["bufferViews"].size() - 1},
                                  {"componentType", component_type},
                                  {"count", count},
                                  {"type", type}});
    return static_cast<int>(json_["accessors"].size() - 1);
  }

  nlohmann::json json_;
  std::vector<std::uint8_t> bin_;
};

// One triangle (0,0,0), (1,0,0), (0,1,0) with indices: the smallest valid model.
inline GltfBuilder one_triangle(int* position_accessor = nullptr) {
  GltfBuilder b;
  const int p = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  const int i = b.u16({0, 1, 2}, "SCALAR");
  b.mesh_node(p, i);
  if (position_accessor != nullptr) *position_accessor = p;
  return b;
}

inline std::string assets_dir() {
  return std::string(BLURSIM_SOURCE_DIR) + "/traces/assets";
}

}  // namespace blursim::test
