#include "methods/api/input_check.h"

#include "datasets/clouds/cloud_check.h"

namespace perceptbench {

Result<pcl::PointCloud<pcl::PointXYZRGB>::Ptr> FiniteCloudCopy(const Sample& sample, const std::string& method,
                                                                size_t min_points) {
  const std::string context = method + ": sample \"" + sample.id + "\"";
  if (sample.cloud == nullptr) return InvalidInput(context + ": empty_input: no cloud (null pointer)");
  auto out = pcl::make_shared<pcl::PointCloud<pcl::PointXYZRGB>>();
  SanitizeOptions options;
  options.keep_organized = false;
  options.min_points = min_points;
  Result<SanitizeReport> report = SanitizeCloud(*sample.cloud, out.get(), options, context.c_str());
  if (!report.ok()) return report.status();
  return out;
}

std::string TrainingSampleContext(const std::string& method, const std::vector<LabeledSample>& training, size_t i) {
  const LabeledSample& s = training[i];
  return method + ": training sample " + std::to_string(i) + " of " + std::to_string(training.size()) + " (\"" +
         s.sample.id + "\", label \"" + s.label + "\")";
}

Status CheckTrainingSet(const std::string& method, const std::vector<LabeledSample>& training) {
  if (training.empty()) return InvalidInput(method + ": no training samples");
  for (size_t i = 0; i < training.size(); ++i) {
    if (training[i].label.empty()) return InvalidInput(TrainingSampleContext(method, training, i) + ": empty label");
  }
  return Status::Ok();
}

}  // namespace perceptbench
