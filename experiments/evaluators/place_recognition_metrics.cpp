#include "experiments/evaluators/place_recognition_metrics.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace perceptbench::evaluators {

Result<PlaceRecognitionCurve> EvaluatePlaceRecognition(const std::vector<Eigen::Vector3d>& database,
                                                       const std::vector<PlaceQuery>& queries, double distance_m) {
  if (!(distance_m >= 0.0)) return InvalidInput("place recognition: distance_threshold_m must be >= 0");
  PlaceRecognitionCurve out;
  out.num_queries = queries.size();
  std::vector<double> scores;
  std::vector<bool> correct;
  for (size_t q = 0; q < queries.size(); ++q) {
    const PlaceQuery& query = queries[q];
    const std::string where = "place recognition: query " + std::to_string(q);
    if (query.best_match < -1 || query.best_match >= static_cast<int>(database.size())) {
      return InvalidInput(where + ": best_match " + std::to_string(query.best_match) + " is not a database index");
    }
    bool has_true = false;
    for (const Eigen::Vector3d& p : database) has_true = has_true || (p - query.position).norm() <= distance_m;
    out.num_with_true_match += has_true;
    if (query.best_match < 0) continue;
    if (std::isnan(query.score)) return InvalidInput(where + ": score is NaN");
    scores.push_back(query.score);
    correct.push_back((database[query.best_match] - query.position).norm() <= distance_m);
    out.num_correct += correct.back();
  }
  if (out.num_with_true_match == 0) return InvalidInput("place recognition: no query has a true match in the database");
  if (scores.empty()) return out;
  // curve_metrics counts recall over the correct matches; rescale it to the queries with a true match.
  // With no correct match at all every point has precision 0 and recall 0.
  const double scale = static_cast<double>(out.num_correct) / out.num_with_true_match;
  if (out.num_correct > 0) {
    PB_ASSIGN_OR_RETURN(PrecisionRecallCurve pr, ComputePrecisionRecall(scores, correct));
    out.points = std::move(pr.points);
    out.auc = pr.average_precision * scale;
  } else {
    std::vector<double> distinct = scores;
    std::sort(distinct.rbegin(), distinct.rend());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    for (double s : distinct) out.points.push_back({s, 0.0, 0.0});
  }
  for (PrPoint& p : out.points) {
    p.recall *= scale;
    if (p.precision == 1.0) out.recall_at_100_precision = std::max(out.recall_at_100_precision, p.recall);
  }
  return out;
}

}  // namespace perceptbench::evaluators
