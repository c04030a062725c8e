// unlit = base_color × texture(uv) × vertex_color (shader.hpp).
#include "models/shaders/shader_registry.hpp"

namespace blursim::shaders {
namespace {

glm::vec4 unlit_program(const ShadeInput& /*in*/, const ShadeContext& /*ctx*/,
                        const glm::vec4& unlit) {
  return unlit;
}

BLURSIM_REGISTER(ShaderRegistry, "unlit", 0, &unlit_program);

}  // namespace
}  // namespace blursim::shaders
