// View-frustum culling of uploaded meshes (issue 14, "Speed"): llvmpipe's cost is per triangle, so a
// view of a building draws only the parts of its mesh that can reach the image.
//
// A mesh is split at Upload into chunks: runs of consecutive triangles (the mesh's own order is kept,
// so drawing the visible chunks in order gives the same depth-test ties, hence the same pixels, as
// drawing the whole mesh) with their axis-aligned bounding box in the model frame. A render tests each
// chunk's box against the view frustum and draws the runs that may be seen.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/mesh.h"

namespace perceptbench::gl {

/// A run of consecutive triangles [first_triangle, first_triangle + triangle_count) and its box.
struct MeshChunk {
  int first_triangle = 0;
  int triangle_count = 0;
  Eigen::AlignedBox3f box;  // model frame, metres; exact min / max of the run's vertices
};

/// How Upload splits a mesh. Neither value comes from a paper: both were picked on the 10-room floor of
/// tests/bench/renderers/culling_bench.cpp as the setting whose route views submitted the fewest
/// triangles without raising the per-view time through the number of draw ranges.
struct ChunkParams {
  /// Most triangles in one chunk.
  int max_triangles = 256;
  /// A triangle joins the open chunk while the joint box's longest side stays within this fraction of
  /// the mesh box's longest side (or within the longer of the chunk's and the triangle's own sides).
  float max_extent_fraction = 1.0f / 16.0f;
};

/// Splits `mesh` into chunks covering every triangle once, in order. A mesh without triangles gives none.
std::vector<MeshChunk> SplitIntoChunks(const Mesh& mesh, const ChunkParams& params = {});

/// The view frustum as six half-spaces n . p + d >= 0 (inside), in some frame (camera frame from
/// MakeViewFrustum; ToModelFrame moves them).
struct ViewFrustum {
  std::array<Eigen::Vector4d, 6> planes;  // (n, d); left, right, top, bottom, near, far
  /// The same frustum in a model frame, given T_cam_model (model -> camera).
  ViewFrustum ToModelFrame(const Eigen::Isometry3d& T_cam_model) const;
  /// True when the box lies wholly outside one half-space, so nothing of it can be rasterised.
  /// Conservative: a box reported inside may still produce no pixel.
  bool Excludes(const Eigen::AlignedBox3f& box) const;
};

/// The frustum of a pinhole camera (OpenCV frame, pixel centres at integer coordinates) whose image
/// covers pixel centres [0, width - 1] x [0, height - 1], between z_near and z_far, widened by
/// `margin_px` pixels on each side and 1e-4 relative in depth. The widening makes the test conservative
/// against the float rounding of GL's transform and clipping: GL rasterises only fragments whose centre
/// lies inside the image and inside [z_near, z_far], and the margin is far above float error.
ViewFrustum MakeViewFrustum(const CameraIntrinsics& intrinsics, double z_near_m, double z_far_m,
                            double margin_px = 2.0);

/// Ranges of triangles to draw: the chunks not excluded by `frustum` (model frame), adjacent ones merged.
struct TriangleRange {
  int first_triangle = 0;
  int triangle_count = 0;
};
std::vector<TriangleRange> VisibleRanges(const std::vector<MeshChunk>& chunks, const ViewFrustum& frustum_model);

}  // namespace perceptbench::gl
