// A fixture for end-to-end family tests: a fresh temporary folder per test, every built-in method and
// family registered, an experiment file written into the folder and run options for one thread.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "datasets/core/atomic_file.h"
#include "experiments/runner/runner.h"
#include "methods/register_builtin.h"

namespace perceptbench::experiments {

class FamilyRunTest : public ::testing::Test {
 protected:
  /// `stem`: the temporary folder's name before the process id.
  explicit FamilyRunTest(std::string stem) : stem_(std::move(stem)) {}
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / (stem_ + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    auto registries = std::make_shared<Registries>();
    RegisterBuiltinMethods(*registries);
    families_ = std::make_unique<FamilyRegistry>(registries);
    RegisterBuiltinFamilies(*families_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  /// Writes `text` as <dir>/spec.yaml and returns its path.
  std::string Write(const std::string& text) {
    const std::string path = (dir_ / "spec.yaml").string();
    EXPECT_TRUE(WriteFileAtomic(path, text).ok());
    return path;
  }
  /// One thread, quiet, outputs under <dir>/<out>.
  RunOptions Options(const std::string& out) {
    RunOptions o;
    o.out_root = (dir_ / out).string();
    o.threads = 1;
    o.progress = Progress::Mode::kQuiet;
    return o;
  }

  /// An edit of a valid spec (`from` replaced by `to`) that must fail before any work: kInvalidInput
  /// whose message holds `line` ("spec.yaml:9:") and `expect`.
  struct BadEdit {
    std::string from, to, line, expect;
  };
  /// Runs each edit of `spec` and checks it fails so, leaving no trials of `experiment_id`.
  void ExpectBadEditsFailBeforeWork(const std::string& spec, const std::string& experiment_id,
                                    const std::vector<BadEdit>& edits) {
    for (const BadEdit& e : edits) {
      std::string text = spec;
      const size_t at = text.find(e.from);
      ASSERT_NE(at, std::string::npos) << e.from;
      text.replace(at, e.from.size(), e.to);
      auto outcome = RunExperiment(Write(text), *families_, Options("bad"));
      ASSERT_FALSE(outcome.ok()) << e.to;
      EXPECT_EQ(outcome.status().code(), StatusCode::kInvalidInput) << e.to;
      EXPECT_NE(outcome.status().message().find(e.line), std::string::npos) << outcome.status().message();
      EXPECT_NE(outcome.status().message().find(e.expect), std::string::npos) << outcome.status().message();
      EXPECT_FALSE(std::filesystem::exists(dir_ / "bad" / experiment_id / "trials")) << e.to;
    }
  }

  std::string stem_;
  std::filesystem::path dir_;
  std::unique_ptr<FamilyRegistry> families_;
};

}  // namespace perceptbench::experiments
