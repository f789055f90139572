// Task family "p01_osd_segmentation": the p01 segmentation stage (dominant plane + Euclidean
// clustering, tabletop_segmentation.h) and other segmenters (`segmenters:`, osd_segmenters.h: PCL's
// organized multi-plane + connected components, supervoxels + LCCP) scored on real Kinect v1 scenes of
// the Object Segmentation Database (mOSD, datasets/real/osd.h) against their ground-truth object
// segments: one row per (scene, segmenter), the segmenter in the method column.
//
// Per scene: a cluster and an object match when their point-index IoU >= iou_threshold (0.5);
// precision = matched clusters / clusters, recall = matched objects / objects. An object is
// over-segmented when >= 2 clusters each hold >= overlap_fraction of its points; a cluster is
// under-segmented when >= 2 objects each have >= overlap_fraction of their points in it.
// Keys: `split: learn | test | all` (default learn), `scenes: [0, 3]` (indices of the one split, or
// names such as test12) to pick scenes, else every scene of the split(s) found in <data root>/osd;
// scene types from the database's README.md. Unorganized clouds (two published test scenes) are
// segmented as they are (the row's message says so) by the segmenters that take them; the organized one
// skips them. Per segmenter: a table per scene, the metrics, per-type recall and a gallery; across them
// a head-to-head table segmenter x scene type. Absent data (no data root, or no folder for a
// split): that split's trials are skipped rows whose message names the missing path.
#include "experiments/families/p01_cvfh/osd_segmentation.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>

#include "datasets/real/osd.h"
#include "experiments/evaluators/proportion_intervals.h"
#include "experiments/families/kit/metric_sink.h"
#include "experiments/families/kit/overlay_picture.h"
#include "experiments/families/kit/row_index.h"
#include "experiments/families/kit/row_schema.h"
#include "experiments/families/kit/trial_rows.h"
#include "experiments/families/p01_cvfh/osd_scene_plan.h"
#include "experiments/families/p01_cvfh/osd_segmenters.h"
#include "reports/text_format.h"

