// Synthetic LIDAR-scale segments for the p03 tests (deterministic grids, metres, z up).
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <string>

#include "methods/api/sample.h"
#include "methods/p03_lidar_templates/segment.h"

namespace perceptbench::p03::testing {

/// A car-like segment: two visible sides and the roof of a 4 x 1.8 x 1.5 m box with a 1 m cabin on
/// top (asymmetric along x, so yaw is observable), ground at z = 0, `step` metres between points.
inline Cloud CarLike(double step = 0.1) {
  Cloud c;
  auto add = [&c](double x, double y, double z) { c.push_back(pcl::PointXYZ(float(x), float(y), float(z))); };
  for (double x = 0; x <= 4.0 + 1e-9; x += step)
    for (double z = 0.3; z <= 1.2 + 1e-9; z += step) add(x, 0.0, z);  // long side
  for (double y = step; y <= 1.8 + 1e-9; y += step)
    for (double z = 0.3; z <= 1.2 + 1e-9; z += step) add(0.0, y, z);  // front
  for (double x = 0.0; x <= 4.0 + 1e-9; x += step)
    for (double y = step; y <= 1.8 + 1e-9; y += step) add(x, y, 1.2);  // bonnet / roof
  for (double x = 1.5; x <= 3.2 + 1e-9; x += step)
    for (double z = 1.2 + step; z <= 1.6 + 1e-9; z += step) add(x, 0.2, z);  // cabin side
  c.width = c.size();
  c.height = 1;
  return c;
}

/// A vertical pole: half of a cylinder (radius r) of height h facing -y, ground at z = 0.
inline Cloud Pole(double r = 0.15, double h = 4.0, double step = 0.1) {
  Cloud c;
  for (double z = 0.0; z <= h + 1e-9; z += step)
    for (double a = M_PI; a <= 2 * M_PI + 1e-9; a += M_PI / 8)
      c.push_back(pcl::PointXYZ(float(r * std::cos(a)), float(r * std::sin(a)), float(z)));
  c.width = c.size();
  c.height = 1;
  return c;
}

/// A wall section: a 6 x 3 m vertical plane (x, z) with a 0.3 m recess band, ground at z = 0.
inline Cloud Wall(double step = 0.15) {
  Cloud c;
  for (double x = 0.0; x <= 6.0 + 1e-9; x += step)
    for (double z = 0.0; z <= 3.0 + 1e-9; z += step)
      c.push_back(pcl::PointXYZ(float(x), float(z > 1.0 && z < 1.6 ? 0.3 : 0.0), float(z)));
  c.width = c.size();
  c.height = 1;
  return c;
}

/// A ball-like tree canopy on a trunk: visible half-sphere of radius 1.5 m centred at z = 3.
inline Cloud Tree(double step_rad = M_PI / 18) {
  Cloud c;
  for (double el = -M_PI / 2; el <= M_PI / 2 + 1e-9; el += step_rad)
    for (double az = M_PI; az <= 2 * M_PI + 1e-9; az += step_rad)
      c.push_back(pcl::PointXYZ(float(1.5 * std::cos(el) * std::cos(az)), float(1.5 * std::cos(el) * std::sin(az)),
                                float(3.0 + 1.5 * std::sin(el))));
  for (double z = 0.0; z < 1.5; z += 0.1)
    for (double a = M_PI; a <= 2 * M_PI + 1e-9; a += M_PI / 6)
      c.push_back(pcl::PointXYZ(float(0.2 * std::cos(a)), float(0.2 * std::sin(a)), float(z)));
  c.width = c.size();
  c.height = 1;
  return c;
}

/// T * cloud.
inline Cloud Apply(const Cloud& cloud, const Eigen::Isometry3d& T) {
  Cloud out;
  for (const auto& p : cloud) {
    const Eigen::Vector3d q = T * Eigen::Vector3d(p.x, p.y, p.z);
    out.push_back(pcl::PointXYZ(float(q.x()), float(q.y()), float(q.z())));
  }
  out.width = out.size();
  out.height = 1;
  return out;
}

inline Eigen::Isometry3d YawOffset(double yaw_rad, const Eigen::Vector3d& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = t;
  return T;
}

/// A sample whose cloud is `world` seen from a sensor at T_world_sensor (the cloud is stored in the
/// sensor frame; T_world_sensor and ground_z_m are set when `with_pose`).
inline Sample SegmentSample(const std::string& id, const Cloud& world, const Eigen::Isometry3d& T_world_sensor,
                            bool with_pose = true, double ground_z_m = 0.0) {
  const Cloud sensor = Apply(world, T_world_sensor.inverse());
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGB>>();
  for (const auto& p : sensor) {
    pcl::PointXYZRGB q;
    q.x = p.x;
    q.y = p.y;
    q.z = p.z;
    cloud->push_back(q);
  }
  Sample s;
  s.id = id;
  s.cloud = cloud;
  if (with_pose) {
    s.T_world_sensor = T_world_sensor;
    s.ground_z_m = ground_z_m;
  }
  s.seed = 7;
  return s;
}

}  // namespace perceptbench::p03::testing
