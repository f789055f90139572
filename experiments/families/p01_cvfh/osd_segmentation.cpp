// Task family "p01_osd_segmentation": the p01 segmentation stage (dominant plane + Euclidean
// clustering, tabletop_segmentation.h) scored on real Kinect v1 scenes of the Object Segmentation
// Database (mOSD, datasets/real/osd.h) against their ground-truth object segments.
//
// Per scene: a cluster and an object match when their point-index IoU >= iou_threshold (0.5);
// precision = matched clusters / clusters, recall = matched objects / objects. An object is
// over-segmented when >= 2 clusters each hold >= overlap_fraction of its points; a cluster is
// under-segmented when >= 2 objects each have >= overlap_fraction of their points in it.
// Absent data: every trial is a skipped row whose message names the missing path.
#include "experiments/families/p01_cvfh/osd_segmentation.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>

#include "datasets/core/data_root.h"
#include "datasets/real/osd.h"
#include "experiments/evaluators/timing_stats.h"
#include "experiments/families/spec_readers.h"
#include "methods/common/tabletop_segmentation.h"
#include "reports/text_format.h"

namespace perceptbench::experiments {
namespace {

using reports::FormatFixedC;
using reports::ResultRow;

struct OsdParams {
  TabletopSegmentationParams segmentation;
  double iou_threshold = 0.5;     // issue #4: objects found at IoU >= 0.5
  double overlap_fraction = 0.1;  // over/under-segmentation share (a choice; not in the paper)
  std::vector<int> scenes;        // scene indices to use; empty = every scene present
};

class OsdSegmentation final : public PlannedExperiment {
 public:
  OsdSegmentation(const ExperimentSpec& spec, OsdParams params, OsdCard card, std::vector<int> scene_indices)
      : spec_(spec), params_(std::move(params)), card_(std::move(card)), scenes_(std::move(scene_indices)) {
    for (int s : scenes_) {
      char id[64];
      std::snprintf(id, sizeof(id), "scene=learn%02d", s);
      ids_.push_back(id);
    }
  }

