#include "traces/import/gltf_pose.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "traces/import/gltf_accessor.hpp"
#include "traces/import/import_error.hpp"

namespace blursim::traces::gltf {
namespace {

std::string node_name(const tinygltf::Model& model, const std::string& file, std::size_t node) {
  std::string s = file + ": node " + std::to_string(node);
  if (!model.nodes[node].name.empty()) s += " '" + model.nodes[node].name + "'";
  return s;
}

glm::quat to_quat(glm::vec4 xyzw) {
  return glm::quat(xyzw.w, xyzw.x, xyzw.y, xyzw.z);
}

// A node given by `matrix` is split into T·R·S so animation channels can replace parts of it
// (glTF forbids animating such nodes, but a file that does it still gets a sensible pose).
void decompose(const glm::mat4& m, glm::vec3& t, glm::vec4& r, glm::vec3& s) {
  t = glm::vec3(m[3]);
  glm::mat3 basis(m);
  s = glm::vec3(glm::length(basis[0]), glm::length(basis[1]), glm::length(basis[2]));
  if (glm::determinant(basis) < 0.0f) s.x = -s.x;  // a mirror: put it on one axis
  for (int c = 0; c < 3; ++c) {
    if (s[c] != 0.0f) basis[c] /= s[c];
  }
  const glm::quat q = glm::normalize(glm::quat_cast(basis));
  r = glm::vec4(q.x, q.y, q.z, q.w);
}

Interpolation interpolation_of(const std::string& name, const std::string& where) {
  if (name == "LINEAR" || name.empty()) return Interpolation::linear;
  if (name == "STEP") return Interpolation::step;
  if (name == "CUBICSPLINE") return Interpolation::cubic_spline;
  throw ImportError(where + ": unknown interpolation '" + name +
                    "' (LINEAR, STEP and CUBICSPLINE are defined)");
}

std::vector<const tinygltf::Animation*> select_animations(const tinygltf::Model& model,
                                                          const std::string& file,
                                                          const AnimationSelection& selection) {
  std::vector<const tinygltf::Animation*> selected;
  switch (selection.kind) {
    case AnimationSelection::Kind::none:
      break;
    case AnimationSelection::Kind::index:
      if (selection.index >= model.animations.size()) {
        throw ImportError(file + ": animation " + std::to_string(selection.index) +
                          " does not exist (the file has " +
                          std::to_string(model.animations.size()) + " animations)");
      }
      selected.push_back(&model.animations[selection.index]);
      break;
    case AnimationSelection::Kind::name: {
      std::string names;
      for (const auto& animation : model.animations) {
        if (animation.name == selection.name) {
          selected.push_back(&animation);
          break;
        }
        names += (names.empty() ? "'" : ", '") + animation.name + "'";
      }
      if (selected.empty()) {
        throw ImportError(file + ": no animation is named '" + selection.name + "' (it has " +
                          (names.empty() ? std::string("none") : names) + ")");
      }
      break;
    }
    case AnimationSelection::Kind::all:
      for (const auto& animation : model.animations) selected.push_back(&animation);
      break;
  }
  return selected;
}

}  // namespace

Rig::Rig(const tinygltf::Model& model, const std::string& file,
         const AnimationSelection& animation) {
  const std::size_t n = model.nodes.size();
  rest_.resize(n);
  parents_.assign(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const tinygltf::Node& node = model.nodes[i];
    Local& local = rest_[i];
    const auto check_size = [&](const std::vector<double>& v, std::size_t size, const char* what) {
      if (!v.empty() && v.size() != size) {
        throw ImportError(node_name(model, file, i) + ": `" + what + "` has " +
                          std::to_string(v.size()) + " numbers, expected " + std::to_string(size));
      }
    };
    check_size(node.translation, 3, "translation");
    check_size(node.rotation, 4, "rotation");
    check_size(node.scale, 3, "scale");
    check_size(node.matrix, 16, "matrix");
    if (node.matrix.size() == 16) {
      glm::mat4 m;
      for (int k = 0; k < 16; ++k) glm::value_ptr(m)[k] = static_cast<float>(node.matrix[k]);
      decompose(m, local.translation, local.rotation, local.scale);
      local.use_matrix = true;
      local.matrix = m;
    } else {
      for (int k = 0; k < 3 && !node.translation.empty(); ++k)
        local.translation[k] = static_cast<float>(node.translation[k]);
      for (int k = 0; k < 4 && !node.rotation.empty(); ++k)
        local.rotation[k] = static_cast<float>(node.rotation[k]);
      for (int k = 0; k < 3 && !node.scale.empty(); ++k)
        local.scale[k] = static_cast<float>(node.scale[k]);
    }
    // morph weights: the node's own, else the mesh's defaults (§3.7.2.2)
    const std::vector<double>* weights = &node.weights;
    if (weights->empty() && node.mesh >= 0 &&
        static_cast<std::size_t>(node.mesh) < model.meshes.size()) {
      weights = &model.meshes[static_cast<std::size_t>(node.mesh)].weights;
    }
    for (double w : *weights) local.weights.push_back(static_cast<float>(w));

    for (int child : node.children) {
      if (child < 0 || static_cast<std::size_t>(child) >= n) {
        throw ImportError(node_name(model, file, i) + ": child " + std::to_string(child) +
                          " does not exist");
      }
      if (parents_[static_cast<std::size_t>(child)] != -1) {
        throw ImportError(node_name(model, file, static_cast<std::size_t>(child)) +
                          " is a child of both node " +
                          std::to_string(parents_[static_cast<std::size_t>(child)]) + " and node " +
                          std::to_string(i) + " (glTF node trees are strict)");
      }
      parents_[static_cast<std::size_t>(child)] = static_cast<int>(i);
    }
  }
  // parents before children: breadth-first from the roots; a node never reached is on a cycle
  for (std::size_t i = 0; i < n; ++i) {
    if (parents_[i] == -1) order_.push_back(static_cast<int>(i));
  }
  for (std::size_t k = 0; k < order_.size(); ++k) {
    for (int child : model.nodes[static_cast<std::size_t>(order_[k])].children)
      order_.push_back(child);
  }
  if (order_.size() != n) {
    throw ImportError(file + ": the node hierarchy has a cycle (" +
                      std::to_string(n - order_.size()) + " nodes are not under any root)");
  }

  for (const tinygltf::Animation* a : select_animations(model, file, animation)) {
    const std::string animation_name = file + ": animation " +
                                       std::to_string(a - model.animations.data()) +
                                       (a->name.empty() ? "" : " '" + a->name + "'");
    for (std::size_t c = 0; c < a->channels.size(); ++c) {
      const tinygltf::AnimationChannel& channel = a->channels[c];
      const std::string where = animation_name + " channel " + std::to_string(c);
      ChannelTrack t;
      if (channel.target_path == "translation")
        t.path = ChannelPath::translation;
      else if (channel.target_path == "rotation")
        t.path = ChannelPath::rotation;
      else if (channel.target_path == "scale")
        t.path = ChannelPath::scale;
      else if (channel.target_path == "weights")
        t.path = ChannelPath::weights;
      else
        continue;  // a path from an extension (e.g. KHR_animation_pointer): not ours to drive
      if (channel.target_node < 0 || static_cast<std::size_t>(channel.target_node) >= n) {
        continue;  // no node: the spec allows an extension to define the target
      }
      if (channel.sampler < 0 || static_cast<std::size_t>(channel.sampler) >= a->samplers.size()) {
        throw ImportError(where + ": sampler " + std::to_string(channel.sampler) +
                          " does not exist");
      }
      const tinygltf::AnimationSampler& sampler =
          a->samplers[static_cast<std::size_t>(channel.sampler)];
      const std::string sampler_where = where + " sampler " + std::to_string(channel.sampler);
      t.node = channel.target_node;
      t.track.interpolation = interpolation_of(sampler.interpolation, sampler_where);
      t.track.rotation = t.path == ChannelPath::rotation;
      t.track.times =
          read_floats(model, sampler.input, {TINYGLTF_TYPE_SCALAR}, sampler_where + " input")
              .values;
      const int output_type = t.path == ChannelPath::rotation  ? TINYGLTF_TYPE_VEC4
                              : t.path == ChannelPath::weights ? TINYGLTF_TYPE_SCALAR
                                                               : TINYGLTF_TYPE_VEC3;
      t.track.values =
          read_floats(model, sampler.output, {output_type}, sampler_where + " output").values;
      if (t.path == ChannelPath::weights) {
        // one scalar per morph target per keyframe (× 3 for CUBICSPLINE tangents)
        const std::size_t per_key =
            t.track.times.size() * (t.track.interpolation == Interpolation::cubic_spline ? 3 : 1);
        t.track.width = per_key == 0 ? 0 : t.track.values.size() / per_key;
      } else {
        t.track.width = static_cast<std::size_t>(type_components(output_type));
      }
      const std::string problem = keyframe_track_error(t.track);
      // An error path, taken at most once: the temporaries do not matter.
      // NOLINTNEXTLINE(performance-inefficient-string-concatenation)
      if (!problem.empty()) throw ImportError(sampler_where + ": " + problem);
      tracks_.push_back(std::move(t));
    }
  }
}

Rig::Pose Rig::pose_at(float time) const {
  std::vector<Local> local = rest_;
  for (const ChannelTrack& t : tracks_) {
    const std::vector<float> v = sample(t.track, time);
    Local& l = local[static_cast<std::size_t>(t.node)];
    if (t.path != ChannelPath::weights) l.use_matrix = false;
    switch (t.path) {
      case ChannelPath::translation:
        l.translation = {v[0], v[1], v[2]};
        break;
      case ChannelPath::rotation:
        l.rotation = {v[0], v[1], v[2], v[3]};
        break;
      case ChannelPath::scale:
        l.scale = {v[0], v[1], v[2]};
        break;
      case ChannelPath::weights:
        l.weights = v;
        break;
    }
  }
  Pose pose;
  pose.global.resize(local.size());
  pose.weights.resize(local.size());
  for (int node : order_) {
    const auto i = static_cast<std::size_t>(node);
    const Local& l = local[i];
    glm::mat4 m = l.matrix;
    if (!l.use_matrix) {
      glm::quat q = to_quat(l.rotation);
      const float length = glm::length(q);
      q = length > 0.0f ? q / length : glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
      m = glm::translate(glm::mat4(1.0f), l.translation) * glm::mat4_cast(q) *
          glm::scale(glm::mat4(1.0f), l.scale);
    }
    pose.global[i] = parents_[i] < 0 ? m : pose.global[static_cast<std::size_t>(parents_[i])] * m;
    pose.weights[i] = l.weights;
  }
  return pose;
}

}  // namespace blursim::traces::gltf
