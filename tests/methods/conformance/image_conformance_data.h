// Shared test images for the image-family conformance suites (local features, retrieval, 2D
// detection) and the OpenCV baselines' tests: seeded label artwork (datasets/textures/label_artwork.h),
// similarity warps with their exact pixel map, and patches pasted at a known box.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "datasets/core/image.h"
#include "experiments/evaluators/keypoint_metrics.h"
#include "methods/api/method_registry.h"
#include "methods/api/sample.h"

namespace perceptbench::testing {

/// Rich label artwork of width x height pixels for `seed` as a sample with id `id` (rgb only).
Sample ArtworkImageSample(const std::string& id, uint64_t seed, int width, int height);

/// A similarity warp about the image centre: rotation by angle_deg (counter-clockwise on screen),
/// uniform scale, then intensities x gain (clamped to 0..255). Out-of-image pixels are mid grey.
struct ImageWarp {
  double angle_deg = 0;
  double scale = 1;
  double gain = 1;
};

/// `image` warped by `warp` into an image of the same size (bilinear).
RgbImage WarpedImage(const RgbImage& image, const ImageWarp& warp);

/// Where pixel (u, v) of the unwarped image lands in the warped one (or back, with inverse = true);
/// nullopt outside the width x height image.
std::optional<evaluators::ImagePoint> WarpPoint(const ImageWarp& warp, int width, int height, bool inverse,
                                                const evaluators::ImagePoint& p);

/// `image` resized to width x height (area interpolation when shrinking, bilinear when enlarging).
RgbImage ResizedImage(const RgbImage& image, int width, int height);

/// `background` with `patch` copied over it, its top-left pixel at (x, y) (REQUIRES: inside, checked).
RgbImage PastedImage(const RgbImage& background, const RgbImage& patch, int x, int y);

/// `count` artworks (seeds first_seed, first_seed + 1, ...) of width x height pixels, labelled
/// "artwork_<seed>", ids "artwork_<seed>/view".
std::vector<LabeledSample> ArtworkDatabase(int count, uint64_t first_seed, int width, int height);

/// call(i) for every i in [0, n) on two threads (even i on one, odd i on the other); results by i.
template <class R, class F>
std::vector<R> CallOnTwoThreads(size_t n, const F& call) {
  std::vector<R> results(n);
  std::vector<std::thread> threads;
  for (size_t w = 0; w < 2; ++w) {
    threads.emplace_back([&, w] {
      for (size_t i = w; i < n; i += 2) results[i] = call(i);
    });
  }
  for (auto& t : threads) t.join();
  return results;
}

/// The params checks every method of a family passes: made with defaults it reports `name`; made
/// again from its ParamsJson it has the same params; an unknown key is an error naming the key.
template <class Interface>
void ExpectNameParamsRoundTripAndUnknownKeyError(const MethodRegistry<Interface>& registry, const std::string& name) {
  auto made = registry.Create(name, nlohmann::json::object());
  ASSERT_TRUE(made.ok()) << made.status().message();
  EXPECT_EQ(made.value()->Name(), name);
  auto again = registry.Create(name, made.value()->ParamsJson());
  ASSERT_TRUE(again.ok()) << again.status().message();
  EXPECT_EQ(again.value()->ParamsJson(), made.value()->ParamsJson());
  auto bad = registry.Create(name, nlohmann::json{{"no_such_key", 1}});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("no_such_key"), std::string::npos) << bad.status().message();
}

}  // namespace perceptbench::testing
