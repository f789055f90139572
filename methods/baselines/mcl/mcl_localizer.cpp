#include "methods/baselines/mcl/mcl_localizer.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <vector>

#include "datasets/core/check.h"
#include "datasets/core/params_codec.h"
#include "datasets/core/rng.h"
#include "methods/baselines/mcl/likelihood_field.h"
#include "methods/common/planar_particles.h"

namespace perceptbench {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

Status MclParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("particles", particles, 1, 1000000));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("max_beams", max_beams, 1));
  PB_RETURN_IF_ERROR(params::RequireInRange("z_hit", z_hit, 0.0, 1.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("z_random", z_random, 0.0, 1.0));
  if (!(z_hit + z_random > 0.0)) return params::FieldError("z_random", "z_hit + z_random must be > 0");
  PB_RETURN_IF_ERROR(params::RequireGreater("sigma_hit_m", sigma_hit_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireGreater("likelihood_max_distance_m", likelihood_max_distance_m, 0.0));
  PB_RETURN_IF_ERROR(params::Nested("motion", motion.Validate()));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("update_min_translation_m", update_min_translation_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("update_min_rotation_rad", update_min_rotation_rad, 0.0));
  return Status::Ok();
}

struct MclLocalizer::State {
  std::unique_ptr<LikelihoodField> field;
  Rng rng;
  std::vector<Eigen::Vector3d> particles;  // (x, y, theta) of the base
  std::vector<double> weights;             // normalised
  std::optional<Eigen::Vector3d> last_odometry;         // planar odometry of the previous good frame
  std::optional<Eigen::Vector3d> last_update_odometry;  // ... at the last measurement update
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  size_t good_steps = 0;
  StageTimes times;
};

namespace {

// Uniform over the free cells, uniform heading.
Status SpreadGlobally(const worlds::OccupancyGrid& grid, int n, Rng& rng, std::vector<Eigen::Vector3d>* out) {
  std::vector<int> free;
  for (size_t i = 0; i < grid.cells.size(); ++i) {
    if (grid.cells[i] == worlds::OccupancyGrid::kFree) free.push_back(int(i));
  }
  if (free.empty()) return InvalidInput("the occupancy grid has no free cell");
  std::uniform_int_distribution<size_t> cell(0, free.size() - 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < n; ++k) {
    const int i = free[cell(rng)];
    const Eigen::Vector2d corner = grid.origin + grid.resolution_m * Eigen::Vector2d(i % grid.width, i / grid.width);
    const double x = corner.x() + unit(rng) * grid.resolution_m;
    const double y = corner.y() + unit(rng) * grid.resolution_m;
    out->push_back({x, y, WrapAngle(-kPi + unit(rng) * 2 * kPi)});
  }
  return Status::Ok();
}

// Table 6.3 in log space for one particle; `laser` is the laser's planar pose in the base frame.
double LogLikelihood(const Eigen::Vector3d& x, const Eigen::Vector3d& laser, const LaserScan& scan,
                     const std::vector<size_t>& beams, const LikelihoodField& field, const MclParams& p) {
  const double c = std::cos(x.z()), s = std::sin(x.z());
  const Eigen::Vector2d origin(x.x() + c * laser.x() - s * laser.y(), x.y() + s * laser.x() + c * laser.y());
  const double norm = 1.0 / std::sqrt(2.0 * kPi * p.sigma_hit_m * p.sigma_hit_m);
  const double random = p.z_random / scan.range_max_m;
  double q = 0.0;
  for (size_t k : beams) {
    const double z = scan.ranges[k];
    const double a = x.z() + laser.z() + scan.AngleOf(k);
    const Eigen::Vector2d end = origin + z * Eigen::Vector2d(std::cos(a), std::sin(a));
    const double d = field.DistanceAt(end);
    q += std::log(p.z_hit * norm * std::exp(-0.5 * d * d / (p.sigma_hit_m * p.sigma_hit_m)) + random);
  }
  return q;
}

// Table 4.4: M draws with one random offset; weights normalised.
std::vector<Eigen::Vector3d> LowVarianceResample(const std::vector<Eigen::Vector3d>& particles,
                                                 const std::vector<double>& weights, Rng& rng) {
  const size_t m = particles.size();
  std::vector<Eigen::Vector3d> out;
  out.reserve(m);
  const double r = std::uniform_real_distribution<double>(0.0, 1.0 / double(m))(rng);
  double c = weights[0];
  size_t i = 0;
  for (size_t k = 0; k < m; ++k) {
    const double u = r + double(k) / double(m);
    while (u > c && i + 1 < m) c += weights[++i];
    out.push_back(particles[i]);
  }
  return out;
}

}  // namespace

Result<std::unique_ptr<Localizer>> MclLocalizer::Create(const nlohmann::json& params_json) {
  return params::CreateMethod<Localizer, MclLocalizer, MclParams>(params_json);
}

MclLocalizer::MclLocalizer(const MclParams& params) : params_(params) {
  PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
}
MclLocalizer::~MclLocalizer() = default;

nlohmann::json MclLocalizer::ParamsJson() const { return params::ToJson(params_); }

Status MclLocalizer::Begin(const LocalizationSetup& setup) {
  state_.reset();
  const std::string context = std::string(kName) + ": ";
  const worlds::OccupancyGrid* grid = setup.map.grid.get();
  if (grid == nullptr) return InvalidInput(context + "the map has no occupancy grid");
  if (grid->width <= 0 || grid->height <= 0 || grid->cells.size() != size_t(grid->width) * grid->height ||
      !(grid->resolution_m > 0)) {
    return InvalidInput(context + "malformed occupancy grid");
  }
  auto state = std::make_unique<State>();
  state->rng.seed(setup.seed);
  const Status spread = setup.initial.global
                            ? SpreadGlobally(*grid, params_.particles, state->rng, &state->particles)
                            : DrawFromGaussianBelief(setup.initial, params_.particles, state->rng, &state->particles);
  if (!spread.ok()) return spread.WithContext(std::string(kName));
  state->field = std::make_unique<LikelihoodField>(*grid, params_.likelihood_max_distance_m);
  state->weights.assign(state->particles.size(), 1.0 / double(state->particles.size()));
  WeightedPlanarEstimate(state->particles, state->weights, &state->mean, &state->covariance);
  state_ = std::move(state);
  return Status::Ok();
}

LocalizationStepResult MclLocalizer::Step(const SequenceFrame& frame) {
  LocalizationStepResult step;
  step.index = frame.index;
  step.timestamp_s = frame.timestamp_s;
  const std::string context = std::string(kName) + ": frame " + std::to_string(frame.index) + ": ";
  if (state_ == nullptr) {
    step.status = InvalidInput(context + "Step before a successful Begin");
    return step;
  }
  State& s = *state_;
  step.pose = s.mean;
  step.covariance = s.covariance;
  if (!frame.odometry.has_value()) {
    step.status = InvalidInput(context + "no odometry");
  } else if (!frame.laser.has_value() || frame.laser->ranges.empty() || !(frame.laser->range_max_m > 0)) {
    step.status = InvalidInput(context + "no laser scan");
  }
  if (!step.status.ok()) return step;
  const LaserScan& scan = *frame.laser;
  const Eigen::Vector3d odom = PlanarPose(*frame.odometry, /*forward_is_z=*/false);
  if (s.last_odometry.has_value()) {
    ScopedStageTimer timer(&step.times, "motion");
    for (Eigen::Vector3d& p : s.particles) p = SampleMotionModelOdometry(*s.last_odometry, odom, p, params_.motion, s.rng);
  }
  s.last_odometry = odom;
  bool update = !s.last_update_odometry.has_value();
  if (!update) {
    const OdometryDeltas d = OdometryDeltasOf(*s.last_update_odometry, odom);
    update = d.trans >= params_.update_min_translation_m ||
             std::abs(WrapAngle(odom.z() - s.last_update_odometry->z())) >= params_.update_min_rotation_rad;
  }
  double effective = double(s.particles.size());
  if (update) {
    s.last_update_odometry = odom;
    ScopedStageTimer timer(&step.times, "measurement");
    std::vector<size_t> beams;
    const size_t n = scan.ranges.size(), m = std::min<size_t>(n, size_t(params_.max_beams));
    for (size_t j = 0; j < m; ++j) {
      const size_t k = j * n / m;
      const float z = scan.ranges[k];
      if (std::isfinite(z) && z >= scan.range_min_m && z < scan.range_max_m) beams.push_back(k);
    }
    const Eigen::Vector3d laser = PlanarPose(frame.T_base_laser, /*forward_is_z=*/false);
    std::vector<double> log_w(s.particles.size());
    for (size_t i = 0; i < s.particles.size(); ++i) {
      log_w[i] = LogLikelihood(s.particles[i], laser, scan, beams, *s.field, params_);
    }
    const double best = *std::max_element(log_w.begin(), log_w.end());
    double sum = 0.0, sum_sq = 0.0;
    for (size_t i = 0; i < log_w.size(); ++i) sum += (s.weights[i] = std::exp(log_w[i] - best));
    for (double& w : s.weights) sum_sq += (w /= sum) * w;
    effective = 1.0 / sum_sq;
    timer.Stop();
    ScopedStageTimer resample_timer(&step.times, "resample");
    s.particles = LowVarianceResample(s.particles, s.weights, s.rng);
    s.weights.assign(s.particles.size(), 1.0 / double(s.particles.size()));
  }
  WeightedPlanarEstimate(s.particles, s.weights, &s.mean, &s.covariance);
  step.pose = s.mean;
  step.covariance = s.covariance;
  step.diagnostics = {{"updated", update ? 1.0 : 0.0}, {"effective_particles", effective}};
  ++s.good_steps;
  s.times.Merge(step.times);
  return step;
}

LocalizationResult MclLocalizer::End() {
  LocalizationResult result;
  if (state_ == nullptr) {
    result.status = InvalidInput(std::string(kName) + ": End before a successful Begin");
    return result;
  }
  if (state_->good_steps == 0) result.status = InvalidInput(std::string(kName) + ": no frame was used");
  result.times = state_->times;
  return result;
}

}  // namespace perceptbench
