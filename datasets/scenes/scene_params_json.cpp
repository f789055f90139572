#include "datasets/scenes/scene_params_json.h"

#include "datasets/core/json_fields.h"

namespace perceptbench {
namespace {

using Json = nlohmann::json;

Json RestingToJson(const RestingPoseOptions& o) {
  return Json{{"coplanar_angle_deg", o.coplanar_angle_deg}, {"min_stability_margin_m", o.min_stability_margin_m}};
}

void ReadResting(json_fields::Reader& parent, RestingPoseOptions* o) {
  const Json* j = parent.Object("resting");
  if (j == nullptr) return;
  json_fields::Reader r(*j, parent.where() + ".resting");
  r.Double("coplanar_angle_deg", &o->coplanar_angle_deg);
  r.Double("min_stability_margin_m", &o->min_stability_margin_m);
  parent.Merge(r.Finish());
}

}  // namespace

std::string TabletopSceneParamsToJson(const TabletopSceneParams& p) {
  Json j;
  j["table_height_m"] = p.table_height_m;
  j["table_size_x_m"] = p.table_size_x_m;
  j["table_size_y_m"] = p.table_size_y_m;
  j["table_thickness_m"] = p.table_thickness_m;
  j["table_model_id"] = p.table_model_id;
  j["num_objects"] = p.num_objects;
  j["upright"] = p.upright;
  j["resting"] = RestingToJson(p.resting);
  j["edge_margin_m"] = p.edge_margin_m;
  j["min_gap_m"] = p.min_gap_m;
  j["max_placement_attempts"] = p.max_placement_attempts;
  j["num_occluders"] = p.num_occluders;
  j["occluder_max_gap_m"] = p.occluder_max_gap_m;
  j["target_visib_fract_min"] = p.target_visib_fract_min;
  j["target_visib_fract_max"] = p.target_visib_fract_max;
  const CameraIntrinsics& K = p.visibility_intrinsics;
  j["visibility_intrinsics"] = Json{{"width", K.width}, {"height", K.height}, {"fx", K.fx},
                                    {"fy", K.fy},       {"cx", K.cx},         {"cy", K.cy}};
  j["max_scene_attempts"] = p.max_scene_attempts;
  j["num_cameras"] = p.num_cameras;
  j["camera_height_min_m"] = p.camera_height_min_m;
  j["camera_height_max_m"] = p.camera_height_max_m;
  j["camera_tilt_min_deg"] = p.camera_tilt_min_deg;
  j["camera_tilt_max_deg"] = p.camera_tilt_max_deg;
  return j.dump();
}

Result<TabletopSceneParams> TabletopSceneParamsFromJson(const std::string& text, const std::string& where) {
  PB_ASSIGN_OR_RETURN(const Json j, json_fields::ParseObject(text, where));
  TabletopSceneParams p;
  json_fields::Reader r(j, where);
  r.Double("table_height_m", &p.table_height_m);
  r.Double("table_size_x_m", &p.table_size_x_m);
  r.Double("table_size_y_m", &p.table_size_y_m);
  r.Double("table_thickness_m", &p.table_thickness_m);
  r.String("table_model_id", &p.table_model_id);
  r.Int("num_objects", &p.num_objects);
  r.Bool("upright", &p.upright);
  ReadResting(r, &p.resting);
  r.Double("edge_margin_m", &p.edge_margin_m);
  r.Double("min_gap_m", &p.min_gap_m);
  r.Int("max_placement_attempts", &p.max_placement_attempts);
  r.Int("num_occluders", &p.num_occluders);
  r.Double("occluder_max_gap_m", &p.occluder_max_gap_m);
  r.Double("target_visib_fract_min", &p.target_visib_fract_min);
  r.Double("target_visib_fract_max", &p.target_visib_fract_max);
  if (const Json* k = r.Object("visibility_intrinsics")) {
    json_fields::Reader kr(*k, where + ".visibility_intrinsics");
    CameraIntrinsics& K = p.visibility_intrinsics;
    kr.Int("width", &K.width);
    kr.Int("height", &K.height);
    kr.Double("fx", &K.fx);
    kr.Double("fy", &K.fy);
    kr.Double("cx", &K.cx);
    kr.Double("cy", &K.cy);
    r.Merge(kr.Finish());
  }
  r.Int("max_scene_attempts", &p.max_scene_attempts);
  r.Int("num_cameras", &p.num_cameras);
  r.Double("camera_height_min_m", &p.camera_height_min_m);
  r.Double("camera_height_max_m", &p.camera_height_max_m);
  r.Double("camera_tilt_min_deg", &p.camera_tilt_min_deg);
  r.Double("camera_tilt_max_deg", &p.camera_tilt_max_deg);
  PB_RETURN_IF_ERROR(r.Finish());
  PB_RETURN_IF_ERROR(p.Validate().WithContext(where));
  return p;
}

std::string StreetSceneParamsToJson(const StreetSceneParams& p) {
  Json j;
  j["num_objects"] = p.num_objects;
  j["min_distance_m"] = p.min_distance_m;
  j["max_distance_m"] = p.max_distance_m;
  j["sensor_height_m"] = p.sensor_height_m;
  j["ground_size_m"] = p.ground_size_m;
  j["ground_model_id"] = p.ground_model_id;
  j["upright"] = p.upright;
  j["resting"] = RestingToJson(p.resting);
  j["min_gap_m"] = p.min_gap_m;
  j["sensor_clearance_m"] = p.sensor_clearance_m;
  j["max_placement_attempts"] = p.max_placement_attempts;
  return j.dump();
}

Result<StreetSceneParams> StreetSceneParamsFromJson(const std::string& text, const std::string& where) {
  PB_ASSIGN_OR_RETURN(const Json j, json_fields::ParseObject(text, where));
  StreetSceneParams p;
  json_fields::Reader r(j, where);
  r.Int("num_objects", &p.num_objects);
  r.Double("min_distance_m", &p.min_distance_m);
  r.Double("max_distance_m", &p.max_distance_m);
  r.Double("sensor_height_m", &p.sensor_height_m);
  r.Double("ground_size_m", &p.ground_size_m);
  r.String("ground_model_id", &p.ground_model_id);
  r.Bool("upright", &p.upright);
  ReadResting(r, &p.resting);
  r.Double("min_gap_m", &p.min_gap_m);
  r.Double("sensor_clearance_m", &p.sensor_clearance_m);
  r.Int("max_placement_attempts", &p.max_placement_attempts);
  PB_RETURN_IF_ERROR(r.Finish());
  PB_RETURN_IF_ERROR(p.Validate().WithContext(where));
  return p;
}

}  // namespace perceptbench
