#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "datasets/bop/bop_reader.h"
#include "datasets/bop/bop_writer.h"
#include "datasets/core/atomic_file.h"
#include "datasets/procedural/primitives.h"
#include "tests/support/test_support.h"

namespace perceptbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json LoadJson(const fs::path& p) { return json::parse(ReadFile(p.string()).value()); }

// A hand-made 64x48 frame: a box (instance 1) partly occluding a second object (instance 2).
struct SyntheticFrame {
  RenderedView view;
  std::vector<ObjectGroundTruth> gts;
  std::vector<MaskImage> amodal;
};

SyntheticFrame MakeFrame() {
  SyntheticFrame f;
  CameraIntrinsics K;
  K.width = 64;
  K.height = 48;
  K.fx = K.fy = 60.0;
  K.cx = 31.5;
  K.cy = 23.5;
  f.view.intrinsics = K;
  f.view.T_world_cam = Pose(Eigen::AngleAxisd(2.1, Eigen::Vector3d(1, -0.2, 0.1).normalized()));
  f.view.T_world_cam.translation() = Eigen::Vector3d(0.3, -0.8, 1.2);
  f.view.depth = DepthImage(64, 48, 1, 0.0f);
  f.view.rgb = RgbImage(64, 48, 3, 0);
  f.view.mask = MaskImage(64, 48, 1, 0);
  f.amodal = {MaskImage(64, 48, 1, 0), MaskImage(64, 48, 1, 0)};
  for (int v = 0; v < 48; ++v) {
    for (int u = 0; u < 64; ++u) {
      f.view.depth.at(u, v) = 1.0f + 0.0123f * u + 0.00071f * v;  // background wall 1.0 - 1.8 m
      f.view.rgb.at(u, v, 0) = static_cast<uint8_t>(4 * u);
      f.view.rgb.at(u, v, 1) = static_cast<uint8_t>(5 * v);
      f.view.rgb.at(u, v, 2) = 77;
      const bool in1 = u >= 10 && u < 30 && v >= 8 && v < 28;
      const bool in2 = u >= 20 && u < 45 && v >= 15 && v < 40;
      if (in1) f.amodal[0].at(u, v) = 1;
      if (in2) f.amodal[1].at(u, v) = 1;
      if (in1) {
        f.view.mask.at(u, v) = 1;
        f.view.depth.at(u, v) = 0.8123f;
      } else if (in2) {
        f.view.mask.at(u, v) = 2;
        f.view.depth.at(u, v) = 0.95f;
      }
    }
  }
  f.view.depth.at(40, 35) = 0.0f;  // a dropout inside object 2: valid < all
  ObjectGroundTruth a;
  a.model_id = "box";
  a.obj_id = 1;
  a.instance_id = 1;
  a.T_cam_obj = Pose(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  a.T_cam_obj.translation() = Eigen::Vector3d(-0.05, -0.04, 0.8123456);
  ObjectGroundTruth b = a;
  b.model_id = "ball";
  b.obj_id = 2;
  b.instance_id = 2;
  b.T_cam_obj = Pose(Eigen::AngleAxisd(-1.2, Eigen::Vector3d(0, 1, 0)));
  b.T_cam_obj.translation() = Eigen::Vector3d(0.03, 0.02, 0.95);
  f.gts = {a, b};
  return f;
}

std::vector<CadModel> Models() {
  CadModel box;
  box.id = "box";
  box.category = "box";
  box.mesh = std::make_shared<Mesh>(procedural::MakeBox(0.1, 0.06, 0.04));
  Symmetry s;
  s.kind = Symmetry::Kind::kDiscrete;
  s.transform = Eigen::Matrix4d::Identity();
  s.transform.block<3, 3>(0, 0) = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  s.transform(0, 3) = 0.001;  // 1 mm
  box.symmetries = {s};
  CadModel ball;
  ball.id = "ball";
  ball.category = "ball";
  ball.mesh = std::make_shared<Mesh>(procedural::MakeIcosphere(0.05, 2));
  Symmetry c;
  c.kind = Symmetry::Kind::kContinuous;
  c.axis = Eigen::Vector3d::UnitZ();
  c.offset = Eigen::Vector3d(0, 0, 0.002);
  ball.symmetries = {c};
  return {box, ball};
}

TEST(BopTest, RoundTripFramePosesDepthAndInfo) {
  const fs::path root = test_support::FreshTempDir("bop_rt");
  const SyntheticFrame f = MakeFrame();
  {
    auto w = BopWriter::Create(root.string(), "synth", "test");
    ASSERT_TRUE(w.ok()) << w.status().message();
    ASSERT_TRUE(w->AddModels(Models()).ok());
    ASSERT_TRUE(w->AddFrame(3, 7, f.view, f.gts, 0.1, &f.amodal).ok());
    ASSERT_TRUE(w->Finish().ok());
  }
  auto r = BopReader::Open((root / "synth").string(), "test");
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->scene_ids(), std::vector<int>{3});
  auto scene = r->ReadScene(3);
  ASSERT_TRUE(scene.ok()) << scene.status().message();
  ASSERT_EQ(scene->images.size(), 1u);
  BopReadOptions opt;
  opt.masks = opt.masks_visib = true;
  auto frame = r->ReadFrame(*scene, 7, opt);
  ASSERT_TRUE(frame.ok()) << frame.status().message();
  const BopImageMeta& m = frame->meta;
  EXPECT_EQ(m.intrinsics.width, 64);
  EXPECT_EQ(m.intrinsics.height, 48);
  EXPECT_DOUBLE_EQ(m.intrinsics.fx, 60.0);
  EXPECT_DOUBLE_EQ(m.intrinsics.cy, 23.5);
  EXPECT_DOUBLE_EQ(m.depth_scale, 0.1);
  ASSERT_TRUE(m.T_world_cam.has_value());
  EXPECT_TRUE(m.T_world_cam->isApprox(f.view.T_world_cam, 1e-9));
  ASSERT_EQ(m.gt.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(m.gt[k].obj_id, f.gts[k].obj_id);
    EXPECT_TRUE(m.gt[k].T_cam_obj.linear().isApprox(f.gts[k].T_cam_obj.linear(), 1e-12));
    EXPECT_NEAR((m.gt[k].T_cam_obj.translation() - f.gts[k].T_cam_obj.translation()).norm(), 0.0, 1e-12);
  }
  // Depth within the 0.1 mm quantisation (half a step = 0.05 mm), zeros kept.
  double worst = 0;
  for (size_t i = 0; i < f.view.depth.data.size(); ++i) {
    if (f.view.depth.data[i] == 0) {
      EXPECT_EQ(frame->depth.data[i], 0.0f);
    } else {
      worst = std::max(worst, std::abs(double(frame->depth.data[i]) - f.view.depth.data[i]));
    }
  }
  EXPECT_LE(worst, 0.05e-3 + 1e-7);
  EXPECT_EQ(frame->rgb.data, f.view.rgb.data);
  ASSERT_EQ(frame->masks.size(), 2u);
  ASSERT_EQ(frame->masks_visib.size(), 2u);
  EXPECT_EQ(frame->masks[1].data, f.amodal[1].data);
  for (size_t i = 0; i < f.view.mask.data.size(); ++i) {
    ASSERT_EQ(frame->masks_visib[1].data[i], f.view.mask.data[i] == 2 ? 1 : 0);
  }
  // scene_gt_info: object 1 is a 20x20 square, fully visible; object 2 is 25x25 minus the overlap.
  ASSERT_EQ(m.gt_info.size(), 2u);
  EXPECT_EQ(m.gt_info[0].px_count_all, 400);
  EXPECT_EQ(m.gt_info[0].px_count_visib, 400);
  EXPECT_DOUBLE_EQ(m.gt_info[0].visib_fract, 1.0);
  EXPECT_EQ(m.gt_info[0].bbox_obj, (std::array<int, 4>{10, 8, 19, 19}));
  const int overlap = 10 * 13;  // u 20..29, v 15..27
  EXPECT_EQ(m.gt_info[1].px_count_all, 625);
  EXPECT_EQ(m.gt_info[1].px_count_visib, 625 - overlap);
  EXPECT_EQ(m.gt_info[1].px_count_valid, 624);
  EXPECT_NEAR(m.gt_info[1].visib_fract, (625.0 - overlap) / 625.0, 1e-12);
  EXPECT_EQ(m.gt_info[1].bbox_obj, (std::array<int, 4>{20, 15, 24, 24}));
  EXPECT_EQ(m.gt_info[1].bbox_visib, (std::array<int, 4>{20, 15, 24, 24}));
  // Models and models_info.
  auto info = r->ReadModelsInfo();
  ASSERT_TRUE(info.ok()) << info.status().message();
  ASSERT_EQ(info->size(), 2u);
  EXPECT_NEAR(info->at(1).size_m.x(), 0.1, 1e-6);
  EXPECT_NEAR(info->at(1).diameter_m, std::sqrt(0.1 * 0.1 + 0.06 * 0.06 + 0.04 * 0.04), 1e-6);
  ASSERT_EQ(info->at(1).symmetries.size(), 1u);
  EXPECT_NEAR(info->at(1).symmetries[0].transform(0, 3), 0.001, 1e-12);
  ASSERT_EQ(info->at(2).symmetries.size(), 1u);
  EXPECT_EQ(info->at(2).symmetries[0].kind, Symmetry::Kind::kContinuous);
  EXPECT_TRUE(fs::exists(r->ModelPath(1)));
  EXPECT_TRUE(fs::exists(r->ModelPath(2)));
  auto cam = r->ReadCamera();
  ASSERT_TRUE(cam.ok()) << cam.status().message();
  EXPECT_EQ(cam->intrinsics.width, 64);
  fs::remove_all(root);
}

