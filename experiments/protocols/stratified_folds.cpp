#include "experiments/protocols/stratified_folds.h"

#include <algorithm>
#include <map>

#include "datasets/core/rng.h"

namespace perceptbench::experiments {

std::vector<int> StratifiedFolds(const std::vector<std::string>& labels, int folds, uint64_t seed,
                                 const std::string& stream, const std::vector<std::string>& class_order) {
  std::vector<int> fold(labels.size(), 0);
  if (folds < 1) return fold;
  std::map<std::string, std::vector<size_t>> by_label;
  for (size_t i = 0; i < labels.size(); ++i) by_label[labels[i]].push_back(i);
  // class_order first, then any other label alphabetically (std::map order).
  std::vector<std::string> order;
  for (const auto& c : class_order) {
    if (by_label.count(c) && std::find(order.begin(), order.end(), c) == order.end()) order.push_back(c);
  }
  for (const auto& [label, idx] : by_label) {
    if (std::find(order.begin(), order.end(), label) == order.end()) order.push_back(label);
  }
  int next = 0;
  for (const auto& label : order) {
    std::vector<size_t> idx = by_label[label];
    Rng rng(StreamSeed(seed, stream, label));
    std::shuffle(idx.begin(), idx.end(), rng);
    for (size_t i : idx) {
      fold[i] = next;
      next = (next + 1) % folds;
    }
  }
  return fold;
}

FoldSplit SplitFold(const std::vector<int>& fold, int test_fold) {
  FoldSplit split;
  for (size_t i = 0; i < fold.size(); ++i) (fold[i] == test_fold ? split.test : split.train).push_back(i);
  return split;
}

double MeanTrainingSize(const std::vector<int>& fold, int folds) {
  double sum = 0;
  for (int k = 0; k < folds; ++k) {
    sum += static_cast<double>(std::count_if(fold.begin(), fold.end(), [&](int x) { return x != k; }));
  }
  return folds > 0 ? sum / folds : 0.0;
}

}  // namespace perceptbench::experiments
