#include "methods/p10_rgbd_mcl/p10_localizer.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <vector>

#include "datasets/core/check.h"
#include "datasets/core/params_codec.h"
#include "datasets/core/rng.h"
#include "datasets/trajectories/odometry_model.h"
#include "methods/common/planar_particles.h"

namespace perceptbench::p10 {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The pixel-grid points of the depth in the level frame, homogeneous (4 x N).
Eigen::Matrix4Xf GridPoints(const DepthImage& depth, const CameraIntrinsics& k, const Pose& T_level_camera,
                            const P10MclParams& p) {
  std::vector<Eigen::Vector3f> pts;
  for (int r = 0; r < p.grid_rows; ++r) {
    const int v = std::min(depth.height - 1, int((r + 0.5) * depth.height / p.grid_rows));
    for (int c = 0; c < p.grid_columns; ++c) {
      const int u = std::min(depth.width - 1, int((c + 0.5) * depth.width / p.grid_columns));
      const float z = depth.at(u, v);
      if (z > 0 && std::isfinite(z)) pts.push_back((T_level_camera * k.Unproject(u, v, z)).cast<float>());
    }
  }
  Eigen::Matrix4Xf out(4, pts.size());
  for (size_t i = 0; i < pts.size(); ++i) out.col(i) << pts[i], 1.0f;
  return out;
}

// The particles from a Gaussian belief, rates 0.
Status SpreadGaussian(const PoseBelief& belief, int n, Rng& rng, std::vector<Particle>* out) {
  if (belief.global) return InvalidInput("the paper assumes a known initial distribution: a global belief is not supported");
  std::vector<Eigen::Vector3d> poses;
  PB_RETURN_IF_ERROR(DrawFromGaussianBelief(belief, n, rng, &poses));
  for (const Eigen::Vector3d& pose : poses) out->push_back({pose, Eigen::Vector3d::Zero()});
  return Status::Ok();
}

void Estimate(const std::vector<Particle>& p, const std::vector<double>& w, EstimateKind kind, Eigen::Vector3d* mean,
              Eigen::Matrix3d* covariance) {
  std::vector<Eigen::Vector3d> poses;
  poses.reserve(p.size());
  for (const Particle& q : p) poses.push_back(q.pose);
  WeightedPlanarEstimate(poses, w, mean, covariance);
  if (kind == EstimateKind::kBestParticle) *mean = p[std::max_element(w.begin(), w.end()) - w.begin()].pose;
}

}  // namespace

