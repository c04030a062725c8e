// The node hierarchy of a glTF model posed at one time on the animation clock: the selected
// animations' translation / rotation / scale / weights channels applied over the rest pose, and
// every node's global transform (glTF 2.0 §3.5, §3.11).
#pragma once

#include <string>
#include <vector>

#include <tiny_gltf.h>
#include <glm/mat4x4.hpp>

#include "traces/import/keyframes.hpp"
#include "traces/import/scene_description.hpp"

namespace blursim::traces::gltf {

enum class ChannelPath { translation, rotation, scale, weights };

struct ChannelTrack {
  int node = 0;
  ChannelPath path = ChannelPath::translation;
  KeyframeTrack track;
};

// The hierarchy and the selected animation's tracks, read and checked once.
class Rig {
 public:
  // Throws ImportError for a broken hierarchy (a node with two parents, a cycle, a child index
  // out of range, a TRS / matrix of the wrong length) or a broken animation channel.
  Rig(const tinygltf::Model& model, const std::string& file, const AnimationSelection& animation);

  struct Pose {
    std::vector<glm::mat4> global;            // per node: parent chain · local
    std::vector<std::vector<float>> weights;  // per node: morph weights (empty = none)
  };
  Pose pose_at(float time) const;

  const std::vector<int>& parents() const { return parents_; }  // −1 for a root

 private:
  struct Local {
    glm::vec3 translation{0.0f};
    glm::vec4 rotation{0.0f, 0.0f, 0.0f, 1.0f};  // (x, y, z, w)
    glm::vec3 scale{1.0f};
    bool use_matrix = false;  // a node given by `matrix` and not animated: used as is (shear too)
    glm::mat4 matrix{1.0f};
    std::vector<float> weights;
  };
  std::vector<Local> rest_;
  std::vector<int> parents_;
  std::vector<int> order_;  // parents before children
  std::vector<ChannelTrack> tracks_;
};

}  // namespace blursim::traces::gltf
