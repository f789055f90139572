#include "experiments/families/p10_rgbd_mcl/p10_map.h"

#include <chrono>
#include <cmath>

#include "datasets/worlds/building_export.h"
#include "experiments/families/kit/group_summaries.h"
#include "experiments/families/kit/metric_sink.h"
#include "experiments/families/kit/row_index.h"
#include "experiments/families/kit/trial_rows.h"
#include "experiments/families/p10_rgbd_mcl/p10_family.h"
#include "experiments/families/params_block.h"
#include "methods/p10_rgbd_mcl/map_size.h"
#include "methods/p10_rgbd_mcl/plane_extraction.h"
#include "methods/p10_rgbd_mcl/plane_merging.h"
#include "methods/register_builtin.h"

namespace perceptbench::experiments {
namespace {

using reports::Direction;
using reports::ResultRow;

// The one "method" of the rows: Algorithms 1 and 2 as the family calls them.
constexpr const char* kMapper = "p10_algorithms_1_2";

struct MapParams {
  int frame_stride = 1;            // Algorithm 1 on every frame_stride-th frame (the paper: every frame)
  double submap_spacing_m = 5.0;   // not in the paper: a submap centre every 5 m of path, the 5 m radius of Sec. II-B
  // Not in the paper: a submap plane is the true plane whose normal is within 10 deg and whose plane
  // is within 15 cm of its centroid (5 x Algorithm 1's 3 cm RANSAC band; walls stand >= 10 cm apart).
  double match_angle_deg = 10.0;
  double match_distance_m = 0.15;
  double octomap_resolution_m = 0.05;  // issue 24: "an OctoMap of the floor at 5 cm"
  // Not in the paper: which returns go into the OctoMap (its ray casting is the costly part): every
  // 4th pixel of every 5th frame sees the same surfaces at 4 cm spacing at 1 m (160 x 120).
  int octomap_frame_stride = 5;
  int octomap_pixel_stride = 4;
  p10::PlaneExtractionParams extraction;
  p10::PlaneMergingParams merging;
};

struct MapRows {
  MapRows()
      : group(schema.Label("group", "the mapping run")),
        frames(schema.Value("frames", "frames", "frames Algorithm 1 ran on")),
        planes_per_frame(schema.Value("planes_per_frame", "planes", "Algorithm 1's planes a frame (Sec. II-A: 3-8)")),
        submaps(schema.Value("submaps", "submaps", "submap centres along the path")),
        planes_per_submap(schema.Value("planes_per_submap", "planes", "Algorithm 2's planes a submap (Sec. II-B: ~30)")),
        matched_fraction(schema.Value("matched_fraction", "fraction", "submap planes matched to a true plane")),
        clutter_per_submap(schema.Value("clutter_per_submap", "planes", "submap planes matching no true plane")),
        normal_error_deg(schema.Value("normal_error_deg", "deg", "mean normal error of the matched planes")),
        offset_error_m(schema.Value("offset_error_m", "m", "mean centroid-to-true-plane distance, matched planes")),
        map_bytes(schema.Value("map_bytes", "bytes", "every submap's planes in map_size.h's encoding")),
        footprint_m2(schema.Value("footprint_m2", "m^2", "the floor's footprint (xy box of its structure)")),
        map_bytes_per_m2(schema.Value("map_bytes_per_m2", "bytes/m^2", "map bytes per m^2 of footprint (paper: 2 MB / 70,000 m^2)")),
        octomap_bytes(schema.Value("octomap_bytes", "bytes", "OcTree::writeBinary of the same frames")),
        octomap_bytes_per_m2(schema.Value("octomap_bytes_per_m2", "bytes/m^2", "OctoMap bytes per m^2 of footprint")),
        algorithm1_ms(schema.Timing("algorithm1_ms", "Algorithm 1 per frame")),
        algorithm2_ms(schema.Timing("algorithm2_ms", "Algorithm 2 per submap")) {}
  kit::RowSchema schema;
  kit::LabelField group;
  kit::ValueField frames, planes_per_frame, submaps, planes_per_submap, matched_fraction, clutter_per_submap,
      normal_error_deg, offset_error_m, map_bytes, footprint_m2, map_bytes_per_m2, octomap_bytes, octomap_bytes_per_m2;
  kit::TimingField algorithm1_ms, algorithm2_ms;
};

const MapRows& Fields() {
  static const MapRows kRows;
  return kRows;
}

std::vector<kit::Headline> MapHeadlines() {
  const MapRows& f = Fields();
  return {{&f.planes_per_frame, Direction::kHigherIsBetter},   {&f.planes_per_submap, Direction::kHigherIsBetter},
          {&f.matched_fraction, Direction::kHigherIsBetter},   {&f.clutter_per_submap, Direction::kLowerIsBetter},
          {&f.normal_error_deg, Direction::kLowerIsBetter},    {&f.offset_error_m, Direction::kLowerIsBetter},
          {&f.map_bytes_per_m2, Direction::kLowerIsBetter},    {&f.octomap_bytes_per_m2, Direction::kLowerIsBetter},
          {&f.submaps, Direction::kHigherIsBetter}};
}

double Ms(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

Status ReadMapping(const ConfigNode& root, MapParams* m) {
  auto node = root.OptionalChild("mapping");
  if (!node) return Status::Ok();
  PB_RETURN_IF_ERROR(node->Read("frame_stride", &m->frame_stride, 1, 1000));
  PB_RETURN_IF_ERROR(node->Read("submap_spacing_m", &m->submap_spacing_m, 0.1, 1000.0));
  PB_RETURN_IF_ERROR(node->Read("match_angle_deg", &m->match_angle_deg, 0.0, 90.0));
  PB_RETURN_IF_ERROR(node->Read("match_distance_m", &m->match_distance_m, 0.0, 10.0));
  PB_RETURN_IF_ERROR(node->Read("octomap_resolution_m", &m->octomap_resolution_m, 0.005, 10.0));
  PB_RETURN_IF_ERROR(node->Read("octomap_frame_stride", &m->octomap_frame_stride, 1, 1000));
  PB_RETURN_IF_ERROR(node->Read("octomap_pixel_stride", &m->octomap_pixel_stride, 1, 64));
  PB_RETURN_IF_ERROR(UpdateParamsBlock(node->OptionalChild("extraction"), &m->extraction));
  PB_RETURN_IF_ERROR(UpdateParamsBlock(node->OptionalChild("merging"), &m->merging));
  return Status::Ok();
}

/// Centres every `spacing` metres of the camera's planar path, from its start.
std::vector<Eigen::Vector3d> SubmapCentres(const Trajectory& T_world_camera, double spacing) {
  std::vector<Eigen::Vector3d> out = {T_world_camera.front().translation};
  double along = 0.0;
  for (size_t i = 1; i < T_world_camera.size(); ++i) {
    along += (T_world_camera[i].translation - T_world_camera[i - 1].translation).head<2>().norm();
    if (along >= spacing) out.push_back(T_world_camera[i].translation), along = 0.0;
  }
  return out;
}

/// The world points of every stride-th pixel of a frame, within the sensor's returns.
std::vector<Eigen::Vector3f> WorldPoints(const SequenceFrame& f, const Pose& T_world_camera, int stride) {
  std::vector<Eigen::Vector3f> out;
  for (int v = 0; v < f.depth.height; v += stride) {
    for (int u = 0; u < f.depth.width; u += stride) {
      const float z = f.depth.at(u, v);
      if (z > 0 && std::isfinite(z)) out.push_back((T_world_camera * f.intrinsics.Unproject(u, v, z)).cast<float>());
    }
  }
  return out;
}

class P10PlanarMap final : public PlannedExperiment {
 public:
  P10PlanarMap(const ExperimentSpec& spec, p10mcl::MclFamilyParams params, MapParams map)
      : spec_(spec), p_(std::move(params)), m_(std::move(map)) {
    building_ = p10mcl::PlanBuilding(p_).value();  // checked when reading
    const Mesh structure = worlds::StructureMesh(*building_, /*planes_only=*/true);
    truth_ = p10::PolygonsFromMesh(structure);
    Eigen::AlignedBox3f box;
    for (const auto& v : structure.vertices) box.extend(v);
    footprint_m2_ = double(box.sizes().x()) * double(box.sizes().y());
    for (const auto& run : p_.runs) {
      planned_.push_back(p10mcl::PlanRun(*building_, p_, run, spec_.seed).value());
      for (int k = 0; k < p_.seeds; ++k) {
        ids_.push_back("run=" + run.name + "/seed=" + std::to_string(k));
        trials_.push_back(planned_.size() - 1);
      }
    }
  }

  const std::vector<std::string>& TrialIds() const override { return ids_; }
  const kit::RowSchema* RowFields() const override { return &Fields().schema; }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    const size_t r = trials_[index];
    kit::TrialRows rows(ids_[index], {{Fields().group.key(), p_.runs[r].name}});
    ResultRow row = rows.Start(kMapper);
    const Status s = Map(r, context.TrialId(ids_[index]), context, &row);
    if (!s.ok()) return rows.FailAll({kMapper}, s);
    rows.Add(std::move(row));
    return rows.Take();
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    const MapRows& f = Fields();
    const kit::RowIndex index(rows, &f.group);
    kit::MetricSink sink(report);
    std::vector<std::string> runs;
    for (const auto& run : p_.runs) runs.push_back(run.name);
    report->tables.push_back(kit::MeansByMethodAndGroup("map_summary",
                                                        "The planar map per run (means over seeds, ok rows)", index,
                                                        {kMapper}, runs, MapHeadlines(), f.algorithm1_ms, &sink));
    sink.AddMeanTiming("algorithm1_ms/" + std::string(kMapper), kit::Collect(index.AllOk(kMapper), f.algorithm1_ms));
    return Status::Ok();
  }

  std::optional<std::vector<std::string>> MetricNames() const override {
    std::vector<std::string> runs;
    for (const auto& run : p_.runs) runs.push_back(run.name);
    std::vector<std::string> names = kit::MeansMetricNames({kMapper}, runs, MapHeadlines());
    names.push_back("algorithm1_ms/" + std::string(kMapper));
    return names;
  }

 private:
  /// Algorithm 1 on the frames, Algorithm 2 per submap, the errors and the sizes, into `row`.
  Status Map(size_t r, const std::string& trial_id, WorkerContext& context, ResultRow* row) const {
    const MapRows& f = Fields();
    PB_ASSIGN_OR_RETURN(std::unique_ptr<RenderedSequence> seq,
                        p10mcl::RenderRun(building_, planned_[r], p_.runs[r], p_, spec_.seed, trial_id, context));
    const Trajectory& truth = seq->GroundTruth();
    std::vector<p10::PlanarPolygon> observed;  // world frame
    std::vector<std::vector<Eigen::Vector3f>> scans;
    std::vector<Eigen::Vector3d> origins;
    double frames = 0, planes = 0, a1_ms = 0;
    for (size_t i = 0; i < seq->size(); i += size_t(m_.frame_stride)) {
      PB_ASSIGN_OR_RETURN(SequenceFrame frame, seq->Frame(i));
      const Pose T = truth[i].pose();
      const auto t0 = std::chrono::steady_clock::now();
      PB_ASSIGN_OR_RETURN(p10::PlaneExtraction e, p10::ExtractPlanes(frame.depth, frame.rgb, frame.intrinsics, m_.extraction));
      a1_ms += Ms(t0);
      for (const p10::PlanarPolygon& p : e.planes) observed.push_back(p10::TransformPolygon(p, T));
      frames += 1, planes += double(e.planes.size());
      if ((i / size_t(m_.frame_stride)) % size_t(m_.octomap_frame_stride) == 0) {
        scans.push_back(WorldPoints(frame, T, m_.octomap_pixel_stride));
        origins.push_back(T.translation());
      }
    }
    f.frames.Set(row, frames);
    f.planes_per_frame.Set(row, planes / frames);
    f.algorithm1_ms.Set(row, a1_ms / frames);
    Submaps(truth, observed, row);
    const p10::OctoMapSize octo =
        p10::OctoMapOfScans(scans, origins, m_.octomap_resolution_m, p_.sensor.kinect.max_range_m);
    f.footprint_m2.Set(row, footprint_m2_);
    f.octomap_bytes.Set(row, double(octo.bytes));
    f.octomap_bytes_per_m2.Set(row, double(octo.bytes) / footprint_m2_);
    return Status::Ok();
  }

  void Submaps(const Trajectory& truth, const std::vector<p10::PlanarPolygon>& observed, ResultRow* row) const {
    const MapRows& f = Fields();
    const std::vector<Eigen::Vector3d> centres = SubmapCentres(truth, m_.submap_spacing_m);
    double planes = 0, matched = 0, angle = 0, offset = 0, bytes = 0, a2_ms = 0;
    for (const Eigen::Vector3d& c : centres) {
      const auto t0 = std::chrono::steady_clock::now();
      const std::vector<p10::PlanarPolygon> merged = p10::MergePlanes(observed, c, m_.merging);
      a2_ms += Ms(t0);
      planes += double(merged.size());
      bytes += double(p10::PlanarMapBytes(merged));
      for (const p10::PlaneMatch& m : p10::MatchPlanes(merged, truth_, m_.match_angle_deg, m_.match_distance_m)) {
        if (m.truth < 0) continue;
        matched += 1, angle += m.angle_deg, offset += m.distance_m;
      }
    }
    const double n = double(centres.size());
    f.submaps.Set(row, n);
    f.planes_per_submap.Set(row, planes / n);
    f.algorithm2_ms.Set(row, a2_ms / n);
    if (planes > 0) f.matched_fraction.Set(row, matched / planes);
    f.clutter_per_submap.Set(row, (planes - matched) / n);
    if (matched > 0) f.normal_error_deg.Set(row, angle / matched), f.offset_error_m.Set(row, offset / matched);
    f.map_bytes.Set(row, bytes);
    f.map_bytes_per_m2.Set(row, bytes / footprint_m2_);
  }

  ExperimentSpec spec_;
  p10mcl::MclFamilyParams p_;
  MapParams m_;
  std::shared_ptr<const worlds::Building> building_;
  std::vector<p10::PlanarPolygon> truth_;  // the building's structural planes (walls, floors, ceilings)
  double footprint_m2_ = 0.0;
  std::vector<p10mcl::PlannedRun> planned_;
  std::vector<size_t> trials_;  // run per trial
  std::vector<std::string> ids_;
};

}  // namespace

Result<std::unique_ptr<PlannedExperiment>> PlanP10PlanarMap(const ExperimentSpec& spec, const FamilyContext& context) {
  p10mcl::MclFamilyParams params;
  const ConfigNode& root = spec.root;
  PB_RETURN_IF_ERROR(p10mcl::ReadWorld(root, &params));
  PB_RETURN_IF_ERROR(p10mcl::ReadSensorAndFilter(root, &params));
  PB_RETURN_IF_ERROR(p10mcl::ReadRuns(root, spec.seed, *context.methods, &params));
  MapParams map;
  PB_RETURN_IF_ERROR(ReadMapping(root, &map));
  if (auto node = root.OptionalChild("mapping")) {
    const Status e = map.extraction.Validate(), m = map.merging.Validate();
    if (!e.ok()) return node->Error("extraction." + e.message());
    if (!m.ok()) return node->Error("merging." + m.message());
  }
  return std::unique_ptr<PlannedExperiment>(new P10PlanarMap(spec, std::move(params), std::move(map)));
}

}  // namespace perceptbench::experiments
