#include "traces/import/posed_mesh.hpp"

#include <glm/geometric.hpp>

namespace blursim::traces {

std::vector<glm::vec3> vertex_normals(const std::vector<glm::vec3>& positions,
                                      const std::vector<std::uint32_t>& indices) {
  std::vector<glm::vec3> normals(positions.size(), glm::vec3(0.0f));
  for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
    const glm::vec3& a = positions[indices[i]];
    const glm::vec3& b = positions[indices[i + 1]];
    const glm::vec3& c = positions[indices[i + 2]];
    const glm::vec3 n = glm::cross(b - a, c - a);  // length = 2·area: the weight we want
    normals[indices[i]] += n;
    normals[indices[i + 1]] += n;
    normals[indices[i + 2]] += n;
  }
  for (glm::vec3& n : normals) {
    const float len = glm::length(n);
    n = len > 0.0f ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);  // isolated or degenerate: any unit
  }
  return normals;
}

}  // namespace blursim::traces
