#include "traces/import/procedural.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "traces/import/import_error.hpp"

namespace blursim::traces {
namespace {

ProceduralShape shape(ProceduralKind kind, std::uint32_t n) {
  ProceduralShape s;
  s.kind = kind;
  s.tessellation = n;
  return s;
}

// Every triangle's geometric normal (counter-clockwise) agrees with its vertex normals, and
// every vertex normal is unit length: winding, normals and indices are consistent.
void expect_consistent(const PosedMesh& mesh) {
  ASSERT_EQ(mesh.positions_open.size(), mesh.normals_open.size());
  ASSERT_EQ(mesh.positions_open.size(), mesh.uvs.size());
  EXPECT_EQ(mesh.positions_open, mesh.positions_close);  // static
  for (const glm::vec3& n : mesh.normals_open) EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
  for (const glm::vec2& uv : mesh.uvs) {
    EXPECT_GE(uv.x, 0.0f);
    EXPECT_LE(uv.x, 1.0f);
    EXPECT_GE(uv.y, 0.0f);
    EXPECT_LE(uv.y, 1.0f);
  }
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
    const std::uint32_t a = mesh.indices[i], b = mesh.indices[i + 1], c = mesh.indices[i + 2];
    ASSERT_LT(std::max({a, b, c}), mesh.vertex_count());
    const glm::vec3 face = glm::cross(mesh.positions_open[b] - mesh.positions_open[a],
                                      mesh.positions_open[c] - mesh.positions_open[a]);
    ASSERT_GT(glm::length(face), 0.0f) << "degenerate triangle " << i / 3;
    const glm::vec3 mean = mesh.normals_open[a] + mesh.normals_open[b] + mesh.normals_open[c];
    if (glm::dot(face, mean) <= 0.0f) ++wrong;
  }
  EXPECT_EQ(wrong, 0u);
}

TEST(Procedural, TriangleCountsFollowTheTessellation) {
  for (std::uint32_t n : {1u, 2u, 3u, 16u, 64u}) {
    for (ProceduralKind kind : {ProceduralKind::plane, ProceduralKind::grid, ProceduralKind::sphere,
                                ProceduralKind::torus}) {
      if (kind == ProceduralKind::sphere && n < 2) continue;
      const ProceduralShape s = shape(kind, n);
      const PosedMesh mesh = make_procedural(s);
      EXPECT_EQ(mesh.triangle_count(), procedural_triangle_count(s));
    }
  }
  EXPECT_EQ(procedural_triangle_count(shape(ProceduralKind::plane, 99)), 2u);
  EXPECT_EQ(procedural_triangle_count(shape(ProceduralKind::grid, 512)), 524288u);
  EXPECT_EQ(procedural_triangle_count(shape(ProceduralKind::sphere, 8)), 2u * 8u * 14u);
  EXPECT_EQ(procedural_triangle_count(shape(ProceduralKind::torus, 8)), 2u * 16u * 8u);
}

TEST(Procedural, WindingAgreesWithNormalsForEveryShape) {
  for (ProceduralKind kind : {ProceduralKind::plane, ProceduralKind::grid, ProceduralKind::sphere,
                              ProceduralKind::torus}) {
    SCOPED_TRACE(static_cast<int>(kind));
    expect_consistent(make_procedural(shape(kind, 12)));
  }
  expect_consistent(make_procedural(shape(ProceduralKind::sphere, 2)));
}

TEST(Procedural, SizesAreHonoured) {
  ProceduralShape grid = shape(ProceduralKind::grid, 4);
  grid.size = {2.0f, 6.0f};
  for (const glm::vec3& p : make_procedural(grid).positions_open) {
    EXPECT_LE(std::abs(p.x), 1.0f + 1e-6f);
    EXPECT_LE(std::abs(p.z), 3.0f + 1e-6f);
    EXPECT_EQ(p.y, 0.0f);
  }
  ProceduralShape sphere = shape(ProceduralKind::sphere, 10);
  sphere.radius = 2.5f;
  const PosedMesh s = make_procedural(sphere);
  for (std::size_t i = 0; i < s.vertex_count(); ++i) {
    EXPECT_NEAR(glm::length(s.positions_open[i]), 2.5f, 1e-5f);
    EXPECT_NEAR(glm::dot(s.normals_open[i], s.positions_open[i] / 2.5f), 1.0f, 1e-5f);
  }
  ProceduralShape torus = shape(ProceduralKind::torus, 10);
  torus.major_radius = 3.0f;
  torus.minor_radius = 1.0f;
  for (const glm::vec3& p : make_procedural(torus).positions_open) {
    const float ring = std::sqrt(p.x * p.x + p.z * p.z) - 3.0f;  // distance to the tube centre
    EXPECT_NEAR(std::sqrt(ring * ring + p.y * p.y), 1.0f, 1e-5f);
  }
}

TEST(Procedural, InvalidShapesAreErrors) {
  EXPECT_THROW(make_procedural(shape(ProceduralKind::grid, 0)), ImportError);
  EXPECT_THROW(make_procedural(shape(ProceduralKind::sphere, 1)), ImportError);
  EXPECT_THROW(make_procedural(shape(ProceduralKind::torus, max_tessellation + 1)), ImportError);
  ProceduralShape flat = shape(ProceduralKind::sphere, 4);
  flat.radius = 0.0f;
  EXPECT_THROW(make_procedural(flat), ImportError);
  ProceduralShape nan_grid = shape(ProceduralKind::grid, 4);
  nan_grid.size.x = std::nanf("");
  EXPECT_THROW(make_procedural(nan_grid), ImportError);
}

}  // namespace
}  // namespace blursim::traces