namespace perceptbench::experiments {
namespace {

using reports::Direction;
using reports::FormatFixedC;
using reports::ResultRow;

struct OsdParams {
  OsdSegmenters segmenters;
  double iou_threshold = 0.5;     // issue #4: objects found at IoU >= 0.5
  double overlap_fraction = 0.1;  // over/under-segmentation share (a choice; not in the paper)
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
        picture(schema.Artifact("picture", "PNG of the scene with the clusters coloured by match (organized clouds)")),
        segmentation_plane(schema.Timing("stage.segmentation_plane",
                                         "dominant plane of the scene (organized: normals and planar regions)")),
        segmentation_cluster(schema.Timing("stage.segmentation_cluster",
                                           "grouping the points above it (Euclidean, connected components, "
                                           "supervoxels + LCCP)")) {}
  kit::RowSchema schema;
  kit::LabelField scene_type;
  kit::ValueField objects, clusters, objects_found, clusters_matched, precision, recall, over_segmented,
      under_segmented, plane_inliers;
  kit::LabelField picture;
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

/// Which objects a cluster found and which clusters match an object (IoU >= iou_threshold).
struct SegmentMatches {
  std::vector<bool> object_found, cluster_matched;
};

/// Scores `seg` against the scene's objects (the rules of the file comment) into `row`.
SegmentMatches ScoreSegmentation(const OsdScene& scene, const TabletopSegmentation& seg, size_t points,
                                 const OsdParams& p, ResultRow* row) {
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
  return {object_found, cluster_matched};
}

// Drawing choices (not from the paper): segments tinted at 45 % over the scene's colours, outlines 2 px.
constexpr double kSegmentTint = 0.45;
constexpr int kSegmentOutlinePx = 2;

/// The organized scene's colours with every cluster tinted and outlined green when it matches an
/// object, red when not, and every object no cluster found outlined yellow.
RgbImage SegmentationPicture(const OsdScene& scene, const TabletopSegmentation& seg, const SegmentMatches& m) {
  const auto& cloud = *scene.cloud.cloud;
  const int w = static_cast<int>(cloud.width), h = static_cast<int>(cloud.height);
  RgbImage picture(w, h, 3, 0);
  for (size_t i = 0; i < cloud.size(); ++i) {
    picture.data[3 * i] = cloud[i].r;
    picture.data[3 * i + 1] = cloud[i].g;
    picture.data[3 * i + 2] = cloud[i].b;
  }
  MaskImage clusters(w, h, 1, 0), objects(w, h, 1, 0);  // cluster c -> c + 1, object o -> o + 1
  for (size_t c = 0; c < seg.clusters.size(); ++c) {
    for (int i : seg.clusters[c]) clusters.data[i] = static_cast<uint16_t>(c + 1);
  }
  for (size_t o = 0; o < scene.objects.size(); ++o) {
    for (int i : scene.objects[o].indices) objects.data[i] = static_cast<uint16_t>(o + 1);
  }
  for (size_t c = 0; c < seg.clusters.size(); ++c) {
    const kit::Rgb colour = m.cluster_matched[c] ? kit::kCorrectColour : kit::kWrongColour;
    kit::TintRegion(clusters, static_cast<uint16_t>(c + 1), colour, kSegmentTint, &picture);
    kit::OutlineRegion(clusters, static_cast<uint16_t>(c + 1), colour, kSegmentOutlinePx, &picture);
  }
  for (size_t o = 0; o < scene.objects.size(); ++o) {
    if (!m.object_found[o]) {
      kit::OutlineRegion(objects, static_cast<uint16_t>(o + 1), kit::kMissedColour, kSegmentOutlinePx, &picture);
    }
  }
  return picture;
}

/// The gallery of the rows' pictures, worst first: most missed objects plus unmatched clusters.
void AddSegmentationGallery(const std::string& method, const kit::RowRefs& ok_rows,
                            reports::ExperimentReport* report) {
  const OsdRows& f = Rows();
  reports::Gallery g{"segmentation_" + method, method + ": scenes with the clusters coloured by match",
                     "worst first: most errors, i.e. objects no cluster found (objects - objects_found) plus "
                     "clusters matching no object (clusters - clusters_matched); ties in plan order",
                     "Green: a cluster matching an object (IoU >= threshold); red: a cluster matching none; yellow "
                     "outline: an object no cluster found.",
                     {}};
  for (const ResultRow* r : ok_rows) {
    const std::string& path = f.picture.Get(*r);
    if (path.empty()) continue;
    const double objects = f.objects.Get(*r).value_or(0), found = f.objects_found.Get(*r).value_or(0);
    const double clusters = f.clusters.Get(*r).value_or(0), matched = f.clusters_matched.Get(*r).value_or(0);
    g.items.push_back({r->trial_id + " (" + f.scene_type.Get(*r) + ")",
                       FormatFixedC(found, 0) + " of " + FormatFixedC(objects, 0) + " objects found, " +
                           FormatFixedC(matched, 0) + " of " + FormatFixedC(clusters, 0) + " clusters match",
                       path, kit::ThumbnailPath(path), (objects - found) + (clusters - matched)});
  }
  if (!g.items.empty()) report->galleries.push_back(std::move(g));
}

/// A value every ok row holds (a programmer error, as an exception, where one does not).
double Value(const ResultRow& r, const kit::ValueField& field) { return field.Get(r).value(); }

/// Sums over scored scenes.
struct OsdCounts {
  double objects = 0, clusters = 0, found = 0, matched = 0, over = 0, under = 0;
  int scenes = 0;
  void Add(const ResultRow& r) {
    const OsdRows& f = Rows();
    ++scenes;
    objects += Value(r, f.objects);
    clusters += Value(r, f.clusters);
    found += Value(r, f.objects_found);
    matched += Value(r, f.clusters_matched);
    over += Value(r, f.over_segmented);
    under += Value(r, f.under_segmented);
  }
  double Precision() const { return clusters ? matched / clusters : 0; }
  double Recall() const { return objects ? found / objects : 0; }
};

/// One segmenter's sums: over every scored scene and per scene type.
struct OsdTotals {
  OsdCounts all;
  std::map<std::string, OsdCounts> by_type;
};

class OsdSegmentation final : public PlannedExperiment {
 public:
  OsdSegmentation(const ExperimentSpec& spec, OsdParams params, OsdCard card, OsdPlan plan)
      : spec_(spec), params_(std::move(params)), card_(std::move(card)), plan_(std::move(plan)) {
    for (const OsdSceneInfo& info : plan_.scenes) {
      char id[64];
      std::snprintf(id, sizeof(id), "scene=%s%02d", info.split.c_str(), info.index);
      ids_.push_back(info.index < 0 ? "split=" + info.split : id);
    }
  }

