// `perceptbench list methods` names every method registry, the three image families among them.
#include <gtest/gtest.h>

#include <string>

#include "experiments/runner/commands.h"

namespace perceptbench::experiments {
namespace {

TEST(CommandListTest, MethodsListsEveryRegistryWithItsMethods) {
  CliOptions options;
  options.list_what = "methods";
  testing::internal::CaptureStdout();
  const int rc = CommandList(options);
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_EQ(rc, 0);
  const std::pair<const char*, const char*> expected[] = {
      {"methods (classification):", "pcl_vfh_nn"},
      {"methods (local_features):", "opencv_sift"},
      {"methods (image_retrieval):", "vocabulary_tree"},
      {"methods (detection_2d):", "opencv_template_matching"},
  };
  for (const auto& [heading, method] : expected) {
    const size_t at = out.find(heading);
    ASSERT_NE(at, std::string::npos) << heading << " missing from:\n" << out;
    // The method is listed under its heading, before the next one.
    const size_t next = out.find("methods (", at + 1);
    const size_t name = out.find(std::string("  ") + method + " ", at);
    EXPECT_TRUE(name != std::string::npos && name < next) << method << " not under " << heading;
  }
}

}  // namespace
}  // namespace perceptbench::experiments
