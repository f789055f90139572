#include <gtest/gtest.h>

#include <cmath>

#include "datasets/procedural/cad_library.h"
#include "datasets/raycast/ray_caster.h"
#include "datasets/scenes/ground_truth.h"
#include "datasets/scenes/street.h"
#include "datasets/scenes/tabletop.h"
#include "renderers/sensors/lidar_model.h"
#include "tests/datasets/scenes/scene_test_util.h"
#include "tests/support/test_support.h"

namespace perceptbench {
namespace {

using test_support::kPi;
using testing::ModelFromMesh;
using testing::PrimitiveModels;

using testing::ExpectPhysicallyPlausible;
using testing::WorldVertices;

TEST(TabletopSceneTest, ValidateNamesTheField) {
  EXPECT_TRUE(TabletopSceneParams().Validate().ok());
  TabletopSceneParams p;
  p.camera_tilt_max_deg = 95;
  EXPECT_NE(p.Validate().message().find("camera_tilt"), std::string::npos);
  p = {};
  p.num_objects = 0;
  EXPECT_NE(p.Validate().message().find("num_objects"), std::string::npos);
  p = {};
  p.camera_height_min_m = 0.5;  // below the table
  EXPECT_NE(p.Validate().message().find("camera_height_min_m"), std::string::npos);
  EXPECT_FALSE(MakeTabletopScene({}, TabletopSceneParams(), 1).ok());
  p = {};
  p.num_occluders = 10;
  const auto r = MakeTabletopScene(PrimitiveModels(), p, 1);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("num_occluders"), std::string::npos);
}

TEST(TabletopSceneTest, ObjectsRestOnTheTableWithoutInterpenetration) {
  const auto models = PrimitiveModels();
  TabletopSceneParams p;
  p.num_objects = 8;  // clutter: 8 objects drawn from 4 models
  p.table_size_x_m = 0.8;
  p.table_size_y_m = 0.6;
  for (uint64_t seed : {1u, 2u, 3u}) {
    const auto scene = MakeTabletopScene(models, p, seed);
    ASSERT_TRUE(scene.ok()) << scene.status().message();
    ASSERT_EQ(scene->objects.size(), 8u);
    EXPECT_EQ(scene->objects[0].model_id, "tall_box");
    ASSERT_EQ(scene->supports.size(), 1u);
    EXPECT_EQ(scene->supports[0].model_id, "table");
    EXPECT_EQ(scene->supports[0].instance_id, 9);
    for (size_t i = 0; i < scene->objects.size(); ++i) {
      EXPECT_EQ(scene->objects[i].instance_id, i + 1);
      const auto& o = scene->objects[i];
      const CadModel* m = FindModel(models, o.model_id);
      EXPECT_EQ(o.obj_id, 1 + static_cast<int>(m - models.data()));
      for (const auto& v : WorldVertices(*m, o.T_world_obj)) {  // on the table top
        EXPECT_LE(std::abs(v.x()), p.table_size_x_m / 2);
        EXPECT_LE(std::abs(v.y()), p.table_size_y_m / 2);
      }
    }
    ExpectPhysicallyPlausible(*scene, models, p.table_height_m);
  }
}

TEST(TabletopSceneTest, UprightModeKeepsModelZUp) {
  auto models = PrimitiveModels();
  models.erase(models.begin() + 2);  // the ball has no flat bottom to stand on upright
  TabletopSceneParams p;
  p.upright = true;
  const auto scene = MakeTabletopScene(models, p, 4);
  ASSERT_TRUE(scene.ok()) << scene.status().message();
  ASSERT_EQ(scene->objects.size(), models.size());  // num_objects = -1: each model once, in order
  for (size_t i = 0; i < models.size(); ++i) {
    EXPECT_EQ(scene->objects[i].model_id, models[i].id);
    EXPECT_NEAR(scene->objects[i].T_world_obj.linear().col(2).z(), 1.0, 1e-12);
  }
  ExpectPhysicallyPlausible(*scene, models, p.table_height_m);
}

TEST(TabletopSceneTest, CamerasLikeARobotHead) {
  TabletopSceneParams p;
  p.num_cameras = 5;
  for (uint64_t seed = 0; seed < 5; ++seed) {
    const auto scene = MakeTabletopScene(PrimitiveModels(), p, seed);
    ASSERT_TRUE(scene.ok()) << scene.status().message();
    ASSERT_EQ(scene->T_world_cams.size(), 5u);
    for (const Pose& T : scene->T_world_cams) {
      EXPECT_GE(T.translation().z(), 1.2);
      EXPECT_LE(T.translation().z(), 1.6);
      const double tilt = std::asin(-T.linear().col(2).z()) * 180 / kPi;
      EXPECT_GE(tilt, 30.0 - 1e-9);
      EXPECT_LE(tilt, 60.0 + 1e-9);
      EXPECT_NEAR(T.linear().col(0).z(), 0.0, 1e-9);  // no roll: camera x stays horizontal
      EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-9);
    }
    // The target is in view of camera 0 and entirely visible without occluders... or nearly so.
    std::vector<CadModel> all = PrimitiveModels();
    all.push_back(MakeTableModel(p));
    const auto gt = ComputeGroundTruth(*scene, 0, CameraIntrinsics::KinectV1(320, 240), all);
    ASSERT_TRUE(gt.ok()) << gt.status().message();
    EXPECT_GT((*gt)[0].px_count_all, 100);
    EXPECT_GT((*gt)[0].T_cam_obj.translation().z(), 0.4);
  }
}

