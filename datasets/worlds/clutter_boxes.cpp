#include "datasets/worlds/clutter_boxes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "datasets/core/param_checks.h"
#include "datasets/core/rng.h"
#include "datasets/procedural/mesh_ops.h"
#include "datasets/procedural/primitives.h"

namespace perceptbench::worlds {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kMinDepthM = 0.05;  // a corner nearer than this is not "in front" (the renderer's z_near)

using Polygon = std::vector<Eigen::Vector2d>;

double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

/// Convex hull, counter-clockwise (Andrew's monotone chain).
Polygon ConvexHull(Polygon p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  Polygon hull(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && Cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && Cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  hull.resize(k > 1 ? k - 1 : k);
  return hull;
}

/// The part of convex `poly` on the side of the line where `inside` holds (Sutherland-Hodgman, one edge).
template <class Inside, class Cut>
Polygon ClipEdge(const Polygon& poly, Inside inside, Cut cut) {
  Polygon out;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
    if (inside(a)) out.push_back(a);
    if (inside(a) != inside(b)) out.push_back(cut(a, b));
  }
  return out;
}

/// `poly` clipped to the rectangle [0, w] x [0, h].
Polygon ClipToRect(Polygon poly, double w, double h) {
  for (int axis = 0; axis < 2; ++axis) {
    for (const double bound : {0.0, axis == 0 ? w : h}) {
      const bool keep_above = bound == 0.0;
      poly = ClipEdge(
          poly, [&](const Eigen::Vector2d& p) { return keep_above ? p[axis] >= bound : p[axis] <= bound; },
          [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
            const double t = (bound - a[axis]) / (b[axis] - a[axis]);
            return Eigen::Vector2d(a + t * (b - a));
          });
      if (poly.empty()) return poly;
    }
  }
  return poly;
}

double Area(const Polygon& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) a += Cross(Eigen::Vector2d::Zero(), p[i], p[(i + 1) % p.size()]);
  return std::abs(a) / 2;
}

/// Separating-axis test of two convex polygons (each counter-clockwise or clockwise).
bool ConvexOverlap(const Polygon& a, const Polygon& b) {
  for (const Polygon* p : {&a, &b}) {
    for (size_t i = 0; i < p->size(); ++i) {
      const Eigen::Vector2d e = (*p)[(i + 1) % p->size()] - (*p)[i];
      const Eigen::Vector2d n(-e.y(), e.x());
      double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
      for (const auto& q : a) amin = std::min(amin, n.dot(q)), amax = std::max(amax, n.dot(q));
      for (const auto& q : b) bmin = std::min(bmin, n.dot(q)), bmax = std::max(bmax, n.dot(q));
      if (amax <= bmin || bmax <= amin) return false;
    }
  }
  return true;
}

/// A cube candidate: footprint centre (world xy), yaw about world z, side.
struct Candidate {
  Eigen::Vector2d centre;
  double yaw_rad = 0.0;
  double side_m = 0.0;
};

Pose BoxPose(const Candidate& c, double floor_z) {
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(c.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(c.centre.x(), c.centre.y(), floor_z + c.side_m / 2);
  return T;
}

/// The footprint corners (world xy) of a cube grown by `margin` on each side.
Polygon Footprint(const Candidate& c, double margin) {
  const double h = c.side_m / 2 + margin;
  const Eigen::Rotation2Dd R(c.yaw_rad);
  Polygon out;
  for (const auto& q : {Eigen::Vector2d(h, h), Eigen::Vector2d(-h, h), Eigen::Vector2d(-h, -h), Eigen::Vector2d(h, -h)}) {
    out.push_back(c.centre + R * q);
  }
  return out;
}

/// The solid pieces (walls, stairs) and floor-standing furniture of one storey as world-xy polygons
/// with their z range.
struct SolidOutline {
  Polygon xy;
  double z0 = 0.0, z1 = 0.0;
};
std::vector<SolidOutline> StoreySolids(const Building& b, int floor) {
  std::vector<SolidOutline> out;
  for (const SolidPiece& s : b.solids) {
    if (s.floor != floor) continue;
    const auto& lo = s.box.min();
    const auto& hi = s.box.max();
    SolidOutline o;
    for (const auto& uv : {Eigen::Vector2d(lo.x(), lo.y()), Eigen::Vector2d(hi.x(), lo.y()), Eigen::Vector2d(hi.x(), hi.y()),
                           Eigen::Vector2d(lo.x(), hi.y())}) {
      o.xy.push_back(b.Shear(Eigen::Vector3d(uv.x(), uv.y(), 0)).head<2>());
    }
    o.z0 = lo.z();
    o.z1 = hi.z();
    out.push_back(std::move(o));
  }
  // Furniture standing on the floor, as its model's bounding box (objects on it lie within its height
  // band's footprint or above it: the box need not clear them separately).
  for (const WorldObject& w : b.objects) {
    if (w.floor != floor || w.support != -1) continue;
    const auto model = b.models.find(w.model_id);
    if (model == b.models.end() || model->second.mesh == nullptr) continue;
    const Eigen::AlignedBox3f bounds = model->second.mesh->Bounds();
    SolidOutline o;
    o.z0 = 1e300;
    o.z1 = -1e300;
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector3d local(i == 1 || i == 2 ? bounds.max().x() : bounds.min().x(),
                                  i >= 2 ? bounds.max().y() : bounds.min().y(), 0.0);
      o.xy.push_back((w.T_world_obj * local).head<2>());
    }
    for (const float z : {bounds.min().z(), bounds.max().z()}) {
      const double wz = (w.T_world_obj * Eigen::Vector3d(0, 0, z)).z();
      o.z0 = std::min(o.z0, wz);
      o.z1 = std::max(o.z1, wz);
    }
    out.push_back(std::move(o));
  }
  return out;
}

