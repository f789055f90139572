#include "renderers/views/view_sampling.h"

#include <algorithm>
#include <cmath>

#include "datasets/procedural/primitives.h"

namespace perceptbench {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr int kMaxSubdivisionLevel = 6;  // 40962 vertices / 81920 faces
constexpr int kMaxViews = 1000000;

struct KindName {
  ViewKind kind;
  const char* name;
};
constexpr KindName kKindNames[] = {{ViewKind::kIcosahedronVertices, "icosahedron_vertices"},
                                   {ViewKind::kIcosahedronFaces, "icosahedron_faces"},
                                   {ViewKind::kYawRing, "yaw_ring"},
                                   {ViewKind::kTurntable, "turntable"},
                                   {ViewKind::kRobotHead, "robot_head"},
                                   {ViewKind::kHemisphere, "hemisphere"}};

// Camera at `eye` (object frame) looking at the origin, object +z up (+y when looking nearly vertically).
Pose LookAtOrigin(const Eigen::Vector3d& eye) {
  const Eigen::Vector3d dir = -eye.normalized();
  const Eigen::Vector3d up = std::abs(dir.z()) > 0.999 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
  return LookAt(eye, Eigen::Vector3d::Zero(), up);
}

int TurntableCount(double step_deg) {
  // Views at k * step for k * step < 360 (tolerating rounding, so 15 degrees gives 24).
  return static_cast<int>(std::ceil(360.0 / step_deg - 1e-9));
}

std::vector<Pose> Ring(double radius, double elevation_deg, int count, double step_deg, double yaw0_deg) {
  std::vector<Pose> poses;
  const double el = elevation_deg * kDegToRad;
  for (int i = 0; i < count; ++i) {
    const double yaw = (yaw0_deg + i * step_deg) * kDegToRad;
    const Eigen::Vector3d eye(radius * std::cos(el) * std::cos(yaw), radius * std::cos(el) * std::sin(yaw),
                              radius * std::sin(el));
    poses.push_back(LookAtOrigin(eye));
  }
  return poses;
}

// Fibonacci spiral on the spherical cap above `min_elevation_deg`: view i at height sin(elevation) =
// s0 + (1 - s0) (i + 1/2) / count (equal cap area per view) and azimuth yaw0 + i times the golden angle.
std::vector<Pose> Hemisphere(double radius, double min_elevation_deg, int count, double yaw0_deg) {
  const double s0 = std::sin(min_elevation_deg * kDegToRad);
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  std::vector<Pose> poses;
  for (int i = 0; i < count; ++i) {
    const double z = s0 + (1.0 - s0) * (i + 0.5) / count;
    const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double yaw = yaw0_deg * kDegToRad + i * golden;
    poses.push_back(LookAtOrigin(radius * Eigen::Vector3d(rho * std::cos(yaw), rho * std::sin(yaw), z)));
  }
  return poses;
}

double Lerp(double lo, double hi, int i, int steps) { return steps <= 1 ? lo : lo + (hi - lo) * i / (steps - 1); }

}  // namespace

std::string ToString(ViewKind kind) {
  for (const auto& kn : kKindNames) {
    if (kn.kind == kind) return kn.name;
  }
  PB_CHECK(false) << "unknown ViewKind " << static_cast<int>(kind);
  return "";
}

Result<ViewKind> ParseViewKind(const std::string& name) {
  std::string valid;
  for (const auto& kn : kKindNames) {
    if (name == kn.name) return kn.kind;
    valid += std::string(valid.empty() ? "" : ", ") + kn.name;
  }
  return InvalidInput("unknown view kind '" + name + "' (valid: " + valid + ")");
}