TEST(TabletopSceneTest, DeterministicForASeed) {
  TabletopSceneParams p;
  p.num_objects = 6;
  const auto a = MakeTabletopScene(PrimitiveModels(), p, 99);
  const auto b = MakeTabletopScene(PrimitiveModels(), p, 99);
  const auto c = MakeTabletopScene(PrimitiveModels(), p, 100);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  EXPECT_EQ(a->id, b->id);
  ASSERT_EQ(a->objects.size(), b->objects.size());
  bool differs = false;
  for (size_t i = 0; i < a->objects.size(); ++i) {
    EXPECT_EQ(a->objects[i].model_id, b->objects[i].model_id);
    EXPECT_TRUE(a->objects[i].T_world_obj.matrix() == b->objects[i].T_world_obj.matrix());
    differs |= !a->objects[i].T_world_obj.isApprox(c->objects[i].T_world_obj);
  }
  EXPECT_TRUE(a->T_world_cams[0].matrix() == b->T_world_cams[0].matrix());
  EXPECT_TRUE(differs);
}

// A target on the table seen by a fixed camera; each added occluder between them hides more of it.
TEST(GroundTruthTest, VisibleFractionFallsAsOccludersAreAdded) {
  TabletopSceneParams p;
  std::vector<CadModel> models = {ModelFromMesh("target", procedural::MakeBox(0.08, 0.08, 0.2)),
                                  ModelFromMesh("occluder", procedural::MakeBox(0.04, 0.04, 0.16))};
  models.push_back(MakeTableModel(p));
  Scene scene;
  scene.id = "occlusion";
  auto at = [](double x, double y, double z) {
    Pose T = Pose::Identity();
    T.translation() = Eigen::Vector3d(x, y, z);
    return T;
  };
  scene.objects.push_back({"target", 1, 1, at(0, 0, 0.75 + 0.1)});
  scene.supports.push_back({"table", 0, 100, at(0, 0, 0.75 - 0.02)});
  scene.T_world_cams.push_back(LookAt({0.8, 0.0, 1.3}, {0, 0, 0.85}, Eigen::Vector3d::UnitZ()));
  const CameraIntrinsics K = CameraIntrinsics::KinectV1();
  // Occluders 4 cm wide, 16 cm tall, side by side 8 cm in front of the 8 cm wide target.
  const std::vector<Eigen::Vector2d> spots = {{0.12, 0.0}, {0.12, -0.045}, {0.12, 0.045}};
  double last = 2.0;
  int px_all = -1;
  for (size_t k = 0; k <= spots.size(); ++k) {
    const auto gt = ComputeGroundTruth(scene, 0, K, models);
    ASSERT_TRUE(gt.ok()) << gt.status().message();
    ASSERT_EQ(gt->size(), k + 1);
    const ObjectGroundTruth& t = (*gt)[0];
    if (px_all < 0) px_all = t.px_count_all;
    EXPECT_EQ(t.px_count_all, px_all);  // the object alone does not change
    EXPECT_LT(t.visib_fract, last) << k << " occluders";
    if (k == 0) EXPECT_DOUBLE_EQ(t.visib_fract, 1.0);
    std::printf("[ measured ] %zu occluders: target visib_fract %.3f (%d / %d px)\n", k, t.visib_fract,
                t.px_count_visib, t.px_count_all);
    last = t.visib_fract;
    // T_cam_obj maps the model origin to its camera-frame position.
    EXPECT_TRUE(t.T_cam_obj.isApprox(scene.T_world_cams[0].inverse() * scene.objects[0].T_world_obj));
    if (k < spots.size()) {
      scene.objects.push_back({"occluder", 2, static_cast<uint16_t>(k + 2), at(spots[k].x(), spots[k].y(), 0.83)});
    }
  }
  EXPECT_LT(last, 0.6);
  // The agreement with a full ray-cast mask.
  const RayCaster full = BuildSceneRayCaster(scene, models).value();
  const RenderedView view = RayCastView(full, K, scene.T_world_cams[0]);
  int visib = 0;
  for (uint16_t id : view.mask.data) visib += id == 1;
  EXPECT_EQ(visib, (*ComputeGroundTruth(scene, 0, K, models))[0].px_count_visib);
}

