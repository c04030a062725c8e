// Shading grids by name (config key shading.mode): each grid's file registers a factory of
// per-frame GridBuilders in ShadingGridRegistry, so a new grid is one new file and one
// registration (ds_grid_builder.cpp, aas_grid_builder.cpp). `supersample` is not a grid: it
// shades every sample at its own position and is the reference (MODEL.md §4).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string_view>

#include <glm/vec2.hpp>

#include "models/common/registry.hpp"
#include "models/geometry/triangle5d.hpp"
#include "models/raster/sample_pattern.hpp"
#include "models/shading/aas_setup.hpp"
#include "models/shading/reference_triangle.hpp"
#include "models/shading/shading_grid.hpp"
#include "traces/format/trace.hpp"

namespace blursim::shading {

inline constexpr std::string_view kSupersampleMode = "supersample";

// What any grid may need, fixed for a frame: the raw inputs, so that each grid derives only
// what it uses (the AAS filter bounds are a numerical search, not paid by DS).
struct GridFrameSettings {
  float ds_spacing = 1.0f;  // shading.ds_spacing, px
  geometry::Viewport viewport;
  traces::Camera camera;           // lens radius, focus, projection scales, near plane
  bool defocus = false;            // the lens is simulated this frame
  raster::PatternSettings shapes;  // the samples' shutter and aperture shapes and tapers
  double aas_epsilon = 0.1;
  float aas_max_spacing = 8.0f;
  AasDirection aas_direction = AasDirection::mean;
  AasOrigin aas_origin = AasOrigin::corner;
  float aas_split_px = 32.0f;  // aas_split: the longest sub-triangle edge, px
};

// The AAS setup's frame constants and bounds from the frame's settings (MODEL.md §5), as the
// AAS grid uses them (aas_grid_builder.cpp).
AasCamera aas_camera(const GridFrameSettings& s);
AasParams aas_params(const GridFrameSettings& s);

// What a grid's per-primitive setup did, for the aas.*, cps.* and tss.* statistics and the timed
// setup unit: one setup (AAS, CPS, texture space) or, in AAS split, the whole primitive's and one
// per sub-triangle; the spacings and flags of the grids the primitive uses, CPS's rate and the
// texture-space grid's parameterization and cell size.
struct GridSetupReport {
  bool ran = false;              // a counted setup ran (AAS)
  std::uint64_t ops = 0;         // their arithmetic operations, per primitive
  std::uint64_t vertex_ops = 0;  // and those of their vertices' motions (AasVertexMotion)
  std::uint32_t setups = 0;      // how many ran
  std::uint32_t grids = 0;       // the grids it uses (one, or its sub-triangles'), summed below
  double d_par_sum = 0.0, d_perp_sum = 0.0;
  bool anisotropic = false, motion_fallback = false, isotropic_fallback = false;
  std::int32_t cps_rate = -1;  // cps: the rate's index in kCpsRates (cps_rate.hpp); else -1
  bool texture_space = false;  // texture_space: the grid is on the primitive's parameterization,
  bool barycentric = false;    // its barycentric one (no usable texture coordinates),
  double cell_px = 0.0;        // its cell area at the centroid, px (MODEL.md §5.8)
  // Adds the work of `other` (setups run for the same primitive whose grids it does not use).
  void add_work(const GridSetupReport& other) {
    ops += other.ops;
    vertex_ops += other.vertex_ops;
    setups += other.setups;
  }
  // The primitive's spacings: the mean over its grids.
  float d_par() const { return grids ? static_cast<float>(d_par_sum / grids) : 1.0f; }
  float d_perp() const { return grids ? static_cast<float>(d_perp_sum / grids) : 1.0f; }
};

// A primitive's texture parameterization, for grids on it (texture_space, MODEL.md §5.8): its
// vertices' texture coordinates and the texels per unit of them (the base-colour texture's width
// and height; 1 × 1 without a texture).
struct PrimitiveTexture {
  std::array<glm::vec2, 3> uv{};
  glm::vec2 texels{1.0f, 1.0f};
};

class GridBuilder {
 public:
  virtual ~GridBuilder() = default;
  // The grid of one primitive, valid until the next call. `reference` is its shading space, or
  // nullptr when it has none (a fallback: shading at each sample's own position).
  virtual const ShadingGrid& grid_for(const geometry::Triangle5D& tri,
                                      const ReferenceTriangle* reference,
                                      const PrimitiveTexture& texture, GridSetupReport& report) = 0;
};

using GridFactory = std::unique_ptr<GridBuilder> (*)(const GridFrameSettings&);
using ShadingGridRegistry = Registry<GridFactory>;

}  // namespace blursim::shading
