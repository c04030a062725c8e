#include "models/geometry/triangle5d.hpp"

namespace blursim::geometry {

Triangle5D make_triangle(const glm::vec4& a0, const glm::vec4& b0, const glm::vec4& c0,
                         const glm::vec4& a1, const glm::vec4& b1, const glm::vec4& c1,
                         const LensShear& lens, const EffectSwitches& effects, float t_ref) {
  Triangle5D tri;
  tri.open = {a0, b0, c0};
  tri.close = {a1, b1, c1};
  tri.lens = effects.defocus ? lens : LensShear{0.0f, 0.0f, lens.focus};
  const bool differs = a0 != a1 || b0 != b1 || c0 != c1;
  tri.moves = effects.motion && (differs || effects.force_general);
  tri.defocused = effects.defocus && (tri.lens.active() || effects.force_general);
  tri.t_fixed = t_ref;
  return tri;
}

}  // namespace blursim::geometry
