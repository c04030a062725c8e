// The shader programs (MODEL.md §4, traces::ShaderKind). A shader sees one lane of a shading
// quad: its interpolated attributes and the derivatives of uv across one shading cell (the lane
// differences), which select the texture footprint, so a coarser shading grid shades a
// band-limited signal. Colours are linear RGBA.
//
//   unlit   = base_color × texture(uv) × vertex_color            (texture = 1 when none is bound)
//   lambert = (unlit.rgb × (ambient + light.color × max(0, n̂·l̂)), unlit.a)
//   pattern = (unlit.rgb × p̄ × (ambient + light.color × max(0, n̂·l̂)), unlit.a), p̄ the exactly
//             box-filtered procedural pattern of pattern.hpp over the footprint of the derivatives
//
// Fallbacks, so that no input gives NaN: a zero, denormal or non-finite normal is taken as
// (0, 0, 1), the trace's default normal, facing the viewer; the same for the light direction. A
// null material reads as a default traces::Material, a null light as a default
// traces::DirectionalLight. The caller resolves Material::base_color_texture to the MipTexture
// (base_texture null: untextured).
#pragma once

#include <array>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "models/shaders/mip_texture.hpp"
#include "traces/format/trace.hpp"

namespace blursim::shaders {

struct ShadeInput {
  glm::vec3 normal{0.0f, 0.0f, 1.0f};  // view space, interpolated, not necessarily unit
  glm::vec2 uv{0.0f};
  glm::vec4 vertex_color{1.0f};
  glm::vec2 duv_dx{0.0f};  // uv change across one shading cell in x
  glm::vec2 duv_dy{0.0f};  // ... and in y
};

struct ShadeContext {
  const traces::Material* material = nullptr;
  const MipTexture* base_texture = nullptr;  // nullable: untextured
  const traces::DirectionalLight* light = nullptr;
  FilterQuality quality = FilterQuality::bilinear_mip;
};

// One lane, by ctx.material->shader: the program registered under its name
// (shader_registry.hpp).
glm::vec4 shade(const ShadeInput& in, const ShadeContext& ctx);

// The material and light a program reads: the context's, or the defaults when null.
const traces::Material& material_of(const ShadeContext& ctx);
const traces::DirectionalLight& light_of(const ShadeContext& ctx);

// The pieces, for tests.
glm::vec4 shade_unlit(const ShadeInput& in, const ShadeContext& ctx);
// ambient + light.color × max(0, n̂·l̂), with the fallbacks above.
glm::vec3 lambert_irradiance(glm::vec3 normal, const traces::DirectionalLight& light);
// v / |v|, or fallback when v is zero, denormal-small or not finite; scale-safe for huge v.
glm::vec3 normalize_or(glm::vec3 v, glm::vec3 fallback);

// A shading quad: four lanes in the order (0,0), (1,0), (0,1), (1,1) of cells (x right, y down).
struct QuadLane {
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
  glm::vec2 uv{0.0f};
  glm::vec4 vertex_color{1.0f};
};

struct QuadDerivatives {
  glm::vec2 duv_dx{0.0f};
  glm::vec2 duv_dy{0.0f};
};

// Coarse derivatives shared by the four lanes: the mean of the two horizontal lane differences
// and of the two vertical ones (exact for uv affine over the quad).
QuadDerivatives quad_derivatives(const std::array<QuadLane, 4>& lanes);

// Shades the four lanes with the quad's derivatives, or with `d` (a grid whose shading prefilters
// over another footprint than its cells', shading::ShadingGrid::prefilter).
std::array<glm::vec4, 4> shade_quad(const std::array<QuadLane, 4>& lanes, const ShadeContext& ctx);
std::array<glm::vec4, 4> shade_quad(const std::array<QuadLane, 4>& lanes, const ShadeContext& ctx,
                                    const QuadDerivatives& d);

}  // namespace blursim::shaders
