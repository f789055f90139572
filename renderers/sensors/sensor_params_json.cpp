#include "renderers/sensors/sensor_params_json.h"

#include "datasets/core/params_codec.h"

namespace perceptbench {

std::string KinectNoiseParamsToJson(const KinectNoiseParams& p) { return params::ToJsonText(p); }

Result<KinectNoiseParams> KinectNoiseParamsFromJson(const std::string& text, const std::string& where) {
  return params::FromJsonText<KinectNoiseParams>(text, where);
}

std::string LidarParamsToJson(const LidarParams& p) { return params::ToJsonText(p); }

Result<LidarParams> LidarParamsFromJson(const std::string& text, const std::string& where) {
  return params::FromJsonText<LidarParams>(text, where);
}

}  // namespace perceptbench