Status ViewSamplingParams::Validate() const {
  auto bad = [](const std::string& field, const std::string& why) {
    return InvalidInput("ViewSamplingParams." + field + ": " + why);
  };
  switch (kind) {
    case ViewKind::kIcosahedronVertices:
    case ViewKind::kIcosahedronFaces:
      if (subdivision_level < 0 || subdivision_level > kMaxSubdivisionLevel) {
        return bad("subdivision_level", std::to_string(subdivision_level) + " outside [0, " +
                                            std::to_string(kMaxSubdivisionLevel) + "]");
      }
      break;
    case ViewKind::kYawRing:
    case ViewKind::kTurntable:
      if (!(std::abs(elevation_deg) < 90.0)) return bad("elevation_deg", "must be in (-90, 90)");
      if (kind == ViewKind::kYawRing && (count < 1 || count > kMaxViews)) {
        return bad("count", std::to_string(count) + " outside [1, " + std::to_string(kMaxViews) + "]");
      }
      if (kind == ViewKind::kTurntable && !(step_deg > 0.0 && step_deg <= 360.0 && 360.0 / step_deg <= kMaxViews)) {
        return bad("step_deg", "must be in (0, 360] with at most " + std::to_string(kMaxViews) + " views");
      }
      break;
    case ViewKind::kHemisphere:
      if (!(min_elevation_deg >= 0.0 && min_elevation_deg < 90.0)) return bad("min_elevation_deg", "must be in [0, 90)");
      if (count < 1 || count > kMaxViews) {
        return bad("count", std::to_string(count) + " outside [1, " + std::to_string(kMaxViews) + "]");
      }
      break;
    case ViewKind::kRobotHead:
      if (!std::isfinite(table_height_m)) return bad("table_height_m", "not finite");
      if (!(head_height_min_m > table_height_m && head_height_max_m >= head_height_min_m &&
            std::isfinite(head_height_max_m))) {
        return bad("head_height_min_m/head_height_max_m", "need table_height_m < min <= max");
      }
      if (!(tilt_min_deg > 0.0 && tilt_max_deg >= tilt_min_deg && tilt_max_deg <= 90.0)) {
        return bad("tilt_min_deg/tilt_max_deg", "need 0 < min <= max <= 90");
      }
      if (head_height_steps < 1) return bad("head_height_steps", "must be >= 1");
      if (tilt_steps < 1) return bad("tilt_steps", "must be >= 1");
      if (count < 1) return bad("count", "must be >= 1");
      if (double(head_height_steps) * tilt_steps * count > kMaxViews) {
        return bad("count", "head_height_steps * tilt_steps * count exceeds " + std::to_string(kMaxViews));
      }
      break;
  }
  if (kind != ViewKind::kRobotHead && !(radius_m > 0.0 && std::isfinite(radius_m))) {
    return bad("radius_m", "must be finite and > 0");
  }
  if (!std::isfinite(yaw_offset_deg)) return bad("yaw_offset_deg", "not finite");
  return Status::Ok();
}

int ViewCount(const ViewSamplingParams& p) {
  const int four_l = 1 << (2 * p.subdivision_level);
  switch (p.kind) {
    case ViewKind::kIcosahedronVertices: return 10 * four_l + 2;
    case ViewKind::kIcosahedronFaces: return 20 * four_l;
    case ViewKind::kYawRing: return p.count;
    case ViewKind::kTurntable: return TurntableCount(p.step_deg);
    case ViewKind::kRobotHead: return p.head_height_steps * p.tilt_steps * p.count;
    case ViewKind::kHemisphere: return p.count;
  }
  return 0;
}

Result<std::vector<Pose>> SampleViews(const ViewSamplingParams& p) {
  PB_RETURN_IF_ERROR(p.Validate());
  std::vector<Pose> poses;
  switch (p.kind) {
    case ViewKind::kIcosahedronVertices:
    case ViewKind::kIcosahedronFaces: {
      // Midpoint subdivision with re-projection onto the unit sphere (datasets/procedural). PCL uses
      // VTK's Loop subdivision, whose directions differ slightly; the counts are the same.
      const Mesh sphere = procedural::MakeIcosphere(1.0, p.subdivision_level);
      if (p.kind == ViewKind::kIcosahedronVertices) {
        for (const auto& v : sphere.vertices) poses.push_back(LookAtOrigin(v.cast<double>().normalized() * p.radius_m));
      } else {
        for (const auto& t : sphere.triangles) {
          const Eigen::Vector3d c =
              (sphere.vertices[t[0]] + sphere.vertices[t[1]] + sphere.vertices[t[2]]).cast<double>() / 3.0;
          poses.push_back(LookAtOrigin(c.normalized() * p.radius_m));
        }
      }
      break;
    }
    case ViewKind::kYawRing:
      poses = Ring(p.radius_m, p.elevation_deg, p.count, 360.0 / p.count, p.yaw_offset_deg);
      break;
    case ViewKind::kTurntable:
      poses = Ring(p.radius_m, p.elevation_deg, TurntableCount(p.step_deg), p.step_deg, p.yaw_offset_deg);
      break;
    case ViewKind::kHemisphere:
      poses = Hemisphere(p.radius_m, p.min_elevation_deg, p.count, p.yaw_offset_deg);
      break;
    case ViewKind::kRobotHead:
      for (int h = 0; h < p.head_height_steps; ++h) {
        // Height of the camera above the table point (the object origin).
        const double dz = Lerp(p.head_height_min_m, p.head_height_max_m, h, p.head_height_steps) - p.table_height_m;
        for (int t = 0; t < p.tilt_steps; ++t) {
          const double tilt = Lerp(p.tilt_min_deg, p.tilt_max_deg, t, p.tilt_steps) * kDegToRad;
          const double range = dz / std::sin(tilt);  // camera centre to the table point
          const double elevation_deg = tilt / kDegToRad;
          if (tilt >= 89.9 * kDegToRad) {  // straight down: yaw only spins the image
            for (int y = 0; y < p.count; ++y) {
              const double yaw = (p.yaw_offset_deg + y * 360.0 / p.count) * kDegToRad;
              poses.push_back(LookAt(Eigen::Vector3d(0, 0, range), Eigen::Vector3d::Zero(),
                                     Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0)));
            }
            continue;
          }
          const auto ring = Ring(range, elevation_deg, p.count, 360.0 / p.count, p.yaw_offset_deg);
          poses.insert(poses.end(), ring.begin(), ring.end());
        }
      }
      break;
  }
  return poses;
}

}  // namespace perceptbench