// Field names and units exactly as bop_toolkit docs/bop_datasets_format.md specifies.
TEST(BopTest, JsonFieldNamesAndUnitsAreBops) {
  const fs::path root = test_support::FreshTempDir("bop_fields");
  const SyntheticFrame f = MakeFrame();
  {
    auto w = BopWriter::Create(root.string(), "synth", "train");
    ASSERT_TRUE(w.ok());
    ASSERT_TRUE(w->AddModels(Models()).ok());
    ASSERT_TRUE(w->AddFrame(0, 0, f.view, f.gts, 0.1, &f.amodal).ok());
    ASSERT_TRUE(w->Finish().ok());
  }
  const fs::path ds = root / "synth";
  const fs::path sc = ds / "train" / "000000";
  for (const char* p : {"camera.json", "models/models_info.json", "models/obj_000001.ply",
                        "models/obj_000002.ply", "train/000000/scene_camera.json", "train/000000/scene_gt.json",
                        "train/000000/scene_gt_info.json", "train/000000/depth/000000.png",
                        "train/000000/rgb/000000.png", "train/000000/mask/000000_000000.png",
                        "train/000000/mask/000000_000001.png", "train/000000/mask_visib/000000_000001.png"}) {
    EXPECT_TRUE(fs::exists(ds / p)) << p;
  }
  const json cam = LoadJson(ds / "camera.json");
  for (const char* k : {"cx", "cy", "depth_scale", "fx", "fy", "height", "width"}) EXPECT_TRUE(cam.contains(k)) << k;
  EXPECT_EQ(cam.size(), 7u);

  const json sc_cam = LoadJson(sc / "scene_camera.json");
  const json& c0 = sc_cam.at("0");
  EXPECT_EQ(c0.size(), 4u);
  EXPECT_EQ(c0.at("cam_K").size(), 9u);
  EXPECT_DOUBLE_EQ(c0.at("cam_K")[0].get<double>(), 60.0);
  EXPECT_DOUBLE_EQ(c0.at("cam_K")[2].get<double>(), 31.5);
  EXPECT_DOUBLE_EQ(c0.at("cam_K")[8].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(c0.at("depth_scale").get<double>(), 0.1);
  EXPECT_EQ(c0.at("cam_R_w2c").size(), 9u);
  const Pose T_cam_world = f.view.T_world_cam.inverse();
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(c0.at("cam_t_w2c")[i].get<double>(), T_cam_world.translation()[i] * 1000.0, 1e-9);  // mm
  }

  const json gt = LoadJson(sc / "scene_gt.json");
  const json& g1 = gt.at("0").at(1);
  EXPECT_EQ(g1.size(), 3u);
  EXPECT_EQ(g1.at("obj_id").get<int>(), 2);
  EXPECT_NEAR(g1.at("cam_t_m2c")[2].get<double>(), 950.0, 1e-9);  // mm
  const Eigen::Matrix3d R = f.gts[1].T_cam_obj.linear();
  EXPECT_NEAR(g1.at("cam_R_m2c")[1].get<double>(), R(0, 1), 1e-15);  // row-major
  EXPECT_NEAR(g1.at("cam_R_m2c")[3].get<double>(), R(1, 0), 1e-15);

  const json info = LoadJson(sc / "scene_gt_info.json");
  const json& i0 = info.at("0").at(0);
  for (const char* k : {"bbox_obj", "bbox_visib", "px_count_all", "px_count_valid", "px_count_visib", "visib_fract"}) {
    EXPECT_TRUE(i0.contains(k)) << k;
  }
  EXPECT_TRUE(i0.at("px_count_all").is_number_integer());

  const json mi = LoadJson(ds / "models" / "models_info.json");
  const json& m1 = mi.at("1");
  for (const char* k : {"diameter", "min_x", "min_y", "min_z", "size_x", "size_y", "size_z", "symmetries_discrete"}) {
    EXPECT_TRUE(m1.contains(k)) << k;
  }
  EXPECT_NEAR(m1.at("size_x").get<double>(), 100.0, 1e-3);  // mm
  EXPECT_NEAR(m1.at("min_x").get<double>(), -50.0, 1e-3);
  EXPECT_EQ(m1.at("symmetries_discrete").at(0).size(), 16u);
  EXPECT_NEAR(m1.at("symmetries_discrete").at(0)[3].get<double>(), 1.0, 1e-9);  // 1 mm, row-major t_x
  const json& m2 = mi.at("2");
  EXPECT_FALSE(m2.contains("symmetries_discrete"));
  EXPECT_NEAR(m2.at("symmetries_continuous").at(0).at("offset")[2].get<double>(), 2.0, 1e-9);
  EXPECT_NEAR(m2.at("diameter").get<double>(), 100.0, 1e-3);

  // The model PLY is in millimetres.
  const std::string ply = ReadFile((ds / "models" / "obj_000001.ply").string()).value();
  EXPECT_EQ(ply.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  const size_t body = ply.find("end_header\n") + 11;
  float x0;
  std::memcpy(&x0, ply.data() + body, 4);
  EXPECT_NEAR(std::abs(x0), 50.0f, 1e-3);
  fs::remove_all(root);
}

TEST(BopTest, ExportedModelPlySaysItsUnitsAreMillimetres) {
  const fs::path root = test_support::FreshTempDir("bop_ply_units");
  {
    auto w = BopWriter::Create(root.string(), "synth", "train");
    ASSERT_TRUE(w.ok());
    ASSERT_TRUE(w->AddModels(Models()).ok());
    ASSERT_TRUE(w->Finish().ok());
  }
  const std::string ply = ReadFile((root / "synth" / "models" / "obj_000001.ply").string()).value();
  const std::string header = ply.substr(0, ply.find("end_header\n"));
  EXPECT_NE(header.find("(units: millimetres)"), std::string::npos) << header;
  EXPECT_EQ(header.find("(units: metres)"), std::string::npos) << header;
  fs::remove_all(root);
}

TEST(BopTest, WithoutAmodalMasksBboxObjComesFromTheModelProjection) {
  const fs::path root = test_support::FreshTempDir("bop_proj");
  SyntheticFrame f = MakeFrame();
  f.gts[0].px_count_all = 400;
  f.gts[1].px_count_all = 625;
  {
    auto w = BopWriter::Create(root.string(), "synth", "test");
    ASSERT_TRUE(w.ok());
    ASSERT_TRUE(w->AddModels(Models()).ok());
    ASSERT_TRUE(w->AddFrame(1, 2, f.view, f.gts).ok());
    ASSERT_TRUE(w->Finish().ok());
  }
  auto r = BopReader::Open((root / "synth").string(), "test");
  ASSERT_TRUE(r.ok());
  auto scene = r->ReadScene(1);
  ASSERT_TRUE(scene.ok()) << scene.status().message();
  const BopGtInfo& g = scene->images.at(2).gt_info[1];
  EXPECT_EQ(g.px_count_all, 625);
  EXPECT_EQ(g.px_count_valid, 624);
  // Ball of radius 5 cm at 0.95 m, f = 60 px: about 2 * 60 * 0.05 / 0.95 = 6.3 px wide, centred near
  // the projection of its centre (u = 31.5 + 60 * 0.03 / 0.95 = 33.4).
  EXPECT_NEAR(g.bbox_obj[2], 6, 1);
  EXPECT_NEAR(g.bbox_obj[0] + g.bbox_obj[2] / 2.0, 33.4, 1.0);
  EXPECT_FALSE(fs::exists(root / "synth" / "test" / "000001" / "mask"));
  fs::remove_all(root);
}

TEST(BopTest, SecondRunKeepsEarlierFramesAndReplacesSameImage) {
  const fs::path root = test_support::FreshTempDir("bop_merge");
  const SyntheticFrame f = MakeFrame();
  for (int run = 0; run < 2; ++run) {
    auto w = BopWriter::Create(root.string(), "synth", "test");
    ASSERT_TRUE(w.ok()) << w.status().message();
    ASSERT_TRUE(w->AddFrame(0, run, f.view, f.gts, 0.1, &f.amodal).ok());
    ASSERT_TRUE(w->AddFrame(0, 5, f.view, {f.gts[run]}, 0.1).ok());
    ASSERT_TRUE(w->Finish().ok());
  }
  auto r = BopReader::Open((root / "synth").string(), "test");
  ASSERT_TRUE(r.ok());
  auto scene = r->ReadScene(0);
  ASSERT_TRUE(scene.ok()) << scene.status().message();
  EXPECT_EQ(scene->images.size(), 3u);  // 0, 1, 5
  ASSERT_EQ(scene->images.at(5).gt.size(), 1u);
  EXPECT_EQ(scene->images.at(5).gt[0].obj_id, 2);  // replaced by run 1
  fs::remove_all(root);
}

TEST(BopTest, BadFramesAreRejected) {
  const fs::path root = test_support::FreshTempDir("bop_badframe");
  auto w = BopWriter::Create(root.string(), "synth", "test");
  ASSERT_TRUE(w.ok());
  SyntheticFrame f = MakeFrame();
  // 7 m does not fit 16 bits at 0.1 mm.
  f.view.depth.at(0, 0) = 7.0f;
  Status s = w->AddFrame(0, 0, f.view, f.gts);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("depth_scale"), std::string::npos) << s.message();
  EXPECT_TRUE(w->AddFrame(0, 0, f.view, f.gts, 1.0).ok());  // 1 mm units reach 65 m
  auto g = f.gts;
  g[0].obj_id = 0;
  EXPECT_FALSE(w->AddFrame(0, 1, f.view, g).ok());
  ASSERT_TRUE(w->AddModels(Models()).ok());
  g[0].obj_id = 9;
  EXPECT_NE(w->AddFrame(0, 1, f.view, g).message().find("obj_id 9"), std::string::npos);
  f.view.rgb = RgbImage(3, 3, 3);
  EXPECT_FALSE(w->AddFrame(0, 1, f.view, f.gts).ok());
  EXPECT_FALSE(BopWriter::Create(root.string(), "../x", "test").ok());
  fs::remove_all(root);
}

