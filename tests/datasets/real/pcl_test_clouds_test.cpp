#include "datasets/real/pcl_test_clouds.h"

#include <gtest/gtest.h>

#include "datasets/core/data_root.h"

namespace perceptbench {
namespace {

TEST(PclTestCloudsTest, CatalogueListsSevenClouds) {
  const auto cat = LoadPclTestCloudCatalogue();
  ASSERT_TRUE(cat.ok()) << cat.status().message();
  EXPECT_EQ(cat->size(), 7u);
  EXPECT_EQ(cat->front().name, "milk");
  EXPECT_EQ(cat->front().file, "pcl/milk.pcd");
  EXPECT_FALSE(LoadPclTestCloud("no_such_cloud").ok());
  EXPECT_NE(LoadPclTestCloud("no_such_cloud").status().message().find("milk"), std::string::npos);
}

TEST(PclTestCloudsTest, EveryCatalogueEntryLoadsAsDescribed) {
  const auto root = FindDataPath("pcl");
  if (!root.ok()) GTEST_SKIP() << root.status().message();
  const auto cat = LoadPclTestCloudCatalogue();
  ASSERT_TRUE(cat.ok());
  for (const auto& c : *cat) {
    const auto cloud = LoadPclTestCloud(c.name);
    ASSERT_TRUE(cloud.ok()) << cloud.status().message();
    EXPECT_EQ(cloud->organized, c.height > 1) << c.name;
    EXPECT_GT(cloud->finite_points, 0u) << c.name;
  }
}

}  // namespace
}  // namespace perceptbench
