#include "renderers/osmesa/mesh_chunks.h"

#include <algorithm>

namespace perceptbench::gl {
namespace {

float LongestSide(const Eigen::AlignedBox3f& box) { return box.isEmpty() ? 0.0f : box.sizes().maxCoeff(); }

Eigen::AlignedBox3f TriangleBox(const Mesh& mesh, const Eigen::Vector3i& t) {
  Eigen::AlignedBox3f box(mesh.vertices[t[0]]);
  box.extend(mesh.vertices[t[1]]);
  box.extend(mesh.vertices[t[2]]);
  return box;
}

}  // namespace

std::vector<MeshChunk> SplitIntoChunks(const Mesh& mesh, const ChunkParams& params) {
  std::vector<MeshChunk> chunks;
  if (mesh.triangles.empty()) return chunks;
  Eigen::AlignedBox3f whole;
  for (const Eigen::Vector3f& v : mesh.vertices) whole.extend(v);
  const float limit = LongestSide(whole) * params.max_extent_fraction;
  MeshChunk open;
  for (int i = 0; i < static_cast<int>(mesh.triangles.size()); ++i) {
    const Eigen::AlignedBox3f tri = TriangleBox(mesh, mesh.triangles[i]);
    if (open.triangle_count > 0) {
      const Eigen::AlignedBox3f joint = open.box.merged(tri);
      const float allowed = std::max({limit, LongestSide(open.box), LongestSide(tri)});
      if (open.triangle_count < params.max_triangles && LongestSide(joint) <= allowed) {
        open.box = joint;
        ++open.triangle_count;
        continue;
      }
      chunks.push_back(open);
    }
    open.first_triangle = i;
    open.triangle_count = 1;
    open.box = tri;
  }
  chunks.push_back(open);
  return chunks;
}

ViewFrustum ViewFrustum::ToModelFrame(const Eigen::Isometry3d& T_cam_model) const {
  // n . (R p + t) + d = (R^T n) . p + (n . t + d).
  const Eigen::Matrix3d R = T_cam_model.linear();
  const Eigen::Vector3d t = T_cam_model.translation();
  ViewFrustum out;
  for (size_t i = 0; i < planes.size(); ++i) {
    const Eigen::Vector3d n = planes[i].head<3>();
    out.planes[i] << R.transpose() * n, n.dot(t) + planes[i].w();
  }
  return out;
}

bool ViewFrustum::Excludes(const Eigen::AlignedBox3f& box) const {
  if (box.isEmpty()) return true;
  const Eigen::Vector3d lo = box.min().cast<double>(), hi = box.max().cast<double>();
  for (const Eigen::Vector4d& p : planes) {
    // The box corner farthest along the plane normal: if even it is outside, the whole box is.
    const Eigen::Vector3d far((p.x() >= 0 ? hi : lo).x(), (p.y() >= 0 ? hi : lo).y(), (p.z() >= 0 ? hi : lo).z());
    if (p.head<3>().dot(far) + p.w() < 0) return true;
  }
  return false;
}

ViewFrustum MakeViewFrustum(const CameraIntrinsics& k, double z_near_m, double z_far_m, double margin_px) {
  // Pixel centre u = fx x / z + cx lies in [-0.5 - m, W - 0.5 + m] (the clip planes of Projection in
  // gl_rasterizer.cpp, widened): fx x + (cx + 0.5 + m) z >= 0 and -fx x + (W - cx - 0.5 + m) z >= 0.
  const double m = margin_px;
  constexpr double kDepthSlack = 1e-4;
  ViewFrustum f;
  f.planes[0] << k.fx, 0, k.cx + 0.5 + m, 0;
  f.planes[1] << -k.fx, 0, k.width - k.cx - 0.5 + m, 0;
  f.planes[2] << 0, k.fy, k.cy + 0.5 + m, 0;
  f.planes[3] << 0, -k.fy, k.height - k.cy - 0.5 + m, 0;
  f.planes[4] << 0, 0, 1, -z_near_m * (1 - kDepthSlack);
  f.planes[5] << 0, 0, -1, z_far_m * (1 + kDepthSlack);
  return f;
}

std::vector<TriangleRange> VisibleRanges(const std::vector<MeshChunk>& chunks, const ViewFrustum& frustum_model) {
  std::vector<TriangleRange> ranges;
  for (const MeshChunk& c : chunks) {
    if (frustum_model.Excludes(c.box)) continue;
    if (!ranges.empty() && ranges.back().first_triangle + ranges.back().triangle_count == c.first_triangle) {
      ranges.back().triangle_count += c.triangle_count;
    } else {
      ranges.push_back({c.first_triangle, c.triangle_count});
    }
  }
  return ranges;
}

}  // namespace perceptbench::gl
