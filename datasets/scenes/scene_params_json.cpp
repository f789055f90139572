#include "datasets/scenes/scene_params_json.h"

#include "datasets/core/params_codec.h"

namespace perceptbench {

std::string TabletopSceneParamsToJson(const TabletopSceneParams& p) { return params::ToJsonText(p); }

Result<TabletopSceneParams> TabletopSceneParamsFromJson(const std::string& text, const std::string& where) {
  return params::FromJsonText<TabletopSceneParams>(text, where);
}

std::string StreetSceneParamsToJson(const StreetSceneParams& p) { return params::ToJsonText(p); }

Result<StreetSceneParams> StreetSceneParamsFromJson(const std::string& text, const std::string& where) {
  return params::FromJsonText<StreetSceneParams>(text, where);
}

}  // namespace perceptbench
