#include "datasets/cache/content_cache.h"

#include <gtest/gtest.h>

#include <set>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <thread>

#include "datasets/cache/cache_key.h"
#include "datasets/cache/view_codec.h"
#include "datasets/core/atomic_file.h"
#include "datasets/procedural/primitives.h"
#include "tests/support/test_support.h"

namespace perceptbench {
namespace {

namespace fs = std::filesystem;

RenderedView MakeView() {
  RenderedView v;
  v.intrinsics = CameraIntrinsics::KinectV1(32, 24);
  v.T_world_cam = Pose(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()));
  v.T_world_cam.translation() = Eigen::Vector3d(0.1, 0.2, 1.3);
  v.depth = DepthImage(32, 24, 1, 0.0f);
  v.rgb = RgbImage(32, 24, 3, 0);
  v.mask = MaskImage(32, 24, 1, 0);
  for (size_t i = 0; i < v.depth.data.size(); ++i) {
    v.depth.data[i] = 0.5f + 0.001f * i;
    v.mask.data[i] = static_cast<uint16_t>(i % 3);
  }
  for (size_t i = 0; i < v.rgb.data.size(); ++i) v.rgb.data[i] = static_cast<uint8_t>(i * 7);
  return v;  // normals left empty, as when options.normals is false
}

// The key for a render of `model_file` with the given parameters.
std::string KeyFor(const std::string& model_file, const RenderOptions& options, const std::string& sensor,
                   uint64_t seed, const std::string& renderer) {
  CacheKey k;
  k.model_digests = {ModelFileDigest(model_file).value()};
  k.render_params = CanonicalRenderRequest(CameraIntrinsics::KinectV1(), Pose::Identity(),
                                           {{k.model_digests[0], Pose::Identity(), 1}}, options);
  k.sensor_params = sensor;
  k.seed = seed;
  k.renderer_version = renderer;
  return k.Hex();
}

TEST(ContentCacheTest, HitAfterPutAndMissOnAnyChangedInput) {
  const fs::path d = test_support::FreshTempDir("cache_keys");
  const std::string model = (d / "model.obj").string();
  ASSERT_TRUE(WriteFileAtomic(model, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").ok());
  ContentCache cache((d / "cache").string());
  const RenderOptions opts;
  const std::string key = KeyFor(model, opts, "kinect sigma=1", 42, "osmesa/1");
  EXPECT_EQ(key.size(), 64u);
  const std::string payload = SerializeRenderedView(MakeView());
  auto miss = cache.Get(key);
  ASSERT_TRUE(miss.ok());
  EXPECT_FALSE(miss->has_value());
  ASSERT_TRUE(cache.Put(key, payload).ok());
  auto hit = cache.Get(key);
  ASSERT_TRUE(hit.ok());
  ASSERT_TRUE(hit->has_value());
  EXPECT_EQ(**hit, payload);
  EXPECT_EQ(cache.hits(), 1u);

  // One byte of the model.
  ASSERT_TRUE(WriteFileAtomic(model, "v 0 0 0\nv 1 0 0\nv 0 2 0\nf 1 2 3\n").ok());
  const std::string k_model = KeyFor(model, opts, "kinect sigma=1", 42, "osmesa/1");
  ASSERT_TRUE(WriteFileAtomic(model, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").ok());
  EXPECT_EQ(KeyFor(model, opts, "kinect sigma=1", 42, "osmesa/1"), key) << "same inputs, same key";
  // One render parameter.
  RenderOptions other = opts;
  other.z_far_m = 20.000000000001;
  const std::string k_param = KeyFor(model, other, "kinect sigma=1", 42, "osmesa/1");
  // Sensor parameters, seed, renderer version.
  const std::string k_sensor = KeyFor(model, opts, "kinect sigma=2", 42, "osmesa/1");
  const std::string k_seed = KeyFor(model, opts, "kinect sigma=1", 43, "osmesa/1");
  const std::string k_renderer = KeyFor(model, opts, "kinect sigma=1", 42, "osmesa/2");
  for (const std::string& k : {k_model, k_param, k_sensor, k_seed, k_renderer}) {
    EXPECT_NE(k, key);
    auto r = cache.Get(k);
    ASSERT_TRUE(r.ok());
    EXPECT_FALSE(r->has_value());
  }
  fs::remove_all(d);
}

TEST(ContentCacheTest, LightColourAndTextureFilteringChangeTheRequestOnlyWhenSet) {
  const CanonicalRenderItem item{std::string(64, 'a'), Pose::Identity(), 1};
  auto text = [&](const RenderOptions& o) {
    return CanonicalRenderRequest(CameraIntrinsics::KinectV1(), Pose::Identity(), {item}, o);
  };
  const std::string plain = text({});
  EXPECT_EQ(plain.find("light_rgb"), std::string::npos) << "defaults keep the keys of earlier requests";
  EXPECT_EQ(plain.find_first_not_of("0123456789.e+- ", plain.rfind("ambient ") + 8), std::string::npos)
      << "the ambient value ends the text: " << plain;
  RenderOptions tinted, nearest, anisotropic;
  tinted.light_rgb.z() = 0.5f;
  nearest.texture_filter = TextureFilter::kNearest;
  anisotropic.max_anisotropy = 8;
  const std::set<std::string> texts = {plain, text(tinted), text(nearest), text(anisotropic)};
  EXPECT_EQ(texts.size(), 4u);
}

TEST(ContentCacheTest, MeshDigestSeesEveryCoordinateBit) {
  Mesh a = procedural::MakeBox(0.1, 0.2, 0.3);
  Mesh b = a;
  EXPECT_EQ(MeshDigest(a), MeshDigest(b));
  b.vertices[5].x() = std::nextafter(b.vertices[5].x(), 1.0f);
  EXPECT_NE(MeshDigest(a), MeshDigest(b));
  Mesh c = a;
  c.colors.assign(c.vertices.size(), Eigen::Vector3f(0.5f, 0.5f, 0.5f));
  EXPECT_NE(MeshDigest(a), MeshDigest(c));
}

TEST(ContentCacheTest, CorruptOrTruncatedBlobIsAMissAndIsRecomputed) {
  const fs::path d = test_support::FreshTempDir("cache_corrupt");
  ContentCache cache(d.string());
  const std::string key(64, 'a');
  const std::string payload = SerializeRenderedView(MakeView());
  ASSERT_TRUE(cache.Put(key, payload).ok());
  const std::string path = cache.PathFor(key);
  std::string blob = ReadFile(path).value();
  // Flip one payload bit.
  blob[blob.size() / 2] ^= 0x01;
  ASSERT_TRUE(WriteFileAtomic(path, blob).ok());
  auto r = cache.Get(key);
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r->has_value());
  EXPECT_EQ(cache.corrupt(), 1u);
  EXPECT_FALSE(fs::exists(path)) << "corrupt entry must be removed";
  // Recompute and store: a hit again.
  ASSERT_TRUE(cache.Put(key, payload).ok());
  ASSERT_TRUE(cache.Get(key)->has_value());
  // Truncated.
  blob = ReadFile(path).value();
  ASSERT_TRUE(WriteFileAtomic(path, blob.substr(0, blob.size() - 1)).ok());
  EXPECT_FALSE(cache.Get(key)->has_value());
  // A valid blob of another key renamed into place.
  const std::string key2(64, 'b');
  ASSERT_TRUE(cache.Put(key2, "other").ok());
  fs::create_directories(fs::path(path).parent_path());
  fs::copy_file(cache.PathFor(key2), path, fs::copy_options::overwrite_existing);
  EXPECT_FALSE(cache.Get(key)->has_value());
  // A corrupt entry is overwritten by Put (a valid one is not).
  ASSERT_TRUE(cache.Put(key, payload).ok());
  EXPECT_EQ(**cache.Get(key), payload);
  ASSERT_TRUE(cache.Put(key, "different bytes").ok());
  EXPECT_EQ(**cache.Get(key), payload) << "entries are immutable";
  EXPECT_FALSE(cache.Get("not-hex").ok());
  EXPECT_FALSE(cache.Put("ABCDEF0123456789", "x").ok());
  fs::remove_all(d);
}

TEST(ContentCacheTest, TwoProcessesWritingOneKeyLeaveOneValidEntry) {
  const fs::path d = test_support::FreshTempDir("cache_concurrent");
  const std::string key(64, 'c');
  std::string payload(1 << 18, '\0');
  for (size_t i = 0; i < payload.size(); ++i) payload[i] = static_cast<char>(i * 31);
  pid_t kids[2];
  for (pid_t& kid : kids) {
    kid = ::fork();
    ASSERT_GE(kid, 0);
    if (kid == 0) {
      ContentCache cache(d.string());
      int bad = 0;
      for (int i = 0; i < 10; ++i) {
        // Remove and rewrite so that both writers race on the rename, and read in between.
        ::unlink(cache.PathFor(key).c_str());
        if (!cache.Put(key, payload).ok()) ++bad;
        auto r = cache.Get(key);
        if (!r.ok() || (r->has_value() && **r != payload)) ++bad;
      }
      ::_exit(bad == 0 ? 0 : 1);
    }
  }
  for (pid_t kid : kids) {
    int status = 0;
    ASSERT_EQ(::waitpid(kid, &status, 0), kid);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  ContentCache cache(d.string());
  auto r = cache.Get(key);
  ASSERT_TRUE(r.ok());
  // The last unlink may have come after the last Put; then Put once more.
  if (!r->has_value()) {
    ASSERT_TRUE(cache.Put(key, payload).ok());
    r = cache.Get(key);
  }
  ASSERT_TRUE(r->has_value());
  EXPECT_EQ(**r, payload);
  size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(d)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && name != "CACHEDIR.TAG" && name != "access.log") {
      ++files;
      EXPECT_EQ(e.path().extension(), ".blob") << "temp file left: " << e.path();
    }
  }
  EXPECT_EQ(files, 1u);
  fs::remove_all(d);
}

TEST(ViewCodecTest, RoundTripIsExactAndBadBytesAreRejected) {
  const RenderedView v = MakeView();
  const std::string bytes = SerializeRenderedView(v);
  auto back = DeserializeRenderedView(bytes);
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->intrinsics.width, 32);
  EXPECT_DOUBLE_EQ(back->intrinsics.fx, v.intrinsics.fx);
  EXPECT_EQ(back->T_world_cam.matrix(), v.T_world_cam.matrix());
  EXPECT_EQ(back->depth.data, v.depth.data);
  EXPECT_EQ(back->rgb.data, v.rgb.data);
  EXPECT_EQ(back->mask.data, v.mask.data);
  EXPECT_TRUE(back->normals.empty());
  EXPECT_FALSE(DeserializeRenderedView(bytes.substr(0, bytes.size() - 1)).ok());
  EXPECT_FALSE(DeserializeRenderedView(bytes + "x").ok());
  EXPECT_FALSE(DeserializeRenderedView("PBRV").ok());
  EXPECT_FALSE(DeserializeRenderedView("nope").ok());
  for (size_t len = 0; len < 200; ++len) (void)DeserializeRenderedView(std::string_view(bytes).substr(0, len));
  std::string huge = bytes;
  const int32_t big = 1 << 30;
  std::memcpy(&huge[4 + 4 + 8 + 32 + 128], &big, 4);  // depth width
  EXPECT_FALSE(DeserializeRenderedView(huge).ok());
}

// Sum of the sizes of every *.blob file under `dir`, by a plain directory walk.
uint64_t BlobBytesOnDisk(const fs::path& dir) {
  uint64_t bytes = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().extension() == ".blob") bytes += e.file_size();
  }
  return bytes;
}

