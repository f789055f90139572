#include "experiments/runner/progress.h"

#include <gtest/gtest.h>

namespace perceptbench::experiments {
namespace {

TEST(ProgressTest, FormatShowsDoneTotalRateAndEta) {
  EXPECT_EQ(Progress::Format("exp", 10, 40, 5.0), "exp  10/40  2.0/s  ETA 15s");
  EXPECT_EQ(Progress::Format("exp", 40, 40, 8.0), "exp  40/40  5.0/s  8.0s");
  // The first unit took 60 s (training); the 10 after it took 5 s: the ETA follows the steady rate
  // (2/s, 29 left -> 15 s), not the average over the start-up (11 in 65 s -> 171 s).
  EXPECT_EQ(Progress::Format("exp", 11, 40, 65.0, 5.0), "exp  11/40  2.0/s  ETA 14s");
}

TEST(ProgressTest, LogModeWritesPlainLines) {
  char* buf = nullptr;
  size_t len = 0;
  std::FILE* out = open_memstream(&buf, &len);
  {
    Progress p("exp", 3, Progress::Mode::kLog, out);
    p.Advance(3);
  }
  std::fclose(out);
  const std::string text(buf, len);
  free(buf);
  EXPECT_NE(text.find("progress: exp  3/3"), std::string::npos) << text;
  EXPECT_EQ(text.find('\r'), std::string::npos);
}

}  // namespace
}  // namespace perceptbench::experiments
