// A scene description to a one-frame trace: every instance posed at shutter open and close
// (glTF animation, skins and morphs, plus the instance's own velocities), seen through the camera
// at both times, projected to clip space; materials and textures gathered into the frame; the
// effects flags set as MODEL.md §1 and §10 define them.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "traces/format/trace.hpp"
#include "traces/import/scene_description.hpp"

namespace blursim::traces {

// Relative tolerance of the motion flag: a vertex moves iff |p¹ − p⁰|∞ exceeds this times
// max(|p⁰|∞, |p¹|∞). Far above float rounding of one transform chain, far below a visible motion.
inline constexpr float motion_tolerance = 1e-5f;

// glTF paths in the description are relative to base_dir (the scene file's folder). Throws
// ImportError for an invalid description or an unreadable / unsupported model. `warnings`, when
// not null, receives one line per description key that has no effect ("file:line:column: ...":
// a base_color for a glTF model whose every primitive has its own material, without
// override_gltf).
Trace build_trace(const SceneDescription& scene, const std::filesystem::path& base_dir,
                  std::vector<std::string>* warnings = nullptr);

}  // namespace blursim::traces
