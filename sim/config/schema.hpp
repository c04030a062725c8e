// A configuration schema: every key declared once (path, type, default, range or allowed values,
// unit, one-line meaning) with the field of the typed struct it fills. The same declarations
// drive parsing, validation, the resolved-config dump and `blursim info`.
//
//   Schema<RunConfig> s;
//   s.integer("cache.capacity_quads", BLURSIM_FIELD(cache.capacity_quads),
//             {.def = 1024, .min = 1, .max = 1 << 20, .unit = "quads", .doc = "..."});
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "sim/config/scalar_parse.hpp"
#include "sim/config/suggest.hpp"

// An accessor lambda for a field of the root struct, written with the same dotted path as the key.
#define BLURSIM_FIELD(member) [](auto& root) -> auto& { return root.member; }

namespace blursim::config {

enum class ValueType { boolean, integer, real, text, choice, path, vec3, record_list };
const char* type_name(ValueType type);

// The documentation of one key, for `blursim info`.
struct KeyInfo {
  std::string path;
  ValueType type = ValueType::text;
  std::string default_text;  // as a resolved config writes it
  std::string range_text;    // "[1, 1048576]", "" when unbounded
  std::vector<std::string> allowed;
  std::string unit;
  std::string doc;
  bool required = false;
};

// Values read from files and --set, by full key path; a later entry for a path replaces an earlier.
using FlatValues = std::map<std::string, LocatedNode>;

template <class Root>
class Schema {
 public:
  struct IntOptions {
    std::int64_t def = 0;
    std::int64_t min = std::numeric_limits<std::int64_t>::min();
    std::int64_t max = std::numeric_limits<std::int64_t>::max();
    std::string unit;
    std::string doc;
  };
  struct RealOptions {
    double def = 0.0;
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
    std::string unit;
    std::string doc;
  };
  struct BoolOptions {
    bool def = false;
    std::string doc;
  };
  struct TextOptions {
    std::string def;
    std::string doc;
  };
  struct PathOptions {
    bool required = false;  // no default: the key must be given
    bool must_exist = true;
    std::string doc;
  };
  struct Vec3Options {
    std::array<double, 3> def{};
    std::string unit;
    std::string doc;
  };
  template <class E>
  struct ChoiceOptions {
    std::vector<std::pair<std::string, E>> names;
    std::string def;
    std::string doc;
  };
  // Cross-key validation after every key is parsed, e.g. "capacity must be a multiple of ways".
  using Check = std::function<void(const Root&, const FlatValues&, ExitCode)>;

  template <class Acc>
  void integer(std::string path, Acc acc, IntOptions o) {
    Key k = base(std::move(path), ValueType::integer, o.unit, o.doc);
    k.info.default_text = std::to_string(o.def);
    k.info.range_text = format_range(static_cast<double>(o.min), static_cast<double>(o.max));
    k.set_default = [acc, o](Root& r) { acc(r) = static_cast<std::remove_reference_t<decltype(acc(r))>>(o.def); };
    k.parse = [acc, o, p = k.info.path](Root& r, const LocatedNode& v, ExitCode code) {
      acc(r) = static_cast<std::remove_reference_t<decltype(acc(r))>>(
          parse_integer(v, p, o.min, o.max, o.unit, code));
    };
    k.emit = [acc](const Root& r, YAML::Emitter& out) {
      out << std::to_string(static_cast<std::int64_t>(acc(r)));
    };
    k.json = [acc](const Root& r) {
      return nlohmann::ordered_json(static_cast<std::int64_t>(acc(r)));
    };
    add(std::move(k));
  }

  template <class Acc>
  void real(std::string path, Acc acc, RealOptions o) {
    Key k = base(std::move(path), ValueType::real, o.unit, o.doc);
    k.info.default_text = format_real(o.def);
    k.info.range_text = format_range(o.min, o.max);
    k.set_default = [acc, o](Root& r) { acc(r) = o.def; };
    k.parse = [acc, o, p = k.info.path](Root& r, const LocatedNode& v, ExitCode code) {
      acc(r) = parse_real(v, p, o.min, o.max, o.unit, code);
    };
    k.emit = [acc](const Root& r, YAML::Emitter& out) {
      out << format_real(acc(r));
    };
    k.json = [acc](const Root& r) { return nlohmann::ordered_json(acc(r)); };
    add(std::move(k));
  }

