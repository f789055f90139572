// Descriptor values and the generic extraction cache: keys (sample id, extractor name, params), hits
// and misses, cached failures, one computation under concurrent lookups, and the LRU memory bound.
#include "methods/api/extraction_cache.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>
#include <vector>

namespace perceptbench {
namespace {

Sample CacheCloudSample(const std::string& id, int points) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGB>>();
  for (int i = 0; i < points; ++i) {
    pcl::PointXYZRGB p;
    p.x = float(i);
    p.y = 0.0f;
    p.z = 1.0f;
    cloud->push_back(p);
  }
  Sample s;
  s.id = id;
  s.cloud = cloud;
  return s;
}

// A descriptor of `bins` values: the point count times `scale`; fails on clouds under 2 points.
class CountingExtractor final : public DescriptorExtractor {
 public:
  CountingExtractor(float scale, size_t bins) : scale_(scale), bins_(bins) {}
  std::string Name() const override { return "counting"; }
  std::string ParamsKey() const override { return std::to_string(scale_) + "," + std::to_string(bins_); }
  Result<DescriptorPtr> Extract(const Sample& sample, StageTimes* times) const override {
    ++calls;
    ScopedStageTimer timer(times, "descriptor");
    if (sample.cloud->size() < 2) return InvalidInput("counting: sample \"" + sample.id + "\": too few points");
    return Share(Result<Descriptor>(Descriptor::Single(std::vector<float>(bins_, scale_ * sample.cloud->size()))));
  }
  mutable std::atomic<int> calls{0};