TEST(GroundTruthTest, Errors) {
  TabletopSceneParams p;
  const auto scene = MakeTabletopScene(PrimitiveModels(), p, 1);
  ASSERT_TRUE(scene.ok());
  const auto no_table = ComputeGroundTruth(*scene, 0, CameraIntrinsics::KinectV1(), PrimitiveModels());
  ASSERT_FALSE(no_table.ok());
  EXPECT_NE(no_table.status().message().find("'table'"), std::string::npos) << no_table.status().message();
  std::vector<CadModel> all = PrimitiveModels();
  all.push_back(MakeTableModel(p));
  EXPECT_FALSE(ComputeGroundTruth(*scene, 1, CameraIntrinsics::KinectV1(), all).ok());
  Scene dup = *scene;
  dup.objects[1].instance_id = dup.objects[0].instance_id;
  EXPECT_FALSE(ComputeGroundTruth(dup, 0, CameraIntrinsics::KinectV1(), all).ok());
}

TEST(TabletopSceneTest, TargetVisibilityIsControllable) {
  // A short target (the can) and taller objects that can hide it from a camera looking down.
  const std::vector<CadModel> models = {ModelFromMesh("can", procedural::MakeCylinder(0.035, 0.12, 32)),
                                        ModelFromMesh("tall_box", procedural::MakeBox(0.06, 0.08, 0.22)),
                                        ModelFromMesh("cereal", procedural::MakeBox(0.2, 0.07, 0.28))};
  std::vector<CadModel> all = models;
  TabletopSceneParams p;
  all.push_back(MakeTableModel(p));
  p.num_objects = 5;
  p.num_occluders = 2;
  p.upright = true;
  p.target_visib_fract_max = 0.6;
  for (uint64_t seed : {7u, 8u}) {
    const auto scene = MakeTabletopScene(models, p, seed);
    ASSERT_TRUE(scene.ok()) << scene.status().message();
    const auto gt = ComputeGroundTruth(*scene, 0, p.visibility_intrinsics, all);
    ASSERT_TRUE(gt.ok());
    EXPECT_LE((*gt)[0].visib_fract, 0.6);
    EXPECT_GT((*gt)[0].px_count_all, 0);
    ExpectPhysicallyPlausible(*scene, models, p.table_height_m);
  }
  p.num_occluders = 0;
  p.target_visib_fract_max = 1.0;
  p.target_visib_fract_min = 0.95;
  const auto open = MakeTabletopScene(models, p, 9);
  ASSERT_TRUE(open.ok()) << open.status().message();
  EXPECT_GE((*ComputeGroundTruth(*open, 0, p.visibility_intrinsics, all))[0].visib_fract, 0.95);
}

