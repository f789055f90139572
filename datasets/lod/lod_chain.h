// Levels of detail of an object mesh (issue 14, "Speed"): llvmpipe's cost is per triangle, so a view
// in which an object covers few pixels can draw a decimated copy of it. Levels are built once per mesh
// by quadric edge collapse (Garland & Heckbert 1997, "Surface simplification using quadric error
// metrics"; VTK's vtkQuadricDecimation with volume preservation), each with its measured deviation from
// the full mesh; a view picks the coarsest level whose deviation, projected at the object's nearest
// point, stays under a pixel budget.
//
// The levels carry positions and vertex normals only (no colours, uvs or texture): they serve depth,
// mask and normal renders (training views of depth-based recognisers); an RGB render of a textured
// object should draw level 0.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/status.h"
#include "datasets/mesh.h"

namespace perceptbench::lod {

/// Decimates `mesh` (vertices welded by exact position first, so uv seams do not become boundaries)
/// to about (1 - target_reduction) of its triangles; vertex normals recomputed, attributes dropped.
/// Errors: target_reduction outside [0, 1), a mesh without triangles, a decimation that leaves none.
Result<Mesh> DecimateQuadric(const Mesh& mesh, double target_reduction);

/// Symmetric vertex deviation between two surfaces, metres: the largest distance from a vertex of one
/// mesh to the nearest point of the other's triangles, both ways (a one-sided Hausdorff distance
/// evaluated at the vertices, in each direction).
double VertexDeviation(const Mesh& a, const Mesh& b);

struct LodParams {
  /// Fractions of the full mesh's triangles removed at levels 1, 2, ...: each level halves the
  /// previous one's triangles (no paper gives levels; halving is the usual LOD ladder).
  std::vector<double> reductions = {0.5, 0.75, 0.875, 0.9375, 0.96875};
  /// Ok, or a message naming the bad field (each in (0, 1), increasing).
  Status Validate() const;
};

/// Level 0 is the full mesh (deviation 0); levels 1.. are decimated, coarser with the index.
struct LodChain {
  std::vector<Mesh> levels;
  std::vector<double> deviation_m;  // VertexDeviation(level, full mesh), metres, per level
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // bounding-sphere centre (box centre), model frame
  double radius_m = 0.0;                              // bounding-sphere radius (half the box diagonal)
};

/// Builds the chain; a level whose decimation fails (a mesh too small to halve) ends the chain there.
Result<LodChain> BuildLodChain(const Mesh& mesh, const LodParams& params = {});

/// Pixel budget of PickLodLevel: a decimated level is drawn only where its worst vertex deviation
/// projects to at most half a pixel at the object's nearest point. No paper gives it; half a pixel is
/// the rounding limit of the rasteriser's sample positions, and on the YCB mustard bottle's 80
/// training views at 150x150 it keeps depth within 1 mm of the full mesh at the 95th percentile of
/// co-covered pixels (tests/renderers/osmesa/lod_render_test.cpp).
constexpr double kLodMaxErrorPx = 0.5;

/// The coarsest level whose deviation, seen at the object's nearest point (distance along the optical
/// axis to the bounding sphere, at least 1 cm), covers at most `max_error_px` pixels:
/// fx * deviation / z <= max_error_px. Level 0 when the sphere reaches behind that distance.
/// `T_cam_obj` maps the model frame to the camera frame (OpenCV convention).
int PickLodLevel(const LodChain& chain, const CameraIntrinsics& intrinsics, const Pose& T_cam_obj,
                 double max_error_px);

}  // namespace perceptbench::lod
