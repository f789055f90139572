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
#include "experiments/families/kit/metric_sink.h"
#include "experiments/families/kit/row_index.h"
#include "experiments/families/kit/row_schema.h"
#include "experiments/families/kit/trial_rows.h"
#include "experiments/families/spec_readers.h"
#include "methods/common/tabletop_segmentation.h"
#include "reports/text_format.h"

namespace perceptbench::experiments {
namespace {

using reports::Direction;
using reports::FormatFixedC;
using reports::ResultRow;

constexpr const char* kMethod = "p01_tabletop_segmentation";  // the rows' method column

struct OsdParams {
  TabletopSegmentationParams segmentation;
  double iou_threshold = 0.5;     // issue #4: objects found at IoU >= 0.5
  double overlap_fraction = 0.1;  // over/under-segmentation share (a choice; not in the paper)
  std::vector<int> scenes;        // scene indices to use; empty = every scene present
};

/// Every column of the family's rows: one row per real scene.
struct OsdRows {
  OsdRows()
      : scene_type(schema.Label("scene_type", "the data card's type of the scene (boxes, stacked_boxes, ...)")),
        objects(schema.Value("objects", "objects", "ground-truth objects of the scene")),
        clusters(schema.Value("clusters", "clusters", "clusters the segmentation found")),
        objects_found(schema.Value("objects_found", "objects", "objects matched by a cluster (IoU >= threshold)")),
        clusters_matched(schema.Value("clusters_matched", "clusters", "clusters matching an object")),
        precision(schema.Value("precision", "fraction", "clusters_matched / clusters")),
        recall(schema.Value("recall", "fraction", "objects_found / objects")),
        over_segmented(schema.Value("over_segmented", "objects", "objects split over >= 2 clusters")),
        under_segmented(schema.Value("under_segmented", "clusters", "clusters holding >= 2 objects")),
        plane_inliers(schema.Value("plane_inliers", "points", "points within plane_distance_m of the plane")),
        segmentation_plane(schema.Timing("stage.segmentation_plane", "dominant plane of the scene")),
        segmentation_cluster(schema.Timing("stage.segmentation_cluster", "Euclidean clustering of the scene")) {}
  kit::RowSchema schema;
  kit::LabelField scene_type;
  kit::ValueField objects, clusters, objects_found, clusters_matched, precision, recall, over_segmented,
      under_segmented, plane_inliers;
  kit::TimingField segmentation_plane, segmentation_cluster;
};

const OsdRows& Rows() {
  static const OsdRows kRows;
  return kRows;
}

/// The scene's cloud without labels, as the segmentation takes it (organized, not dense).
pcl::PointCloud<pcl::PointXYZRGB> SceneCloud(const OsdScene& scene) {
  pcl::PointCloud<pcl::PointXYZRGB> cloud;
  cloud.width = scene.cloud.cloud->width;
  cloud.height = scene.cloud.cloud->height;
  cloud.resize(scene.cloud.cloud->size());
  for (size_t i = 0; i < cloud.size(); ++i) {
    const auto& p = (*scene.cloud.cloud)[i];
    auto& q = cloud[i];
    q.x = p.x;
    q.y = p.y;
    q.z = p.z;
    q.rgba = p.rgba;
  }
  cloud.is_dense = false;
  return cloud;
}

/// Scores `seg` against the scene's objects (the rules of the file comment) into `row`.
void ScoreSegmentation(const OsdScene& scene, const TabletopSegmentation& seg, size_t points, const OsdParams& p,
                       ResultRow* row) {
  // Overlaps: object o (index into scene.objects) x cluster c.
  std::vector<int> object_of(points, -1);
  for (size_t o = 0; o < scene.objects.size(); ++o) {
    for (int i : scene.objects[o].indices) object_of[i] = static_cast<int>(o);
  }
  const size_t no = scene.objects.size(), nc = seg.clusters.size();
  std::vector<std::vector<int>> inter(no, std::vector<int>(nc, 0));
  for (size_t c = 0; c < nc; ++c) {
    for (int i : seg.clusters[c]) {
      if (object_of[i] >= 0) ++inter[object_of[i]][c];
    }
  }
  std::vector<bool> object_found(no, false), cluster_matched(nc, false);
  int over = 0, under = 0;
  for (size_t o = 0; o < no; ++o) {
    const double size_o = scene.objects[o].indices.size();
    int big = 0;
    for (size_t c = 0; c < nc; ++c) {
      const double i = inter[o][c];
      const double uni = size_o + seg.clusters[c].size() - i;
      if (uni > 0 && i / uni >= p.iou_threshold) {
        object_found[o] = true;
        cluster_matched[c] = true;
      }
      if (size_o > 0 && i / size_o >= p.overlap_fraction) ++big;
    }
    over += big >= 2;
  }
  for (size_t c = 0; c < nc; ++c) {
    int big = 0;
    for (size_t o = 0; o < no; ++o) {
      const double size_o = scene.objects[o].indices.size();
      if (size_o > 0 && inter[o][c] / size_o >= p.overlap_fraction) ++big;
    }
    under += big >= 2;
  }
  const int found = static_cast<int>(std::count(object_found.begin(), object_found.end(), true));
  const int matched = static_cast<int>(std::count(cluster_matched.begin(), cluster_matched.end(), true));
  const OsdRows& f = Rows();
  f.objects.Set(row, static_cast<double>(no));
  f.clusters.Set(row, static_cast<double>(nc));
  f.objects_found.Set(row, found);
  f.clusters_matched.Set(row, matched);
  f.precision.Set(row, nc ? static_cast<double>(matched) / nc : 0.0);
  f.recall.Set(row, no ? static_cast<double>(found) / no : 0.0);
  f.over_segmented.Set(row, over);
  f.under_segmented.Set(row, under);
  f.plane_inliers.Set(row, seg.plane_inliers);
}

/// A value every ok row holds (a programmer error, as an exception, where one does not).
double Value(const ResultRow& r, const kit::ValueField& field) { return field.Get(r).value(); }

/// Sums over the scored scenes.
struct OsdTotals {
  double objects = 0, clusters = 0, found = 0, matched = 0, over = 0, under = 0;
  int scored = 0;
  std::map<std::string, std::pair<double, double>> by_type;  // type -> (found, objects)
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
    const kit::TrialRows rows(ids_[index], {});
    ResultRow row = rows.Start(kMethod);
    auto dir = FindDataPath(card_.data_path);
    if (!dir.ok()) {
      kit::MarkSkipped(&row, "real data absent: " + dir.status().message());
      return {row};
    }
    OsdSceneInfo info;
    info.index = scenes_[index];
    info.type = card_.SceneType(info.index);
    info.path = *dir + "/" + card_.file_prefix + std::to_string(info.index) + card_.file_extension;
    Rows().scene_type.Set(&row, info.type);
    auto scene = LoadOsdScene(info, card_);
    if (!scene.ok()) {
      if (scene.status().code() == StatusCode::kNotFound) {
        kit::MarkSkipped(&row, scene.status().message());
      } else {
        kit::MarkFailed(&row, scene.status());
      }
      return {row};
    }
    const pcl::PointCloud<pcl::PointXYZRGB> cloud = SceneCloud(*scene);
    auto seg = SegmentTabletop(cloud, params_.segmentation);
    if (!seg.ok()) {
      kit::MarkFailed(&row, seg.status());
      return {row};
    }
    Rows().segmentation_plane.Set(&row, seg->plane_ms);
    Rows().segmentation_cluster.Set(&row, seg->cluster_ms);
    ScoreSegmentation(*scene, *seg, cloud.size(), params_, &row);
    return {row};
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    const kit::RowIndex index(rows);
    if (index.Ok(kMethod).empty()) {
      // No data: the report says so (skipped rows carry the missing path); no metrics to compare.
      std::string skip_message;
      for (const auto& r : rows) {
        if (r.status == reports::RowStatus::kSkipped) skip_message = r.message;
      }
      reports::Table note{"osd_segmentation", "Real-data segmentation: skipped", {"message"}, {{skip_message}}};
      report->tables.push_back(std::move(note));
      return Status::Ok();
    }
    OsdTotals totals;
    report->tables.push_back(SceneTable(index.Ok(kMethod), &totals));
    kit::MetricSink sink(report);
    sink.Add("precision", totals.clusters ? totals.matched / totals.clusters : 0, Direction::kHigherIsBetter);
    sink.Add("recall", totals.objects ? totals.found / totals.objects : 0, Direction::kHigherIsBetter);
    sink.Add("over_segmented", totals.over, Direction::kLowerIsBetter);
    sink.Add("under_segmented", totals.under, Direction::kLowerIsBetter);
    sink.Add("scenes_scored", totals.scored, Direction::kHigherIsBetter);
    for (const auto& [type, fo] : totals.by_type) {
      if (fo.second > 0) sink.Add("recall/" + type, fo.first / fo.second, Direction::kHigherIsBetter);
    }
    return Status::Ok();
  }

