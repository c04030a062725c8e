// The procedural pattern of ShaderKind::pattern: a checker-like product of sines with f cycles
// per unit of uv (Material::pattern_frequency),
//   p(u, v) = 0.5 + 0.5·sin(2πfu)·sin(2πfv),
// whose box-filtered value over the footprint rectangle [u ± Δu/2] × [v ± Δv/2] is known in
// closed form, so the shader returns the exactly band-limited value ("knows how to filter
// itself"). The box is separable and (1/Δ)∫ sin(2πf s) ds over [c ± Δ/2] = sin(2πfc)·sinc(πfΔ),
// sinc(x) = sin(x)/x, hence
//   p̄(u, v; Δu, Δv) = 0.5 + 0.5·sin(2πfu)·sinc(πfΔu)·sin(2πfv)·sinc(πfΔv).
// It tends to p(u, v) as Δ -> 0 and to the mean 0.5 as Δ >> 1/f (|sinc| <= 1/(πfΔ)).
//
// Footprint choice: the quad's derivative vectors span the parallelogram a·duv_dx + b·duv_dy,
// a, b ∈ [−½, ½], around uv; the box is its axis-aligned bounding rectangle,
//   Δu = |du/dx| + |du/dy|,  Δv = |dv/dx| + |dv/dy|,
// which is exact for axis-aligned footprints and never under-filters a rotated one.
//
// Everything is evaluated in double, with the phase f·u reduced modulo 1 first, so huge uv or
// frequencies stay accurate; non-finite uv read as 0, non-finite or negative footprint extents
// as their magnitude (infinite: the mean 0.5).
#pragma once

#include <glm/vec2.hpp>

namespace blursim::shaders {

// sin(x)/x, with its Taylor series near 0.
double sinc(double x);

// The unfiltered pattern at uv.
float pattern_value(glm::vec2 uv, float frequency);

// The footprint rectangle (Δu, Δv) of the derivative vectors, as described above.
glm::vec2 pattern_footprint(glm::vec2 duv_dx, glm::vec2 duv_dy);

// The exact average of pattern_value over [u ± Δu/2] × [v ± Δv/2], footprint = (Δu, Δv).
float pattern_box_filtered(glm::vec2 uv, glm::vec2 footprint, float frequency);

}  // namespace blursim::shaders
