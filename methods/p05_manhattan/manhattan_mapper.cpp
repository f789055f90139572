#include "methods/p05_manhattan/manhattan_mapper.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>

#include <Eigen/Geometry>
#include <cmath>
#include <exception>
#include <nlohmann/json.hpp>
#include <unordered_map>

#include "datasets/core/check.h"
#include "datasets/core/param_checks.h"
#include "datasets/core/params_codec.h"
#include "datasets/core/rng.h"
#include "methods/p05_manhattan/label_map.h"

namespace perceptbench::p05 {

Status ManhattanMapperParams::Validate() const {
  PB_RETURN_IF_ERROR(normals.Validate().WithContext("normals"));
  PB_RETURN_IF_ERROR(msac.Validate().WithContext("msac"));
  PB_RETURN_IF_ERROR(icp.Validate().WithContext("icp"));
  PB_RETURN_IF_ERROR(params::RequireInRange("map_resolution_m", map_resolution_m, 0.001, 1.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("local_map_margin_m", local_map_margin_m, 0.0));
  return Status::Ok();
}

std::array<uint8_t, 3> LabelColor(ManhattanLabel label) {
  switch (label) {
    case ManhattanLabel::kX: return {220, 40, 40};
    case ManhattanLabel::kY: return {40, 170, 40};
    case ManhattanLabel::kZ: return {50, 90, 220};
    case ManhattanLabel::kNone: break;
  }
  return {150, 150, 150};
}

namespace {

constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;

bool UsesNormals(MapperRegistration r) { return r != MapperRegistration::kPclIcpRaw; }
bool UsesRotation(MapperRegistration r) {
  return r == MapperRegistration::kConstrainedIcp || r == MapperRegistration::kPclIcpDerotated;
}

// The integer cell of a map-frame point with its label (the OctoMap key less its offset: the same
// cell): 2 label bits, 20 bits per axis (+-13 km at 2.5 cm).
uint64_t CellKey(ManhattanLabel label, const Eigen::Vector3f& p, double cell_m) {
  uint64_t key = static_cast<uint64_t>(label);
  for (int a = 0; a < 3; ++a) {
    const int64_t c = static_cast<int64_t>(std::floor(p[a] / cell_m)) + (int64_t(1) << 19);
    key = (key << 20) | (static_cast<uint64_t>(c) & ((uint64_t(1) << 20) - 1));
  }
  return key;
}

// What a map cell has seen: the sums of its points and of their normals (map frame).
struct CellSums {
  Eigen::Vector3d point_sum = Eigen::Vector3d::Zero();
  Eigen::Vector3f normal_sum = Eigen::Vector3f::Zero();
  int count = 0;
};

struct Registered {
  Pose T_map_camera = Pose::Identity();
  int iterations = 0;
  int correspondences = 0;
  double rms_m = 0.0;
  Status status;
};

// A PCL ICP that tells its iterations and the last iteration's pairs (protected members).
template <class Icp>
struct Exposed : Icp {
  std::pair<int, int> Counts() const { return {this->nr_iterations_, int(this->correspondences_->size())}; }
};

// pcl::IterativeClosestPoint (point to point) or IterativeClosestPointWithNormals (point to plane on
// the target's normals) of `frame` (camera frame) onto `target` (map frame) from `start`.
Registered PclIcp(bool point_to_plane, const pcl::PointCloud<pcl::PointNormal>::Ptr& source,
                  const pcl::PointCloud<pcl::PointNormal>::Ptr& target, const Pose& start,
                  const ConstrainedIcpParams& p) {
  Registered out;
  out.T_map_camera = start;
  if (target->size() < size_t(p.min_correspondences) || source->size() < size_t(p.min_correspondences)) {
    out.status = InvalidInput("PCL ICP: " + std::to_string(source->size()) + " frame points, " +
                              std::to_string(target->size()) + " map cells (min_correspondences " +
                              std::to_string(p.min_correspondences) + ")");
    return out;
  }
  using PointToPoint = Exposed<pcl::IterativeClosestPoint<pcl::PointNormal, pcl::PointNormal>>;
  using PointToPlane = Exposed<pcl::IterativeClosestPointWithNormals<pcl::PointNormal, pcl::PointNormal>>;
  std::unique_ptr<pcl::IterativeClosestPoint<pcl::PointNormal, pcl::PointNormal>> icp;
  if (point_to_plane) {
    icp = std::make_unique<PointToPlane>();
  } else {
    icp = std::make_unique<PointToPoint>();
  }
  icp->setMaximumIterations(p.max_iterations);
  icp->setMaxCorrespondenceDistance(p.max_correspondence_m);
  // PCL compares the squared translation of an iteration and the cosine of its rotation angle.
  icp->setTransformationEpsilon(p.converged_translation_m * p.converged_translation_m);
  icp->setTransformationRotationEpsilon(std::cos(p.converged_rotation_deg * kRadPerDeg));
  icp->setInputSource(source);
  icp->setInputTarget(target);
  pcl::PointCloud<pcl::PointNormal> aligned;
  try {
    icp->align(aligned, start.matrix().cast<float>());
  } catch (const std::exception& e) {
    out.status = InternalError(std::string("PCL ICP threw: ") + e.what());
    return out;
  }
  const auto [iterations, pairs] = point_to_plane ? static_cast<PointToPlane&>(*icp).Counts()
                                                  : static_cast<PointToPoint&>(*icp).Counts();
  out.iterations = iterations;
  out.correspondences = pairs;
  const Eigen::Matrix4d m = icp->getFinalTransformation().cast<double>();
  if (!icp->hasConverged() || !m.allFinite() || pairs < p.min_correspondences) {
    out.status = InvalidInput("PCL ICP: no registration (" + std::to_string(pairs) + " pairs within " +
                              std::to_string(p.max_correspondence_m) + " m, min_correspondences " +
                              std::to_string(p.min_correspondences) + ")");
    return out;
  }
  out.rms_m = std::sqrt(icp->getFitnessScore(p.max_correspondence_m));
  out.T_map_camera.linear() = Eigen::Quaterniond(m.topLeftCorner<3, 3>()).normalized().toRotationMatrix();
  out.T_map_camera.translation() = m.topRightCorner<3, 1>();
  return out;
}

}  // namespace

struct ManhattanMapper::State {
  explicit State(double resolution_m) : map(resolution_m) {}
  OdometrySetup setup;
  LabelOctreeMap map;
  std::unordered_map<uint64_t, CellSums> cell_sums;  // per (label, cell) of the octree map
  bool started = false;                  // a frame is in the map
  Pose T_world_map = Pose::Identity();
  Pose T_map_prev = Pose::Identity();    // the last registered frame's T_map_camera
  Eigen::Matrix3d R_prev = Eigen::Matrix3d::Identity();  // its MSAC R_cam_world ((b), (c))
  bool have_R_prev = false;
  Pose T_world_last;                     // the pose a lost frame keeps
  Trajectory trajectory;
  StageTimes times;
};

Result<std::unique_ptr<OdometryEstimator>> ManhattanMapper::Create(MapperRegistration registration,
                                                                   const nlohmann::json& params_json) {
  Result<ManhattanMapperParams> params = params::FromJson<ManhattanMapperParams>(params_json);
  if (!params.ok()) return params.status();
  return std::unique_ptr<OdometryEstimator>(std::make_unique<ManhattanMapper>(registration, params.value()));
}

ManhattanMapper::ManhattanMapper(MapperRegistration registration, const ManhattanMapperParams& params)
    : registration_(registration), params_(params) {
  PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
}
ManhattanMapper::~ManhattanMapper() = default;

std::string ManhattanMapper::Name() const {
  switch (registration_) {
    case MapperRegistration::kConstrainedIcp: return kConstrainedName;
    case MapperRegistration::kPclIcpRaw: return kRawName;
    case MapperRegistration::kPclIcpDerotated: return kDerotatedName;
    case MapperRegistration::kPclPointToPlane: return kPointToPlaneName;
  }
  return kConstrainedName;
}

nlohmann::json ManhattanMapper::ParamsJson() const { return params::ToJson(params_); }

Status ManhattanMapper::Begin(const OdometrySetup& setup) {
  if (!setup.T_world_first_camera.matrix().allFinite()) {
    return InvalidInput(Name() + ": T_world_first_camera is not finite");
  }
  state_ = std::make_unique<State>(params_.map_resolution_m);
  state_->setup = setup;
  state_->T_world_last = setup.T_world_first_camera;
  return Status::Ok();
}

OdometryStepResult ManhattanMapper::Step(const SequenceFrame& frame) {
  OdometryStepResult step;
  step.index = frame.index;
  step.timestamp_s = frame.timestamp_s;
  const std::string context = Name() + ": frame " + std::to_string(frame.index);
  if (state_ == nullptr) {
    step.status = InvalidInput(context + ": Step before Begin");
    return step;
  }
  State& s = *state_;
  step.T_world_camera = s.T_world_last;

  // ---- points, normals, Manhattan frame, labels ----
  OrientedGrid grid;
  std::vector<ManhattanLabel> labels;
  Eigen::Matrix3d R_cam_world = Eigen::Matrix3d::Identity();
  if (UsesNormals(registration_)) {
    Result<OrientedGrid> oriented = EstimateIntegralNormals(frame.depth, frame.intrinsics, params_.normals, &step.times);
    if (!oriented.ok()) {
      step.status = oriented.status().WithContext(context);
      return step;
    }
    grid = std::move(oriented).value();
  }
  // The Manhattan fit, for the registrations that take its rotation ((b), (c)); (d) uses the normals
  // alone.
  if (UsesRotation(registration_)) {
    ManhattanPrior prior;
    prior.seed = StreamSeed(s.setup.seed, "frame=" + std::to_string(frame.index), "manhattan");
    if (s.have_R_prev) {
      prior.up_camera = s.R_prev.col(2);
      prior.previous_R_cam_world = s.R_prev;
    }
    const ManhattanMsacEstimator msac(params_.msac);
    ManhattanResult manhattan = msac.Estimate(grid, prior);
    for (const StageTime& stage : manhattan.times.stages) step.times.Add("manhattan", stage.ms);
    for (const auto& d : manhattan.diagnostics) {
      if (d.first == "valid_pixels") step.diagnostics.push_back({"valid_normals", d.second});
    }
    if (!manhattan.status.ok()) {
      step.status = manhattan.status.WithContext(context + " (lost)");
      return step;
    }
    R_cam_world = Eigen::Quaterniond(manhattan.R_cam_world).normalized().toRotationMatrix();
    labels = std::move(manhattan.labels);
  }
  if (!UsesNormals(registration_)) {
    if (frame.depth.empty() || frame.depth.width != frame.intrinsics.width ||
        frame.depth.height != frame.intrinsics.height) {
      step.status = InvalidInput(context + ": no depth image of the intrinsics' size");
      return step;
    }
    grid = DepthPointGrid(frame.depth, frame.intrinsics);
    labels.assign(grid.size(), ManhattanLabel::kNone);
  }
  // (c) keeps every finite point (None ones only for the map); (d) those with a normal; (a), (b) all,
  // unlabelled.
  const bool constrained = registration_ == MapperRegistration::kConstrainedIcp;
  const bool point_to_plane = registration_ == MapperRegistration::kPclPointToPlane;
  LabeledPoints points;
  std::vector<Eigen::Vector3f> normals;  // (d): camera-frame normals of `points`
  for (size_t i = 0; i < grid.size(); ++i) {
    if (!grid.points[i].allFinite()) continue;
    if (point_to_plane && !grid.normals[i].allFinite()) continue;
    points.points.push_back(grid.points[i]);
    points.labels.push_back(constrained ? labels[i] : ManhattanLabel::kNone);
    if (point_to_plane) normals.push_back(grid.normals[i]);
  }
  step.diagnostics.push_back({"points", double(points.size())});
  if (points.size() < size_t(params_.icp.min_correspondences)) {
    step.status = InvalidInput(context + ": " + std::to_string(points.size()) + " points, fewer than min_correspondences " +
                               std::to_string(params_.icp.min_correspondences) + " (lost)");
    return step;
  }

  // ---- registration against the local map, from the previous pose ----
  Pose start = s.T_map_prev;
  if (UsesRotation(registration_)) {
    // The previous frame's residual rotation (what ICP added to its de-rotation) on this frame's.
    const bool carry = s.started && params_.residual_start == ResidualStart::kPrevious;
    const Eigen::Matrix3d residual = carry ? Eigen::Matrix3d(s.T_map_prev.linear() * s.R_prev)
                                           : Eigen::Matrix3d::Identity();
    start.linear() = residual * R_cam_world.transpose();
  }
  Pose T_map_camera = start;
  if (s.started) {
    ScopedStageTimer local_timer(&step.times, "local_map");
    Eigen::AlignedBox3f box;
    const Eigen::Isometry3f T_start = start.cast<float>();
    for (const Eigen::Vector3f& q : points.points) box.extend(T_start * q);
    const Eigen::Vector3f margin = Eigen::Vector3f::Constant(float(params_.local_map_margin_m));
    LabeledPoints cells = s.map.OccupiedCellsIn(box.min() - margin, box.max() + margin);
    std::vector<Eigen::Vector3f> cell_normals(cells.size(), Eigen::Vector3f::Zero());
    for (size_t i = 0; i < cells.size(); ++i) {
      const auto it = s.cell_sums.find(CellKey(cells.labels[i], cells.points[i], params_.map_resolution_m));
      if (it == s.cell_sums.end()) continue;
      if (params_.map_points == MapPoints::kCentroids) cells.points[i] = (it->second.point_sum / it->second.count).cast<float>();
      cell_normals[i] = it->second.normal_sum;
    }
    local_timer.Stop();
    Registered registered;
    if (constrained) {
      ScopedStageTimer timer(&step.times, "registration");
      const LabeledIndex index(cells);
      const ConstrainedIcpResult r = ConstrainedIcp(index, points, start, params_.icp);
      registered = {r.T_map_camera, r.iterations, r.correspondences, r.rms_m, r.status};
    } else {
      ScopedStageTimer timer(&step.times, "registration");
      auto source = pcl::make_shared<pcl::PointCloud<pcl::PointNormal>>();
      auto target = pcl::make_shared<pcl::PointCloud<pcl::PointNormal>>();
      if (params_.icp.frame_cell_m > 0.0) {
        // The frame's points as their means per cubic cell (camera frame), in the order met.
        std::unordered_map<uint64_t, size_t> cell_of;
        std::vector<CellSums> sums;
        for (size_t i = 0; i < points.size(); ++i) {
          const auto [it, added] =
              cell_of.emplace(CellKey(ManhattanLabel::kNone, points.points[i], params_.icp.frame_cell_m), sums.size());
          if (added) sums.emplace_back();
          CellSums& cell = sums[it->second];
          cell.point_sum += points.points[i].cast<double>();
          if (point_to_plane) cell.normal_sum += normals[i];
          ++cell.count;
        }
        for (const CellSums& cell : sums) {
          pcl::PointNormal q;
          q.getVector3fMap() = (cell.point_sum / cell.count).cast<float>();
          q.getNormalVector3fMap() = point_to_plane ? cell.normal_sum.normalized() : Eigen::Vector3f::Zero();
          source->push_back(q);
        }
      } else {
        for (size_t i = 0; i < points.size(); ++i) {
          pcl::PointNormal q;
          q.getVector3fMap() = points.points[i];
          q.getNormalVector3fMap() = point_to_plane ? normals[i] : Eigen::Vector3f::Zero();
          source->push_back(q);
        }
      }
      for (size_t i = 0; i < cells.size(); ++i) {
        pcl::PointNormal q;
        q.getVector3fMap() = cells.points[i];
        q.getNormalVector3fMap() = Eigen::Vector3f::Zero();
        if (point_to_plane) {
          if (!(cell_normals[i].norm() > 1e-6f)) continue;
          q.getNormalVector3fMap() = cell_normals[i].normalized();
        }
        target->push_back(q);
      }
      registered = PclIcp(point_to_plane, source, target, start, params_.icp);
    }
    step.diagnostics.push_back({"icp_iterations", double(registered.iterations)});
    step.diagnostics.push_back({"icp_rms_m", registered.rms_m});
    if (!registered.status.ok()) {
      step.status = registered.status.WithContext(context + " (lost)");
      return step;
    }
    T_map_camera = registered.T_map_camera;
  } else {
    s.T_world_map = s.T_world_last * T_map_camera.inverse();  // the first usable frame at the given pose
  }

  // ---- into the map ----
  {
    ScopedStageTimer timer(&step.times, "map");
    s.map.Insert(points, T_map_camera);
    const Eigen::Matrix3f R = T_map_camera.linear().cast<float>();
    const Eigen::Vector3f t = T_map_camera.translation().cast<float>();
    for (size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector3f p = R * points.points[i] + t;
      CellSums& cell = s.cell_sums[CellKey(points.labels[i], p, params_.map_resolution_m)];
      cell.point_sum += p.cast<double>();
      ++cell.count;
      if (point_to_plane) cell.normal_sum += R * normals[i];
    }
  }
  s.T_map_prev = T_map_camera;
  if (UsesRotation(registration_)) {
    s.R_prev = R_cam_world;
    s.have_R_prev = true;
  }
  if (s.started) s.T_world_last = s.T_world_map * T_map_camera;  // the first frame keeps the given pose
  s.started = true;
  step.T_world_camera = s.T_world_last;
  s.trajectory.push_back(StampedPose::FromPose(frame.timestamp_s, s.T_world_last));
  s.times.Merge(step.times);
  return step;
}

OdometryResult ManhattanMapper::End() {
  OdometryResult result;
  if (state_ == nullptr) {
    result.status = InvalidInput(Name() + ": End before Begin");
    return result;
  }
  State& s = *state_;
  result.trajectory = s.trajectory;
  if (s.trajectory.empty()) result.status = InvalidInput(Name() + ": no frame was registered");
  if (params_.build_map) {
    ScopedStageTimer timer(&s.times, "map");
    const LabeledPoints cells = s.map.OccupiedCells();
    const Eigen::Isometry3f T = s.T_world_map.cast<float>();
    for (size_t i = 0; i < cells.size(); ++i) {
      Eigen::Vector3f p = cells.points[i];
      const auto it = s.cell_sums.find(CellKey(cells.labels[i], p, params_.map_resolution_m));
      if (params_.map_points == MapPoints::kCentroids && it != s.cell_sums.end()) {
        p = (it->second.point_sum / it->second.count).cast<float>();
      }
      result.map.points.push_back(T * p);
      result.map.colors.push_back(LabelColor(cells.labels[i]));
    }
  }
  result.times = s.times;
  return result;
}

}  // namespace perceptbench::p05
