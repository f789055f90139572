#include "datasets/raycast/ray_caster.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>

#include "datasets/procedural/primitives.h"

namespace perceptbench {
namespace {

using procedural::MakeBox;
using procedural::MakeIcosphere;
using procedural::MakePlane;

Pose Translation(double x, double y, double z) {
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

RayCaster BuildOrDie(const std::vector<std::pair<const Mesh*, Pose>>& items, std::vector<uint16_t> ids = {}) {
  if (ids.empty()) {
    for (size_t i = 0; i < items.size(); ++i) ids.push_back(static_cast<uint16_t>(i + 1));
  }
  auto rc = RayCaster::Build(items, ids);
  EXPECT_TRUE(rc.ok()) << rc.status().message();
  return std::move(rc).value();
}

// Brute-force reference: the closest hit over every triangle (no hierarchy).
std::optional<double> BruteForce(const std::vector<std::pair<const Mesh*, Pose>>& items, const Eigen::Vector3d& o,
                                 const Eigen::Vector3d& dir) {
  const Eigen::Vector3d d = dir.normalized();
  std::optional<double> best;
  for (const auto& [mesh, T] : items) {
    for (const auto& t : mesh->triangles) {
      const Eigen::Vector3d a = T * mesh->vertices[t[0]].cast<double>();
      const Eigen::Vector3d e1 = T * mesh->vertices[t[1]].cast<double>() - a;
      const Eigen::Vector3d e2 = T * mesh->vertices[t[2]].cast<double>() - a;
      Eigen::Matrix3d M;
      M << -d, e1, e2;
      if (std::abs(M.determinant()) < 1e-15) continue;
      const Eigen::Vector3d x = M.partialPivLu().solve(o - a);  // (t, u, v)
      if (x[0] > 0 && x[1] >= 0 && x[2] >= 0 && x[1] + x[2] <= 1 && (!best || x[0] < *best)) best = x[0];
    }
  }
  return best;
}

TEST(RayCasterTest, EmptySceneMisses) {
  const RayCaster rc = BuildOrDie({});
  EXPECT_EQ(rc.num_triangles(), 0u);
  EXPECT_FALSE(rc.Cast({0, 0, 0}, {0, 0, 1}).has_value());
  EXPECT_FALSE(rc.Occluded({0, 0, 0}, {0, 0, 1}, 10.0));
}

TEST(RayCasterTest, RejectsBadInput) {
  const Mesh box = MakeBox(1, 1, 1);
  EXPECT_FALSE(RayCaster::Build({{&box, Pose::Identity()}}, {}).ok());
  EXPECT_FALSE(RayCaster::Build({{nullptr, Pose::Identity()}}, {1}).ok());
  Mesh broken = box;
  broken.triangles.push_back({0, 1, 999});
  const auto r = RayCaster::Build({{&broken, Pose::Identity()}}, {1});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("item 0"), std::string::npos) << r.status().message();
  Pose nan_pose = Pose::Identity();
  nan_pose.translation().x() = std::nan("");
  EXPECT_FALSE(RayCaster::Build({{&box, nan_pose}}, {1}).ok());
}

TEST(RayCasterTest, FrontoParallelPlaneDepthIsExact) {
  const Mesh plane = MakePlane(20, 20);  // z = 0, normal +z
  // Camera at z = 1.0 above... place the plane 1 m in front of an identity camera (camera looks +z).
  const RayCaster rc = BuildOrDie({{&plane, Translation(0, 0, 1.0)}});
  const CameraIntrinsics K = CameraIntrinsics::KinectV1();
  const DepthImage depth = RayCastDepth(rc, K, Pose::Identity());
  double max_err = 0;
  for (float z : depth.data) max_err = std::max(max_err, std::abs(z - 1.0));
  EXPECT_LT(max_err, 1e-6);  // float storage of 1.0 m
}

TEST(RayCasterTest, TiltedPlaneMatchesAnalyticDepth) {
  const Mesh plane = MakePlane(20, 20);
  Pose T = Translation(0.1, -0.05, 1.5);
  T.rotate(Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 2, 0).normalized()));
  const RayCaster rc = BuildOrDie({{&plane, T}});
  const CameraIntrinsics K = CameraIntrinsics::KinectV1(160, 120);
  const DepthImage depth = RayCastDepth(rc, K, Pose::Identity());
  const Eigen::Vector3d n = T.linear().col(2);
  const double d = n.dot(T.translation());
  for (int v = 0; v < K.height; v += 7) {
    for (int u = 0; u < K.width; u += 5) {
      const Eigen::Vector3d r((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
      const double z = d / n.dot(r);  // ray p = z * r hits n . p = d
      ASSERT_GT(z, 0);
      EXPECT_NEAR(depth.at(u, v), z, 1e-6 * z) << u << "," << v;
    }
  }
}

TEST(RayCasterTest, SphereDistanceWithinTessellationError) {
  const double r = 0.2;
  const Mesh sphere = MakeIcosphere(r, 5);  // edge ~1.1 deg: chord sag ~1e-5 m
  const Eigen::Vector3d c(0.05, -0.02, 1.0);
  const RayCaster rc = BuildOrDie({{&sphere, Translation(c.x(), c.y(), c.z())}});
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> off(-0.15, 0.15);
  int hits = 0;
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d target = c + Eigen::Vector3d(off(rng), off(rng), 0);
    const Eigen::Vector3d d = target.normalized();
    // Analytic: |t d - c|^2 = r^2, nearest root.
    const double b = d.dot(c);
    const double disc = b * b - (c.squaredNorm() - r * r);
    if (disc < 0.02 * r * r) continue;  // skip near-grazing rays (tessellation error grows there)
    const double t = b - std::sqrt(disc);
    const auto hit = rc.Cast(Eigen::Vector3d::Zero(), d);
    ASSERT_TRUE(hit.has_value());
    // Facets lie inside the sphere by at most the chord sag r (1 - cos(1.2 deg)) = 4.4e-5 m; along
    // the ray that is sag / cos(incidence).
    const double sag = 6e-5, cos_inc = std::sqrt(disc) / r;
    EXPECT_NEAR(hit->t_m, t, sag / cos_inc + 1e-9);
    EXPECT_LE((hit->point - c).norm(), r + 1e-7);
    EXPECT_GE((hit->point - c).norm(), r - sag);
    // Geometric normal of a facet: within ~1 degree of the radial direction.
    EXPECT_GT(hit->normal.dot((hit->point - c).normalized()), std::cos(0.03));
    ++hits;
  }
  EXPECT_GT(hits, 300);
}

TEST(RayCasterTest, BoxHitsMatchSlabIntersection) {
  const Eigen::Vector3d size(0.3, 0.2, 0.1);
  const Mesh box = MakeBox(size.x(), size.y(), size.z());
  Pose T = Translation(0.2, 0.1, 2.0);
  T.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, 1, 0.2).normalized()));
  const RayCaster rc = BuildOrDie({{&box, T}}, {42});
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(-1, 1);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d o(unit(rng), unit(rng), unit(rng) * 0.5);
    const Eigen::Vector3d target = T * Eigen::Vector3d(unit(rng) * 0.2, unit(rng) * 0.15, unit(rng) * 0.1);
    const Eigen::Vector3d d = (target - o).normalized();
    // Slab test in the box frame.
    const Eigen::Vector3d ol = T.inverse() * o, dl = T.linear().transpose() * d;
    double t0 = -1e9, t1 = 1e9;
    int axis = -1;
    for (int a = 0; a < 3; ++a) {
      double ta = (-size[a] / 2 - ol[a]) / dl[a], tb = (size[a] / 2 - ol[a]) / dl[a];
      if (ta > tb) std::swap(ta, tb);
      if (ta > t0) {
        t0 = ta;
        axis = a;
      }
      t1 = std::min(t1, tb);
    }
    const auto hit = rc.Cast(o, d * 3.0);  // non-unit direction: t is still metres
    if (t0 > t1 || t1 < 0) {
      EXPECT_FALSE(hit.has_value());
      continue;
    }
    ASSERT_TRUE(hit.has_value());
    ++hits;
    EXPECT_NEAR(hit->t_m, t0, 1e-6);  // float vertices: ~1e-8 relative
    EXPECT_EQ(hit->instance_id, 42);
    EXPECT_EQ(hit->item_index, 0);
    EXPECT_GE(hit->triangle_index, 0);
    EXPECT_LT(hit->triangle_index, 12);
    Eigen::Vector3d n_local = Eigen::Vector3d::Zero();
    n_local[axis] = ol[axis] < 0 ? -1 : 1;  // outward normal of the entry face
    EXPECT_LT((hit->normal - T.linear() * n_local).norm(), 1e-6);
  }
  EXPECT_GT(hits, 1000);
}

