#include "datasets/worlds/routes.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "datasets/core/param_checks.h"
#include "datasets/core/rng.h"
#include "datasets/worlds/occupancy_grid.h"
#include "datasets/worlds/path_planner.h"

namespace perceptbench::worlds {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kStepM = 0.02;  // path resampling step
// Extra distance of the stair's hand-over points from walls and the flight's opening, so the planner's
// start cell keeps the clearance despite the occupancy grid's cells (5 cm).
constexpr double kStairMarginM = 0.1;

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

// Path points are (world x, world y, feet z): the floor level, or the stair's rise on a flight.
using Polyline = std::vector<Eigen::Vector3d>;

Polyline Resample(const Polyline& poly) {
  Polyline out = {poly.front()};
  double carry = 0.0;
  for (size_t i = 1; i < poly.size(); ++i) {
    const Eigen::Vector3d d = poly[i] - poly[i - 1];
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
Polyline Smooth(const Polyline& p, int half, bool closed) {
  Polyline out(p.size());
  const int n = static_cast<int>(p.size());
  const int period = n - 1;
  for (int i = 0; i < n; ++i) {
    const int h = closed ? std::min(half, (period - 1) / 2) : std::min({half, i, n - 1 - i});
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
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

Status RequireOnFloor(const Building& b, int floor, const std::vector<int>& rooms) {
  for (int id : rooms) {
    if (id < 0 || id >= static_cast<int>(b.rooms.size()) || b.rooms[id].floor != floor) {
      return InvalidInput("route: room " + std::to_string(id) + " is not on floor " + std::to_string(floor));
    }
  }
  return Status::Ok();
}

// The furnished occupancy grid and clearance map of each floor a route uses, made once.
class LegPlanner {
 public:
  LegPlanner(const Building& b, double clearance_m) : b_(b), clearance_m_(clearance_m) {}
  double clearance_m() const { return clearance_m_; }
  // The clearance map's value at world `xy` on `floor` (0 off the grid), metres.
  double ClearanceAt(int floor, const Eigen::Vector2d& xy) {
    const FloorMap& m = Map(floor);
    int ix = 0, iy = 0;
    return m.grid.CellOf(xy, &ix, &iy) ? m.clear[static_cast<size_t>(iy) * m.grid.width + ix] : 0.0;
  }

  Result<Eigen::Vector2d> WaypointOf(int room) {
    const Room& r = b_.rooms[room];
    const FloorMap& m = Map(r.floor);
    return Waypoint(b_, m.grid, m.clear, r, clearance_m_);
  }
  // Appends the planned leg on `floor` (feet at the floor level) to `poly`, without its first point
  // when `poly` already ends there.
  Status AppendLeg(int floor, const Eigen::Vector2d& from, const Eigen::Vector2d& to, Polyline* poly) {
    const FloorMap& m = Map(floor);
    PB_ASSIGN_OR_RETURN(const std::vector<Eigen::Vector2d> leg, PlanPath(m.grid, m.clear, from, to, clearance_m_));
    for (size_t i = poly->empty() ? 0 : 1; i < leg.size(); ++i) poly->emplace_back(leg[i].x(), leg[i].y(), b_.FloorZ(floor));
    return Status::Ok();
  }

 private:
  struct FloorMap {
    OccupancyGrid grid;
    std::vector<float> clear;
  };
  const FloorMap& Map(int floor) {
    auto it = maps_.find(floor);
    if (it == maps_.end()) {
      OccupancyGridOptions o;
      o.include_furniture = true;
      FloorMap m{MakeOccupancyGrid(b_, floor, o), {}};
      m.clear = ClearanceMap(m.grid);
      it = maps_.emplace(floor, std::move(m)).first;
    }
    return it->second;
  }
  const Building& b_;
  double clearance_m_;
  std::map<int, FloorMap> maps_;
};

// Feet points up the flight of `s`, layout frame then sheared: the landing's middle, the first
// step's front edge (floor level), up the flight's centre line to clearance_m + kStairMarginM before
// the back wall (the feet on the line from the first step's front edge at the lower floor's level to
// the back wall at the upper floor's, so the sensor is 0 to one riser less than sensor_height_m above
// the tread under it), then sideways off the flight onto the stairwell's free half, reaching the upper
// floor's level where the upper floor's planning starts (clear of the back wall and the flight's opening).
Polyline StairClimb(const Building& b, const Stair& s, double clearance_m) {
  const Eigen::Vector3d bottom = b.Unshear(s.bottom), top = b.Unshear(s.top);  // layout frame, world z
  const Eigen::Vector2d b2 = bottom.head<2>(), t2 = top.head<2>();
  const Eigen::Vector2d up_dir = (t2 - b2).normalized();
  const double run = (t2 - b2).norm(), back = clearance_m + kStairMarginM;
  const double room_u = b.rooms[s.room_lower].uv.center().x();
  const Eigen::Vector2d side(room_u > bottom.x() ? 1.0 : -1.0, 0.0);
  const auto at = [&](const Eigen::Vector2d& uv, double z) { return b.Shear(Eigen::Vector3d(uv.x(), uv.y(), z)); };
  const Eigen::Vector2d high = t2 - up_dir * back;
  return {at(b2 - up_dir * (b.params.stair_landing_m / 2), bottom.z()), at(b2, bottom.z()),
          at(high, bottom.z() + (top.z() - bottom.z()) * (run - back) / run),
          at(high + side * (s.width_m / 2 + back), top.z())};
}

// Appends the way from room `from`'s waypoint to room `to`'s, by the stairs when their floors differ.
Status AppendRoomToRoom(const Building& b, LegPlanner& planner, const std::vector<Eigen::Vector2d>& waypoints, int from,
                        int to, Polyline* poly) {
  Eigen::Vector2d at = waypoints[from];
  int floor = b.rooms[from].floor;
  const int goal_floor = b.rooms[to].floor;
  while (floor != goal_floor) {
    const bool up = goal_floor > floor;
    const int lower = up ? floor : floor - 1;
    const Stair* stair = nullptr;
    for (const Stair& s : b.stairs) stair = s.floor_lower == lower ? &s : stair;
    if (stair == nullptr) return NotFound("no stair joins floors " + std::to_string(lower) + " and " + std::to_string(lower + 1));
    Polyline climb = StairClimb(b, *stair, planner.clearance_m());
    if (!up) std::reverse(climb.begin(), climb.end());
    PB_RETURN_IF_ERROR(planner.AppendLeg(floor, at, climb.front().head<2>(), poly));
    poly->insert(poly->end(), climb.begin() + 1, climb.end());
    at = climb.back().head<2>();
    floor += up ? 1 : -1;
  }
  return planner.AppendLeg(floor, at, waypoints[to], poly);
}

// Feet z snapped to the nearest floor level when within 1 nm of it (smoothing sums leave float noise).
double FeetZ(const Building& b, double z, int* floor) {
  *floor = std::clamp(static_cast<int>(std::lround(z / b.params.floor_height_m)), 0, b.params.num_floors - 1);
  return std::abs(z - b.FloorZ(*floor)) < 1e-9 ? b.FloorZ(*floor) : z;
}

// Lap k of `lap`: shifted k * step_m to the left of travel, reached over the lap's first metre from
// lap k - 1's shift, so consecutive laps join without a jump; the shift is capped where the place's
// clearance (clearance map, 1-Lipschitz) exceeds clearance_m by less, so the shifted lap keeps
// clearance_m (and passes doors and stairs unshifted).
Polyline OffsetLap(const Building& b, LegPlanner& planner, const Polyline& lap, int k, double step_m) {
  if (k == 0 || step_m == 0.0) return lap;
  Polyline out = lap;
  const int n = static_cast<int>(lap.size()), lead = 5, ramp = static_cast<int>(std::round(1.0 / kStepM));
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d tangent = (lap[std::min(n - 1, i + lead)] - lap[std::max(0, i - lead)]).head<2>();
    if (tangent.norm() < 1e-12) continue;
    const Eigen::Vector2d left = Eigen::Vector2d(-tangent.y(), tangent.x()).normalized();
    int floor = 0;
    const double feet = FeetZ(b, lap[i].z(), &floor);
    const double room = std::abs(feet - b.FloorZ(floor)) > 0.0 ? 0.0 : planner.ClearanceAt(floor, lap[i].head<2>());
    const double shift = ((k - 1) + std::min(1.0, i / double(ramp))) * step_m;
    const double cap = std::max(0.0, room - planner.clearance_m());
    out[i].head<2>() += std::clamp(shift, -cap, cap) * left;
  }
  return out;
}

struct PathSamples {
  Polyline points;       // every kStepM along the route, all laps
  std::vector<int> lap;  // per point
};

Result<PathSamples> BuildPath(const Building& b, const std::vector<int>& rooms, const RouteParams& p) {
  PB_RETURN_IF_ERROR(p.Validate());
  if (rooms.size() < 2) return InvalidInput("route: needs at least two rooms");
  for (int id : rooms) {
    if (id < 0 || id >= static_cast<int>(b.rooms.size())) return InvalidInput("route: room " + std::to_string(id) + " does not exist");
  }
  LegPlanner planner(b, p.clearance_m);
  std::vector<Eigen::Vector2d> waypoints(b.rooms.size());
  for (int id : rooms) {
    PB_ASSIGN_OR_RETURN(waypoints[id], planner.WaypointOf(id));
  }
  std::vector<int> stops = rooms;
  if (p.loop) stops.push_back(rooms.front());
  Polyline poly;
  for (size_t i = 0; i + 1 < stops.size(); ++i) {
    const Status s = AppendRoomToRoom(b, planner, waypoints, stops[i], stops[i + 1], &poly);
    if (!s.ok()) return s.WithContext("route: " + b.rooms[stops[i]].name + " to the next room");
  }
  const Polyline lap = Smooth(Resample(poly), static_cast<int>(std::round(p.smoothing_m / (2 * kStepM))), p.loop);
  PathSamples out;
  for (int k = 0; k < p.laps; ++k) {
    const Polyline shifted = OffsetLap(b, planner, lap, k, p.lap_lateral_offset_m);
    for (size_t i = k == 0 ? 0 : 1; i < shifted.size(); ++i) out.points.push_back(shifted[i]), out.lap.push_back(k);
  }
  return out;
}

// One pose per 1 / sensor_rate_hz at speed_mps along the path; see MakeRouteTrajectory.
Route TimePath(const Building& b, const PathSamples& path, const RouteParams& p, uint64_t stream_seed) {
  const Polyline& pts = path.points;
  Rng rng(stream_seed);
  const Wobble sway(p.sway_frequency_hz, rng), shake(p.shake_frequency_hz, rng);
  const double dt = 1.0 / p.sensor_rate_hz, length = kStepM * (pts.size() - 1);
  const int lead = std::max(1, static_cast<int>(std::round(0.1 / kStepM)));  // tangent over +-10 cm
  const double pitch = p.sensor_pitch_deg * kPi / 180, max_turn = p.max_yaw_rate_deg_s * kPi / 180 * dt;
  Route out;
  double yaw = 0.0;
  for (int k = 0; k * dt * p.speed_mps <= length; ++k) {
    const double s = k * dt * p.speed_mps / kStepM;
    const int i = std::min(static_cast<int>(s), static_cast<int>(pts.size()) - 2);
    const Eigen::Vector3d q = pts[i] + (pts[i + 1] - pts[i]) * (s - i);
    const int lo = std::max(0, i - lead), hi = std::min(static_cast<int>(pts.size()) - 1, i + 1 + lead);
    const Eigen::Vector2d tangent = (pts[hi] - pts[lo]).head<2>();
    const int lap = path.lap[i];
    const double target = std::atan2(tangent.y(), tangent.x()) + lap * p.lap_heading_offset_deg * kPi / 180;
    yaw = k == 0 ? target : yaw + std::clamp(WrapAngle(target - yaw), -max_turn, max_turn);
    int floor = 0;
    const Eigen::Vector3d eye(q.x(), q.y(), FeetZ(b, q.z(), &floor) + p.sensor_height_m);
    const Eigen::Vector3d forward(std::cos(yaw) * std::cos(pitch), std::sin(yaw) * std::cos(pitch), -std::sin(pitch));
    Pose T = LookAt(eye, eye + forward, Eigen::Vector3d::UnitZ());
    if (p.hand_held) T = HandHeld(T, k * dt, p, sway, shake);
    out.trajectory.push_back(StampedPose::FromPose(k * dt, T));
    out.lap.push_back(lap);
    out.floor.push_back(floor);
    out.lighting.push_back(p.lap_lighting.empty() ? LightingParams{} : p.lap_lighting[lap]);
  }
  return out;
}

// InvalidInput when a sensor position is inside a wall or stair piece (a flight without headroom).
Status CheckHeadroom(const Building& b, const Route& route) {
  for (size_t k = 0; k < route.trajectory.size(); ++k) {
    const Eigen::Vector3d q = b.Unshear(route.trajectory[k].translation);
    for (const SolidPiece& s : b.solids) {
      if ((q.array() > s.box.min().array()).all() && (q.array() < s.box.max().array()).all()) {
        return InvalidInput("route: the sensor at t = " + params::FormatNumber(route.trajectory[k].timestamp_s) +
                            " s is inside a " + SurfaceLabelName(s.label) + " piece of floor " + std::to_string(s.floor) +
                            (s.label == SurfaceLabel::kStairs ? " (the flight above lacks headroom)" : ""));
      }
    }
  }
  return Status::Ok();
}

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
  PB_RETURN_IF_ERROR(params::RequireInRange("lap_lateral_offset_m", lap_lateral_offset_m, -5.0, 5.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("lap_heading_offset_deg", lap_heading_offset_deg, -180.0, 180.0));
  if (!lap_lighting.empty() && lap_lighting.size() != static_cast<size_t>(laps)) {
    return params::FieldError("lap_lighting", "must be empty or list one lighting per lap (" + std::to_string(laps) +
                                                  "), got " + std::to_string(lap_lighting.size()));
  }
  for (size_t i = 0; i < lap_lighting.size(); ++i) {
    PB_RETURN_IF_ERROR(params::Nested("lap_lighting[" + std::to_string(i) + "]", lap_lighting[i].Validate()));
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
  PB_RETURN_IF_ERROR(RequireOnFloor(b, floor, rooms));
  PB_ASSIGN_OR_RETURN(const PathSamples path, BuildPath(b, rooms, p));
  std::vector<Eigen::Vector2d> out;
  out.reserve(path.points.size());
  for (const Eigen::Vector3d& q : path.points) out.push_back(q.head<2>());
  return out;
}

Result<Trajectory> MakeRouteTrajectory(const Building& b, int floor, const std::vector<int>& rooms,
                                       const RouteParams& p, uint64_t stream_seed) {
  PB_RETURN_IF_ERROR(RequireOnFloor(b, floor, rooms));
  PB_ASSIGN_OR_RETURN(Route route, MakeRoute(b, rooms, p, stream_seed));
  return std::move(route.trajectory);
}

Result<Route> MakeRoute(const Building& b, const std::vector<int>& rooms, const RouteParams& p, uint64_t stream_seed) {
  PB_ASSIGN_OR_RETURN(const PathSamples path, BuildPath(b, rooms, p));
  if (path.points.size() < 2) return InvalidInput("route: the rooms' waypoints coincide");
  Route out = TimePath(b, path, p, stream_seed);
  PB_RETURN_IF_ERROR(CheckHeadroom(b, out));
  return out;
}

}  // namespace perceptbench::worlds
