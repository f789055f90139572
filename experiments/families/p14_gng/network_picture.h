// Off-screen pictures of a reconstruction for the report (paper p14 Figs. 1, 4-6 show the grown
// network): triangles as a light mesh, graph edges as thin cylinders, vertices (neurons) as spheres
// sized and coloured by their per-vertex value (p14: the mean all-pairs-shortest-path length, as the
// paper colours its figures), optionally the input points as small dots. Rendered with any Renderer
// (the run's OSMesa renderer), encoded as PNG.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "datasets/mesh.h"
#include "methods/api/surface_reconstructor.h"
#include "renderers/renderer.h"

namespace perceptbench::experiments::p14 {

struct PictureOptions {
  int width = 480, height = 360;    // pixels
  double yaw_deg = 35.0;            // the picture camera orbits the sensor's view by this about the
                                    // camera's vertical axis, so depth is visible (a choice)
  double edge_radius_m = 0.0008;    // edge cylinder radius, metres
  double node_radius_min_m = 0.0012, node_radius_max_m = 0.0028;  // sphere radius range, metres
  double point_radius_m = 0.0005;   // input point dots, metres; 0 = no points
  Status Validate() const;
};

/// The scene mesh of one picture (camera frame of the input cloud, metres, per-vertex colours).
Mesh MakeNetworkPictureMesh(const ReconstructionResult& result, const std::vector<Eigen::Vector3f>& input_points,
                            const PictureOptions& options);

/// Renders `scene` (made by MakeNetworkPictureMesh, already uploaded as `handle`) from the orbit camera
/// around the scene's centre; white background. Returns PNG bytes.
Result<std::string> RenderPicturePng(Renderer& renderer, MeshHandle handle, const Mesh& scene,
                                     const PictureOptions& options);

/// Standard base64 (RFC 4648, with padding) of bytes, for data: URIs.
std::string Base64Encode(const std::string& bytes);

}  // namespace perceptbench::experiments::p14
