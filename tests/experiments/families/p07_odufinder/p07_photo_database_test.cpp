// The p07_database family on the user's own photos (experiments/families/p07_odufinder/
// p07_photo_database.h): a folder of three objects with two photos each (rendered label artwork
// written as PNG) and one file that is not an image; the build leaves that file out, names it, and goes
// on; query photos that are copies of database photos are retrieved first. Bad folders fail before any
// work at the photos key.
#include "experiments/families/p07_odufinder/p07_photo_database.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "datasets/core/atomic_file.h"
#include "datasets/image_png.h"
#include "datasets/textures/label_artwork.h"
#include "experiments/runner/runner.h"
#include "reports/report_writer.h"
#include "tests/experiments/families/family_run_fixture.h"

namespace perceptbench::experiments {
namespace {

namespace fs = std::filesystem;

// As p07_database_test's spec: one document per query and idf on both sides, so a copy of a database
// image is at distance 0 from it.
constexpr const char* kPhotoSpec = R"(id: tiny_p07_photos
title: tiny
task: p07_database
paper: {citation: none}
seed: 5
databases:
  mine:
    photos: {dir: PHOTOS, queries: QUERIES}
    methods:
      - {name: p07_odufinder, label: odufinder, params: {scoring: single_document, tree: {branching: 4, depth: 3, idf_on_db_vectors: true}}}
)";

class P07PhotoDatabaseTest : public FamilyRunTest {
 protected:
  P07PhotoDatabaseTest() : FamilyRunTest("pb_p07_photos") {}

