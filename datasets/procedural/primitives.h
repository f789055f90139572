// Analytic primitives as watertight triangle meshes, centred at the origin of the model frame.
// Units: metres. These are the building blocks of the procedural CAD library (cad_library.h) and
// the shapes the renderer's analytic-depth tests use.
#pragma once

#include "datasets/mesh.h"

namespace perceptbench::procedural {

/// Axis-aligned box with full side lengths (sx, sy, sz), 12 triangles, 24 vertices (flat normals).
Mesh MakeBox(double sx, double sy, double sz);
/// Icosphere: icosahedron subdivided `subdivisions` times, vertices projected onto the sphere.
Mesh MakeIcosphere(double radius, int subdivisions = 4);
/// Square patch of side lengths (sx, sy) in the z = 0 plane, normal +z, 2 triangles.
Mesh MakePlane(double sx, double sy);
/// Closed cylinder along z, from z = -height/2 to +height/2, `segments` around (caps included).
Mesh MakeCylinder(double radius, double height, int segments = 64);

}  // namespace perceptbench::procedural
