// The bytes the OSMesa renderer produces for a fixed set of requests (textured and untextured meshes,
// every texture filter, normals, tinted light, several image sizes in a row), pinned as SHA-256 hashes:
// changes to the read-back and buffer handling must leave every output value as it is. The hashes were
// recorded on the GL named in kPinnedGl; another GL (driver, LLVM or CPU vector width) may round
// differently, so there the pinned comparison skips with a message and only the GL-independent checks run.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "datasets/core/sha256.h"
#include "datasets/procedural/primitives.h"
#include "datasets/textures/label_artwork.h"
#include "renderers/osmesa/osmesa_renderer.h"
#include "tests/renderers/osmesa/mesh_test_util.h"
#include "tests/renderers/osmesa/render_test_util.h"

namespace perceptbench {
namespace {

constexpr const char* kPinnedGl = "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa 22.3.6";

// A latitude-longitude sphere of radius 6 cm (20 rings x 40 segments) with rich label artwork.
Mesh BytesTexturedSphere() {
  Mesh m = testing::LatLongSphere(0.06, 20, 40);
  m.texture = std::make_shared<RgbImage>(
      textures::MakeLabelArtwork(textures::ArtworkStyle::kRich, 512, 256, 7).value());
  return m;
}

// A 10 x 6 x 4 cm box with a colour per vertex (a function of its position).
Mesh BytesColouredBox() {
  Mesh m = MakeBox(0.10, 0.06, 0.04);
  m.colors.clear();
  for (const Eigen::Vector3f& v : m.vertices) {
    m.colors.emplace_back(0.5f + 4 * v.x(), 0.5f + 6 * v.y(), 0.5f + 10 * v.z());
  }
  return m;
}

// Everything a view holds, as one hash: sizes, then depth, rgb, mask and normal bytes.
std::string ViewHash(const RenderedView& v) {
  std::string bytes;
  auto add = [&bytes](const auto& image) {
    const int header[3] = {image.width, image.height, image.channels};
    bytes.append(reinterpret_cast<const char*>(header), sizeof(header));
    bytes.append(reinterpret_cast<const char*>(image.data.data()), image.data.size() * sizeof(image.data[0]));
  };
  add(v.depth);
  add(v.rgb);
  add(v.mask);
  add(v.normals);
  return Sha256Hex(bytes);
}

struct BytesRequest {
  CameraIntrinsics k;
  Pose T_world_cam;
  std::vector<RenderItem> items;
  RenderOptions options;
};

// Requests in the order they are rendered: sizes change between them, so buffers of another size are
// reused or replaced; options switch rgb, mask and normals on and off.
std::vector<BytesRequest> BytesRequests(MeshHandle sphere, MeshHandle box) {
  const Pose front = LookAt({0.25, -0.1, 0.12}, {0, 0, 0}, {0, 0, 1});
  const Pose side = LookAt({-0.05, 0.3, 0.05}, {0, 0, 0}, {0, 0, 1});
  Pose box_pose = Pose::Identity();
  box_pose.translation() = Eigen::Vector3d(0.02, 0.09, -0.03);
  const std::vector<RenderItem> both = {{sphere, Pose::Identity(), 1}, {box, box_pose, 2}};
  std::vector<BytesRequest> out;
  auto add = [&out](CameraIntrinsics k, Pose T, std::vector<RenderItem> items, RenderOptions o) {
    out.push_back({k, T, std::move(items), o});
  };
  const CameraIntrinsics vga = CameraIntrinsics::KinectV1(640, 480), qvga = CameraIntrinsics::KinectV1(320, 240);
  RenderOptions o;
  add(vga, front, both, o);
  o.max_anisotropy = 16;
  add(vga, side, both, o);
  o = RenderOptions();
  o.texture_filter = TextureFilter::kNearest;
  o.normals = true;
  add(qvga, front, both, o);
  o = RenderOptions();
  o.texture_filter = TextureFilter::kBilinear;
  o.light_rgb = Eigen::Vector3f(1.2f, 0.8f, 0.5f);
  o.background_rgb = Eigen::Vector3f(0.1f, 0.2f, 0.3f);
  add(vga, side, both, o);
  o = RenderOptions();
  o.rgb = false;
  add(vga, front, both, o);
  o.mask = false;
  o.normals = true;
  add(CameraIntrinsics::KinectV1(160, 120), side, {{box, box_pose, 3}}, o);
  add(vga, front, {}, RenderOptions());
  return out;
}

class RenderBytesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    renderer_ = testing::MakeRenderer();
    ASSERT_NE(renderer_, nullptr);
    sphere_ = renderer_->Upload(BytesTexturedSphere()).value();
    box_ = renderer_->Upload(BytesColouredBox()).value();
  }
  std::unique_ptr<Renderer> renderer_;
  MeshHandle sphere_ = -1, box_ = -1;
};

TEST_F(RenderBytesTest, HashesOfFixedRequestsArePinned) {
  if (renderer_->Description().find(kPinnedGl) == std::string::npos) {
    GTEST_SKIP() << "hashes pinned on " << kPinnedGl << "; this GL is " << renderer_->Description();
  }
  const std::vector<std::string> pinned = {
      "aae2e7d23ad36670c3d56eeb20925d83c7b5ff0e125473047adae076ab386369",
      "ab8a9cb2f5236b6870fd687118ed7aeb9546d8dca77102d982b48eb76d688b64",
      "0f7a8226d0fe051fd5c5d96d2e498e21be6968dd0a31b098025397308b3bb226",
      "d41c58af4f35c0b60542f9c4e8167c0dfdfd9e0d885f2bcef4fc893578a6c947",
      "07d8e8addc6e595fb28d88e4202c68786eaa929353ab0f39f0c6cea70e76d5fd",
      "906b18c43d1ce91c7cdd3cee674f7faaa957c9303bda7c1b94d42fbc12c8d40f",
      "23db69805052f0651f96db364746dddf0412ac1046eae0f9182185c2e44820b8",
  };
  const std::vector<BytesRequest> requests = BytesRequests(sphere_, box_);
  ASSERT_EQ(pinned.size(), requests.size());
  for (size_t i = 0; i < requests.size(); ++i) {
    const BytesRequest& r = requests[i];
    auto view = renderer_->Render(r.k, r.T_world_cam, r.items, r.options);
    ASSERT_TRUE(view.ok()) << view.status().message();
    EXPECT_EQ(ViewHash(*view), pinned[i]) << "request " << i;
  }
}

}  // namespace
}  // namespace perceptbench
