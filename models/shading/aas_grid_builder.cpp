// Adaptive anisotropic shading (Vaidyanathan et al. 2012): a per-primitive motion-aligned grid
// from the blur's frequency bounds (MODEL.md §5), its setup computed in counted float so that
// its cost is reported. A primitive left at 1-px spacings gets the pixel-aligned 1-px DS grid,
// so an unblurred primitive shades exactly as in DS; one without a usable shading space keeps it
// too (a reference fallback).
#include <algorithm>
#include <cmath>
#include <optional>

#include "models/shading/aas_counted_setup.hpp"
#include "models/shading/aas_grid.hpp"
#include "models/shading/filter_spectrum.hpp"
#include "models/shading/shading_grid_registry.hpp"

namespace blursim::shading {

// The CoC scale is the smaller of the two axes' so the bound holds on both; with the lens not
// simulated there is no defocus reduction.
AasCamera aas_camera(const GridFrameSettings& s) {
  AasCamera cam;
  cam.width = s.viewport.width;
  cam.height = s.viewport.height;
  cam.focus = s.camera.focus_distance > 0.0f ? s.camera.focus_distance : 1.0f;
  cam.near = s.camera.near;
  if (s.defocus && s.camera.lens_radius > 0.0f)
    cam.coc_scale = std::min(std::fabs(0.5f * s.viewport.width * s.camera.proj_x),
                             std::fabs(0.5f * s.viewport.height * s.camera.proj_y)) *
                    s.camera.lens_radius;
  return cam;
}

AasParams aas_params(const GridFrameSettings& s) {
  const raster::PatternSettings& p = s.shapes;
  const FilterBounds b =
      filter_bounds(p.shutter, p.shutter_taper, p.aperture, p.aperture_taper, s.aas_epsilon);
  AasParams a;
  a.f_shutter = static_cast<float>(b.f_shutter);
  a.f_aperture = static_cast<float>(b.f_aperture);
  a.max_spacing = s.aas_max_spacing;
  a.direction = s.aas_direction;
  a.origin = s.aas_origin;
  return a;
}

namespace {

class AasGridBuilder final : public GridBuilder {
 public:
  explicit AasGridBuilder(const GridFrameSettings& s)
      : camera_(aas_camera(s)), params_(aas_params(s)), unit_grid_(1.0f) {}

  const ShadingGrid& grid_for(const geometry::Triangle5D& tri, const ReferenceTriangle* reference,
                              const PrimitiveTexture&, GridSetupReport& report) override {
    report = {};
    if (!reference) return unit_grid_;
    const AasSetupT<float> setup =
        counted_aas_setup(aas_primitive(tri, *reference), camera_, params_, report);
    if (setup.d_par == 1.0f && setup.d_perp == 1.0f) return unit_grid_;
    grid_.emplace(setup);
    return *grid_;
  }

 private:
  AasCamera camera_;
  AasParams params_;
  DsGrid unit_grid_;  // the 1-px DS grid of unreduced primitives
  std::optional<AasGrid> grid_;
};

std::unique_ptr<GridBuilder> make_aas(const GridFrameSettings& s) {
  return std::make_unique<AasGridBuilder>(s);
}

}  // namespace

BLURSIM_REGISTER(ShadingGridRegistry, "aas", 1, &make_aas);

}  // namespace blursim::shading
