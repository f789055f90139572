#include "tests/methods/p01_cvfh/p01_validation_views.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <random>

#include "datasets/core/rng.h"
#include "datasets/procedural/cad_library.h"
#include "renderers/osmesa/osmesa_renderer.h"
#include "renderers/sensors/kinect_model.h"
#include "renderers/views/organized_cloud.h"
#include "renderers/views/view_sampling.h"

namespace perceptbench::testing {
namespace {

constexpr double kMinDistanceM = 0.7, kMaxDistanceM = 1.2;

/// A uniform unit vector.
Eigen::Vector3d UniformDirection(Rng& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  for (;;) {
    const Eigen::Vector3d v(g(rng), g(rng), g(rng));
    if (v.norm() > 1e-6) return v.normalized();
  }
}

/// The finite points of `view` as a dense sample cloud.
std::shared_ptr<const pcl::PointCloud<pcl::PointXYZRGB>> FiniteValidationPoints(const RenderedView& view) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGB>>();
  for (const auto& p : ToOrganizedCloud(view)) {
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) cloud->push_back(p);
  }
  cloud->width = cloud->size();
  cloud->height = 1;
  cloud->is_dense = true;
  return cloud;
}

Result<P01ValidationSet> RenderValidationSet(int views_per_model) {
  setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);  // llvmpipe on the calling thread (reliability.md 1.4)
  PB_ASSIGN_OR_RETURN(std::unique_ptr<Renderer> renderer, CreateOsmesaRenderer());
  const CameraIntrinsics K = CameraIntrinsics::KinectV1(640, 480);
  ViewSamplingParams train_views;
  train_views.kind = ViewKind::kIcosahedronVertices;
  train_views.subdivision_level = 1;
  train_views.radius_m = 1.0;
  PB_ASSIGN_OR_RETURN(const std::vector<Pose> train_poses, SampleViews(train_views));
  RenderOptions train_options;
  train_options.mask = false;
  RenderOptions options = train_options;
  options.mask = true;
  options.normals = true;
  P01ValidationSet set;
  for (const char* category : {"cylinder", "ball", "book", "open_box", "mug", "bowl"}) {
    PB_ASSIGN_OR_RETURN(const CadModel model, procedural::MakeCadModel(category, 0, 1));
    PB_ASSIGN_OR_RETURN(const MeshHandle mesh, renderer->Upload(*model.mesh));
    set.models.push_back(model);
    set.training.models.push_back(model);
    const std::vector<RenderItem> items = {RenderItem{mesh, Pose::Identity(), 1}};
    for (size_t k = 0; k < train_poses.size(); ++k) {
      PB_ASSIGN_OR_RETURN(const RenderedView view, renderer->Render(K, train_poses[k], items, train_options));
      TrainingView tv;
      tv.model_id = model.id;
      tv.view.id = model.id + "/view_" + std::to_string(k);
      tv.view.cloud = std::make_shared<const pcl::PointCloud<pcl::PointXYZRGB>>(ToOrganizedCloud(view));
      tv.view.intrinsics = K;
      tv.T_cam_obj = train_poses[k].inverse();
      set.training.views.push_back(std::move(tv));
    }
    for (int k = 0; k < views_per_model; ++k) {
      const std::string id = "p01_validation/" + model.id + "/" + std::to_string(k);
      Rng rng(StreamSeed(kP01ValidationSeed, id, "camera"));
      std::uniform_real_distribution<double> distance(kMinDistanceM, kMaxDistanceM);
      const Eigen::Vector3d eye = distance(rng) * UniformDirection(rng);
      Eigen::Vector3d up = UniformDirection(rng);  // a uniform roll about the line of sight
      if (up.cross(eye.normalized()).norm() < 1e-3) up = eye.unitOrthogonal();
      const Pose T_obj_cam = LookAt(eye, Eigen::Vector3d::Zero(), up);
      P01ValidationView v;
      v.model_id = model.id;
      v.T_cam_obj = T_obj_cam.inverse();
      PB_ASSIGN_OR_RETURN(v.clean, renderer->Render(K, T_obj_cam, items, options));
      PB_ASSIGN_OR_RETURN(const RenderedView noisy,
                          ApplyKinectNoise(v.clean, KinectNoiseParams{}, StreamSeed(kP01ValidationSeed, id, "kinect")));
      v.sample.id = id;
      v.sample.cloud = FiniteValidationPoints(noisy);
      v.sample.intrinsics = K;
      v.sample.seed = StreamSeed(kP01ValidationSeed, id, "method");
      set.views.push_back(std::move(v));
    }
  }
  return set;
}

}  // namespace

const Result<P01ValidationSet>& P01ValidationViews(int views_per_model) {
  static std::map<int, Result<P01ValidationSet>> sets;  // tests run on one thread
  auto it = sets.find(views_per_model);
  if (it == sets.end()) it = sets.emplace(views_per_model, RenderValidationSet(views_per_model)).first;
  return it->second;
}

}  // namespace perceptbench::testing
