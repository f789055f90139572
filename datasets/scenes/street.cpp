#include "datasets/scenes/street.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

#include "datasets/core/rng.h"
#include "datasets/procedural/primitives.h"
#include "datasets/scenes/placement_internal.h"

namespace perceptbench {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

Status StreetSceneParams::Validate() const {
  auto bad = [](const std::string& field, const std::string& why) {
    return InvalidInput("StreetSceneParams." + field + ": " + why);
  };
  if (num_objects < -1 || num_objects == 0 || num_objects > 60000) return bad("num_objects", "must be -1 or 1..60000");
  if (!(min_distance_m >= 0.0)) return bad("min_distance_m", "must be >= 0");
  if (!(max_distance_m >= min_distance_m && max_distance_m < ground_size_m / 2)) {
    return bad("max_distance_m", "need min_distance_m <= max_distance_m < ground_size_m / 2");
  }
  if (!(sensor_height_m > 0.0 && sensor_height_m < 100.0)) return bad("sensor_height_m", "must be in (0, 100)");
  if (!(ground_size_m > 0.0 && ground_size_m < 1e5)) return bad("ground_size_m", "must be in (0, 1e5)");
  if (ground_model_id.empty()) return bad("ground_model_id", "must not be empty");
  PB_RETURN_IF_ERROR(resting.Validate().WithContext("StreetSceneParams.resting"));
  if (!(min_gap_m >= 0.0 && std::isfinite(min_gap_m))) return bad("min_gap_m", "must be >= 0");
  if (!(sensor_clearance_m >= 0.0 && std::isfinite(sensor_clearance_m))) return bad("sensor_clearance_m", "must be >= 0");
  if (max_placement_attempts < 1) return bad("max_placement_attempts", "must be >= 1");
  return Status::Ok();
}

CadModel MakeGroundModel(const StreetSceneParams& params) {
  auto mesh = std::make_shared<Mesh>(procedural::MakePlane(params.ground_size_m, params.ground_size_m));
  mesh->colors.assign(mesh->vertices.size(), Eigen::Vector3f(0.35f, 0.35f, 0.35f));
  CadModel m;
  m.id = params.ground_model_id;
  m.category = "ground";
  m.mesh = mesh;
  m.metadata["support"] = "true";
  return m;
}

Result<Scene> MakeStreetScene(const std::vector<CadModel>& models, const StreetSceneParams& params, uint64_t seed) {
  PB_RETURN_IF_ERROR(params.Validate());
  PB_ASSIGN_OR_RETURN(const auto prepared,
                      scenes_internal::PrepareModels(models, params.upright, params.resting, params.ground_model_id));
  Rng rng(StreamSeed(seed, "street", "scene_composition"));
  const std::vector<int> choice =
      scenes_internal::ChooseModels(static_cast<int>(prepared.size()), params.num_objects, rng);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Scene scene;
  char buf[64];
  std::snprintf(buf, sizeof(buf), "street_%016llx", static_cast<unsigned long long>(seed));
  scene.id = buf;
  std::vector<scenes_internal::Footprint> placed;
  const double half = params.ground_size_m / 2;
  for (size_t i = 0; i < choice.size(); ++i) {
    const auto& pm = prepared[choice[i]];
    bool ok = false;
    const Eigen::Matrix3d R_rest = scenes_internal::DrawRestingFace(pm, rng);
    for (int t = 0; t < params.max_placement_attempts && !ok; ++t) {
      const scenes_internal::Oriented o =
          scenes_internal::Orient(*pm.model->mesh, scenes_internal::WithRandomYaw(R_rest, rng));
      const double d = params.min_distance_m + unit(rng) * (params.max_distance_m - params.min_distance_m);
      const double az = unit(rng) * 2 * kPi;
      const Eigen::Vector2d c(d * std::cos(az), d * std::sin(az));
      if (d < o.radius + params.sensor_clearance_m) continue;
      if (std::abs(c.x()) + o.radius > half || std::abs(c.y()) + o.radius > half) continue;
      const scenes_internal::Footprint f{c, o.radius};
      if (scenes_internal::OverlapsAny(f, placed, params.min_gap_m)) continue;
      placed.push_back(f);
      ObjectInstance inst;
      inst.model_id = pm.model->id;
      inst.obj_id = pm.obj_id;
      inst.instance_id = static_cast<uint16_t>(i + 1);
      inst.T_world_obj = Pose::Identity();
      inst.T_world_obj.linear() = o.R;
      inst.T_world_obj.translation() = Eigen::Vector3d(c.x() - o.centre.x(), c.y() - o.centre.y(), -o.min_z);
      scene.objects.push_back(inst);
      ok = true;
    }
    if (!ok) {
      return InvalidInput("MakeStreetScene: could not place object " + std::to_string(i) + " ('" + pm.model->id +
                          "') without overlap in " + std::to_string(params.max_placement_attempts) + " attempts");
    }
  }
  ObjectInstance ground;
  ground.model_id = params.ground_model_id;
  ground.obj_id = 0;
  ground.instance_id = static_cast<uint16_t>(choice.size() + 1);
  scene.supports.push_back(ground);
  Pose T_world_sensor = Pose::Identity();
  T_world_sensor.translation() = Eigen::Vector3d(0, 0, params.sensor_height_m);
  scene.T_world_cams.push_back(T_world_sensor);
  return scene;
}

}  // namespace perceptbench
