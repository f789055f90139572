// Whole-mesh operations used by the procedural CAD library and the mesh loader: mass properties of a closed
// mesh, orientation, transforms, crease-aware normals. Units: metres, model frame.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "datasets/mesh.h"

namespace perceptbench::procedural {

/// Mass properties of the solid bounded by a closed, consistently oriented triangle mesh, at unit density.
/// Computed exactly by summing signed tetrahedra (origin, a, b, c) (divergence theorem; Mirtich 1996,
/// "Fast and accurate computation of polyhedral mass properties"; the covariance form of Blow & Binstock 2004).
/// Meaningful only for a closed mesh: an open mesh gives a volume that depends on the origin.
/// When a mesh is the union of appended closed parts that interpenetrate, overlapping volume is counted
/// once per part (the result is the sum of the parts' properties, not those of their union).
struct MassProperties {
  double volume_m3 = 0.0;                                      // signed: > 0 when triangles face outward
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();   // metres, model frame (zero when volume is 0)
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();          // about the centre of mass, kg m^2 at 1 kg/m^3
};
MassProperties ComputeMassProperties(const Mesh& mesh);

/// Area-weighted centroid of the surface (metres): the fallback "centre" for meshes that are not closed.
Eigen::Vector3d SurfaceCentroid(const Mesh& mesh);

/// True when every undirected edge (by vertex position, quantised to 1 micrometre) is used by exactly two
/// triangles with opposite directions: a closed, consistently oriented 2-manifold surface.
bool IsClosedManifold(const Mesh& mesh);

/// Reverses the winding of every triangle (and negates normals).
void FlipWinding(Mesh& mesh);
/// Flips the winding when the signed volume is negative, so a closed mesh faces outward.
void OrientOutward(Mesh& mesh);

/// Applies `transform` to vertices and normals; a reflection (det < 0) also flips the winding so the mesh
/// keeps facing outward.
void TransformMesh(Mesh& mesh, const Eigen::Affine3d& transform);
/// Returns the translation t applied so that the bounding-box centre moves to the origin (vertices += t).
Eigen::Vector3d CenterOnBounds(Mesh& mesh);
/// Sets every vertex colour (linear RGB in [0, 1]).
void SetUniformColor(Mesh& mesh, const Eigen::Vector3f& rgb);

/// Recomputes per-vertex normals so edges whose dihedral angle exceeds `crease_angle_deg` stay sharp:
/// vertices are split per corner where needed (positions are unchanged, so the surface stays closed by
/// position). Existing colours and uvs are carried over to the split vertices.
void ComputeCreaseNormals(Mesh& mesh, double crease_angle_deg = 35.0);

}  // namespace perceptbench::procedural
