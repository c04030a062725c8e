// A bounded little-endian cursor over one chunk payload. Every read is checked against the bytes
// that remain, and every array is checked before the caller allocates for it, so a damaged count
// gives an error instead of a huge allocation.
#pragma once

#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "traces/format/location.hpp"

namespace blursim::traces {

class PayloadReader {
 public:
  PayloadReader(std::span<const std::uint8_t> payload, Location where)
      : payload_(payload), where_(std::move(where)) {}

  std::uint64_t offset() const { return offset_; }
  std::uint64_t remaining() const { return payload_.size() - offset_; }
  Location& where() { return where_; }
  const Location& where() const { return where_; }

  template <typename T>
  T read(std::string_view field) {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    std::memcpy(&value, take(sizeof(T), field), sizeof(T));
    return value;
  }
  glm::vec3 read_vec3(std::string_view field) { return read<glm::vec3>(field); }
  glm::vec4 read_vec4(std::string_view field) { return read<glm::vec4>(field); }

  // A string: u32 length, bytes, zero padding to a multiple of 4.
  std::string read_string(std::string_view field);

  // Fails unless count elements of element_size bytes fit in what remains. count_offset is where
  // the count was read, for the message.
  void require_array(std::uint64_t count, std::uint64_t element_size, std::string_view count_field,
                     std::uint64_t count_offset) const;

  // Copies n bytes in bulk (n already checked by require_array or bounded by the caller).
  void read_bytes(void* destination, std::uint64_t n, std::string_view field) {
    if (n > 0) std::memcpy(destination, take(n, field), n);
  }

  // The end of the payload: bytes left over are an error unless the file is of a newer minor
  // version, whose additions at the end of a chunk an older reader ignores (FORMAT.md, Versions).
  void finish(bool tail_allowed) const;

 private:
  const std::uint8_t* take(std::uint64_t n, std::string_view field);

  std::span<const std::uint8_t> payload_;
  std::uint64_t offset_ = 0;
  Location where_;
};

}  // namespace blursim::traces
