// The one home of the helpers tests share for files and commands: reading and writing whole
// files, a private temporary folder per test, and running the real `blursim` executable to
// capture its exit code, stdout and stderr.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

#include <gtest/gtest.h>

namespace blursim::test {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// The whole of `file`, byte for byte; empty if it cannot be read.
inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes `text` to `file` byte for byte, creating the parent folders.
inline void write_text(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

// A fresh, empty folder under the system temp folder, removed by the destructor. Its name holds
// the running test's suite and name, the process id and a per-process counter, so two folders of
// one test, and the same test run by parallel ctest processes, never share a folder.
class TempDir {
 public:
  TempDir() {
    static int counter = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("blursim-test-" + current_test_label() + "-" + std::to_string(::getpid()) + "-" +
             std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  // "Suite.Name" of the running test with every character but letters, digits, '-', '_' and '.'
  // replaced (parameterised tests hold '/'), shortened to keep the folder name well within limits.
  static std::string current_test_label() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string label =
        info == nullptr ? "no-test" : std::string(info->test_suite_name()) + "." + info->name();
    for (char& c : label) {
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
    }
    constexpr std::size_t kMaxLabel = 120;
    if (label.size() > kMaxLabel) label.resize(kMaxLabel);
    return label;
  }

  std::filesystem::path path_;
};

// Runs `blursim ARGS` with stdin from /dev/null and stdout and stderr captured through files in a
// folder of its own, removed afterwards. `args` is appended to the binary path as shell words;
// quote them yourself where needed.
inline CommandResult run_blursim(const std::string& args) {
  const TempDir io;
  const auto out_file = io / "stdout.txt";
  const auto err_file = io / "stderr.txt";
  const std::string cmd = std::string("'") + BLURSIM_BINARY + "' " + args + " >'" +
                          out_file.string() + "' 2>'" + err_file.string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_text(out_file);
  r.err = read_text(err_file);
  return r;
}

}  // namespace blursim::test
