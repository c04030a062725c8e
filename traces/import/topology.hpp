// Triangle strips and fans as triangle lists, with the vertex order of glTF 2.0 §3.7.2.1 so the
// front faces keep their winding. Degenerate triangles (strip joins) are kept: they are part of
// the primitive's count and the rasterizer rejects them at no cost to correctness.
#pragma once

#include <cstdint>
#include <vector>

namespace blursim::traces {

// Strip: triangle i is (v_i, v_{i+1+i%2}, v_{i+2−i%2}); n−2 triangles for n ≥ 3 vertices.
std::vector<std::uint32_t> strip_to_list(const std::vector<std::uint32_t>& strip);

// Fan: triangle i is (v_{i+1}, v_{i+2}, v_0); n−2 triangles for n ≥ 3 vertices.
std::vector<std::uint32_t> fan_to_list(const std::vector<std::uint32_t>& fan);

}  // namespace blursim::traces
