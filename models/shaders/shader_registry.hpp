// The shader programs register themselves by name (one file each: unlit_shader.cpp,
// lambert_shader.cpp, pattern_shader.cpp), the names being traces::shader_kind_names: a trace
// selects a program by its ShaderKind, so a new program is one new file, its kind in the trace
// format (traces/FORMAT.md) and its name in that table.
#pragma once

#include <glm/vec4.hpp>

#include "models/common/registry.hpp"
#include "models/shaders/shader.hpp"

namespace blursim::shaders {

// One lane's linear RGBA from its inputs; `unlit` is shade_unlit(in, ctx), which every program
// starts from.
using ShaderProgram = glm::vec4 (*)(const ShadeInput& in, const ShadeContext& ctx,
                                    const glm::vec4& unlit);
using ShaderRegistry = Registry<ShaderProgram>;

// The registered program of a kind, looked up once per kind; an InternalError if a kind of the
// trace format has no registered program.
ShaderProgram shader_program(traces::ShaderKind kind);

}  // namespace blursim::shaders
