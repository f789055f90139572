#include "datasets/real/osd.h"

#include <gtest/gtest.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "datasets/core/atomic_file.h"
#include "datasets/core/data_root.h"
#include "datasets/real/cards.h"

namespace perceptbench {
namespace {

namespace fs = std::filesystem;

TEST(OsdCardTest, SceneTypesAndLabelSchemeComeFromTheCard) {
  const auto card = LoadOsdCard();
  ASSERT_TRUE(card.ok()) << card.status().message();
  EXPECT_EQ(card->width, 640);
  EXPECT_EQ(card->height, 480);
  EXPECT_EQ(card->SceneType(0), "boxes");
  EXPECT_EQ(card->SceneType(16), "boxes");
  EXPECT_EQ(card->SceneType(17), "stacked_boxes");
  EXPECT_EQ(card->SceneType(24), "stacked_boxes");
  EXPECT_EQ(card->SceneType(25), "occluded_objects");
  EXPECT_EQ(card->SceneType(32), "occluded_objects");
  EXPECT_EQ(card->SceneType(33), "cylindric_objects");
  EXPECT_EQ(card->SceneType(44), "cylindric_objects");
  EXPECT_EQ(card->SceneType(45), "");
  EXPECT_EQ(card->scenes_present.size(), 20u);
  // README: "changing labels 2-9 to 1, and dividing remaining labels by 10".
  EXPECT_EQ(card->MergedLabel(0), 0u);
  EXPECT_EQ(card->MergedLabel(1), 1u);
  EXPECT_EQ(card->MergedLabel(9), 1u);
  EXPECT_EQ(card->MergedLabel(20), 2u);
  EXPECT_EQ(card->MergedLabel(29), 2u);
  EXPECT_EQ(card->MergedLabel(35), 3u);
  EXPECT_EQ(card->MergedLabel(104), 10u);
}

TEST(OsdCardTest, MalformedCardNamesFileAndKey) {
  const fs::path d = fs::temp_directory_path() / ("pb_osd_card_" + std::to_string(::getpid()));
  fs::create_directories(d);
  const std::string path = (d / "osd.json").string();
  const std::string text = ReadFile(DatasetCardPath("osd.json")).value();
  const std::string bad = text.substr(0, text.find("\"part_divisor\"")) + "\"part_divisr\"" +
                          text.substr(text.find("\"part_divisor\"") + 14);
  ASSERT_TRUE(WriteFileAtomic(path, bad).ok());
  auto card = LoadOsdCard(path);
  ASSERT_FALSE(card.ok());
  EXPECT_NE(card.status().message().find(path + ": label_scheme.part_divisor: missing key"), std::string::npos)
      << card.status().message();
  ASSERT_TRUE(WriteFileAtomic(path, "{\"name\": ").ok());
  card = LoadOsdCard(path);
  ASSERT_FALSE(card.ok());
  EXPECT_NE(card.status().message().find("JSON parse error"), std::string::npos) << card.status().message();
  fs::remove_all(d);
}

TEST(OsdTest, RealScenesLoadWithConsistentSegments) {
  const auto dir = FindDataPath("osd/learn");
  if (!dir.ok()) GTEST_SKIP() << dir.status().message();
  const auto card = LoadOsdCard();
  ASSERT_TRUE(card.ok()) << card.status().message();
  const auto scenes = ListOsdScenes(*dir, *card);
  ASSERT_TRUE(scenes.ok()) << scenes.status().message();
  ASSERT_EQ(scenes->size(), 20u);
  std::map<std::string, int> per_type;
  for (size_t i = 0; i < scenes->size(); ++i) {
    EXPECT_EQ((*scenes)[i].index, card->scenes_present[i]);
    ++per_type[(*scenes)[i].type];
  }
  EXPECT_EQ(per_type["boxes"], 6);
  EXPECT_EQ(per_type["stacked_boxes"], 4);
  EXPECT_EQ(per_type["occluded_objects"], 4);
  EXPECT_EQ(per_type["cylindric_objects"], 6);
  for (const OsdSceneInfo& info : *scenes) {
    SCOPED_TRACE(info.path);
    const auto s = LoadOsdScene(info, *card);
    ASSERT_TRUE(s.ok()) << s.status().message();
    const auto& cloud = *s->cloud.cloud;
    EXPECT_TRUE(s->cloud.organized);
    EXPECT_EQ(cloud.width, 640u);
    EXPECT_EQ(cloud.height, 480u);
    EXPECT_FALSE(s->cloud.is_dense);
    EXPECT_GT(s->nan_points, 0u);
    EXPECT_EQ(s->nan_points, s->cloud.num_points - s->cloud.finite_points);
    EXPECT_EQ(s->inconsistent_points, 0u) << "label 0 <=> NaN point";
    // NaN handling: merged label 0 exactly on the non-finite points.
    size_t labelled_zero = 0;
    for (size_t i = 0; i < cloud.size(); ++i) {
      const bool finite = std::isfinite(cloud[i].x) && std::isfinite(cloud[i].y) && std::isfinite(cloud[i].z);
      if (s->merged_labels[i] == 0) {
        ++labelled_zero;
        EXPECT_FALSE(finite) << i;
      }
    }
    EXPECT_EQ(labelled_zero, s->nan_points);
    // Plausible content: a large table, 2-6 objects of at least 1000 points, numbered 1..n.
    EXPECT_GT(s->table_indices.size(), 50000u);
    EXPECT_GE(s->objects.size(), 2u);
    EXPECT_LE(s->objects.size(), 6u);
    size_t covered = s->table_indices.size() + s->nan_points;
    for (size_t k = 0; k < s->objects.size(); ++k) {
      const OsdObjectSegment& o = s->objects[k];
      EXPECT_EQ(o.object, static_cast<int>(k) + 1);
      EXPECT_GE(o.indices.size(), 1000u);
      covered += o.indices.size();
      for (uint32_t part : o.part_labels) {
        EXPECT_EQ(part / 10, o.merged_label) << "part label " << part << " of object " << o.object;
      }
      // Every point of the segment carries the object's label and lies 0.3 - 2.5 m from the camera.
      double z = 0;
      for (int i : o.indices) {
        EXPECT_EQ(s->merged_labels[i], o.merged_label);
        z += cloud[i].z;
      }
      z /= o.indices.size();
      EXPECT_GT(z, 0.3);
      EXPECT_LT(z, 2.5);
    }
    EXPECT_EQ(covered, s->cloud.num_points) << "table, objects and NaN points partition the cloud";
    for (int i : s->table_indices) ASSERT_EQ(s->merged_labels[i], 1u);
  }
}

}  // namespace
}  // namespace perceptbench
