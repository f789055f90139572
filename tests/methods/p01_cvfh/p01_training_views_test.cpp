// p01 training-side additions: symmetric duplicate views kept once (paper Sec. IV-A; a cylinder's 42
// icosahedron views collapse), the symmetry pose test, and the 1-NN classifier rows p01_cvfh_nn /
// p01_vfh_nn / p01_esf_nn on a separable toy set (cylinder vs book), with and without an extraction cache.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "datasets/procedural/cad_library.h"
#include "methods/api/extraction_cache.h"
#include "methods/p01_cvfh/p01_classifier.h"
#include "methods/p01_cvfh/p01_recognizer.h"
#include "methods/p01_cvfh/view_symmetry.h"
#include "methods/register_builtin.h"
#include "renderers/osmesa/osmesa_renderer.h"
#include "renderers/views/organized_cloud.h"
#include "renderers/views/view_sampling.h"
#include "tests/support/test_support.h"

namespace perceptbench::p01 {
namespace {

using test_support::kPi;

/// Views of `category` variant 0 from an icosahedron (vertices or faces) at 0.8 m, 320 x 240.
struct Views {
  CadModel model;
  std::vector<TrainingView> views;
};
Result<Views> RenderViews(const std::string& category, ViewKind kind, int level) {
  setenv("LP_NUM_THREADS", "0", 0);
  PB_ASSIGN_OR_RETURN(auto renderer, CreateOsmesaRenderer());
  Views out;
  PB_ASSIGN_OR_RETURN(out.model, procedural::MakeCadModel(category, 0, 1));
  PB_ASSIGN_OR_RETURN(const MeshHandle mesh, renderer->Upload(*out.model.mesh));
  ViewSamplingParams vs;
  vs.kind = kind;
  vs.subdivision_level = level;
  vs.radius_m = 0.8;
  PB_ASSIGN_OR_RETURN(const auto poses, SampleViews(vs));
  RenderOptions options;
  options.rgb = false;
  options.mask = false;
  for (size_t i = 0; i < poses.size(); ++i) {
    PB_ASSIGN_OR_RETURN(const RenderedView view, renderer->Render(CameraIntrinsics::KinectV1(320, 240), poses[i],
                                                                  {RenderItem{mesh, Pose::Identity(), 1}}, options));
    Sample s;
    s.id = out.model.id + "/" + ToString(kind) + "_" + std::to_string(i);
    s.cloud = std::make_shared<const pcl::PointCloud<pcl::PointXYZRGB>>(ToOrganizedCloud(view));
    out.views.push_back(TrainingView{out.model.id, std::move(s), poses[i].inverse()});
  }
  return out;
}

TEST(P01ViewSymmetryTest, RelatesCamerasBySymmetriesUpToRoll) {
  const Pose a = LookAt(Eigen::Vector3d(0.6, 0.2, 0.5), Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  const Eigen::Isometry3d about_z(Eigen::AngleAxisd(0.65, Eigen::Vector3d::UnitZ()));
  const Eigen::Isometry3d roll(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()));  // about the optical axis
  const Pose b = about_z * a * roll;
  Symmetry z_axis;
  z_axis.kind = Symmetry::Kind::kContinuous;
  EXPECT_TRUE(ViewsRelatedBySymmetry(a, b, {z_axis}, 1e-3));
  EXPECT_FALSE(ViewsRelatedBySymmetry(a, b, {}, 1e-3));  // no symmetry: never
  Symmetry x_axis = z_axis;
  x_axis.axis = Eigen::Vector3d::UnitX();
  EXPECT_FALSE(ViewsRelatedBySymmetry(a, b, {x_axis}, 1e-3));
  // A half turn about x (discrete) maps a camera above to one below.
  Symmetry flip;
  flip.transform = Eigen::Affine3d(Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX())).matrix();
  const Pose below = Eigen::Isometry3d(flip.transform) * a;
  EXPECT_TRUE(ViewsRelatedBySymmetry(a, below, {flip}, 1e-3));
  EXPECT_FALSE(ViewsRelatedBySymmetry(a, below, {z_axis}, 1e-3));
  // A ball (two non-parallel axes): any camera at the same distance looking at the centre.
  const Eigen::Vector3d eye = Eigen::Vector3d(-0.1, 0.7, -0.3).normalized() * Eigen::Vector3d(0.6, 0.2, 0.5).norm();
  const Pose other = LookAt(eye, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  const Pose scaled = LookAt(1.5 * eye, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  EXPECT_TRUE(ViewsRelatedBySymmetry(a, other, {z_axis, x_axis}, 1e-3));
  EXPECT_FALSE(ViewsRelatedBySymmetry(a, scaled, {z_axis, x_axis}, 1e-3));
}

TEST(P01SymmetricViewsTest, CylinderViewsCollapseAndAsymmetricModelsKeepAll) {
  auto cylinder = RenderViews("cylinder", ViewKind::kIcosahedronVertices, 1);
  ASSERT_TRUE(cylinder.ok()) << "rendering failed (OSMesa is required): " << cylinder.status().message();
  ASSERT_EQ(cylinder.value().views.size(), 42u);
  PoseTrainingSet training{{cylinder.value().model}, cylinder.value().views};

  P01Params p;
  P01Recognizer dedup(p);
  ASSERT_TRUE(dedup.Train(training).ok());
  const size_t removed = dedup.RemovedSymmetricViews();
  const size_t kept = dedup.DatabaseSize().first;
  std::cout << "cylinder: " << kept << " of 42 views kept, " << removed << " symmetric duplicates removed\n";
  EXPECT_EQ(kept + removed, 42u);
  EXPECT_GE(removed, 21u);  // most of the 42 views differ only by a rotation about the axis
  EXPECT_GE(kept, 3u);

  p.remove_symmetric_views = false;
  P01Recognizer all(p);
  ASSERT_TRUE(all.Train(training).ok());
  EXPECT_EQ(all.RemovedSymmetricViews(), 0u);
  EXPECT_EQ(all.DatabaseSize().first, 42u);

  // Without declared symmetries nothing is removed, however alike the views look.
  training.models[0].symmetries.clear();
  P01Recognizer none(P01Params{});
  ASSERT_TRUE(none.Train(training).ok());
  EXPECT_EQ(none.RemovedSymmetricViews(), 0u);

  // The reduced database still recognises a held-out view of the cylinder.
  auto test_views = RenderViews("cylinder", ViewKind::kIcosahedronFaces, 0);
  ASSERT_TRUE(test_views.ok());
  const RecognitionResult r = dedup.Recognize(test_views.value().views[3].view);
  ASSERT_TRUE(r.status.ok()) << r.status.message();
  ASSERT_FALSE(r.hypotheses.empty());
  EXPECT_EQ(r.hypotheses.front().model_id, cylinder.value().model.id);
}

TEST(P01NnClassifierTest, SeparatesTwoShapes) {
  auto cyl = RenderViews("cylinder", ViewKind::kIcosahedronVertices, 0);
  ASSERT_TRUE(cyl.ok()) << "rendering failed (OSMesa is required): " << cyl.status().message();
  auto book = RenderViews("book", ViewKind::kIcosahedronVertices, 0);
  ASSERT_TRUE(book.ok());
  std::vector<LabeledSample> training;
  for (const auto& v : cyl.value().views) training.push_back({v.view, "cylinder"});
  for (const auto& v : book.value().views) training.push_back({v.view, "book"});
  auto cyl_test = RenderViews("cylinder", ViewKind::kIcosahedronFaces, 0);
  auto book_test = RenderViews("book", ViewKind::kIcosahedronFaces, 0);
  ASSERT_TRUE(cyl_test.ok() && book_test.ok());

  Registries registries;
  RegisterBuiltinMethods(registries);
  for (const char* name : {"p01_cvfh_nn", "p01_vfh_nn", "p01_esf_nn"}) {
    auto m = registries.classifiers.Create(name, nlohmann::json::object());
    ASSERT_TRUE(m.ok()) << name << ": " << m.status().message();
    EXPECT_EQ(m.value()->Name(), name);
    EXPECT_FALSE(m.value()->Classify(cyl_test.value().views[0].view).status.ok());  // not trained
    ASSERT_TRUE(m.value()->Train(training).ok()) << name;
    // The same classifier with its descriptor sets served from an extraction cache ranks identically.
    auto cached = registries.classifiers.Create(name, nlohmann::json::object());
    ASSERT_TRUE(cached.ok());
    auto cache = std::make_shared<ExtractionCache>();
    ASSERT_TRUE(HandExtractionCache(cached.value().get(), cache)) << name;
    ASSERT_TRUE(cached.value()->Train(training).ok()) << name;
    EXPECT_EQ(cache->misses(), training.size()) << name;
    int correct = 0, total = 0;
    for (const auto* set : {&cyl_test.value(), &book_test.value()}) {
      const std::string label = set == &cyl_test.value() ? "cylinder" : "book";
      for (size_t i = 0; i < set->views.size(); i += 4) {
        const ClassificationResult r = m.value()->Classify(set->views[i].view);
        ASSERT_TRUE(r.status.ok()) << name << ": " << r.status.message();
        ASSERT_EQ(r.ranking.size(), 2u);
        EXPECT_LE(r.ranking[0].distance, r.ranking[1].distance);
        EXPECT_FALSE(r.ranking[0].nearest_id.empty());
        const ClassificationResult c = cached.value()->Classify(set->views[i].view);
        ASSERT_TRUE(c.status.ok()) << name << ": " << c.status.message();
        ASSERT_EQ(c.ranking.size(), r.ranking.size());
        for (size_t k = 0; k < r.ranking.size(); ++k) {
          EXPECT_EQ(c.ranking[k].label, r.ranking[k].label) << name;
          EXPECT_EQ(c.ranking[k].score, r.ranking[k].score) << name;  // bit-identical
          EXPECT_EQ(c.ranking[k].nearest_id, r.ranking[k].nearest_id) << name;
        }
        correct += r.TopLabel() == label ? 1 : 0;
        ++total;
      }
    }
    std::cout << name << ": " << correct << "/" << total << " held-out views right\n";
    EXPECT_GE(correct, total - 1) << name;
  }
  EXPECT_FALSE(registries.classifiers.Create("p01_cvfh_nn", nlohmann::json{{"voxel_leaf_m", -1}}).ok());
}

}  // namespace
}  // namespace perceptbench::p01