  const std::vector<std::string>& TrialIds() const override { return ids_; }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext&) const override {
    ResultRow row;
    row.trial_id = ids_[index];
    row.method = "p01_tabletop_segmentation";
    auto dir = FindDataPath(card_.data_path);
    if (!dir.ok()) {
      row.status = reports::RowStatus::kSkipped;
      row.message = "real data absent: " + dir.status().message();
      return {row};
    }
    OsdSceneInfo info;
    info.index = scenes_[index];
    info.type = card_.SceneType(info.index);
    info.path = *dir + "/" + card_.file_prefix + std::to_string(info.index) + card_.file_extension;
    row.labels["scene_type"] = info.type;
    auto scene = LoadOsdScene(info, card_);
    if (!scene.ok()) {
      row.status = scene.status().code() == StatusCode::kNotFound ? reports::RowStatus::kSkipped
                                                                   : reports::RowStatus::kFailed;
      row.message = scene.status().message();
      return {row};
    }
    pcl::PointCloud<pcl::PointXYZRGB> cloud;
    cloud.width = scene->cloud.cloud->width;
    cloud.height = scene->cloud.cloud->height;
    cloud.resize(scene->cloud.cloud->size());
    for (size_t i = 0; i < cloud.size(); ++i) {
      const auto& p = (*scene->cloud.cloud)[i];
      auto& q = cloud[i];
      q.x = p.x;
      q.y = p.y;
      q.z = p.z;
      q.rgba = p.rgba;
    }
    cloud.is_dense = false;
    auto seg = SegmentTabletop(cloud, params_.segmentation);
    if (!seg.ok()) {
      row.status = reports::RowStatus::kFailed;
      row.message = seg.status().message();
      return {row};
    }
    row.timings_ms["stage.segmentation_plane"] = seg->plane_ms;
    row.timings_ms["stage.segmentation_cluster"] = seg->cluster_ms;
    // Overlaps: object o (index into scene->objects) x cluster c.
    std::vector<int> object_of(cloud.size(), -1);
    for (size_t o = 0; o < scene->objects.size(); ++o) {
      for (int i : scene->objects[o].indices) object_of[i] = static_cast<int>(o);
    }
    const size_t no = scene->objects.size(), nc = seg->clusters.size();
    std::vector<std::vector<int>> inter(no, std::vector<int>(nc, 0));
    for (size_t c = 0; c < nc; ++c) {
      for (int i : seg->clusters[c]) {
        if (object_of[i] >= 0) ++inter[object_of[i]][c];
      }
    }
    std::vector<bool> object_found(no, false), cluster_matched(nc, false);
    int over = 0, under = 0;
    for (size_t o = 0; o < no; ++o) {
      const double size_o = scene->objects[o].indices.size();
      int big = 0;
      for (size_t c = 0; c < nc; ++c) {
        const double i = inter[o][c];
        const double uni = size_o + seg->clusters[c].size() - i;
        if (uni > 0 && i / uni >= params_.iou_threshold) {
          object_found[o] = true;
          cluster_matched[c] = true;
        }
        if (size_o > 0 && i / size_o >= params_.overlap_fraction) ++big;
      }
      over += big >= 2;
    }
    for (size_t c = 0; c < nc; ++c) {
      int big = 0;
      for (size_t o = 0; o < no; ++o) {
        const double size_o = scene->objects[o].indices.size();
        if (size_o > 0 && inter[o][c] / size_o >= params_.overlap_fraction) ++big;
      }
      under += big >= 2;
    }
    const int found = static_cast<int>(std::count(object_found.begin(), object_found.end(), true));
    const int matched = static_cast<int>(std::count(cluster_matched.begin(), cluster_matched.end(), true));
    row.values["objects"] = static_cast<double>(no);
    row.values["clusters"] = static_cast<double>(nc);
    row.values["objects_found"] = found;
    row.values["clusters_matched"] = matched;
    row.values["precision"] = nc ? static_cast<double>(matched) / nc : 0.0;
    row.values["recall"] = no ? static_cast<double>(found) / no : 0.0;
    row.values["over_segmented"] = over;
    row.values["under_segmented"] = under;
    row.values["plane_inliers"] = seg->plane_inliers;
    return {row};
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    using reports::Direction;
    reports::Table t{"osd_segmentation", "Segmentation per real scene (IoU >= " + FormatFixedC(params_.iou_threshold, 2) + ")",
                     {"scene", "type", "objects", "clusters", "found", "precision", "recall", "over_segmented",
                      "under_segmented"},
                     {}};
    double objects = 0, clusters = 0, found = 0, matched = 0, over = 0, under = 0;
    int scored = 0, skipped = 0;
    std::string skip_message;
    std::map<std::string, std::pair<double, double>> by_type;  // type -> (found, objects)
    for (const auto& r : rows) {
      if (r.status == reports::RowStatus::kSkipped) {
        ++skipped;
        skip_message = r.message;
        continue;
      }
      if (r.status != reports::RowStatus::kOk) continue;
      ++scored;
      objects += r.values.at("objects");
      clusters += r.values.at("clusters");
      found += r.values.at("objects_found");
      matched += r.values.at("clusters_matched");
      over += r.values.at("over_segmented");
      under += r.values.at("under_segmented");
      const std::string type = r.labels.count("scene_type") ? r.labels.at("scene_type") : "";
      by_type[type].first += r.values.at("objects_found");
      by_type[type].second += r.values.at("objects");
      t.rows.push_back({r.trial_id, type, FormatFixedC(r.values.at("objects"), 0), FormatFixedC(r.values.at("clusters"), 0),
                        FormatFixedC(r.values.at("objects_found"), 0), FormatFixedC(r.values.at("precision"), 3),
                        FormatFixedC(r.values.at("recall"), 3), FormatFixedC(r.values.at("over_segmented"), 0),
                        FormatFixedC(r.values.at("under_segmented"), 0)});
    }
    if (scored == 0) {
      // No data: the report says so (skipped rows carry the missing path); no metrics to compare.
      reports::Table note{"osd_segmentation", "Real-data segmentation: skipped", {"message"}, {{skip_message}}};
      report->tables.push_back(std::move(note));
      return Status::Ok();
    }
    t.rows.push_back({"all", "", FormatFixedC(objects, 0), FormatFixedC(clusters, 0), FormatFixedC(found, 0),
                      FormatFixedC(clusters ? matched / clusters : 0, 3), FormatFixedC(objects ? found / objects : 0, 3),
                      FormatFixedC(over, 0), FormatFixedC(under, 0)});
    report->tables.push_back(std::move(t));
    auto metric = [&](const std::string& name, double v, Direction d) {
      reports::Metric m;
      m.name = name;
      m.value = v;
      m.direction = d;
      report->metrics.push_back(m);
    };
    metric("precision", clusters ? matched / clusters : 0, Direction::kHigherIsBetter);
    metric("recall", objects ? found / objects : 0, Direction::kHigherIsBetter);
    metric("over_segmented", over, Direction::kLowerIsBetter);
    metric("under_segmented", under, Direction::kLowerIsBetter);
    metric("scenes_scored", scored, Direction::kHigherIsBetter);
    for (const auto& [type, fo] : by_type) {
      if (fo.second > 0) metric("recall/" + type, fo.first / fo.second, Direction::kHigherIsBetter);
    }
    (void)skipped;
    return Status::Ok();
  }

 private:
  ExperimentSpec spec_;
  OsdParams params_;
  OsdCard card_;
  std::vector<int> scenes_;
  std::vector<std::string> ids_;
};

}  // namespace

Result<std::unique_ptr<PlannedExperiment>> PlanP01OsdSegmentation(const ExperimentSpec& spec,
                                                                  const FamilyContext& context) {
  const ConfigNode& root = spec.root;
  OsdParams p;
  if (auto seg = root.OptionalChild("segmentation")) {
    PB_RETURN_IF_ERROR(ReadTabletopSegmentationParams(*seg, &p.segmentation));
  }
  if (auto eval = root.OptionalChild("evaluation")) {
    PB_RETURN_IF_ERROR(eval->Read("iou_threshold", &p.iou_threshold, 0.01, 1.0));
    PB_RETURN_IF_ERROR(eval->Read("overlap_fraction", &p.overlap_fraction, 0.0, 1.0));
  }
  PB_ASSIGN_OR_RETURN(OsdCard card, LoadOsdCard());
  std::vector<int> scenes = card.scenes_present;
  if (auto list = root.OptionalChild("scenes")) {
    PB_ASSIGN_OR_RETURN(auto values, list->AsDoubleList());
    scenes.clear();
    for (double v : values) {
      const int s = static_cast<int>(v);
      if (std::find(card.scenes_present.begin(), card.scenes_present.end(), s) == card.scenes_present.end()) {
        return list->Error("scene " + std::to_string(s) + " is not in the data card's scenes_present");
      }
      scenes.push_back(s);
    }
  }
  return std::unique_ptr<PlannedExperiment>(new OsdSegmentation(spec, std::move(p), std::move(card), std::move(scenes)));
}

}  // namespace perceptbench::experiments
