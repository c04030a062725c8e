// Loading a config file with `include:` of base files and `--set key.path=value` overrides, all
// validated by the same schema.
//
// `include: base.yaml` (or a list of files) loads those first, in order; the including file's keys
// then replace theirs key by key (a list value replaces the whole list). Relative paths are
// relative to the file that names them. Cycles are errors.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "sim/config/schema.hpp"
#include "sim/config/yaml_file.hpp"

namespace blursim::config {

// Splits "key.path=value" and parses the value as YAML. Throws UsageError when malformed.
std::pair<std::string, LocatedNode> parse_override(const std::string& assignment);

// The files named by `include:` in `map` (removed from the map's view by the caller), resolved.
std::vector<std::pair<std::filesystem::path, SourceLocation>> included_files(const LocatedNode& map,
                                                                             ExitCode code);

// A copy of `map` without its top-level `include` key.
LocatedNode without_include(const LocatedNode& map);

template <class Root>
void collect_file(const Schema<Root>& schema, const std::filesystem::path& file, const char* what,
                  ExitCode code, std::vector<std::filesystem::path>& stack, FlatValues& out) {
  const auto canonical = std::filesystem::weakly_canonical(std::filesystem::absolute(file));
  for (const auto& f : stack)
    if (f == canonical) {
      std::string chain;
      for (const auto& g : stack) chain += g.string() + " -> ";
      throw ConfigError(code, {file.string()}, "include",
                        "include cycle: " + chain + canonical.string());
    }
  const LocatedNode map = read_yaml_map(file, what, code);
  stack.push_back(canonical);
  for (const auto& [base, where] : included_files(map, code)) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(base, ec))
      throw ConfigError(code, where, "include", "included file not found: " + base.string());
    collect_file(schema, base, what, code, stack, out);
  }
  stack.pop_back();
  schema.flatten(without_include(map), "", "", out, code);
}

// Loads `file` (with includes), applies `overrides` ("key.path=value"), validates, and returns
// the typed result; `given`, when not null, receives every key the files and overrides gave,
// with where (sim/config/ineffective_keys.hpp warns about those that do nothing).
template <class Root>
Root load_config(const Schema<Root>& schema, const std::filesystem::path& file,
                 const std::vector<std::string>& overrides, const char* what, ExitCode code,
                 FlatValues* given = nullptr) {
  FlatValues flat;
  std::vector<std::filesystem::path> stack;
  collect_file(schema, file, what, code, stack, flat);
  for (const auto& assignment : overrides) {
    auto [key, value] = parse_override(assignment);
    if (!schema.find(key)) {
      std::string msg =
          schema.is_group(key) ? "is a group of keys, not a key" : std::string("unknown key");
      if (auto near = closest_key(key, schema.key_paths()))
        msg += "; did you mean `" + *near + "`?";
      throw ConfigError(ExitCode::usage, value.where, key,
                        msg + " (`blursim info` lists every key)");
    }
    flat[key] = value;
  }
  Root root = schema.resolve(flat, {file.string()}, "", code);
  if (given) *given = std::move(flat);
  return root;
}

}  // namespace blursim::config
