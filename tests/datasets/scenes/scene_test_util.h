// Test models and geometric checks shared by the scene tests.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "datasets/mesh.h"
#include "datasets/procedural/primitives.h"
#include "datasets/raycast/ray_caster.h"
#include "datasets/scene.h"
#include "datasets/scenes/ground_truth.h"

namespace perceptbench::testing {

inline CadModel ModelFromMesh(const std::string& id, Mesh mesh, Eigen::Vector3f com = Eigen::Vector3f::Zero()) {
  CadModel m;
  m.id = id;
  m.category = id;
  m.mesh = std::make_shared<Mesh>(std::move(mesh));
  m.center_of_mass = com;
  return m;
}

// A small household-like set built from primitives (centred, so the centre of mass is the origin).
inline std::vector<CadModel> PrimitiveModels() {
  return {ModelFromMesh("tall_box", procedural::MakeBox(0.06, 0.08, 0.18)),
          ModelFromMesh("can", procedural::MakeCylinder(0.035, 0.12, 32)),
          ModelFromMesh("ball", procedural::MakeIcosphere(0.04, 2)),
          ModelFromMesh("flat_box", procedural::MakeBox(0.15, 0.10, 0.04))};
}

inline double Cross2(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Andrew's monotone chain; counter-clockwise hull without collinear points.
inline std::vector<Eigen::Vector2d> ConvexHull2(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && Cross2(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && Cross2(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// Signed distance of q inside a counter-clockwise convex polygon (> 0 inside).
inline double InsideMargin(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& q) {
  double m = 1e300;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d a = hull[i], b = hull[(i + 1) % hull.size()];
    m = std::min(m, Cross2(a, b, q) / (b - a).norm());
  }
  return m;
}

inline std::vector<Eigen::Vector3d> WorldVertices(const CadModel& m, const Pose& T) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& v : m.mesh->vertices) out.push_back(T * v.cast<double>());
  return out;
}

// Point-in-closed-mesh by ray parity (an odd number of crossings along a generic direction).
inline bool InsideMesh(const RayCaster& rc, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = Eigen::Vector3d(0.123, 0.345, 0.93).normalized();
  int crossings = 0;
  double t = 0.0;
  while (auto hit = rc.Cast(p, d, std::numeric_limits<double>::infinity(), t)) {
    ++crossings;
    t = hit->t_m + 1e-9;
  }
  return crossings % 2 == 1;
}

// Checks that objects rest on the support plane z = support_z and do not interpenetrate.
inline void ExpectPhysicallyPlausible(const Scene& scene, const std::vector<CadModel>& models, double support_z) {
  std::vector<RayCaster> casters;
  for (const auto& o : scene.objects) {
    const CadModel* m = FindModel(models, o.model_id);
    ASSERT_NE(m, nullptr);
    casters.push_back(RayCaster::Build({{m->mesh.get(), o.T_world_obj}}, {o.instance_id}).value());
  }
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const auto& o = scene.objects[i];
    const CadModel* m = FindModel(models, o.model_id);
    const auto verts = WorldVertices(*m, o.T_world_obj);
    double min_z = 1e9;
    for (const auto& v : verts) min_z = std::min(min_z, v.z());
    EXPECT_NEAR(min_z, support_z, 1e-3) << o.model_id;
    // The centre of mass is above the support polygon (convex hull of the contact points).
    const Eigen::Vector3d com = o.T_world_obj * m->center_of_mass.cast<double>();
    EXPECT_GT(com.z(), support_z);
    std::vector<Eigen::Vector2d> contact;
    for (const auto& v : verts) {
      if (v.z() < support_z + 1e-3) contact.push_back(v.head<2>());
    }
    const auto hull = ConvexHull2(contact);
    ASSERT_GE(hull.size(), 3u) << o.model_id << " rests on fewer than 3 contact points";
    EXPECT_GT(InsideMargin(hull, com.head<2>()), 0.0) << o.model_id;
    // No vertex of object i inside object j.
    for (size_t j = 0; j < scene.objects.size(); ++j) {
      if (j == i) continue;
      for (const auto& v : verts) {
        ASSERT_FALSE(InsideMesh(casters[j], v)) << o.model_id << " penetrates " << scene.objects[j].model_id;
      }
      ASSERT_FALSE(casters[j].bounds().intersection(casters[i].bounds()).volume() > 1e-12 &&
                   InsideMesh(casters[j], casters[i].bounds().center()))
          << "centre of " << o.model_id << " inside " << scene.objects[j].model_id;
    }
  }
}

}  // namespace perceptbench::testing
