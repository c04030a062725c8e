// Texture-space shading as a what-if beside AAS (texture_space_grid.hpp, MODEL.md §5.8): per
// primitive the AAS setup's blur bounds (§5), the band they leave of the pixel's and the
// constants of its texel coordinates' screen Jacobian, counted with the setup; the grid then
// picks each lookup's power-of-two texel cells. A primitive without a usable shading space
// shades on the 1-px DS grid (a reference fallback), as in AAS and CPS.
#include <array>
#include <optional>

#include "models/common/counted_float.hpp"
#include "models/shading/aas_counted_setup.hpp"
#include "models/shading/shading_grid_registry.hpp"
#include "models/shading/texture_space_grid.hpp"

namespace blursim::shading {
namespace {

class TextureSpaceGridBuilder final : public GridBuilder {
 public:
  explicit TextureSpaceGridBuilder(const GridFrameSettings& s)
      : camera_(aas_camera(s)), params_(aas_params(s)), unit_grid_(1.0f) {}

  const ShadingGrid& grid_for(const geometry::Triangle5D& tri, const ReferenceTriangle* reference,
                              const PrimitiveTexture& texture, GridSetupReport& report) override {
    report = {};
    if (!reference) return unit_grid_;
    const AasSetupT<float> setup =
        counted_aas_setup(aas_primitive(tri, *reference), camera_, params_, report);
    // The texel coordinates are the vertices' (a vertex shader's output, like their motions);
    // the band and the Jacobian's constants are the setup's, counted by running them on the
    // counting float (the same float operations the grid's values come from). The level at each
    // lookup is the mapper's, as a texture unit's level of detail is: not counted here.
    const TexelParam param = texel_param(texture.uv, texture.texels);
    const std::uint64_t before = counted_float_ops();
    (void)texel_band<CountedFloat>(setup);
    (void)texel_jacobian<CountedFloat>(*reference, param.p);
    report.ops += counted_float_ops() - before;
    grid_.emplace(*reference, param.p, texel_band<float>(setup), texel_footprint(setup));
    report.texture_space = true;
    report.barycentric = param.barycentric;
    const std::array<glm::vec2, 3>& v = reference->screen_vertices();
    report.cell_px = grid_->cell_px_at((v[0] + v[1] + v[2]) / 3.0f);
    return *grid_;
  }

 private:
  AasCamera camera_;
  AasParams params_;
  DsGrid unit_grid_;  // a fallback primitive's
  std::optional<TextureSpaceGrid> grid_;
};

std::unique_ptr<GridBuilder> make_texture_space(const GridFrameSettings& s) {
  return std::make_unique<TextureSpaceGridBuilder>(s);
}

}  // namespace

BLURSIM_REGISTER(ShadingGridRegistry, "texture_space", 4, &make_texture_space);

}  // namespace blursim::shading