/// Clear of every solid (with the margin) over the cube's height, the camera outside the clearance,
/// and no solid between the camera and the box centre at the camera's height.
bool Fits(const Candidate& c, const std::vector<SolidOutline>& solids, double floor_z, const Eigen::Vector3d& eye,
          const OffAxisBoxParams& p) {
  const Polygon grown = Footprint(c, p.wall_margin_m);
  const Polygon clear = Footprint(c, p.camera_clearance_m);
  const Polygon eye_point = {eye.head<2>(), eye.head<2>() + Eigen::Vector2d(1e-6, 0), eye.head<2>() + Eigen::Vector2d(0, 1e-6)};
  if (ConvexOverlap(clear, eye_point)) return false;
  const Polygon sight = {eye.head<2>(), c.centre, c.centre + Eigen::Vector2d(1e-6, 1e-6)};
  for (const SolidOutline& s : solids) {
    const bool spans_box = s.z1 > floor_z && s.z0 < floor_z + c.side_m;
    if (spans_box && ConvexOverlap(grown, s.xy)) return false;
    const bool spans_eye = s.z0 <= eye.z() && s.z1 >= eye.z();
    if (spans_eye && ConvexOverlap(sight, s.xy)) return false;
  }
  return true;
}

/// Largest side in [lo, hi] that fits (Fits is monotone in the side: a bigger cube holds a smaller
/// one), or 0 when even `lo` does not.
double LargestFittingSide(Candidate c, const std::vector<SolidOutline>& solids, double floor_z, const Eigen::Vector3d& eye,
                          const Pose& T_world_camera, const CameraIntrinsics& k, const OffAxisBoxParams& p) {
  auto ok = [&](double side) {
    c.side_m = side;
    return Fits(c, solids, floor_z, eye, p) &&
           BoxSilhouetteShare(Eigen::Vector3d::Constant(side), BoxPose(c, floor_z), T_world_camera, k).has_value();
  };
  double lo = p.min_side_m, hi = p.max_side_m;
  if (!ok(lo)) return 0.0;
  if (ok(hi)) return hi;
  for (int i = 0; i < 40 && hi - lo > 1e-4; ++i) {
    const double mid = (lo + hi) / 2;
    (ok(mid) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

Status OffAxisBoxParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("distance_min_m", distance_min_m, 0.1, 20.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("distance_max_m", distance_max_m, distance_min_m, 20.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("lateral_m", lateral_m, 0.0, 10.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("yaw_off_min_deg", yaw_off_min_deg, 0.0, 45.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("yaw_off_max_deg", yaw_off_max_deg, yaw_off_min_deg, 45.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("min_side_m", min_side_m, 0.01, 10.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("max_side_m", max_side_m, min_side_m, 10.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("wall_margin_m", wall_margin_m, 0.0, 1.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("camera_clearance_m", camera_clearance_m, 0.0, 5.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("max_attempts", max_attempts, 1, 10000));
  return params::RequireInRange("share_tolerance", share_tolerance, 1e-6, 0.1);
}

std::optional<double> BoxSilhouetteShare(const Eigen::Vector3d& size, const Pose& T_world_box, const Pose& T_world_camera,
                                         const CameraIntrinsics& k) {
  const Pose T_cam_box = T_world_camera.inverse() * T_world_box;
  Polygon pixels;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner((i & 1 ? 0.5 : -0.5) * size.x(), (i & 2 ? 0.5 : -0.5) * size.y(),
                                 (i & 4 ? 0.5 : -0.5) * size.z());
    const Eigen::Vector3d p = T_cam_box * corner;
    if (!(p.z() >= kMinDepthM)) return std::nullopt;
    // Pixel centres are at integer coordinates: pixel u covers [u - 0.5, u + 0.5).
    pixels.push_back(k.Project(p) + Eigen::Vector2d(0.5, 0.5));
  }
  const Polygon clipped = ClipToRect(ConvexHull(pixels), k.width, k.height);
  return Area(clipped) / (double(k.width) * double(k.height));
}

Result<std::optional<OffAxisBox>> PlaceOffAxisBox(const Building& building, int floor, const Pose& T_world_camera,
                                                  const CameraIntrinsics& k, double pixel_share,
                                                  const OffAxisBoxParams& params, uint64_t seed) {
  PB_RETURN_IF_ERROR(params.Validate());
  if (!(pixel_share > 0.0 && pixel_share < 1.0)) {
    return InvalidInput("pixel_share: must be in (0, 1) (got " + params::FormatNumber(pixel_share) + ")");
  }
  if (floor < 0 || floor >= building.params.num_floors) {
    return InvalidInput("floor: " + std::to_string(floor) + " is not a storey of the building");
  }
  const double floor_z = building.FloorZ(floor);
  const std::vector<SolidOutline> solids = StoreySolids(building, floor);
  const Eigen::Vector3d eye = T_world_camera.translation();
  Eigen::Vector2d heading = T_world_camera.linear().col(2).head<2>();
  if (heading.norm() < 1e-6) return std::optional<OffAxisBox>();  // looking straight up or down
  heading.normalize();
  const Eigen::Vector2d left(-heading.y(), heading.x());
  Rng rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int attempt = 1; attempt <= params.max_attempts; ++attempt) {
    const double d = params.distance_min_m + unit(rng) * (params.distance_max_m - params.distance_min_m);
    const double lateral = (2 * unit(rng) - 1) * params.lateral_m;
    const double off = params.yaw_off_min_deg + unit(rng) * (params.yaw_off_max_deg - params.yaw_off_min_deg);
    const double yaw_off_deg = unit(rng) < 0.5 ? -off : off;
    // The building's axes: corridor walls along world x (building.h), so the room frame's yaw is 0.
    Candidate c{eye.head<2>() + d * heading + lateral * left, yaw_off_deg * kDegToRad, 0.0};
    if (building.RoomAt(floor, c.centre) < 0) continue;  // outside the building (seen through a window)
    const double largest = LargestFittingSide(c, solids, floor_z, eye, T_world_camera, k, params);
    if (largest <= 0.0) continue;
    auto share_at = [&](double side) {
      c.side_m = side;
      return *BoxSilhouetteShare(Eigen::Vector3d::Constant(side), BoxPose(c, floor_z), T_world_camera, k);
    };
    if (share_at(largest) < pixel_share - params.share_tolerance) continue;
    // The silhouette grows with the side (nested cubes have nested outlines): bisection.
    double lo = params.min_side_m, hi = largest;
    if (share_at(lo) > pixel_share + params.share_tolerance) continue;  // even the smallest box covers more
    double side = hi, share = share_at(hi);
    for (int i = 0; i < 60 && std::abs(share - pixel_share) > params.share_tolerance; ++i) {
      side = (lo + hi) / 2;
      share = share_at(side);
      (share < pixel_share ? lo : hi) = side;
    }
    c.side_m = side;
    OffAxisBox box;
    box.T_world_box = BoxPose(c, floor_z);
    box.side_m = side;
    box.yaw_off_deg = yaw_off_deg;
    box.distance_m = d;
    box.silhouette_share = share;
    box.attempts = attempt;
    return std::optional<OffAxisBox>(box);
  }
  return std::optional<OffAxisBox>();
}

Mesh OffAxisBoxMesh(const OffAxisBox& box) {
  Mesh m = procedural::MakeBox(box.side_m, box.side_m, box.side_m);
  procedural::SetUniformColor(m, Eigen::Vector3f(0.62f, 0.47f, 0.30f));  // cardboard
  return m;
}

}  // namespace perceptbench::worlds
