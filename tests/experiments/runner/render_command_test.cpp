// `perceptbench render` through CommandRender: one file set per view whatever the mesh's name, and a
// stop request (SIGINT/SIGTERM in the CLI) ends it early with exit 130.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <set>
#include <string>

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

  // A 10 cm cube as OBJ, named `stem`.obj; options render 12 yaw-ring views of 32x32 pixels.
  CliOptions CubeOptions(const std::string& stem) {
    const std::string mesh = (dir_ / (stem + ".obj")).string();
    EXPECT_TRUE(WriteFileAtomic(mesh,
                                "v -0.05 -0.05 -0.05\nv 0.05 -0.05 -0.05\nv 0.05 0.05 -0.05\nv -0.05 0.05 -0.05\n"
                                "v -0.05 -0.05 0.05\nv 0.05 -0.05 0.05\nv 0.05 0.05 0.05\nv -0.05 0.05 0.05\n"
                                "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
                                "f 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n")
                    .ok());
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

TEST_F(RenderCommandTest, StopRequestEndsRenderWithExit130) {
  std::atomic<bool> stop{true};
  CliOptions o = CubeOptions("cube");
  o.stop = &stop;
  EXPECT_EQ(CommandRender(o), 130);
  EXPECT_EQ(DepthFiles().size(), 0u);
}

}  // namespace
}  // namespace perceptbench::experiments
