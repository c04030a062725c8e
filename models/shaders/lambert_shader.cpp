// lambert = (unlit.rgb × (ambient + light.color × max(0, n̂·l̂)), unlit.a) (shader.hpp).
#include "models/shaders/shader_registry.hpp"

namespace blursim::shaders {
namespace {

glm::vec4 lambert_program(const ShadeInput& in, const ShadeContext& ctx, const glm::vec4& unlit) {
  return {glm::vec3(unlit) * lambert_irradiance(in.normal, light_of(ctx)), unlit.a};
}

BLURSIM_REGISTER(ShaderRegistry, "lambert", 1, &lambert_program);

}  // namespace
}  // namespace blursim::shaders
