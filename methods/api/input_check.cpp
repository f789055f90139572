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

}  // namespace perceptbench
