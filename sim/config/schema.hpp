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
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

#include "sim/config/scalar_parse.hpp"
#include "sim/config/suggest.hpp"

// An accessor lambda for a field of the root struct, written with the same dotted path as the key.
#define BLURSIM_FIELD(member) ([](auto& root) -> auto& { return root.member; })

namespace blursim::config {

enum class ValueType { boolean, integer, real, text, choice, path, vector, record_list };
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

// A names table of models/ or traces/ (constexpr pairs of name and value) as choice names.
template <class E, std::size_t N>
std::vector<std::pair<std::string, E>> choice_names(
    const std::array<std::pair<std::string_view, E>, N>& table) {
  std::vector<std::pair<std::string, E>> out;
  out.reserve(N);
  for (const auto& [name, value] : table) out.emplace_back(std::string(name), value);
  return out;
}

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
  // A fixed-size list of numbers into a glm::vecN (or std::array) field; into a std::optional of
  // one, the key may be left out or given as null (meaning "not given").
  struct VectorOptions {
    std::vector<double> def;  // its size is the vector's size
    std::string unit;
    std::string doc;
  };
  template <class E>
  struct ChoiceOptions {
    using Names = std::vector<std::pair<std::string, E>>;
    Names names;
    std::string def;
    std::string doc;
  };
  // Cross-key validation after every key is parsed, e.g. "capacity must be a multiple of ways".
  using Check = std::function<void(const Root&, const FlatValues&, ExitCode)>;
  // After the checks: lets the typed result remember which keys were given, and where (a field
  // that is not a key, e.g. for a warning about a key that has no effect).
  using Finish = std::function<void(Root&, const FlatValues&)>;

