#include "sim/cli/run_variants.hpp"

#include <nlohmann/json.hpp>

#include <fstream>

#include "models/common/errors.hpp"

namespace blursim::cli {

std::vector<VariantSpec> read_variant_specs(const std::filesystem::path& file) {
  const std::string where = "--variants " + file.string();
  constexpr const char* kShape =
      R"(; it must be a JSON list of {"out": "DIR", "set": ["key=value", ...]})";
  std::ifstream in(file);
  if (!in) throw UsageError(where + ": cannot read the file");
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw UsageError(where + ": not JSON (" + e.what() + ")" + kShape);
  }
  if (!doc.is_array()) throw UsageError(where + ": not a list" + kShape);
  std::vector<VariantSpec> specs;
  for (std::size_t i = 0; i < doc.size(); ++i) {
    const nlohmann::json& entry = doc[i];
    const std::string at = where + ": entry " + std::to_string(i);
    if (!entry.is_object() || !entry.contains("out") || !entry["out"].is_string() ||
        entry["out"].get<std::string>().empty())
      throw UsageError(at + " has no \"out\" folder" + kShape);
    VariantSpec spec{entry["out"].get<std::string>(), {}};
    for (const auto& [key, value] : entry.items())
      if (key != "out" && key != "set") {
        std::string message = at + " has an unknown key \"";
        message += key;
        message += '"';
        throw UsageError(message + kShape);
      }
    if (entry.contains("set")) {
      if (!entry["set"].is_array()) throw UsageError(at + ": \"set\" is not a list" + kShape);
      for (const nlohmann::json& s : entry["set"]) {
        if (!s.is_string()) throw UsageError(at + ": \"set\" holds a non-string" + kShape);
        spec.sets.push_back(s.get<std::string>());
      }
    }
    specs.push_back(std::move(spec));
  }
  return specs;
}

}  // namespace blursim::cli
