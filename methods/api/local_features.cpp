#include "methods/api/local_features.h"

#include <nlohmann/json.hpp>

#include <string>
#include <utility>

#include "datasets/core/check.h"

namespace perceptbench {

Status LocalFeatures::Validate() const {
  if (dims < 0) return InvalidInput("local features: dims " + std::to_string(dims) + " < 0");
  if (!keypoints.empty() && dims == 0) return InvalidInput("local features: keypoints with dims 0");
  const size_t expected = keypoints.size() * static_cast<size_t>(dims);
  const size_t floats = float_rows.size(), bytes = binary_rows.size();
  const bool is_float = element == DescriptorElement::kFloat;
  if ((is_float ? floats : bytes) != expected || (is_float ? bytes : floats) != 0) {
    return InvalidInput("local features: " + std::to_string(keypoints.size()) + " keypoints x " +
                        std::to_string(dims) + " dims, but " + std::to_string(floats) + " floats and " +
                        std::to_string(bytes) + " bytes");
  }
  return Status::Ok();
}

size_t ApproxBytes(const LocalFeatures& f) {
  return sizeof(LocalFeatures) + f.keypoints.capacity() * sizeof(Keypoint) + f.float_rows.capacity() * sizeof(float) +
         f.binary_rows.capacity();
}

LocalFeatureExtractor::LocalFeatureExtractor(std::shared_ptr<const LocalFeatureDetector> detector)
    : detector_(std::move(detector)) {
  PB_CHECK(detector_ != nullptr);
  params_key_ = detector_->ParamsJson().dump();
}

std::string LocalFeatureExtractor::Name() const { return detector_->Name(); }

Result<LocalFeatureExtractor::ValuePtr> LocalFeatureExtractor::Extract(const Sample& sample,
                                                                      StageTimes* times) const {
  LocalFeatureResult result = detector_->Detect(sample);
  if (times != nullptr) times->Merge(result.times);
  if (!result.status.ok()) return result.status;
  PB_CHECK(result.features != nullptr) << detector_->Name() << ": ok result without features";
  return result.features;
}

}  // namespace perceptbench
