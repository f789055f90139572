// Off-screen pictures of a graph on a surface (e.g. a grown neural-gas network, paper p14 Figs. 1, 4-6):
// triangles as a light mesh, graph edges as thin cylinders, vertices as spheres sized and coloured
// (viridis) by a per-vertex value, optionally input points as small dots; rendered by any Renderer from
// a camera orbiting the sensor's view, on white. Encode the image with EncodeRgbPng (datasets/image_png.h).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "datasets/core/image.h"
#include "datasets/core/status.h"
#include "datasets/mesh.h"
#include "renderers/renderer.h"

namespace perceptbench {

struct GraphPictureOptions {
  int width = 480, height = 360;    // pixels
  double yaw_deg = 35.0;            // the picture camera orbits the sensor's view by this about the
                                    // camera's vertical axis, so depth is visible (a choice)
  double edge_radius_m = 0.0008;    // edge cylinder radius, metres
  double node_radius_min_m = 0.0012, node_radius_max_m = 0.0028;  // sphere radius range, metres
  double point_radius_m = 0.0005;   // input point dots, metres; 0 = no points
  Status Validate() const;
};

/// The scene mesh of one picture (the frame of `surface`, metres, per-vertex colours): `surface`'s
/// triangles, `edges` between its vertices, its vertices as spheres when there are edges or no triangles
/// (`vertex_values`, one per vertex or empty, set size and colour), and `points`.
Mesh MakeGraphPictureMesh(const Mesh& surface, const std::vector<Eigen::Vector2i>& edges,
                          const std::vector<float>& vertex_values, const std::vector<Eigen::Vector3f>& points,
                          const GraphPictureOptions& options);

/// Renders `scene` (made by MakeGraphPictureMesh, already uploaded as `handle`) from the orbit camera
/// around the scene's centre (the sensor at the origin of the scene's frame); white background.
Result<RgbImage> RenderGraphPicture(Renderer& renderer, MeshHandle handle, const Mesh& scene,
                                    const GraphPictureOptions& options);

}  // namespace perceptbench