TEST(StreetSceneTest, ObjectsStandOnTheGroundAt3To40m) {
  std::vector<CadModel> models = {ModelFromMesh("car", procedural::MakeBox(4.2, 1.8, 1.5)),
                                  ModelFromMesh("pole", procedural::MakeCylinder(0.1, 4.0, 16)),
                                  ModelFromMesh("pedestrian", procedural::MakeBox(0.5, 0.4, 1.75))};
  StreetSceneParams p;
  p.num_objects = 12;
  const auto scene = MakeStreetScene(models, p, 3);
  ASSERT_TRUE(scene.ok()) << scene.status().message();
  ASSERT_EQ(scene->objects.size(), 12u);
  ASSERT_EQ(scene->T_world_cams.size(), 1u);
  EXPECT_NEAR(scene->T_world_cams[0].translation().z(), 1.73, 1e-12);
  for (const auto& o : scene->objects) {
    const Eigen::Vector3d c = o.T_world_obj.translation();  // models are centred: origin = footprint centre
    EXPECT_GE(c.head<2>().norm(), 3.0 - 1e-9);
    EXPECT_LE(c.head<2>().norm(), 40.0 + 1e-9);
    EXPECT_NEAR(o.T_world_obj.linear().col(2).z(), 1.0, 1e-12);  // upright, random yaw
  }
  ExpectPhysicallyPlausible(*scene, models, 0.0);
  // The LIDAR sees the objects through the same ray caster.
  models.push_back(MakeGroundModel(p));
  const RayCaster rc = BuildSceneRayCaster(*scene, models).value();
  LidarParams lp;
  lp.azimuth_step_deg = 0.5;
  const auto points = ScanLidar(rc, scene->T_world_cams[0], lp, 1);
  ASSERT_TRUE(points.ok());
  int on_objects = 0, on_ground = 0;
  for (const auto& pt : *points) (pt.instance_id == 13 ? on_ground : on_objects)++;
  EXPECT_GT(on_objects, 100);
  EXPECT_GT(on_ground, 1000);
  // Deterministic for a seed.
  const auto again = MakeStreetScene(std::vector<CadModel>(models.begin(), models.end() - 1), p, 3);
  ASSERT_TRUE(again.ok());
  for (size_t i = 0; i < scene->objects.size(); ++i) {
    EXPECT_TRUE(scene->objects[i].T_world_obj.matrix() == again->objects[i].T_world_obj.matrix());
  }
}

// The procedural CAD library's household models (hollow containers, handles, centre of mass from the
// closed volume) rest stably both in hull resting poses and upright.
TEST(TabletopSceneTest, CadLibraryModelsRestStably) {
  std::vector<CadModel> models;
  for (const char* category : {"mug", "bowl", "can", "book", "bottle", "cup", "box", "die"}) {
    auto m = procedural::MakeCadModel(category, 1, 42);
    ASSERT_TRUE(m.ok()) << m.status().message();
    models.push_back(*m);
  }
  TabletopSceneParams p;
  for (bool upright : {false, true}) {
    p.upright = upright;
    for (uint64_t seed : {1u, 2u}) {
      const auto scene = MakeTabletopScene(models, p, seed);
      ASSERT_TRUE(scene.ok()) << scene.status().message();
      ASSERT_EQ(scene->objects.size(), models.size());
      ExpectPhysicallyPlausible(*scene, models, p.table_height_m);
    }
  }
  // A mug can stand upright: one of its stable faces has the outward normal -z (its base).
  const auto poses = ComputeStableRestingPoses(models[0]);
  ASSERT_TRUE(poses.ok()) << poses.status().message();
  bool base = false;
  for (const auto& r : *poses) base |= r.face_normal_obj.z() < -0.999;
  EXPECT_TRUE(base);
}

