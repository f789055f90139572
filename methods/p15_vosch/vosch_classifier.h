// p15 classifiers: one of the four descriptors (GRSD2, C3-HLAC, ConVOSCH, VOSCH; vosch_descriptor.h)
// + LSM or SVM (subspace_models.h), registered as eight names
//   p15_grsd2_lsm, p15_c3hlac_lsm, p15_convosch_lsm, p15_vosch_lsm,
//   p15_grsd2_svm, p15_c3hlac_svm, p15_convosch_svm, p15_vosch_svm.
// The name fixes descriptor and classifier; the params (LSM d, c; SVM gamma, C; feature settings)
// default to the paper's values for that descriptor.
//
// Train: voxelise every training view; Otsu colour thresholds per channel over the voxel colours of
// the whole training set (Sec. IV-A); descriptors (LSM: of every 7 cm subdivision with 5 cm overlap,
// Sec. V-A; SVM: of the whole view, Sec. V-B); bin-wise min-max scaling learned on them (Sec. V-C);
// then the classifier. Classify: one descriptor of the whole view (stage "descriptor"), scaled and
// scored against every class (stage "classify"). The views and the training rows come through the
// extractors of vosch_extractors.h (served from a per-run cache after UseExtractionCache).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/status.h"
#include "methods/api/extraction_cache.h"
#include "methods/api/method_registry.h"
#include "methods/api/object_classifier.h"
#include "methods/p15_vosch/lsm_moments.h"
#include "methods/p15_vosch/subspace_models.h"
#include "methods/p15_vosch/vosch_descriptor.h"
#include "methods/p15_vosch/vosch_extractors.h"

namespace perceptbench::p15 {

/// Scaling of the descriptor bins before classification.
enum class FeatureScaling {
  kMinMax,  // Sec. V-C: each bin's training [min, max] -> [0, 1]
  kNone,    // raw histograms (ablation)
};
/// Stable names: "min_max", "none".
inline std::vector<std::pair<FeatureScaling, const char*>> EnumNames(FeatureScaling) {
  return {{FeatureScaling::kMinMax, "min_max"}, {FeatureScaling::kNone, "none"}};
}

struct LsmParams {
  VoschFeatureParams features;
  /// PCA dimension d; 0 = uncompressed. Default per Fig. 4 (synthetic whole objects): 50, and 0 for
  /// GRSD2 ("left uncompressed"). Table II (real data) uses 100 (0 for GRSD2). Capped at the bins.
  int pca_dims = 50;
  /// Subspace dimension c per class. Default per Fig. 4: 3 (all descriptors). Table II uses 50, and
  /// 10 for GRSD2; Table III picks the best of 10, 20, ... per feature. Capped at d (and at the rank
  /// of a class). (Fig. 4's values are the defaults because with Table II's c = 50 of d = 100 the
  /// four-class conformance views overlap: VOSCH 11/12, GRSD2 9/12 held-out views right; Fig. 4's:
  /// 12/12 for VOSCH, C3-HLAC, ConVOSCH.)
  int subspace_dims = 3;
  /// Training subdivisions (Sec. V-A): cubes of block_voxels voxels (7 -> 7 cm at 1 cm voxels) whose
  /// origins step by block_stride_voxels (2 -> 5 cm overlap).
  int block_voxels = 7;
  int block_stride_voxels = 2;
  /// Subdivisions with fewer occupied voxels are not training vectors (a choice: the paper does not
  /// say; 1 = every non-empty one). A view with no such block contributes its whole-view vector.
  int min_block_voxels = 1;
  /// Sec. V-C min-max scaling; default "none" for GRSD2 only: V-C motivates scaling by PCA being
  /// dominated by large bins, and GRSD2 is not compressed by PCA (its 20 bins all count transitions);
  /// with min-max scaling GRSD2 + LSM gets 11/12 conformance views right, unscaled 12/12.
  FeatureScaling scaling = FeatureScaling::kMinMax;
  /// Relative precision of the descriptor entries the LSM is trained on: 2^-24, the unit roundoff of
  /// the float the descriptors are stored in. Sets the eigenvalue cut of the PCA and class subspaces
  /// (EigenvalueCutForFloatInput: 2 u sqrt(bins), 1.4e-6 for VOSCH's 137 bins): the numerical rank of
  /// the autocorrelations at the data's precision. Not in the paper; the criterion is that precision,
  /// not a test score.
  double input_unit_roundoff = 5.9604644775390625e-08;

  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("features", features);
    f("pca_dims", pca_dims);
    f("subspace_dims", subspace_dims);
    f("block_voxels", block_voxels);
    f("block_stride_voxels", block_stride_voxels);
    f("min_block_voxels", min_block_voxels);
    f("scaling", scaling);
    f("input_unit_roundoff", input_unit_roundoff);
  }
};
/// The paper's LSM defaults for `kind` (Fig. 4's d and c; see the fields).
LsmParams DefaultLsmParams(DescriptorKind kind);

