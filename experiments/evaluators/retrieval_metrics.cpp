#include "experiments/evaluators/retrieval_metrics.h"

#include <cmath>
#include <limits>

namespace perceptbench::evaluators {
namespace {

Status CheckUnique(const RankedQuery& query) {
  std::set<std::string> seen;
  for (const std::string& id : query.ranking) {
    if (!seen.insert(id).second) {
      return InvalidInput("the ranking holds \"" + id + "\" twice");
    }
  }
  return Status::Ok();
}

}  // namespace

Result<double> RetrievalTopK(const std::vector<RankedQuery>& queries, int k) {
  if (k < 1) return InvalidInput("RetrievalTopK: k must be >= 1 (got " + std::to_string(k) + ")");
  if (queries.empty()) return std::numeric_limits<double>::quiet_NaN();
  size_t hits = 0;
  for (size_t q = 0; q < queries.size(); ++q) {
    PB_RETURN_IF_ERROR(CheckUnique(queries[q]).WithContext("RetrievalTopK: query " + std::to_string(q)));
    const std::vector<std::string>& ranking = queries[q].ranking;
    for (size_t r = 0; r < ranking.size() && r < static_cast<size_t>(k); ++r) {
      if (queries[q].relevant.count(ranking[r]) > 0) {
        ++hits;
        break;
      }
    }
  }
  return static_cast<double>(hits) / static_cast<double>(queries.size());
}

Result<double> AveragePrecisionOfRanking(const RankedQuery& query) {
  PB_RETURN_IF_ERROR(CheckUnique(query).WithContext("AveragePrecisionOfRanking"));
  if (query.relevant.empty()) return InvalidInput("AveragePrecisionOfRanking: no relevant id (AP undefined)");
  double sum = 0.0;
  size_t found = 0;
  for (size_t r = 0; r < query.ranking.size(); ++r) {
    if (query.relevant.count(query.ranking[r]) == 0) continue;
    ++found;
    sum += static_cast<double>(found) / static_cast<double>(r + 1);
  }
  return sum / static_cast<double>(query.relevant.size());
}

Result<double> MeanAveragePrecision(const std::vector<RankedQuery>& queries) {
  if (queries.empty()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  for (size_t q = 0; q < queries.size(); ++q) {
    Result<double> ap = AveragePrecisionOfRanking(queries[q]);
    if (!ap.ok()) return ap.status().WithContext("MeanAveragePrecision: query " + std::to_string(q));
    sum += *ap;
  }
  return sum / static_cast<double>(queries.size());
}

}  // namespace perceptbench::evaluators