  const std::vector<std::string>& TrialIds() const override { return ids_; }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    const kit::TrialRows rows(ids_[index], {});
    std::vector<ResultRow> out;
    const OsdSceneInfo& info = plan_.scenes[index];
    auto all_rows = [&](auto mark) {
      for (OsdSegmenterKind kind : params_.segmenters.kinds) {
        ResultRow row = rows.Start(OsdSegmenterName(kind));
        if (!info.type.empty()) Rows().scene_type.Set(&row, info.type);
        mark(&row);
        out.push_back(std::move(row));
      }
      return out;
    };
    if (info.path.empty()) {
      return all_rows([&](ResultRow* r) { kit::MarkSkipped(r, "real data absent: " + plan_.missing.at(info.split)); });
    }
    // The Euclidean and LCCP segmenters need no image grid: unorganized clouds are segmented as they are.
    auto scene = LoadOsdScene(info, card_, /*allow_unorganized=*/true);
    if (!scene.ok()) {
      if (scene.status().code() == StatusCode::kNotFound) {
        return all_rows([&](ResultRow* r) { kit::MarkSkipped(r, scene.status().message()); });
      }
      return all_rows([&](ResultRow* r) { kit::MarkFailed(r, scene.status()); });
    }
    const pcl::PointCloud<pcl::PointXYZRGB> cloud = SceneCloud(*scene);
    for (OsdSegmenterKind kind : params_.segmenters.kinds) {
      ResultRow row = rows.Start(OsdSegmenterName(kind));
      Rows().scene_type.Set(&row, info.type);
      SegmentScene(kind, *scene, cloud, context, &row);
      out.push_back(std::move(row));
    }
    return out;
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    const kit::RowIndex index(rows);
    std::vector<std::pair<std::string, OsdTotals>> totals;  // per segmenter with scored scenes, file order
    for (OsdSegmenterKind kind : params_.segmenters.kinds) {
      const std::string method = OsdSegmenterName(kind);
      if (!index.Ok(method).empty()) totals.push_back({method, {}});
    }
    if (totals.empty()) {
      // No data: the report says so (skipped rows carry the missing path); no metrics to compare.
      std::string skip_message;
      for (const auto& r : rows) {
        if (r.status == reports::RowStatus::kSkipped) skip_message = r.message;
      }
      reports::Table note{"osd_segmentation", "Real-data segmentation: skipped", {"message"}, {{skip_message}}};
      report->tables.push_back(std::move(note));
      return Status::Ok();
    }
    kit::MetricSink sink(report);
    for (auto& [method, t] : totals) {
      report->tables.push_back(SceneTable(method, index.Ok(method), &t));
      AddSegmentationGallery(method, index.Ok(method), report);
      sink.Add("precision/" + method, t.all.Precision(), Direction::kHigherIsBetter);
      sink.Add("recall/" + method, t.all.Recall(), Direction::kHigherIsBetter);
      sink.Add("over_segmented/" + method, t.all.over, Direction::kLowerIsBetter);
      sink.Add("under_segmented/" + method, t.all.under, Direction::kLowerIsBetter);
      sink.Add("scenes_scored/" + method, t.all.scenes, Direction::kHigherIsBetter);
      for (const auto& [type, c] : t.by_type) {
        if (c.objects > 0) sink.Add("recall/" + type + "/" + method, c.Recall(), Direction::kHigherIsBetter);
      }
    }
    report->tables.push_back(HeadToHeadTable(totals));
    return Status::Ok();
  }

  const kit::RowSchema* RowFields() const override { return &Rows().schema; }

 private:
  /// Segments the loaded scene with one segmenter and scores it into `row`, with its picture.
  void SegmentScene(OsdSegmenterKind kind, const OsdScene& scene, const pcl::PointCloud<pcl::PointXYZRGB>& cloud,
                    WorkerContext& context, ResultRow* row) const {
    if (!scene.organized && OsdSegmenterNeedsOrganized(kind)) {
      kit::MarkSkipped(row, "unorganized cloud (" + std::to_string(cloud.size()) + " x 1): " +
                                OsdSegmenterName(kind) + " needs an image grid");
      return;
    }
    auto seg = RunOsdSegmenter(kind, params_.segmenters, cloud);
    if (!seg.ok()) {
      kit::MarkFailed(row, seg.status());
      return;
    }
    Rows().segmentation_plane.Set(row, seg->plane_ms);
    Rows().segmentation_cluster.Set(row, seg->cluster_ms);
    const SegmentMatches matches = ScoreSegmentation(scene, *seg, cloud.size(), params_, row);
    if (!scene.organized) {
      row->message = "unorganized cloud (" + std::to_string(cloud.size()) + " x 1)";
      return;
    }
    // Outside a run (no trial in flight) there is no picture; another failure is noted in the row.
    const std::string stem = std::string("segments_") + OsdSegmenterName(kind);
    auto path = kit::WritePicture(context, stem, SegmentationPicture(scene, *seg, matches));
    if (path.ok()) Rows().picture.Set(row, *path);
    if (!path.ok() && path.status().code() != StatusCode::kUnavailable) row->message = "picture: " + path.status().message();
  }

