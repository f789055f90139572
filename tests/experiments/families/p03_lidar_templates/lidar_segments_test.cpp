// p03 stand-in data: the field segments (HDL-64E street scans) have the paper's class counts and the
// documented geometry; the CAD templates follow Table VII; folds are stratified and deterministic.
#include "experiments/families/p03_lidar_templates/lidar_segments.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

namespace perceptbench::p03 {
namespace {

// Generated once for the whole suite (374 segments: the expensive part).
const std::vector<Segment>& PaperField() {
  static const std::vector<Segment> segments = [] {
    auto made = MakeFieldSegments(FieldParams{}, /*seed=*/1);
    EXPECT_TRUE(made.ok()) << made.status().message();
    return made.ok() ? *made : std::vector<Segment>{};
  }();
  return segments;
}

TEST(P03FieldSegments, HaveThePaperClassCounts) {
  const auto& segments = PaperField();
  std::map<std::string, int> counts;
  for (const auto& s : segments) ++counts[s.label];
  // Sec. V-A: car 134, pedestrian 47, tree 51, building 13, trunk 32, pole 50, traffic sign 47 = 374.
  const std::map<std::string, int> paper = {{"car", 134}, {"pedestrian", 47}, {"tree", 51}, {"building", 13},
                                            {"trunk", 32}, {"pole", 50},      {"traffic_sign", 47}};
  EXPECT_EQ(counts, paper);
  EXPECT_EQ(segments.size(), 374u);
}

TEST(P03FieldSegments, AreSegmentedHdl64eScansAt3To40Metres) {
  const auto& segments = PaperField();
  ASSERT_FALSE(segments.empty());
  std::set<std::string> ids;
  for (const auto& s : segments) {
    ids.insert(s.id);
    ASSERT_TRUE(s.cloud);
    EXPECT_GE(s.cloud->size(), 30u) << s.id;  // FieldParams::min_segment_points
    // Horizontal distance within 3-40 m (+ half the 1 m scan spacing from snapping the vehicle position).
    EXPECT_GE(s.distance_m, 3.0) << s.id;
    EXPECT_LE(s.distance_m, 40.5) << s.id;
    EXPECT_EQ(s.ground_z_m, 0.0);
    EXPECT_NEAR(s.T_world_sensor.translation().z(), 1.73, 1e-9);
    EXPECT_TRUE(s.T_world_sensor.linear().isIdentity(1e-12));
    // Ground segmented away: object points are above the ground (up to range noise, 2 cm sigma, and
    // the beam hitting the object's lowest few cm).
    double min_z = 1e9;
    for (const auto& p : s.cloud->points) {
      ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
      min_z = std::min(min_z, p.z + s.T_world_sensor.translation().z());
    }
    EXPECT_GT(min_z, -0.1) << s.id;
  }
  EXPECT_EQ(ids.size(), segments.size());  // unique ids
}

TEST(P03FieldSegments, AreDeterministicAndSmallConfigurationsWork) {
  FieldParams p;
  p.class_counts = {{"car", 2}, {"pole", 2}, {"building", 1}};
  auto a = MakeFieldSegments(p, 7), b = MakeFieldSegments(p, 7);
  ASSERT_TRUE(a.ok()) << a.status().message();
  ASSERT_TRUE(b.ok());
  ASSERT_EQ(a->size(), 5u);
  for (size_t i = 0; i < a->size(); ++i) {
    EXPECT_EQ((*a)[i].id, (*b)[i].id);
    ASSERT_EQ((*a)[i].cloud->size(), (*b)[i].cloud->size());
    EXPECT_EQ((*a)[i].cloud->points[0].x, (*b)[i].cloud->points[0].x);
  }
  EXPECT_EQ((*a)[0].label, "car");
  EXPECT_EQ((*a)[4].label, "pole");
  p.class_counts["tractor"] = 1;
  EXPECT_FALSE(MakeFieldSegments(p, 7).ok());
}

TEST(P03CadTemplates, FollowTableVII) {
  auto templates = MakeCadTemplates(CadTemplateParams{}, 1);
  ASSERT_TRUE(templates.ok()) << templates.status().message();
  std::map<std::string, int> counts;
  std::map<std::string, std::set<int>> yaws_per_model;
  for (const auto& t : *templates) {
    ++counts[t.label];
    EXPECT_GT(t.cloud->size(), 20u) << t.id;
    EXPECT_TRUE(yaws_per_model[t.model_id].insert(t.yaw_index).second) << t.id;
    EXPECT_NEAR(t.distance_m, 10.0, 1e-9);
  }
  // Table VII: car 8, pedestrian 16, tree 2, building 8, trunk 3, pole 2, traffic sign 4 (43).
  const std::map<std::string, int> paper = {{"car", 8},  {"pedestrian", 16}, {"tree", 2},        {"building", 8},
                                            {"trunk", 3}, {"pole", 2},        {"traffic_sign", 4}};
  EXPECT_EQ(counts, paper);
  EXPECT_EQ(templates->size(), 43u);
}

TEST(P03CadTemplates, DenseSensorGivesMorePointsThanTheFieldSteps) {
  CadTemplateParams p;
  p.recipes = {{"car", {1, 1}}};
  p.voxel_m = 0;  // raw range-image points
  p.gap = {0, 0, 0};
  auto field_like = MakeCadTemplates(p, 1);
  p.gap = {0, 1, 1};
  auto dense = MakeCadTemplates(p, 1);
  ASSERT_TRUE(field_like.ok() && dense.ok());
  ASSERT_EQ(field_like->size(), 1u);
  // Steps 0.1728 x 0.425 deg vs 0.1 x 0.1 deg: ~7x the points.
  EXPECT_GT((*dense)[0].cloud->size(), 5 * (*field_like)[0].cloud->size());
}

TEST(P03CadTemplates, KeptYawsSpreadViewsAndModels) {
  EXPECT_EQ(KeptYaws({1, 8}, 0, 8), (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(KeptYaws({4, 1}, 0, 8), (std::vector<int>{0}));
  EXPECT_EQ(KeptYaws({4, 1}, 1, 8), (std::vector<int>{2}));
  EXPECT_EQ(KeptYaws({4, 1}, 3, 8), (std::vector<int>{6}));
  EXPECT_EQ(KeptYaws({2, 1}, 1, 8), (std::vector<int>{4}));
}

TEST(P03UrbanModels, FacadeSectionsAreValidWalls) {
  for (int v = 0; v < 5; ++v) {
    auto m = MakeUrbanModel("building", v, 3);
    ASSERT_TRUE(m.ok()) << m.status().message();
    EXPECT_TRUE(m->mesh->Validate().ok());
    const Eigen::Vector3f size = m->mesh->Bounds().sizes();
    EXPECT_LT(size.x(), 1.5);  // a slab with frames: under 1.5 m deep
    EXPECT_GE(size.y(), 4.0);
    EXPECT_LE(size.y(), 12.5);
  }
}

}  // namespace
}  // namespace perceptbench::p03
