#include "datasets/trajectories/tum_io.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "datasets/core/atomic_file.h"

namespace perceptbench {
namespace {

Trajectory Awkward() {
  Trajectory t;
  for (int i = 0; i < 50; ++i) {
    const double a = 0.1 * i + 1.0 / 3.0;
    Pose T = Pose::Identity();
    T.linear() = Eigen::AngleAxisd(a, Eigen::Vector3d(1, 2, 3 + i).normalized()).toRotationMatrix();
    T.translation() = Eigen::Vector3d(std::sqrt(2.0) * i, -1e-7 * i, 1e5 / 7.0);
    t.push_back(StampedPose::FromPose(1305031102.175304 + i / 30.0, T));
  }
  return t;
}

std::string ErrorOf(const std::string& text) {
  const Result<Trajectory> r = ParseTumTrajectory(text, "gt.txt");
  return r.ok() ? "" : r.status().message();
}

TEST(TumIoTest, WriteReadRoundTripIsExact) {
  const Trajectory t = Awkward();
  const std::string path = (std::filesystem::temp_directory_path() / "pb_tum_roundtrip.txt").string();
  ASSERT_TRUE(WriteTumTrajectory(path, t).ok());
  const Result<Trajectory> back = ReadTumTrajectory(path);
  ASSERT_TRUE(back.ok()) << back.status().message();
  ASSERT_EQ(back->size(), t.size());
  for (size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ((*back)[i].timestamp_s, t[i].timestamp_s);
    EXPECT_EQ((*back)[i].translation, t[i].translation);
    EXPECT_EQ((*back)[i].rotation.coeffs(), t[i].rotation.coeffs());
  }
  EXPECT_EQ(FormatTumTrajectory(back.value()), ReadFile(path).value());  // and text -> text
  std::filesystem::remove(path);
}

TEST(TumIoTest, ReadsTheBenchmarksOwnLinesWithCommentsAndTabs) {
  const std::string text =
      "# ground truth trajectory\n# file: 'rgbd_dataset_freiburg1_xyz.bag'\n# timestamp tx ty tz qx qy qz qw\n"
      "1305031098.6659 1.3563 0.6305 1.6380 0.6132 0.5962 -0.3311 -0.3986\n\n"
      "1305031098.6758\t1.3543 0.6306 1.6360 0.6129 0.5966 -0.3316 -0.3980\n";
  const Result<Trajectory> t = ParseTumTrajectory(text, "gt.txt");
  ASSERT_TRUE(t.ok()) << t.status().message();
  ASSERT_EQ(t->size(), 2u);
  EXPECT_EQ((*t)[1].timestamp_s, 1305031098.6758);
  EXPECT_EQ((*t)[0].rotation.w(), -0.3986);
  EXPECT_EQ((*t)[0].rotation.x(), 0.6132);
}

TEST(TumIoTest, MalformedLinesNameFileAndLine) {
  EXPECT_EQ(ErrorOf("# c\n1 0 0 0 0 0 0\n"), "gt.txt:2: expected 8 columns (timestamp tx ty tz qx qy qz qw), got 7");
  EXPECT_EQ(ErrorOf("1 0 0 0 0 0 0 1 9\n"), "gt.txt:1: expected 8 columns (timestamp tx ty tz qx qy qz qw), got 9");
  EXPECT_EQ(ErrorOf("1 0 0 0 0 0 0 1\n2 0 0 0 0 0 0.5 0.5\n"),
            "gt.txt:2: quaternion norm 0.707107 is not 1 (tolerance 0.001)");
  EXPECT_EQ(ErrorOf("1 0 0 0 0 0 0 1\n2 0 0 0 0 0 0 1\n1.5 0 0 0 0 0 0 1\n"),
            "gt.txt:3: timestamp 1.5 is not after the previous line's");
  EXPECT_EQ(ErrorOf("1 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n"), "gt.txt:2: timestamp 1 is not after the previous line's");
  EXPECT_EQ(ErrorOf("1 0 x 0 0 0 0 1\n"), "gt.txt:1: ty: not a finite number: 'x'");
  EXPECT_EQ(ErrorOf("1 0 nan 0 0 0 0 1\n"), "gt.txt:1: ty: not a finite number: 'nan'");
  const Result<Trajectory> missing = ReadTumTrajectory("/nonexistent/gt.txt");
  EXPECT_FALSE(missing.ok());
}

}  // namespace
}  // namespace perceptbench