  template <class Acc>
  void boolean(std::string path, Acc acc, BoolOptions o) {
    Key k = base(std::move(path), ValueType::boolean, "", o.doc);
    k.info.default_text = o.def ? "true" : "false";
    k.info.allowed = {"true", "false"};
    k.set_default = [acc, o](Root& r) { acc(r) = o.def; };
    k.parse = [acc, p = k.info.path](Root& r, const LocatedNode& v, ExitCode code) {
      acc(r) = parse_bool(v, p, code);
    };
    k.emit = [acc](const Root& r, YAML::Emitter& out) {
      out << (acc(r) ? "true" : "false");
    };
    k.json = [acc](const Root& r) { return nlohmann::ordered_json(acc(r)); };
    add(std::move(k));
  }

  template <class Acc>
  void text(std::string path, Acc acc, TextOptions o) {
    Key k = base(std::move(path), ValueType::text, "", o.doc);
    k.info.default_text = "\"" + o.def + "\"";
    k.set_default = [acc, o](Root& r) { acc(r) = o.def; };
    k.parse = [acc, p = k.info.path](Root& r, const LocatedNode& v, ExitCode code) {
      acc(r) = parse_text(v, p, code);
    };
    k.emit = [acc](const Root& r, YAML::Emitter& out) {
      out << YAML::DoubleQuoted << acc(r);
    };
    k.json = [acc](const Root& r) { return nlohmann::ordered_json(acc(r)); };
    add(std::move(k));
  }

  template <class Acc>
  void path(std::string key_path, Acc acc, PathOptions o) {
    Key k = base(std::move(key_path), ValueType::path, "", o.doc);
    k.info.required = o.required;
    k.info.default_text = o.required ? "(required)" : "\"\"";
    k.set_default = [acc](Root& r) { acc(r) = std::filesystem::path(); };
    // An optional path may be given as "" (none); a required one must name an existing file.
    k.parse = [acc, o, p = k.info.path](Root& r, const LocatedNode& v, ExitCode code) {
      const bool blank_ok = !o.required && v.node.IsScalar() && v.node.Scalar().empty();
      acc(r) = blank_ok ? std::filesystem::path() : parse_path(v, p, o.must_exist, code);
    };
    k.emit = [acc](const Root& r, YAML::Emitter& out) {
      out << YAML::DoubleQuoted << acc(r).string();
    };
    k.json = [acc](const Root& r) {
      return nlohmann::ordered_json(acc(r).string());
    };
    add(std::move(k));
  }

  template <class Acc>
  void vec3(std::string path, Acc acc, Vec3Options o) {
    Key k = base(std::move(path), ValueType::vec3, o.unit, o.doc);
    k.info.default_text =
        "[" + format_real(o.def[0]) + ", " + format_real(o.def[1]) + ", " + format_real(o.def[2]) + "]";
    k.set_default = [acc, o](Root& r) { assign3(acc(r), o.def); };
    k.parse = [acc, o, p = k.info.path](Root& r, const LocatedNode& v, ExitCode code) {
      assign3(acc(r), parse_vec3(v, p, o.unit, code));
    };
    k.emit = [acc](const Root& r, YAML::Emitter& out) {
      const auto& a = acc(r);
      out << YAML::Flow << YAML::BeginSeq;
      for (int i = 0; i < 3; ++i) out << format_real(static_cast<double>(a[i]));
      out << YAML::EndSeq;
    };
    k.json = [acc](const Root& r) {
      const auto& a = acc(r);
      return nlohmann::ordered_json::array(
          {static_cast<double>(a[0]), static_cast<double>(a[1]), static_cast<double>(a[2])});
    };
    add(std::move(k));
  }

  template <class E, class Acc>
  void choice(std::string path, Acc acc, ChoiceOptions<E> o) {
    Key k = base(std::move(path), ValueType::choice, "", o.doc);
    k.info.default_text = o.def;
    for (const auto& [name, value] : o.names) k.info.allowed.push_back(name);
    E def_value = lookup_choice(o.names, o.def);
    k.set_default = [acc, def_value](Root& r) { acc(r) = def_value; };
    k.parse = [acc, o, p = k.info.path, allowed = k.info.allowed](Root& r, const LocatedNode& v,
                                                                   ExitCode code) {
      const std::string s = v.node.IsScalar() ? v.node.Scalar() : std::string();
      for (const auto& [name, value] : o.names)
        if (v.node.IsScalar() && name == s) {
          acc(r) = value;
          return;
        }
      std::string msg = "expected one of " + join(allowed) + ", found " + describe_found(v.node);
      if (auto near = closest_key(s, allowed)) msg += "; did you mean `" + *near + "`?";
      throw ConfigError(code, v.where, p, msg);
    };
    k.emit = [acc, o](const Root& r, YAML::Emitter& out) {
      out << choice_name(o.names, acc(r));
    };
    k.json = [acc, o](const Root& r) {
      return nlohmann::ordered_json(choice_name(o.names, acc(r)));
    };
    add(std::move(k));
  }