// A 64-digit key for entry `i` of an eviction test.
std::string EvictionKey(int i) {
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016x", i);
  return std::string(48, 'e') + buf;
}

TEST(ContentCacheTest, EvictionKeepsTheCapAndDropsTheLeastRecentlyUsedFirst) {
  const fs::path d = test_support::FreshTempDir("cache_evict");
  constexpr uint64_t kCap = 1 << 20;                 // 1 MiB
  const std::string payload(100 * 1024, 'p');       // ~10 entries fit
  ContentCache cache(d.string(), kCap);
  ASSERT_TRUE(cache.Put(EvictionKey(0), payload).ok());
  ASSERT_TRUE(cache.Put(EvictionKey(1), payload).ok());
  for (int i = 2; i < 40; ++i) {
    // Entry 0 is read before every Put: it stays the most recently used and must survive. The pauses
    // order the mtimes: file timestamps advance in kernel ticks (up to 10 ms), not nanoseconds.
    std::this_thread::sleep_for(std::chrono::milliseconds(12));
    ASSERT_TRUE(cache.Get(EvictionKey(0))->has_value()) << "entry 0 evicted before Put " << i;
    std::this_thread::sleep_for(std::chrono::milliseconds(12));
    ASSERT_TRUE(cache.Put(EvictionKey(i), payload).ok());
    EXPECT_LE(BlobBytesOnDisk(d), kCap) << "after Put " << i;
    EXPECT_TRUE(fs::exists(cache.PathFor(EvictionKey(i)))) << "the entry just written was evicted";
  }
  EXPECT_GT(cache.evicted(), 0u);
  EXPECT_FALSE(fs::exists(cache.PathFor(EvictionKey(1)))) << "the least recently used entry is still there";
  EXPECT_TRUE(fs::exists(d / "CACHEDIR.TAG"));
  // Unbounded (0) never evicts.
  const fs::path u = test_support::FreshTempDir("cache_unbounded");
  ContentCache unbounded(u.string());
  for (int i = 0; i < 15; ++i) ASSERT_TRUE(unbounded.Put(EvictionKey(i), payload).ok());
  EXPECT_GT(BlobBytesOnDisk(u), kCap);
  EXPECT_EQ(unbounded.evicted(), 0u);
  fs::remove_all(d);
  fs::remove_all(u);
}

TEST(ContentCacheTest, DestroyedCacheAppendsItsCountersToTheAccessLog) {
  const fs::path d = test_support::FreshTempDir("cache_access_log");
  {
    ContentCache cache(d.string());
    ASSERT_TRUE(cache.Put(EvictionKey(1), "one").ok());
    (void)cache.Get(EvictionKey(1));
    (void)cache.Get(EvictionKey(1));
    (void)cache.Get(EvictionKey(2));
  }
  const std::string log = ReadFile((d / "access.log").string()).value();
  EXPECT_NE(log.find(" hits=2 misses=1 corrupt=0 evicted=0 "), std::string::npos) << log;
  fs::remove_all(d);
}

}  // namespace
}  // namespace perceptbench
