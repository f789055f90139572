// Retrieval metrics over ranked lists: top-k accuracy and mean average precision (mAP), as in image
// retrieval and place recognition (Philbin et al. 2007's Oxford buildings protocol; Manning, Raghavan
// and Schuetze 2008, "Introduction to Information Retrieval", Sec. 8.4). Ids are strings (object ids,
// image names, place labels).
#pragma once

#include <set>
#include <string>
#include <vector>

#include "datasets/core/status.h"

namespace perceptbench::evaluators {

/// One query: the ids a method returned (best first, each at most once) and the ids that are right
/// answers to it.
struct RankedQuery {
  std::vector<std::string> ranking;
  std::set<std::string> relevant;
};

/// Fraction of queries with a relevant id among the first k entries of their ranking (a ranking
/// shorter than k is used as is). With one relevant id per query this is TopKAccuracy of
/// classification_metrics.h. NaN for no queries; Status for k < 1 or a ranking that repeats an id.
Result<double> RetrievalTopK(const std::vector<RankedQuery>& queries, int k);

/// Average precision of one ranking: AP = (1 / |R|) sum over the ranks r (1-based) that hold a relevant
/// id of precision@r = (#relevant in the first r) / r. A relevant id the ranking does not hold adds 0
/// (non-interpolated AP of TREC's trec_eval and of the Oxford buildings compute_ap with all positives
/// "good"). Status for an empty relevant set (AP undefined) or a ranking that repeats an id.
Result<double> AveragePrecisionOfRanking(const RankedQuery& query);

/// Mean of AveragePrecisionOfRanking over the queries. NaN for no queries; Status as above, naming
/// the query index.
Result<double> MeanAveragePrecision(const std::vector<RankedQuery>& queries);

}  // namespace perceptbench::evaluators
