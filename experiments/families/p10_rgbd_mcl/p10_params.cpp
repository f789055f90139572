// The "p10_rgbd_mcl" family's experiment keys (p10_rgbd_mcl.h lists them).
#include <algorithm>
#include <set>

#include "datasets/core/rng.h"
#include "experiments/families/p10_rgbd_mcl/p10_family.h"
#include "experiments/families/params_block.h"
#include "experiments/families/spec_readers.h"
#include "experiments/runner/worker_context.h"
#include "methods/register_builtin.h"

namespace perceptbench::experiments::p10mcl {

Status ReadWorld(const ConfigNode& root, MclFamilyParams* p) {
  PB_RETURN_IF_ERROR(ReadParamsBlock(root.OptionalChild("building"), &p->building));
  long long building_seed = static_cast<long long>(p->building_seed);
  PB_RETURN_IF_ERROR(root.Read("building_seed", &building_seed));
  if (building_seed < 0) return root.Child("building_seed").value().Error("expected a seed >= 0");
  p->building_seed = static_cast<uint64_t>(building_seed);
  PB_RETURN_IF_ERROR(root.Read("floor", &p->floor, 0, 100));
  Result<std::shared_ptr<const worlds::Building>> building = PlanBuilding(*p);
  if (!building.ok()) {
    auto at = root.OptionalChild("building");
    return (at ? *at : root).Error(building.status().message());
  }
  if (p->floor >= (*building)->params.num_floors) {
    return root.Child("floor").value().Error("the building has floors 0.." +
                                             std::to_string((*building)->params.num_floors - 1));
  }
  const std::vector<int> rooms = worlds::RoomTour(**building, p->floor);
  PB_ASSIGN_OR_RETURN(ConfigNode waypoints, root.Child("waypoints"));
  PB_ASSIGN_OR_RETURN(auto entries, waypoints.Entries());
  if (entries.empty()) return waypoints.Error("name at least one waypoint (letter: room id)");
  for (const auto& [letter, node] : entries) {
    PB_ASSIGN_OR_RETURN(long long id, node.AsInt(0, 100000));
    if (std::find(rooms.begin(), rooms.end(), int(id)) == rooms.end()) {
      std::string valid;
      for (int r : rooms) valid += (valid.empty() ? "" : ", ") + std::to_string(r);
      return node.Error("room " + std::to_string(id) + " is not a room of floor " + std::to_string(p->floor) +
                        " (valid: " + valid + ")");
    }
    p->waypoints[letter] = int(id);
  }
  return Status::Ok();
}

namespace {

/// An outage must lie inside the run: [start_s, end_s) within [0, duration].
Status CheckOutages(const ConfigNode& item, const RunSpec& run, const PlannedRun& planned) {
  const double duration = planned.T_world_camera.back().timestamp_s - planned.T_world_camera.front().timestamp_s;
  for (size_t k = 0; k < run.vo.outages.size(); ++k) {
    const VoOutage& o = run.vo.outages[k];
    if (o.start_s < 0.0 || o.end_s > duration || o.end_s <= o.start_s) {
      const ConfigNode at = item.Child("vo").value().Child("outages").value().Elements().value()[k];
      return at.Error("the outage [" + std::to_string(o.start_s) + ", " + std::to_string(o.end_s) +
                      ") s is not inside the run (0 to " + std::to_string(duration) + " s, start < end)");
    }
  }
  return Status::Ok();
}

/// vo_method: {name, params}: an odometry method (registries.odometry), created once here.
Status ReadVoMethod(const ConfigNode& item, const Registries& registries, RunSpec* run) {
  auto node = item.OptionalChild("vo_method");
  if (!node) return Status::Ok();
  MethodSpec m;
  PB_RETURN_IF_ERROR(node->Read("name", &m.name));
  if (auto params = node->OptionalChild("params")) {
    params->AcceptSubtree();
    m.params = nlohmann::json::parse(params->ToJsonText());
  }
  if (item.Has("vo")) return node->Error("give vo (the simulated odometer) or vo_method, not both");
  m.label = m.name;
  PB_RETURN_IF_ERROR(CheckCreatable(registries.odometry, m, *node));
  run->vo_method = std::move(m);
  return Status::Ok();
}

Status ReadRun(const ConfigNode& item, const worlds::Building& building, uint64_t seed, const MclFamilyParams& p,
               const Registries& registries, RunSpec* run) {
  PB_ASSIGN_OR_RETURN(ConfigNode name, item.Child("name"));
  PB_ASSIGN_OR_RETURN(run->name, name.AsString());
  if (run->name.empty() || run->name.find_first_of("/= ") != std::string::npos) {
    return name.Error("a non-empty name without '/', '=' or spaces (it is part of the trial id)");
  }
  run->platform = run->name;
  PB_RETURN_IF_ERROR(item.Read("platform", &run->platform));
  PB_ASSIGN_OR_RETURN(ConfigNode path, item.Child("path"));
  PB_ASSIGN_OR_RETURN(std::string letters, path.AsString());
  if (letters.size() < 2) return path.Error("a path of at least two waypoint letters (\"ACDBC\")");
  for (char c : letters) {
    const std::string letter(1, c);
    if (!p.waypoints.count(letter)) return path.Error("unknown waypoint '" + letter + "' (not in waypoints)");
    run->path.push_back(letter);
  }
  run->route.sensor_rate_hz = 10.0;  // Sec. III-B: dT = 0.1 s
  PB_RETURN_IF_ERROR(UpdateParamsBlock(item.OptionalChild("route"), &run->route));
  PB_RETURN_IF_ERROR(UpdateParamsBlock(item.OptionalChild("vo"), &run->vo));
  PB_RETURN_IF_ERROR(ReadVoMethod(item, registries, run));
  PB_RETURN_IF_ERROR(item.Read("frames", &run->frames, 0, 1000000));
  Result<PlannedRun> planned = PlanRun(building, p, *run, seed);
  if (!planned.ok()) {
    const std::string& message = planned.status().message();
    auto at = item.OptionalChild(message.substr(0, message.find(':')));
    return (at ? *at : item).Error(message);
  }
  return CheckOutages(item, *run, *planned);
}

}  // namespace

Status ReadRuns(const ConfigNode& root, uint64_t seed, const Registries& registries, MclFamilyParams* p) {
  PB_ASSIGN_OR_RETURN(auto building, PlanBuilding(*p));
  PB_ASSIGN_OR_RETURN(ConfigNode list, root.Child("runs"));
  PB_ASSIGN_OR_RETURN(std::vector<ConfigNode> items, list.Elements());
  if (items.empty()) return list.Error("list at least one run");
  std::set<std::string> names;
  for (const ConfigNode& item : items) {
    RunSpec run;
    PB_RETURN_IF_ERROR(ReadRun(item, *building, seed, *p, registries, &run));
    if (!names.insert(run.name).second) return item.Child("name").value().Error("duplicate run name '" + run.name + "'");
    p->runs.push_back(std::move(run));
  }
  return Status::Ok();
}

Status ReadSensorAndFilter(const ConfigNode& root, MclFamilyParams* p) {
  p->sensor.kinect.max_range_m = 8.0;  // issue 24: 4 m would moot Algorithm 1's 5 m cut
  int width = 640, height = 480;       // Kinect v1 native resolution (Sec. IV)
  if (auto camera = root.OptionalChild("camera")) PB_RETURN_IF_ERROR(ReadCameraSize(*camera, &width, &height));
  p->sensor.intrinsics = CameraIntrinsics::KinectV1(width, height);
  PB_RETURN_IF_ERROR(UpdateParamsBlock(root.OptionalChild("sensor"), &p->sensor));
  p->sensor.intrinsics = CameraIntrinsics::KinectV1(width, height);
  PB_RETURN_IF_ERROR(root.Read("seeds", &p->seeds, 1, 1000));
  if (auto initial = root.OptionalChild("initial")) {
    PB_RETURN_IF_ERROR(initial->Read("sigma_xy_m", &p->initial_sigma_xy_m, 0.0, 100.0));
    PB_RETURN_IF_ERROR(initial->Read("sigma_yaw_deg", &p->initial_sigma_yaw_deg, 0.0, 180.0));
  }
  if (auto errors = root.OptionalChild("errors")) {
    PB_RETURN_IF_ERROR(errors->Read("within_m", &p->within_m, 1e-6, 1e3));
    PB_RETURN_IF_ERROR(errors->Read("divergence_m", &p->divergence_m, 1e-6, 1e3));
    PB_RETURN_IF_ERROR(errors->Read("divergence_s", &p->divergence_s, 0.0, 1e5));
    PB_RETURN_IF_ERROR(errors->Read("claim_rms_m", &p->claim_rms_m, 1e-6, 1e3));
  }
  if (auto plots = root.OptionalChild("plots")) PB_RETURN_IF_ERROR(plots->Read("size_px", &p->plot_size_px, 64, 4096));
  return Status::Ok();
}

Result<std::shared_ptr<const worlds::Building>> PlanBuilding(const MclFamilyParams& p) {
  Result<worlds::Building> building = worlds::GenerateBuilding(p.building, p.building_seed);
  if (!building.ok()) return InvalidInput("building: " + building.status().message());
  return std::shared_ptr<const worlds::Building>(std::make_shared<const worlds::Building>(std::move(*building)));
}

Result<PlannedRun> PlanRun(const worlds::Building& building, const MclFamilyParams& p, const RunSpec& run,
                           uint64_t seed) {
  std::vector<int> rooms;
  for (const std::string& letter : run.path) rooms.push_back(p.waypoints.at(letter));
  // Seeded by the path and the route params, not the run's name: runs that differ in their odometer
  // only (outages.yaml) walk the same trajectory and share its renders.
  std::string path;
  for (const std::string& letter : run.path) path += letter;
  const std::string key = "path=" + path + "/route=" + params::ToJson(run.route).dump();
  Result<worlds::Route> route = worlds::MakeRoute(building, rooms, run.route, StreamSeed(seed, key, "route"));
  // MakeRoute's messages start with "route: " already.
  if (!route.ok()) return InvalidInput(route.status().message());
  PlannedRun out{std::move(route->trajectory), std::move(route->lighting)};
  if (run.frames > 0 && out.T_world_camera.size() > size_t(run.frames)) {
    out.T_world_camera.resize(run.frames);
    out.lighting.resize(run.frames);
  }
  if (out.T_world_camera.size() < 2) return InvalidInput("frames: a run needs at least 2 poses");
  return out;
}

Result<std::unique_ptr<RenderedSequence>> RenderRun(std::shared_ptr<const worlds::Building> building,
                                                    const PlannedRun& planned, const RunSpec& run,
                                                    const MclFamilyParams& p, uint64_t seed,
                                                    const std::string& trial_id, WorkerContext& context) {
  RenderedSequenceInput in;
  in.building = std::move(building);
  in.T_world_camera = planned.T_world_camera;
  in.lighting = planned.lighting;
  in.mount = {run.route.sensor_height_m, run.route.sensor_pitch_deg};
  in.seed = seed;
  in.trial_id = trial_id;
  in.name = run.name;
  PB_ASSIGN_OR_RETURN(Renderer * renderer, context.GetRenderer());
  return RenderedSequence::Create(std::move(in), p.sensor, renderer, context.render_cache());
}

Status ReadMclParams(const ExperimentSpec& spec, const Registries& registries, MclFamilyParams* p) {
  const ConfigNode& root = spec.root;
  PB_RETURN_IF_ERROR(ReadWorld(root, p));
  PB_RETURN_IF_ERROR(ReadSensorAndFilter(root, p));
  PB_RETURN_IF_ERROR(ReadRuns(root, spec.seed, registries, p));
  PB_ASSIGN_OR_RETURN(ConfigNode methods, root.Child("methods"));
  PB_ASSIGN_OR_RETURN(p->methods, ReadMethodSpecs(methods, [&](const ConfigNode& item, MethodSpec* m) {
                        return CheckCreatable(registries.localizers, *m, item);
                      }));
  return Status::Ok();
}

}  // namespace perceptbench::experiments::p10mcl
