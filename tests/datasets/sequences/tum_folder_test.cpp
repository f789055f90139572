// The TUM RGB-D folder layout (datasets/sequences/tum_folder.h): write/read round trip, depth units,
// association and interpolation, the data root, and bad input.
#include "datasets/sequences/tum_folder.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>

#include "datasets/sequences/tum_files_internal.h"
#include "tests/support/test_support.h"

namespace perceptbench {
namespace {

namespace fs = std::filesystem;
using test_support::FreshTempDir;

// `n` small frames with varied depth (0.5-4 m, some holes) and colour, 30 Hz from t0, and a moving
// ground truth; intrinsics 16 x 12.
InMemoryFrameSource TumSyntheticSource(size_t n, double t0 = 1305031102.175304) {
  std::vector<SequenceFrame> frames;
  Trajectory truth;
  for (size_t i = 0; i < n; ++i) {
    SequenceFrame f;
    f.index = i;
    f.timestamp_s = t0 + i / 30.0;
    f.intrinsics = CameraIntrinsics::KinectV1(16, 12);
    f.depth = DepthImage(16, 12, 1, 0.0f);
    f.rgb = RgbImage(16, 12, 3, 0);
    for (int v = 0; v < 12; ++v) {
      for (int u = 0; u < 16; ++u) {
        f.depth.at(u, v) = (u + v + i) % 7 == 0 ? 0.0f : 0.5f + 0.0371f * (u * 12 + v) + 0.01f * i;
        for (int c = 0; c < 3; ++c) f.rgb.at(u, v, c) = static_cast<uint8_t>((u * 17 + v * 5 + c * 80 + i * 3) % 256);
      }
    }
    frames.push_back(f);
    Pose T = Pose::Identity();
    T.linear() = Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d(0.2, 1.0, 0.1).normalized()).toRotationMatrix();
    T.translation() = Eigen::Vector3d(0.1 * i, -0.05 * i, 1.0 + 0.01 * i);
    truth.push_back(StampedPose::FromPose(std::strtod(tum_internal::FormatTimestamp(f.timestamp_s).c_str(), nullptr), T));
  }
  return InMemoryFrameSource("synthetic", frames, truth);
}

void WriteTextFile(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

TEST(TumFolderTest, WriteReadRoundTripIsExact) {
  const fs::path dir = FreshTempDir("tum_round_trip") / "seq";
  InMemoryFrameSource source = TumSyntheticSource(5);
  size_t progress_calls = 0;
  TumWriteOptions options;
  options.progress = [&](size_t done, size_t total) { progress_calls += (total == 5 && done >= 1 && done <= 5); };
  ASSERT_TRUE(WriteTumFolder(source, dir.string(), options).ok());
  EXPECT_EQ(progress_calls, 5u);
  for (const char* f : {"rgb.txt", "depth.txt", "groundtruth.txt", "camera.yaml"}) EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_TRUE(fs::exists(dir / "rgb" / "1305031102.175304.png"));
  const auto read = TumFolderSource::Open(dir.string());
  ASSERT_TRUE(read.ok()) << read.status().message();
  TumFolderSource& back = **read;
  EXPECT_EQ(back.Name(), "seq");
  ASSERT_EQ(back.size(), 5u);
  ASSERT_EQ(back.GroundTruth().size(), 5u);
  for (size_t i = 0; i < 5; ++i) {
    const SequenceFrame a = source.Frame(i).value();
    const Result<SequenceFrame> b = back.Frame(i);
    ASSERT_TRUE(b.ok()) << b.status().message();
    EXPECT_NEAR(b->timestamp_s, a.timestamp_s, 5e-7);
    EXPECT_EQ(b->intrinsics.width, 16);
    EXPECT_EQ(b->intrinsics.fx, a.intrinsics.fx);
    EXPECT_EQ(b->intrinsics.cx, a.intrinsics.cx);
    EXPECT_EQ(b->rgb.data, a.rgb.data);
    for (size_t p = 0; p < a.depth.data.size(); ++p) {
      // Exact to the format's unit: the depth read back is round(z * 5000) / 5000.
      EXPECT_EQ(b->depth.data[p], static_cast<float>(std::round(a.depth.data[p] * 5000.0) / 5000.0)) << p;
      EXPECT_LE(std::abs(b->depth.data[p] - a.depth.data[p]), 0.5f / 5000 + 1e-6f);
    }
    const StampedPose& ga = source.GroundTruth()[i];
    const StampedPose& gb = back.GroundTruth()[i];
    EXPECT_EQ(gb.timestamp_s, ga.timestamp_s);
    EXPECT_EQ(gb.translation, ga.translation);
    EXPECT_EQ(gb.rotation.coeffs(), ga.rotation.coeffs());
  }
}

TEST(TumFolderTest, DepthPngHoldsFiveThousandUnitsPerMetre) {
  const fs::path dir = FreshTempDir("tum_units") / "plane";
  SequenceFrame f;
  f.intrinsics = CameraIntrinsics::KinectV1(16, 12);
  f.depth = DepthImage(16, 12, 1, 1.5f);  // a fronto-parallel plane 1.5 m away
  f.depth.at(3, 4) = 0.0f;                // no return
  f.depth.at(5, 6) = 20.0f;               // beyond the 16-bit range (13.1 m): no return
  f.rgb = RgbImage(16, 12, 3, 100);
  InMemoryFrameSource source("plane", {f});
  ASSERT_TRUE(WriteTumFolder(source, dir.string()).ok());
  const cv::Mat png = cv::imread((dir / "depth" / "0.000000.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(png.type(), CV_16UC1);
  EXPECT_EQ(png.at<uint16_t>(0, 0), 7500);
  EXPECT_EQ(png.at<uint16_t>(11, 15), 7500);
  EXPECT_EQ(png.at<uint16_t>(4, 3), 0);
  EXPECT_EQ(png.at<uint16_t>(6, 5), 0);
  const cv::Mat rgb = cv::imread((dir / "rgb" / "0.000000.png").string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(rgb.type(), CV_8UC3);
}

TEST(TumFolderTest, AssociatesNearestWithinTwentyMillisecondsAndInterpolatesGroundTruth) {
  const fs::path dir = FreshTempDir("tum_assoc");
  fs::create_directories(dir / "rgb");
  fs::create_directories(dir / "depth");
  // rgb at 0.00, 0.10, 0.20, 0.30; depth 5 ms late except the third (30 ms: unmatched) and a spare one.
  WriteTextFile(dir / "rgb.txt", "# color\n0.000 rgb/a.png\n0.100 rgb/b.png\n0.200 rgb/c.png\n0.300 rgb/d.png\n");
  WriteTextFile(dir / "depth.txt", "0.005 depth/a.png\n0.090 depth/x.png\n0.105 depth/b.png\n0.230 depth/c.png\n0.305 depth/d.png\n");
  // Ground truth from 0.05 s to 0.25 s: rgb frames at 0.10 and 0.30 -> only 0.10 covered.
  WriteTextFile(dir / "groundtruth.txt", "0.05 0 0 0 0 0 0 1\n0.15 1 2 0 0 0 0.7071067811865476 0.7071067811865476\n0.25 1 2 0 0 0 0.7071067811865476 0.7071067811865476\n");
  const auto source = TumFolderSource::Open(dir.string());
  ASSERT_TRUE(source.ok()) << source.status().message();
  const auto& pairs = (*source)->pairs();
  ASSERT_EQ(pairs.size(), 3u);
  EXPECT_EQ(pairs[0].second.file, "depth/a.png");
  EXPECT_EQ(pairs[1].second.file, "depth/b.png");  // 5 ms beats the 10 ms of x.png
  EXPECT_EQ(pairs[2].first.file, "rgb/d.png");
  EXPECT_FALSE((*source)->GroundTruthAt(0).has_value());  // 0.00 < 0.05
  ASSERT_TRUE((*source)->GroundTruthAt(1).has_value());
  EXPECT_FALSE((*source)->GroundTruthAt(2).has_value());  // 0.30 > 0.25
  const Pose mid = *(*source)->GroundTruthAt(1);  // halfway: (0.5, 1, 0), 45 degrees about z
  EXPECT_NEAR(mid.translation().x(), 0.5, 1e-12);
  EXPECT_NEAR(mid.translation().y(), 1.0, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(mid.linear()).angle(), 3.14159265358979 / 4, 1e-9);
  ASSERT_EQ((*source)->GroundTruth().size(), 1u);
  EXPECT_EQ((*source)->GroundTruth()[0].timestamp_s, 0.1);
}

TEST(TumFolderTest, UserFolderIsFoundUnderTheDataRoot) {
  const fs::path root = FreshTempDir("tum_data_root");
  InMemoryFrameSource source = TumSyntheticSource(3);
  ASSERT_TRUE(WriteTumFolder(source, (root / "tum" / "my_recording").string()).ok());
  const char* old = std::getenv("PERCEPTBENCH_DATA");
  const std::string saved = old != nullptr ? old : "";
  ::setenv("PERCEPTBENCH_DATA", root.c_str(), 1);
  const auto found = OpenTumFolderUnderDataRoot("tum/my_recording");
  const auto missing = OpenTumFolderUnderDataRoot("tum/not_there");
  if (old != nullptr) {
    ::setenv("PERCEPTBENCH_DATA", saved.c_str(), 1);
  } else {
    ::unsetenv("PERCEPTBENCH_DATA");
  }
  ASSERT_TRUE(found.ok()) << found.status().message();
  EXPECT_EQ((*found)->size(), 3u);
  EXPECT_EQ((*found)->Name(), "my_recording");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("tum/not_there"), std::string::npos) << missing.status().message();
}

TEST(TumFolderTest, MissingOrEightBitDepthFailsThatFrameOnly) {
  const fs::path dir = FreshTempDir("tum_bad_depth") / "seq";
  InMemoryFrameSource source = TumSyntheticSource(4);
  ASSERT_TRUE(WriteTumFolder(source, dir.string()).ok());
  auto opened = TumFolderSource::Open(dir.string());
  ASSERT_TRUE(opened.ok());
  TumFolderSource& s = **opened;
  const fs::path missing = dir / s.pairs()[1].second.file, eight_bit = dir / s.pairs()[2].second.file;
  fs::remove(missing);
  ASSERT_TRUE(cv::imwrite(eight_bit.string(), cv::Mat(12, 16, CV_8UC1, cv::Scalar(40))));
  EXPECT_TRUE(s.Frame(0).ok());
  const Result<SequenceFrame> gone = s.Frame(1), narrow = s.Frame(2);
  ASSERT_FALSE(gone.ok());
  EXPECT_NE(gone.status().message().find(missing.string()), std::string::npos) << gone.status().message();
  ASSERT_FALSE(narrow.ok());
  EXPECT_NE(narrow.status().message().find(eight_bit.string()), std::string::npos) << narrow.status().message();
  EXPECT_NE(narrow.status().message().find("not 16-bit"), std::string::npos) << narrow.status().message();
  EXPECT_TRUE(s.Frame(3).ok());
}

TEST(TumFolderTest, MalformedListLineNamesFileAndLine) {
  const fs::path dir = FreshTempDir("tum_malformed");
  WriteTextFile(dir / "depth.txt", "0.0 depth/a.png\n");
  const std::pair<std::string, std::string> cases[] = {
      {"# c\n0.0 rgb/a.png\n0.1 rgb/b.png extra\n", ":3: expected 2 columns"},
      {"0.0 rgb/a.png\nabc rgb/b.png\n", ":2: timestamp: not a finite number: 'abc'"},
      {"0.2 rgb/a.png\n0.1 rgb/b.png\n", ":2: timestamp 0.1 is not after"},
      {"0.0 ../outside.png\n", ":1: file name '../outside.png' leaves the folder"},
      {"0.0 /etc/passwd\n", ":1: file name '/etc/passwd' is absolute"},
  };
  for (const auto& [text, expected] : cases) {
    WriteTextFile(dir / "rgb.txt", text);
    const auto s = TumFolderSource::Open(dir.string());
    ASSERT_FALSE(s.ok()) << text;
    EXPECT_EQ(s.status().code(), StatusCode::kInvalidInput);
    EXPECT_NE(s.status().message().find((dir / "rgb.txt").string() + expected), std::string::npos)
        << s.status().message();
  }
  WriteTextFile(dir / "rgb.txt", "0.0 rgb/a.png\n");
  WriteTextFile(dir / "camera.yaml", "fx: 500\nfy: 500\ncx: 7.5\ncy: 5.5\nfocal: 3\n");
  const auto bad_camera = TumFolderSource::Open(dir.string());
  ASSERT_FALSE(bad_camera.ok());
  EXPECT_NE(bad_camera.status().message().find("camera.yaml:5: focal: unknown key"), std::string::npos)
      << bad_camera.status().message();
}

TEST(TumFolderTest, FolderWithoutFramesIsAnErrorNamingIt) {
  const fs::path dir = FreshTempDir("tum_empty");
  const auto no_lists = TumFolderSource::Open(dir.string());
  ASSERT_FALSE(no_lists.ok());
  EXPECT_EQ(no_lists.status().code(), StatusCode::kNotFound);
  EXPECT_NE(no_lists.status().message().find((dir / "rgb.txt").string()), std::string::npos);
  WriteTextFile(dir / "rgb.txt", "# nothing\n");
  WriteTextFile(dir / "depth.txt", "0.5 depth/a.png\n");
  const auto none = TumFolderSource::Open(dir.string());
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.status().message().find(dir.string() + ": no frames"), std::string::npos) << none.status().message();
  const auto absent = TumFolderSource::Open((dir / "nope").string());
  ASSERT_FALSE(absent.ok());
  EXPECT_NE(absent.status().message().find("nope: no such folder"), std::string::npos);
}

TEST(TumFolderTest, WriterLeavesNothingBehindOnAFailedFrameAndKeepsForeignFolders) {
  const fs::path parent = FreshTempDir("tum_atomic");
  std::vector<SequenceFrame> frames(2);
  for (auto& f : frames) {
    f.intrinsics = CameraIntrinsics::KinectV1(16, 12);
    f.depth = DepthImage(16, 12, 1, 1.0f);
    f.rgb = RgbImage(16, 12, 3, 9);
  }
  frames[1].timestamp_s = 0.1;
  frames[1].rgb = RgbImage();  // the TUM layout needs both images
  InMemoryFrameSource bad("bad", frames);
  const Status s = WriteTumFolder(bad, (parent / "out").string());
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("bad: frame 1"), std::string::npos) << s.message();
  EXPECT_TRUE(fs::is_empty(parent)) << "no output folder and no temporary folder";
  fs::create_directories(parent / "mine");
  WriteTextFile(parent / "mine" / "notes.txt", "keep");
  frames.pop_back();
  InMemoryFrameSource good("good", frames);
  const Status foreign = WriteTumFolder(good, (parent / "mine").string());
  ASSERT_FALSE(foreign.ok());
  EXPECT_TRUE(fs::exists(parent / "mine" / "notes.txt"));
  ASSERT_TRUE(WriteTumFolder(good, (parent / "tum").string()).ok());
  ASSERT_TRUE(WriteTumFolder(good, (parent / "tum").string() + "/").ok()) << "a TUM folder is replaced";
  EXPECT_EQ(std::distance(fs::directory_iterator(parent), fs::directory_iterator()), 2) << "mine and tum only";
  EXPECT_EQ(TumFolderSource::Open((parent / "tum").string()).value()->size(), 1u);
}

}  // namespace
}  // namespace perceptbench
