// Descriptor matching shared by the OpenCV image methods of this folder: Lowe's ratio test between two
// images' local features, the features as a cv::Mat, and the ranking order of image_retriever.h.
#pragma once

#include <opencv2/core.hpp>

#include <map>
#include <string>
#include <vector>

#include "methods/api/local_features.h"
#include "methods/api/object_classifier.h"

namespace perceptbench {

/// A read-only matrix header over the rows of `f` (no copy): CV_32F or CV_8U, size() x dims.
cv::Mat DescriptorRows(const LocalFeatures& f);

/// Number of rows of `query` whose nearest row of `train` is closer than `ratio` x the second nearest
/// (Lowe 2004 Sec. 7.1; L2 for float rows, Hamming for binary rows; cv::BFMatcher::knnMatch, k = 2).
/// 0 when `train` has fewer than 2 rows or either is empty. REQUIRES: equal element and dims when both
/// are non-empty (checked). May throw cv::Exception.
int RatioTestMatches(const LocalFeatures& query, const LocalFeatures& train, double ratio);

/// The values of `per_label`, highest score first, ties by label (ascending).
std::vector<LabelScore> SortedRanking(const std::map<std::string, LabelScore>& per_label);

}  // namespace perceptbench
