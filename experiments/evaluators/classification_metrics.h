// Classification metrics: accuracy, confusion matrix, per-class precision / recall / F1 with macro and
// weighted averages, top-k accuracy. Labels are strings (CadModel::category, CSV columns).
//
// Definitions follow scikit-learn (sklearn.metrics accuracy_score, confusion_matrix,
// precision_recall_fscore_support, top_k_accuracy_score) so numbers can be cross-checked there.
// Conventions:
// - Parallel inputs of different lengths are bad input: a Status (kInvalidInput) naming both sizes.
// - Empty input: accuracy and top-k are NaN (documented); a confusion matrix of zero samples is all zeros.
// - Zero division (sklearn's zero_division=0, its default value after the warning): a ratio whose
//   denominator is 0 is reported as 0.0 and the matching `*_undefined` flag is set, so a report can show
//   "n/a" instead of a misleading 0.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "datasets/core/status.h"

namespace perceptbench::evaluators {

/// Fraction of samples with predicted == truth (sklearn accuracy_score). A prediction that matches no label
/// (e.g. "" for a rejected sample) is simply wrong. NaN for zero samples; Status on a size mismatch.
Result<double> Accuracy(const std::vector<std::string>& truth, const std::vector<std::string>& predicted);

/// Confusion matrix over a fixed label list, row = true label, column = predicted label
/// (sklearn confusion_matrix(y_true, y_pred, labels) orientation).
struct ConfusionMatrix {
  std::vector<std::string> labels;  // row / column order, as given (unique)
  /// counts[i][j] = #samples with truth labels[i] predicted as labels[j], for j < labels.size().
  /// The extra last column j == labels.size() ("other / rejected") counts predictions that are not in
  /// `labels` (an unknown class, or an empty string meaning the method rejected the sample). Those samples
  /// count as misses in recall and are not charged to any class's precision (sklearn with `labels=` drops
  /// them from pred_sum the same way).
  std::vector<std::vector<int64_t>> counts;

  size_t num_labels() const { return labels.size(); }
  /// Index of the "other / rejected" column.
  size_t other_column() const { return labels.size(); }
  /// Total number of samples counted.
  int64_t total() const;
};

/// Builds the confusion matrix. Bad input (Status kInvalidInput, message names the offending value): size
/// mismatch, duplicate labels, or a true label not in `labels` (truth must be one of the known classes).
Result<ConfusionMatrix> MakeConfusionMatrix(const std::vector<std::string>& labels,
                                            const std::vector<std::string>& truth,
                                            const std::vector<std::string>& predicted);

/// Precision, recall and F1 of one class, one-vs-rest (sklearn precision_recall_fscore_support, beta = 1):
///   precision = TP / (TP + FP), recall = TP / (TP + FN), F1 = 2 TP / (2 TP + FP + FN).
/// FN includes the class's samples that landed in the "other / rejected" column.
struct ClassScores {
  std::string label;
  double precision = 0.0;
  double recall = 0.0;
  double f1 = 0.0;
  int64_t support = 0;              // #samples whose true label is this class (row sum incl. "other")
  int64_t predicted_count = 0;      // TP + FP (column sum)
  bool precision_undefined = false;  // TP + FP == 0: precision reported as 0 (sklearn zero_division=0)
  bool recall_undefined = false;     // TP + FN == 0: recall reported as 0
  bool f1_undefined = false;         // TP + FP + FN == 0: F1 reported as 0
};

/// Averages over classes (sklearn average="macro" / "weighted").
struct AveragedScores {
  double precision = 0.0;
  double recall = 0.0;
  double f1 = 0.0;
  /// Set when the average itself is undefined: no labels (macro) or total support 0 (weighted); the value
  /// is then 0. Classes with undefined scores enter averages as 0, as in sklearn with zero_division=0.
  bool undefined = false;
};

/// Per-class precision/recall/F1 plus the macro and weighted averages.
struct ClassificationReport {
  std::vector<ClassScores> per_class;  // in ConfusionMatrix::labels order
  /// Unweighted mean of the per-class values (sklearn average="macro"); F1 is the mean of per-class F1,
  /// not the F1 of mean precision and recall.
  AveragedScores macro;
  /// Mean weighted by support (sklearn average="weighted").
  AveragedScores weighted;
  double accuracy = 0.0;  // trace / total, including the "other" column in the total; NaN when total == 0
};

/// Computes per-class and averaged scores from a confusion matrix (never fails: every division by zero
/// follows the zero_division=0 convention above).
ClassificationReport MakeClassificationReport(const ConfusionMatrix& matrix);

/// Top-k accuracy: fraction of samples whose true label is among the first k entries of its ranked
/// prediction list (best first), as sklearn top_k_accuracy_score on ranked scores. A ranking shorter than k
/// is used as is (a method that returns 2 candidates cannot score with its missing 3rd). k = 1 equals
/// Accuracy() on the first entries. NaN for zero samples; Status on a size mismatch or k < 1.
Result<double> TopKAccuracy(const std::vector<std::string>& truth,
                            const std::vector<std::vector<std::string>>& ranked_predictions, int k);

/// Accuracy per fold (fraction correct among that fold's samples), their mean and population standard
/// deviation (numpy.std's default ddof = 0, as p03's published numbers), and the pooled accuracy over all
/// samples. fold[i] is sample i's fold; folds without samples are left out of mean and std, and a
/// sample whose fold is outside [0, num_folds) counts only in pooled. All zeros for no samples.
/// `fold`, `truth` and `predicted` are parallel.
struct FoldStats {
  std::vector<double> per_fold;
  double mean = 0.0;
  double std = 0.0;
  double pooled = 0.0;
};
FoldStats ComputeFoldStats(const std::vector<int>& fold, const std::vector<std::string>& truth,
                           const std::vector<std::string>& predicted, int num_folds);

/// Pooled accuracy after mapping every label in `merged` to one class (p03's trunk + pole + traffic
/// sign: 0.86 for its Table I, 0.90 for Table XIII). 0 for no samples; `truth` and `predicted` are
/// parallel.
double MergedAccuracy(const std::vector<std::string>& truth, const std::vector<std::string>& predicted,
                      const std::set<std::string>& merged);

}  // namespace perceptbench::evaluators
