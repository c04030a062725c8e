// The rules a trace must satisfy (traces/FORMAT.md, "Validation on load"). The reader applies the
// per-object checks as each chunk is decoded, with that chunk's Location, so a message cites the
// chunk and the byte offset of the bad field; validate() checks a whole trace in memory (the
// writer calls it, so it never writes a file the reader would reject).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "traces/format/location.hpp"
#include "traces/format/trace.hpp"

namespace blursim::traces {

// Throws TraceError naming `name` (a file, or "<memory>") and the field path on the first problem.
void validate(const Trace& trace, std::string_view name = "<memory>");

// Per-object checks; the payload offsets in their messages follow the chunk layouts.
void validate_frame_count(std::size_t frame_count, const Location& where);
void validate_frame_parameters(const Frame& frame, const Location& where);
void validate_texture(const Texture& texture, const Location& where);
void validate_materials(const std::vector<Material>& materials, std::size_t texture_count,
                        const Location& where);
void validate_draw(const Draw& draw, std::size_t material_count, const Location& where);

// "frame 0, draw 2 'wheel'": how messages name an object.
std::string object_name(std::size_t frame, std::string_view kind, std::size_t index,
                        std::string_view name);

}  // namespace blursim::traces
