// p05 Sec. III-C and Fig. 6: the paper's mapper (c) and its ICP baselines (a), (b), (d) as odometry
// methods (methods/api/odometry_estimator.h), all frame to map against a 2.5 cm OctoMap map
// (label_map.h), each frame started from the previous pose (no motion model), at most 20 iterations.
//
// Per frame: depth -> points and integral-image normals (normals.h; not (a)) -> for (b) and (c) the
// MSAC variant's rotation (msac_estimator.h; its axes fixed by the previous estimate: Z nearest the
// previous up, X nearest the previous X) and X / Y / Z / None labels at 5 degrees -> registration ->
// the frame's points into the map at the registered pose. The registrations:
//   (c) p05_constrained_icp_mapper: ConstrainedIcp (constrained_icp.h) of the de-rotated frame against
//       the per-label map: pairs only between same-label points, None pixels mapped but not registered;
//   (a) p05_pcl_icp_raw: pcl::IterativeClosestPoint on the raw points (no normals, no labels);
//   (b) p05_pcl_icp_derotated: the same, started from the MSAC de-rotation (ICP for what is left);
//   (d) p05_pcl_point_to_plane: pcl::IterativeClosestPointWithNormals on the raw points, the map's
//       normals the mean of the frame normals that fell in each cell (beyond the paper).
// (a), (b), (d) keep one unlabelled map; (c) one map per label, as the paper.
//
// Frames: the map frame is the Manhattan frame of the first usable frame ((b), (c): its axes along the
// room's, origin at that camera) or that camera's frame ((a), (d)); T_world_camera = T_world_map *
// T_map_camera with T_world_map fixed by the first usable frame at the pose OdometrySetup gives.
// A frame whose Manhattan fit fails ((b), (c): too few valid normals), with too few points or a failed
// registration is lost: its
// step fails, it keeps the last pose and leaves the map alone, and the tour goes on.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <array>
#include <memory>
#include <string>
#include <utility>

#include "datasets/core/status.h"
#include "methods/api/odometry_estimator.h"
#include "methods/p05_manhattan/constrained_icp.h"
#include "methods/p05_manhattan/msac_estimator.h"
#include "methods/p05_manhattan/normals.h"

