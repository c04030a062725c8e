#include "traces/import/procedural.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "traces/import/import_error.hpp"

namespace blursim::traces {
namespace {

constexpr float two_pi = 2.0f * std::numbers::pi_v<float>;

const char* kind_name(ProceduralKind kind) {
  switch (kind) {
    case ProceduralKind::plane:
      return "plane";
    case ProceduralKind::grid:
      return "grid";
    case ProceduralKind::sphere:
      return "sphere";
    case ProceduralKind::torus:
      return "torus";
  }
  return "?";
}

std::uint32_t tessellation_of(const ProceduralShape& shape) {
  return shape.kind == ProceduralKind::plane ? 1u : shape.tessellation;
}

void validate(const ProceduralShape& shape) {
  const std::string what = std::string("procedural ") + kind_name(shape.kind) + ": ";
  const std::uint32_t n = tessellation_of(shape);
  const std::uint32_t min_n = shape.kind == ProceduralKind::sphere ? 2u : 1u;
  if (n < min_n || n > max_tessellation) {
    throw ImportError(what + "tessellation " + std::to_string(n) + " is outside [" +
                      std::to_string(min_n) + ", " + std::to_string(max_tessellation) + "]");
  }
  const auto positive = [&](float value, const char* name) {
    if (!(value > 0.0f) || !std::isfinite(value)) {
      throw ImportError(what + name + " must be a positive finite number, got " +
                        std::to_string(value));
    }
  };
  switch (shape.kind) {
    case ProceduralKind::plane:
    case ProceduralKind::grid:
      positive(shape.size.x, "size.x");
      positive(shape.size.y, "size.y");
      break;
    case ProceduralKind::sphere:
      positive(shape.radius, "radius");
      break;
    case ProceduralKind::torus:
      positive(shape.major_radius, "major_radius");
      positive(shape.minor_radius, "minor_radius");
      break;
  }
}

void add_quad(PosedMesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  // a-b-c-d counter-clockwise seen from the front
  mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
}

void add_vertex(PosedMesh& mesh, glm::vec3 position, glm::vec3 normal, glm::vec2 uv) {
  mesh.positions_open.push_back(position);
  mesh.normals_open.push_back(normal);
  mesh.uvs.push_back(uv);
}

// An (n+1)×(n+1) lattice of vertices, row-major in v; uv (0,0) at the first vertex.
std::uint32_t lattice(std::uint32_t row, std::uint32_t column, std::uint32_t n) {
  return row * (n + 1) + column;
}

void make_grid(PosedMesh& mesh, glm::vec2 size, std::uint32_t n) {
  for (std::uint32_t j = 0; j <= n; ++j) {
    for (std::uint32_t i = 0; i <= n; ++i) {
      const glm::vec2 uv(static_cast<float>(i) / static_cast<float>(n),
                         static_cast<float>(j) / static_cast<float>(n));
      // v grows towards −z so that (u, v) reads like an image seen from above, +x to the right
      add_vertex(mesh, {(uv.x - 0.5f) * size.x, 0.0f, (0.5f - uv.y) * size.y}, {0.0f, 1.0f, 0.0f},
                 uv);
    }
  }
  for (std::uint32_t j = 0; j < n; ++j) {
    for (std::uint32_t i = 0; i < n; ++i) {
      // seen from +y: (i,j) → (i+1,j) runs along +x, (i,j) → (i,j+1) along −z: counter-clockwise
      add_quad(mesh, lattice(j, i, n), lattice(j, i + 1, n), lattice(j + 1, i + 1, n),
               lattice(j + 1, i, n));
    }
  }
}

void make_sphere(PosedMesh& mesh, float radius, std::uint32_t rings) {
  const std::uint32_t segments = 2 * rings;
  for (std::uint32_t j = 0; j <= rings; ++j) {
    const float theta =
        std::numbers::pi_v<float> * static_cast<float>(j) / static_cast<float>(rings);
    for (std::uint32_t i = 0; i <= segments; ++i) {
      const float phi = two_pi * static_cast<float>(i) / static_cast<float>(segments);
      // j = 0 is the north pole (+y); phi runs from +z towards +x
      const glm::vec3 n(std::sin(theta) * std::sin(phi), std::cos(theta),
                        std::sin(theta) * std::cos(phi));
      add_vertex(mesh, radius * n, n,
                 {static_cast<float>(i) / static_cast<float>(segments),
                  static_cast<float>(j) / static_cast<float>(rings)});
    }
  }
  for (std::uint32_t j = 0; j < rings; ++j) {
    for (std::uint32_t i = 0; i < segments; ++i) {
      const std::uint32_t a = lattice(j, i, segments);
      const std::uint32_t b = lattice(j + 1, i, segments);
      const std::uint32_t c = lattice(j + 1, i + 1, segments);
      const std::uint32_t d = lattice(j, i + 1, segments);
      // seen from outside, going down (b) then along +phi (c) is counter-clockwise
      if (j != 0) mesh.indices.insert(mesh.indices.end(), {a, b, d});
      if (j + 1 != rings) mesh.indices.insert(mesh.indices.end(), {d, b, c});
      // at the poles a = d (north) or b = c (south) coincide, so one of the two is degenerate
      // and left out: the caps are triangle fans
    }
  }
}

void make_torus(PosedMesh& mesh, float major_radius, float minor_radius, std::uint32_t n) {
  const std::uint32_t ring_segments = 2 * n;
  const std::uint32_t tube_segments = n;
  for (std::uint32_t j = 0; j <= ring_segments; ++j) {
    const float phi = two_pi * static_cast<float>(j) / static_cast<float>(ring_segments);
    const glm::vec3 outward(std::cos(phi), 0.0f, -std::sin(phi));  // phi turns about +y
    for (std::uint32_t i = 0; i <= tube_segments; ++i) {
      const float theta = two_pi * static_cast<float>(i) / static_cast<float>(tube_segments);
      const glm::vec3 normal = std::cos(theta) * outward + glm::vec3(0.0f, std::sin(theta), 0.0f);
      add_vertex(mesh, major_radius * outward + minor_radius * normal, normal,
                 {static_cast<float>(j) / static_cast<float>(ring_segments),
                  static_cast<float>(i) / static_cast<float>(tube_segments)});
    }
  }
  for (std::uint32_t j = 0; j < ring_segments; ++j) {
    for (std::uint32_t i = 0; i < tube_segments; ++i) {
      // along the ring (+phi) then up the tube (+theta) is counter-clockwise seen from outside
      add_quad(mesh, lattice(j, i, tube_segments), lattice(j + 1, i, tube_segments),
               lattice(j + 1, i + 1, tube_segments), lattice(j, i + 1, tube_segments));
    }
  }
}

}  // namespace

std::uint64_t procedural_triangle_count(const ProceduralShape& shape) {
  const std::uint64_t n = tessellation_of(shape);
  switch (shape.kind) {
    case ProceduralKind::plane:
    case ProceduralKind::grid:
      return 2 * n * n;
    case ProceduralKind::sphere:
      return 2 * n * (2 * n - 2);
    case ProceduralKind::torus:
      return 2 * (2 * n) * n;
  }
  return 0;
}

PosedMesh make_procedural(const ProceduralShape& shape) {
  validate(shape);
  PosedMesh mesh;
  mesh.name = kind_name(shape.kind);
  const std::uint32_t n = tessellation_of(shape);
  switch (shape.kind) {
    case ProceduralKind::plane:
    case ProceduralKind::grid:
      make_grid(mesh, shape.size, n);
      break;
    case ProceduralKind::sphere:
      make_sphere(mesh, shape.radius, n);
      break;
    case ProceduralKind::torus:
      make_torus(mesh, shape.major_radius, shape.minor_radius, n);
      break;
  }
  mesh.positions_close = mesh.positions_open;
  mesh.normals_close = mesh.normals_open;
  return mesh;
}

}  // namespace blursim::traces
