// JSON round-trip of the scene composition params (DESIGN.md "Params ... YAML/JSON round-trip").
// Canonical text (sorted keys, exact numbers); YAML configs reach these through ConfigNode::ToJsonText().
#pragma once

#include <string>

#include "datasets/core/status.h"
#include "datasets/scenes/street.h"
#include "datasets/scenes/tabletop.h"

namespace perceptbench {

/// Keys are the member names; `resting` is {"coplanar_angle_deg", "min_stability_margin_m"};
/// `visibility_intrinsics` is {"width", "height", "fx", "fy", "cx", "cy"}.
std::string TabletopSceneParamsToJson(const TabletopSceneParams& params);
std::string StreetSceneParamsToJson(const StreetSceneParams& params);

/// Absent keys keep defaults; unknown keys, wrong types and values failing Validate() are errors
/// naming "<where>.<key>".
Result<TabletopSceneParams> TabletopSceneParamsFromJson(const std::string& json_text,
                                                        const std::string& where = "tabletop");
Result<StreetSceneParams> StreetSceneParamsFromJson(const std::string& json_text, const std::string& where = "street");

}  // namespace perceptbench
