#include "tests/methods/conformance/sequence_conformance_data.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "tests/support/test_support.h"

namespace perceptbench::testing {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Slab test: entry parameter of a ray from outside the box, +infinity on a miss.
double EnterBox(const Eigen::AlignedBox3d& box, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double t_min = -kInf, t_max = kInf;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (o[a] < box.min()[a] || o[a] > box.max()[a]) return kInf;
      continue;
    }
    const double t1 = (box.min()[a] - o[a]) / d[a], t2 = (box.max()[a] - o[a]) / d[a];
    t_min = std::max(t_min, std::min(t1, t2));
    t_max = std::min(t_max, std::max(t1, t2));
  }
  return (t_min > 0.0 && t_max >= t_min) ? t_min : kInf;
}

// Exit parameter of a ray from inside the box.
double ExitBox(const Eigen::AlignedBox3d& box, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double t = kInf;
  for (int a = 0; a < 3; ++a) {
    if (d[a] > 1e-12) t = std::min(t, (box.max()[a] - o[a]) / d[a]);
    if (d[a] < -1e-12) t = std::min(t, (box.min()[a] - o[a]) / d[a]);
  }
  return t;
}

uint8_t Channel(double x) { return uint8_t(std::clamp(std::lround(127.0 + 120.0 * x), 0L, 255L)); }

}  // namespace

const BoxRoom& ConformanceRoom() {
  static const BoxRoom* room = new BoxRoom{
      Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(6, 4, 2.5)),
      {Eigen::AlignedBox3d(Eigen::Vector3d(3.5, 2.5, 0), Eigen::Vector3d(4.5, 3.4, 0.8)),
       Eigen::AlignedBox3d(Eigen::Vector3d(1.0, 3.0, 0), Eigen::Vector3d(1.6, 3.6, 1.2))}};
  return *room;
}

double CastRay(const BoxRoom& world, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double t = ExitBox(world.room, o, d);
  for (const auto& box : world.boxes) t = std::min(t, EnterBox(box, o, d));
  return t;
}

Pose BaseToCamera() {
  constexpr double kPitch = 15.0 * test_support::kPi / 180.0;
  const Eigen::Vector3d eye(0, 0, 1.0);
  return LookAt(eye, eye + Eigen::Vector3d(std::cos(kPitch), 0, -std::sin(kPitch)), Eigen::Vector3d::UnitZ());
}

Pose BaseToLaser() {
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(0.2, 0, 0.3);
  return T;
}

Pose BasePose(const Eigen::Vector3d& p) {
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(p.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.x(), p.y(), 0);
  return T;
}

DepthImage RoomDepth(const BoxRoom& world, const CameraIntrinsics& k, const Pose& T) {
  DepthImage depth(k.width, k.height, 1, 0.0f);
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const double t = CastRay(world, T.translation(), T.linear() * k.Unproject(u, v, 1.0));
      if (std::isfinite(t)) depth.at(u, v) = float(t);  // t along a ray of unit camera z is the depth
    }
  }
  return depth;
}

RgbImage RoomColour(const BoxRoom& world, const CameraIntrinsics& k, const Pose& T) {
  RgbImage rgb(k.width, k.height, 3, 0);
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const Eigen::Vector3d d = T.linear() * k.Unproject(u, v, 1.0);
      const double t = CastRay(world, T.translation(), d);
      if (!std::isfinite(t)) continue;
      const Eigen::Vector3d p = T.translation() + t * d;
      rgb.at(u, v, 0) = Channel(std::sin(2.1 * p.x() + 0.5 * p.z()));
      rgb.at(u, v, 1) = Channel(std::sin(1.7 * p.y() + 1.3 * p.z()));
      rgb.at(u, v, 2) = Channel(std::cos(0.9 * (p.x() + p.y())));
    }
  }
  return rgb;
}

LaserScan RoomScan(const BoxRoom& world, const Pose& T_world_laser) {
  LaserScan scan;
  scan.angle_min_rad = -135.0 * test_support::kPi / 180.0;
  scan.angle_increment_rad = 1.5 * test_support::kPi / 180.0;
  scan.range_min_m = 0.1;
  scan.range_max_m = 10.0;
  for (int i = 0; i < 181; ++i) {
    const double a = scan.AngleOf(i);
    const double t =
        CastRay(world, T_world_laser.translation(), T_world_laser.linear() * Eigen::Vector3d(std::cos(a), std::sin(a), 0));
    scan.ranges.push_back(t >= scan.range_min_m && t <= scan.range_max_m ? float(t)
                                                                          : std::numeric_limits<float>::infinity());
  }
  return scan;
}

