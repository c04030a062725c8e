// Midpoint subdivision (the scenes' tessellation key): counts, shared midpoints, the surface
// kept, attributes interpolated, both shutter poses, and the triangle cap.
#include "traces/import/subdivide.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "traces/import/import_error.hpp"

namespace blursim::traces {
namespace {

// A unit square of two triangles in the xy plane, moved by (1, 0, 0) at shutter close.
PosedMesh square() {
  PosedMesh m;
  m.name = "square";
  m.positions_open = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  for (const glm::vec3 p : m.positions_open) m.positions_close.push_back(p + glm::vec3(1, 0, 0));
  m.normals_open.assign(4, {0, 0, 1});
  m.normals_close.assign(4, {0, 0, 1});
  m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

double area(const PosedMesh& m, const std::vector<glm::vec3>& p) {
  double sum = 0.0;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::vec3 a = p[m.indices[t]], b = p[m.indices[t + 1]], c = p[m.indices[t + 2]];
    sum += 0.5 * glm::length(glm::cross(b - a, c - a));
  }
  return sum;
}

TEST(Subdivide, EachLevelSplitsEveryTriangleInFourAtSharedMidpoints) {
  const PosedMesh one = subdivide(square(), 1);
  EXPECT_EQ(one.triangle_count(), 8u);
  EXPECT_EQ(one.vertex_count(), 9u);  // 4 corners and 5 edges, the diagonal's midpoint shared
  const PosedMesh three = subdivide(square(), 3);
  EXPECT_EQ(three.triangle_count(), 2u * 64u);
  EXPECT_EQ(three.vertex_count(), 81u);  // a 9 x 9 lattice: no midpoint made twice
  EXPECT_EQ(subdivide(square(), 0).indices, square().indices);
}

TEST(Subdivide, TheSurfaceAndItsAttributesStay) {
  const PosedMesh m = subdivide(square(), 2);
  EXPECT_NEAR(area(m, m.positions_open), 1.0, 1e-6);
  EXPECT_NEAR(area(m, m.positions_close), 1.0, 1e-6);
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    const glm::vec3 p = m.positions_open[v];
    EXPECT_EQ(m.positions_close[v], p + glm::vec3(1, 0, 0));  // the motion is interpolated too
    EXPECT_EQ(m.uvs[v], glm::vec2(p.x, p.y));  // uv = (x, y) on this square, exactly (dyadic)
    EXPECT_EQ(m.normals_open[v], glm::vec3(0, 0, 1));
  }
  // Counter-clockwise stays counter-clockwise: every normal of the split triangles is +z.
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::vec3 a = m.positions_open[m.indices[t]], b = m.positions_open[m.indices[t + 1]],
                    c = m.positions_open[m.indices[t + 2]];
    EXPECT_GT(glm::cross(b - a, c - a).z, 0.0f);
  }
}

TEST(Subdivide, TooManyTrianglesAreRefusedBeforeAnyAllocation) {
  PosedMesh big = square();
  big.indices.resize(3 * (max_subdivided_triangles / 4096 + 1), 0);
  EXPECT_THAT(
      [&] { (void)subdivide(big, 6); },
      ::testing::ThrowsMessage<ImportError>(::testing::HasSubstr("subdivide fewer levels")));
  EXPECT_THROW((void)subdivide(square(), max_subdivision_levels + 1), ImportError);
}

}  // namespace
}  // namespace blursim::traces
