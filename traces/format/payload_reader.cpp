#include "traces/format/payload_reader.hpp"

#include "traces/format/format_spec.hpp"

namespace blursim::traces {

const std::uint8_t* PayloadReader::take(std::uint64_t n, std::string_view field) {
  if (n > remaining()) {
    fail(where_, offset_, field,
         "needs " + std::to_string(n) + " bytes but the payload ends after " +
             std::to_string(remaining()) + " more (payload is " + std::to_string(payload_.size()) +
             " bytes)",
         "the chunk was written by a broken writer; rebuild the trace with `blursim trace build`");
  }
  const std::uint8_t* at = payload_.data() + offset_;
  offset_ += n;
  return at;
}

std::string PayloadReader::read_string(std::string_view field) {
  const std::uint64_t length_offset = offset_;
  const auto length = read<std::uint32_t>(field);
  const std::uint64_t stored = spec::padded4(length);
  require_array(stored, 1, field, length_offset);
  const std::uint64_t text_offset = offset_;
  const std::uint8_t* bytes = take(stored, field);
  for (std::uint64_t i = length; i < stored; ++i) {
    if (bytes[i] != 0) {
      fail(where_, text_offset + i, field, "string padding byte is not zero",
           "the chunk is damaged; rebuild the trace");
    }
  }
  return std::string(reinterpret_cast<const char*>(bytes), length);
}

void PayloadReader::require_array(std::uint64_t count, std::uint64_t element_size,
                                  std::string_view count_field, std::uint64_t count_offset) const {
  // count × element_size may overflow; compare by division instead.
  if (element_size != 0 && count > remaining() / element_size) {
    fail(where_, count_offset, count_field,
         "count " + std::to_string(count) + " needs " + std::to_string(element_size) +
             " bytes each but only " + std::to_string(remaining()) + " bytes remain in the payload",
         "the count is damaged or the writer is broken; rebuild the trace");
  }
}

void PayloadReader::finish(bool tail_allowed) const {
  if (remaining() != 0 && !tail_allowed) {
    fail(where_, offset_, "",
         std::to_string(remaining()) + " unexpected bytes after the last field of the chunk",
         "the chunk is damaged or was written by a broken writer; rebuild the trace");
  }
}

}  // namespace blursim::traces
