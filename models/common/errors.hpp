// The error kinds the blursim command maps to exit codes (sim/cli/main.cpp):
// UsageError -> 2 (command line or configuration), InputError -> 3 (bad trace, scene or image),
// anything else -> 1 (internal error: a bug, or a violated invariant).
//
// Here rather than in sim/kernel so that the models, which may not include sim/, can use them.
// A model checks its preconditions with InternalError: every value a user can write is
// validated where it enters (the config schema, which names the key; the trace validator, which
// names the chunk and field), so a model that still rejects a value has met a missing
// validation, a bug. The memoization cache is the one model whose own check is the config's
// (MemoCacheConfigError, a UsageError the schema reports at its key).
#pragma once

#include <stdexcept>
#include <string>

namespace blursim {

enum class ExitCode : int { ok = 0, internal = 1, usage = 2, bad_input = 3 };

// A mistake of the user's that carries its own exit code; the message says what, where and how
// to fix it.
class UserError : public std::runtime_error {
 public:
  UserError(ExitCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ExitCode code() const { return code_; }

 private:
  ExitCode code_;
};

class UsageError : public UserError {
 public:
  explicit UsageError(const std::string& message) : UserError(ExitCode::usage, message) {}
};

class InputError : public UserError {
 public:
  explicit InputError(const std::string& message) : UserError(ExitCode::bad_input, message) {}
};

// A broken invariant of the simulator itself (exit code 1).
class InternalError : public std::logic_error {
 public:
  explicit InternalError(const std::string& message) : std::logic_error(message) {}
};

}  // namespace blursim
