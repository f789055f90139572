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

int RatioTestMatches(const LocalFeatures& query, const LocalFeatures& train, double ratio) {
  if (query.empty() || train.size() < 2) return 0;
  PB_CHECK(query.element == train.element && query.dims == train.dims)
      << "matching features of " << query.dims << " and " << train.dims << " dims or of two element types";
  cv::BFMatcher matcher(query.element == DescriptorElement::kFloat ? cv::NORM_L2 : cv::NORM_HAMMING);
  std::vector<std::vector<cv::DMatch>> knn;
  matcher.knnMatch(DescriptorRows(query), DescriptorRows(train), knn, 2);
  int good = 0;
  for (const auto& m : knn) {
    if (m.size() == 2 && m[0].distance < ratio * m[1].distance) ++good;
  }
  return good;
}

std::vector<LabelScore> SortedRanking(const std::map<std::string, LabelScore>& per_label) {
  std::vector<LabelScore> ranking;
  ranking.reserve(per_label.size());
  for (const auto& [label, score] : per_label) ranking.push_back(score);
  std::stable_sort(ranking.begin(), ranking.end(),
                   [](const LabelScore& a, const LabelScore& b) { return a.score > b.score; });
  return ranking;  // std::map order + stable sort: ties stay in label order
}

}  // namespace perceptbench
