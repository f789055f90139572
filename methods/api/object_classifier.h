// Task family "classification": descriptor + classifier over labelled training samples
// (p15 VOSCH + LSM/SVM, p03 template alignment + 1-NN, baselines such as pcl_vfh_nn).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <limits>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "methods/api/sample.h"
#include "methods/api/stage_times.h"

namespace perceptbench {

/// One candidate label of a classification.
struct LabelScore {
  std::string label;
  /// Higher is better. Comparable only within one method (pcl_vfh_nn: minus the descriptor distance;
  /// an SVM: its decision value or probability; LSM: the subspace similarity).
  double score = 0.0;
  /// Descriptor / alignment distance to the closest training sample of this label; NaN when the
  /// method has no such distance.
  double distance = std::numeric_limits<double>::quiet_NaN();
  /// Sample::id of that closest training sample; empty when the method has none.
  std::string nearest_id;
};

/// What Classify returns. On failure `status` is not ok and `ranking` is empty; `times` holds the
/// stages that ran.
struct ClassificationResult {
  /// Best first (ties broken by label, ascending, so the order is deterministic). Usually one entry
  /// per trained label, so ranking[k-1] gives top-k.
  std::vector<LabelScore> ranking;
  Status status;
  StageTimes times;

  /// The best label, or "" when the ranking is empty (a failed or rejected sample: the evaluators'
  /// "other / rejected" column).
  std::string TopLabel() const { return ranking.empty() ? std::string() : ranking.front().label; }
};

/// A classifier. Made by its registered factory from JSON params (method_registry.h); owns its Params
/// and its training data and nothing else configurable.
///
/// Thread safety: Train must not run concurrently with anything else on the same object. After Train
/// returned, Classify is const and may be called concurrently from several threads.
class ObjectClassifier {
 public:
  virtual ~ObjectClassifier() = default;
  /// The registered, stable snake_case name (e.g. "pcl_vfh_nn").
  virtual std::string Name() const = 0;
  /// The resolved params (every field, defaults filled in). Creating the method again from this JSON
  /// gives an identical method; experiments record it in summary.json.
  virtual nlohmann::json ParamsJson() const = 0;
  /// Learns from `training` (replacing any previous training). Bad input (no samples, an empty label,
  /// a sample whose cloud the method cannot use) is an error naming the sample id; on error the
  /// previous state is kept.
  virtual Status Train(const std::vector<LabeledSample>& training) = 0;
  /// Classifies one observation. Never throws or crashes on bad input: an empty, all-NaN or too small
  /// cloud, or a call before a successful Train, gives a result with a non-ok status.
  virtual ClassificationResult Classify(const Sample& sample) const = 0;
};

}  // namespace perceptbench
