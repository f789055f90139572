// Vocabulary tree query speed (methods/common/vocabulary_tree.h), issue 15's goal: one query of ~1000
// SIFT descriptors against 3500 database images with a 10^6-leaf tree (k = 10, L = 6) in < 10 ms on one
// core (ODUfinder, p07 Table I, reports 90 ms for its 3500-image database with a K = L = 6 tree).
//
// Descriptors: SIFT-sized rows (128 floats) drawn uniformly in [0, 1) and L2-normalised to 512 (the
// norm of OpenCV's SIFT rows), 1000 per image, seeded by the image index. Random rows fill the tree
// evenly, so the inverted files are short (~3.5 postings per leaf); real SIFT words are skewed and
// their inverted files longer. A query is database image j's rows plus Gaussian noise (sigma 2 per
// component; the mean component is ~39), so it is an image of the database seen again.
// The tree is trained once per process and scoring configuration on the rows of the 3500 database
// images (3.5 x 10^6 rows; ODUfinder, too, builds its tree from its database's descriptors); the
// counters report how long training and adding the images took (seconds, one core), the leaves the
// tree has (fewer than 10^6 where k-means leaves a cluster empty or a node with <= k rows) and the
// fraction of queries whose top-1 is the image they were made from. Two configurations: words =
// leaves (scoring_levels 1, the default) and every node (scoring_levels 6, the paper's hierarchical
// scoring, with long inverted files near the root).
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>

#include <chrono>
#include <cstdio>
#include <map>
#include <vector>

#include "methods/common/vocabulary_tree.h"

namespace perceptbench {
namespace {

constexpr int kDatabaseImages = 3500;
constexpr int kRowsPerImage = 1000;
constexpr int kQueries = 16;

cv::Mat ImageRows(int image) {
  cv::Mat rows(kRowsPerImage, 128, CV_32F);
  cv::RNG rng(static_cast<uint64_t>(image) + 1);
  rng.fill(rows, cv::RNG::UNIFORM, 0.0, 1.0);
  for (int r = 0; r < rows.rows; ++r) {
    cv::Mat row = rows.row(r);
    row *= 512.0 / cv::norm(row);
  }
  return rows;
}

struct VocBench {
  VocabularyTree tree;
  std::vector<cv::Mat> queries;  // queries[i] is database image QueryImage(i) seen again
  double train_s = 0, add_s = 0;
};

int QueryImage(int i) { return (i * 211) % kDatabaseImages; }

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

VocBench* BuildBench(int scoring_levels) {
  cv::Mat training(kDatabaseImages * kRowsPerImage, 128, CV_32F);
  for (int i = 0; i < kDatabaseImages; ++i) {
    ImageRows(i).copyTo(training.rowRange(i * kRowsPerImage, (i + 1) * kRowsPerImage));
  }
  VocabularyTreeParams params;  // k = 10, L = 6, L1 TF-IDF scoring (the defaults)
  params.scoring_levels = scoring_levels;
  auto start = std::chrono::steady_clock::now();
  auto* bench = new VocBench{VocabularyTree::Train(training, params, 2006).value(), {}, 0, 0};
  bench->train_s = SecondsSince(start);
  training.release();
  start = std::chrono::steady_clock::now();
  for (int first = 0; first < kDatabaseImages; first += 100) {  // batches of 100: weights once per batch
    std::vector<cv::Mat> batch;
    for (int i = first; i < first + 100 && i < kDatabaseImages; ++i) batch.push_back(ImageRows(i));
    bench->tree.AddImages(batch).value();
  }
  bench->add_s = SecondsSince(start);
  cv::RNG noise(7);
  for (int i = 0; i < kQueries; ++i) {
    cv::Mat rows = ImageRows(QueryImage(i));
    cv::Mat jitter(rows.size(), CV_32F);
    noise.fill(jitter, cv::RNG::NORMAL, 0.0, 2.0);
    bench->queries.push_back(rows + jitter);
  }
  std::fprintf(stderr,
               "vocabulary tree (scoring_levels %d): %d leaves, %d words, trained in %.1f s, 3500 images added in "
               "%.1f s\n",
               scoring_levels, bench->tree.num_leaves(), bench->tree.num_words(), bench->train_s, bench->add_s);
  return bench;
}

const VocBench& Bench(int scoring_levels) {
  static std::map<int, const VocBench*> benches;
  const VocBench*& bench = benches[scoring_levels];
  if (bench == nullptr) bench = BuildBench(scoring_levels);
  return *bench;
}

// One query (quantisation + inverted-file scoring + ranking of all 3500 images), one core; the
// argument is scoring_levels.
void BM_VocabularyTreeQuery(benchmark::State& state) {
  const VocBench& bench = Bench(static_cast<int>(state.range(0)));
  int i = 0, correct = 0, queries = 0;
  for (auto _ : state) {
    auto ranking = bench.tree.Query(bench.queries[i % kQueries], 10).value();
    correct += ranking[0].image == QueryImage(i % kQueries);
    ++queries;
    ++i;
    benchmark::DoNotOptimize(ranking);
  }
  state.counters["top1"] = static_cast<double>(correct) / queries;
  state.counters["leaves"] = bench.tree.num_leaves();
  state.counters["words"] = bench.tree.num_words();
  state.counters["images"] = bench.tree.num_images();
  state.counters["train_s"] = bench.train_s;
  state.counters["add_s"] = bench.add_s;
}
BENCHMARK(BM_VocabularyTreeQuery)->Arg(1)->Arg(6)->Unit(benchmark::kMillisecond);

// The quantisation part alone: 1000 rows down the tree (k x L = 60 distances of 128 floats each).
void BM_VocabularyTreeQuantize(benchmark::State& state) {
  const VocBench& bench = Bench(1);
  for (auto _ : state) benchmark::DoNotOptimize(bench.tree.QuantizeToLeaves(bench.queries[0]).value());
}
BENCHMARK(BM_VocabularyTreeQuantize)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace perceptbench

BENCHMARK_MAIN();