  void WritePhoto(const fs::path& path, uint64_t seed) {
    fs::create_directories(path.parent_path());
    const RgbImage art = textures::MakeLabelArtwork(textures::ArtworkStyle::kRich, 320, 240, seed).value();
    ASSERT_TRUE(WriteFileAtomic(path.string(), EncodeRgbPng(art).value()).ok());
  }
  /// photos/<label>/{front,back}.png for three labels, a broken.png in "cereal", and queries/<label>/q.png
  /// equal to each label's front photo.
  void MakeFolders() {
    const char* labels[] = {"cereal", "coffee", "tea"};
    for (int i = 0; i < 3; ++i) {
      WritePhoto(dir_ / "photos" / labels[i] / "front.png", 100 + 2 * i);
      WritePhoto(dir_ / "photos" / labels[i] / "back.png", 101 + 2 * i);
      WritePhoto(dir_ / "queries" / labels[i] / "q.png", 100 + 2 * i);
    }
    ASSERT_TRUE(WriteFileAtomic((dir_ / "photos" / "cereal" / "broken.png").string(), "not a png").ok());
    ASSERT_TRUE(WriteFileAtomic((dir_ / "photos" / "cereal" / "notes.txt").string(), "ignored").ok());
  }
  std::string Spec(const std::string& photos, const std::string& queries) {
    std::string text = kPhotoSpec;
    text.replace(text.find("PHOTOS"), 6, photos);
    text.replace(text.find("QUERIES"), 7, queries);
    return text;
  }
};

TEST_F(P07PhotoDatabaseTest, UndecodablePhotoIsLeftOutAndNamedAndCopiesRankFirst) {
  MakeFolders();
  auto outcome = RunExperiment(Write(Spec((dir_ / "photos").string(), (dir_ / "queries").string())), *families_,
                               Options("run"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->failed_rows, 0u);
  auto report = reports::ReadExperimentDir((dir_ / "run" / "tiny_p07_photos").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->rows.size(), 1u);
  const auto& row = report->rows[0];
  EXPECT_EQ(row.values.at("objects"), 3.0);
  EXPECT_EQ(row.values.at("images"), 6.0) << "two photos of each object; broken.png and notes.txt are not documents";
  EXPECT_EQ(row.values.at("skipped_images"), 1.0);
  EXPECT_NE(row.message.find("broken.png"), std::string::npos) << row.message;
  EXPECT_EQ(row.values.at("queries"), 3.0);
  EXPECT_EQ(row.values.at("top1"), 1.0) << "each query is a copy of its object's front photo";

  std::string small = Spec((dir_ / "photos").string(), (dir_ / "queries").string());
  small.replace(small.find("queries: "), 0, "max_side_px: 160, ");
  auto halved = RunExperiment(Write(small), *families_, Options("small"));
  ASSERT_TRUE(halved.ok()) << halved.status().message();
  auto small_report = reports::ReadExperimentDir((dir_ / "small" / "tiny_p07_photos").string());
  ASSERT_TRUE(small_report.ok()) << small_report.status().message();
  EXPECT_LT(small_report->rows.at(0).values.at("features"), 0.6 * row.values.at("features"))
      << "the 320 x 240 photos at 160 x 120 hold fewer keypoints";
}

TEST_F(P07PhotoDatabaseTest, ListingSortsLabelsAndFilesAndRejectsEmptyFolders) {
  MakeFolders();
  auto folder = p07::ListPhotoFolder((dir_ / "photos").string());
  ASSERT_TRUE(folder.ok()) << folder.status().message();
  EXPECT_EQ(folder->labels, (std::vector<std::string>{"cereal", "coffee", "tea"}));
  ASSERT_EQ(folder->files[0].size(), 3u) << "back, broken, front (the .txt is not an image file)";
  EXPECT_EQ(fs::path(folder->files[0][0]).filename(), "back.png");
  EXPECT_EQ(folder->images(), 7u);
  fs::create_directories(dir_ / "photos" / ".thumbnails");
  EXPECT_EQ(p07::ListPhotoFolder((dir_ / "photos").string())->labels.size(), 3u) << "dot folders are not objects";
  fs::create_directories(dir_ / "photos" / "empty_object");
  EXPECT_EQ(p07::ListPhotoFolder((dir_ / "photos").string()).status().code(), StatusCode::kInvalidInput);
  EXPECT_EQ(p07::ListPhotoFolder((dir_ / "nowhere").string()).status().code(), StatusCode::kNotFound);
}

TEST_F(P07PhotoDatabaseTest, BadFoldersFailAtThePhotosKey) {
  MakeFolders();
  auto missing = RunExperiment(Write(Spec((dir_ / "nowhere").string(), (dir_ / "queries").string())), *families_,
                               Options("bad"));
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(missing.status().message().find("spec.yaml:8:"), std::string::npos) << missing.status().message();
  EXPECT_NE(missing.status().message().find("nowhere"), std::string::npos) << missing.status().message();
  std::string both = Spec((dir_ / "photos").string(), (dir_ / "queries").string());
  both.replace(both.find("    photos:"), 0, "    products: {categories: [box], instances_per_category: 1}\n");
  auto outcome = RunExperiment(Write(both), *families_, Options("bad"));
  ASSERT_FALSE(outcome.ok());
  EXPECT_NE(outcome.status().message().find("exclude each other"), std::string::npos) << outcome.status().message();
  EXPECT_FALSE(fs::exists(dir_ / "bad" / "tiny_p07_photos" / "trials"));
  WritePhoto(dir_ / "queries" / "biscuits" / "q.png", 200);
  auto stray = RunExperiment(Write(Spec((dir_ / "photos").string(), (dir_ / "queries").string())), *families_,
                             Options("bad"));
  ASSERT_FALSE(stray.ok());
  EXPECT_NE(stray.status().message().find("'biscuits' has no folder"), std::string::npos) << stray.status().message();
}

TEST_F(P07PhotoDatabaseTest, AddedObjectsJoinTheUnchangedTreeAndAreStillFound) {
  MakeFolders();
  std::string text = Spec((dir_ / "photos").string(), (dir_ / "queries").string());
  text.replace(text.find("    methods:"), 0, "    added_objects: 1\n");
  text.replace(text.find("label: odufinder,"), 17, "label: odufinder, adding: add_without_rebuild,");
  auto outcome = RunExperiment(Write(text), *families_, Options("added"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  auto report = reports::ReadExperimentDir((dir_ / "added" / "tiny_p07_photos").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  const auto& row = report->rows.at(0);
  EXPECT_EQ(row.values.at("added_images"), 2.0) << "the added object's two photos";
  EXPECT_EQ(row.values.at("queries_added"), 1.0);
  EXPECT_EQ(row.values.at("top1_added"), 1.0) << "its query, a copy of its front photo, ranks it first";
}

}  // namespace
}  // namespace perceptbench::experiments
