// The mOSD scenes of the p04_edgelet_detection family (p04_osd.h).
#include "experiments/families/p04_edgelets/p04_osd.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "datasets/core/data_root.h"
#include "experiments/families/p04_edgelets/p04_family.h"
#include "experiments/families/p04_edgelets/p04_scenes.h"

namespace perceptbench::experiments::p04 {
namespace {

// Grey of the background around an object in its training view: the rendered views' (p04_scenes.cpp).
constexpr uint8_t kBackgroundGrey = 128;

Result<std::vector<OsdSceneInfo>> ReadScenes(const ConfigNode& block, const std::string& key,
                                             const std::vector<OsdSceneInfo>& present, const std::string& split,
                                             const std::string& dir) {
  PB_ASSIGN_OR_RETURN(const ConfigNode list, block.Child(key));
  PB_ASSIGN_OR_RETURN(const std::vector<ConfigNode> items, list.Elements());
  if (items.empty()) return list.Error("list at least one scene index");
  std::vector<OsdSceneInfo> scenes;
  for (const ConfigNode& item : items) {
    PB_ASSIGN_OR_RETURN(const long long index, item.AsInt(0, 999999));
    const auto it = std::find_if(present.begin(), present.end(),
                                 [&](const OsdSceneInfo& s) { return s.index == int(index); });
    if (it == present.end()) {
      return item.Error("scene " + split + std::to_string(index) + " is not in " + dir + "/" + split);
    }
    scenes.push_back(*it);
  }
  return scenes;
}

// The scene's organized cloud as an image: rgb, depth (z, metres; 0 where not finite), merged labels.
struct SceneImages {
  RgbImage rgb;
  DepthImage depth;
  OsdScene scene;
};

Result<SceneImages> LoadImages(const P04OsdData& data, const OsdSceneInfo& info) {
  SceneImages out;
  PB_ASSIGN_OR_RETURN(out.scene, LoadOsdScene(info, data.card));
  const auto& cloud = *out.scene.cloud.cloud;
  const int W = int(cloud.width), H = int(cloud.height);
  out.rgb = RgbImage(W, H, 3, 0);
  out.depth = DepthImage(W, H, 1, 0.0f);
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const pcl::PointXYZRGBL& p = cloud.points[size_t(v) * W + u];
      out.rgb.at(u, v, 0) = p.r;
      out.rgb.at(u, v, 1) = p.g;
      out.rgb.at(u, v, 2) = p.b;
      if (std::isfinite(p.z) && p.z > 0) out.depth.at(u, v) = p.z;
    }
  }
  return out;
}

}  // namespace

Status ReadP04Osd(const ConfigNode& osd, P04OsdData* data) {
  PB_ASSIGN_OR_RETURN(data->card, LoadOsdCard());
  PB_RETURN_IF_ERROR(osd.Read("split", &data->split));
  if (std::find(data->card.splits.begin(), data->card.splits.end(), data->split) == data->card.splits.end()) {
    return osd.Child("split").value().Error("expected one of the database's splits (learn, test), got '" +
                                            data->split + "'");
  }
  const Result<std::string> dir = FindDataPath(data->card.data_path);
  if (!dir.ok()) return osd.Error("the mOSD database is needed: " + dir.status().message());
  PB_ASSIGN_OR_RETURN(const OsdSceneTypeRanges types, ReadOsdSceneTypes(*dir, data->card));
  auto present = ListOsdScenes(*dir, data->split, types, data->card);
  if (!present.ok()) return osd.Error(present.status().message());
  PB_ASSIGN_OR_RETURN(data->train, ReadScenes(osd, "train", *present, data->split, *dir));
  PB_ASSIGN_OR_RETURN(data->test, ReadScenes(osd, "test", *present, data->split, *dir));
  for (const OsdSceneInfo& t : data->test) {
    for (const OsdSceneInfo& s : data->train) {
      if (s.index == t.index) return osd.Child("test").value().Error("scene " + t.Name() + " is also a training scene");
    }
  }
  return Status::Ok();
}

Result<std::vector<LabeledSample>> OsdTrainingViews(const P04OsdData& data, int crop_margin_px) {
  std::vector<LabeledSample> views;
  for (const OsdSceneInfo& info : data.train) {
    PB_ASSIGN_OR_RETURN(SceneImages images, LoadImages(data, info));
    const int W = images.rgb.width;
    for (const OsdObjectSegment& object : images.scene.objects) {
      // The view: the object's pixels on grey, depth on the segment only, cut to its box plus the margin.
      RenderedView view;
      view.rgb = RgbImage(W, images.rgb.height, 3, kBackgroundGrey);
      view.depth = DepthImage(W, images.rgb.height, 1, 0.0f);
      view.mask = MaskImage(W, images.rgb.height, 1, 0);
      for (int i : object.indices) {
        const int u = i % W, v = i / W;
        for (int c = 0; c < 3; ++c) view.rgb.at(u, v, c) = images.rgb.at(u, v, c);
        view.depth.at(u, v) = images.depth.at(u, v);
        view.mask.at(u, v) = 1;
      }
      const std::string id = info.Name() + "/object_" + std::to_string(object.object);
      std::optional<Sample> crop = CropView(view, id, crop_margin_px);
      if (!crop) continue;
      views.push_back({std::move(*crop), kOsdObjectLabel});
    }
  }
  if (views.empty()) return InvalidInput("osd: the training scenes hold no ground-truth object");
  return views;
}

Result<OsdTestImage> LoadOsdTestImage(const P04OsdData& data, const OsdSceneInfo& scene) {
  PB_ASSIGN_OR_RETURN(SceneImages images, LoadImages(data, scene));
  OsdTestImage out;
  const int W = images.rgb.width, H = images.rgb.height;
  out.objects = BinaryMask(W, H, 1, 0);
  double distance_sum = 0;
  int with_depth = 0;  // objects with at least one depth return
  for (const OsdObjectSegment& object : images.scene.objects) {
    int u0 = W, v0 = H, u1 = -1, v1 = -1;
    double z_sum = 0;
    int z_count = 0;
    for (int i : object.indices) {
      const int u = i % W, v = i / W;
      u0 = std::min(u0, u), v0 = std::min(v0, v), u1 = std::max(u1, u), v1 = std::max(v1, v);
      out.objects.at(u, v) = 1;
      const float z = images.depth.at(u, v);
      if (z > 0) z_sum += z, ++z_count;
    }
    if (u1 < 0) continue;
    out.truth.push_back({kOsdObjectLabel, 1.0, double(u0), double(v0), double(u1 + 1), double(v1 + 1), false});
    if (z_count > 0) distance_sum += z_sum / z_count, ++with_depth;
  }
  out.distance_m = with_depth ? distance_sum / with_depth : 0.0;
  out.sample.id = scene.Name();
  out.sample.rgb = std::move(images.rgb);
  out.sample.depth = std::move(images.depth);
  return out;
}

}  // namespace perceptbench::experiments::p04
