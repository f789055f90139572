#include "renderers/sensors/sensor_params_json.h"

#include "datasets/core/json_fields.h"

namespace perceptbench {
namespace {

using Json = nlohmann::json;
using KMode = KinectNoiseParams::Mode;
using Layout = LidarParams::BeamLayout;

const std::vector<std::pair<std::string, KMode>> kModes = {{"nguyen2012", KMode::kNguyen2012},
                                                           {"isotropic_gaussian", KMode::kIsotropicGaussian}};
const std::vector<std::pair<std::string, Layout>> kLayouts = {
    {"hdl64e_uniform_blocks", Layout::kHdl64eUniformBlocks},
    {"hdl64e_utexas_calibration", Layout::kHdl64eUtexasCalibration},
    {"custom", Layout::kCustom}};

template <typename E>
std::string Name(const std::vector<std::pair<std::string, E>>& names, E value) {
  for (const auto& [n, v] : names) {
    if (v == value) return n;
  }
  return "unknown";
}

}  // namespace

std::string KinectNoiseParamsToJson(const KinectNoiseParams& p) {
  Json j;
  j["mode"] = Name(kModes, p.mode);
  j["range_cutoff"] = p.range_cutoff;
  j["min_range_m"] = p.min_range_m;
  j["max_range_m"] = p.max_range_m;
  j["incidence_cutoff"] = p.incidence_cutoff;
  j["max_incidence_deg"] = p.max_incidence_deg;
  j["projector_shadow"] = p.projector_shadow;
  j["projector_offset_x_m"] = p.projector_offset_x_m;
  j["shadow_depth_tolerance"] = p.shadow_depth_tolerance;
  j["tear_relative_jump"] = p.tear_relative_jump;
  j["lateral_noise"] = p.lateral_noise;
  j["lateral_reference_fx_px"] = p.lateral_reference_fx_px;
  j["axial_noise"] = p.axial_noise;
  j["max_theta_for_noise_deg"] = p.max_theta_for_noise_deg;
  j["quantize_disparity"] = p.quantize_disparity;
  j["disparity_focal_px"] = p.disparity_focal_px;
  j["baseline_m"] = p.baseline_m;
  j["disparity_subpixel"] = p.disparity_subpixel;
  j["gaussian_sigma_mm"] = p.gaussian_sigma_mm;
  return j.dump();
}

Result<KinectNoiseParams> KinectNoiseParamsFromJson(const std::string& text, const std::string& where) {
  PB_ASSIGN_OR_RETURN(const Json j, json_fields::ParseObject(text, where));
  KinectNoiseParams p;
  json_fields::Reader r(j, where);
  r.Enum("mode", &p.mode, kModes);
  r.Bool("range_cutoff", &p.range_cutoff);
  r.Double("min_range_m", &p.min_range_m);
  r.Double("max_range_m", &p.max_range_m);
  r.Bool("incidence_cutoff", &p.incidence_cutoff);
  r.Double("max_incidence_deg", &p.max_incidence_deg);
  r.Bool("projector_shadow", &p.projector_shadow);
  r.Double("projector_offset_x_m", &p.projector_offset_x_m);
  r.Double("shadow_depth_tolerance", &p.shadow_depth_tolerance);
  r.Double("tear_relative_jump", &p.tear_relative_jump);
  r.Bool("lateral_noise", &p.lateral_noise);
  r.Double("lateral_reference_fx_px", &p.lateral_reference_fx_px);
  r.Bool("axial_noise", &p.axial_noise);
  r.Double("max_theta_for_noise_deg", &p.max_theta_for_noise_deg);
  r.Bool("quantize_disparity", &p.quantize_disparity);
  r.Double("disparity_focal_px", &p.disparity_focal_px);
  r.Double("baseline_m", &p.baseline_m);
  r.Double("disparity_subpixel", &p.disparity_subpixel);
  r.Double("gaussian_sigma_mm", &p.gaussian_sigma_mm);
  PB_RETURN_IF_ERROR(r.Finish());
  PB_RETURN_IF_ERROR(p.Validate().WithContext(where));
  return p;
}

std::string LidarParamsToJson(const LidarParams& p) {
  Json j;
  j["layout"] = Name(kLayouts, p.layout);
  j["custom_elevations_deg"] = p.custom_elevations_deg;
  j["azimuth_step_deg"] = p.azimuth_step_deg;
  j["azimuth_start_deg"] = p.azimuth_start_deg;
  j["apply_rotational_correction"] = p.apply_rotational_correction;
  j["range_noise_sigma_m"] = p.range_noise_sigma_m;
  j["max_range_m"] = p.max_range_m;
  j["min_range_m"] = p.min_range_m;
  j["max_incidence_deg"] = p.max_incidence_deg;
  return j.dump();
}

Result<LidarParams> LidarParamsFromJson(const std::string& text, const std::string& where) {
  PB_ASSIGN_OR_RETURN(const Json j, json_fields::ParseObject(text, where));
  LidarParams p;
  json_fields::Reader r(j, where);
  r.Enum("layout", &p.layout, kLayouts);
  r.DoubleList("custom_elevations_deg", &p.custom_elevations_deg);
  r.Double("azimuth_step_deg", &p.azimuth_step_deg);
  r.Double("azimuth_start_deg", &p.azimuth_start_deg);
  r.Bool("apply_rotational_correction", &p.apply_rotational_correction);
  r.Double("range_noise_sigma_m", &p.range_noise_sigma_m);
  r.Double("max_range_m", &p.max_range_m);
  r.Double("min_range_m", &p.min_range_m);
  r.Double("max_incidence_deg", &p.max_incidence_deg);
  PB_RETURN_IF_ERROR(r.Finish());
  PB_RETURN_IF_ERROR(p.Validate().WithContext(where));
  return p;
}

}  // namespace perceptbench
