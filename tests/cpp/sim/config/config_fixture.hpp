// A temp folder with a scene file to point configs at, and helpers to load configs from text.
#pragma once

#include <gtest/gtest.h>

#include "sim/config/run_config.hpp"
#include "tests/cpp/support/command.hpp"

namespace blursim::test {

class ConfigTest : public ::testing::Test {
 protected:
  void SetUp() override { write_text(dir_ / "scene.yaml", "# a scene stand-in\n"); }

  std::filesystem::path write(const std::string& name, const std::string& text) {
    write_text(dir_ / name, text);
    return dir_ / name;
  }
  config::RunConfig load(const std::string& text, const std::vector<std::string>& sets = {}) {
    return config::load_run_config(write("config.yaml", text), sets);
  }
  // The message of the ConfigError that loading `text` throws (fails the test if none).
  std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
    try {
      load(text, sets);
    } catch (const config::ConfigError& e) {
      EXPECT_EQ(e.code(), ExitCode::usage);
      return e.what();
    } catch (const UsageError& e) {
      return e.what();
    }
    ADD_FAILURE() << "expected a configuration error for:\n" << text;
    return "";
  }

  TempDir dir_;
};

}  // namespace blursim::test
