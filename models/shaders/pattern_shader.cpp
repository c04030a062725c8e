// pattern = (unlit.rgb × p̄ × (ambient + light.color × max(0, n̂·l̂)), unlit.a), p̄ the box-filtered
// procedural pattern of pattern.hpp over the footprint of the uv derivatives (shader.hpp). The
// pattern is evaluated in double when shading (pattern.hpp), counted in the counting float.
#include <bit>
#include <cstdint>
#include <type_traits>

#include "models/shaders/shader_registry.hpp"

namespace blursim::shaders {
namespace {

// The box factors of the last footprint this thread filtered with, by the bits of its extents
// and frequency: a quad's four lanes share one footprint (shader.hpp, quad_derivatives), so a
// quad finds its two sincs once instead of four times (the same doubles either way).
struct BoxFactors {
  std::uint32_t du = 0, dv = 0, frequency = 0;
  double u = 0.0, v = 0.0;
  bool valid = false;
};

float filtered_pattern(const LaneInputs<float>& in) {
  thread_local BoxFactors last;
  const glm::vec2 footprint = math::pattern_footprint(in.duv_dx, in.duv_dy);
  const auto du = std::bit_cast<std::uint32_t>(footprint.x);
  const auto dv = std::bit_cast<std::uint32_t>(footprint.y);
  const auto fbits = std::bit_cast<std::uint32_t>(in.pattern_frequency);
  const double f = math::finite_or_zero(double(in.pattern_frequency));
  if (!last.valid || du != last.du || dv != last.dv || fbits != last.frequency) {
    last = {du,
            dv,
            fbits,
            math::box_factor(double(footprint.x), f),
            math::box_factor(double(footprint.y), f),
            true};
  }
  return math::pattern_with_box_factors(in.uv, f, last.u, last.v);
}

template <class T>
math::Vec4<T> pattern_program(const LaneInputs<T>& in) {
  T p;
  if constexpr (std::is_same_v<T, float>) {
    p = filtered_pattern(in);
  } else {  // the counting float: the operations of every lane's whole filter
    p = math::pattern_box_filtered<T>(in.uv, math::pattern_footprint(in.duv_dx, in.duv_dy),
                                      in.pattern_frequency);
  }
  const math::Vec3<T> irradiance =
      math::lambert_irradiance(in.normal, in.light_direction, in.light_color, in.ambient);
  return {math::Vec3<T>(in.unlit) * p * irradiance, in.unlit.a};
}

BLURSIM_REGISTER_SHADER("pattern", 2, pattern_program);

}  // namespace
}  // namespace blursim::shaders
