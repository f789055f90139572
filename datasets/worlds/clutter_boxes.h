// Off-axis clutter boxes at a set pixel share (issue 21, "Worlds must offer ... off-axis boxes at a
// set pixel share"; p05 Sec. IV: "many boxes which are randomly scattered in the lab i.e. they are not
// aligned to the dominant Manhattan system"). One box per camera view: a cube standing on the floor of
// the camera's storey, ahead of the camera, turned about the vertical by a drawn angle off the
// building's axes, and sized so its silhouette covers a given share of the image.
//
// Frames: world, metres, z up (datasets/worlds/building.h); the camera is T_world_camera (x right,
// y down, z forward). The silhouette share is the area of the box's projected outline (convex hull of
// its 8 corners) clipped to the image rectangle, over width x height: the share a render shows when
// nothing stands between the camera and the box. A renderer's mask measures what is really visible.
#pragma once

#include <cstdint>
#include <optional>

#include "datasets/core/camera.h"
#include "datasets/mesh.h"
#include "datasets/worlds/building.h"

namespace perceptbench::worlds {

/// Where a clutter box may go. No paper gives these: each default says its criterion.
struct OffAxisBoxParams {
  // Box centre ahead of the camera along its horizontal heading, metres: 1.5 m keeps the box's near
  // face beyond the Kinect's 0.5 m minimum range for sides up to 1.4 m; 3 m is the far end of the
  // paper's well-measured range ("a wall in 2m shows reasonable normal vectors", 5 m bogus).
  double distance_min_m = 1.5;
  double distance_max_m = 3.0;
  // Sideways offset of the centre from the heading, uniform in [-lateral_m, lateral_m]: 0.3 m, a
  // quarter of the Kinect's 62.7 degree view width at 1.5 m, so boxes are not always centred.
  double lateral_m = 0.3;
  // |yaw| off the building's axes, degrees, uniform: from 10 (twice p05's 5 degree threshold, so a
  // wall normal within T of the room frame is never within T of the box frame) to 45 (the most a
  // frame can be off modulo 90).
  double yaw_off_min_deg = 10.0;
  double yaw_off_max_deg = 45.0;
  double min_side_m = 0.05;         // the smallest cube drawn (a box the Kinect still resolves at 3 m)
  double max_side_m = 2.0;          // below the buildings' 2.7 m ceilings
  double wall_margin_m = 0.05;      // free gap between the box and any wall or stair piece
  double camera_clearance_m = 0.3;  // the camera's horizontal distance from the box, at least
  int max_attempts = 20;            // draws of (distance, offset, yaw) before the view is given up
  double share_tolerance = 0.002;   // |silhouette share - target| at which the size search stops

  /// Ok, or InvalidInput whose message starts with the bad key.
  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("distance_min_m", distance_min_m);
    f("distance_max_m", distance_max_m);
    f("lateral_m", lateral_m);
    f("yaw_off_min_deg", yaw_off_min_deg);
    f("yaw_off_max_deg", yaw_off_max_deg);
    f("min_side_m", min_side_m);
    f("max_side_m", max_side_m);
    f("wall_margin_m", wall_margin_m);
    f("camera_clearance_m", camera_clearance_m);
    f("max_attempts", max_attempts);
    f("share_tolerance", share_tolerance);
  }
};

/// A placed clutter box.
struct OffAxisBox {
  Pose T_world_box = Pose::Identity();  // cube centre; rotated yaw_deg about world z
  double side_m = 0.0;                  // cube side, metres
  double yaw_off_deg = 0.0;             // signed yaw off the building's axes, degrees
  double distance_m = 0.0;              // drawn distance of the centre ahead of the camera
  double silhouette_share = 0.0;        // predicted share of the image (see the file comment)
  int attempts = 0;                     // draws used (1 = the first fitted)
};

/// The silhouette share of a box of full sides `size` at T_world_box seen from T_world_camera with
/// intrinsics `k`, in [0, 1]; nullopt when a corner is not at least 5 cm in front of the camera.
std::optional<double> BoxSilhouetteShare(const Eigen::Vector3d& size, const Pose& T_world_box,
                                         const Pose& T_world_camera, const CameraIntrinsics& k);

/// A box covering `pixel_share` (in (0, 1)) of the view of T_world_camera on storey `floor`, clear of
/// walls, stairs and floor-standing furniture (by their bounding boxes) and in the camera's line of
/// sight past them at the camera's height, its centre inside a room, from draws of Rng(seed); nullopt
/// when no draw of params.max_attempts fits (a corridor too narrow for the size the share needs, a
/// wall right ahead). Errors: invalid params or share, a floor the building lacks (kInvalidInput).
Result<std::optional<OffAxisBox>> PlaceOffAxisBox(const Building& building, int floor, const Pose& T_world_camera,
                                                  const CameraIntrinsics& k, double pixel_share,
                                                  const OffAxisBoxParams& params, uint64_t seed);

/// The box as a mesh in its own frame (centred cube, 12 triangles, one cardboard colour).
Mesh OffAxisBoxMesh(const OffAxisBox& box);

}  // namespace perceptbench::worlds
