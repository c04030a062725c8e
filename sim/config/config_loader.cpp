#include "sim/config/config_loader.hpp"

namespace blursim::config {

std::pair<std::string, LocatedNode> parse_override(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw UsageError("--set `" + assignment +
                     "`: expected key.path=value, e.g. --set cache.capacity_quads=64");
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  const SourceLocation where{"--set " + assignment};
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(ExitCode::usage, where, key, "the value is not valid YAML: " + e.msg);
  }
  if (text.empty()) node = YAML::Node(YAML::NodeType::Null);
  return {key, LocatedNode{node, where, std::filesystem::current_path()}};
}

std::vector<std::pair<std::filesystem::path, SourceLocation>> included_files(const LocatedNode& map,
                                                                             ExitCode code) {
  std::vector<std::pair<std::filesystem::path, SourceLocation>> out;
  const YAML::Node inc = map.node["include"];
  if (!inc) return out;
  const SourceLocation where = location_of(inc, map.where.file);
  auto add = [&](const YAML::Node& item) {
    const SourceLocation w = location_of(item, map.where.file);
    if (!item.IsScalar() || item.Scalar().empty())
      throw ConfigError(
          code, w, "include",
          "expected a file path or a list of file paths, found " + describe_found(item));
    std::filesystem::path p(item.Scalar());
    if (p.is_relative()) p = map.base_dir / p;
    out.emplace_back(p.lexically_normal(), w);
  };
  if (inc.IsSequence()) {
    for (const auto& item : inc) add(item);
  } else if (inc.IsScalar()) {
    add(inc);
  } else {
    throw ConfigError(code, where, "include",
                      "expected a file path or a list of file paths, found " + describe_found(inc));
  }
  return out;
}

LocatedNode without_include(const LocatedNode& map) {
  LocatedNode copy{YAML::Node(YAML::NodeType::Map), map.where, map.base_dir};
  for (auto it = map.node.begin(); it != map.node.end(); ++it)
    if (!(it->first.IsScalar() && it->first.Scalar() == "include"))
      copy.node[it->first] = it->second;
  return copy;
}

}  // namespace blursim::config
