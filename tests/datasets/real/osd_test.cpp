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
#include "tests/datasets/real/synthetic_osd.h"

namespace perceptbench {
namespace {

namespace fs = std::filesystem;

TEST(OsdCardTest, SceneTypesAndLabelSchemeComeFromTheCard) {
  const auto card = LoadOsdCard();
  ASSERT_TRUE(card.ok()) << card.status().message();
  EXPECT_EQ(card->width, 640);
  EXPECT_EQ(card->height, 480);
  const OsdSceneTypeRanges& t = card->scene_types;
  EXPECT_EQ(OsdSceneType(t, "learn", 0), "boxes");
  EXPECT_EQ(OsdSceneType(t, "learn", 16), "boxes");
  EXPECT_EQ(OsdSceneType(t, "learn", 17), "stacked_boxes");
  EXPECT_EQ(OsdSceneType(t, "learn", 24), "stacked_boxes");
  EXPECT_EQ(OsdSceneType(t, "learn", 25), "occluded_objects");
  EXPECT_EQ(OsdSceneType(t, "learn", 32), "occluded_objects");
  EXPECT_EQ(OsdSceneType(t, "learn", 33), "cylindric_objects");
  EXPECT_EQ(OsdSceneType(t, "learn", 44), "cylindric_objects");
  EXPECT_EQ(OsdSceneType(t, "learn", 45), "");
  EXPECT_EQ(OsdSceneType(t, "test", 16), "stacked_boxes");
  EXPECT_EQ(OsdSceneType(t, "test", 65), "complex_scene");
  EXPECT_EQ(OsdSceneType(t, "test", 66), "");
  EXPECT_EQ(card->splits, (std::vector<std::string>{"learn", "test"}));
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

// The published README's "learn 0-16 => Boxes" lines give the same ranges as the card's fallback.
TEST(OsdTest, SceneTypesComeFromTheDatabaseReadme) {
  const auto dir = FindDataPath("osd");
  if (!dir.ok()) GTEST_SKIP() << dir.status().message();
  const auto card = LoadOsdCard();
  ASSERT_TRUE(card.ok()) << card.status().message();
  std::map<std::string, std::string> source;
  const auto types = ReadOsdSceneTypes(*dir, *card, &source);
  ASSERT_TRUE(types.ok()) << types.status().message();
  for (const std::string split : {"learn", "test"}) {
    SCOPED_TRACE(split);
    EXPECT_EQ(source.at(split), *dir + "/README.md");
    ASSERT_EQ(types->at(split).size(), card->scene_types.at(split).size());
    for (size_t i = 0; i < types->at(split).size(); ++i) {
      EXPECT_EQ(types->at(split)[i].name, card->scene_types.at(split)[i].name);
      EXPECT_EQ(types->at(split)[i].first, card->scene_types.at(split)[i].first);
      EXPECT_EQ(types->at(split)[i].last, card->scene_types.at(split)[i].last);
    }
  }
}

TEST(OsdTest, ReadmeLinesParseWithQuotesAndSnakeCaseNames) {
  const auto t = ParseOsdReadmeSceneTypes(
      "> Testset:\n>   - test  0-15 => Boxes\r\n  - test 55-65 => Complex Scene\nlearn 3-1 => Backwards\n"
      "other 0-3 => Not A Split\n",
      {"learn", "test"});
  ASSERT_EQ(t.count("test"), 1u);
  EXPECT_EQ(t.count("learn"), 0u);  // last < first is no range
  ASSERT_EQ(t.at("test").size(), 2u);
  EXPECT_EQ(t.at("test")[0].name, "boxes");
  EXPECT_EQ(t.at("test")[1].name, "complex_scene");
  EXPECT_EQ(t.at("test")[1].first, 55);
  EXPECT_EQ(t.at("test")[1].last, 65);
}

TEST(OsdTest, RealScenesLoadWithConsistentSegments) {
  const auto dir = FindDataPath("osd");
  if (!dir.ok()) GTEST_SKIP() << dir.status().message();
  const auto card = LoadOsdCard();
  ASSERT_TRUE(card.ok()) << card.status().message();
  const auto types = ReadOsdSceneTypes(*dir, *card);
  ASSERT_TRUE(types.ok()) << types.status().message();
  const auto scenes = ListOsdScenes(*dir, "learn", *types, *card);
  ASSERT_TRUE(scenes.ok()) << scenes.status().message();
  ASSERT_EQ(scenes->size(), 20u);
  const std::vector<int> present = {0, 3, 6, 9, 12, 15, 17, 19, 21, 23, 25, 27, 29, 31, 33, 35, 37, 39, 41, 43};
  std::map<std::string, int> per_type;
  for (size_t i = 0; i < scenes->size(); ++i) {
    EXPECT_EQ((*scenes)[i].index, present[i]);
    EXPECT_EQ((*scenes)[i].Name(), "learn" + std::to_string(present[i]));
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

// A folder laid out like the published database: the scene list from the file names, the types from
// its README, and the unorganized test scene accepted only where the caller allows it.
TEST(OsdTest, TestSplitOfAPublishedLayoutListsAndLoads) {
  const fs::path root = fs::temp_directory_path() / ("pb_osd_layout_" + std::to_string(::getpid()));
  fs::remove_all(root);
  ASSERT_TRUE(testing_osd::WriteDatabase(root));
  const auto card = LoadOsdCard();
  ASSERT_TRUE(card.ok()) << card.status().message();
  const auto types = ReadOsdSceneTypes((root / "osd").string(), *card);
  ASSERT_TRUE(types.ok()) << types.status().message();
  const auto scenes = ListOsdScenes((root / "osd").string(), "test", *types, *card);
  ASSERT_TRUE(scenes.ok()) << scenes.status().message();
  ASSERT_EQ(scenes->size(), 2u);
  EXPECT_EQ((*scenes)[0].Name(), "test3");
  EXPECT_EQ((*scenes)[0].type, "boxes");
  EXPECT_EQ((*scenes)[1].Name(), "test16");
  EXPECT_EQ((*scenes)[1].type, "stacked_boxes");
  const auto organized = LoadOsdScene((*scenes)[0], *card);
  ASSERT_TRUE(organized.ok()) << organized.status().message();
  EXPECT_TRUE(organized->organized);
  EXPECT_EQ(organized->objects.size(), 2u);
  const auto refused = LoadOsdScene((*scenes)[1], *card);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.status().message().find("unorganized"), std::string::npos) << refused.status().message();
  const auto flat = LoadOsdScene((*scenes)[1], *card, /*allow_unorganized=*/true);
  ASSERT_TRUE(flat.ok()) << flat.status().message();
  EXPECT_FALSE(flat->organized);
  EXPECT_EQ(flat->cloud.height, 1u);
  ASSERT_EQ(flat->objects.size(), 2u);
  EXPECT_EQ(flat->objects[0].indices.size(), 3600u);  // 60 x 60 px box faces
  EXPECT_EQ(flat->nan_points, 0u);
  EXPECT_EQ(ListOsdScenes((root / "osd").string(), "nope", *types, *card).status().code(), StatusCode::kNotFound);
  fs::remove_all(root);
}

}  // namespace
}  // namespace perceptbench
