#include "traces/format/location.hpp"

#include "traces/format/format_spec.hpp"
#include "traces/format/trace_error.hpp"

namespace blursim::traces {

std::string describe(const Location& where) {
  std::string text = where.file + ":";
  if (where.chunk) {
    text += " chunk " + spec::fourcc_name(where.chunk->type) + " #" +
            std::to_string(where.chunk->index) + " at file offset " +
            std::to_string(where.chunk->header_offset);
    if (!where.object.empty()) text += " (" + where.object + ")";
  } else if (!where.object.empty()) {
    text += " " + where.object;
  }
  return text;
}

void fail(const Location& where, std::optional<std::uint64_t> payload_offset,
          std::string_view field, std::string_view problem, std::string_view fix) {
  std::string text = describe(where);
  if (where.chunk && payload_offset) {
    if (where.chunk->compressed) {
      text += ", byte " + std::to_string(*payload_offset) + " of the decompressed payload";
    } else {
      text += ", payload byte " + std::to_string(*payload_offset) + " (file offset " +
              std::to_string(where.chunk->payload_offset + *payload_offset) + ")";
    }
  }
  text += ": ";
  if (!field.empty()) text += "field '" + std::string(field) + "': ";
  text += problem;
  if (!fix.empty()) text += "; to fix: " + std::string(fix);
  throw TraceError(text);
}

void fail_in_file(std::string_view file, std::uint64_t file_offset, std::string_view what,
                  std::string_view problem, std::string_view fix) {
  std::string text = std::string(file) + ": file offset " + std::to_string(file_offset) + ", " +
                     std::string(what) + ": " + std::string(problem);
  if (!fix.empty()) text += "; to fix: " + std::string(fix);
  throw TraceError(text);
}

}  // namespace blursim::traces
