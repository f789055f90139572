// p01 descriptors as ObjectClassifier rows (for p15's head-to-head tables: "VFH and CVFH (from p01
// work) and PCL's ESF"): the view's descriptor set (p01_recognizer.h ComputeDescriptors: 5 mm voxel
// grid, normals, CVFH per stable region / VFH 263 / ESF), then 1-NN over the training views with
// the paper's Eq. 7 metric. A view with several descriptors (CVFH regions) is at distance
// min over (sample region, training region) pairs from a training view, as p01's matching step
// takes the best over all regions (Sec. IV-B steps 2-3). Exact linear scan (deterministic).
// Registered as p01_cvfh_nn, p01_vfh_nn, p01_esf_nn.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <memory>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "methods/api/descriptor.h"
#include "methods/api/extraction_cache.h"
#include "methods/api/object_classifier.h"
#include "methods/p01_cvfh/p01_recognizer.h"

namespace perceptbench::p01 {

struct P01NnParams {
  /// Set by the factory from the method name; not a JSON key.
  P01Descriptor descriptor = P01Descriptor::kCvfh;
  /// As P01Params (paper Sec. III-A: 5 mm voxels; normals radius 3 x voxel, a choice).
  double voxel_leaf_m = 0.005;
  double normal_radius_m = 0.015;
  int min_points = 20;
  /// p01_cvfh_nn only (JSON "regions"): stable regions, paper Sec. III-B defaults.
  CvfhOptions regions;
  /// p01_vfh_nn only: PCL VFH's normalize_bins (PCL default true).
  bool vfh_normalize_bins = true;
  /// p01_esf_nn only: ESF's random seed (>= 1).
  int esf_seed = 1;

  Status Validate() const;
  /// The recognizer params these map to (descriptor and preprocessing fields).
  P01Params AsRecognizerParams() const;

  template <class F>
  void VisitFields(F&& f) {
    f("voxel_leaf_m", voxel_leaf_m);
    f("normal_radius_m", normal_radius_m);
    f("min_points", min_points);
    if (descriptor == P01Descriptor::kCvfh || descriptor == P01Descriptor::kOurCvfh) f("regions", regions);
    if (descriptor == P01Descriptor::kVfh263) f("vfh_normalize_bins", vfh_normalize_bins);
    if (descriptor == P01Descriptor::kEsf) f("esf_seed", esf_seed);
  }
};

/// A view's p01 descriptor set as a descriptor extractor: one row per region (CVFH), or one row (VFH,
/// ESF): the 5 mm voxel grid and normals (MakeOrientedCloud), then ComputeDescriptors. Name: the
/// descriptor's (P01MethodName: "p01_cvfh", "p01_vfh", "p01_esf"); ParamsKey: the params' JSON.
class P01DescriptorExtractor final : public DescriptorExtractor {
 public:
  /// `method` names the caller in error messages. REQUIRES params.Validate().ok() (checked).
  P01DescriptorExtractor(const P01NnParams& params, std::string method);
  std::string Name() const override;
  std::string ParamsKey() const override;
  /// Errors name the method and the sample. `times` gets the preprocessing stages and "descriptor".
  Result<DescriptorPtr> Extract(const Sample& sample, StageTimes* times) const override;

 private:
  P01NnParams params_;
  std::string method_;
};

class P01NnClassifier final : public ObjectClassifier, public ExtractionCacheUser {
 public:
  static Result<std::unique_ptr<ObjectClassifier>> CreateCvfh(const nlohmann::json& params);
  static Result<std::unique_ptr<ObjectClassifier>> CreateVfh(const nlohmann::json& params);
  static Result<std::unique_ptr<ObjectClassifier>> CreateEsf(const nlohmann::json& params);
  static Result<std::unique_ptr<ObjectClassifier>> Create(P01Descriptor descriptor, const nlohmann::json& params);

  /// REQUIRES params.Validate().ok() (checked).
  explicit P01NnClassifier(const P01NnParams& params);
  ~P01NnClassifier() override;

  /// "p01_cvfh_nn", "p01_vfh_nn", "p01_esf_nn" (p01_our_cvfh_nn for kOurCvfh, not registered).
  std::string Name() const override;
  nlohmann::json ParamsJson() const override;
  Status Train(const std::vector<LabeledSample>& training) override;
  /// Ranking: one entry per label, distance = Eq. 7 distance of the closest training view of that
  /// label, score = -distance, nearest_id = that view's id; ties by label.
  ClassificationResult Classify(const Sample& sample) const override;

  /// Takes the descriptor sets from `cache` (ExtractionCacheUser).
  void UseExtractionCache(std::shared_ptr<ExtractionCache> cache) override;
  /// Where Train and Classify take every sample's descriptor set from (a P01DescriptorExtractor of
  /// the params, or a CachingExtractor around it).
  const DescriptorExtractor& extractor() const { return *extractor_; }

 private:
  struct Entry {
    std::string id;
    std::string label;
    DescriptorPtr histograms;
  };

  P01NnParams params_;
  std::shared_ptr<const DescriptorExtractor> extractor_;
  std::vector<Entry> database_;
};

}  // namespace perceptbench::p01
