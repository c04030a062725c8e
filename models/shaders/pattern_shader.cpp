// pattern = (unlit.rgb × p̄ × (ambient + light.color × max(0, n̂·l̂)), unlit.a), p̄ the box-filtered
// procedural pattern of pattern.hpp over the footprint of the uv derivatives (shader.hpp).
#include "models/shaders/pattern.hpp"
#include "models/shaders/shader_registry.hpp"

namespace blursim::shaders {
namespace {

glm::vec4 pattern_program(const ShadeInput& in, const ShadeContext& ctx, const glm::vec4& unlit) {
  const float p = pattern_box_filtered(in.uv, pattern_footprint(in.duv_dx, in.duv_dy),
                                       material_of(ctx).pattern_frequency);
  return {glm::vec3(unlit) * p * lambert_irradiance(in.normal, light_of(ctx)), unlit.a};
}

BLURSIM_REGISTER(ShaderRegistry, "pattern", 2, &pattern_program);

}  // namespace
}  // namespace blursim::shaders
