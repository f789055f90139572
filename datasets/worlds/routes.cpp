#include "datasets/worlds/routes.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "datasets/core/param_checks.h"
#include "datasets/core/rng.h"
#include "datasets/worlds/occupancy_grid.h"
#include "datasets/worlds/path_planner.h"

namespace perceptbench::worlds {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kStepM = 0.02;  // path resampling step

// The free cell of room `r` with the largest clearance (ties: the lowest cell index).
Result<Eigen::Vector2d> Waypoint(const Building& b, const OccupancyGrid& g, const std::vector<float>& clear, const Room& r,
                                 double clearance_m) {
  double best = -1.0;
  Eigen::Vector2d at = r.centre;
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      const float c = clear[static_cast<size_t>(iy) * g.width + ix];
      if (c > best && b.RoomAt(r.floor, g.CellCentre(ix, iy)) == r.id) best = c, at = g.CellCentre(ix, iy);
    }
  }
  if (best < clearance_m) return NotFound(r.name + ": no place keeps clearance_m = " + params::FormatNumber(clearance_m));
  return at;
}

std::vector<Eigen::Vector2d> Resample(const std::vector<Eigen::Vector2d>& poly) {
  std::vector<Eigen::Vector2d> out = {poly.front()};
  double carry = 0.0;
  for (size_t i = 1; i < poly.size(); ++i) {
    const Eigen::Vector2d d = poly[i] - poly[i - 1];
    const double len = d.norm();
    double s = kStepM - carry;
    for (; s <= len; s += kStepM) out.push_back(poly[i - 1] + d * (s / len));
    carry = len - (s - kStepM);
  }
  if ((out.back() - poly.back()).norm() > 1e-9) out.push_back(poly.back());
  return out;
}

// Centred moving average over 2 * half + 1 samples. Open paths: the window shrinks at the ends, which
// stay fixed. Closed paths (last point = first): the window wraps around, so every lap is the same.
std::vector<Eigen::Vector2d> Smooth(const std::vector<Eigen::Vector2d>& p, int half, bool closed) {
  std::vector<Eigen::Vector2d> out(p.size());
  const int n = static_cast<int>(p.size());
  const int period = n - 1;
  for (int i = 0; i < n; ++i) {
    const int h = closed ? std::min(half, (period - 1) / 2) : std::min({half, i, n - 1 - i});
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (int k = -h; k <= h; ++k) sum += closed ? p[((i + k) % period + period) % period] : p[i + k];
    out[i] = sum / (2 * h + 1);
  }
  return out;
}

// Sum of three sinusoids per axis near `freq`, amplitude `amp` (|value| <= amp).
struct Wobble {
  double freq[6][3], phase[6][3];
  Wobble(double f, Rng& rng) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (auto& axis : freq) for (double& x : axis) x = f * (0.6 + 0.8 * unit(rng));
    for (auto& axis : phase) for (double& x : axis) x = 2 * kPi * unit(rng);
  }
  double At(int axis, double t) const {
    double v = 0.0;
    for (int j = 0; j < 3; ++j) v += std::sin(2 * kPi * freq[axis][j] * t + phase[axis][j]) / 3.0;
    return v;
  }
};

