// The camera maths of the trace builder: right-handed view matrices (the camera looks down −z),
// the perspective clip matrix with w = view depth, and the thin-lens aperture radius.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "traces/import/scene_description.hpp"

namespace blursim::traces {

// P00 = 1/(aspect·tan(fov/2)), P11 = 1/tan(fov/2) (MODEL.md §1).
struct Projection {
  float proj_x = 1.0f;
  float proj_y = 1.0f;
  float near = 0.1f;
};
Projection perspective(float vertical_fov_radians, float aspect, float near);

// Clip = C · view: x_c = P00·x, y_c = P11·y, w_c = −z (the view depth d) and z_c = d − near, so
// the depth z/w = 1 − near/d rises from 0 at the near plane towards 1 at infinity (no far plane:
// the trace keeps every triangle in front of the camera).
glm::mat4 clip_matrix(const Projection& projection);

// World to view for a camera at `position` looking at `target`; throws ImportError if they
// coincide or `up` is parallel to the view direction.
glm::mat4 look_at(glm::vec3 position, glm::vec3 target, glm::vec3 up);

// World to view for a camera whose world transform is `camera_world` (a glTF camera node): its
// inverse with any scale removed, since a camera's view must be rigid.
glm::mat4 view_from_camera_world(const glm::mat4& camera_world);

// aperture_radius if > 0, else focal_length / (2·f_number) if both > 0, else 0 (a pinhole).
float lens_radius(const LensDescription& lens);

}  // namespace blursim::traces
