// p01 descriptors as ObjectClassifier rows (for p15's head-to-head tables: "VFH and CVFH (from p01
// work) and PCL's ESF"): the view's descriptor set (p01_recognizer.h ComputeDescriptors: 5 mm voxel
// grid, normals, CVFH per stable region / VFH 263 / ESF), then 1-NN over the training views with
// the paper's Eq. 7 metric. A view with several descriptors (CVFH regions) is at distance
// min over (sample region, training region) pairs from a training view, as p01's matching step
// takes the best over all regions (Sec. IV-B steps 2-3). Exact linear scan (deterministic).
// Registered as p01_cvfh_nn, p01_vfh_nn, p01_esf_nn.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "datasets/core/status.h"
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

class P01NnClassifier final : public ObjectClassifier {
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

  /// A view's descriptor set: one histogram per region (CVFH), or one (VFH, ESF).
  using Histograms = std::vector<std::vector<float>>;
  using HistogramsPtr = std::shared_ptr<const Histograms>;
  /// The sample's histograms exactly as Train and Classify compute them; errors name the method and
  /// the sample. `times` (may be null) gets the "preprocess" and "descriptor" stages.
  Result<Histograms> ComputeHistograms(const Sample& sample, StageTimes* times) const;
  /// Everything ComputeHistograms depends on besides the sample (method name + params), for a cache key.
  std::string HistogramsKey() const;
  /// Where Train and Classify take a sample's histograms from: by default ComputeHistograms. A
  /// descriptor cache (experiments/families/p15_vosch) installs one that returns the same values
  /// computed once per sample id, so that leave-one-out folds do not recompute them.
  using HistogramSource = std::function<Result<HistogramsPtr>(const Sample& sample, StageTimes* times)>;
  void SetHistogramSource(HistogramSource source) { source_ = std::move(source); }

 private:
  struct Entry {
    std::string id;
    std::string label;
    HistogramsPtr histograms;
  };
  Result<HistogramsPtr> HistogramsOf(const Sample& sample, StageTimes* times) const;

  P01NnParams params_;
  HistogramSource source_;  // empty: ComputeHistograms
  std::vector<Entry> database_;
};

}  // namespace perceptbench::p01
