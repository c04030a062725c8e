#include "models/shaders/shader.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include <string>

#include "models/common/errors.hpp"
#include "models/shaders/shader_math.hpp"
#include "models/shaders/shader_registry.hpp"

namespace blursim::shaders {
namespace {

// The programs by ShaderKind value, resolved from the registry once.
struct ProgramTable {
  std::array<ShaderEntry, traces::shader_kind_names.size()> by_kind{};
  ProgramTable() {
    for (const auto& [name, kind] : traces::shader_kind_names) {
      const auto* entry = ShaderRegistry::find(name);
      if (entry == nullptr) {
        throw InternalError("no shader program is registered for shader kind \"" +
                            std::string(name) + "\" (models/shaders)");
      }
      by_kind.at(static_cast<std::size_t>(kind)) = entry->factory;
    }
  }
};

}  // namespace

const traces::Material& material_of(const ShadeContext& ctx) {
  static const traces::Material default_material{};
  return ctx.material != nullptr ? *ctx.material : default_material;
}

const traces::DirectionalLight& light_of(const ShadeContext& ctx) {
  static const traces::DirectionalLight default_light{};
  return ctx.light != nullptr ? *ctx.light : default_light;
}

namespace {
const ShaderEntry& entry_of(traces::ShaderKind kind) {
  static const ProgramTable table;
  const auto index = static_cast<std::size_t>(kind);
  if (index >= table.by_kind.size()) {
    throw InternalError("shader kind " + std::to_string(index) +
                        " has no program (the trace reader validates kinds)");
  }
  return table.by_kind[index];
}
}  // namespace

ShaderProgram shader_program(traces::ShaderKind kind) {
  return entry_of(kind).run;
}

CountedProgram counted_program(traces::ShaderKind kind) {
  return entry_of(kind).count;
}

glm::vec3 normalize_or(glm::vec3 v, glm::vec3 fallback) {
  return math::normalize_or(v, fallback);
}

glm::vec3 lambert_irradiance(glm::vec3 normal, const traces::DirectionalLight& light) {
  return math::lambert_irradiance(normal, light.direction_to_light, light.color, light.ambient);
}

glm::vec4 shade_unlit(const ShadeInput& in, const ShadeContext& ctx) {
  const traces::Material& m = material_of(ctx);
  glm::vec4 c = m.base_color * in.vertex_color;
  if (ctx.base_texture != nullptr) {
    c *= ctx.base_texture->sample(in.uv, in.duv_dx, in.duv_dy, m.sampler, ctx.quality);
  }
  return c;
}

glm::vec4 shade(const ShadeInput& in, const ShadeContext& ctx) {
  return shader_program(material_of(ctx).shader)(in, ctx, shade_unlit(in, ctx));
}

QuadDerivatives quad_derivatives(const std::array<QuadLane, 4>& lanes) {
  QuadDerivatives d;
  d.duv_dx = 0.5f * ((lanes[1].uv - lanes[0].uv) + (lanes[3].uv - lanes[2].uv));
  d.duv_dy = 0.5f * ((lanes[2].uv - lanes[0].uv) + (lanes[3].uv - lanes[1].uv));
  return d;
}

std::array<glm::vec4, 4> shade_quad(const std::array<QuadLane, 4>& lanes, const ShadeContext& ctx) {
  return shade_quad(lanes, ctx, quad_derivatives(lanes));
}

std::array<glm::vec4, 4> shade_quad(const std::array<QuadLane, 4>& lanes, const ShadeContext& ctx,
                                    const QuadDerivatives& d) {
  std::array<glm::vec4, 4> out{};
  for (std::size_t i = 0; i < lanes.size(); ++i) {
    out[i] = shade({lanes[i].normal, lanes[i].uv, lanes[i].vertex_color, d.duv_dx, d.duv_dy}, ctx);
  }
  return out;
}

}  // namespace blursim::shaders