  const kit::RowSchema* RowFields() const override { return &Rows().schema; }

 private:
  /// One line per scored scene and the totals, summed into `totals`.
  reports::Table SceneTable(const kit::RowRefs& ok_rows, OsdTotals* totals) const {
    const OsdRows& f = Rows();
    reports::Table t{"osd_segmentation",
                     "Segmentation per real scene (IoU >= " + FormatFixedC(params_.iou_threshold, 2) + ")",
                     {"scene", "type", "objects", "clusters", "found", "precision", "recall", "over_segmented",
                      "under_segmented"},
                     {}};
    for (const ResultRow* r : ok_rows) {
      ++totals->scored;
      totals->objects += Value(*r, f.objects);
      totals->clusters += Value(*r, f.clusters);
      totals->found += Value(*r, f.objects_found);
      totals->matched += Value(*r, f.clusters_matched);
      totals->over += Value(*r, f.over_segmented);
      totals->under += Value(*r, f.under_segmented);
      const std::string& type = f.scene_type.Get(*r);
      totals->by_type[type].first += Value(*r, f.objects_found);
      totals->by_type[type].second += Value(*r, f.objects);
      t.rows.push_back({r->trial_id, type, FormatFixedC(Value(*r, f.objects), 0),
                        FormatFixedC(Value(*r, f.clusters), 0), FormatFixedC(Value(*r, f.objects_found), 0),
                        FormatFixedC(Value(*r, f.precision), 3), FormatFixedC(Value(*r, f.recall), 3),
                        FormatFixedC(Value(*r, f.over_segmented), 0), FormatFixedC(Value(*r, f.under_segmented), 0)});
    }
    const OsdTotals& s = *totals;
    t.rows.push_back({"all", "", FormatFixedC(s.objects, 0), FormatFixedC(s.clusters, 0), FormatFixedC(s.found, 0),
                      FormatFixedC(s.clusters ? s.matched / s.clusters : 0, 3),
                      FormatFixedC(s.objects ? s.found / s.objects : 0, 3), FormatFixedC(s.over, 0),
                      FormatFixedC(s.under, 0)});
    return t;
  }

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
