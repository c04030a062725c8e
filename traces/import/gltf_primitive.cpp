#include "traces/import/gltf_primitive.hpp"

#include <cmath>
#include <numeric>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include "traces/import/gltf_accessor.hpp"
#include "traces/import/import_error.hpp"
#include "traces/import/topology.hpp"

namespace blursim::traces::gltf {
namespace {

const char* mode_name(int mode) {
  switch (mode) {
    case TINYGLTF_MODE_POINTS:
      return "POINTS";
    case TINYGLTF_MODE_LINE:
      return "LINES";
    case TINYGLTF_MODE_LINE_LOOP:
      return "LINE_LOOP";
    case TINYGLTF_MODE_LINE_STRIP:
      return "LINE_STRIP";
    case TINYGLTF_MODE_TRIANGLES:
      return "TRIANGLES";
    case TINYGLTF_MODE_TRIANGLE_STRIP:
      return "TRIANGLE_STRIP";
    case TINYGLTF_MODE_TRIANGLE_FAN:
      return "TRIANGLE_FAN";
    default:
      return "unknown";
  }
}

int attribute(const tinygltf::Primitive& primitive, const std::string& name) {
  const auto it = primitive.attributes.find(name);
  return it == primitive.attributes.end() ? -1 : it->second;
}

std::vector<glm::vec3> to_vec3(const FloatAccessor& a, int accessor, std::size_t count,
                               const std::string& where) {
  if (a.count != count) {
    throw ImportError(where + ": accessor " + std::to_string(accessor) + " has " +
                      std::to_string(a.count) + " elements, POSITION has " + std::to_string(count));
  }
  std::vector<glm::vec3> out(count);
  for (std::size_t i = 0; i < count; ++i) {
    out[i] = {a.values[3 * i], a.values[3 * i + 1], a.values[3 * i + 2]};
    if (!std::isfinite(out[i].x) || !std::isfinite(out[i].y) || !std::isfinite(out[i].z)) {
      throw ImportError(where + ": element " + std::to_string(i) + " is not finite");
    }
  }
  return out;
}

std::vector<glm::vec3> read_vec3(const tinygltf::Model& model, int accessor, std::size_t count,
                                 const std::string& where) {
  return to_vec3(read_floats(model, accessor, {TINYGLTF_TYPE_VEC3}, where), accessor, count, where);
}

std::vector<glm::vec4> read_vec4(const tinygltf::Model& model, int accessor, std::size_t count,
                                 std::initializer_list<int> types, float fill_w,
                                 const std::string& where) {
  const FloatAccessor a = read_floats(model, accessor, types, where);
  if (a.count != count) {
    throw ImportError(where + ": accessor " + std::to_string(accessor) + " has " +
                      std::to_string(a.count) + " elements, POSITION has " + std::to_string(count));
  }
  std::vector<glm::vec4> out(count, glm::vec4(0.0f, 0.0f, 0.0f, fill_w));
  const auto c = static_cast<std::size_t>(a.components);
  for (std::size_t i = 0; i < count; ++i) {
    for (std::size_t k = 0; k < c && k < 4; ++k) out[i][static_cast<int>(k)] = a.values[c * i + k];
  }
  return out;
}

glm::vec3 unit_or(glm::vec3 v, glm::vec3 fallback) {
  const float length = glm::length(v);
  return length > 0.0f && std::isfinite(length) ? v / length : fallback;
}

struct Morph {
  std::vector<std::vector<glm::vec3>> positions;  // per target: deltas, or empty
  std::vector<std::vector<glm::vec3>> normals;
};

// Base attributes plus Σ w_k · target_k (§3.7.2.2); weights beyond the target count are ignored,
// missing weights count as 0.
void apply_morph(const Morph& morph, const std::vector<float>& weights,
                 std::vector<glm::vec3>& positions, std::vector<glm::vec3>& normals) {
  for (std::size_t k = 0; k < morph.positions.size() && k < weights.size(); ++k) {
    const float w = weights[k];
    if (w == 0.0f) continue;
    for (std::size_t i = 0; i < morph.positions[k].size(); ++i)
      positions[i] += w * morph.positions[k][i];
    for (std::size_t i = 0; i < morph.normals[k].size() && i < normals.size(); ++i) {
      normals[i] += w * morph.normals[k][i];
    }
  }
}

struct Influences {
  std::vector<glm::uvec4> joints;  // per set, per vertex: flattened as set-major
  std::vector<glm::vec4> weights;
  std::size_t sets = 0;
};

}  // namespace

std::vector<glm::mat4> joint_matrices(const tinygltf::Model& model, const std::string& file,
                                      int skin_index, const std::vector<glm::mat4>& global) {
  const std::string where = file + ": skin " + std::to_string(skin_index);
  if (skin_index < 0 || static_cast<std::size_t>(skin_index) >= model.skins.size()) {
    throw ImportError(where + " does not exist");
  }
  const tinygltf::Skin& skin = model.skins[static_cast<std::size_t>(skin_index)];
  std::vector<float> inverse_bind;
  if (skin.inverseBindMatrices >= 0) {
    const FloatAccessor a = read_floats(model, skin.inverseBindMatrices, {TINYGLTF_TYPE_MAT4},
                                        where + " inverseBindMatrices");
    if (a.count < skin.joints.size()) {
      throw ImportError(where + ": inverseBindMatrices has " + std::to_string(a.count) +
                        " matrices for " + std::to_string(skin.joints.size()) + " joints");
    }
    inverse_bind = a.values;
  }
  std::vector<glm::mat4> matrices(skin.joints.size(), glm::mat4(1.0f));
  for (std::size_t j = 0; j < skin.joints.size(); ++j) {
    const int node = skin.joints[j];
    if (node < 0 || static_cast<std::size_t>(node) >= global.size()) {
      throw ImportError(where + ": joint " + std::to_string(j) + " is node " +
                        std::to_string(node) + ", which does not exist");
    }
    glm::mat4 ibm(1.0f);
    if (!inverse_bind.empty()) ibm = glm::make_mat4(&inverse_bind[16 * j]);  // column-major
    matrices[j] = global[static_cast<std::size_t>(node)] * ibm;
  }
  return matrices;
}

PosedMesh pose_primitive(const tinygltf::Model& model, const std::string& file, int mesh_index,
                         int primitive_index, std::uint32_t texcoord_set, const PrimitivePose& open,
                         const PrimitivePose& close) {
  const tinygltf::Mesh& mesh = model.meshes[static_cast<std::size_t>(mesh_index)];
  const tinygltf::Primitive& primitive = mesh.primitives[static_cast<std::size_t>(primitive_index)];
  const std::string where = file + ": mesh " + std::to_string(mesh_index) +
                            (mesh.name.empty() ? "" : " '" + mesh.name + "'") + " primitive " +
                            std::to_string(primitive_index);
  const int mode = primitive.mode;
  if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
      mode != TINYGLTF_MODE_TRIANGLE_FAN) {
    throw ImportError(where + ": mode " + std::to_string(mode) + " (" + mode_name(mode) +
                      ") is not supported; blursim draws triangles only (TRIANGLES, "
                      "TRIANGLE_STRIP, TRIANGLE_FAN)");
  }
  const int position_accessor = attribute(primitive, "POSITION");
  if (position_accessor < 0) throw ImportError(where + ": has no POSITION attribute");
  if (primitive.extensions.count("KHR_draco_mesh_compression") != 0 &&
      static_cast<std::size_t>(position_accessor) < model.accessors.size() &&
      model.accessors[static_cast<std::size_t>(position_accessor)].bufferView < 0) {
    throw ImportError(where +
                      ": is compressed with KHR_draco_mesh_compression and has no "
                      "uncompressed fallback; this importer cannot decode Draco");
  }
  const FloatAccessor position_data =
      read_floats(model, position_accessor, {TINYGLTF_TYPE_VEC3}, where + " POSITION");
  const std::size_t vertex_count = position_data.count;
  PosedMesh posed;
  posed.name = mesh.name.empty() ? "mesh" + std::to_string(mesh_index) : mesh.name;
  if (mesh.primitives.size() > 1) posed.name += "/" + std::to_string(primitive_index);
  posed.material = primitive.material;
  const std::vector<glm::vec3> base_positions =
      to_vec3(position_data, position_accessor, vertex_count, where + " POSITION");

