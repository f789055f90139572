// Generic builders for closed (watertight) triangle meshes: surfaces of revolution from a profile, open
// containers thickened into closed walls, lofts between rings, polygon extrusions, swept tubes, capsules and
// ellipsoids. Units: metres. Every builder returns a closed, outward-facing mesh with per-vertex colours
// (linear RGB in [0, 1]) and crease-aware normals (edges sharper than the crease angle stay sharp; vertices
// are split there, positions are shared, so the surface is closed by position).
//
// Composite objects (a mug = body + handle, a car = body + cabin + wheels) are built by appending closed parts
// with Mesh::Append. Appended parts may interpenetrate: each part is closed, so the union is rendered
// correctly and every edge is still shared by two triangles, but the overlap is inside two parts at once, so
// volume and centre of mass computed from the triangles count the overlap twice (see mass_properties).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "datasets/mesh.h"

namespace perceptbench::procedural {

/// Neutral light grey used when a caller gives no colour.
inline const Eigen::Vector3f kDefaultColor(0.7f, 0.7f, 0.7f);

/// A point of a revolution profile in the (r, z) half-plane: r >= 0 distance from the z axis, z height,
/// metres. `color` is the colour of the band from this point to the next one.
struct ProfilePoint {
  double r = 0.0;
  double z = 0.0;
  Eigen::Vector3f color = kDefaultColor;
};

/// Solid of revolution about the z axis. `profile` starts and ends on the axis (r == 0 exactly), every other
/// point has r > 0, and consecutive points differ (preconditions, checked). Traversal direction does not
/// matter (the result is oriented outward). `segments` around the axis (>= 3).
Mesh MakeRevolution(const std::vector<ProfilePoint>& profile, int segments = 48, double crease_angle_deg = 35.0);

/// Solid of revolution of a closed loop (a torus-like ring): every point has r > 0, the last point connects
/// back to the first.
Mesh MakeRevolutionLoop(const std::vector<ProfilePoint>& loop, int segments = 48, double crease_angle_deg = 35.0);

/// Turns the outer surface of an open container into a closed wall of constant `thickness` (metres) for
/// MakeRevolution. `outer` runs from the axis at the bottom (r == 0) up to the lip (r > 0); the wall is offset
/// towards the inside (mitred joins); the lip is cut perpendicular to the last outer segment. Returns
/// outer + lip + inner (reversed), ending on the axis at the inner bottom. The inner surface has `inner_color`.
/// Precondition: `thickness` is small against the profile's radius of curvature (no self-intersection).
std::vector<ProfilePoint> ThickenContainerProfile(const std::vector<ProfilePoint>& outer, double thickness,
                                                  const Eigen::Vector3f& inner_color);

/// Options of MakeLoft.
struct LoftOptions {
  bool cap_first = true;    // close the first ring with a planar cap (ignored for a single-point pole)
  bool cap_last = true;     // close the last ring with a planar cap (ignored for a single-point pole)
  bool closed_loop = false; // connect the last ring back to the first (no caps), e.g. a torus
  double crease_angle_deg = 35.0;
};

/// Loft through closed rings. Every ring has the same number of points (>= 3), except that the first and the
/// last may be a single point (a pole, joined by a fan). Caps are triangulated by ear clipping of the ring
/// projected on its best-fit plane (rings to cap must be planar, simple polygons). `band_colors` has one colour
/// per ring: entry i colours the band from ring i to i + 1; the first cap takes entry 0, the last cap (or the
/// wrap-around band of a closed loop) the last entry.
Mesh MakeLoft(const std::vector<std::vector<Eigen::Vector3d>>& rings, const std::vector<Eigen::Vector3f>& band_colors,
              const LoftOptions& options = {});

/// Colours of an extrusion: side wall j joins polygon points j and j + 1.
struct ExtrusionColors {
  Eigen::Vector3f bottom = kDefaultColor;  // cap at z0
  Eigen::Vector3f top = kDefaultColor;     // cap at z1
  std::vector<Eigen::Vector3f> sides;      // one per polygon edge, or one for all; empty = kDefaultColor
};

/// Prism: a simple polygon (either orientation, no repeated points) in the xy plane extruded from z0 to z1
/// (z0 < z1). Non-convex polygons are fine (ear clipping).
Mesh MakeExtrusion(const std::vector<Eigen::Vector2d>& polygon, double z0, double z1, const ExtrusionColors& colors = {},
                   double crease_angle_deg = 35.0);

/// Tube of circular section (radius, `segments` around) swept along a polyline `path` (>= 2 points, no
/// repeats) with parallel-transport frames, capped flat at both ends.
Mesh MakeTube(const std::vector<Eigen::Vector3d>& path, double radius, int segments = 16,
              const Eigen::Vector3f& color = kDefaultColor);

/// Capsule: a cylinder from p0 to p1 with hemispherical ends of the same radius.
Mesh MakeCapsule(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double radius, int segments = 24,
                 const Eigen::Vector3f& color = kDefaultColor);

/// Ellipsoid centred at the origin with the given semi-axes (metres), from a subdivided icosahedron.
Mesh MakeEllipsoid(const Eigen::Vector3d& semi_axes, int subdivisions = 3, const Eigen::Vector3f& color = kDefaultColor);

/// Ear-clipping triangulation of a simple polygon (either orientation). Triangles index the input points and
/// have the polygon's orientation. O(n^2); meant for caps of a few hundred points.
std::vector<Eigen::Vector3i> TriangulatePolygon(const std::vector<Eigen::Vector2d>& polygon);

}  // namespace perceptbench::procedural
