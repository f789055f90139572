#include "tests/methods/conformance/conformance_data.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstdlib>
#include <limits>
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

Result<ConformanceData> Render() {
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

  ConformanceData data;
  // Ball, torus, bowl and mug: with its defaults pcl_vfh_nn classifies all 20 icosahedron-face
  // directions of each correctly (closest other class >= 1.19 x the closest same-class distance;
  // >= 1.9 x for the held-out views used here). The mug (no symmetry) gives the pose suite a
  // rotation to check. (A box is a poor conformance shape for VFH: its planar faces give spiky
  // histograms and 8 of 20 side views go to a cone.)
  for (const std::string category : {"ball", "torus", "bowl", "mug"}) {
    PB_ASSIGN_OR_RETURN(const CadModel model, procedural::MakeCadModel(category, 0, kSeed));
    PB_ASSIGN_OR_RETURN(const MeshHandle mesh, renderer->Upload(*model.mesh));
    data.models.push_back(model);
    data.labels.push_back(model.category);
    // The object sits at the world origin, so T_world_cam = T_obj_cam and T_cam_obj is its inverse.
    auto render = [&](const Pose& T_obj_cam, const std::string& id) -> Result<ConformanceView> {
      PB_ASSIGN_OR_RETURN(const RenderedView view,
                          renderer->Render(intrinsics, T_obj_cam, {RenderItem{mesh, Pose::Identity(), 1}}, options));
      ConformanceView v;
      v.model_id = model.id;
      v.T_cam_obj = T_obj_cam.inverse();
      v.labeled.label = model.category;
      v.labeled.sample.id = id;
      v.labeled.sample.cloud = std::make_shared<const pcl::PointCloud<pcl::PointXYZRGB>>(ToOrganizedCloud(view));
      v.labeled.sample.intrinsics = intrinsics;
      v.labeled.sample.seed = StreamSeed(kSeed, id, "method");
      return v;
    };
    for (size_t i = 0; i < train_poses.size(); ++i) {
      PB_ASSIGN_OR_RETURN(ConformanceView v, render(train_poses[i], model.id + "/train_" + std::to_string(i)));
      data.training.push_back(std::move(v));
    }
    for (size_t i : {0u, 7u, 13u}) {  // three held-out directions per model (above, level, below)
      PB_ASSIGN_OR_RETURN(ConformanceView v, render(test_poses[i], model.id + "/test_" + std::to_string(i)));
      data.held_out.push_back(std::move(v));
    }
  }
  return data;
}

}  // namespace

std::vector<LabeledSample> ConformanceData::TrainingSamples() const {
  std::vector<LabeledSample> samples;
  for (const ConformanceView& v : training) samples.push_back(v.labeled);
  return samples;
}

PoseTrainingSet ConformanceData::PoseTraining() const {
  PoseTrainingSet set;
  set.models = models;
  for (const ConformanceView& v : training) set.views.push_back(TrainingView{v.model_id, v.labeled.sample, v.T_cam_obj});
  return set;
}

const Result<ConformanceData>& ConformanceViews() {
  static const Result<ConformanceData> data = Render();
  return data;
}

const Registries& BuiltinRegistries() {
  static const Registries* registries = [] {
    auto* r = new Registries();
    RegisterBuiltinMethods(*r);
    return r;
  }();
  return *registries;
}

Sample CloudSample(const std::string& id, pcl::PointCloud<pcl::PointXYZRGB> cloud) {
  Sample s;
  s.id = id;
  s.cloud = std::make_shared<const pcl::PointCloud<pcl::PointXYZRGB>>(std::move(cloud));
  return s;
}

Sample SphereCapSample() {
  pcl::PointCloud<pcl::PointXYZRGB> cloud;
  for (float x = -0.04f; x <= 0.04f; x += 0.002f) {
    for (float y = -0.04f; y <= 0.04f; y += 0.002f) {
      const float h = 0.04f * 0.04f - x * x - y * y;
      if (h <= 0) continue;
      pcl::PointXYZRGB p;
      p.x = x;
      p.y = y;
      p.z = 0.8f - std::sqrt(h);
      cloud.push_back(p);
    }
  }
  return CloudSample("sphere_cap", cloud);
}

std::vector<Sample> UnusableSamples() {
  std::vector<Sample> samples;
  Sample null_cloud;
  null_cloud.id = "null_cloud";
  samples.push_back(null_cloud);
  samples.push_back(CloudSample("empty_cloud", {}));
  {
    pcl::PointCloud<pcl::PointXYZRGB> nan(16, 12);  // organized, every point NaN, is_dense claims true
    const float q = std::numeric_limits<float>::quiet_NaN();
    for (auto& p : nan) p.x = p.y = p.z = q;
    nan.is_dense = true;
    samples.push_back(CloudSample("nan_only_organized", nan));
  }
  {
    pcl::PointCloud<pcl::PointXYZRGB> inf;
    pcl::PointXYZRGB p;
    p.x = std::numeric_limits<float>::infinity();
    p.y = 0.0f;
    p.z = 1.0f;
    for (int i = 0; i < 50; ++i) inf.push_back(p);
    samples.push_back(CloudSample("infinite_only", inf));
  }
  {
    pcl::PointCloud<pcl::PointXYZRGB> one;
    pcl::PointXYZRGB p;
    p.x = 0.01f;
    p.y = -0.02f;
    p.z = 0.8f;
    one.push_back(p);
    samples.push_back(CloudSample("single_point", one));
    pcl::PointCloud<pcl::PointXYZRGB> same;
    for (int i = 0; i < 200; ++i) same.push_back(p);  // 200 copies of one point: no surface
    samples.push_back(CloudSample("one_point_repeated", same));
  }
  return samples;
}

}  // namespace perceptbench::testing
