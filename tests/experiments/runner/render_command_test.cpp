// `perceptbench render` through CommandRender: one file set per view whatever the mesh's name, and a
// stop request (SIGINT/SIGTERM in the CLI) ends it early with exit 130.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <set>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "datasets/core/atomic_file.h"
#include "experiments/runner/commands.h"

namespace perceptbench::experiments {
namespace {

namespace fs = std::filesystem;

class RenderCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pb_render_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A 10 cm cube as OBJ, named `stem`.obj, its coordinates in metres times `unit` (1000: millimetres);
  // options render 12 yaw-ring views of 32x32 pixels.
  CliOptions CubeOptions(const std::string& stem, double unit = 1.0) {
    const std::string mesh = (dir_ / (stem + ".obj")).string();
    std::string text;
    for (const char* corner : {"- - -", "+ - -", "+ + -", "- + -", "- - +", "+ - +", "+ + +", "- + +"}) {
      text += "v";
      for (int k = 0; k < 3; ++k) text += " " + std::to_string((corner[2 * k] == '+' ? 0.05 : -0.05) * unit);
      text += "\n";
    }
    text += "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
    EXPECT_TRUE(WriteFileAtomic(mesh, text).ok());
    CliOptions o;
    o.render_mesh = mesh;
    o.render_views = "yaw_ring";
    o.render_count = 12;
    o.render_radius_m = 0.5;
    o.render_width = 32;
    o.render_height = 32;
    o.render_out = (dir_ / "out").string();
    return o;
  }
  std::set<std::string> DepthFiles() const {
    std::set<std::string> out;
    if (!fs::exists(dir_ / "out")) return out;
    for (const auto& e : fs::directory_iterator(dir_ / "out")) {
      const std::string name = e.path().filename().string();
      if (name.size() > 10 && name.substr(name.size() - 10) == "_depth.png") out.insert(name);
    }
    return out;
  }

  fs::path dir_;
};

TEST_F(RenderCommandTest, LongMeshStemStillWritesOneFileSetPerView) {
  const std::string stem(56, 'a');
  ASSERT_EQ(CommandRender(CubeOptions(stem)), 0);
  const auto files = DepthFiles();
  EXPECT_EQ(files.size(), 12u);
  EXPECT_EQ(files.count(stem + "_view011_depth.png"), 1u);
}

TEST_F(RenderCommandTest, MeshNameThatIsNotSnakeCaseGetsADerivedId) {
  CliOptions o = CubeOptions("Bunny-v2");
  o.render_count = 2;
  ASSERT_EQ(CommandRender(o), 0);
  EXPECT_EQ(DepthFiles(), (std::set<std::string>{"bunny_v2_view000_depth.png", "bunny_v2_view001_depth.png"}));
}

TEST_F(RenderCommandTest, EmptyOutIsBadInputAndWritesNothing) {
  CliOptions o = CubeOptions("cube");
  o.render_out = "";
  const fs::path cwd = fs::current_path();
  fs::create_directories(dir_ / "cwd");
  fs::current_path(dir_ / "cwd");
  const int code = CommandRender(o);
  fs::current_path(cwd);
  EXPECT_EQ(code, 2);
  EXPECT_TRUE(fs::is_empty(dir_ / "cwd"));
}

// The centre pixel's depth (metres) of <out>/<id>_view000_depth.png (0.1 mm units, 0 = no return).
double CentreDepthM(const fs::path& out, const std::string& id) {
  const cv::Mat depth = cv::imread((out / (id + "_view000_depth.png")).string(), cv::IMREAD_UNCHANGED);
  return depth.empty() ? -1.0 : depth.at<uint16_t>(depth.rows / 2, depth.cols / 2) * 1e-4;
}

TEST_F(RenderCommandTest, UnitsAndScaleReadAMillimetreMeshInMetres) {
  CliOptions metres = CubeOptions("cube_m");
  metres.render_count = 1;
  ASSERT_EQ(CommandRender(metres), 0);
  const double expected = CentreDepthM(dir_ / "out", "cube_m");
  ASSERT_GT(expected, 0.4);  // the near side of the 10 cm cube, seen from 0.5 m
  ASSERT_LT(expected, 0.46);
  // The same cube written in millimetres (or centimetres) and read with --units or --scale renders the same.
  for (const auto& [units, scale] : std::vector<std::pair<std::string, double>>{{"mm", 0}, {"", 0.001}}) {
    SCOPED_TRACE(units + " " + std::to_string(scale));
    CliOptions o = CubeOptions("cube_mm", 1000.0);
    o.render_count = 1;
    o.render_units = units;
    o.render_scale = scale;
    ASSERT_EQ(CommandRender(o), 0);
    EXPECT_NEAR(CentreDepthM(dir_ / "out", "cube_mm"), expected, 2e-4);
  }
  CliOptions o = CubeOptions("cube_cm", 100.0);
  o.render_count = 1;
  o.render_units = "cm";
  ASSERT_EQ(CommandRender(o), 0);
  EXPECT_NEAR(CentreDepthM(dir_ / "out", "cube_cm"), expected, 2e-4);

  CliOptions as_metres = CubeOptions("cube_big", 1000.0);  // no units: a 100 m cube, with a warning
  as_metres.render_count = 1;
  testing::internal::CaptureStderr();
  ASSERT_EQ(CommandRender(as_metres), 0);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("largest bounding-box side is 100 m at the default units (metres); pass --units mm"),
            std::string::npos)
      << err;

  CliOptions bad = CubeOptions("cube_mm", 1000.0);
  bad.render_units = "furlong";
  EXPECT_EQ(CommandRender(bad), 2);
  bad.render_units = "mm";
  bad.render_scale = 0.001;
  EXPECT_EQ(CommandRender(bad), 2);  // not both
}

TEST_F(RenderCommandTest, StopRequestEndsRenderWithExit130) {
  std::atomic<bool> stop{true};
  CliOptions o = CubeOptions("cube");
  o.stop = &stop;
  EXPECT_EQ(CommandRender(o), 130);
  EXPECT_EQ(DepthFiles().size(), 0u);
}

}  // namespace
}  // namespace perceptbench::experiments
