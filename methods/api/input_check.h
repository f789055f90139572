// The method boundary (DESIGN.md: every cloud handed to an algorithm is checked): turns a Sample's
// cloud into a clean, finite, unorganized copy with is_dense recomputed, or an error status.
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "methods/api/sample.h"

namespace perceptbench {

/// A finite copy of sample.cloud: non-finite points removed, unorganized (height 1), is_dense
/// recomputed (true). Errors (kInvalidInput), messages starting with "<method>: sample \"<id>\": ":
/// a null cloud, an inconsistent width x height, or fewer than `min_points` finite points (the
/// message then contains "empty_input", as datasets/clouds/cloud_check.h).
Result<pcl::PointCloud<pcl::PointXYZRGB>::Ptr> FiniteCloudCopy(const Sample& sample, const std::string& method,
                                                                size_t min_points);

/// The prefix of every error about one training sample: `<method>: training sample <i> of <n>
/// ("<id>", label "<label>")`.
std::string TrainingSampleContext(const std::string& method, const std::vector<LabeledSample>& training, size_t i);

/// The checks every classifier's Train starts with (ObjectClassifier::Train's contract): an empty
/// training set, or a sample with an empty label, is kInvalidInput naming the method (and the sample).
Status CheckTrainingSet(const std::string& method, const std::vector<LabeledSample>& training);

}  // namespace perceptbench