TEST(BopTest, MalformedJsonGivesErrorNamingFileAndKey) {
  const fs::path root = test_support::FreshTempDir("bop_badjson");
  const SyntheticFrame f = MakeFrame();
  {
    auto w = BopWriter::Create(root.string(), "synth", "test");
    ASSERT_TRUE(w.ok());
    ASSERT_TRUE(w->AddModels(Models()).ok());
    ASSERT_TRUE(w->AddFrame(0, 0, f.view, f.gts).ok());
    ASSERT_TRUE(w->Finish().ok());
  }
  const fs::path ds = root / "synth";
  const std::string gt_path = (ds / "test" / "000000" / "scene_gt.json").string();
  const std::string cam_path = (ds / "test" / "000000" / "scene_camera.json").string();
  const std::string good_gt = ReadFile(gt_path).value();
  const std::string good_cam = ReadFile(cam_path).value();
  auto r = BopReader::Open(ds.string(), "test");
  ASSERT_TRUE(r.ok());
  struct Case {
    std::string file, contents, expect;
  };
  const std::vector<Case> cases = {
      {gt_path, "{\"0\": [ {\"obj_id\": 1, ", "JSON parse error"},
      {gt_path, "{\"0\": [{\"obj_id\": 1, \"cam_R_m2c\": [1,0,0,0,1,0,0,0], \"cam_t_m2c\": [0,0,1]}]}",
       "\"0\"[0].cam_R_m2c: expected an array of 9 numbers"},
      {gt_path, "{\"0\": [{\"obj_id\": 1, \"cam_R_m2c\": [1,0,0,0,1,0,0,0,1]}]}", "\"0\"[0]: missing key 'cam_t_m2c'"},
      {gt_path, "{\"0\": [{\"obj_id\": \"one\", \"cam_R_m2c\": [1,0,0,0,1,0,0,0,1], \"cam_t_m2c\": [0,0,1]}]}",
       "\"0\"[0].obj_id: expected an integer"},
      {gt_path, "{\"0\": [{\"obj_id\": 1, \"cam_R_m2c\": [2,0,0,0,1,0,0,0,1], \"cam_t_m2c\": [0,0,1]}]}",
       "not a rotation"},
      {gt_path, "{\"9\": []}", "\"9\": image has no entry in scene_camera.json"},
      {gt_path, "{\"x\": []}", "key \"x\" is not a non-negative integer id"},
      {gt_path, "[]", "top level: expected an object"},
      {cam_path, "{\"0\": {\"cam_K\": [60,0,31.5,0,60,23.5,0,0,1]}}", "\"0\": missing key 'depth_scale'"},
      {cam_path, "{\"0\": {\"cam_K\": [60,0,31.5,0,60,23.5,0,0,1], \"depth_scale\": 0.1, \"cam_R_w2c\": [1,0,0,0,1,0,0,0,1]}}",
       "cam_R_w2c and cam_t_w2c must be given together"},
  };
  for (const Case& c : cases) {
    ASSERT_TRUE(WriteFileAtomic(c.file, c.contents).ok());
    const auto s = r->ReadScene(0);
    ASSERT_FALSE(s.ok()) << c.contents;
    EXPECT_NE(s.status().message().find(c.file), std::string::npos) << s.status().message();
    EXPECT_NE(s.status().message().find(c.expect), std::string::npos) << s.status().message();
    ASSERT_TRUE(WriteFileAtomic(gt_path, good_gt).ok());
    ASSERT_TRUE(WriteFileAtomic(cam_path, good_cam).ok());
  }
  ASSERT_TRUE(r->ReadScene(0).ok());
  const std::string info_path = (ds / "models" / "models_info.json").string();
  ASSERT_TRUE(WriteFileAtomic(info_path, "{\"1\": {\"diameter\": 10, \"min_x\": 0}}").ok());
  const auto mi = r->ReadModelsInfo();
  ASSERT_FALSE(mi.ok());
  EXPECT_NE(mi.status().message().find(info_path + ": \"1\": missing key 'size_x'"), std::string::npos)
      << mi.status().message();
  // A corrupt depth PNG is an error naming it.
  const std::string depth = (ds / "test" / "000000" / "depth" / "000000.png").string();
  ASSERT_TRUE(WriteFileAtomic(depth, "not a png").ok());
  auto scene = r->ReadScene(0);
  ASSERT_TRUE(scene.ok());
  const auto fr = r->ReadFrame(*scene, 0);
  ASSERT_FALSE(fr.ok());
  EXPECT_NE(fr.status().message().find(depth), std::string::npos) << fr.status().message();
  EXPECT_EQ(r->ReadFrame(*scene, 42).status().code(), StatusCode::kNotFound);
  EXPECT_EQ(BopReader::Open(ds.string(), "nosuchsplit").status().code(), StatusCode::kNotFound);
  fs::remove_all(root);
}

}  // namespace
}  // namespace perceptbench
