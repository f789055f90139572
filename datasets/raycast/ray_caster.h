// CPU ray casting against posed triangle meshes: a bounding volume hierarchy (binned SAH build,
// Moller-Trumbore intersection, double precision). This is the analytic reference the GL renderer
// and the sanity experiment compare against, the LIDAR simulator's scene query, and the way scene
// composition computes ground truth (masks, visible fractions) without a GL context.
//
// Frames: everything handed to Build() is placed in one common "world" frame (metres); a RayCastView
// is in the camera frame (x right, y down, z forward).
// Thread safety: a built RayCaster is immutable; all const members may be called concurrently.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/image.h"
#include "datasets/core/rendered_view.h"
#include "datasets/core/status.h"
#include "datasets/mesh.h"

namespace perceptbench {

/// The closest intersection of a ray with the scene.
struct RayHit {
  double t_m = 0.0;                                  // distance from the origin along the unit direction, metres
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   // world frame, metres
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ(); // unit geometric normal, world frame, from the winding
                                                     // (outward for counter-clockwise triangles; NOT flipped
                                                     // towards the ray)
  uint16_t instance_id = 0;                          // the id given to Build() for this item
  int item_index = 0;                                // index of the item in Build()'s input
  int triangle_index = 0;                            // index into that item's Mesh::triangles
};

class RayCaster {
 public:
  /// Builds the hierarchy over `items` (mesh, T_world_obj); `instance_ids[i]` tags item i's hits.
  /// The meshes are copied (transformed to world), so the pointers need not outlive the call.
  /// Errors: size mismatch, null mesh, a mesh failing Mesh::Validate(), a non-finite pose.
  /// An empty item list is valid (every ray misses).
  static Result<RayCaster> Build(const std::vector<std::pair<const Mesh*, Pose>>& items,
                                 const std::vector<uint16_t>& instance_ids);

  /// Closest hit with t in (t_min, t_max] along `dir` (need not be unit; it is normalised, so t is
  /// metres). Degenerate (zero-area) triangles never hit. Requires a finite origin and a non-zero dir.
  std::optional<RayHit> Cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                             double t_max = std::numeric_limits<double>::infinity(),
                             double t_min = 0.0) const;

  /// True if anything is hit with t in (t_min, t_max) (any-hit query, cheaper than Cast).
  bool Occluded(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double t_max,
                double t_min = 0.0) const;

  /// World-space bounds of all triangles (empty box when there are none).
  const Eigen::AlignedBox3d& bounds() const { return bounds_; }
  size_t num_triangles() const { return tris_.size(); }
  size_t num_items() const { return num_items_; }

 private:
  struct Tri {
    Eigen::Vector3d v0, e1, e2;  // vertex 0 and edges v1 - v0, v2 - v0 (world frame)
    int item;                    // index into the input items
    int index;                   // triangle index within the item's mesh
  };
  struct Node {
    Eigen::AlignedBox3d box;
    int first = 0;  // leaf: first triangle in tris_; inner: index of the left child (right = first + 1)
    int count = 0;  // leaf: number of triangles (> 0); inner: 0
  };
  void BuildNode(int node, int first, int count, int depth, std::vector<int>& order,
                 const std::vector<Eigen::Vector3d>& centroids, const std::vector<Eigen::AlignedBox3d>& boxes);
  template <bool kAnyHit>
  bool Traverse(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_min, double t_max,
                double* t_best, int* tri_best) const;

  std::vector<Tri> tris_;
  std::vector<Node> nodes_;
  std::vector<uint16_t> item_instance_ids_;
  size_t num_items_ = 0;
  Eigen::AlignedBox3d bounds_;
};

/// Options for casting a whole pinhole image. Matches the GL renderer's clipping: surfaces with
/// eye-space z outside [z_near_m, z_far_m] are not seen (what lies behind a near-clipped surface is).
struct RayCastOptions {
  double z_near_m = 0.0;                                       // metres along the optical axis
  double z_far_m = std::numeric_limits<double>::infinity();   // metres along the optical axis
  bool mask = true;      // fill RenderedView::mask with instance ids (0 = background)
  bool normals = false;  // fill RenderedView::normals (camera frame, flipped to face the camera)
};

/// Ray casts one ray through every pixel centre (pixel (u, v) at integer coordinates, as
/// CameraIntrinsics defines) from a camera at T_world_cam. Depth is eye-space z in metres, 0 = no
/// hit; rgb stays empty. Rows run in parallel (TBB); the result does not depend on the thread count.
RenderedView RayCastView(const RayCaster& caster, const CameraIntrinsics& intrinsics, const Pose& T_world_cam,
                         const RayCastOptions& options = {});

/// Depth only (eye-space z per pixel centre, metres, 0 = no hit): the analytic reference depth.
DepthImage RayCastDepth(const RayCaster& caster, const CameraIntrinsics& intrinsics, const Pose& T_world_cam);

}  // namespace perceptbench