  // A list of records, each a map validated by its own schema (e.g. the instances of a scene).
  template <class Rec, class Acc>
  void records(std::string path, Acc acc, const Schema<Rec>& sub, std::string doc) {
    Key k = base(std::move(path), ValueType::record_list, "", std::move(doc));
    k.info.default_text = "[]";
    k.set_default = [acc](Root& r) { acc(r).clear(); };
    k.parse = [acc, &sub, p = k.info.path](Root& r, const LocatedNode& v, ExitCode code) {
      if (!v.node.IsSequence())
        throw ConfigError(code, v.where, p, "expected a list of maps, found " + describe_found(v.node));
      auto& list = acc(r);
      list.clear();
      for (std::size_t i = 0; i < v.node.size(); ++i) {
        const std::string item_path = p + "[" + std::to_string(i) + "]";
        LocatedNode item{v.node[i], location_of(v.node[i], v.where.file), v.base_dir};
        if (!item.node.IsMap())
          throw ConfigError(code, item.where, item_path,
                            "expected a map, found " + describe_found(item.node));
        FlatValues flat;
        sub.flatten(item, "", item_path + ".", flat, code);
        list.push_back(sub.resolve(flat, item.where, item_path + ".", code));
      }
    };
    k.emit = [acc, &sub](const Root& r, YAML::Emitter& out) {
      out << YAML::BeginSeq;
      for (const auto& rec : acc(r)) sub.emit(rec, out);
      out << YAML::EndSeq;
    };
    k.json = [acc, &sub](const Root& r) {
      auto arr = nlohmann::ordered_json::array();
      for (const auto& rec : acc(r)) arr.push_back(sub.to_json(rec));
      return arr;
    };
    k.sub_keys = [&sub, p = k.info.path] {
      auto infos = sub.describe();
      for (auto& i : infos) i.path = p + "[]." + i.path;
      return infos;
    };
    add(std::move(k));
  }

  void check(Check c) { checks_.push_back(std::move(c)); }

  // Adds the values of one YAML map (keys relative to `prefix`) to `out`. Unknown keys are errors
  // with the closest known key; `shown` prefixes paths in messages (e.g. "instances[2].").
  void flatten(const LocatedNode& map, const std::string& prefix, const std::string& shown,
               FlatValues& out, ExitCode code) const {
    for (auto it = map.node.begin(); it != map.node.end(); ++it) {
      const SourceLocation key_where = location_of(it->first, map.where.file);
      if (!it->first.IsScalar())
        throw ConfigError(code, key_where, shown + prefix, "a key must be a plain name");
      const std::string full = prefix + it->first.Scalar();
      LocatedNode value{it->second, location_of(it->second, map.where.file), map.base_dir};
      if (value.where.line == 0) value.where = key_where;
      if (find(full)) {
        out[full] = value;
      } else if (is_group(full)) {
        if (value.node.IsNull()) continue;  // an empty group, e.g. "cache:" with nothing under it
        if (!value.node.IsMap())
          throw ConfigError(code, value.where, shown + full,
                            "expected a map of keys (" + join(children(full)) + "), found " +
                                describe_found(value.node));
        flatten(value, full + ".", shown, out, code);
      } else {
        std::string msg = "unknown key";
        if (auto near = closest_key(full, key_paths()))
          msg += "; did you mean `" + shown + *near + "`?";
        msg += " (`blursim info` lists every key)";
        throw ConfigError(code, key_where, shown + full, msg);
      }
    }
  }

  // Builds the typed struct: defaults, then every given value, then required keys and checks.
  Root resolve(const FlatValues& flat, const SourceLocation& origin, const std::string& shown,
               ExitCode code) const {
    Root r{};
    for (const auto& k : keys_) k.set_default(r);
    for (const auto& k : keys_) {
      auto it = flat.find(k.info.path);
      if (it != flat.end()) {
        if (it->second.node.IsNull())
          throw ConfigError(code, it->second.where, shown + k.info.path,
                            "no value given; expected " + expected_text(k.info));
        k.parse(r, it->second, code);
      } else if (k.info.required) {
        throw ConfigError(code, origin, shown + k.info.path,
                          "missing required key: " + k.info.doc);
      }
    }
    for (const auto& c : checks_) c(r, flat, code);
    return r;
  }

