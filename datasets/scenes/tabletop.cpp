#include "datasets/scenes/tabletop.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <random>

#include "datasets/core/rng.h"
#include "datasets/procedural/primitives.h"
#include "datasets/scenes/ground_truth.h"
#include "datasets/scenes/placement_internal.h"

namespace perceptbench {
namespace {

constexpr double kPi = 3.14159265358979323846;
using scenes_internal::Footprint;
using scenes_internal::Oriented;
using scenes_internal::PreparedModel;

std::string HexId(const char* prefix, uint64_t seed) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%s_%016llx", prefix, static_cast<unsigned long long>(seed));
  return buf;
}

}  // namespace

Status TabletopSceneParams::Validate() const {
  auto bad = [](const std::string& field, const std::string& why) {
    return InvalidInput("TabletopSceneParams." + field + ": " + why);
  };
  if (!(table_height_m > 0.0 && table_height_m < 10.0)) return bad("table_height_m", "must be in (0, 10)");
  if (!(table_size_x_m > 0.0 && table_size_x_m < 100.0)) return bad("table_size_x_m", "must be in (0, 100)");
  if (!(table_size_y_m > 0.0 && table_size_y_m < 100.0)) return bad("table_size_y_m", "must be in (0, 100)");
  if (!(table_thickness_m > 0.0 && table_thickness_m <= table_height_m)) {
    return bad("table_thickness_m", "must be in (0, table_height_m]");
  }
  if (table_model_id.empty()) return bad("table_model_id", "must not be empty");
  if (num_objects < -1 || num_objects == 0 || num_objects > 60000) return bad("num_objects", "must be -1 or 1..60000");
  PB_RETURN_IF_ERROR(resting.Validate().WithContext("TabletopSceneParams.resting"));
  if (!(edge_margin_m >= 0.0 && 2 * edge_margin_m < std::min(table_size_x_m, table_size_y_m))) {
    return bad("edge_margin_m", "must be >= 0 and leave room on the table");
  }
  if (!(min_gap_m >= 0.0 && std::isfinite(min_gap_m))) return bad("min_gap_m", "must be >= 0");
  if (max_placement_attempts < 1) return bad("max_placement_attempts", "must be >= 1");
  if (num_occluders < 0) return bad("num_occluders", "must be >= 0");
  if (!(occluder_max_gap_m >= 0.0 && std::isfinite(occluder_max_gap_m))) return bad("occluder_max_gap_m", "must be >= 0");
  if (!(target_visib_fract_min >= 0.0 && target_visib_fract_min <= target_visib_fract_max &&
        target_visib_fract_max <= 1.0)) {
    return bad("target_visib_fract_min", "need 0 <= target_visib_fract_min <= target_visib_fract_max <= 1");
  }
  if (visibility_intrinsics.width <= 0 || visibility_intrinsics.height <= 0 || !(visibility_intrinsics.fx > 0) ||
      !(visibility_intrinsics.fy > 0)) {
    return bad("visibility_intrinsics", "invalid intrinsics");
  }
  if (max_scene_attempts < 1) return bad("max_scene_attempts", "must be >= 1");
  if (num_cameras < 1) return bad("num_cameras", "must be >= 1");
  if (!(camera_height_min_m > table_height_m && camera_height_min_m <= camera_height_max_m)) {
    return bad("camera_height_min_m", "need table_height_m < camera_height_min_m <= camera_height_max_m");
  }
  if (!(camera_tilt_min_deg > 0.0 && camera_tilt_min_deg <= camera_tilt_max_deg && camera_tilt_max_deg < 90.0)) {
    return bad("camera_tilt_min_deg", "need 0 < camera_tilt_min_deg <= camera_tilt_max_deg < 90");
  }
  return Status::Ok();
}

CadModel MakeTableModel(const TabletopSceneParams& params) {
  auto mesh = std::make_shared<Mesh>(
      procedural::MakeBox(params.table_size_x_m, params.table_size_y_m, params.table_thickness_m));
  mesh->colors.assign(mesh->vertices.size(), Eigen::Vector3f(0.55f, 0.42f, 0.30f));
  CadModel m;
  m.id = params.table_model_id;
  m.category = "table";
  m.mesh = mesh;
  m.metadata["support"] = "true";
  return m;
}