  // indices, as a triangle list
  std::vector<std::uint32_t> indices;
  if (primitive.indices >= 0) {
    indices = read_unsigned(model, primitive.indices, {TINYGLTF_TYPE_SCALAR}, where + " indices");
    for (std::size_t i = 0; i < indices.size(); ++i) {
      if (indices[i] >= vertex_count) {
        throw ImportError(where + " indices: element " + std::to_string(i) + " is " +
                          std::to_string(indices[i]) + ", beyond the " +
                          std::to_string(vertex_count) + " vertices");
      }
    }
  } else {
    indices.resize(vertex_count);
    std::iota(indices.begin(), indices.end(), 0u);
  }
  if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    indices = strip_to_list(indices);
  } else if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
    indices = fan_to_list(indices);
  } else if (indices.size() % 3 != 0) {
    throw ImportError(where + ": TRIANGLES with " + std::to_string(indices.size()) +
                      " indices, which is not a multiple of 3");
  }

  // attributes
  const int normal_accessor = attribute(primitive, "NORMAL");
  std::vector<glm::vec3> base_normals;
  if (normal_accessor >= 0) {
    base_normals = read_vec3(model, normal_accessor, vertex_count, where + " NORMAL");
  }
  int uv_accessor = attribute(primitive, "TEXCOORD_" + std::to_string(texcoord_set));
  if (uv_accessor < 0) uv_accessor = attribute(primitive, "TEXCOORD_0");
  if (uv_accessor >= 0) {
    const std::vector<glm::vec4> uv = read_vec4(model, uv_accessor, vertex_count,
                                                {TINYGLTF_TYPE_VEC2}, 0.0f, where + " TEXCOORD");
    posed.uvs.reserve(vertex_count);
    for (const glm::vec4& v : uv) posed.uvs.emplace_back(v.x, v.y);
  }
  if (const int color_accessor = attribute(primitive, "COLOR_0"); color_accessor >= 0) {
    posed.colors = read_vec4(model, color_accessor, vertex_count,
                             {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4}, 1.0f, where + " COLOR_0");
  }

  // morph targets
  Morph morph;
  for (std::size_t k = 0; k < primitive.targets.size(); ++k) {
    const std::string target_where = where + " morph target " + std::to_string(k);
    const auto& target = primitive.targets[k];
    morph.positions.emplace_back();
    morph.normals.emplace_back();
    if (const auto it = target.find("POSITION"); it != target.end()) {
      morph.positions.back() =
          read_vec3(model, it->second, vertex_count, target_where + " POSITION");
    }
    if (const auto it = target.find("NORMAL"); it != target.end() && !base_normals.empty()) {
      morph.normals.back() = read_vec3(model, it->second, vertex_count, target_where + " NORMAL");
    }
  }

  // skin influences: every JOINTS_n / WEIGHTS_n pair present
  Influences influences;
  if (open.joints != nullptr) {
    for (std::size_t set = 0;; ++set) {
      const int j = attribute(primitive, "JOINTS_" + std::to_string(set));
      const int w = attribute(primitive, "WEIGHTS_" + std::to_string(set));
      if (j < 0 || w < 0) break;
      const std::string set_where = where + " JOINTS_" + std::to_string(set);
      const std::vector<std::uint32_t> joints =
          read_unsigned(model, j, {TINYGLTF_TYPE_VEC4}, set_where);
      if (joints.size() != 4 * vertex_count) {
        throw ImportError(set_where + ": has " + std::to_string(joints.size() / 4) +
                          " elements, POSITION has " + std::to_string(vertex_count));
      }
      const std::vector<glm::vec4> weights =
          read_vec4(model, w, vertex_count, {TINYGLTF_TYPE_VEC4}, 0.0f,
                    where + " WEIGHTS_" + std::to_string(set));
      for (std::size_t i = 0; i < vertex_count; ++i) {
        const glm::uvec4 joint(joints[4 * i], joints[4 * i + 1], joints[4 * i + 2],
                               joints[4 * i + 3]);
        for (int c = 0; c < 4; ++c) {
          if (weights[i][c] != 0.0f && joint[c] >= open.joints->size()) {
            throw ImportError(set_where + ": vertex " + std::to_string(i) + " uses joint " +
                              std::to_string(joint[c]) + " of a skin with " +
                              std::to_string(open.joints->size()) + " joints");
          }
        }
        influences.joints.push_back(joint);
        influences.weights.push_back(weights[i]);
      }
      ++influences.sets;
    }
  }

  const bool skinned = open.joints != nullptr && influences.sets > 0;
  const auto pose = [&](const PrimitivePose& p, std::vector<glm::vec3>& positions,
                        std::vector<glm::vec3>& normals) {
    positions = base_positions;
    normals = base_normals;
    apply_morph(morph, p.weights, positions, normals);
    for (std::size_t i = 0; i < vertex_count; ++i) {
      glm::mat4 m = p.node;
      if (skinned) {
        glm::mat4 sum(0.0f);
        float total = 0.0f;
        for (std::size_t set = 0; set < influences.sets; ++set) {
          const glm::uvec4& joint = influences.joints[set * vertex_count + i];
          const glm::vec4& weight = influences.weights[set * vertex_count + i];
          for (int c = 0; c < 4; ++c) {
            if (weight[c] == 0.0f) continue;
            sum += weight[c] * (*p.joints)[joint[c]];
            total += weight[c];
          }
        }
        // an unweighted vertex (invalid, but seen in the wild) stays with the node
        if (total > 0.0f) m = sum;
      }
      positions[i] = glm::vec3(m * glm::vec4(positions[i], 1.0f));
      if (!normals.empty()) {
        const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(m)));
        normals[i] = unit_or(normal_matrix * normals[i], glm::vec3(0.0f, 0.0f, 1.0f));
      }
    }
  };
  pose(open, posed.positions_open, posed.normals_open);
  pose(close, posed.positions_close, posed.normals_close);

  // a mirroring node transform turns the winding over (§3.7.4); skinned meshes follow their joints
  if (!skinned && glm::determinant(glm::mat3(open.node)) < 0.0f) {
    for (std::size_t i = 0; i + 2 < indices.size(); i += 3)
      std::swap(indices[i + 1], indices[i + 2]);
  }
  posed.indices = std::move(indices);
  if (base_normals.empty()) {
    posed.normals_open = vertex_normals(posed.positions_open, posed.indices);
    posed.normals_close = vertex_normals(posed.positions_close, posed.indices);
  }
  return posed;
}

}  // namespace blursim::traces::gltf
