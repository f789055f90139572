// The scene views of family p15_novel_views (p15_novel_views.h): a table-top scene per condition,
// rendered from each viewpoint and segmented as the paper does ("a major horizontal planar surface",
// then object candidate clusters).
//
// Lighting (d): direction and ambient are RenderOptions; light colour and intensity are applied after
// rendering (p15_database.h ApplyLightColour: exact for the renderer's Lambertian white-light shading).
#include <algorithm>
#include <cmath>

#include "datasets/core/rng.h"
#include "datasets/scenes/tabletop.h"
#include "experiments/families/p15_vosch/p15_novel_views.h"
#include "renderers/sensors/kinect_model.h"
#include "renderers/sensors/kinect_rgb_model.h"
#include "renderers/views/organized_cloud.h"

namespace perceptbench::experiments::p15 {
namespace {

const DatabaseObject* Find(const std::vector<DatabaseObject>& objects, const std::string& id) {
  for (const auto& o : objects) {
    if (o.id == id) return &o;
  }
  return nullptr;
}

// The rendered view of a scene and which mask instance shows which database object.
struct RenderedScene {
  RenderedView view;
  std::map<uint16_t, std::string> instance_object;
};

// The scene of `cond`: its database objects on a table (objects absent from the database are left out:
// their trials are skipped).
Result<Scene> MakeScene(const SceneInput& in, const Condition& cond, const TabletopSceneParams& scene_params) {
  std::vector<CadModel> models;
  for (const auto& id : cond.objects) {
    const DatabaseObject* o = Find(*in.objects, id);
    if (!o) continue;
    CadModel m;
    m.id = o->id;
    m.category = o->id;
    m.mesh = o->mesh;
    models.push_back(m);
  }
  if (models.empty()) return InvalidInput("condition " + cond.name + ": none of its objects is in the database");
  auto scene = MakeTabletopScene(models, scene_params, StreamSeed(in.seed, "condition=" + cond.scene_of, "scene"));
  if (!scene.ok()) return scene.status().WithContext("condition " + cond.name);
  return scene;
}

// Camera: robot-head viewpoint looking at the centroid of the objects.
Pose ViewpointPose(const Scene& scene, const Viewpoint& vp) {
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  for (const auto& inst : scene.objects) target += inst.T_world_obj.translation();
  target /= std::max<size_t>(1, scene.objects.size());
  const double az = vp.azimuth_deg * M_PI / 180.0;
  const Eigen::Vector3d eye(target.x() + vp.distance_m * std::cos(az), target.y() + vp.distance_m * std::sin(az),
                            vp.height_m);
  return LookAt(eye, target, Eigen::Vector3d::UnitZ());
}

// The scene from viewpoint `v` under the condition's light, with Kinect noise from the scene_of
// condition's stream.
Result<RenderedScene> RenderScene(WorkerContext& context, const SceneInput& in, const Condition& cond,
                                  const TabletopSceneParams& scene_params, const Scene& scene, size_t v) {
  PB_ASSIGN_OR_RETURN(auto renderer, context.GetRenderer());
  RenderedScene out;
  std::vector<RenderItem> items;
  for (const auto& inst : scene.objects) {
    const DatabaseObject* o = Find(*in.objects, inst.model_id);
    PB_ASSIGN_OR_RETURN(auto handle, context.UploadOnce("p15/" + o->id, *o->mesh));
    items.push_back({handle, inst.T_world_obj, inst.instance_id});
    out.instance_object[inst.instance_id] = o->id;
  }
  const CadModel table = MakeTableModel(scene_params);
  for (const auto& support : scene.supports) {
    PB_ASSIGN_OR_RETURN(auto handle, context.UploadOnce("p15/table", *table.mesh));
    items.push_back({handle, support.T_world_obj, support.instance_id});
  }
  RenderOptions options;
  options.mask = true;
  options.normals = in.params->noise == "kinect";
  options.light_dir_cam = cond.lighting.direction_cam;
  options.ambient = cond.lighting.ambient;
  const CameraIntrinsics intrinsics = CameraIntrinsics::KinectV1(in.params->width, in.params->height);
  PB_ASSIGN_OR_RETURN(out.view,
                      renderer->Render(intrinsics, ViewpointPose(scene, in.params->viewpoints[v]), items, options));
  const std::string stream = "condition=" + cond.scene_of + "/viewpoint=" + std::to_string(v);
  if (in.params->noise == "kinect") {
    PB_ASSIGN_OR_RETURN(out.view,
                        ApplyKinectNoise(out.view, KinectNoiseParams{}, StreamSeed(in.seed, stream, "kinect_noise")));
  }
  ApplyLightColour(cond.lighting.colour, cond.lighting.intensity, &out.view.rgb);
  if (in.params->rgb_noise == "kinect") {
    PB_ASSIGN_OR_RETURN(out.view.rgb,
                        ApplyKinectRgbNoise(out.view.rgb, KinectRgbParams{}, StreamSeed(in.seed, stream, "kinect_rgb_noise")));
  }
  return out;
}

// Segmentation: dominant plane (RANSAC), points above it, Euclidean clusters; each cluster's truth is
// its majority object (> 50% of its points); per object its largest cluster is kept.
Status Segment(const RenderedScene& scene, const TabletopSegmentationParams& params, SegmentedView* out) {
  Cloud organized;
  ToOrganizedCloud(scene.view, &organized);
  const auto finite = std::count_if(organized.points.begin(), organized.points.end(), [](const auto& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  });
  if (finite < 100) return InvalidInput("the view shows fewer than 100 points");
  auto segmented = SegmentTabletop(organized, params);
  if (!segmented.ok()) return InternalError("no dominant plane found");
  const std::vector<std::vector<int>>& clusters = segmented->clusters;  // organized-cloud indices
  out->num_clusters = static_cast<int>(clusters.size());
  const auto& mask = scene.view.mask.data;
  std::map<std::string, size_t> best_size;
  for (const auto& cl : clusters) {
    std::map<uint16_t, int> votes;
    for (int i : cl) ++votes[mask[i]];
    auto top = std::max_element(votes.begin(), votes.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    auto obj = scene.instance_object.find(top->first);
    if (obj == scene.instance_object.end() || 2 * top->second <= static_cast<int>(cl.size())) continue;
    if (best_size.count(obj->second) && best_size[obj->second] >= cl.size()) continue;
    best_size[obj->second] = cl.size();
    auto c_cloud = std::make_shared<Cloud>();
    for (int i : cl) c_cloud->push_back(organized[i]);
    c_cloud->width = c_cloud->size();
    c_cloud->height = 1;
    c_cloud->is_dense = true;
    out->clusters[obj->second] = c_cloud;
  }
  return Status::Ok();
}

}  // namespace

SegmentedView MakeSegmentedView(WorkerContext& context, const SceneInput& in, size_t c, size_t v) {
  SegmentedView out;
  const Condition& cond = in.params->conditions[c];
  TabletopSceneParams scene_params;
  scene_params.upright = cond.upright;
  auto scene = MakeScene(in, cond, scene_params);
  if (!scene.ok()) {
    out.status = scene.status();
    return out;
  }
  auto rendered = RenderScene(context, in, cond, scene_params, *scene, v);
  if (!rendered.ok()) {
    out.status = rendered.status();
    return out;
  }
  const RenderedView& view = rendered->view;
  for (int i = 0; i < static_cast<int>(view.mask.data.size()); ++i) {
    auto it = rendered->instance_object.find(view.mask.data[i]);
    if (it != rendered->instance_object.end() && view.depth.data[i] > 0) ++out.visible_pixels[it->second];
  }
  out.status = Segment(*rendered, in.params->segmentation.tabletop, &out);
  return out;
}

}  // namespace perceptbench::experiments::p15