  template <class Acc>
  void integer(const std::string& path, Acc acc, IntOptions o) {
    Key k = base(path, ValueType::integer, o.unit, o.doc);
    k.info.default_text = std::to_string(o.def);
    k.info.range_text = format_range(static_cast<double>(o.min), static_cast<double>(o.max));
    k.set_default = [acc, o](Root& r) {
      acc(r) = static_cast<std::remove_reference_t<decltype(acc(r))>>(o.def);
    };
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
  void real(const std::string& path, Acc acc, RealOptions o) {
    Key k = base(path, ValueType::real, o.unit, o.doc);
    k.info.default_text = format_real(o.def);
    k.info.range_text = format_range(o.min, o.max);
    k.set_default = [acc, o](Root& r) { acc(r) = o.def; };
    k.parse = [acc, o, p = k.info.path](Root& r, const LocatedNode& v, ExitCode code) {
      acc(r) = parse_real(v, p, o.min, o.max, o.unit, code);
    };
    k.emit = [acc](const Root& r, YAML::Emitter& out) { out << format_real(acc(r)); };
    k.json = [acc](const Root& r) { return nlohmann::ordered_json(acc(r)); };
    add(std::move(k));
  }

  template <class Acc>
  void boolean(const std::string& path, Acc acc, BoolOptions o) {
    Key k = base(path, ValueType::boolean, "", o.doc);
    k.info.default_text = o.def ? "true" : "false";
    k.info.allowed = {"true", "false"};
    k.set_default = [acc, o](Root& r) { acc(r) = o.def; };
    k.parse = [acc, p = k.info.path](Root& r, const LocatedNode& v, ExitCode code) {
      acc(r) = parse_bool(v, p, code);
    };
    k.emit = [acc](const Root& r, YAML::Emitter& out) { out << (acc(r) ? "true" : "false"); };
    k.json = [acc](const Root& r) { return nlohmann::ordered_json(acc(r)); };
    add(std::move(k));
  }

  template <class Acc>
  void text(const std::string& path, Acc acc, TextOptions o) {
    Key k = base(path, ValueType::text, "", o.doc);
    k.info.default_text = "\"" + o.def + "\"";
    k.set_default = [acc, o](Root& r) { acc(r) = o.def; };
    k.parse = [acc, p = k.info.path](Root& r, const LocatedNode& v, ExitCode code) {
      acc(r) = parse_text(v, p, code);
    };
    k.emit = [acc](const Root& r, YAML::Emitter& out) { out << YAML::DoubleQuoted << acc(r); };
    k.json = [acc](const Root& r) { return nlohmann::ordered_json(acc(r)); };
    add(std::move(k));
  }

  template <class Acc>
  void path(const std::string& key_path, Acc acc, PathOptions o) {
    Key k = base(key_path, ValueType::path, "", o.doc);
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
    k.json = [acc](const Root& r) { return nlohmann::ordered_json(acc(r).string()); };
    add(std::move(k));
  }

  template <class Acc>
  void vector(const std::string& path, Acc acc, VectorOptions o) {
    using Field = std::remove_cvref_t<decltype(acc(std::declval<Root&>()))>;
    constexpr bool optional = is_optional<Field>::value;
    Key k = base(path, ValueType::vector, o.unit, o.doc);
    k.info.default_text = optional ? "null" : vector_text(o.def);
    if (optional) k.info.doc += " (null: not given)";
    k.accepts_null = optional;
    k.set_default = [acc, o](Root& r) {
      if constexpr (optional)
        acc(r).reset();
      else
        assign_vector(acc(r), o.def);
    };
    k.parse = [acc, o, p = k.info.path](Root& r, const LocatedNode& v, ExitCode code) {
      if constexpr (optional) {
        if (v.node.IsNull()) {
          acc(r).reset();
          return;
        }
        acc(r).emplace();
        assign_vector(*acc(r), parse_vector(v, p, o.def.size(), o.unit, code));
      } else {
        assign_vector(acc(r), parse_vector(v, p, o.def.size(), o.unit, code));
      }
    };
    k.emit = [acc, n = o.def.size()](const Root& r, YAML::Emitter& out) {
      const auto& f = acc(r);
      if constexpr (optional) {
        if (!f) {
          out << YAML::Null;
          return;
        }
        emit_vector(*f, n, out);
      } else {
        emit_vector(f, n, out);
      }
    };
    k.json = [acc, n = o.def.size()](const Root& r) {
      const auto& f = acc(r);
      if constexpr (optional) {
        return f ? vector_json(*f, n) : nlohmann::ordered_json(nullptr);
      } else {
        return vector_json(f, n);
      }
    };
    add(std::move(k));
  }

  template <class E, class Acc>
  void choice(const std::string& path, Acc acc, ChoiceOptions<E> o) {
    Key k = base(path, ValueType::choice, "", o.doc);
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
    k.emit = [acc, o](const Root& r, YAML::Emitter& out) { out << choice_name(o.names, acc(r)); };
    k.json = [acc, o](const Root& r) {
      return nlohmann::ordered_json(choice_name(o.names, acc(r)));
    };
    add(std::move(k));
  }

  // A list of records, each a map validated by its own schema (e.g. the instances of a scene).
  template <class Rec, class Acc>
  void records(const std::string& path, Acc acc, const Schema<Rec>& sub, const std::string& doc) {
    Key k = base(path, ValueType::record_list, "", doc);
    k.info.default_text = "[]";
    k.set_default = [acc](Root& r) { acc(r).clear(); };
    k.parse = [acc, &sub, p = k.info.path](Root& r, const LocatedNode& v, ExitCode code) {
      if (!v.node.IsSequence())
        throw ConfigError(code, v.where, p,
                          "expected a list of maps, found " + describe_found(v.node));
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
  void finish(Finish f) { finishes_.push_back(std::move(f)); }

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

  // Every key at its default (required keys left empty), with no checks.
  Root defaults() const {
    Root r{};
    for (const auto& k : keys_) k.set_default(r);
    return r;
  }

  // Builds the typed struct: defaults, then every given value, then required keys and checks.
  Root resolve(const FlatValues& flat, const SourceLocation& origin, const std::string& shown,
               ExitCode code) const {
    Root r = defaults();
    for (const auto& k : keys_) {
      auto it = flat.find(k.info.path);
      if (it != flat.end()) {
        if (it->second.node.IsNull() && !k.accepts_null)
          throw ConfigError(code, it->second.where, shown + k.info.path,
                            "no value given; expected " + expected_text(k.info));
        k.parse(r, it->second, code);
      } else if (k.info.required) {
        throw ConfigError(code, origin, shown + k.info.path, "missing required key: " + k.info.doc);
      }
    }
    for (const auto& c : checks_) c(r, flat, code);
    for (const auto& f : finishes_) f(r, flat);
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
    bool accepts_null = false;  // an optional value: null means "not given"
  };

  static Key base(const std::string& path, ValueType type, const std::string& unit,
                  const std::string& doc) {
    Key k;
    k.info.path = path;
    k.info.type = type;
    k.info.unit = unit;
    k.info.doc = doc;
    return k;
  }
  void add(Key k) {
    if (find(k.info.path) || is_group(k.info.path))
      throw InternalError("config key `" + k.info.path +
                          "` declared twice or clashes with a group");
    keys_.push_back(std::move(k));
  }

  template <class T>
  struct is_optional : std::false_type {};
  template <class T>
  struct is_optional<std::optional<T>> : std::true_type {};

  template <class T>
  static void assign_vector(T& dst, const std::vector<double>& src) {
    using V = std::remove_reference_t<decltype(dst[0])>;
    for (std::size_t i = 0; i < src.size(); ++i) dst[static_cast<int>(i)] = static_cast<V>(src[i]);
  }
  template <class T>
  static void emit_vector(const T& v, std::size_t n, YAML::Emitter& out) {
    out << YAML::Flow << YAML::BeginSeq;
    for (std::size_t i = 0; i < n; ++i)
      out << format_real(static_cast<double>(v[static_cast<int>(i)]));
    out << YAML::EndSeq;
  }
  template <class T>
  static nlohmann::ordered_json vector_json(const T& v, std::size_t n) {
    auto arr = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < n; ++i) arr.push_back(static_cast<double>(v[static_cast<int>(i)]));
    return arr;
  }
  static std::string vector_text(const std::vector<double>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + format_real(v[i]);
    return s + "]";
  }
  template <class E>
  static E lookup_choice(const std::vector<std::pair<std::string, E>>& names,
                         const std::string& n) {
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
  std::vector<Finish> finishes_;
};

}  // namespace blursim::config
