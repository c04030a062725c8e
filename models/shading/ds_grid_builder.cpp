// Decoupled sampling (Ragan-Kelley et al. 2011): every primitive on the pixel-aligned grid of
// shading.ds_spacing px (MODEL.md §4).
#include "models/shading/shading_grid_registry.hpp"

namespace blursim::shading {
namespace {

class DsGridBuilder final : public GridBuilder {
 public:
  explicit DsGridBuilder(const GridFrameSettings& s) : grid_(s.ds_spacing) {}
  const ShadingGrid& grid_for(const geometry::Triangle5D&, const ReferenceTriangle*,
                              const PrimitiveTexture&, GridSetupReport&) override {
    return grid_;
  }

 private:
  DsGrid grid_;
};

std::unique_ptr<GridBuilder> make_ds(const GridFrameSettings& s) {
  return std::make_unique<DsGridBuilder>(s);
}

}  // namespace

BLURSIM_REGISTER(ShadingGridRegistry, "ds", 0, &make_ds);

}  // namespace blursim::shading
