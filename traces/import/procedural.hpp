// Procedural shapes with normals and uvs, in object space, static (open = close pose). The
// tessellation level lets a scene carry micro-triangles without a model file.
#pragma once

#include <cstdint>

#include "traces/import/posed_mesh.hpp"
#include "traces/import/scene_description.hpp"

namespace blursim::traces {

// The largest accepted tessellation level: a 4096² grid is 33.5 M triangles, beyond any scene a
// cycle-level simulator can run, and its vertex indices still fit 32 bits.
inline constexpr std::uint32_t max_tessellation = 4096;

// Throws ImportError for a tessellation of 0 (1 for a sphere), above max_tessellation, or a
// non-positive size.
PosedMesh make_procedural(const ProceduralShape& shape);

// Triangles make_procedural(shape) produces, from the formulas in scene_description.hpp.
std::uint64_t procedural_triangle_count(const ProceduralShape& shape);

}  // namespace blursim::traces
