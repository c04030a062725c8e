// Bounds-checked reading of glTF accessors (glTF 2.0 §3.6): every component type, normalised
// integers, byte strides, matrix column padding, accessors without a buffer view (zeros) and
// sparse accessors. A damaged file gives an ImportError naming the accessor, never a wild read.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include <tiny_gltf.h>

namespace blursim::traces::gltf {

// The accessor's elements as floats, `components` per element (SCALAR 1 ... MAT4 16), converted
// per §3.11 (normalised integers to [0,1] or [−1,1]). `allowed_types` are TINYGLTF_TYPE_* values.
// `where` names the use ("file.gltf: mesh 2 'Body' primitive 0 attribute POSITION") for errors.
struct FloatAccessor {
  std::vector<float> values;
  std::size_t count = 0;
  int components = 0;
};
FloatAccessor read_floats(const tinygltf::Model& model, int accessor,
                          std::initializer_list<int> allowed_types, const std::string& where);

// An integer SCALAR or VECn accessor (indices, JOINTS_n) of unsigned byte, short or int components.
std::vector<std::uint32_t> read_unsigned(const tinygltf::Model& model, int accessor,
                                         std::initializer_list<int> allowed_types,
                                         const std::string& where);

// Components of a TINYGLTF_TYPE_* value (0 for an unknown type).
int type_components(int type);

}  // namespace blursim::traces::gltf
