// A triangle mesh posed at shutter open and close, in the space of whatever produced it (object
// space for a procedural shape, the glTF scene's world space for an imported primitive). The
// common currency of the importers and the trace builder.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace blursim::traces {

struct PosedMesh {
  std::string name;
  std::int32_t material = -1;  // index into the importer's material list, -1 = the default
  std::vector<glm::vec3> positions_open;
  std::vector<glm::vec3> positions_close;  // same size as positions_open
  std::vector<glm::vec3> normals_open;     // same size, unit length
  std::vector<glm::vec3> normals_close;
  std::vector<glm::vec2> uvs;          // same size, or empty (no texture coordinates)
  std::vector<glm::vec4> colors;       // same size, or empty (white); linear RGBA
  std::vector<std::uint32_t> indices;  // triangle list, counter-clockwise front faces

  std::size_t vertex_count() const { return positions_open.size(); }
  std::size_t triangle_count() const { return indices.size() / 3; }
};

// Area-weighted vertex normals of a triangle list: the glTF rule for a primitive without NORMAL
// asks for flat normals, but smooth ones keep the mesh indexed and are what a shaded trace needs.
std::vector<glm::vec3> vertex_normals(const std::vector<glm::vec3>& positions,
                                      const std::vector<std::uint32_t>& indices);

}  // namespace blursim::traces
