// Helpers for reports_test.
#pragma once

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "reports/csv_writer.h"
#include "reports/json_writer.h"

namespace perceptbench::reports::testing {

/// A fresh empty directory under the system temp dir, removed on destruction.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("pb_reports_" + std::string(info ? info->name() : "x") + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string str() const { return path_.string(); }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

/// The exact bytes a report serialises to (summary.json with a dummy hash + results.csv): two reports
/// are equal for the writers' purposes when these are equal.
inline std::string Fingerprint(const ExperimentReport& r) {
  auto csv = FormatResultsCsv(r.rows);
  auto json = FormatSummaryJson(r, "hash");
  EXPECT_TRUE(csv.ok()) << csv.status().message();
  EXPECT_TRUE(json.ok()) << json.status().message();
  return (csv.ok() ? *csv : "") + "\n----\n" + (json.ok() ? *json : "");
}

}  // namespace perceptbench::reports::testing