 private:
  float scale_;
  size_t bins_;
};

TEST(DescriptorTest, RowsAreRowMajorWithOptionalKeypoints) {
  Descriptor d = Descriptor::FromRows({{1, 2, 3}, {4, 5, 6}});
  EXPECT_EQ(d.rows(), 2u);
  EXPECT_EQ(d.dims, 3u);
  EXPECT_EQ(d.row(1)[0], 4.0f);
  EXPECT_EQ(d.ToRows(), (std::vector<std::vector<float>>{{1, 2, 3}, {4, 5, 6}}));
  EXPECT_TRUE(d.keypoints.empty());
  EXPECT_TRUE(Descriptor::FromRows({}).empty());

  Descriptor sift;
  Keypoint k;
  k.u = 10.5f;
  k.v = 3.0f;
  k.scale_px = 4.0f;
  sift.AppendRow({0.5f, 0.25f}, k);
  sift.AppendRow({0.0f, 1.0f}, k);
  EXPECT_EQ(sift.rows(), 2u);
  ASSERT_EQ(sift.keypoints.size(), 2u);
  EXPECT_EQ(sift.keypoints[1].u, 10.5f);
  EXPECT_TRUE(std::isnan(sift.keypoints[1].x));
  EXPECT_GE(ApproxBytes(sift), 4 * sizeof(float) + 2 * sizeof(Keypoint));
}

TEST(ExtractionCacheTest, ComputesOncePerSampleAndParams) {
  ExtractionCache cache;
  CountingExtractor a(1.0f, 4), b(2.0f, 4);
  const Sample s = CacheCloudSample("s", 5), t = CacheCloudSample("t", 7);
  StageTimes first, second;
  auto a1 = cache.Get(a, s, &first);
  auto a2 = cache.Get(a, s, &second);
  ASSERT_TRUE(a1.ok() && a2.ok());
  EXPECT_EQ(a1.value(), a2.value());  // the same shared value
  EXPECT_EQ(a1.value()->row(0)[0], 5.0f);
  EXPECT_TRUE(first.Has("descriptor"));    // a miss records the extractor's stages
  EXPECT_FALSE(second.Has("descriptor"));  // a hit none
  EXPECT_EQ(a.calls, 1);
  // Other params, other sample: other keys.
  EXPECT_EQ(cache.Get(b, s, nullptr).value()->row(0)[0], 10.0f);
  EXPECT_EQ(cache.Get(a, t, nullptr).value()->row(0)[0], 7.0f);
  EXPECT_EQ(cache.hits(), 1u);
  EXPECT_EQ(cache.misses(), 3u);
  EXPECT_EQ(cache.Stats().entries, 3u);
}

TEST(ExtractionCacheTest, FailuresAreCachedWithTheirMessage) {
  ExtractionCache cache;
  CountingExtractor a(1.0f, 4);
  const Sample tiny = CacheCloudSample("tiny", 1);
  auto once = cache.Get(a, tiny, nullptr);
  auto twice = cache.Get(a, tiny, nullptr);
  ASSERT_FALSE(once.ok());
  ASSERT_FALSE(twice.ok());
  EXPECT_EQ(once.status().code(), StatusCode::kInvalidInput);
  EXPECT_EQ(twice.status().message(), once.status().message());
  EXPECT_EQ(a.calls, 1);
}

TEST(ExtractionCacheTest, CachingExtractorServesTheInnerValues) {
  auto cache = std::make_shared<ExtractionCache>();
  auto inner = std::make_shared<const CountingExtractor>(3.0f, 2);
  const std::shared_ptr<const DescriptorExtractor> cached = WithCache<Descriptor>(inner, cache);
  EXPECT_EQ(cached->Name(), inner->Name());
  EXPECT_EQ(cached->ParamsKey(), inner->ParamsKey());
  EXPECT_EQ(WithCache(cached, cache), cached);  // not wrapped twice
  EXPECT_EQ(WithCache<Descriptor>(inner, nullptr), inner);
  const Sample s = CacheCloudSample("s", 4);
  for (int i = 0; i < 3; ++i) {
    auto d = cached->Extract(s, nullptr);
    ASSERT_TRUE(d.ok());
    EXPECT_EQ(d.value()->values, inner->Extract(s, nullptr).value()->values);
  }
  EXPECT_EQ(cache->misses(), 1u);
  EXPECT_EQ(cache->hits(), 2u);
}

TEST(ExtractionCacheTest, ConcurrentLookupsOfOneKeyComputeOnce) {
  ExtractionCache cache;
  CountingExtractor a(1.0f, 64);
  std::vector<Sample> samples;
  for (int i = 0; i < 8; ++i) samples.push_back(CacheCloudSample("s" + std::to_string(i), 10 + i));
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&]() {
      for (int round = 0; round < 50; ++round) {
        for (const Sample& s : samples) EXPECT_EQ(cache.Get(a, s, nullptr).value()->row(0)[0], float(s.cloud->size()));
      }
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(a.calls, 8);
  EXPECT_EQ(cache.misses(), 8u);
  EXPECT_EQ(cache.hits(), 4u * 50 * 8 - 8);
}

TEST(ExtractionCacheTest, TheMemoryBoundDropsTheLeastRecentlyUsed) {
  CountingExtractor a(1.0f, 1000);  // ~4 kB per value
  const Sample s0 = CacheCloudSample("s0", 2), s1 = CacheCloudSample("s1", 3), s2 = CacheCloudSample("s2", 4);
  ExtractionCache::Options options;
  options.max_bytes = 10000;  // room for two values
  ExtractionCache cache(options);
  ASSERT_TRUE(cache.Get(a, s0, nullptr).ok());
  ASSERT_TRUE(cache.Get(a, s1, nullptr).ok());
  ASSERT_TRUE(cache.Get(a, s0, nullptr).ok());  // s0 used last: s1 is the oldest
  EXPECT_EQ(cache.Stats().evictions, 0u);
  ASSERT_TRUE(cache.Get(a, s2, nullptr).ok());  // over the bound: s1 goes
  ExtractionCacheStats stats = cache.Stats();
  EXPECT_EQ(stats.evictions, 1u);
  EXPECT_EQ(stats.entries, 2u);
  EXPECT_LE(stats.bytes, options.max_bytes);
  const int calls = a.calls;
  EXPECT_EQ(cache.Get(a, s0, nullptr).value()->row(0)[0], 2.0f);  // kept
  EXPECT_EQ(a.calls, calls);
  EXPECT_EQ(cache.Get(a, s1, nullptr).value()->row(0)[0], 3.0f);  // recomputed, same value
  EXPECT_EQ(a.calls, calls + 1);

  // A value larger than the whole bound is returned but not kept (and does not flush the others).
  CountingExtractor big(1.0f, 100000);
  ASSERT_TRUE(cache.Get(big, s0, nullptr).ok());
  ASSERT_TRUE(cache.Get(big, s0, nullptr).ok());
  EXPECT_EQ(big.calls, 2);
  EXPECT_EQ(cache.Stats().entries, 2u);
}

TEST(ExtractionCacheTest, KeysNameTheExtractorAndAHashOfItsParams) {
  const std::string prefix = ExtractionCache::KeyPrefix("pcl_vfh", "{\"voxel_leaf_m\":0.005}");
  EXPECT_EQ(prefix.rfind("pcl_vfh\n", 0), 0u);
  EXPECT_EQ(prefix.size(), std::string("pcl_vfh\n").size() + 64 + 1);  // SHA-256 hex
  EXPECT_NE(prefix, ExtractionCache::KeyPrefix("pcl_vfh", "{\"voxel_leaf_m\":0.01}"));
}

}  // namespace
}  // namespace perceptbench
