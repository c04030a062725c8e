// One glTF mesh primitive posed at shutter open and close: triangle lists from any triangle
// mode, morph targets (POSITION and NORMAL) at each time's weights, then skinning on the CPU
// (JOINTS_n / WEIGHTS_n) or the node's global transform.
#pragma once

#include <string>
#include <vector>

#include <tiny_gltf.h>
#include <glm/mat4x4.hpp>

#include "traces/import/posed_mesh.hpp"

namespace blursim::traces::gltf {

struct PrimitivePose {
  glm::mat4 node{1.0f};        // the node's global transform (ignored when skinned, §3.7.3.3)
  std::vector<float> weights;  // morph weights
  const std::vector<glm::mat4>* joints = nullptr;  // skin joint matrices, or null if not skinned
};

// Throws ImportError for a non-triangle mode, a missing or malformed attribute, an index or
// joint out of range, non-finite positions or a Draco-only primitive.
PosedMesh pose_primitive(const tinygltf::Model& model, const std::string& file, int mesh,
                         int primitive, std::uint32_t texcoord_set, const PrimitivePose& open,
                         const PrimitivePose& close);

// The skin's joint matrices for a pose: global(joint_j) · inverseBindMatrix_j.
std::vector<glm::mat4> joint_matrices(const tinygltf::Model& model, const std::string& file,
                                      int skin, const std::vector<glm::mat4>& global);

}  // namespace blursim::traces::gltf