worlds::OccupancyGrid RoomGrid(const BoxRoom& world) {
  worlds::OccupancyGrid grid;
  grid.resolution_m = 0.05;
  grid.origin = Eigen::Vector2d(-0.5, -0.5);
  grid.width = 140;
  grid.height = 100;
  grid.cells.assign(size_t(grid.width) * grid.height, worlds::OccupancyGrid::kUnknown);
  const Eigen::AlignedBox2d inside(world.room.min().head<2>(), world.room.max().head<2>());
  const Eigen::AlignedBox2d walls(inside.min() - Eigen::Vector2d(0.2, 0.2), inside.max() + Eigen::Vector2d(0.2, 0.2));
  for (int iy = 0; iy < grid.height; ++iy) {
    for (int ix = 0; ix < grid.width; ++ix) {
      const Eigen::Vector2d c = grid.CellCentre(ix, iy);
      int8_t& cell = grid.at(ix, iy);
      if (inside.contains(c)) cell = worlds::OccupancyGrid::kFree;
      else if (walls.contains(c)) cell = worlds::OccupancyGrid::kOccupied;
      for (const auto& box : world.boxes) {
        if (Eigen::AlignedBox2d(box.min().head<2>(), box.max().head<2>()).contains(c)) {
          cell = worlds::OccupancyGrid::kOccupied;
        }
      }
    }
  }
  return grid;
}

namespace {

// The quad a, b, c, d (in order around it) with its own vertices.
void AddQuad(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& d,
             Mesh* mesh) {
  const int base = int(mesh->vertices.size());
  for (const Eigen::Vector3d* p : {&a, &b, &c, &d}) mesh->vertices.push_back(p->cast<float>());
  mesh->triangles.emplace_back(base, base + 1, base + 2);
  mesh->triangles.emplace_back(base, base + 2, base + 3);
}

// The faces of a box (the bottom one only when `with_bottom`).
void AddBoxFaces(const Eigen::AlignedBox3d& box, bool with_bottom, Mesh* mesh) {
  using Corner = Eigen::AlignedBox3d::CornerType;
  auto c = [&](Corner k) { return box.corner(k); };
  AddQuad(c(Corner::TopLeftFloor), c(Corner::TopRightFloor), c(Corner::TopRightCeil), c(Corner::TopLeftCeil), mesh);
  AddQuad(c(Corner::BottomLeftFloor), c(Corner::BottomRightFloor), c(Corner::BottomRightCeil), c(Corner::BottomLeftCeil), mesh);
  AddQuad(c(Corner::BottomLeftFloor), c(Corner::TopLeftFloor), c(Corner::TopLeftCeil), c(Corner::BottomLeftCeil), mesh);
  AddQuad(c(Corner::BottomRightFloor), c(Corner::TopRightFloor), c(Corner::TopRightCeil), c(Corner::BottomRightCeil), mesh);
  AddQuad(c(Corner::BottomLeftCeil), c(Corner::BottomRightCeil), c(Corner::TopRightCeil), c(Corner::TopLeftCeil), mesh);
  if (with_bottom) {
    AddQuad(c(Corner::BottomLeftFloor), c(Corner::BottomRightFloor), c(Corner::TopRightFloor), c(Corner::TopLeftFloor), mesh);
  }
}

}  // namespace

Mesh RoomPlanesMesh(const BoxRoom& world) {
  Mesh mesh;
  AddBoxFaces(world.room, /*with_bottom=*/true, &mesh);
  for (const Eigen::AlignedBox3d& b : world.boxes) AddBoxFaces(b, /*with_bottom=*/false, &mesh);
  return mesh;
}

SequenceFrame RoomFrame(const BoxRoom& world, size_t index, const Eigen::Vector3d& xytheta, const CameraIntrinsics& k) {
  SequenceFrame frame;
  frame.index = index;
  frame.timestamp_s = 0.1 * double(index);
  frame.intrinsics = k;
  frame.T_base_camera = BaseToCamera();
  frame.T_base_laser = BaseToLaser();
  const Pose T_world_base = BasePose(xytheta);
  const Pose T_world_camera = T_world_base * frame.T_base_camera;
  frame.depth = RoomDepth(world, k, T_world_camera);
  frame.rgb = RoomColour(world, k, T_world_camera);
  frame.laser = RoomScan(world, T_world_base * frame.T_base_laser);
  frame.odometry = T_world_base;
  return frame;
}

