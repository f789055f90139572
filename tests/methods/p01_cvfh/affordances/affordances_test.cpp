#include "methods/p01_cvfh/affordances/affordances.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "datasets/procedural/cad_library.h"

namespace perceptbench::p01 {
namespace {

// Camera looking horizontally at the table: camera y is down, so the table's "up" is -y in the camera.
const Eigen::Vector3d kUpCam(0, -1, 0);

// Rotation model -> camera for a model whose frame is rotated by R_world_obj in a world with z up,
// seen by a camera whose axes are world (x, -z, y) (x right, y down, z forward).
Eigen::Matrix3d CamFromWorld() {
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  return R;
}

Eigen::Matrix3d About(const Eigen::Vector3d& axis, double deg) {
  return Eigen::AngleAxisd(deg * M_PI / 180, axis.normalized()).toRotationMatrix();
}

bool Has(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

class AffordancesTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto labels = LoadAffordanceLabels();
    ASSERT_TRUE(labels.ok()) << labels.status().message();
    labels_ = new AffordanceLabels(*labels);
  }
  static void TearDownTestSuite() { delete labels_; }

  AffordanceModel Build(const std::string& category) {
    auto model = procedural::MakeCadModel(category, 0, 1);
    EXPECT_TRUE(model.ok());
    const ModelAffordanceLabels* l = labels_->Find(*model);
    EXPECT_NE(l, nullptr) << category;
    auto am = BuildAffordanceModel(*model, *l);
    EXPECT_TRUE(am.ok()) << am.status().message();
    return am.ok() ? *am : AffordanceModel{};
  }
  static AffordanceLabels* labels_;
};
AffordanceLabels* AffordancesTest::labels_ = nullptr;

TEST_F(AffordancesTest, DataFileLabelsEveryStablePoseOfThePaperObjects) {
  for (const char* c : {"cylinder", "ball", "book", "open_box", "mug", "bowl"}) {
    const AffordanceModel m = Build(c);
    EXPECT_FALSE(m.planes.empty()) << c;
    for (const auto& a : m.affordances) EXPECT_TRUE(Has(labels_->vocabulary, a)) << c << " " << a;
  }
  for (const auto& a : labels_->vocabulary) EXPECT_TRUE(Has(PaperAffordances(), a)) << a;
}

TEST_F(AffordancesTest, MugUprightContainsLiquidUpsideDownIsStackable) {
  const AffordanceModel mug = Build("mug");
  const Eigen::Matrix3d R_upright = CamFromWorld() * About(Eigen::Vector3d::UnitZ(), 37);
  const AffordanceRetrieval up = RetrieveAffordances(mug, R_upright, kUpCam);
  EXPECT_EQ(up.pose_class, "upright");
  EXPECT_TRUE(Has(up.usable, "liquid_containment"));
  EXPECT_TRUE(Has(up.usable, "containment"));
  EXPECT_TRUE(Has(up.hidden, "stackable_onto"));
  EXPECT_LT(up.support_angle_deg, 5.0);

  const Eigen::Matrix3d R_down = CamFromWorld() * About(Eigen::Vector3d::UnitX(), 180);
  const AffordanceRetrieval down = RetrieveAffordances(mug, R_down, kUpCam);
  EXPECT_EQ(down.pose_class, "upside_down");
  EXPECT_TRUE(Has(down.usable, "stackable_onto"));
  EXPECT_TRUE(Has(down.hidden, "liquid_containment"));
  // Manipulation hint: turn it upright (about 180 degrees) to use liquid containment.
  bool hinted = false;
  for (const auto& h : down.hints) {
    if (h.affordance != "liquid_containment") continue;
    hinted = true;
    EXPECT_EQ(h.target_pose_class, "upright");
    EXPECT_GT(h.rotation_deg, 170.0);
    EXPECT_LT(h.free_face_normal_obj.z(), -0.95);  // the bottom must stay free for the release
  }
  EXPECT_TRUE(hinted);
}

TEST_F(AffordancesTest, PoseMatchingNoStablePlaneHidesAllPoseDependentOnes) {
  const AffordanceModel mug = Build("mug");
  const Eigen::Matrix3d R_tilted = CamFromWorld() * About(Eigen::Vector3d::UnitY(), -135);  // on its rim edge, away from the handle
  const AffordanceRetrieval r = RetrieveAffordances(mug, R_tilted, kUpCam);
  EXPECT_EQ(r.stable_plane, -1);
  EXPECT_EQ(r.pose_class, "");
  EXPECT_EQ(r.hidden, mug.pose_dependent);
  EXPECT_TRUE(r.usable.empty());  // every mug affordance is pose dependent
}

TEST_F(AffordancesTest, CylinderRollsOnlyLying) {
  const AffordanceModel cyl = Build("cylinder");
  ASSERT_EQ(cyl.planes.size(), 2u);
  const AffordanceRetrieval standing = RetrieveAffordances(cyl, CamFromWorld(), kUpCam);
  EXPECT_EQ(standing.pose_class, "standing");
  EXPECT_TRUE(Has(standing.hidden, "rollable"));
  EXPECT_TRUE(Has(standing.usable, "stackable_onto"));
  // Lying on its side at an arbitrary roll about its own axis: still the "lying" pose.
  const Eigen::Matrix3d lying = CamFromWorld() * About(Eigen::Vector3d::UnitY(), 90) * About(Eigen::Vector3d::UnitZ(), 23);
  const AffordanceRetrieval l = RetrieveAffordances(cyl, lying, kUpCam);
  EXPECT_EQ(l.pose_class, "lying");
  EXPECT_TRUE(Has(l.usable, "rollable"));
  EXPECT_TRUE(Has(l.hidden, "stackable_onto"));
  // Upside down is the same stable pose as standing (symmetric duplicate removed).
  const AffordanceRetrieval flipped = RetrieveAffordances(cyl, CamFromWorld() * About(Eigen::Vector3d::UnitX(), 180), kUpCam);
  EXPECT_EQ(flipped.stable_plane, standing.stable_plane);
}

TEST_F(AffordancesTest, BallAffordancesDoNotDependOnPose) {
  const AffordanceModel ball = Build("ball");
  const AffordanceRetrieval r =
      RetrieveAffordances(ball, CamFromWorld() * About(Eigen::Vector3d(1, 2, 3), 77), kUpCam);
  EXPECT_GE(r.stable_plane, 0);
  EXPECT_TRUE(Has(r.usable, "rollable"));
  EXPECT_TRUE(Has(r.usable, "unstable"));
  EXPECT_TRUE(r.hidden.empty());
}

TEST(AffordanceLabelsParseTest, RejectsBadFilesNamingTheKey) {
  const std::string ok = R"({"affordances": ["rollable"], "models": {"m": {"affordances": ["rollable"],
      "pose_dependent": ["rollable"], "stable_poses": [{"name": "a", "axis": [0,0,1], "angle_ranges_deg": [[0,180]],
      "usable": ["rollable"]}]}}})";
  EXPECT_TRUE(ParseAffordanceLabels(ok, "t.json").ok());
  struct Bad {
    std::string text, needle;
  };
  for (const Bad& b : {Bad{R"({"affordances": [], "models": {}, "x": 1})", "x: unknown key"},
                       Bad{R"({"affordances": ["rollable"], "models": {"m": {"affordances": ["fly"],
                           "stable_poses": [{"name": "a", "axis": [0,0,1], "angle_ranges_deg": [[0,180]]}]}}})",
                           "fly"},
                       Bad{R"({"affordances": ["rollable"], "models": {"m": {"affordances": ["rollable"],
                           "stable_poses": [{"name": "a", "axis": [0,0,1], "angle_ranges_deg": [[0,180]],
                           "usable": ["rollable"]}]}}})",
                           "usable"},
                       Bad{R"({"affordances": ["rollable"], "models": {"m": {"affordances": ["rollable"],
                           "stable_poses": [{"name": "a", "axis": [0,0,0], "angle_ranges_deg": [[0,180]]}]}}})",
                           "axis"},
                       Bad{R"({"affordances": ["rollable"], "models": {"m": {"affordances": ["rollable"],
                           "stable_poses": [{"name": "a", "axis": [0,0,1], "angle_ranges_deg": [[90,10]]}]}}})",
                           "angle_ranges_deg"},
                       Bad{"not json", "parse error"}}) {
    auto r = ParseAffordanceLabels(b.text, "t.json");
    ASSERT_FALSE(r.ok()) << b.text;
    EXPECT_NE(r.status().message().find(b.needle), std::string::npos) << r.status().message();
    EXPECT_NE(r.status().message().find("t.json"), std::string::npos) << r.status().message();
  }
}

TEST(AffordanceLabelsParseTest, UnlabelledStablePoseIsAnError) {
  auto labels = ParseAffordanceLabels(R"({"affordances": ["containment"], "models": {"mug": {"affordances":
      ["containment"], "pose_dependent": ["containment"], "stable_poses": [{"name": "upright", "axis": [0,0,1],
      "angle_ranges_deg": [[150,180]], "usable": ["containment"]}]}}})",
                                      "t.json");
  ASSERT_TRUE(labels.ok()) << labels.status().message();
  auto mug = procedural::MakeCadModel("mug", 0, 1);
  ASSERT_TRUE(mug.ok());
  auto am = BuildAffordanceModel(*mug, labels->models.at("mug"));
  ASSERT_FALSE(am.ok());
  EXPECT_NE(am.status().message().find("unlabelled stable pose"), std::string::npos) << am.status().message();
}

}  // namespace
}  // namespace perceptbench::p01
