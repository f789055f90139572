// Shared test data for the sequence-family conformance suites and the sequence baselines' tests: a
// box room with two boxes on its floor, sensed analytically (exact ray casts, no renderer, no
// noise): depth and colour images, planar laser scans, its occupancy grid, and a robot driving
// through it with exact wheel odometry; plus a row of rooms with objects as a SearchWorld.
//
// Frames as datasets/core/sequence.h: world z up, metres; base x forward, z up; camera x right,
// y down, z forward; laser x forward, z up.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/image.h"
#include "datasets/core/laser_scan.h"
#include "datasets/core/sequence.h"
#include "datasets/mesh.h"
#include "datasets/worlds/occupancy_grid.h"
#include "methods/api/active_searcher.h"

namespace perceptbench::testing {

/// The inside of `room` is free; `boxes` are solid.
struct BoxRoom {
  Eigen::AlignedBox3d room;
  std::vector<Eigen::AlignedBox3d> boxes;
};

/// [0, 6] x [0, 4] x [0, 2.5] m with a 1.0 x 0.9 x 0.8 m box at (3.5, 2.5) and a 0.6 x 0.6 x 1.2 m
/// box at (1.0, 3.0) (corners): no symmetry of the rectangle maps the room onto itself.
const BoxRoom& ConformanceRoom();

/// Parameter t > 0 of the first surface hit along o + t * d (the room's walls from inside, a box's
/// faces from outside); +infinity when none.
double CastRay(const BoxRoom& world, const Eigen::Vector3d& o, const Eigen::Vector3d& d);

/// Camera mounted on the base: 1.0 m above the floor, looking along base +x, pitched 15 degrees down.
Pose BaseToCamera();
/// Laser mounted on the base: 0.2 m forward, 0.3 m above the floor, level.
Pose BaseToLaser();
/// T_world_base of a planar pose (x m, y m, theta rad).
Pose BasePose(const Eigen::Vector3d& xytheta);

/// Depth (metres along camera z) and colour (a smooth pattern of the hit point) from T_world_camera.
DepthImage RoomDepth(const BoxRoom& world, const CameraIntrinsics& k, const Pose& T_world_camera);
RgbImage RoomColour(const BoxRoom& world, const CameraIntrinsics& k, const Pose& T_world_camera);
/// 181 beams over -135 .. 135 degrees (1.5 degree steps), 0.1 .. 10 m, exact ranges.
LaserScan RoomScan(const BoxRoom& world, const Pose& T_world_laser);
/// 5 cm cells over [-0.5, 6.5] x [-0.5, 4.5]: box footprints and a 0.2 m wall band around the room
/// occupied, the rest of the room free, beyond the walls unknown.
worlds::OccupancyGrid RoomGrid(const BoxRoom& world);

/// The room's six inner faces and every box's five faces above the floor as quads (two triangles with
/// their own four vertices each): the planes-only map of the room.
Mesh RoomPlanesMesh(const BoxRoom& world);

/// Frame `index` at time 0.1 * index s with the base at `xytheta`: depth + rgb at `k`, laser, exact
/// odometry (T_world_base), the mounting poses.
SequenceFrame RoomFrame(const BoxRoom& world, size_t index, const Eigen::Vector3d& xytheta, const CameraIntrinsics& k);

/// `n` base poses from `start`, each `step_m` forward after turning `turn_rad`.
std::vector<Eigen::Vector3d> DrivePath(const Eigen::Vector3d& start, size_t n, double step_m, double turn_rad);

/// Frames along `path` with the camera trajectory as ground truth.
InMemoryFrameSource RoomSequence(const std::string& name, const BoxRoom& world, const std::vector<Eigen::Vector3d>& path,
                                 const CameraIntrinsics& k);

/// The conformance sequences: 8 frames at 64 x 48 from (1.5, 1.2, 0.2) driving 0.1 m per frame
/// turning 0.03 rad ("forward"), and 8 frames from (4.6, 1.0, 2.4) turning -0.04 rad ("other").
std::vector<Eigen::Vector3d> ForwardPath();
std::vector<Eigen::Vector3d> OtherPath();
CameraIntrinsics SmallCamera();

/// A row of `rooms` 4 x 4 m rooms along +x (room i: id 10 + i, centre (2 + 4 i, 2), type "office",
/// floor 0, connected to its neighbours) with objects at known positions. The agent starts in the
/// first room at (1, 2) looking along +x. A view sees the objects in the room it is in within 31
/// degrees of its horizontal viewing direction and 6 m (an oracle detector, score 1); travelled_m is
/// the straight-line distance between camera positions. kGoToRoom moves to the room's centre looking
/// along +x; an unknown room is a non-ok observation with the agent unmoved.
class RoomRowWorld final : public SearchWorld {
 public:
  struct Object {
    std::string label;
    Eigen::Vector3d position;
  };
  RoomRowWorld(int rooms, std::vector<Object> objects);
  SearchObservation Start() override;
  SearchObservation Act(const SearchAction& action) override;
  /// The task in this world: its rooms and connections, no priors.
  SearchTask Task(const std::string& target_class, uint64_t seed = 1) const;

 private:
  SearchObservation ObserveFrom(const Pose& T_world_camera, double travelled_m) const;
  int RoomOf(const Eigen::Vector3d& p) const;  // -1 outside every room

  int rooms_;
  std::vector<Object> objects_;
  Pose camera_ = Pose::Identity();
};

}  // namespace perceptbench::testing
