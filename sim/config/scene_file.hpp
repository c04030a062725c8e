// Scene YAML files (traces/scenes/*.yaml): parsed and validated by a schema like every config
// (unknown keys are errors with file:line:column), then turned into the importer's plain
// SceneDescription. Errors in scene files are bad input data: exit code 3.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sim/config/schema.hpp"
#include "traces/import/scene_description.hpp"

namespace blursim::config {

const std::vector<KeyInfo>& scene_keys();

// Loads `file` (with `include:` and overrides "key.path=value", e.g. camera.width=320) into a
// description whose relative glTF paths are already absolute.
traces::SceneDescription load_scene(const std::filesystem::path& file,
                                    const std::vector<std::string>& overrides = {});

}  // namespace blursim::config
