#include "traces/import/subdivide.hpp"

#include <string>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "traces/import/import_error.hpp"

namespace blursim::traces {
namespace {

// One level: the midpoint of each edge once, then four triangles per triangle.
PosedMesh split_once(const PosedMesh& in) {
  PosedMesh out = in;
  out.indices.clear();
  std::unordered_map<std::uint64_t, std::uint32_t> midpoints;
  const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
    const std::uint64_t key = a < b ? (std::uint64_t{a} << 32) | b : (std::uint64_t{b} << 32) | a;
    const auto [it, inserted] =
        midpoints.try_emplace(key, static_cast<std::uint32_t>(out.positions_open.size()));
    if (inserted) {
      out.positions_open.push_back(0.5f * (in.positions_open[a] + in.positions_open[b]));
      out.positions_close.push_back(0.5f * (in.positions_close[a] + in.positions_close[b]));
      const auto unit_mean = [](glm::vec3 x, glm::vec3 y) {
        const glm::vec3 m = x + y;
        const float length = glm::length(m);
        return length > 0.0f ? m / length : x;
      };
      out.normals_open.push_back(unit_mean(in.normals_open[a], in.normals_open[b]));
      out.normals_close.push_back(unit_mean(in.normals_close[a], in.normals_close[b]));
      if (!in.uvs.empty()) out.uvs.push_back(0.5f * (in.uvs[a] + in.uvs[b]));
      if (!in.colors.empty()) out.colors.push_back(0.5f * (in.colors[a] + in.colors[b]));
    }
    return it->second;
  };
  for (std::size_t t = 0; t + 2 < in.indices.size(); t += 3) {
    const std::uint32_t a = in.indices[t], b = in.indices[t + 1], c = in.indices[t + 2];
    const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    for (const std::uint32_t v : {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca})
      out.indices.push_back(v);
  }
  return out;
}

}  // namespace

PosedMesh subdivide(const PosedMesh& mesh, std::uint32_t levels) {
  if (levels > max_subdivision_levels)
    throw ImportError("subdivide: " + std::to_string(levels) + " levels; at most " +
                      std::to_string(max_subdivision_levels));
  const std::uint64_t triangles = mesh.triangle_count() << (2 * levels);
  if (triangles > max_subdivided_triangles)
    throw ImportError("subdivide: " + std::to_string(levels) + " levels would make " +
                      std::to_string(triangles) + " triangles of mesh '" + mesh.name +
                      "'; at most " + std::to_string(max_subdivided_triangles) +
                      ": subdivide fewer levels");
  PosedMesh out = mesh;
  for (std::uint32_t l = 0; l < levels; ++l) out = split_once(out);
  return out;
}

}  // namespace blursim::traces
