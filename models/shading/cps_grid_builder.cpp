// Coarse pixel shading (Vaidyanathan et al., HPG 2014) as a what-if beside AAS: per primitive the
// AAS setup's blur bounds (MODEL.md §5), then the coarsest of a finite set of screen-aligned
// rates whose grid keeps what AAS's keeps (cps_rate.hpp, §5.7), its operations counted with the
// setup's. The pixel rate is the 1-px DS grid itself, so an unblurred primitive shades exactly as
// in DS; one without a usable shading space keeps it too (a reference fallback).
#include <array>
#include <utility>

#include "models/common/counted_float.hpp"
#include "models/shading/aas_counted_setup.hpp"
#include "models/shading/cps_rate.hpp"
#include "models/shading/shading_grid_registry.hpp"

namespace blursim::shading {
namespace {

// One grid per rate, in kCpsRates' order.
template <std::size_t... I>
std::array<DsGrid, sizeof...(I)> rate_grids(std::index_sequence<I...>) {
  return {DsGrid(static_cast<float>(kCpsRates[I].w), static_cast<float>(kCpsRates[I].h))...};
}

class CpsGridBuilder final : public GridBuilder {
 public:
  explicit CpsGridBuilder(const GridFrameSettings& s)
      : camera_(aas_camera(s)),
        params_(aas_params(s)),
        grids_(rate_grids(std::make_index_sequence<kCpsRates.size()>())) {}

  const ShadingGrid& grid_for(const geometry::Triangle5D& tri, const ReferenceTriangle* reference,
                              const PrimitiveTexture&, GridSetupReport& report) override {
    report = {};
    if (!reference) return grids_[0];
    const AasSetupT<float> setup =
        counted_aas_setup(aas_primitive(tri, *reference), camera_, params_, report);
    // The rate's choice is part of the setup's cost; its input is the float setup's result.
    const std::uint64_t before = counted_float_ops();
    AasSetupT<CountedFloat> counted;
    counted.e_par_x = setup.e_par_x;
    counted.e_par_y = setup.e_par_y;
    counted.d_par = setup.d_par;
    counted.d_perp = setup.d_perp;
    const int rate = cps_rate_index(counted);
    report.ops += counted_float_ops() - before;
    report.cps_rate = rate;
    return grids_[static_cast<std::size_t>(rate)];
  }

 private:
  AasCamera camera_;
  AasParams params_;
  std::array<DsGrid, kCpsRates.size()> grids_;
};

std::unique_ptr<GridBuilder> make_cps(const GridFrameSettings& s) {
  return std::make_unique<CpsGridBuilder>(s);
}

}  // namespace

BLURSIM_REGISTER(ShadingGridRegistry, "cps", 3, &make_cps);

}  // namespace blursim::shading
