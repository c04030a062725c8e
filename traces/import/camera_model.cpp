#include "traces/import/camera_model.hpp"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include "traces/import/import_error.hpp"

namespace blursim::traces {

Projection perspective(float vertical_fov_radians, float aspect, float near) {
  const float tan_half = std::tan(0.5f * vertical_fov_radians);
  return {1.0f / (aspect * tan_half), 1.0f / tan_half, near};
}

glm::mat4 clip_matrix(const Projection& projection) {
  glm::mat4 c(0.0f);  // glm is column-major: c[column][row]
  c[0][0] = projection.proj_x;
  c[1][1] = projection.proj_y;
  c[2][2] = -1.0f;  // z_c = −z_v − near
  c[3][2] = -projection.near;
  c[2][3] = -1.0f;  // w_c = −z_v
  return c;
}

glm::mat4 look_at(glm::vec3 position, glm::vec3 target, glm::vec3 up) {
  const glm::vec3 forward = target - position;
  const float distance = glm::length(forward);
  if (!(distance > 0.0f)) {
    throw ImportError("camera: position and target coincide; the view direction is undefined");
  }
  const glm::vec3 side = glm::cross(forward / distance, up);
  if (!(glm::length(side) > 1e-6f * glm::length(up))) {
    throw ImportError("camera: the up vector is zero or parallel to the view direction");
  }
  return glm::lookAtRH(position, target, up);
}

glm::mat4 view_from_camera_world(const glm::mat4& camera_world) {
  glm::mat4 rigid(1.0f);
  for (int c = 0; c < 3; ++c) {
    const glm::vec3 axis(camera_world[c]);
    const float length = glm::length(axis);
    if (!(length > 0.0f)) throw ImportError("glTF camera: its node transform is singular");
    rigid[c] = glm::vec4(axis / length, 0.0f);
  }
  rigid[3] = camera_world[3];
  return glm::inverse(rigid);
}

float lens_radius(const LensDescription& lens) {
  if (lens.aperture_radius > 0.0f) return lens.aperture_radius;
  if (lens.focal_length > 0.0f && lens.f_number > 0.0f) {
    return lens.focal_length / (2.0f * lens.f_number);
  }
  return 0.0f;
}

}  // namespace blursim::traces
