#include "renderers/sensors/lidar_model.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <set>

#include "datasets/procedural/primitives.h"
#include "tests/support/test_support.h"

namespace perceptbench {
namespace {

using test_support::kPi;

Pose LidarTranslation(double x, double y, double z) {
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

RayCaster Build(const std::vector<std::pair<const Mesh*, Pose>>& items) {
  std::vector<uint16_t> ids;
  for (size_t i = 0; i < items.size(); ++i) ids.push_back(static_cast<uint16_t>(i + 1));
  auto rc = RayCaster::Build(items, ids);
  EXPECT_TRUE(rc.ok()) << rc.status().message();
  return std::move(rc).value();
}

LidarParams Noiseless(double step_deg = 1.0) {
  LidarParams p;
  p.range_noise_sigma_m = 0.0;
  p.azimuth_step_deg = step_deg;
  return p;
}

double ElevationDeg(const LidarPoint& p) {
  return std::asin(p.p_sensor.z() / p.p_sensor.norm()) * 180 / kPi;
}

TEST(LidarModelTest, ValidateNamesTheField) {
  EXPECT_TRUE(LidarParams().Validate().ok());
  LidarParams p;
  p.azimuth_step_deg = 0;
  EXPECT_NE(p.Validate().message().find("azimuth_step_deg"), std::string::npos);
  p = {};
  p.max_range_m = -1;
  EXPECT_NE(p.Validate().message().find("max_range_m"), std::string::npos);
  p = {};
  p.layout = LidarParams::BeamLayout::kCustom;
  EXPECT_NE(p.Validate().message().find("custom_elevations_deg"), std::string::npos);
  const RayCaster empty = Build({});
  EXPECT_FALSE(ScanLidar(empty, Pose::Identity(), p, 1).ok());
}

TEST(LidarModelTest, Hdl64eBeamTables) {
  const auto uniform = LidarBeamTable(LidarParams());
  ASSERT_TRUE(uniform.ok());
  ASSERT_EQ(uniform->elevation_deg.size(), 64u);
  EXPECT_NEAR(uniform->elevation_deg.front(), -24.8, 1e-12);
  EXPECT_NEAR(uniform->elevation_deg[31], -8.83, 1e-12);
  EXPECT_NEAR(uniform->elevation_deg[32], -8.33, 1e-12);
  EXPECT_NEAR(uniform->elevation_deg.back(), 2.0, 1e-12);
  // Two blocks, each uniformly spaced: ~0.515 deg below, ~1/3 deg above.
  for (int r = 1; r < 32; ++r) EXPECT_NEAR(uniform->elevation_deg[r] - uniform->elevation_deg[r - 1], 15.97 / 31, 1e-9);
  for (int r = 33; r < 64; ++r) EXPECT_NEAR(uniform->elevation_deg[r] - uniform->elevation_deg[r - 1], 10.33 / 31, 1e-9);
  LidarParams cal;
  cal.layout = LidarParams::BeamLayout::kHdl64eUtexasCalibration;
  const auto table = LidarBeamTable(cal);
  ASSERT_TRUE(table.ok());
  ASSERT_EQ(table->elevation_deg.size(), 64u);
  EXPECT_NEAR(table->elevation_deg.back(), 2.0208, 1e-3);   // 0.0352698 rad
  EXPECT_NEAR(table->elevation_deg.front(), -24.711, 1e-3);  // -0.431289 rad
  for (int r = 1; r < 64; ++r) EXPECT_GT(table->elevation_deg[r], table->elevation_deg[r - 1]);
  EXPECT_EQ(LidarNumColumns(LidarParams()), 2083);
  LidarParams fine;
  fine.azimuth_step_deg = 0.09;
  EXPECT_EQ(LidarNumColumns(fine), 4000);
}

// Inside a closed room every beam returns: 64 rings, the specified elevations, full azimuth coverage.
TEST(LidarModelTest, RingCountAndElevationsAsSpecified) {
  const Mesh room = procedural::MakeBox(60, 60, 30);  // walls seen from inside (two-sided hits)
  const RayCaster rc = Build({{&room, LidarTranslation(0, 0, 0)}});
  for (auto layout : {LidarParams::BeamLayout::kHdl64eUniformBlocks, LidarParams::BeamLayout::kHdl64eUtexasCalibration}) {
    LidarParams p = Noiseless(0.5);
    p.layout = layout;
    const auto beams = LidarBeamTable(p);
    const auto scan = ScanLidar(rc, Pose::Identity(), p, 1);
    ASSERT_TRUE(scan.ok()) << scan.status().message();
    EXPECT_EQ(scan->size(), 64u * 720u);
    std::set<int> rings;
    double max_elev_err = 0, max_az_err = 0;
    for (const auto& pt : *scan) {
      rings.insert(pt.ring);
      max_elev_err = std::max(max_elev_err, std::abs(ElevationDeg(pt) - beams->elevation_deg[pt.ring]));
      double az = std::atan2(pt.p_sensor.y(), pt.p_sensor.x()) * 180 / kPi;
      if (az < 0) az += 360;
      double daz = std::abs(az - pt.azimuth_deg);
      max_az_err = std::max(max_az_err, std::min(daz, 360 - daz));
      EXPECT_GE(pt.azimuth_deg, 0.0f);
      EXPECT_LT(pt.azimuth_deg, 360.0f);
      EXPECT_NEAR(pt.p_sensor.norm(), pt.range_m, 1e-4);
    }
    EXPECT_EQ(rings.size(), 64u);
    EXPECT_EQ(*rings.begin(), 0);
    EXPECT_EQ(*rings.rbegin(), 63);
    EXPECT_LT(max_elev_err, 1e-4);  // degrees; float point storage
    EXPECT_LT(max_az_err, 1e-3);
  }
}

// Sensor 1.73 m above a ground plane: a beam at elevation phi < 0 meets it at h / sin(-phi); beams at
// or above the horizon, or whose ground range exceeds 120 m, give no return.
TEST(LidarModelTest, GroundRangesMatchAnalyticValuesAndMaxRange) {
  const Mesh ground = procedural::MakePlane(600, 600);
  const RayCaster rc = Build({{&ground, Pose::Identity()}});
  const double h = 1.73;
  LidarParams p = Noiseless(2.0);
  const auto beams = LidarBeamTable(p);
  Pose T = LidarTranslation(3, -2, h);
  T.rotate(Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ()));  // yaw does not matter on flat ground
  const auto scan = ScanLidar(rc, T, p, 1);
  ASSERT_TRUE(scan.ok());
  std::vector<int> per_ring(64, 0);
  for (const auto& pt : *scan) {
    const double phi = beams->elevation_deg[pt.ring] * kPi / 180;
    ASSERT_LT(phi, 0);
    const double expected = h / std::sin(-phi);
    EXPECT_NEAR(pt.range_m, expected, 1e-5 * expected);
    EXPECT_LE(pt.range_m, 120.0f);
    EXPECT_NEAR((T * pt.p_sensor.cast<double>()).z(), 0.0, 1e-4);
    per_ring[pt.ring]++;
  }
  int rings_with_returns = 0;
  for (int r = 0; r < 64; ++r) {
    const double phi = beams->elevation_deg[r] * kPi / 180;
    const bool in_range = phi < 0 && h / std::sin(-phi) <= 120.0;
    EXPECT_EQ(per_ring[r], in_range ? 180 : 0) << "ring " << r << " elevation " << beams->elevation_deg[r];
    rings_with_returns += in_range;
  }
  // Upper block: +2.0 - k * 0.3332 deg; the beams at -0.33 (297 m) and -0.67 deg (149 m) exceed 120 m.
  EXPECT_EQ(rings_with_returns, 64 - 9);
  p.max_range_m = 50.0;
  const auto near = ScanLidar(rc, T, p, 1);
  for (const auto& pt : *near) EXPECT_LE(pt.range_m, 50.0f);
  EXPECT_LT(near->size(), scan->size());
}

TEST(LidarModelTest, RangeNoiseSigmaAndInstanceIds) {
  const Mesh wall = procedural::MakeBox(0.2, 40, 40);
  const RayCaster rc = Build({{&wall, LidarTranslation(10.1, 0, 0)}});  // wall face at x = 10
  LidarParams p;
  p.azimuth_step_deg = 0.09;
  const auto scan = ScanLidar(rc, Pose::Identity(), p, 77);
  ASSERT_TRUE(scan.ok());
  double s = 0, s2 = 0;
  int n = 0;
  for (const auto& pt : *scan) {
    EXPECT_EQ(pt.instance_id, 1);
    const double phi = std::asin(pt.p_sensor.z() / pt.range_m);
    const double az = pt.azimuth_deg * kPi / 180;
    const double clean = 10.0 / (std::cos(phi) * std::cos(az));
    const double r = pt.range_m - clean;
    s += r;
    s2 += r * r;
    ++n;
  }
  ASSERT_GT(n, 20000);
  const double mean = s / n, sd = std::sqrt(s2 / n - mean * mean);
  EXPECT_NEAR(sd, 0.02, 0.002);
  EXPECT_NEAR(mean, 0.0, 0.001);
  std::printf("[ measured ] LIDAR range noise sigma %.2f mm (model 20 mm, n = %d)\n", sd * 1e3, n);
}

TEST(LidarModelTest, DeterministicAndIndependentOfThreadCount) {
  const Mesh ground = procedural::MakePlane(300, 300);
  const Mesh car = procedural::MakeBox(4.0, 1.8, 1.5);
  const RayCaster rc = Build({{&ground, Pose::Identity()}, {&car, LidarTranslation(8, 3, 0.75)}});
  const Pose T = LidarTranslation(0, 0, 1.73);
  const LidarParams p;  // defaults, with noise
  const auto a = ScanLidar(rc, T, p, 5);
  std::vector<LidarPoint> single;
  tbb::task_arena arena(1);
  arena.execute([&] { single = ScanLidar(rc, T, p, 5).value(); });
  const auto c = ScanLidar(rc, T, p, 6);
  ASSERT_TRUE(a.ok() && c.ok());
  ASSERT_EQ(a->size(), single.size());
  bool same = true, differs = false;
  int car_points = 0;
  for (size_t i = 0; i < a->size(); ++i) {
    same &= (*a)[i].p_sensor == single[i].p_sensor && (*a)[i].ring == single[i].ring &&
            (*a)[i].instance_id == single[i].instance_id;
    if (i < c->size()) differs |= (*a)[i].range_m != (*c)[i].range_m;
    car_points += (*a)[i].instance_id == 2;
  }
  EXPECT_TRUE(same);
  EXPECT_TRUE(differs);
  EXPECT_GT(car_points, 500);
  std::printf("[ measured ] default scan: %zu points (%d on the car at 8.5 m)\n", a->size(), car_points);
}

}  // namespace
}  // namespace perceptbench
