#include "datasets/cache/view_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace perceptbench {
namespace {

// A 64 x 48 view shaped like a render: background (depth 0, mask 0, zero normals) around an object
// whose depth and normals vary smoothly, plus the float values a codec could get wrong.
RenderedView CodecTestView() {
  RenderedView v;
  v.intrinsics = CameraIntrinsics::KinectV1(64, 48);
  v.depth = DepthImage(64, 48, 1, 0.0f);
  v.rgb = RgbImage(64, 48, 3, 0);
  v.mask = MaskImage(64, 48, 1, 0);
  v.normals = NormalImage(64, 48, 3, 0.0f);
  for (int y = 12; y < 36; ++y) {
    for (int x = 16; x < 48; ++x) {
      const size_t i = static_cast<size_t>(y) * 64 + x;
      v.depth.data[i] = 0.8f + 0.0013f * x + 0.0007f * y * y;
      v.mask.data[i] = 2;
      for (int c = 0; c < 3; ++c) {
        v.rgb.data[i * 3 + c] = static_cast<uint8_t>(40 + x + 30 * c);
        v.normals.data[i * 3 + c] = std::sin(0.1f * x + c) * std::cos(0.05f * y);
      }
    }
  }
  v.depth.data[0] = std::numeric_limits<float>::quiet_NaN();
  v.depth.data[1] = -0.0f;
  v.depth.data[2] = std::numeric_limits<float>::infinity();
  v.depth.data[3] = std::numeric_limits<float>::denorm_min();
  return v;
}

// Bytes equal, so NaN payloads and the sign of zero count too.
template <typename T>
bool SameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

TEST(ViewCodecTest, CompressedViewsDecodeBitIdenticalAndSmaller) {
  const RenderedView v = CodecTestView();
  const std::string bytes = SerializeRenderedView(v);
  auto back = DeserializeRenderedView(bytes);
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_TRUE(SameBits(back->depth.data, v.depth.data));
  EXPECT_TRUE(SameBits(back->normals.data, v.normals.data));
  EXPECT_TRUE(SameBits(back->rgb.data, v.rgb.data));
  EXPECT_TRUE(SameBits(back->mask.data, v.mask.data));
  EXPECT_EQ(back->normals.channels, 3);
  const size_t raw = v.depth.data.size() * 4 + v.rgb.data.size() + v.mask.data.size() * 2 + v.normals.data.size() * 4;
  EXPECT_LT(bytes.size(), raw / 2) << "a mostly-background view should compress well";
}

// Version 1 (raw arrays) as the cache held them before compression: still read.
std::string RawVersion1(const RenderedView& v) {
  std::string out("PBRV", 4);
  auto put = [&](const void* p, size_t n) { out.append(static_cast<const char*>(p), n); };
  const uint32_t version = 1;
  put(&version, 4);
  put(&v.intrinsics.width, 4);
  put(&v.intrinsics.height, 4);
  for (double d : {v.intrinsics.fx, v.intrinsics.fy, v.intrinsics.cx, v.intrinsics.cy}) put(&d, 8);
  const Eigen::Matrix4d m = v.T_world_cam.matrix();
  put(m.data(), 128);
  auto image = [&](const auto& im) {
    put(&im.width, 4);
    put(&im.height, 4);
    put(&im.channels, 4);
    put(im.data.data(), im.data.size() * sizeof(im.data[0]));
  };
  image(v.depth);
  image(v.rgb);
  image(v.mask);
  image(v.normals);
  return out;
}

TEST(ViewCodecTest, ReadsVersion1AndRejectsDamagedFrames) {
  const RenderedView v = CodecTestView();
  auto old = DeserializeRenderedView(RawVersion1(v));
  ASSERT_TRUE(old.ok()) << old.status().message();
  EXPECT_TRUE(SameBits(old->depth.data, v.depth.data));
  EXPECT_TRUE(SameBits(old->normals.data, v.normals.data));

  const std::string bytes = SerializeRenderedView(v);
  const size_t depth_frame = 4 + 4 + 8 + 32 + 128 + 12 + 8;  // past the depth header and frame length
  std::string flipped = bytes;
  flipped[depth_frame + 20] ^= 0x5a;
  EXPECT_FALSE(DeserializeRenderedView(flipped).ok());
  std::string wrong_count = bytes;
  const int32_t w = 63;  // the frame holds 64 x 48 values
  std::memcpy(&wrong_count[4 + 4 + 8 + 32 + 128], &w, 4);
  EXPECT_FALSE(DeserializeRenderedView(wrong_count).ok());
  for (size_t len = 0; len < bytes.size(); len += 97) {
    EXPECT_FALSE(DeserializeRenderedView(std::string_view(bytes).substr(0, len)).ok()) << len;
  }
}

}  // namespace
}  // namespace perceptbench
