// JSON round-trip of the sensor model params (DESIGN.md "Params ... YAML/JSON round-trip"). The text
// form is canonical (keys sorted, numbers printed to round-trip exactly), so it doubles as the
// CacheKey::sensor_params text. YAML configs reach these through ConfigNode::ToJsonText().
#pragma once

#include <string>

#include "datasets/core/status.h"
#include "renderers/sensors/kinect_model.h"
#include "renderers/sensors/lidar_model.h"

namespace perceptbench {

/// Every field, keys as the member names; enums as snake_case strings ("nguyen2012",
/// "isotropic_gaussian"; "hdl64e_uniform_blocks", "hdl64e_utexas_calibration", "custom").
std::string KinectNoiseParamsToJson(const KinectNoiseParams& params);
std::string LidarParamsToJson(const LidarParams& params);

/// Parses a JSON object; absent keys keep their defaults; unknown keys, wrong types and values
/// failing Validate() are errors naming "<where>.<key>".
Result<KinectNoiseParams> KinectNoiseParamsFromJson(const std::string& json_text, const std::string& where = "kinect");
Result<LidarParams> LidarParamsFromJson(const std::string& json_text, const std::string& where = "lidar");

}  // namespace perceptbench
