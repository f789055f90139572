// Ranking helpers shared by the nearest-neighbour classifiers (pcl_vfh_nn, p03 template ICP and global
// PCA, ...): every one of them keeps the closest training entry per label and ranks the labels by that
// distance, with the tie rules of ClassificationResult::ranking.
#pragma once

#include <algorithm>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "methods/api/object_classifier.h"

namespace perceptbench {

/// The closest training entry seen so far for each label. Offer() every (label, distance, id) of a
/// search; Ranking() then lists one LabelScore per offered label, nearest first.
class NearestPerLabel {
 public:
  /// Keeps `distance` for `label` if it is strictly smaller than the one kept (on equal distances the
  /// entry offered first wins, so a search in training order is deterministic). Non-finite distances
  /// are the caller's to skip.
  void Offer(const std::string& label, double distance, const std::string& entry_id) {
    auto it = best_.find(label);
    if (it == best_.end()) {
      best_.emplace(label, std::make_pair(distance, entry_id));
    } else if (distance < it->second.first) {
      it->second = {distance, entry_id};
    }
  }

  bool empty() const { return best_.empty(); }

  /// One entry per label: distance and nearest_id of the kept entry, score = -distance; sorted by
  /// ascending distance, ties by label (ascending).
  std::vector<LabelScore> Ranking() const {
    std::vector<LabelScore> ranking;
    ranking.reserve(best_.size());
    for (const auto& [label, match] : best_) {
      LabelScore score;
      score.label = label;
      score.distance = match.first;
      score.score = -match.first;
      score.nearest_id = match.second;
      ranking.push_back(std::move(score));
    }
    SortByDistance(&ranking);
    return ranking;
  }

  /// Ascending distance, ties by label: the order of ClassificationResult::ranking for distances.
  static void SortByDistance(std::vector<LabelScore>* ranking) {
    std::stable_sort(ranking->begin(), ranking->end(), [](const LabelScore& a, const LabelScore& b) {
      if (a.distance != b.distance) return a.distance < b.distance;
      return a.label < b.label;
    });
  }

 private:
  std::map<std::string, std::pair<double, std::string>> best_;  // label -> (distance, entry id)
};

/// Descending score, ties by label: the order of ClassificationResult::ranking for scores (LSM
/// similarities, SVM decision values).
inline void SortByScore(std::vector<LabelScore>* ranking) {
  std::stable_sort(ranking->begin(), ranking->end(), [](const LabelScore& a, const LabelScore& b) {
    if (a.score != b.score) return a.score > b.score;
    return a.label < b.label;
  });
}

}  // namespace perceptbench
