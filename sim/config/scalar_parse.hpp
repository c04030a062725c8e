// Strict conversions of YAML values to typed values, with errors that say what was expected and
// what was found. Shared by every schema (run configs, scene files, sweep files).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "sim/config/config_error.hpp"

namespace blursim::config {

// A YAML value with where it was read and the folder that relative paths in it refer to.
struct LocatedNode {
  YAML::Node node;
  SourceLocation where;
  std::filesystem::path base_dir;
};

// The position of a node in its file (1-based), or just the file when yaml-cpp has none.
SourceLocation location_of(const YAML::Node& node, const std::string& file);

// "the integer `12`", "a map", "a list of 2 items", "nothing", "the string \"12\"" ...
std::string describe_found(const YAML::Node& node);

// Each throws ConfigError(code, where, key_path, "expected ..., found ...").
bool parse_bool(const LocatedNode& v, const std::string& key_path, ExitCode code);
std::int64_t parse_integer(const LocatedNode& v, const std::string& key_path, std::int64_t min,
                           std::int64_t max, const std::string& unit, ExitCode code);
double parse_real(const LocatedNode& v, const std::string& key_path, double min, double max,
                  const std::string& unit, ExitCode code);
std::string parse_text(const LocatedNode& v, const std::string& key_path, ExitCode code);
// A list of exactly `size` finite numbers, e.g. [x, y, z].
std::vector<double> parse_vector(const LocatedNode& v, const std::string& key_path,
                                 std::size_t size, const std::string& unit, ExitCode code);
// Relative paths resolve against v.base_dir; the result is absolute and lexically normal.
std::filesystem::path parse_path(const LocatedNode& v, const std::string& key_path, bool must_exist,
                                 ExitCode code);

// Shortest text that reads back as the same double, always with a '.' or an exponent so it reads
// back as a real ("1.0", "0.1", "1e+300").
std::string format_real(double v);
std::string format_range(double min, double max);  // "[1, 1048576]", "≥ 0", "" when unbounded

}  // namespace blursim::config