Status P10MclParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("particles", particles, 1, 1000000));
  PB_RETURN_IF_ERROR(params::Nested("motion", motion.Validate()));
  PB_RETURN_IF_ERROR(params::Nested("likelihood", likelihood.Validate()));
  PB_RETURN_IF_ERROR(params::RequireInRange("resample_ess_fraction", resample_ess_fraction, 0.0, 1.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("grid_columns", grid_columns, 1, 4096));
  PB_RETURN_IF_ERROR(params::RequireInRange("grid_rows", grid_rows, 1, 4096));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("submap_radius_m", submap_radius_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireFinite("floor_z_m", floor_z_m));
  PB_RETURN_IF_ERROR(params::RequireGreater("floor_band_m", floor_band_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("floor_max_tilt_deg", floor_max_tilt_deg, 0.0, 90.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("floor_pixel_stride", floor_pixel_stride, 1, 256));
  PB_RETURN_IF_ERROR(params::RequireInRange("floor_min_inliers", floor_min_inliers, 3, 1000000));
  return Status::Ok();
}

Pose LevelFromCamera(const DepthImage& depth, const CameraIntrinsics& k, const Pose& T_base_camera,
                     const P10MclParams& p, bool* floor_found) {
  *floor_found = false;
  if (p.attitude == AttitudeSource::kMount) return T_base_camera;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  for (int v = 0; v < depth.height; v += p.floor_pixel_stride) {
    for (int u = 0; u < depth.width; u += p.floor_pixel_stride) {
      const float z = depth.at(u, v);
      if (!(z > 0) || !std::isfinite(z)) continue;
      const Eigen::Vector3d b = T_base_camera * k.Unproject(u, v, z);
      if (std::abs(b.z()) <= p.floor_band_m) cloud->push_back(pcl::PointXYZ(float(b.x()), float(b.y()), float(b.z())));
    }
  }
  if (int(cloud->size()) < p.floor_min_inliers) return T_base_camera;
  cloud->is_dense = true;
  pcl::SACSegmentation<pcl::PointXYZ> sac;
  sac.setOptimizeCoefficients(true);
  sac.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setAxis(Eigen::Vector3f::UnitZ());
  sac.setEpsAngle(p.floor_max_tilt_deg * kPi / 180.0);
  sac.setDistanceThreshold(0.03);
  sac.setMaxIterations(200);
  sac.setInputCloud(cloud);
  pcl::ModelCoefficients coefficients;
  pcl::PointIndices inliers;
  sac.segment(inliers, coefficients);
  if (int(inliers.indices.size()) < p.floor_min_inliers || coefficients.values.size() != 4) return T_base_camera;
  Eigen::Vector3d n(coefficients.values[0], coefficients.values[1], coefficients.values[2]);
  double d = -coefficients.values[3];
  if (!(n.norm() > 0)) return T_base_camera;
  d /= n.norm();
  n.normalize();
  if (n.z() < 0) n = -n, d = -d;  // n . p = d on the floor, n up
  Pose correction = Pose::Identity();
  correction.linear() = Eigen::Quaterniond::FromTwoVectors(n, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  correction.translation() = Eigen::Vector3d(0, 0, -d);
  *floor_found = true;
  return correction * T_base_camera;
}

struct P10MclLocalizer::State {
  Rng rng;
  std::vector<PlanarPolygon> planes;
  std::vector<Particle> particles;
  std::vector<double> weights;  // normalised
  std::optional<Eigen::Vector3d> last_odometry;
  double last_time_s = 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  size_t good_steps = 0;
  StageTimes times;
};

Result<std::unique_ptr<Localizer>> P10MclLocalizer::CreatePlanes(const nlohmann::json& j) {
  Result<P10MclParams> p = params::FromJson<P10MclParams>(j);
  if (!p.ok()) return p.status();
  return std::unique_ptr<Localizer>(std::make_unique<P10MclLocalizer>(p.value(), Variant::kPlanes));
}

Result<std::unique_ptr<Localizer>> P10MclLocalizer::CreateVoOnly(const nlohmann::json& j) {
  Result<P10MclParams> p = params::FromJson<P10MclParams>(j);
  if (!p.ok()) return p.status();
  return std::unique_ptr<Localizer>(std::make_unique<P10MclLocalizer>(p.value(), Variant::kVoOnly));
}

P10MclLocalizer::P10MclLocalizer(const P10MclParams& params, Variant variant) : params_(params), variant_(variant) {
  PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
}
P10MclLocalizer::~P10MclLocalizer() = default;

std::string P10MclLocalizer::Name() const { return variant_ == Variant::kPlanes ? kPlanesName : kVoOnlyName; }
nlohmann::json P10MclLocalizer::ParamsJson() const { return params::ToJson(params_); }

Status P10MclLocalizer::Begin(const LocalizationSetup& setup) {
  state_.reset();
  auto state = std::make_unique<State>();
  if (variant_ == Variant::kPlanes) {
    if (setup.map.planes == nullptr || setup.map.planes->triangles.empty()) {
      return InvalidInput(Name() + ": the map has no planes");
    }
    state->planes = PolygonsFromMesh(*setup.map.planes);
    if (state->planes.empty()) return InvalidInput(Name() + ": the map's mesh has no planar polygon");
  }
  state->rng.seed(setup.seed);
  const Status spread = SpreadGaussian(setup.initial, params_.particles, state->rng, &state->particles);
  if (!spread.ok()) return spread.WithContext(Name());
  state->weights.assign(state->particles.size(), 1.0 / double(state->particles.size()));
  Estimate(state->particles, state->weights, params_.estimate, &state->mean, &state->covariance);
  state_ = std::move(state);
  return Status::Ok();
}

namespace {

// The planes of the submap: those whose polygon comes within `radius` of the floor point below
// `mean` (radius 0: all).
std::vector<size_t> Submap(const std::vector<PlanarPolygon>& planes, const Eigen::Vector3d& mean, double floor_z,
                           double radius) {
  std::vector<size_t> out;
  const Eigen::Vector3d at(mean.x(), mean.y(), floor_z);
  for (size_t i = 0; i < planes.size(); ++i) {
    if (radius <= 0 || PolygonDistance(planes[i], at) <= radius) out.push_back(i);
  }
  return out;
}

// Eq. 12: w <- w * p(Z | A) (log-likelihoods shifted by their maximum), normalised.
void Reweight(const std::vector<double>& log_p, std::vector<double>* w) {
  const double best = *std::max_element(log_p.begin(), log_p.end());
  double sum = 0.0;
  for (size_t i = 0; i < w->size(); ++i) sum += ((*w)[i] *= std::exp(log_p[i] - best));
  if (!(sum > 0) || !std::isfinite(sum)) {
    w->assign(w->size(), 1.0 / double(w->size()));
    return;
  }
  for (double& v : *w) v /= sum;
}

struct Measurement {
  size_t points = 0, planes = 0;
  double effective = 0.0;  // ESS after the reweighting
  bool floor_found = false;
};

// Eqs. 9-12 on every particle: the frame's grid points against the submap, the weights updated.
Measurement Measure(const SequenceFrame& frame, const P10MclParams& p, const std::vector<PlanarPolygon>& planes,
                    const Eigen::Vector3d& mean, const std::vector<Particle>& particles, std::vector<double>* weights) {
  Measurement m;
  m.effective = EffectiveSampleSize(*weights);
  const Pose T_level_camera = LevelFromCamera(frame.depth, frame.intrinsics, frame.T_base_camera, p, &m.floor_found);
  const Eigen::Matrix4Xf grid = GridPoints(frame.depth, frame.intrinsics, T_level_camera, p);
  m.points = size_t(grid.cols());
  if (grid.cols() == 0) return m;
  const std::vector<size_t> subset = Submap(planes, mean, p.floor_z_m, p.submap_radius_m);
  m.planes = subset.size();
  std::vector<double> log_p(particles.size());
  const LikelihoodTerms terms(p.likelihood);
  const PlaneRows rows = PlaneRowsOf(planes, subset);
  for (size_t i = 0; i < particles.size(); ++i) {
    const Eigen::Vector3d& x = particles[i].pose;
    if (p.likelihood.distance == DistanceKind::kInfinitePlane) {
      log_p[i] = LogLikelihoodInfinite(grid, x, p.floor_z_m, rows, terms);
    } else {
      Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
      T.linear() = Eigen::AngleAxisf(float(x.z()), Eigen::Vector3f::UnitZ()).toRotationMatrix();
      T.translation() = Eigen::Vector3f(float(x.x()), float(x.y()), float(p.floor_z_m));
      const Eigen::Matrix3Xf world = T * grid.topRows<3>();
      log_p[i] = LogLikelihood(world, planes, subset, p.likelihood);
    }
  }
  Reweight(log_p, weights);
  m.effective = EffectiveSampleSize(*weights);
  return m;
}

}  // namespace

LocalizationStepResult P10MclLocalizer::Step(const SequenceFrame& frame) {
  LocalizationStepResult step;
  step.index = frame.index;
  step.timestamp_s = frame.timestamp_s;
  const std::string context = Name() + ": frame " + std::to_string(frame.index) + ": ";
  if (state_ == nullptr) {
    step.status = InvalidInput(context + "Step before a successful Begin");
    return step;
  }
  State& s = *state_;
  step.pose = s.mean;
  step.covariance = s.covariance;
  if (!frame.odometry.has_value()) {
    step.status = InvalidInput(context + "no visual odometry");
  } else if (frame.depth.empty() || frame.depth.width != frame.intrinsics.width ||
             frame.depth.height != frame.intrinsics.height || frame.depth.channels != 1) {
    step.status = InvalidInput(context + "no depth image of the intrinsics' size");
  } else if (s.last_odometry.has_value() && !(frame.timestamp_s > s.last_time_s)) {
    step.status = InvalidInput(context + "timestamp not after the previous frame's");
  }
  if (!step.status.ok()) return step;
  const Eigen::Vector3d odom = PlanarPose(*frame.odometry, /*forward_is_z=*/false);
  if (s.last_odometry.has_value()) {
    ScopedStageTimer timer(&step.times, "motion");
    VoStep vo;
    vo.valid = !frame.odometry_outage;
    vo.dt_s = frame.timestamp_s - s.last_time_s;
    const Eigen::Vector3d& a = *s.last_odometry;
    const double c = std::cos(a.z()), sn = std::sin(a.z());
    vo.v_m = c * (odom.x() - a.x()) + sn * (odom.y() - a.y());
    vo.w_m = -sn * (odom.x() - a.x()) + c * (odom.y() - a.y());
    vo.yaw_rad = WrapAngle(odom.z() - a.z());
    for (Particle& p : s.particles) Propagate(vo, params_.motion, s.rng, &p);
  }
  s.last_odometry = odom;
  s.last_time_s = frame.timestamp_s;
  Measurement m;
  m.effective = double(s.particles.size());
  double resampled = 0;
  if (variant_ == Variant::kPlanes) {
    {
      ScopedStageTimer timer(&step.times, "measurement");
      m = Measure(frame, params_, s.planes, s.mean, s.particles, &s.weights);
    }
    if (m.points > 0 && m.effective / double(s.particles.size()) < params_.resample_ess_fraction) {
      ScopedStageTimer resample_timer(&step.times, "resample");
      const std::vector<size_t> pick = ResidualResample(s.weights, s.rng);
      std::vector<Particle> next;
      next.reserve(pick.size());
      for (size_t i : pick) next.push_back(s.particles[i]);
      s.particles = std::move(next);
      s.weights.assign(s.particles.size(), 1.0 / double(s.particles.size()));
      resampled = 1;
    }
  }
  Estimate(s.particles, s.weights, params_.estimate, &s.mean, &s.covariance);
  step.pose = s.mean;
  step.covariance = s.covariance;
  step.diagnostics = {{"points", double(m.points)},
                      {"planes", double(m.planes)},
                      {"effective_particles", m.effective},
                      {"resampled", resampled},
                      {"vo_outage", frame.odometry_outage ? 1.0 : 0.0},
                      {"floor_found", m.floor_found ? 1.0 : 0.0}};
  ++s.good_steps;
  s.times.Merge(step.times);
  return step;
}

LocalizationResult P10MclLocalizer::End() {
  LocalizationResult result;
  if (state_ == nullptr) {
    result.status = InvalidInput(Name() + ": End before a successful Begin");
    return result;
  }
  if (state_->good_steps == 0) result.status = InvalidInput(Name() + ": no frame was used");
  result.times = state_->times;
  return result;
}

}  // namespace perceptbench::p10