// Adds hand-held sway and shake: translations in the world, rotations in the sensor frame.
Pose HandHeld(const Pose& T, double t, const RouteParams& p, const Wobble& sway, const Wobble& shake) {
  Eigen::Vector3d dt, dr;
  for (int a = 0; a < 3; ++a) {
    dt[a] = p.sway_translation_m * sway.At(a, t) + p.shake_translation_m * shake.At(a, t);
    dr[a] = (p.sway_rotation_deg * sway.At(3 + a, t) + p.shake_rotation_deg * shake.At(3 + a, t)) * kPi / 180;
  }
  Pose out = T;
  out.translation() += dt;
  out.linear() = T.linear() * (Eigen::AngleAxisd(dr.x(), Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(dr.y(), Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(dr.z(), Eigen::Vector3d::UnitZ())).toRotationMatrix();
  return out;
}

double WrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

}  // namespace

Status RouteParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("speed_mps", speed_mps, 0.01, 10.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("sensor_rate_hz", sensor_rate_hz, 0.1, 1000.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("sensor_height_m", sensor_height_m, 0.05, 3.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("sensor_pitch_deg", sensor_pitch_deg, -80.0, 80.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("clearance_m", clearance_m, 0.0, 2.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("smoothing_m", smoothing_m, 0.0, 10.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("max_yaw_rate_deg_s", max_yaw_rate_deg_s, 1.0, 10000.0));
  if (laps < 1 || laps > 1000) return params::FieldError("laps", "must be in [1, 1000]");
  if (laps > 1 && !loop) return params::FieldError("laps", "more than one lap needs loop: true");
  for (double v : {sway_translation_m, sway_rotation_deg, sway_frequency_hz, shake_translation_m, shake_rotation_deg,
                   shake_frequency_hz}) {
    if (!(v >= 0.0 && v < 100.0)) return params::FieldError("sway_* / shake_*", "must be in [0, 100)");
  }
  return Status::Ok();
}

std::vector<int> RoomTour(const Building& b, int floor) {
  std::vector<int> out;
  for (const Room& r : b.rooms) {
    if (r.floor == floor && r.type != RoomType::kStairwell) out.push_back(r.id);
  }
  return out;
}

Result<std::vector<Eigen::Vector2d>> RoutePath(const Building& b, int floor, const std::vector<int>& rooms,
                                               const RouteParams& p) {
  PB_RETURN_IF_ERROR(p.Validate());
  if (rooms.size() < 2) return InvalidInput("route: needs at least two rooms");
  OccupancyGridOptions o;
  o.include_furniture = true;
  const OccupancyGrid g = MakeOccupancyGrid(b, floor, o);
  const std::vector<float> clear = ClearanceMap(g);
  std::vector<Eigen::Vector2d> stops;
  for (int id : rooms) {
    if (id < 0 || id >= static_cast<int>(b.rooms.size()) || b.rooms[id].floor != floor) {
      return InvalidInput("route: room " + std::to_string(id) + " is not on floor " + std::to_string(floor));
    }
    PB_ASSIGN_OR_RETURN(Eigen::Vector2d w, Waypoint(b, g, clear, b.rooms[id], p.clearance_m));
    stops.push_back(w);
  }
  if (p.loop) stops.push_back(stops.front());
  std::vector<Eigen::Vector2d> poly;
  for (int lap = 0; lap < p.laps; ++lap) {
    for (size_t i = 0; i + 1 < stops.size(); ++i) {
      Result<std::vector<Eigen::Vector2d>> leg = PlanPath(g, clear, stops[i], stops[i + 1], p.clearance_m);
      if (!leg.ok()) return leg.status().WithContext("route: " + b.rooms[rooms[i]].name + " to the next room");
      poly.insert(poly.end(), leg->begin() + (poly.empty() ? 0 : 1), leg->end());
    }
  }
  return Smooth(Resample(poly), static_cast<int>(std::round(p.smoothing_m / (2 * kStepM))), p.loop);
}

Result<Trajectory> MakeRouteTrajectory(const Building& b, int floor, const std::vector<int>& rooms,
                                       const RouteParams& p, uint64_t stream_seed) {
  PB_ASSIGN_OR_RETURN(const std::vector<Eigen::Vector2d> path, RoutePath(b, floor, rooms, p));
  if (path.size() < 2) return InvalidInput("route: the rooms' waypoints coincide");
  Rng rng(stream_seed);
  const Wobble sway(p.sway_frequency_hz, rng), shake(p.shake_frequency_hz, rng);
  const double dt = 1.0 / p.sensor_rate_hz, length = kStepM * (path.size() - 1);
  const int lead = std::max(1, static_cast<int>(std::round(0.1 / kStepM)));  // tangent over +-10 cm
  const double pitch = p.sensor_pitch_deg * kPi / 180, max_turn = p.max_yaw_rate_deg_s * kPi / 180 * dt;
  Trajectory out;
  double yaw = 0.0;
  for (int k = 0; k * dt * p.speed_mps <= length; ++k) {
    const double s = k * dt * p.speed_mps / kStepM;
    const int i = std::min(static_cast<int>(s), static_cast<int>(path.size()) - 2);
    const Eigen::Vector2d xy = path[i] + (path[i + 1] - path[i]) * (s - i);
    const int lo = std::max(0, i - lead), hi = std::min(static_cast<int>(path.size()) - 1, i + 1 + lead);
    const Eigen::Vector2d tangent = path[hi] - path[lo];
    const double target = std::atan2(tangent.y(), tangent.x());
    yaw = k == 0 ? target : yaw + std::clamp(WrapAngle(target - yaw), -max_turn, max_turn);
    const Eigen::Vector3d eye(xy.x(), xy.y(), b.FloorZ(floor) + p.sensor_height_m);
    const Eigen::Vector3d forward(std::cos(yaw) * std::cos(pitch), std::sin(yaw) * std::cos(pitch), -std::sin(pitch));
    Pose T = LookAt(eye, eye + forward, Eigen::Vector3d::UnitZ());
    if (p.hand_held) T = HandHeld(T, k * dt, p, sway, shake);
    out.push_back(StampedPose::FromPose(k * dt, T));
  }
  return out;
}

}  // namespace perceptbench::worlds