TEST(RayCasterTest, TMinAndTMaxAreHonoured) {
  const Mesh box = MakeBox(1, 1, 1);
  const RayCaster rc = BuildOrDie({{&box, Translation(0, 0, 3)}});
  const Eigen::Vector3d o = Eigen::Vector3d::Zero(), d = Eigen::Vector3d::UnitZ();
  ASSERT_TRUE(rc.Cast(o, d).has_value());
  EXPECT_NEAR(rc.Cast(o, d)->t_m, 2.5, 1e-12);
  EXPECT_FALSE(rc.Cast(o, d, 2.4).has_value());
  EXPECT_NEAR(rc.Cast(o, d, 10.0, 2.6)->t_m, 3.5, 1e-12);  // the exit face
  EXPECT_TRUE(rc.Occluded(o, d, 2.6));
  EXPECT_FALSE(rc.Occluded(o, d, 2.4));
  EXPECT_FALSE(rc.Occluded(o, -d, 100.0));
}

TEST(RayCasterTest, ClosestOfSeveralItemsAndAgreesWithBruteForce) {
  const Mesh sphere = MakeIcosphere(0.15, 2);
  const Mesh box = MakeBox(0.2, 0.3, 0.25);
  const Mesh plane = MakePlane(3, 3);
  Pose Tb = Translation(0.3, 0.0, 1.2);
  Tb.rotate(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()));
  std::vector<std::pair<const Mesh*, Pose>> items = {
      {&sphere, Translation(0, 0, 1)}, {&box, Tb}, {&sphere, Translation(-0.2, 0.1, 1.4)}, {&plane, Translation(0, 0, 2)}};
  const RayCaster rc = BuildOrDie(items, {5, 6, 7, 8});
  EXPECT_EQ(rc.num_items(), 4u);
  // Straight at sphere 0: instance 5 at distance 0.85 (to the tessellated surface, within sag).
  const auto h = rc.Cast({0, 0, 0}, {0, 0, 1});
  ASSERT_TRUE(h.has_value());
  EXPECT_EQ(h->instance_id, 5);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-0.8, 0.8);
  int mismatches = 0, hits = 0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d d(unit(rng), unit(rng), 1.0);
    const auto ref = BruteForce(items, Eigen::Vector3d::Zero(), d);
    const auto got = rc.Cast(Eigen::Vector3d::Zero(), d);
    if (ref.has_value() != got.has_value() || (ref && std::abs(*ref - got->t_m) > 1e-9)) ++mismatches;
    hits += got.has_value();
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(hits, 1000);
}