Result<Scene> MakeTabletopScene(const std::vector<CadModel>& models, const TabletopSceneParams& params,
                                uint64_t seed) {
  PB_RETURN_IF_ERROR(params.Validate());
  PB_ASSIGN_OR_RETURN(const std::vector<PreparedModel> prepared,
                      scenes_internal::PrepareModels(models, params.upright, params.resting, params.table_model_id));
  Rng rng(StreamSeed(seed, "tabletop", "scene_composition"));
  const std::vector<int> choice =
      scenes_internal::ChooseModels(static_cast<int>(prepared.size()), params.num_objects, rng);
  const int n = static_cast<int>(choice.size());
  if (params.num_occluders >= n) {
    return InvalidInput("TabletopSceneParams.num_occluders: " + std::to_string(params.num_occluders) +
                        " occluders need more than that many objects (have " + std::to_string(n) + ")");
  }
  const CadModel table = MakeTableModel(params);
  const double top = params.table_height_m;
  const double hx = params.table_size_x_m / 2 - params.edge_margin_m;
  const double hy = params.table_size_y_m / 2 - params.edge_margin_m;
  const bool check_visibility = params.target_visib_fract_min > 0.0 || params.target_visib_fract_max < 1.0;
  std::uniform_real_distribution<double> unit(0.0, 1.0);

  // Each object's resting face, drawn once for all scene attempts (DrawRestingFace: a face redrawn on
  // rejection would favour small footprints); positions and yaws are redrawn.
  std::vector<Eigen::Matrix3d> faces;
  for (int i = 0; i < n; ++i) faces.push_back(scenes_internal::DrawRestingFace(prepared[choice[i]], rng));
  std::string last_failure;
  for (int attempt = 0; attempt < params.max_scene_attempts; ++attempt) {
    Scene scene;
    scene.id = HexId("tabletop", seed);
    std::vector<Footprint> placed;
    // Places object i with its footprint centre drawn by `where` (returns false to reject).
    auto place = [&](int i, const std::function<Eigen::Vector2d(double radius)>& where) {
      const PreparedModel& pm = prepared[choice[i]];
      for (int t = 0; t < params.max_placement_attempts; ++t) {
        const Oriented o = scenes_internal::Orient(*pm.model->mesh, scenes_internal::WithRandomYaw(faces[i], rng));
        const Eigen::Vector2d c = where(o.radius);
        if (std::abs(c.x()) + o.radius > hx || std::abs(c.y()) + o.radius > hy) continue;
        const Footprint f{c, o.radius};
        if (scenes_internal::OverlapsAny(f, placed, params.min_gap_m)) continue;
        placed.push_back(f);
        ObjectInstance inst;
        inst.model_id = pm.model->id;
        inst.obj_id = pm.obj_id;
        inst.instance_id = static_cast<uint16_t>(i + 1);
        inst.T_world_obj = Pose::Identity();
        inst.T_world_obj.linear() = o.R;
        inst.T_world_obj.translation() = Eigen::Vector3d(c.x() - o.centre.x(), c.y() - o.centre.y(), top - o.min_z);
        scene.objects.push_back(inst);
        return true;
      }
      return false;
    };
    auto anywhere = [&](double) { return Eigen::Vector2d((2 * unit(rng) - 1) * hx, (2 * unit(rng) - 1) * hy); };

    if (!place(0, anywhere)) {
      last_failure = "could not place the target '" + prepared[choice[0]].model->id + "' on the table";
      continue;
    }
    // Cameras look at the target's centre of mass from a robot-head pose.
    const ObjectInstance target = scene.objects[0];  // a copy: objects grows below
    const Eigen::Vector3d look = target.T_world_obj * prepared[choice[0]].model->center_of_mass.cast<double>();
    for (int c = 0; c < params.num_cameras; ++c) {
      const double h = params.camera_height_min_m + unit(rng) * (params.camera_height_max_m - params.camera_height_min_m);
      const double tilt =
          (params.camera_tilt_min_deg + unit(rng) * (params.camera_tilt_max_deg - params.camera_tilt_min_deg)) * kPi / 180;
      const double az = unit(rng) * 2 * kPi;
      const double dist = (h - look.z()) / std::tan(tilt);
      const Eigen::Vector3d eye(look.x() + dist * std::cos(az), look.y() + dist * std::sin(az), h);
      scene.T_world_cams.push_back(LookAt(eye, look, Eigen::Vector3d::UnitZ()));
    }
    // Occluders between the target and camera 0, then free clutter.
    const Eigen::Vector2d to_cam = (scene.T_world_cams[0].translation().head<2>() - look.head<2>()).normalized();
    const Eigen::Vector2d perp(-to_cam.y(), to_cam.x());
    const Footprint target_fp = placed[0];
    bool ok = true;
    for (int i = 1; i < n && ok; ++i) {
      if (i <= params.num_occluders) {
        auto in_front = [&](double r_o) {
          const double s = target_fp.r + r_o + params.min_gap_m + unit(rng) * params.occluder_max_gap_m;
          const double lateral = (2 * unit(rng) - 1) * target_fp.r;
          return Eigen::Vector2d(target_fp.c + s * to_cam + lateral * perp);
        };
        ok = place(i, in_front);
      } else {
        ok = place(i, anywhere);
      }
      if (!ok) last_failure = "could not place object " + std::to_string(i) + " ('" + prepared[choice[i]].model->id +
                              "') without overlap";
    }
    if (!ok) continue;
    ObjectInstance support;
    support.model_id = table.id;
    support.obj_id = 0;
    support.instance_id = static_cast<uint16_t>(n + 1);
    support.T_world_obj = Pose::Identity();
    support.T_world_obj.translation() = Eigen::Vector3d(0, 0, top - params.table_thickness_m / 2);
    scene.supports.push_back(support);

    if (check_visibility) {
      std::vector<CadModel> all = models;
      all.push_back(table);
      PB_ASSIGN_OR_RETURN(const RayCaster full, BuildSceneRayCaster(scene, all));
      PB_ASSIGN_OR_RETURN(const RayCaster alone, RayCaster::Build({{prepared[choice[0]].model->mesh.get(),
                                                                    target.T_world_obj}},
                                                                  {target.instance_id}));
      const auto counts = scenes_internal::CountPixels(full, alone, target.instance_id, params.visibility_intrinsics,
                                                       scene.T_world_cams[0]);
      const double vf = counts.all > 0 ? static_cast<double>(counts.visib) / counts.all : 0.0;
      if (vf < params.target_visib_fract_min || vf > params.target_visib_fract_max) {
        last_failure = "target visible fraction " + std::to_string(vf) + " outside [" +
                       std::to_string(params.target_visib_fract_min) + ", " +
                       std::to_string(params.target_visib_fract_max) + "]";
        continue;
      }
    }
    return scene;
  }
  return InvalidInput("MakeTabletopScene: no valid arrangement in " + std::to_string(params.max_scene_attempts) +
                      " attempts (last: " + last_failure + ")");
}

}  // namespace perceptbench
