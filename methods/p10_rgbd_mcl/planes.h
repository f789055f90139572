// The planar map of p10 (Fallon and Leonard 2012, Sec. II): planar polygons with their plane, centroid,
// convex hull, median colour and support points; plane fits, 2D convex hulls, point-to-plane and
// point-to-polygon distances, and the round trip to a triangle mesh (how LocalizationMap carries it).
//
// World (or camera) frame, metres; a plane is n . p = offset with |n| = 1.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "datasets/mesh.h"

namespace perceptbench::p10 {

struct PlanarPolygon {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit
  double offset = 0.0;                                // n . p = offset on the plane, metres
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> hull;  // convex hull corners on the plane, counter-clockwise about n
  double area_m2 = 0.0;               // of the hull
  size_t point_count = 0;             // points of the originating cloud(s): Algorithm 2's weight
  Eigen::Vector3f colour = Eigen::Vector3f::Zero();  // per-channel median, [0, 1] (not used to localize)
  /// A subset of the support points (world frame), for Algorithm 2's overlap test and re-fit; each
  /// stands for point_count / support.size() points of the cloud. Empty for a plane from a mesh.
  std::vector<Eigen::Vector3d> support;
};

/// An orthonormal basis (u, v) of the plane with normal n (u x v = n).
void PlaneBasis(const Eigen::Vector3d& n, Eigen::Vector3d* u, Eigen::Vector3d* v);

/// Least-squares plane (PCA) of weighted points: normal = smallest eigenvector of the weighted
/// covariance. REQUIRES: >= 3 points, weights empty (all 1) or one per point, positive.
void FitPlane(const std::vector<Eigen::Vector3d>& points, const std::vector<double>& weights, Eigen::Vector3d* normal,
              double* offset, Eigen::Vector3d* centroid);

/// Andrew's monotone chain: the convex hull counter-clockwise, collinear points dropped.
std::vector<Eigen::Vector2d> ConvexHull2d(std::vector<Eigen::Vector2d> points);
/// Shoelace area of a simple polygon, m^2 (positive for counter-clockwise).
double PolygonArea2d(const std::vector<Eigen::Vector2d>& polygon);
/// Inside or on the border of a convex counter-clockwise polygon.
bool InsideConvex2d(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& p);

/// A polygon of `points` on the plane (normal, offset): their projections' convex hull, its area,
/// their centroid; point_count = points.size(); support = up to `max_support` of them, evenly spaced.
PlanarPolygon PolygonOnPlane(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& normal, double offset,
                             size_t max_support);

/// Distance from p to the infinite plane of `poly` (|n . p - offset|).
inline double PlaneDistance(const PlanarPolygon& poly, const Eigen::Vector3d& p) {
  return std::abs(poly.normal.dot(p) - poly.offset);
}
/// Distance from p to the bounded polygon (its hull): to the plane when p projects inside the hull,
/// else to the nearest hull edge.
double PolygonDistance(const PlanarPolygon& poly, const Eigen::Vector3d& p);
/// Distance from p to a convex counter-clockwise polygon (2D), 0 inside or on it.
double DistanceToConvex2d(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& p);

/// The polygons of a mesh: triangles joined when they share a vertex index (a quad's two triangles,
/// a fan's triangles; worlds::StructureMesh gives every quad its own vertices) and lie on one plane (normals within `angle_tolerance_rad`, offsets within `offset_tolerance_m`);
/// each group's vertices' convex hull is a polygon (point_count = its vertex count). Degenerate
/// triangles (area < 1e-9 m^2) are skipped.
std::vector<PlanarPolygon> PolygonsFromMesh(const Mesh& mesh, double angle_tolerance_rad = 0.01,
                                            double offset_tolerance_m = 0.01);
/// Every polygon's hull as a triangle fan (flat normals, the polygon's colour): what
/// PolygonsFromMesh reads back as the same polygons.
Mesh PolygonsToMesh(const std::vector<PlanarPolygon>& polygons);

}  // namespace perceptbench::p10
