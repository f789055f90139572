// Task family "local_features": an image (and optionally its registered depth) in, keypoints with
// float or binary descriptors out (SIFT, ORB, AKAZE; p02's SURF, p07's SIFT, p08's BRIEF / BASE). The
// features are a value behind the extractor interface of descriptor.h, so methods that match them
// (image retrieval, detection) take them through LocalFeatureExtractor and the per-run extraction
// cache (extraction_cache.h) without knowing how they are computed. PCL-free, OpenCV-free, JSON-free.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/status.h"
#include "methods/api/descriptor.h"
#include "methods/api/sample.h"
#include "methods/api/stage_times.h"

namespace perceptbench {

/// The element type of a descriptor row: floats (SIFT: 128, matched in L2), packed bits (ORB: 32
/// bytes, AKAZE's MLDB: 61 bytes, matched in Hamming distance) or 8-bit values matched in L2 (SIFT
/// created with descriptorType CV_8U: the same values as its floats, which OpenCV rounds to 0-255, in
/// a quarter of the memory).
enum class DescriptorElement { kFloat, kBinary, kByte };
inline std::array<std::pair<DescriptorElement, const char*>, 3> EnumNames(DescriptorElement) {
  return {{{DescriptorElement::kFloat, "float"}, {DescriptorElement::kBinary, "binary"}, {DescriptorElement::kByte, "byte"}}};
}
/// True for the elements matched in L2 (kFloat, kByte); kBinary is matched in Hamming distance.
inline bool MatchedInL2(DescriptorElement e) { return e != DescriptorElement::kBinary; }

/// One image's keypoints and their descriptors: row i belongs to keypoints[i]. Exactly one of
/// float_rows (kFloat) and binary_rows (kBinary and kByte: bytes) holds size() * dims values, row-major.
struct LocalFeatures {
  DescriptorElement element = DescriptorElement::kFloat;
  /// Values per row: floats for kFloat, bytes for kBinary (8 bits each) and kByte.
  int dims = 0;
  /// Image positions (pixels), scale, angle and response; x, y, z (camera frame, metres) where the
  /// sample's depth and intrinsics give the keypoint's depth, else NaN.
  std::vector<Keypoint> keypoints;
  std::vector<float> float_rows;
  std::vector<uint8_t> binary_rows;

  size_t size() const { return keypoints.size(); }
  bool empty() const { return keypoints.empty(); }
  /// Consistency of the sizes above (the conformance suite checks every method's output with it).
  Status Validate() const;
};

/// Approximate heap footprint, bytes (the extraction cache's memory bound).
size_t ApproxBytes(const LocalFeatures& f);

/// What Detect returns. On failure `status` is not ok and `features` is null; zero keypoints on a
/// usable image (a blank wall) is ok with empty features.
struct LocalFeatureResult {
  std::shared_ptr<const LocalFeatures> features;
  Status status;
  StageTimes times;
};

/// A local feature detector + descriptor. Made by its registered factory from JSON params
/// (method_registry.h); owns its Params and nothing else.
///
/// Input: Sample::rgb (8-bit, 1 or 3 channels, at least 8 x 8 pixels); Sample::depth and
/// Sample::intrinsics are optional (same size as rgb when present). The cloud is not used.
/// Thread safety: Detect is const and may be called concurrently; results are deterministic functions
/// of the sample's images and the params.
class LocalFeatureDetector {
 public:
  virtual ~LocalFeatureDetector() = default;
  /// The registered, stable snake_case name (e.g. "opencv_sift").
  virtual std::string Name() const = 0;
  /// The resolved params; Create(Name(), ParamsJson()) gives an identical method.
  virtual nlohmann::json ParamsJson() const = 0;
  /// The element type and row length every result of this method has.
  virtual DescriptorElement element() const = 0;
  virtual int dims() const = 0;
  /// Keypoints and descriptors of `sample`. Never throws or crashes on bad input: no image, a size
  /// below 8 x 8, a channel count other than 1 or 3, or a depth image of another size give a result
  /// with a non-ok status naming the method and the sample.
  virtual LocalFeatureResult Detect(const Sample& sample) const = 0;
};

/// A LocalFeatureDetector as an Extractor<LocalFeatures>: Name() and ParamsJson() dump are the key,
/// so the extraction cache serves one image's features to every method that uses the same detector.
class LocalFeatureExtractor final : public Extractor<LocalFeatures> {
 public:
  /// REQUIRES: detector non-null (checked).
  explicit LocalFeatureExtractor(std::shared_ptr<const LocalFeatureDetector> detector);
  std::string Name() const override;
  std::string ParamsKey() const override { return params_key_; }
  Result<ValuePtr> Extract(const Sample& sample, StageTimes* times) const override;
  const LocalFeatureDetector& detector() const { return *detector_; }

 private:
  std::shared_ptr<const LocalFeatureDetector> detector_;
  std::string params_key_;
};

}  // namespace perceptbench