std::vector<Eigen::Vector3d> DrivePath(const Eigen::Vector3d& start, size_t n, double step_m, double turn_rad) {
  std::vector<Eigen::Vector3d> path = {start};
  while (path.size() < n) {
    Eigen::Vector3d p = path.back();
    p.z() += turn_rad;
    p.x() += step_m * std::cos(p.z());
    p.y() += step_m * std::sin(p.z());
    path.push_back(p);
  }
  return path;
}

InMemoryFrameSource RoomSequence(const std::string& name, const BoxRoom& world, const std::vector<Eigen::Vector3d>& path,
                                 const CameraIntrinsics& k) {
  std::vector<SequenceFrame> frames;
  Trajectory truth;
  for (size_t i = 0; i < path.size(); ++i) {
    frames.push_back(RoomFrame(world, i, path[i], k));
    truth.push_back(StampedPose::FromPose(frames.back().timestamp_s, BasePose(path[i]) * BaseToCamera()));
  }
  return InMemoryFrameSource(name, std::move(frames), std::move(truth));
}

std::vector<Eigen::Vector3d> ForwardPath() { return DrivePath({1.5, 1.2, 0.2}, 8, 0.1, 0.03); }
std::vector<Eigen::Vector3d> OtherPath() { return DrivePath({4.6, 1.0, 2.4}, 8, 0.1, -0.04); }
CameraIntrinsics SmallCamera() { return CameraIntrinsics::KinectV1(64, 48); }

RoomRowWorld::RoomRowWorld(int rooms, std::vector<Object> objects) : rooms_(rooms), objects_(std::move(objects)) {}

int RoomRowWorld::RoomOf(const Eigen::Vector3d& p) const {
  const int i = int(std::floor(p.x() / 4.0));
  return (p.y() >= 0 && p.y() <= 4 && i >= 0 && i < rooms_) ? 10 + i : -1;
}

SearchObservation RoomRowWorld::ObserveFrom(const Pose& T_world_camera, double travelled_m) const {
  SearchObservation obs;
  obs.T_world_camera = T_world_camera;
  obs.travelled_m = travelled_m;
  obs.room = RoomOf(T_world_camera.translation());
  const Eigen::Vector2d forward = T_world_camera.linear().col(2).head<2>().normalized();
  for (const Object& o : objects_) {
    const Eigen::Vector2d to = (o.position - T_world_camera.translation()).head<2>();
    if (obs.room == -1 || RoomOf(o.position) != obs.room || to.norm() > 6.0) continue;
    if (std::acos(std::clamp(forward.dot(to.normalized()), -1.0, 1.0)) > 31.0 * test_support::kPi / 180.0) continue;
    obs.sightings.push_back({o.label, o.position, 1.0});
  }
  return obs;
}

SearchObservation RoomRowWorld::Start() {
  const Eigen::Vector3d eye(1, 2, 1.2);
  camera_ = LookAt(eye, eye + Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ());
  return ObserveFrom(camera_, 0.0);
}

SearchObservation RoomRowWorld::Act(const SearchAction& action) {
  Pose target = action.T_world_camera;
  if (action.kind == SearchAction::Kind::kGoToRoom) {
    if (action.room < 10 || action.room >= 10 + rooms_) {
      SearchObservation bad = ObserveFrom(camera_, 0.0);
      bad.status = InvalidInput("unknown room " + std::to_string(action.room));
      return bad;
    }
    const Eigen::Vector3d eye(2 + 4 * (action.room - 10), 2, 1.2);
    target = LookAt(eye, eye + Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ());
  }
  const double travelled = (target.translation() - camera_.translation()).norm();
  camera_ = target;
  return ObserveFrom(camera_, travelled);
}

SearchTask RoomRowWorld::Task(const std::string& target_class, uint64_t seed) const {
  SearchTask task;
  task.target_class = target_class;
  task.seed = seed;
  for (int i = 0; i < rooms_; ++i) {
    task.knowledge.rooms.push_back({10 + i, "f0_office_" + std::to_string(10 + i), "office", 0, 0.0,
                                    Eigen::Vector2d(2 + 4 * i, 2)});
    if (i > 0) task.knowledge.connections.push_back({9 + i, 10 + i});
  }
  return task;
}

}  // namespace perceptbench::testing
