// What the libFuzzer harnesses share: one private temporary folder per process (removed at exit),
// files written only there, inputs split into parts, and the one rule of every harness: a parser
// may reject an input only with blursim's own errors (a UserError such as ConfigError or
// InputError, or a TraceError such as ImportError). Any other exception escapes and libFuzzer
// reports it as a crash.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "models/common/errors.hpp"
#include "traces/format/trace_error.hpp"

namespace blursim::fuzz {

// The process's temporary folder, created on first use under $TMPDIR (or /tmp).
inline const std::filesystem::path& temp_dir() {
  static const std::filesystem::path dir = [] {
    std::string pattern = (std::filesystem::temp_directory_path() / "blursim-fuzz-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) std::abort();
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(temp_dir(), ec);
    });
    return std::filesystem::path(pattern);
  }();
  return dir;
}

// Writes `bytes` to temp_dir()/name and returns the path.
inline std::filesystem::path write_temp(std::string_view name,
                                        std::span<const std::uint8_t> bytes) {
  const std::filesystem::path file = temp_dir() / name;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  if (!out) std::abort();
  return file;
}

inline std::filesystem::path write_temp(std::string_view name, std::string_view text) {
  return write_temp(name,
                    std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

// Copies a file of the source tree into temp_dir() (for inputs that name other files).
inline void copy_to_temp(const std::filesystem::path& source, std::string_view name) {
  std::filesystem::copy_file(source, temp_dir() / name,
                             std::filesystem::copy_options::overwrite_existing);
}

// The input cut at NUL bytes: parts[0] is the file, the rest are its extra arguments.
inline std::vector<std::string> split_at_nul(const std::uint8_t* data, std::size_t size,
                                             std::size_t max_parts) {
  std::vector<std::string> parts(1);
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == 0 && parts.size() < max_parts) {
      parts.emplace_back();
    } else {
      parts.back().push_back(static_cast<char>(data[i]));
    }
  }
  return parts;
}

// Runs `parse`; blursim's own errors are clean rejections, anything else escapes.
template <class Fn>
void expect_clean(Fn&& parse) {
  try {
    parse();
  } catch (const UserError&) {
  } catch (const traces::TraceError&) {
  }
}

}  // namespace blursim::fuzz