TEST(RayCasterTest, ConcurrentCastsAgreeWithSerial) {
  const Mesh sphere = MakeIcosphere(0.3, 4);
  const RayCaster rc = BuildOrDie({{&sphere, Translation(0, 0, 1.5)}});
  const CameraIntrinsics K = CameraIntrinsics::KinectV1(80, 60);
  std::vector<double> serial;
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const auto h = rc.Cast({0, 0, 0}, K.Unproject(u, v, 1.0));
      serial.push_back(h ? h->t_m : -1.0);
    }
  std::vector<std::vector<double>> results(4);
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k) {
    threads.emplace_back([&, k] {
      for (int v = 0; v < K.height; ++v)
        for (int u = 0; u < K.width; ++u) {
          const auto h = rc.Cast({0, 0, 0}, K.Unproject(u, v, 1.0));
          results[k].push_back(h ? h->t_m : -1.0);
        }
    });
  }
  for (auto& t : threads) t.join();
  for (const auto& r : results) EXPECT_EQ(r, serial);
}

TEST(RayCasterTest, ViewClipsAtNearPlaneAndFillsMaskAndNormals) {
  const Mesh small = MakeBox(0.2, 0.2, 0.2);
  const Mesh wall = MakePlane(10, 10);
  const RayCaster rc = BuildOrDie({{&small, Translation(0, 0, 0.5)}, {&wall, Translation(0, 0, 2.0)}}, {3, 9});
  const CameraIntrinsics K = CameraIntrinsics::KinectV1(64, 48);
  RayCastOptions opt;
  opt.normals = true;
  RenderedView view = RayCastView(rc, K, Pose::Identity(), opt);
  const int uc = 32, vc = 24;
  EXPECT_NEAR(view.depth.at(uc, vc), 0.4, 1e-6);
  EXPECT_EQ(view.mask.at(uc, vc), 3);
  EXPECT_NEAR(view.normals.at(uc, vc, 2), -1.0, 1e-6);  // facing the camera
  EXPECT_EQ(view.mask.at(0, 0), 9);
  EXPECT_NEAR(view.depth.at(0, 0), 2.0, 1e-6);
  EXPECT_NEAR(view.normals.at(0, 0, 2), -1.0, 1e-6);  // wall's +z normal flipped towards the camera
  opt.z_near_m = 0.45;  // cuts into the box's front face: the box's back face at 0.6 is seen
  view = RayCastView(rc, K, Pose::Identity(), opt);
  EXPECT_NEAR(view.depth.at(uc, vc), 0.6, 1e-6);
  opt.z_near_m = 0.0;
  opt.z_far_m = 1.0;  // the wall is beyond the far plane
  view = RayCastView(rc, K, Pose::Identity(), opt);
  EXPECT_EQ(view.depth.at(0, 0), 0.0f);
  EXPECT_EQ(view.mask.at(0, 0), 0);
}

}  // namespace
}  // namespace perceptbench
