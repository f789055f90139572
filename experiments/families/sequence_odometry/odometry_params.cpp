// The "sequence_odometry" family's experiment keys (sequence_odometry.h lists them).
#include <nlohmann/json.hpp>

#include <algorithm>
#include <set>

#include "datasets/core/params_codec.h"
#include "datasets/core/rng.h"
#include "experiments/families/sequence_odometry/odometry_family.h"
#include "experiments/families/params_block.h"
#include "experiments/families/spec_readers.h"
#include "methods/register_builtin.h"

namespace perceptbench::experiments::odometry {
namespace {

Status ReadSequence(const ConfigNode& item, uint64_t seed, SequenceSpec* s) {
  PB_ASSIGN_OR_RETURN(ConfigNode name, item.Child("name"));
  PB_ASSIGN_OR_RETURN(s->name, name.AsString());
  if (s->name.empty() || s->name.find_first_of("/= ") != std::string::npos) {
    return name.Error("a non-empty name without '/', '=' or spaces (it is part of the trial id)");
  }
  PB_RETURN_IF_ERROR(ReadParamsBlock(item.OptionalChild("building"), &s->building));
  long long building_seed = static_cast<long long>(s->building_seed);
  PB_RETURN_IF_ERROR(item.Read("building_seed", &building_seed));
  if (building_seed < 0) return item.Child("building_seed").value().Error("expected a seed >= 0");
  s->building_seed = static_cast<uint64_t>(building_seed);
  PB_RETURN_IF_ERROR(item.Read("floor", &s->floor, 0, 100));
  PB_RETURN_IF_ERROR(item.Read("tour_rooms", &s->tour_rooms, 0, 10000));
  PB_RETURN_IF_ERROR(ReadParamsBlock(item.OptionalChild("route"), &s->route));
  PB_RETURN_IF_ERROR(item.Read("frames", &s->frames, 0, 1000000));
  // Generated once here so a building or route that cannot be made fails before any work, at its key.
  Result<PlannedSequence> planned = PlanSequence(*s, seed);
  if (planned.ok()) return Status::Ok();
  const std::string& message = planned.status().message();
  const std::string key = message.substr(0, message.find(':'));
  if (auto at = item.OptionalChild(key)) return at->Error(message);
  return item.Error(message);
}

}  // namespace

Status ReadSequences(const ConfigNode& root, uint64_t seed, std::vector<SequenceSpec>* out) {
  PB_ASSIGN_OR_RETURN(ConfigNode list, root.Child("sequences"));
  PB_ASSIGN_OR_RETURN(std::vector<ConfigNode> items, list.Elements());
  if (items.empty()) return list.Error("list at least one sequence");
  std::set<std::string> names;
  for (const ConfigNode& item : items) {
    SequenceSpec s;
    PB_RETURN_IF_ERROR(ReadSequence(item, seed, &s));
    if (!names.insert(s.name).second) return item.Child("name").value().Error("duplicate sequence name '" + s.name + "'");
    out->push_back(std::move(s));
  }
  return Status::Ok();
}

namespace {

Status ReadSensorAndReport(const ConfigNode& root, OdometryParams* p) {
  if (auto camera = root.OptionalChild("camera")) PB_RETURN_IF_ERROR(ReadCameraSize(*camera, &p->width, &p->height));
  if (auto noise = root.OptionalChild("noise")) {
    std::string model = "kinect";
    PB_RETURN_IF_ERROR(noise->Read("model", &model));
    if (model != "kinect" && model != "none") {
      return noise->Child("model").value().Error("expected kinect or none, got '" + model + "'");
    }
    p->kinect_noise = model == "kinect";
    PB_RETURN_IF_ERROR(noise->Read("max_range_m", &p->max_range_m, 0.5, 20.0));
  }
  PB_RETURN_IF_ERROR(root.Read("frame_step", &p->frame_step, 1, 1000));
  if (auto rpe = root.OptionalChild("rpe")) PB_RETURN_IF_ERROR(rpe->Read("delta_s", &p->rpe_delta_s, 1e-3, 3600.0));
  if (auto plots = root.OptionalChild("plots")) {
    PB_RETURN_IF_ERROR(plots->Read("size_px", &p->plot_size_px, 64, 4096));
    PB_RETURN_IF_ERROR(plots->Read("error_samples", &p->error_samples, 2, 10000));
  }
  return Status::Ok();
}

}  // namespace

Result<PlannedSequence> PlanSequence(const SequenceSpec& s, uint64_t seed) {
  Result<worlds::Building> building = worlds::GenerateBuilding(s.building, s.building_seed);
  if (!building.ok()) return InvalidInput("building: " + building.status().message());
  if (s.floor >= building->params.num_floors) {
    return InvalidInput("floor: the building has floors 0.." + std::to_string(building->params.num_floors - 1));
  }
  std::vector<int> rooms = worlds::RoomTour(*building, s.floor);
  if (s.tour_rooms > 0 && size_t(s.tour_rooms) < rooms.size()) rooms.resize(s.tour_rooms);
  if (rooms.size() < 2 && !s.route.loop) {
    return InvalidInput("tour_rooms: a route needs at least 2 rooms (or route.loop), got " + std::to_string(rooms.size()));
  }
  PlannedSequence out;
  out.building = std::make_shared<const worlds::Building>(std::move(*building));
  Result<worlds::Route> route =
      worlds::MakeRoute(*out.building, rooms, s.route, StreamSeed(seed, "sequence=" + s.name, "route"));
  // MakeRoute's messages start with "route: " already.
  if (!route.ok()) return InvalidInput(route.status().message());
  out.T_world_camera = std::move(route->trajectory);
  out.lighting = std::move(route->lighting);
  if (s.frames > 0 && out.T_world_camera.size() > size_t(s.frames)) {
    out.T_world_camera.resize(s.frames);
    out.lighting.resize(s.frames);
  }
  if (out.T_world_camera.size() < 3) return InvalidInput("frames: the sequence needs at least 3 poses (ATE)");
  return out;
}

PlannedSequence EveryNth(const PlannedSequence& s, int step) {
  PlannedSequence out;
  out.building = s.building;
  for (size_t i = 0; i < s.T_world_camera.size(); i += size_t(step)) {
    out.T_world_camera.push_back(s.T_world_camera[i]);
    if (i < s.lighting.size()) out.lighting.push_back(s.lighting[i]);
  }
  return out;
}

namespace {

// `claims:` after the methods, so each label can be checked against them.
Status ReadClaims(const ConfigNode& root, const std::vector<MethodSpec>& methods, std::vector<DriftClaimSpec>* out) {
  auto claims = root.OptionalChild("claims");
  if (!claims) return Status::Ok();
  const std::vector<std::string> labels = MethodLabels(methods);
  auto known = [&](const ConfigNode& at, const std::string& label) -> Status {
    if (std::find(labels.begin(), labels.end(), label) != labels.end()) return Status::Ok();
    return at.Error("'" + label + "' is not a method label of this file");
  };
  PB_ASSIGN_OR_RETURN(std::vector<ConfigNode> items, claims->Elements());
  for (const ConfigNode& item : items) {
    DriftClaimSpec c;
    PB_RETURN_IF_ERROR(item.Read("id", &c.id));
    PB_RETURN_IF_ERROR(item.Read("statement", &c.statement));
    PB_RETURN_IF_ERROR(item.Read("better", &c.better));
    PB_RETURN_IF_ERROR(known(item.Child("better").value(), c.better));
    PB_RETURN_IF_ERROR(item.Read("than", &c.than));
    if (c.id.empty() || c.than.empty()) return item.Error("a claim needs an id and at least one method in 'than'");
    for (const std::string& t : c.than) PB_RETURN_IF_ERROR(known(item.Child("than").value(), t));
    std::string tours = "all";
    PB_RETURN_IF_ERROR(item.Read("tours", &tours));
    if (tours == "manhattan") {
      c.tours = ClaimTours::kManhattan;
    } else if (tours == "quasi") {
      c.tours = ClaimTours::kQuasi;
    } else if (tours != "all") {
      return item.Child("tours").value().Error("expected all, manhattan or quasi, got '" + tours + "'");
    }
    out->push_back(std::move(c));
  }
  return Status::Ok();
}

}  // namespace

Status ReadOdometryParams(const ExperimentSpec& spec, const Registries& registries, OdometryParams* p) {
  const ConfigNode& root = spec.root;
  PB_RETURN_IF_ERROR(ReadSequences(root, spec.seed, &p->sequences));
  PB_RETURN_IF_ERROR(ReadSensorAndReport(root, p));
  PB_ASSIGN_OR_RETURN(ConfigNode methods, root.Child("methods"));
  PB_ASSIGN_OR_RETURN(p->methods, ReadMethodSpecs(methods, [&](const ConfigNode& item, MethodSpec* m) {
                        return CheckCreatable(registries.odometry, *m, item);
                      }));
  PB_RETURN_IF_ERROR(ReadClaims(root, p->methods, &p->claims));
  return Status::Ok();
}

}  // namespace perceptbench::experiments::odometry
