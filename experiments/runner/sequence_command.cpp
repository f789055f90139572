// `perceptbench sequence`: renders a Kinect v1 RGB-D tour of one floor of a procedural building (or
// along a given TUM trajectory) and writes it as a TUM RGB-D folder (datasets/sequences/).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "datasets/core/params_codec.h"
#include "datasets/core/rng.h"
#include "renderers/sequences/rendered_sequence.h"
#include "datasets/sequences/tum_folder.h"
#include "datasets/trajectories/tum_io.h"
#include "datasets/worlds/building_params.h"
#include "datasets/worlds/routes.h"
#include "experiments/runner/commands.h"
#include "experiments/runner/runner.h"
#include "experiments/spec/config_node.h"

namespace perceptbench::experiments {
namespace {

// "<file>:<line>: " of the top-level key a params message starts with ("cells_x: ..." or
// "room_types[0].weight: ..."), or "<file>: " when the document has no such key.
std::string KeyLocation(const std::string& path, const ConfigNode& root, const std::string& message) {
  const std::string key = message.substr(0, message.find_first_of(":.["));
  const YAML::Node& doc = root.yaml();
  if (key.empty() || !doc[key]) return path + ": ";
  return path + ":" + std::to_string(doc[key].Mark().line + 1) + ": ";
}

// A params struct from a YAML or JSON file (JSON is read as YAML). A bad key or value is one line
// "<file>:<line>: <key>: ..." (the line of the top-level key the message starts with, when there is one).
template <class P>
Result<P> ParamsFromFile(const std::string& path) {
  PB_ASSIGN_OR_RETURN(const ConfigNode root, ConfigNode::LoadFile(path));
  if (!root.IsMap()) return InvalidInput(path + ": expected a map of params");
  Result<P> p = params::FromJson<P>(nlohmann::json::parse(root.ToJsonText()));
  if (p.ok()) return p;
  return InvalidInput(KeyLocation(path, root, p.status().message()) + p.status().message());
}

// worlds::ReadBuildingParams, the reader of every building file: errors name the file and the key
// ("<file>: cells_y: must be in ...") or the YAML line; a file that cannot be opened is bad input too.
Result<worlds::BuildingParams> BuildingParamsFromFile(const std::string& path) {
  Result<worlds::BuildingParams> p = worlds::ReadBuildingParams(path);
  if (!p.ok() && p.status().code() == StatusCode::kIoError) return NotFound(p.status().message());
  return p;
}

// The poses (and, along a route, their lap lighting) into `in`: the given TUM trajectory, else the
// floor's room tour.
Status SequencePoses(const CliOptions& o, const worlds::Building& building, const worlds::RouteParams& route,
                     uint64_t seed, RenderedSequenceInput* in) {
  Trajectory& t = in->T_world_camera;
  if (!o.sequence_trajectory.empty()) {
    PB_ASSIGN_OR_RETURN(t, ReadTumTrajectory(o.sequence_trajectory));
    if (t.empty()) return InvalidInput(o.sequence_trajectory + ": no poses");
  } else {
    if (o.sequence_floor < 0 || o.sequence_floor >= building.params.num_floors) {
      return InvalidInput("--floor: the building has floors 0.." + std::to_string(building.params.num_floors - 1));
    }
    const std::vector<int> rooms = worlds::RoomTour(building, o.sequence_floor);
    PB_ASSIGN_OR_RETURN(worlds::Route r, worlds::MakeRoute(building, rooms, route, StreamSeed(seed, "sequence", "route")));
    t = std::move(r.trajectory);
    in->lighting = std::move(r.lighting);
  }
  if (o.sequence_frames > 0 && t.size() > static_cast<size_t>(o.sequence_frames)) {
    t.resize(o.sequence_frames);
    if (!in->lighting.empty()) in->lighting.resize(o.sequence_frames);
  }
  return Status::Ok();
}

// Progress on stderr at most once a second, and at the end.
void PrintProgress(size_t done, size_t total, std::chrono::steady_clock::time_point start,
                   std::chrono::steady_clock::time_point* last) {
  const auto now = std::chrono::steady_clock::now();
  if (done < total && now - *last < std::chrono::seconds(1)) return;
  *last = now;
  const double s = std::chrono::duration<double>(now - start).count();
  std::fprintf(stderr, "sequence: %zu / %zu frames (%.0f %%), %.1f frames/s\n", done, total, 100.0 * done / total,
               s > 0 ? done / s : 0.0);
}

Status Sequence(const CliOptions& o, bool* interrupted) {
  if (o.sequence_building.empty()) return InvalidInput("sequence: give --building FILE (BuildingParams as YAML or JSON)");
  if (o.sequence_out.empty()) return InvalidInput("--out: empty path (name the TUM folder to write)");
  if (o.sequence_frames < 0) return InvalidInput("--frames: expected a number >= 0 (0 = the whole route)");
  if (o.sequence_noise != "kinect" && o.sequence_noise != "none") return InvalidInput("--noise: expected kinect or none");
  PB_ASSIGN_OR_RETURN(const uint64_t seed, ParseSeed(o.sequence_seed));
  PB_ASSIGN_OR_RETURN(const worlds::BuildingParams bp, BuildingParamsFromFile(o.sequence_building));
  worlds::RouteParams route;
  if (!o.sequence_route.empty()) {
    PB_ASSIGN_OR_RETURN(route, ParamsFromFile<worlds::RouteParams>(o.sequence_route));
  }
  Result<worlds::Building> generated = worlds::GenerateBuilding(bp, seed);
  if (!generated.ok()) return InvalidInput(o.sequence_building + ": " + generated.status().message());
  RenderedSequenceInput in;
  in.building = std::make_shared<const worlds::Building>(std::move(*generated));
  PB_RETURN_IF_ERROR(SequencePoses(o, *in.building, route, seed, &in));
  in.mount = {route.sensor_height_m, route.sensor_pitch_deg};
  in.seed = seed;
  in.trial_id = "sequence";
  const std::filesystem::path out = std::filesystem::absolute(o.sequence_out).lexically_normal();
  in.name = (out.filename().empty() ? out.parent_path() : out).filename().string();
  RenderedSequenceParams params;
  params.intrinsics = CameraIntrinsics::KinectV1(o.sequence_width, o.sequence_height);
  params.kinect_noise = o.sequence_noise == "kinect";
  PB_RETURN_IF_ERROR(params.Validate().WithContext("sequence"));
  PB_ASSIGN_OR_RETURN(auto source, RenderedSequence::Create(std::move(in), params));
  const auto start = std::chrono::steady_clock::now();
  auto last = start;
  TumWriteOptions write;
  write.progress = [&](size_t done, size_t total) { PrintProgress(done, total, start, &last); };
  write.stop = [&] { return o.stop != nullptr && o.stop->load(); };
  const Status written = WriteTumFolder(*source, o.sequence_out, write);
  if (written.code() == StatusCode::kUnavailable && write.stop()) {
    *interrupted = true;
    std::fprintf(stderr, "sequence: interrupted, nothing written\n");
    return Status::Ok();
  }
  PB_RETURN_IF_ERROR(written);
  std::fprintf(stderr, "sequence: %zu frames %dx%d -> %s\n", source->size(), o.sequence_width, o.sequence_height,
               o.sequence_out.c_str());
  return Status::Ok();
}

}  // namespace

int CommandSequence(const CliOptions& o) {
  bool interrupted = false;
  const Status s = Sequence(o, &interrupted);
  if (s.ok()) return interrupted ? 130 : 0;
  std::cerr << "error: " << s.message() << "\n";
  return (s.code() == StatusCode::kInvalidInput || s.code() == StatusCode::kNotFound) ? 2 : 1;
}

}  // namespace perceptbench::experiments
