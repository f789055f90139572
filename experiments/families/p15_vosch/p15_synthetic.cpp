#include "experiments/families/p15_vosch/p15_synthetic.h"

#include <algorithm>
#include <cmath>

#include "datasets/core/rng.h"

namespace perceptbench::experiments::p15 {
namespace {

// Stand-in sizes (metres). Not from the paper (it gives none): typical household sizes, each several
// 1 cm voxels across (paper Sec. VI-A voxel size).
constexpr double kCylinderRadius = 0.035, kCylinderHeight = 0.12;  // a can
constexpr double kCubeSide = 0.08;                                 // cube and die
constexpr double kDieEdgeRadius = 0.01;                            // die: rounded edges/corners
constexpr double kConeRadius = 0.05, kConeHeight = 0.12;
constexpr double kPlaneSide = 0.20;                                // a single-sided square sheet
constexpr double kSphereRadius = 0.05;
constexpr double kTorusMajor = 0.06, kTorusMinor = 0.02;

class Sampler {
 public:
  explicit Sampler(uint64_t seed) : rng_(seed) {}
  double U() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }  // [0, 1), bit-exact
  double U(double lo, double hi) { return lo + (hi - lo) * U(); }
  double Normal() {  // Box-Muller, bit-exact given the engine
    const double u1 = std::max(U(), 1e-300), u2 = U();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
  Eigen::Vector3d Direction() {
    Eigen::Vector3d d(Normal(), Normal(), Normal());
    const double n = d.norm();
    return n > 1e-12 ? Eigen::Vector3d(d / n) : Eigen::Vector3d::UnitZ();
  }
  // Index drawn with probability proportional to `weights`.
  size_t Pick(const std::vector<double>& weights) {
    double total = 0;
    for (double w : weights) total += w;
    double x = U() * total;
    for (size_t i = 0; i < weights.size(); ++i) {
      if (x < weights[i]) return i;
      x -= weights[i];
    }
    return weights.size() - 1;
  }

 private:
  Rng rng_;
};

Eigen::Vector3d Cylinder(Sampler& s) {
  const double r = kCylinderRadius, h = kCylinderHeight;
  const size_t part = s.Pick({2 * M_PI * r * h, M_PI * r * r, M_PI * r * r});
  const double a = s.U(0, 2 * M_PI);
  if (part == 0) return {r * std::cos(a), r * std::sin(a), s.U(-h / 2, h / 2)};
  const double rr = r * std::sqrt(s.U());
  return {rr * std::cos(a), rr * std::sin(a), part == 1 ? h / 2 : -h / 2};
}

Eigen::Vector3d Cube(Sampler& s) {
  const double a = kCubeSide / 2;
  const int face = static_cast<int>(std::min(5.0, std::floor(s.U() * 6)));
  Eigen::Vector3d p(s.U(-a, a), s.U(-a, a), s.U(-a, a));
  p[face / 2] = face % 2 ? a : -a;
  return p;
}

// Rounded cube: the Minkowski sum of an inner cube (half side a) and a sphere of radius rho, sampled
// by area over its 6 faces, 12 quarter-cylinder edges and 8 sphere-octant corners.
Eigen::Vector3d Die(Sampler& s) {
  const double rho = kDieEdgeRadius, a = kCubeSide / 2 - rho, side = 2 * a;
  const size_t part = s.Pick({6 * side * side, 12 * (M_PI * rho / 2) * side, 8 * (M_PI * rho * rho / 2)});
  auto sign = [&]() { return s.U() < 0.5 ? -1.0 : 1.0; };
  Eigen::Vector3d p;
  if (part == 0) {
    const int face = static_cast<int>(std::min(5.0, std::floor(s.U() * 6)));
    p = Eigen::Vector3d(s.U(-a, a), s.U(-a, a), s.U(-a, a));
    p[face / 2] = (face % 2 ? 1 : -1) * (a + rho);
  } else if (part == 1) {
    const int k = static_cast<int>(std::min(2.0, std::floor(s.U() * 3)));
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const double t = s.U(0, M_PI / 2);
    p[k] = s.U(-a, a);
    p[i] = sign() * (a + rho * std::cos(t));
    p[j] = sign() * (a + rho * std::sin(t));
  } else {
    const Eigen::Vector3d d = s.Direction().cwiseAbs();
    for (int k = 0; k < 3; ++k) p[k] = sign() * (a + rho * d[k]);
  }
  return p;
}

// Cone with its apex up; the bounding-box centre at the origin (z in [-h/2, h/2]).
Eigen::Vector3d Cone(Sampler& s) {
  const double r = kConeRadius, h = kConeHeight, slant = std::hypot(r, h);
  const size_t part = s.Pick({M_PI * r * slant, M_PI * r * r});
  const double a = s.U(0, 2 * M_PI);
  if (part == 0) {
    const double t = std::sqrt(s.U());  // fraction of the way from the apex (area grows with t^2)
    return {r * t * std::cos(a), r * t * std::sin(a), h / 2 - h * t};
  }
  const double rr = r * std::sqrt(s.U());
  return {rr * std::cos(a), rr * std::sin(a), -h / 2};
}

Eigen::Vector3d Plane(Sampler& s) {
  const double a = kPlaneSide / 2;
  return {s.U(-a, a), s.U(-a, a), 0.0};
}

Eigen::Vector3d Sphere(Sampler& s) { return kSphereRadius * s.Direction(); }

// Torus about z: area density proportional to (R + r cos phi); rejection sampling on phi.
Eigen::Vector3d Torus(Sampler& s) {
  const double R = kTorusMajor, r = kTorusMinor;
  double phi;
  do {
    phi = s.U(0, 2 * M_PI);
  } while (s.U() * (R + r) > R + r * std::cos(phi));
  const double theta = s.U(0, 2 * M_PI);
  const double rho = R + r * std::cos(phi);
  return {rho * std::cos(theta), rho * std::sin(theta), r * std::sin(phi)};
}

}  // namespace

std::vector<std::string> SyntheticShapes() { return {"cylinder", "cube", "cone", "plane", "sphere", "torus", "die"}; }

std::vector<SyntheticColour> SyntheticColours() {
  return {{"red", {{220, 40, 40}}},   {"orange", {{240, 130, 30}}}, {"yellow", {{230, 210, 40}}},
          {"green", {{40, 170, 60}}}, {"cyan", {{40, 190, 210}}},   {"blue", {{40, 70, 220}}},
          {"purple", {{150, 50, 180}}}};
}

Result<std::vector<Eigen::Vector3f>> SampleShapeSurface(const std::string& shape, int n, uint64_t seed) {
  if (n < 1) return InvalidInput("SampleShapeSurface: n must be >= 1, got " + std::to_string(n));
  Eigen::Vector3d (*fn)(Sampler&) = nullptr;
  if (shape == "cylinder") fn = Cylinder;
  if (shape == "cube") fn = Cube;
  if (shape == "cone") fn = Cone;
  if (shape == "plane") fn = Plane;
  if (shape == "sphere") fn = Sphere;
  if (shape == "torus") fn = Torus;
  if (shape == "die") fn = Die;
  if (!fn) {
    std::string valid;
    for (const auto& s : SyntheticShapes()) valid += (valid.empty() ? "" : ", ") + s;
    return InvalidInput("unknown synthetic shape '" + shape + "' (valid: " + valid + ")");
  }
  Sampler sampler(seed);
  std::vector<Eigen::Vector3f> points;
  points.reserve(n);
  for (int i = 0; i < n; ++i) points.push_back(fn(sampler).cast<float>());
  return points;
}

pcl::PointCloud<pcl::PointXYZRGB>::Ptr ColouredCloud(const std::vector<Eigen::Vector3f>& points,
                                                     const std::array<uint8_t, 3>& rgb, float z_offset_m) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGB>>();
  cloud->reserve(points.size());
  for (const auto& p : points) {
    pcl::PointXYZRGB q;
    q.x = p.x();
    q.y = p.y();
    q.z = p.z() + z_offset_m;
    q.r = rgb[0];
    q.g = rgb[1];
    q.b = rgb[2];
    cloud->push_back(q);
  }
  cloud->width = cloud->size();
  cloud->height = 1;
  cloud->is_dense = true;
  return cloud;
}

Eigen::Matrix3f UniformRotation(uint64_t seed) {
  Sampler s(seed);
  // Shoemake 1992, "Uniform random rotations" (Graphics Gems III).
  const double u1 = s.U(), u2 = s.U(), u3 = s.U();
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  Eigen::Quaterniond q(b * std::cos(2 * M_PI * u3), a * std::sin(2 * M_PI * u2), a * std::cos(2 * M_PI * u2),
                       b * std::sin(2 * M_PI * u3));
  return q.normalized().toRotationMatrix().cast<float>();
}

}  // namespace perceptbench::experiments::p15
