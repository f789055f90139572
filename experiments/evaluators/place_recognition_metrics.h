// Place recognition metrics (issue 14, "Evaluators"): the precision-recall curve of a place
// recognizer's best matches against a ground-truth distance threshold, its area and the recall at
// 100 % precision, as loop-closure evaluations report them (Cummins and Newman 2008, FAB-MAP, Sec.
// VI; Milford and Wyeth 2012, SeqSLAM): every query yields its best database match with a score; a
// match is accepted when its score is at least the threshold; an accepted match is a true positive
// when it lies within `distance_threshold_m` of the query's true position, else a false positive.
// Precision = TP / accepted; recall = TP / (queries that have a true match: some database entry within
// the distance), so a query whose place is not in the database can only cost precision.
#pragma once

#include <Eigen/Core>

#include <vector>

#include "datasets/core/status.h"
#include "experiments/evaluators/curve_metrics.h"

namespace perceptbench::evaluators {

/// One query's outcome: its true position and the database entry the method ranked first.
struct PlaceQuery {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // ground truth, world, metres
  int best_match = -1;  // index into the database positions; -1 = the method returned nothing
  double score = 0.0;   // the match's confidence, higher = more confident
};

struct PlaceRecognitionCurve {
  /// One point per distinct score of the returned matches, by decreasing threshold (as curve_metrics'
  /// PrecisionRecallCurve), recall as defined above.
  std::vector<PrPoint> points;
  /// Area under the curve as average precision: sum_k (R_k - R_{k-1}) P_k with R_0 = 0 (the step
  /// rule of curve_metrics' average_precision, applied to this recall).
  double auc = 0.0;
  /// The largest recall over the points with precision 1 (0 when the most confident match is wrong).
  double recall_at_100_precision = 0.0;
  size_t num_queries = 0;
  size_t num_with_true_match = 0;  // recall's denominator
  size_t num_correct = 0;          // best matches within the distance
};

/// The curve. InvalidInput for a match index outside the database, a NaN score, a negative
/// distance, or no query with a true match (recall undefined).
Result<PlaceRecognitionCurve> EvaluatePlaceRecognition(const std::vector<Eigen::Vector3d>& database_positions,
                                                       const std::vector<PlaceQuery>& queries,
                                                       double distance_threshold_m);

}  // namespace perceptbench::evaluators
