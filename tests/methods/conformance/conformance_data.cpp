#include "tests/methods/conformance/conformance_data.h"

#include <cstdlib>
#include <memory>

#include "datasets/core/rng.h"
#include "datasets/procedural/cad_library.h"
#include "renderers/osmesa/osmesa_renderer.h"
#include "renderers/views/organized_cloud.h"
#include "renderers/views/view_sampling.h"

namespace perceptbench::testing {
namespace {

constexpr uint64_t kSeed = 1;
constexpr double kRadiusM = 0.8;  // camera distance to the object centre, metres

Result<ClassificationData> Render() {
  setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);  // llvmpipe on the calling thread (reliability.md 1.4)
  PB_ASSIGN_OR_RETURN(std::unique_ptr<Renderer> renderer, CreateOsmesaRenderer());
  const CameraIntrinsics intrinsics = CameraIntrinsics::KinectV1(320, 240);

  ViewSamplingParams train_views;
  train_views.kind = ViewKind::kIcosahedronVertices;
  train_views.subdivision_level = 1;
  train_views.radius_m = kRadiusM;
  ViewSamplingParams test_views = train_views;
  test_views.kind = ViewKind::kIcosahedronFaces;
  test_views.subdivision_level = 0;
  PB_ASSIGN_OR_RETURN(const std::vector<Pose> train_poses, SampleViews(train_views));
  PB_ASSIGN_OR_RETURN(const std::vector<Pose> test_poses, SampleViews(test_views));

  RenderOptions options;
  options.rgb = true;
  options.mask = false;

  ClassificationData data;
  // Ball, torus and bowl: with the defaults pcl_vfh_nn separates them from every one of the 20
  // icosahedron-face directions with a nearest-other-class distance >= 3.5 x the nearest-same-class
  // one. (A box is a poor conformance shape for VFH: its planar faces give spiky histograms and
  // 8 of 20 side views go to the cone.)
  for (const std::string category : {"ball", "torus", "bowl"}) {
    PB_ASSIGN_OR_RETURN(const CadModel model, procedural::MakeCadModel(category, 0, kSeed));
    PB_ASSIGN_OR_RETURN(const MeshHandle mesh, renderer->Upload(*model.mesh));
    data.labels.push_back(model.category);
    auto render = [&](const Pose& T_obj_cam, const std::string& id) -> Result<LabeledSample> {
      PB_ASSIGN_OR_RETURN(const RenderedView view,
                          renderer->Render(intrinsics, T_obj_cam, {RenderItem{mesh, Pose::Identity(), 1}}, options));
      LabeledSample s;
      s.label = model.category;
      s.sample.id = id;
      s.sample.cloud = std::make_shared<const pcl::PointCloud<pcl::PointXYZRGB>>(ToOrganizedCloud(view));
      s.sample.intrinsics = intrinsics;
      s.sample.seed = StreamSeed(kSeed, id, "method");
      return s;
    };
    for (size_t i = 0; i < train_poses.size(); ++i) {
      PB_ASSIGN_OR_RETURN(LabeledSample s, render(train_poses[i], model.id + "/train_" + std::to_string(i)));
      data.training.push_back(std::move(s));
    }
    for (size_t i : {0u, 7u, 13u}) {  // three held-out directions per model
      PB_ASSIGN_OR_RETURN(LabeledSample s, render(test_poses[i], model.id + "/test_" + std::to_string(i)));
      data.held_out.push_back(std::move(s));
    }
  }
  return data;
}

}  // namespace

const Result<ClassificationData>& ClassificationConformanceData() {
  static const Result<ClassificationData> data = Render();
  return data;
}

}  // namespace perceptbench::testing
