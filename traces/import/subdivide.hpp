// Midpoint subdivision of a posed mesh: each level splits every triangle into four at its edge
// midpoints (shared between the triangles of an edge, so the mesh stays indexed and watertight)
// and interpolates every attribute linearly, at shutter open and close alike. The surface does
// not change (flat subdivision): what changes is the triangle size, the tessellation key of a
// SubD-like scene (scene `subdivide`).
#pragma once

#include <cstdint>

#include "traces/import/posed_mesh.hpp"

namespace blursim::traces {

// The most levels a scene may ask for, and the most triangles a subdivided mesh may have.
inline constexpr std::uint32_t max_subdivision_levels = 6;
inline constexpr std::uint64_t max_subdivided_triangles = std::uint64_t{1} << 24;

// `mesh` after `levels` subdivisions. Throws ImportError if the result would have more than
// max_subdivided_triangles triangles.
PosedMesh subdivide(const PosedMesh& mesh, std::uint32_t levels);

}  // namespace blursim::traces
