#include "sim/config/scalar_parse.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

namespace blursim::config {
namespace {

bool is_quoted(const YAML::Node& node) {
  return node.Tag() == "!";
}

[[noreturn]] void fail(const LocatedNode& v, const std::string& key_path, ExitCode code,
                       const std::string& expected) {
  throw ConfigError(code, v.where, key_path,
                    "expected " + expected + ", found " + describe_found(v.node));
}

std::string unit_suffix(const std::string& unit) {
  return unit.empty() || unit == "1" ? "" : " " + unit;
}

}  // namespace

SourceLocation location_of(const YAML::Node& node, const std::string& file) {
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return {file, 0, 0};
  return {file, mark.line + 1, mark.column + 1};
}

std::string describe_found(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Sequence:
      return "a list of " + std::to_string(node.size()) + (node.size() == 1 ? " item" : " items");
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Scalar:
      if (is_quoted(node)) return "the string \"" + node.Scalar() + "\"";
      return "`" + node.Scalar() + "`";
  }
  return "an unknown value";
}

bool parse_bool(const LocatedNode& v, const std::string& key_path, ExitCode code) {
  if (v.node.IsScalar() && !is_quoted(v.node)) {
    const std::string& s = v.node.Scalar();
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
  fail(v, key_path, code, "true or false");
}

std::int64_t parse_integer(const LocatedNode& v, const std::string& key_path, std::int64_t min,
                           std::int64_t max, const std::string& unit, ExitCode code) {
  const std::string expected =
      "an integer" +
      (min == std::numeric_limits<std::int64_t>::min() &&
               max == std::numeric_limits<std::int64_t>::max()
           ? std::string()
           : " in " + format_range(static_cast<double>(min), static_cast<double>(max))) +
      unit_suffix(unit);
  if (!v.node.IsScalar() || is_quoted(v.node)) fail(v, key_path, code, expected);
  const std::string& s = v.node.Scalar();
  std::int64_t value = 0;
  const char* begin = s.data() + (s.size() > 1 && s[0] == '+' ? 1 : 0);
  auto [end, ec] = std::from_chars(begin, s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size()) fail(v, key_path, code, expected);
  if (value < min || value > max) fail(v, key_path, code, expected);
  return value;
}

double parse_real(const LocatedNode& v, const std::string& key_path, double min, double max,
                  const std::string& unit, ExitCode code) {
  const std::string range = format_range(min, max);
  const std::string expected =
      "a finite number" + (range.empty() ? std::string() : " in " + range) + unit_suffix(unit);
  if (!v.node.IsScalar() || is_quoted(v.node)) fail(v, key_path, code, expected);
  const std::string& s = v.node.Scalar();
  double value = 0.0;
  const char* begin = s.data() + (s.size() > 1 && s[0] == '+' ? 1 : 0);
  auto [end, ec] = std::from_chars(begin, s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(value))
    fail(v, key_path, code, expected);
  if (value < min || value > max) fail(v, key_path, code, expected);
  return value;
}

std::string parse_text(const LocatedNode& v, const std::string& key_path, ExitCode code) {
  if (!v.node.IsScalar()) fail(v, key_path, code, "a string");
  return v.node.Scalar();
}

std::vector<double> parse_vector(const LocatedNode& v, const std::string& key_path,
                                 std::size_t size, const std::string& unit, ExitCode code) {
  const std::string expected = "a list of " + std::to_string(size) + " numbers" + unit_suffix(unit);
  if (!v.node.IsSequence() || v.node.size() != size) fail(v, key_path, code, expected);
  std::vector<double> out(size);
  const double inf = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < size; ++i) {
    LocatedNode item{v.node[i], location_of(v.node[i], v.where.file), v.base_dir};
    if (item.where.line == 0) item.where = v.where;
    out[i] = parse_real(item, key_path + "[" + std::to_string(i) + "]", -inf, inf, unit, code);
  }
  return out;
}

std::filesystem::path parse_path(const LocatedNode& v, const std::string& key_path, bool must_exist,
                                 ExitCode code) {
  if (!v.node.IsScalar() || v.node.Scalar().empty()) fail(v, key_path, code, "a file path");
  std::filesystem::path p(v.node.Scalar());
  if (p.is_relative()) p = v.base_dir / p;
  p = std::filesystem::absolute(p).lexically_normal();
  std::error_code ec;
  if (must_exist && !std::filesystem::is_regular_file(p, ec))
    throw ConfigError(code, v.where, key_path,
                      "file not found: " + p.string() +
                          " (relative paths are resolved against the folder of the file that "
                          "names them: " +
                          v.base_dir.string() + ")");
  return p;
}

std::string format_real(double v) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, ec == std::errc() ? end : buf);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string format_range(double min, double max) {
  const double big = 9.0e15;  // past this, a bound is "unbounded" for display
  const bool has_min = std::isfinite(min) && min > -big;
  const bool has_max = std::isfinite(max) && max < big;
  auto num = [](double x) {
    if (x == std::floor(x) && std::fabs(x) < 9.0e15)
      return std::to_string(static_cast<long long>(x));
    return format_real(x);
  };
  if (has_min && has_max) return "[" + num(min) + ", " + num(max) + "]";
  if (has_min) return ">= " + num(min);
  if (has_max) return "<= " + num(max);
  return "";
}

}  // namespace blursim::config
