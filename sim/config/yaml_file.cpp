#include "sim/config/yaml_file.hpp"

#include <fstream>
#include <sstream>

namespace blursim::config {

LocatedNode read_yaml_map(const std::filesystem::path& file, const char* what, ExitCode code) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw ConfigError(code, {name}, "",
                      std::string(what) +
                          " file not found (check the path; relative paths are "
                          "relative to the current folder or to the including file)");
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) throw ConfigError(code, {name}, "", "cannot read the file");
  const std::string content = text.str();
  if (content.find_first_not_of(" \t\r\n") == std::string::npos)
    throw ConfigError(code, {name}, "",
                      std::string("the ") + what + " file is empty; `blursim info` lists the keys");
  YAML::Node root;
  try {
    root = YAML::Load(content);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(code, {name, e.mark.line + 1, e.mark.column + 1}, "",
                      "YAML syntax error: " + e.msg);
  }
  LocatedNode out{root, location_of(root, name), std::filesystem::absolute(file).parent_path()};
  if (root.IsNull())  // only comments
    throw ConfigError(code, {name}, "",
                      std::string("the ") + what + " file has no keys; `blursim info` lists them");
  if (!root.IsMap())
    throw ConfigError(code, out.where, "",
                      "expected a map of keys at the top level, found " + describe_found(root));
  return out;
}

}  // namespace blursim::config
