#include "methods/p10_rgbd_mcl/map_likelihoods.h"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>

#include "datasets/core/check.h"
#include "renderers/depth_views.h"

namespace perceptbench::p10 {
namespace {

/// T_world_level of a particle: yaw about +z, at (x, y, floor_z).
Eigen::Isometry3f LevelToWorld(const Eigen::Vector3d& xytheta, double floor_z_m) {
  Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
  T.linear() = Eigen::AngleAxisf(float(xytheta.z()), Eigen::Vector3f::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3f(float(xytheta.x()), float(xytheta.y()), float(floor_z_m));
  return T;
}

}  // namespace

std::vector<Eigen::Vector3f> SamplePolygons(const std::vector<PlanarPolygon>& polygons, double spacing_m) {
  PB_CHECK(spacing_m > 0) << "spacing_m " << spacing_m;
  std::vector<Eigen::Vector3f> out;
  for (const PlanarPolygon& poly : polygons) {
    if (poly.hull.size() < 3) continue;
    Eigen::Vector3d u, v;
    PlaneBasis(poly.normal, &u, &v);
    const Eigen::Vector3d origin = poly.offset * poly.normal;
    std::vector<Eigen::Vector2d> hull;
    Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
    for (const Eigen::Vector3d& c : poly.hull) {
      hull.emplace_back(u.dot(c - origin), v.dot(c - origin));
      lo = lo.cwiseMin(hull.back()), hi = hi.cwiseMax(hull.back());
    }
    hull = ConvexHull2d(hull);
    const size_t before = out.size();
    // Cell centres: a grid anchored at the hull's box corner, half a cell in.
    for (double a = lo.x() + 0.5 * spacing_m; a < hi.x(); a += spacing_m) {
      for (double b = lo.y() + 0.5 * spacing_m; b < hi.y(); b += spacing_m) {
        if (InsideConvex2d(hull, {a, b})) out.push_back((origin + a * u + b * v).cast<float>());
      }
    }
    if (out.size() == before) out.push_back(poly.centroid.cast<float>());
  }
  return out;
}

struct PointMapLikelihood::Tree {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::KdTreeFLANN<pcl::PointXYZ> kdtree{/*sorted=*/false};
};

PointMapLikelihood::PointMapLikelihood(std::unique_ptr<Tree> tree) : tree_(std::move(tree)) {}
PointMapLikelihood::~PointMapLikelihood() = default;
size_t PointMapLikelihood::size() const { return tree_->cloud->size(); }

Result<std::unique_ptr<PointMapLikelihood>> PointMapLikelihood::Create(const std::vector<PlanarPolygon>& polygons,
                                                                       double spacing_m) {
  const std::vector<Eigen::Vector3f> samples = SamplePolygons(polygons, spacing_m);
  if (samples.empty()) return InvalidInput("the point map is empty (no polygon)");
  auto tree = std::make_unique<Tree>();
  tree->cloud->reserve(samples.size());
  for (const Eigen::Vector3f& s : samples) tree->cloud->push_back(pcl::PointXYZ(s.x(), s.y(), s.z()));
  tree->cloud->is_dense = true;  // samples of finite polygons
  tree->kdtree.setInputCloud(tree->cloud);
  return std::unique_ptr<PointMapLikelihood>(new PointMapLikelihood(std::move(tree)));
}

double PointMapLikelihood::LogLikelihood(const Eigen::Matrix4Xf& points_level, const Eigen::Vector3d& xytheta,
                                         double floor_z_m, const LikelihoodTerms& terms) const {
  const Eigen::Isometry3f T = LevelToWorld(xytheta, floor_z_m);
  std::vector<int> index(1);
  std::vector<float> d2(1);
  double sum = 0.0;
  for (Eigen::Index i = 0; i < points_level.cols(); ++i) {
    const Eigen::Vector3f w = T * points_level.col(i).head<3>();
    const bool found = tree_->kdtree.nearestKSearch(pcl::PointXYZ(w.x(), w.y(), w.z()), 1, index, d2) == 1;
    sum += terms.LogP(found ? std::sqrt(double(d2[0])) : terms.r_max);
  }
  return sum;
}

CameraIntrinsics GridIntrinsics(const CameraIntrinsics& k, int columns, int rows) {
  CameraIntrinsics g = k;
  const double sx = double(columns) / k.width, sy = double(rows) / k.height;
  g.width = columns, g.height = rows;
  g.fx = k.fx * sx, g.fy = k.fy * sy;
  // Large-image pixel x maps to small-image (x + 0.5) sx - 0.5: the centres line up.
  g.cx = (k.cx + 0.5) * sx - 0.5, g.cy = (k.cy + 0.5) * sy - 0.5;
  return g;
}

ProjectiveLikelihood::~ProjectiveLikelihood() = default;

Result<std::unique_ptr<ProjectiveLikelihood>> ProjectiveLikelihood::Create(const Mesh& map) {
  std::unique_ptr<ProjectiveLikelihood> out(new ProjectiveLikelihood());
  PB_ASSIGN_OR_RETURN(out->renderer_, CreateOffscreenDepthViewRenderer());
  PB_ASSIGN_OR_RETURN(out->mesh_, out->renderer_->Upload(map));
  return out;
}

Result<std::vector<double>> ProjectiveLikelihood::LogLikelihoods(const DepthImage& depth, const CameraIntrinsics& k,
                                                                 const Eigen::Matrix4d& T_level_camera, int grid_columns,
                                                                 int grid_rows,
                                                                 const std::vector<Eigen::Vector3d>& particles,
                                                                 double floor_z_m, const LikelihoodTerms& terms,
                                                                 size_t* points) {
  // The measured depth at the grid pixels, as the planar likelihood's GridPoints samples them.
  std::vector<float> measured(size_t(grid_columns) * grid_rows, 0.0f);
  *points = 0;
  for (int r = 0; r < grid_rows; ++r) {
    const int v = std::min(depth.height - 1, int((r + 0.5) * depth.height / grid_rows));
    for (int c = 0; c < grid_columns; ++c) {
      const int u = std::min(depth.width - 1, int((c + 0.5) * depth.width / grid_columns));
      const float z = depth.at(u, v);
      if (z > 0 && std::isfinite(z)) measured[size_t(r) * grid_columns + c] = z, ++*points;
    }
  }
  const CameraIntrinsics g = GridIntrinsics(k, grid_columns, grid_rows);
  RenderOptions options;
  options.rgb = false;
  options.mask = false;
  Pose T_level_cam = Pose::Identity();
  T_level_cam.matrix() = T_level_camera;
  std::vector<Pose> T_world_cams;
  T_world_cams.reserve(particles.size());
  for (const Eigen::Vector3d& x : particles) {
    T_world_cams.push_back(LevelToWorld(x, floor_z_m).cast<double>() * T_level_cam);
  }
  PB_RETURN_IF_ERROR(
      renderer_->RenderDepthViews(g, T_world_cams, mesh_, DepthViewsMethod::kOnePerDraw, &rendered_, options));
  const size_t pixels = size_t(grid_columns) * grid_rows;
  std::vector<double> log_p(particles.size(), 0.0);
  for (size_t i = 0; i < particles.size(); ++i) {
    const float* view = rendered_.data() + i * pixels;
    double sum = 0.0;
    for (size_t p = 0; p < pixels; ++p) {
      const float zm = measured[p];
      if (!(zm > 0)) continue;
      const float zr = view[p];
      sum += terms.LogP(zr > 0 ? double(std::abs(zm - zr)) : terms.r_max);
    }
    log_p[i] = sum;
  }
  return log_p;
}

}  // namespace perceptbench::p10