  /// One line per scored scene of `method` and its totals, summed into `totals`.
  reports::Table SceneTable(const std::string& method, const kit::RowRefs& ok_rows, OsdTotals* totals) const {
    const OsdRows& f = Rows();
    reports::Table t{"osd_segmentation_" + method,
                     method + ": segmentation per real scene (IoU >= " + FormatFixedC(params_.iou_threshold, 2) + ")",
                     {"scene", "type", "objects", "clusters", "found", "precision", "recall", "over_segmented",
                      "under_segmented"},
                     {}};
    for (const ResultRow* r : ok_rows) {
      totals->all.Add(*r);
      const std::string& type = f.scene_type.Get(*r);
      totals->by_type[type].Add(*r);
      t.rows.push_back({r->trial_id, type, FormatFixedC(Value(*r, f.objects), 0),
                        FormatFixedC(Value(*r, f.clusters), 0), FormatFixedC(Value(*r, f.objects_found), 0),
                        FormatFixedC(Value(*r, f.precision), 3), FormatFixedC(Value(*r, f.recall), 3),
                        FormatFixedC(Value(*r, f.over_segmented), 0), FormatFixedC(Value(*r, f.under_segmented), 0)});
    }
    const OsdCounts& s = totals->all;
    t.rows.push_back({"all", "", FormatFixedC(s.objects, 0), FormatFixedC(s.clusters, 0), FormatFixedC(s.found, 0),
                      FormatFixedC(s.Precision(), 3), FormatFixedC(s.Recall(), 3), FormatFixedC(s.over, 0),
                      FormatFixedC(s.under, 0)});
    return t;
  }

  /// Segmenter x scene type: per type (then all scenes) one line per segmenter, recall with its 95 %
  /// Wilson interval over the objects.
  static reports::Table HeadToHeadTable(const std::vector<std::pair<std::string, OsdTotals>>& totals) {
    reports::Table t{"osd_head_to_head",
                     "Segmenters head to head per scene type (recall: objects found / objects, 95 % Wilson interval)",
                     {"type", "segmenter", "scenes", "objects", "found", "recall", "recall_ci95", "clusters",
                      "precision", "over_segmented", "under_segmented"},
                     {}};
    auto line = [&](const std::string& type, const std::string& method, const OsdCounts& c) {
      const auto ci = evaluators::WilsonInterval(static_cast<int>(c.found), static_cast<int>(c.objects));
      t.rows.push_back({type, method, std::to_string(c.scenes), FormatFixedC(c.objects, 0), FormatFixedC(c.found, 0),
                        FormatFixedC(c.Recall(), 3), "[" + FormatFixedC(ci.low, 3) + ", " + FormatFixedC(ci.high, 3) + "]",
                        FormatFixedC(c.clusters, 0), FormatFixedC(c.Precision(), 3), FormatFixedC(c.over, 0),
                        FormatFixedC(c.under, 0)});
    };
    std::vector<std::string> types;
    for (const auto& [method, tot] : totals) {
      for (const auto& [type, c] : tot.by_type) {
        if (std::find(types.begin(), types.end(), type) == types.end()) types.push_back(type);
      }
    }
    std::sort(types.begin(), types.end());
    for (const std::string& type : types) {
      for (const auto& [method, tot] : totals) {
        const auto it = tot.by_type.find(type);
        if (it != tot.by_type.end()) line(type, method, it->second);
      }
    }
    for (const auto& [method, tot] : totals) line("all", method, tot.all);
    return t;
  }

  ExperimentSpec spec_;
  OsdParams params_;
  OsdCard card_;
  OsdPlan plan_;
  std::vector<std::string> ids_;
};

}  // namespace

Result<std::unique_ptr<PlannedExperiment>> PlanP01OsdSegmentation(const ExperimentSpec& spec,
                                                                  const FamilyContext& context) {
  const ConfigNode& root = spec.root;
  OsdParams p;
  PB_ASSIGN_OR_RETURN(p.segmenters, ReadOsdSegmenters(root));
  if (auto eval = root.OptionalChild("evaluation")) {
    PB_RETURN_IF_ERROR(eval->Read("iou_threshold", &p.iou_threshold, 0.01, 1.0));
    PB_RETURN_IF_ERROR(eval->Read("overlap_fraction", &p.overlap_fraction, 0.0, 1.0));
  }
  PB_ASSIGN_OR_RETURN(OsdCard card, LoadOsdCard());
  PB_ASSIGN_OR_RETURN(OsdPlan plan, PlanOsdScenes(root, card));
  return std::unique_ptr<PlannedExperiment>(new OsdSegmentation(spec, std::move(p), std::move(card), std::move(plan)));
}

}  // namespace perceptbench::experiments
