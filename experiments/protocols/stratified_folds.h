// Stratified k-fold assignment of labelled samples (the fold of each sample), for families whose data
// is generated once and split by the family itself rather than by the runner's protocol.folds (which
// re-plans the whole experiment per fold). Scores over the folds: evaluators::ComputeFoldStats.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace perceptbench::experiments {

/// The fold in [0, folds) of each entry of `labels`. Classes are dealt in `class_order` (those
/// present), then every other label alphabetically; each class is shuffled with
/// Rng(StreamSeed(seed, stream, label)) and dealt round robin, starting where the previous class
/// stopped, so fold sizes differ by at most one and so do the class counts across folds.
/// Deterministic for (labels, folds, seed, stream, class_order). folds < 1 gives all zeros.
std::vector<int> StratifiedFolds(const std::vector<std::string>& labels, int folds, uint64_t seed,
                                 const std::string& stream, const std::vector<std::string>& class_order = {});

/// The k-fold split for test fold `test_fold`: the indices of `fold` in order whose fold is not
/// `test_fold` (the training samples) and those whose fold is (the test samples).
struct FoldSplit {
  std::vector<size_t> train, test;
};
FoldSplit SplitFold(const std::vector<int>& fold, int test_fold);

/// Mean training-set size over the test folds 0..folds-1 (every sample whose fold differs).
double MeanTrainingSize(const std::vector<int>& fold, int folds);

}  // namespace perceptbench::experiments