TEST(TabletopSceneTest, CrowdedTableKeepsTheRestingFaceWeights) {
  // p01_table1_randomized's table (0.7 x 0.5 m) with a book as the target and four other objects: a
  // flat book's footprint circle (radius 0.13 m) fits fewer positions than one on an edge (0.11 m),
  // so the faces must be drawn before positions are tried, not again with every rejected position.
  // Scenes with no arrangement in 100 attempts (their faces leave no room) are not counted.
  std::vector<CadModel> models;
  for (const char* category : {"book", "mug", "bowl", "cylinder"}) {
    models.push_back(procedural::MakeCadModel(category, 0, 0).value());
  }
  const auto poses = ComputeStableRestingPoses(models[0]).value();
  double flat_weight = 0.0, total_weight = 0.0;
  for (const auto& r : poses) {
    total_weight += r.face_area_m2;
    if (std::abs(r.face_normal_obj.z()) > 0.999) flat_weight += r.face_area_m2;
  }
  const double expected = flat_weight / total_weight;  // 0.78: the two covers
  TabletopSceneParams p;
  p.table_size_x_m = 0.7;
  p.table_size_y_m = 0.5;
  p.num_objects = 5;
  p.min_gap_m = 0.03;
  const int scenes = 200;
  int flat = 0, made = 0;
  for (int seed = 1; seed <= scenes; ++seed) {
    const auto scene = MakeTabletopScene(models, p, seed);
    if (!scene.ok()) continue;
    ++made;
    const Eigen::Vector3d up_obj = scene->objects[0].T_world_obj.rotation().transpose() * Eigen::Vector3d::UnitZ();
    flat += std::abs(up_obj.z()) > 0.999;
  }
  ASSERT_GE(made, scenes / 2);
  const double sigma = std::sqrt(expected * (1 - expected) / made);
  EXPECT_NEAR(double(flat) / made, expected, 4 * sigma) << flat << " of " << made << " books flat";
}

TEST(StreetSceneTest, CadLibraryStreetModels) {
  std::vector<CadModel> models;
  for (const char* category : {"car", "pedestrian", "tree", "pole", "traffic_sign", "trunk"}) {
    auto m = procedural::MakeCadModel(category, 2, 7);
    ASSERT_TRUE(m.ok()) << m.status().message();
    models.push_back(*m);
  }
  StreetSceneParams p;
  p.num_objects = 15;
  const auto scene = MakeStreetScene(models, p, 11);
  ASSERT_TRUE(scene.ok()) << scene.status().message();
  ExpectPhysicallyPlausible(*scene, models, 0.0);
  models.push_back(MakeGroundModel(p));
  const RayCaster rc = BuildSceneRayCaster(*scene, models).value();
  const auto points = ScanLidar(rc, scene->T_world_cams[0], LidarParams(), 1);
  ASSERT_TRUE(points.ok());
  std::vector<int> per_object(scene->objects.size() + 2, 0);
  for (const auto& pt : *points) per_object[pt.instance_id]++;
  int seen = 0;
  for (size_t i = 1; i <= scene->objects.size(); ++i) seen += per_object[i] > 0;
  EXPECT_GE(seen, 10);  // most objects get returns (some hide behind others)
  std::printf("[ measured ] street scan: %zu points, %d of %zu objects hit\n", points->size(), seen,
              scene->objects.size());
}

}  // namespace
}  // namespace perceptbench
