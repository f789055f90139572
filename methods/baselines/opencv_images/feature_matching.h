// Descriptor matching shared by the OpenCV image methods of this folder: Lowe's ratio test between two
// images' local features, the features as a cv::Mat, and the ranking order of image_retriever.h.
#pragma once

#include <opencv2/core.hpp>

#include <map>
#include <string>
#include <vector>

#include "methods/api/image_retriever.h"
#include "methods/api/local_features.h"
#include "methods/api/object_classifier.h"
#include "methods/common/vocabulary_tree.h"

namespace perceptbench {

/// A read-only matrix header over the rows of `f` (no copy): CV_32F or CV_8U, size() x dims.
cv::Mat DescriptorRows(const LocalFeatures& f);

/// The vocabulary tree kind of rows of this element (kByte: 8-bit values under L2).
VocabularyTree::DescriptorKind TreeKindOf(DescriptorElement element);

/// Number of rows of `query` whose nearest row of `train` is closer than `ratio` x the second nearest
/// (Lowe 2004 Sec. 7.1; L2 for float and 8-bit rows, Hamming for binary rows; cv::BFMatcher::knnMatch, k = 2).
/// 0 when `train` has fewer than 2 rows or either is empty. REQUIRES: equal element and dims when both
/// are non-empty (checked). May throw cv::Exception.
int RatioTestMatches(const LocalFeatures& query, const LocalFeatures& train, double ratio);

/// Fills result->ranking with the values of `per_label`, highest score first, ties by label
/// (ascending), and counts them (image_retriever.h): a label scoring `no_evidence_score` or less is
/// one the query gave no evidence for (0 ratio-test matches; -2, no shared word, in the tree's L1),
/// and the labels tied at the best score are counted in tied_at_top.
void FillRanking(const std::map<std::string, LabelScore>& per_label, double no_evidence_score,
                 RetrievalResult* result);

}  // namespace perceptbench
