// Stable planes of a CAD model (paper p01, Aldoma, Vincze, Rusu, Sec. II-B, after [5]): the planar
// faces of the model's convex hull, hull triangles grouped by agglomerative (hierarchical)
// clustering of their normals; a face is stable when the centre of mass, projected along the face
// normal, lies inside the 2D convex hull of the face's supporting points. Faces on which the model
// looks the same (symmetric shapes: a cube's six faces, a cylinder's many side facets) are reduced
// to one: the model standing on the face is aligned about the face normal by CPCA of its points
// projected on the face, and a face is kept only if more than a fraction of its points have no
// neighbour within a distance in every pose kept so far.
//
// Differences from the paper, all named parameters: the clustering threshold, the duplicate
// distance and outlier fraction are not given in the paper; when CPCA is ambiguous (the projected
// points are isotropic, e.g. a cube's square footprint) the duplicate check also searches yaw
// about the face normal (CPCA alone would leave the cube with up to 6 planes at random axes). The
// neighbour test compares a candidate's surface samples with 4x denser samples of each kept pose,
// with a radius of at least twice their spacing (two samplings of one surface then always match).
//
// Results on the procedural stand-ins of the paper's objects (variant 0; tests/methods/p01_cvfh/
// affordances/stable_planes_test.cpp): cube 1, cylinder 2 (as the paper), ball 1, book 3 (flat, long
// edge, short edge), open box 4 (upright, upside down, two sides), bowl 2 (upright, upside down),
// mug 9 (upright, upside down, 7 lying / tipped poses that differ by where the handle touches).
//
// Frames: model frame as CadModel defines it (metres); "support" frame: z up, the support plane is
// z = 0, the model's centre of mass projects onto the z axis (x = y = 0).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "datasets/core/status.h"
#include "datasets/mesh.h"

namespace perceptbench::p01 {

struct StablePlaneParams {
  /// Hierarchical clustering of hull-triangle normals (complete-linkage style): two clusters merge
  /// while every member normal stays within this angle of the merged, area-weighted mean normal.
  /// Degrees; not given in the paper (10 deg groups 2-3 facets of a 48-segment cylinder).
  double cluster_angle_deg = 10.0;
  /// A face is stable when the projected centre of mass lies at least this far inside the 2D hull of
  /// the supporting points (metres; 0 = anywhere inside, the paper's test).
  double min_stability_margin_m = 0.0;
  /// Points sampled (area-uniform) on the mesh surface for CPCA and the duplicate check.
  int surface_samples = 1500;
  /// A point of a candidate pose "has a neighbour" in a kept pose when one lies within this fraction
  /// of the model diameter (not given in the paper; 3% = 4 mm for a 14 cm mug).
  double duplicate_distance_fraction = 0.03;
  /// A candidate is a duplicate of a kept pose when at most this fraction of its points lack a
  /// neighbour there (not given in the paper).
  double duplicate_max_outlier_fraction = 0.05;
  /// CPCA is ambiguous when the two in-plane eigenvalues differ by less than this ratio; then the
  /// duplicate check also tries yaw rotations about the face normal in steps of yaw_search_step_deg.
  double cpca_ambiguity_ratio = 0.1;
  double yaw_search_step_deg = 3.0;
  /// Seed of the surface sampling (with the model id): deterministic results.
  uint64_t seed = 0;

  Status Validate() const;
};

/// One stable plane (a distinct way for the model to rest on a horizontal support).
struct StablePlane {
  /// Outward unit normal of the supporting face, model frame: resting on the face points it straight
  /// down (-z of the support frame).
  Eigen::Vector3d normal_obj = -Eigen::Vector3d::UnitZ();
  /// Rotation model -> support frame that puts the face down (normal_obj -> -z) and aligns the
  /// projected points with x, y by CPCA. Any further yaw about z gives the same stable pose.
  Eigen::Matrix3d R_support_obj = Eigen::Matrix3d::Identity();
  double area_m2 = 0.0;             // area of the face's hull triangles
  double stability_margin_m = 0.0;  // distance of the projected centre of mass to the hull boundary (> 0 inside)
  double com_height_m = 0.0;        // centre of mass above the support plane when resting, metres
  /// Outward normals (model frame) of every stable face found to be a duplicate of this one,
  /// normal_obj first. A pose resting on any of them is this stable pose.
  std::vector<Eigen::Vector3d> equivalent_normals_obj;
};

/// What ComputeStablePlanes found, with its intermediate counts (for tests and reports).
struct StablePlaneSet {
  std::vector<StablePlane> planes;  // distinct stable planes, largest face area first
  int hull_triangles = 0;           // triangles of the convex hull
  int candidate_faces = 0;          // planar faces after clustering (the tangent planes Pi)
  int stable_faces = 0;             // of those, stable (before removing symmetric duplicates)
};

/// Stable planes of `model` (its mesh and center_of_mass). Errors name the model id: empty or
/// invalid mesh, flat or collinear hull, invalid params, no stable face.
Result<StablePlaneSet> ComputeStablePlanes(const CadModel& model, const StablePlaneParams& params = {});

}  // namespace perceptbench::p01
