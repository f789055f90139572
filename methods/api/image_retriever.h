// Task family "image_retrieval" (object identification): train on labelled images, query an image ->
// a ranking of object ids (p07 ODUfinder's vocabulary tree, p11's place recognition, the brute-force
// matching baseline). Labels are object (or place) ids compared as exact strings.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "methods/api/object_classifier.h"
#include "methods/api/sample.h"
#include "methods/api/stage_times.h"

namespace perceptbench {

/// What Query returns. On failure `status` is not ok and `ranking` is empty.
struct RetrievalResult {
  /// One entry per trained label, best first (ties by label, ascending, for a deterministic order),
  /// so ranking[k-1] gives top-k. LabelScore::score is higher-is-better and comparable within one
  /// method only; nearest_id is the Sample::id of the best-matching training image; distance is NaN
  /// unless the method has one (the vocabulary tree's s(q, d)).
  std::vector<LabelScore> ranking;
  /// The first `with_evidence` entries of `ranking` are labels the query gave evidence for (a
  /// ratio-test match, a shared word, a vote); the others follow in label order and are not a
  /// prediction. 0: the query matched nothing, TopLabel() is "".
  size_t with_evidence = 0;
  /// Labels (>= 1 when with_evidence > 0) sharing the best score: ranking[0, tied_at_top) are tied,
  /// and their order among themselves is the label order, not evidence (a consumer scoring top-1
  /// gives each of them 1 / tied_at_top).
  size_t tied_at_top = 0;
  /// The method declares the query an object it does not know (p07's unknown threshold); methods
  /// without such a decision leave it false.
  bool unknown = false;
  Status status;
  StageTimes times;

  std::string TopLabel() const { return with_evidence == 0 ? std::string() : ranking.front().label; }
};

/// An image retrieval method. Made by its registered factory from JSON params.
///
/// Input: every Sample's rgb (8-bit, 1 or 3 channels), optionally depth + intrinsics; clouds unused.
/// Thread safety: Train must not run concurrently with anything else on the object; after it returned,
/// Query is const and may be called concurrently.
class ImageRetriever {
 public:
  virtual ~ImageRetriever() = default;
  virtual std::string Name() const = 0;
  /// The resolved params; Create(Name(), ParamsJson()) gives an identical method.
  virtual nlohmann::json ParamsJson() const = 0;
  /// Learns the labelled database images (replacing any previous training). Bad input (no images, an
  /// empty label, an image the method cannot use) is an error naming the sample id; on error the
  /// previous state is kept.
  virtual Status Train(const std::vector<LabeledSample>& database) = 0;
  /// Ranks the trained labels for one query image. A query before a successful Train or an unusable
  /// image gives a non-ok status, never a throw or a crash.
  virtual RetrievalResult Query(const Sample& query) const = 0;
  /// Adds labelled images to the trained database without retraining what was learnt from it (p07's
  /// incremental learning: the vocabulary tree stays, the weights are recomputed). Not every method
  /// can: the default is an InvalidInput naming the method.
  virtual Status AddDocuments(const std::vector<LabeledSample>& more) {
    (void)more;
    return InvalidInput(Name() + ": cannot add documents to a trained database");
  }
};

}  // namespace perceptbench
