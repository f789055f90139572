#include "methods/baselines/opencv_images/feature_matching.h"

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

#include <algorithm>
#include <vector>

#include "datasets/core/check.h"

namespace perceptbench {
cv::Mat DescriptorRows(const LocalFeatures& f) {
  const int rows = static_cast<int>(f.size());
  if (f.element == DescriptorElement::kFloat) {
    return cv::Mat(rows, f.dims, CV_32F, const_cast<float*>(f.float_rows.data()));
  }
  return cv::Mat(rows, f.dims, CV_8U, const_cast<uint8_t*>(f.binary_rows.data()));
}

VocabularyTree::DescriptorKind TreeKindOf(DescriptorElement element) {
  switch (element) {
    case DescriptorElement::kFloat: return VocabularyTree::DescriptorKind::kFloat;
    case DescriptorElement::kBinary: return VocabularyTree::DescriptorKind::kBinary;
    case DescriptorElement::kByte: return VocabularyTree::DescriptorKind::kByteL2;
  }
  return VocabularyTree::DescriptorKind::kFloat;
}

int RatioTestMatches(const LocalFeatures& query, const LocalFeatures& train, double ratio) {
  if (query.empty() || train.size() < 2) return 0;
  PB_CHECK(query.element == train.element && query.dims == train.dims)
      << "matching features of " << query.dims << " and " << train.dims << " dims or of two element types";
  cv::BFMatcher matcher(MatchedInL2(query.element) ? cv::NORM_L2 : cv::NORM_HAMMING);
  std::vector<std::vector<cv::DMatch>> knn;
  matcher.knnMatch(DescriptorRows(query), DescriptorRows(train), knn, 2);
  int good = 0;
  for (const auto& m : knn) {
    if (m.size() == 2 && m[0].distance < ratio * m[1].distance) ++good;
  }
  return good;
}

void FillRanking(const std::map<std::string, LabelScore>& per_label, double no_evidence_score,
                 RetrievalResult* result) {
  std::vector<LabelScore>& ranking = result->ranking;
  ranking.clear();
  ranking.reserve(per_label.size());
  for (const auto& [label, score] : per_label) ranking.push_back(score);
  // std::map order + stable sort: ties stay in label order, which is deterministic but not evidence;
  // tied_at_top says how many share the best score.
  std::stable_sort(ranking.begin(), ranking.end(),
                   [](const LabelScore& a, const LabelScore& b) { return a.score > b.score; });
  result->with_evidence = 0;
  while (result->with_evidence < ranking.size() && ranking[result->with_evidence].score > no_evidence_score) {
    ++result->with_evidence;
  }
  result->tied_at_top = 0;
  while (result->tied_at_top < result->with_evidence && ranking[result->tied_at_top].score == ranking[0].score) {
    ++result->tied_at_top;
  }
}

}  // namespace perceptbench
