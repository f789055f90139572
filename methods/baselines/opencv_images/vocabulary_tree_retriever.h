// vocabulary_tree: image retrieval with the shared vocabulary tree (methods/common/vocabulary_tree.h;
// Nister and Stewenius 2006) over OpenCV local features, the index of p07 (ODUfinder) and p11. Train
// extracts every database image's features, trains the tree on all their rows and adds each image to
// the database; Query ranks the images by s(q, d) (lower is better) and each label by its best image:
// score = -s(q, d), distance = s(q, d), nearest_id = that image.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <memory>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "methods/baselines/opencv_images/feature_retriever.h"
#include "methods/baselines/opencv_images/opencv_features.h"
#include "methods/common/vocabulary_tree.h"

namespace perceptbench {

struct VocabularyTreeRetrieverParams {
  OpenCvFeatureChoice detector;  // keys detector.features, detector.sift.*, ...
  VocabularyTreeParams tree;     // keys tree.branching, tree.depth, ... (Nister and Stewenius' k = 10, L = 6)

  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("detector", detector);
    f("tree", tree);
  }
};

class VocabularyTreeRetriever final : public LocalFeatureRetriever {
 public:
  static constexpr const char* kName = "vocabulary_tree";

  static Result<std::unique_ptr<ImageRetriever>> Create(const nlohmann::json& params);
  /// REQUIRES: params.Validate().ok() (checked).
  explicit VocabularyTreeRetriever(const VocabularyTreeRetrieverParams& params);

  std::string Name() const override { return kName; }
  nlohmann::json ParamsJson() const override;
  /// The tree's k-means seed is StreamSeed(database[0].sample.seed, Name(), "tree"): a function of the
  /// database the caller gives (its first sample's seed), so a trial's training is reproducible.
  /// No descriptor in the whole database is an error.
  Status Train(const std::vector<LabeledSample>& database) override;
  /// Stages: image, features (on a cache miss), tree_query.
  RetrievalResult Query(const Sample& query) const override;

 private:
  struct Entry {
    std::string label, id;
  };
  VocabularyTreeRetrieverParams params_;
  std::vector<Entry> database_;  // by tree image index
  std::shared_ptr<const VocabularyTree> tree_;
};

}  // namespace perceptbench
