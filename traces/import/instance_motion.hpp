// An instance's object-to-world transform at a time Δt after shutter open: its pose plus the
// rigid motion from its linear and angular velocity (scene_description.hpp).
#pragma once

#include <glm/mat4x4.hpp>

#include "traces/import/scene_description.hpp"

namespace blursim::traces {

// R of the instance's Rotation: the quaternion if given, else Rz·Ry·Rx of the Euler degrees.
glm::mat4 rotation_matrix(const Rotation& rotation);

// T(translation + v·Δt) · Rot(axis, ω·Δt) · R · S.
glm::mat4 instance_transform(const InstanceDescription& instance, float dt);

}  // namespace blursim::traces
