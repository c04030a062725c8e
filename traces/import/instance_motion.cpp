#include "traces/import/instance_motion.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/trigonometric.hpp>

namespace blursim::traces {

glm::mat4 rotation_matrix(const Rotation& rotation) {
  if (rotation.quaternion) {
    const glm::vec4 q = *rotation.quaternion;
    const float length = glm::length(q);
    if (length > 0.0f) return glm::mat4_cast(glm::quat(q.w, q.x, q.y, q.z) * (1.0f / length));
    return glm::mat4(1.0f);
  }
  const glm::vec3 r = glm::radians(rotation.euler_degrees);
  const glm::mat4 identity(1.0f);
  return glm::rotate(identity, r.z, {0.0f, 0.0f, 1.0f}) *
         glm::rotate(identity, r.y, {0.0f, 1.0f, 0.0f}) *
         glm::rotate(identity, r.x, {1.0f, 0.0f, 0.0f});
}

glm::mat4 instance_transform(const InstanceDescription& instance, float dt) {
  const Transform& pose = instance.transform;
  const glm::mat4 identity(1.0f);
  glm::mat4 spin(1.0f);
  const float angle = glm::radians(instance.angular_velocity_degrees * dt);
  const float axis_length = glm::length(instance.angular_velocity_axis);
  if (angle != 0.0f && axis_length > 0.0f) {
    spin = glm::rotate(identity, angle, instance.angular_velocity_axis / axis_length);
  }
  return glm::translate(identity, pose.translation + instance.linear_velocity * dt) * spin *
         rotation_matrix(pose.rotation) * glm::scale(identity, pose.scale);
}

}  // namespace blursim::traces