  void emit(const Root& r, YAML::Emitter& out) const {
    std::vector<std::size_t> all(keys_.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    emit_group(r, out, "", all);
  }

  nlohmann::ordered_json to_json(const Root& r) const {
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    for (const auto& k : keys_) {
      nlohmann::ordered_json* node = &j;
      std::string rest = k.info.path;
      for (auto dot = rest.find('.'); dot != std::string::npos; dot = rest.find('.')) {
        node = &(*node)[rest.substr(0, dot)];
        rest = rest.substr(dot + 1);
      }
      (*node)[rest] = k.json(r);
    }
    return j;
  }

  std::vector<KeyInfo> describe() const {
    std::vector<KeyInfo> out;
    for (const auto& k : keys_) {
      out.push_back(k.info);
      if (k.sub_keys)
        for (auto& s : k.sub_keys()) out.push_back(std::move(s));
    }
    return out;
  }

  std::vector<std::string> key_paths() const {
    std::vector<std::string> out;
    for (const auto& k : keys_) out.push_back(k.info.path);
    return out;
  }

  const KeyInfo* find(const std::string& path) const {
    for (const auto& k : keys_)
      if (k.info.path == path) return &k.info;
    return nullptr;
  }
  bool is_group(const std::string& path) const { return !children(path).empty(); }

 private:
  struct Key {
    KeyInfo info;
    std::function<void(Root&)> set_default;
    std::function<void(Root&, const LocatedNode&, ExitCode)> parse;
    std::function<void(const Root&, YAML::Emitter&)> emit;
    std::function<nlohmann::ordered_json(const Root&)> json;
    std::function<std::vector<KeyInfo>()> sub_keys;
  };

  static Key base(std::string path, ValueType type, std::string unit, std::string doc) {
    Key k;
    k.info.path = std::move(path);
    k.info.type = type;
    k.info.unit = std::move(unit);
    k.info.doc = std::move(doc);
    return k;
  }
  void add(Key k) {
    if (find(k.info.path) || is_group(k.info.path))
      throw InternalError("config key `" + k.info.path + "` declared twice or clashes with a group");
    keys_.push_back(std::move(k));
  }

  template <class T, class U>
  static void assign3(T& dst, const U& src) {
    using V = std::remove_reference_t<decltype(dst[0])>;
    for (int i = 0; i < 3; ++i) dst[i] = static_cast<V>(src[static_cast<std::size_t>(i)]);
  }
  template <class E>
  static E lookup_choice(const std::vector<std::pair<std::string, E>>& names, const std::string& n) {
    for (const auto& [name, value] : names)
      if (name == n) return value;
    throw InternalError("default `" + n + "` is not one of the allowed values");
  }
  template <class E>
  static std::string choice_name(const std::vector<std::pair<std::string, E>>& names, E v) {
    for (const auto& [name, value] : names)
      if (value == v) return name;
    throw InternalError("a config value has no name");
  }
  static std::string join(const std::vector<std::string>& items) {
    std::string s;
    for (const auto& i : items) s += (s.empty() ? "`" : ", `") + i + "`";
    return s;
  }
  static std::string expected_text(const KeyInfo& info) {
    std::string s = type_name(info.type);
    if (!info.range_text.empty()) s += " in " + info.range_text;
    if (!info.allowed.empty()) s += " (one of " + join(info.allowed) + ")";
    return s;
  }

  // The immediate children (keys or sub-groups) of a group path, in declaration order.
  std::vector<std::string> children(const std::string& group) const {
    std::vector<std::string> out;
    const std::string pre = group + ".";
    for (const auto& k : keys_) {
      if (k.info.path.compare(0, pre.size(), pre) != 0) continue;
      std::string rest = k.info.path.substr(pre.size());
      rest = rest.substr(0, rest.find('.'));
      if (std::find(out.begin(), out.end(), rest) == out.end()) out.push_back(rest);
    }
    return out;
  }

  // Emits the keys in `members` (all under `prefix`) as one nested map, groups in the order of
  // their first key, so the dump follows the declaration order.
  void emit_group(const Root& r, YAML::Emitter& out, const std::string& prefix,
                  const std::vector<std::size_t>& members) const {
    out << YAML::BeginMap;
    std::vector<std::string> done;
    for (std::size_t i : members) {
      const std::string rest = keys_[i].info.path.substr(prefix.size());
      const auto dot = rest.find('.');
      if (dot == std::string::npos) {
        out << YAML::Key << rest << YAML::Value;
        keys_[i].emit(r, out);
        continue;
      }
      const std::string head = rest.substr(0, dot);
      if (std::find(done.begin(), done.end(), head) != done.end()) continue;
      done.push_back(head);
      const std::string sub_prefix = prefix + head + ".";
      std::vector<std::size_t> sub;
      for (std::size_t j : members)
        if (keys_[j].info.path.compare(0, sub_prefix.size(), sub_prefix) == 0) sub.push_back(j);
      out << YAML::Key << head << YAML::Value;
      emit_group(r, out, sub_prefix, sub);
    }
    out << YAML::EndMap;
  }

  std::vector<Key> keys_;
  std::vector<Check> checks_;
};

}  // namespace blursim::config
