#include "renderers/views/graph_picture.h"

#include <algorithm>
#include <cmath>
#include <Eigen/Geometry>

#include "datasets/core/camera.h"
#include "datasets/procedural/primitives.h"

namespace perceptbench {
namespace {

using Eigen::Vector3f;

// Viridis at 5 stops (matplotlib), linearly interpolated; t in [0, 1].
Vector3f Viridis(double t) {
  static const Vector3f kStops[5] = {{0.267f, 0.005f, 0.329f}, {0.230f, 0.322f, 0.546f}, {0.128f, 0.567f, 0.551f},
                                     {0.369f, 0.789f, 0.383f}, {0.993f, 0.906f, 0.144f}};
  t = std::clamp(t, 0.0, 1.0) * 4.0;
  const int i = std::min(3, int(t));
  const float f = float(t - i);
  return (1 - f) * kStops[i] + f * kStops[i + 1];
}

void AppendTransformed(const Mesh& part, const Eigen::Isometry3f& T, const Vector3f& color, Mesh* out) {
  const int base = int(out->vertices.size());
  for (size_t i = 0; i < part.vertices.size(); ++i) {
    out->vertices.push_back(T * part.vertices[i]);
    out->normals.push_back(part.normals.empty() ? Vector3f::UnitZ() : Vector3f(T.linear() * part.normals[i]));
    out->colors.push_back(color);
  }
  for (const auto& t : part.triangles) out->triangles.emplace_back(t[0] + base, t[1] + base, t[2] + base);
}

Mesh WithNormals(Mesh m) {
  if (m.normals.size() != m.vertices.size()) m.ComputeVertexNormals();
  return m;
}

}  // namespace

Status GraphPictureOptions::Validate() const {
  if (width < 16 || width > 4096) return InvalidInput("pictures.width: must be in [16, 4096]");
  if (height < 16 || height > 4096) return InvalidInput("pictures.height: must be in [16, 4096]");
  if (!(std::abs(yaw_deg) <= 90)) return InvalidInput("pictures.yaw_deg: must be in [-90, 90]");
  if (!(edge_radius_m > 0) || !(node_radius_min_m > 0) || !(node_radius_max_m >= node_radius_min_m) ||
      !(point_radius_m >= 0)) {
    return InvalidInput("pictures: radii must be positive (node_radius_max_m >= node_radius_min_m)");
  }
  return Status::Ok();
}

Mesh MakeGraphPictureMesh(const Mesh& m, const std::vector<Eigen::Vector2i>& edges,
                          const std::vector<float>& vertex_values, const std::vector<Vector3f>& input_points,
                          const GraphPictureOptions& options) {
  Mesh scene;
  // Triangles: light blue-grey, the reconstructed surface.
  if (!m.triangles.empty()) {
    Mesh surface;
    surface.vertices = m.vertices;
    surface.triangles = m.triangles;
    surface.ComputeVertexNormals();
    AppendTransformed(surface, Eigen::Isometry3f::Identity(), Vector3f(0.72f, 0.78f, 0.86f), &scene);
  }
  // Edges: thin dark cylinders.
  static const Mesh kCylinder = WithNormals(procedural::MakeCylinder(1.0, 1.0, 6));
  for (const Eigen::Vector2i& e : edges) {
    const Vector3f a = m.vertices[e[0]], b = m.vertices[e[1]];
    const float len = (b - a).norm();
    if (!(len > 0)) continue;
    Eigen::Affine3f T = Eigen::Affine3f::Identity();
    T.translate(0.5f * (a + b));
    T.rotate(Eigen::Quaternionf::FromTwoVectors(Vector3f::UnitZ(), (b - a) / len));
    T.scale(Vector3f(float(options.edge_radius_m), float(options.edge_radius_m), len));
    Mesh part = kCylinder;
    // Non-uniform scale: normals of the unit cylinder stay right for the side (radial) and caps (axial).
    Eigen::Isometry3f R = Eigen::Isometry3f::Identity();
    R.rotate(Eigen::Quaternionf::FromTwoVectors(Vector3f::UnitZ(), (b - a) / len));
    const int base = int(scene.vertices.size());
    for (size_t i = 0; i < part.vertices.size(); ++i) {
      scene.vertices.push_back(T * part.vertices[i]);
      scene.normals.push_back(R.linear() * part.normals[i]);
      scene.colors.push_back(Vector3f(0.15f, 0.15f, 0.18f));
    }
    for (const auto& t : part.triangles) scene.triangles.emplace_back(t[0] + base, t[1] + base, t[2] + base);
  }
  // Neurons: spheres sized and coloured by the per-vertex value (normalised over this network).
  static const Mesh kSphere = WithNormals(procedural::MakeIcosphere(1.0, 1));
  double lo = 0, hi = 1;
  if (!vertex_values.empty()) {
    lo = *std::min_element(vertex_values.begin(), vertex_values.end());
    hi = *std::max_element(vertex_values.begin(), vertex_values.end());
  }
  const bool draw_nodes = !edges.empty() || m.triangles.empty();
  for (size_t i = 0; draw_nodes && i < m.vertices.size(); ++i) {
    double t = 0.5;
    if (vertex_values.size() == m.vertices.size() && hi > lo) t = (vertex_values[i] - lo) / (hi - lo);
    const double r = options.node_radius_min_m + t * (options.node_radius_max_m - options.node_radius_min_m);
    Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
    T.translate(m.vertices[i]);
    Mesh part = kSphere;
    for (auto& v : part.vertices) v *= float(r);
    AppendTransformed(part, T, Viridis(t), &scene);
  }
  // Input points: small grey dots.
  if (options.point_radius_m > 0) {
    static const Mesh kDot = WithNormals(procedural::MakeIcosphere(1.0, 0));
    for (const Vector3f& p : input_points) {
      Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
      T.translate(p);
      Mesh part = kDot;
      for (auto& v : part.vertices) v *= float(options.point_radius_m);
      AppendTransformed(part, T, Vector3f(0.55f, 0.55f, 0.55f), &scene);
    }
  }
  return scene;
}

Result<RgbImage> RenderGraphPicture(Renderer& renderer, MeshHandle handle, const Mesh& scene,
                                    const GraphPictureOptions& options) {
  PB_RETURN_IF_ERROR(options.Validate());
  if (scene.vertices.empty()) return InvalidInput("picture: nothing to draw");
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& v : scene.vertices) centre += v.cast<double>();
  centre /= double(scene.vertices.size());
  double radius = 0;
  for (const auto& v : scene.vertices) radius = std::max(radius, (v.cast<double>() - centre).norm());
  radius = std::max(radius, 1e-3);
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(options.width, options.height);
  const double half_fov = std::atan(0.5 * std::min(k.width / k.fx, k.height / k.fy));
  const double distance = 1.0 * radius / std::sin(half_fov);
  // Orbit the sensor's viewing direction (sensor at the camera-frame origin) about camera -y (up).
  Eigen::Vector3d back = -centre.normalized();
  if (!std::isfinite(back.x())) back = -Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d up = -Eigen::Vector3d::UnitY();
  const Eigen::Vector3d dir = Eigen::AngleAxisd(options.yaw_deg * M_PI / 180.0, up) * back;
  const Pose T_world_cam = LookAt(centre + distance * dir, centre, up);
  RenderOptions ro;
  ro.rgb = true;
  ro.mask = false;
  ro.normals = false;
  ro.background_rgb = Eigen::Vector3f(1, 1, 1);
  ro.z_near_m = std::max(0.01, distance - 2 * radius);
  ro.z_far_m = distance + 2 * radius;
  ro.light_dir_cam = Eigen::Vector3f(0.2f, 0.4f, 1.0f).normalized();
  RenderItem item;
  item.mesh = handle;
  PB_ASSIGN_OR_RETURN(RenderedView view, renderer.Render(k, T_world_cam, {item}, ro));
  return view.rgb;
}

}  // namespace perceptbench
