// The registry of built-in methods and its documentation: methods/README.md names every registered
// method (in backticks), so the table there is the complete list.
#include "methods/register_builtin.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "methods/baselines/opencv_images/opencv_features.h"  // LibSiftFastAvailable

namespace perceptbench {
namespace {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(RegisterBuiltinMethodsTest, MethodsReadmeNamesEveryRegisteredMethod) {
  Registries registries;
  RegisterBuiltinMethods(registries);
  const std::string readme = ReadFile(PB_METHODS_README);
  ASSERT_FALSE(readme.empty()) << "cannot read " << PB_METHODS_README;
  size_t count = 0;
  auto check = [&](const std::vector<std::string>& names) {
    for (const auto& name : names) {
      ++count;
      EXPECT_NE(readme.find("`" + name + "`"), std::string::npos) << name << " is not in methods/README.md";
    }
  };
  check(registries.classifiers.Names());
  check(registries.pose_estimators.Names());
  check(registries.surface_reconstructors.Names());
  check(registries.local_features.Names());
  check(registries.image_retrievers.Names());
  check(registries.detectors_2d.Names());
  check(registries.odometry.Names());
  check(registries.localizers.Names());
  check(registries.place_recognizers.Names());
  check(registries.searchers.Names());
  check(registries.search_planners.Names());
  // 16 classifiers, 5 pose estimators, 5 surface reconstructors, 3 local features (4 with libsiftfast, when it was
  // found at build time), 3 retrievers, 3 detectors, six odometry (pcl_gicp_odometry, opencv_rgbd_odometry, p05's
  // four Fig. 6 mappers), five localizers (the MCL baseline, p10_mcl_planes, p10_vo_only, p10_mcl_points,
  // p10_mcl_projective), one each of place recognition and active search, 7 search planners
  EXPECT_EQ(count, LibSiftFastAvailable() ? 56u : 55u);
}

}  // namespace
}  // namespace perceptbench