struct SvmParams {
  VoschFeatureParams features;
  /// RBF gamma: 0.0078125 (= 2^-7), 0.5 for GRSD2 (Sec. V-B).
  double gamma = 0.0078125;
  /// C: 128 ("cost values higher than 128 did not further improve", Sec. V-B).
  double cost = 128.0;
  /// LIBSVM's stopping tolerance and shrinking (svm-train's defaults -e 0.001 -h 1; the paper uses
  /// LIBSVM, ref. [21], and gives no other): training runs to that tolerance, not to an iteration cap.
  double tolerance = 1e-3;
  bool shrinking = true;
  FeatureScaling scaling = FeatureScaling::kMinMax;

  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("features", features);
    f("gamma", gamma);
    f("cost", cost);
    f("tolerance", tolerance);
    f("shrinking", shrinking);
    f("scaling", scaling);
  }
};
/// The paper's SVM defaults for `kind`.
SvmParams DefaultSvmParams(DescriptorKind kind);

enum class ClassifierKind { kLsm, kSvm };

/// "p15_<descriptor>_<lsm|svm>".
std::string MethodName(DescriptorKind descriptor, ClassifierKind classifier);

class VoschClassifier final : public ObjectClassifier, public ExtractionCacheUser {
 public:
  /// REQUIRES: params.Validate().ok() (checked).
  VoschClassifier(DescriptorKind descriptor, const LsmParams& params);
  VoschClassifier(DescriptorKind descriptor, const SvmParams& params);

  /// Factories: the paper's defaults for `descriptor`, overridden by `params` (JSON), validated.
  static Result<std::unique_ptr<ObjectClassifier>> CreateLsm(DescriptorKind descriptor, const nlohmann::json& params);
  static Result<std::unique_ptr<ObjectClassifier>> CreateSvm(DescriptorKind descriptor, const nlohmann::json& params);

  std::string Name() const override { return MethodName(descriptor_, classifier_); }
  nlohmann::json ParamsJson() const override;
  Status Train(const std::vector<LabeledSample>& training) override;
  /// Ranking: every trained label, best first (LSM: score = similarity in [0, 1]; SVM: votes plus a
  /// tie-break, see RbfSvmModel), ties by label; distance NaN, nearest_id empty.
  ClassificationResult Classify(const Sample& sample) const override;

  /// The Otsu colour thresholds learned by the last successful Train.
  const ColorThresholds& color_thresholds() const { return trained_.thresholds; }

  /// The feature settings views are voxelised with.
  const VoschFeatureParams& feature_params() const { return features(); }
  /// Takes the voxelised views and the training rows from `cache` (ExtractionCacheUser): a view is
  /// shared by every p15 classifier with the same feature params, training rows by every training
  /// with the same descriptor, blocks and Otsu thresholds; an LSM's training moments by trainings on
  /// the same rows (LsmMomentsStore: a leave-one-out fold subtracts its held-out views' from the full
  /// set's).
  void UseExtractionCache(std::shared_ptr<ExtractionCache> cache) override;

 private:
  const VoschFeatureParams& features() const;
  std::vector<double> Score(const std::vector<float>& descriptor) const;
  /// The rows a training view contributes under `thresholds`: LSM, the 7 cm subdivisions (Sec. V-A)
  /// or, when none has min_block_voxels, the whole view; SVM, the whole view.
  TrainingRowsExtractor RowsExtractor(const ColorThresholds& thresholds) const;
  /// The LSM basis (LsmBasis) of the training rows (`classes`: per row; `view_classes`: per training
  /// sample) under `scaler`: moments and basis from the run's moments store when there is one
  /// (`cached_rows` then serves a lacking view's rows), else computed here.
  Result<std::shared_ptr<const LsmBasis>> LsmBasisOf(const std::vector<LabeledSample>& training,
                                                     const std::vector<int>& view_classes,
                                                     const std::vector<std::string>& labels,
                                                     const std::vector<std::vector<float>>& rows,
                                                     const std::vector<int>& classes, const MinMaxScaler& scaler,
                                                     const DescriptorExtractor* cached_rows) const;

  struct Trained {
    std::vector<std::string> labels;  // sorted; class index = position
    ColorThresholds thresholds;
    MinMaxScaler scaler;
    LinearSubspaceModel lsm;
    RbfSvmModel svm;
  };
  DescriptorKind descriptor_;
  ClassifierKind classifier_;
  LsmParams lsm_params_;
  SvmParams svm_params_;
  std::shared_ptr<const Extractor<VoxelizedView>> views_;  // a VoxelViewExtractor of features()
  std::shared_ptr<ExtractionCache> cache_;                 // null: rows computed by every Train
  std::shared_ptr<const LsmMomentsStore> moments_;        // LSM with a cache: the run's shared moments
  Trained trained_;
};

}  // namespace perceptbench::p15