namespace perceptbench::p05 {

/// Which of Fig. 6's registrations a mapper runs (fixed by its registered name).
enum class MapperRegistration { kConstrainedIcp, kPclIcpRaw, kPclIcpDerotated, kPclPointToPlane };

/// The points a map cell offers the ICP.
enum class MapPoints {
  kCentres,    // the OctoMap cell's centre
  kCentroids,  // the mean of the points that fell in the cell
};
inline std::array<std::pair<MapPoints, const char*>, 2> EnumNames(MapPoints) {
  return {{{MapPoints::kCentres, "centres"}, {MapPoints::kCentroids, "centroids"}}};
}

/// Where (b)'s and (c)'s ICP starts its rotation on the de-rotated frame.
enum class ResidualStart {
  kIdentity,  // the frame's own de-rotation alone
  kPrevious,  // the rotation ICP added to the previous frame's de-rotation
};
inline std::array<std::pair<ResidualStart, const char*>, 2> EnumNames(ResidualStart) {
  return {{{ResidualStart::kIdentity, "identity"}, {ResidualStart::kPrevious, "previous"}}};
}

struct ManhattanMapperParams {
  /// normals.h's defaults (PCL 1.13's, diffusion fill) but the border: `mirror` gives the 10 px image
  /// margin normals too (the margin is the artefact the paper reports of PCL 0.9.0; in fig3 mirror
  /// labels 0.84 of all pixels against 0.71, with the same planar error).
  NormalParams normals = [] {
    NormalParams n;
    n.border = NormalBorder::kMirror;
    return n;
  }();
  ManhattanMsacParams msac;  // the variant, 192 draws, T = 5 deg, labels at 5 deg (the paper's timed system)
  /// The registration's params: constrained_icp.h's defaults but the convergence test's translation,
  /// 0.1 mm: point-to-point ICP on planar views creeps (its step shrinks slowly), so a 1 mm step can
  /// leave several millimetres to go; a 0.1 mm step leaves well under the 1 mm the test aims at.
  /// (a), (b), (d) map them onto PCL's: max_iterations, max_correspondence_m, the convergence test
  /// (converged_translation_m squared as PCL's transformation epsilon, cos(converged_rotation_deg) as
  /// its rotation epsilon), min_correspondences and frame_cell_m (the frame's mean point and normal
  /// per cell); use_none is (c)'s alone.
  ConstrainedIcpParams icp = [] {
    ConstrainedIcpParams p;
    p.converged_translation_m = 1e-4;
    return p;
  }();
  double map_resolution_m = 0.025;  // Sec. III-C: "a octreemap with a resolution of 2.5cm"
  /// Not in the paper: the ICP's target is the map cells inside the box of the frame's points at the
  /// start pose grown by this margin (metres) per side. 0.4 m = twice the 0.2 m correspondence
  /// distance: every cell a point can pair with while ICP moves the frame by up to 0.2 m.
  double local_map_margin_m = 0.4;
  /// Not in the paper (its ICP uses "the octree" as the model): a cell centre lies up to half a cell
  /// (1.25 cm per axis) off the surface that filled it, the centroid of the cell's points on it, so
  /// the map offers centroids; `centres` is the plain OctoMap reading.
  MapPoints map_points = MapPoints::kCentroids;
  /// Not in the paper: it starts ICP from "the last transformation of the previous step" and says its
  /// rotation compensates the error of the frame's Manhattan de-rotation. That error is the frame's own
  /// (the MSAC keeps nothing between frames but the axis names), so its expected value is none: the
  /// start is the frame's de-rotation with the previous translation; `previous` carries the previous
  /// frame's ICP rotation over as well.
  ResidualStart residual_start = ResidualStart::kIdentity;
  bool build_map = true;  // End returns the map's occupied cells, coloured by label

  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("normals", normals);
    f("msac", msac);
    f("icp", icp);
    f("map_resolution_m", map_resolution_m);
    f("local_map_margin_m", local_map_margin_m);
    f("map_points", map_points);
    f("residual_start", residual_start);
    f("build_map", build_map);
  }
};

/// The map colour of a label: X red, Y green, Z (floor, ceiling, table tops) blue, None grey.
std::array<uint8_t, 3> LabelColor(ManhattanLabel label);

class ManhattanMapper final : public OdometryEstimator {
 public:
  static constexpr const char* kConstrainedName = "p05_constrained_icp_mapper";
  static constexpr const char* kRawName = "p05_pcl_icp_raw";
  static constexpr const char* kDerotatedName = "p05_pcl_icp_derotated";
  static constexpr const char* kPointToPlaneName = "p05_pcl_point_to_plane";
  static Result<std::unique_ptr<OdometryEstimator>> Create(MapperRegistration registration,
                                                           const nlohmann::json& params);
  /// REQUIRES: params.Validate().ok() (checked).
  ManhattanMapper(MapperRegistration registration, const ManhattanMapperParams& params);
  ~ManhattanMapper() override;

  std::string Name() const override;
  nlohmann::json ParamsJson() const override;
  Status Begin(const OdometrySetup& setup) override;
  /// Stages "normals" ((b)-(d)), "manhattan" ((b), (c)), "local_map", "registration", "map".
  /// Diagnostics: "points" (the frame's registered points), "icp_iterations", "icp_rms_m", "map_cells"
  /// (after the insert) and, with the Manhattan fit, "valid_normals".
  OdometryStepResult Step(const SequenceFrame& frame) override;
  OdometryResult End() override;

 private:
  struct State;
  MapperRegistration registration_;
  ManhattanMapperParams params_;
  std::unique_ptr<State> state_;  // null before Begin
};

}  // namespace perceptbench::p05
