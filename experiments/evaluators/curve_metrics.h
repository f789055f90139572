// Curves over a decision score: ROC with AUC, precision-recall with average precision, and the trapezoid
// rule they share. Definitions follow scikit-learn (sklearn.metrics roc_curve with drop_intermediate=False,
// roc_auc_score, precision_recall_curve, average_precision_score, auc) so numbers can be checked there.
// A higher score means "more positive"; samples with equal scores enter the curve together (one point per
// distinct score).
//
// "Metric vs a swept parameter" curves (recall vs threshold, accuracy vs noise level) are plain vectors of
// (parameter, metric) pairs that the experiment runner builds; they need no helper here.
#pragma once

#include <cstddef>
#include <vector>

#include "datasets/core/status.h"

namespace perceptbench::evaluators {

/// Area under a piecewise-linear curve by the trapezoid rule (sklearn.metrics.auc): x must be monotone
/// (non-decreasing, or non-increasing, in which case the area is still returned positive for positive y).
/// Bad input (Status): size mismatch, fewer than 2 points, non-monotone or non-finite x, non-finite y.
Result<double> TrapezoidArea(const std::vector<double>& x, const std::vector<double>& y);

struct RocPoint {
  double threshold = 0.0;            // predict positive when score >= threshold; +inf for the first point
  double false_positive_rate = 0.0;  // FP / #negatives
  double true_positive_rate = 0.0;   // TP / #positives (recall)
};

struct RocCurve {
  /// Starts at (0, 0) with threshold +inf, then one point per distinct score in decreasing order, ending
  /// at (1, 1). FPR and TPR are non-decreasing.
  std::vector<RocPoint> points;
  double auc = 0.0;  // trapezoid area under (FPR, TPR), = sklearn roc_auc_score
  size_t num_positive = 0;
  size_t num_negative = 0;
};

/// ROC curve and its AUC. Bad input (Status kInvalidInput): size mismatch, a NaN score, or only one class
/// present (sklearn: "Only one class present in y_true. ROC AUC score is not defined in that case.").
Result<RocCurve> ComputeRoc(const std::vector<double>& scores, const std::vector<bool>& is_positive);

struct PrPoint {
  double threshold = 0.0;  // predict positive when score >= threshold
  double precision = 0.0;  // TP / (TP + FP) among the samples with score >= threshold
  double recall = 0.0;     // TP / #positives
};

struct PrecisionRecallCurve {
  /// One point per distinct score, in decreasing threshold order (recall non-decreasing). Unlike sklearn's
  /// return value there is no artificial final (recall 0, precision 1) point; AP below starts at recall 0.
  std::vector<PrPoint> points;
  /// Average precision, sklearn average_precision_score: AP = sum_k (R_k - R_{k-1}) P_k over the points in
  /// the order above with R_0 = 0 (a step function, no interpolation). Not the 11-point VOC or 101-point
  /// COCO interpolated AP.
  double average_precision = 0.0;
  size_t num_positive = 0;
};

/// Precision-recall curve and average precision. Bad input (Status kInvalidInput): size mismatch, a NaN
/// score, or no positive sample (recall undefined), or no samples at all.
Result<PrecisionRecallCurve> ComputePrecisionRecall(const std::vector<double>& scores,
                                                    const std::vector<bool>& is_positive);

}  // namespace perceptbench::evaluators
