// Keys that are given but have no effect where they are set: one table of rules (which key, when
// it does nothing, what would make it count), a warning for each given key a rule matches, and
// `--strict`, which turns the warnings into a configuration error (exit 2). "Given" means written
// in the config file (or a file it includes) or with --set; a key left at its default is never
// reported. MODEL.md §13 documents the rule and the table.
#pragma once

#include <iosfwd>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sim/config/run_config.hpp"
#include "sim/config/source_location.hpp"

namespace blursim::config {

// One row of the table: `key` has no effect when `idle(config)` holds; `why` says what makes it
// idle, `fix` what would make it count.
struct IneffectiveRule {
  std::string_view key;
  bool (*idle)(const RunConfig& config);
  std::string_view why;
  std::string_view fix;
};

// Every rule, in key declaration order; a key idle for several reasons is reported by its first.
std::span<const IneffectiveRule> ineffective_rules();

// A given key that has no effect: where it was given and the one-line message.
struct KeyWarning {
  std::string key;
  SourceLocation where;
  std::string message;  // "`key` has no effect: why; fix"

  // "where: `key` has no effect: why; fix" (just the message when where is unknown)
  std::string str() const { return where.file.empty() ? message : where.str() + ": " + message; }
};

// The warnings for the keys of `given` (what the files and --set gave) that a rule finds idle in
// `config`, in table order.
std::vector<KeyWarning> ineffective_keys(const RunConfig& config, const FlatValues& given);

// Prints each warning as one line, "blursim: warning: ...", on `err`; with `strict` and any
// warning, throws a UserError of `code` listing them instead.
void report_warnings(const std::vector<KeyWarning>& warnings, bool strict, std::ostream& err,
                     ExitCode code = ExitCode::usage);

}  // namespace blursim::config
