// The report of the "p07_retrieval" family: Table II's layout (views, failures, success rate per
// scene and in total) per method, per-ROI accuracy, the unknown flag's precision and recall (Table
// III (a)) and the query time per view.
#include <cmath>
#include <sstream>

#include "experiments/families/kit/metric_sink.h"
#include "experiments/families/kit/row_index.h"
#include "experiments/families/kit/trace_summaries.h"
#include "experiments/families/p07_odufinder/p07_family.h"
#include "reports/text_format.h"

namespace perceptbench::experiments::p07 {

P07Rows::P07Rows()
    : method_name(schema.Label("method_name", "registered method name (the method column is its label)")),
      scene(schema.Label("scene", "kitchen scene of the view")),
      view(schema.Label("view", "camera index in the scene")),
      outcomes(schema.Label("outcomes", "truth>prediction per ROI (unknown: flagged unknown or no evidence; the top-1 label in brackets when flagged)")),
      rois(schema.Value("rois", "ROIs", "object ROIs of the view (clusters whose mask majority is an object)")),
      rois_correct(schema.Value("rois_correct", "ROIs", "ROIs with the right answer")),
      rois_top1(schema.Value("rois_top1", "ROIs", "ROIs of known objects whose top-1 label is right, the unknown flag aside")),
      unknown_rois(schema.Value("unknown_rois", "ROIs", "ROIs of objects the method does not know")),
      unknown_flagged(schema.Value("unknown_flagged", "ROIs", "of those, flagged unknown")),
      known_flagged_unknown(schema.Value("known_flagged_unknown", "ROIs", "ROIs of known objects flagged unknown")),
      learnt_rois(schema.Value("learnt_rois", "ROIs", "learned copies: ROIs of the objects the copy learnt (the unknown objects)")),
      learnt_named(schema.Value("learnt_named", "ROIs", "of those, named right (top-1, not flagged)")),
      segmented_objects(schema.Value("segmented_objects", "objects", "distinct objects under the view's ROIs")),
      view_failed(schema.Value("view_failed", "0/1", "a ROI is wrong, or no object was segmented (Table II)")),
      roi_iou_sum(schema.Value("roi_iou_sum", "IoU", "sum over the view's ROIs of the IoU of the ROI box (unpadded) with its object's visible mask box")),
      rois_iou_50(schema.Value("rois_iou_50", "ROIs", "ROIs whose IoU with their object's visible mask box is >= 0.5")),
      database_keypoints_by_category(schema.Label("database_keypoints_by_category", "category=mean keypoints per database image;... (cv::SIFT defaults; the same in every row)")),
      database_keypoints(schema.Value("database_keypoints", "keypoints", "mean cv::SIFT (OpenCV defaults) keypoints per database image, over all of them (the same in every row)")),
      query(schema.Timing("query", "wall time of every ROI's Query() in the view")) {}

const P07Rows& Rows() {
  static const P07Rows kRows;
  return kRows;
}

namespace {

using reports::Direction;
using reports::ResultRow;

// The paper prints success rates truncated to one decimal (42 / 52 = 80.77 -> 80.7).
std::string Truncated(double pct) { return reports::FormatFixed(std::floor(pct * 10.0 + 1e-9) / 10.0, 1); }

struct SceneCount {
  int views = 0, failures = 0;
  double rois = 0, correct = 0, top1 = 0;
};

SceneCount CountScene(const kit::RowIndex& index, const std::string& label, const std::string& scene) {
  const P07Rows& f = Rows();
  const kit::RowRefs& ok = index.Ok(label, scene);
  SceneCount c;
  c.views = static_cast<int>(ok.size() + index.FailedRows(label, scene).size());
  c.failures = static_cast<int>(kit::Sum(ok, f.view_failed) + index.FailedRows(label, scene).size());
  c.rois = kit::Sum(ok, f.rois);
  c.correct = kit::Sum(ok, f.rois_correct);
  c.top1 = kit::Sum(ok, f.rois_top1);
  return c;
}

reports::Table SceneTable(const kit::RowIndex& index, const P07Params& p, const std::string& label,
                          kit::MetricSink* sink) {
  reports::Table t;
  t.id = "table2_" + kit::IdSlug(label);
  t.title = "Table II layout, " + label + " (success rate truncated to one decimal, as the paper prints it)";
  t.columns = {"scene", "views", "failures", "success_rate_pct", "rois", "roi_accuracy", "roi_top1_flag_aside"};
  SceneCount total;
  const auto add = [&](const std::string& name, const SceneCount& c) {
    const double pct = c.views > 0 ? 100.0 * (c.views - c.failures) / c.views : 0.0;
    sink->Add("success_rate_pct/" + label + "/" + name, pct, Direction::kHigherIsBetter);
    t.rows.push_back({name, std::to_string(c.views), std::to_string(c.failures), Truncated(pct),
                      reports::FormatNumber(c.rois), c.rois > 0 ? reports::FormatFixed(c.correct / c.rois, 4) : "-",
                      c.rois > 0 ? reports::FormatFixed(c.top1 / c.rois, 4) : "-"});
  };
  for (const KitchenScene& s : p.scenes) {
    const SceneCount c = CountScene(index, label, s.name);
    total.views += c.views;
    total.failures += c.failures;
    total.rois += c.rois;
    total.correct += c.correct;
    total.top1 += c.top1;
    add(s.name, c);
  }
  add("total", total);
  sink->Add("roi_accuracy/" + label, total.rois > 0 ? total.correct / total.rois : 0.0, Direction::kHigherIsBetter);
  sink->Add("roi_top1_flag_aside/" + label, total.rois > 0 ? total.top1 / total.rois : 0.0, Direction::kHigherIsBetter);
  return t;
}

/// Table III (a): how well the unknown flag finds the objects the method does not know.
void AddUnknownMetrics(const kit::RowIndex& index, const std::string& label, kit::MetricSink* sink,
                       reports::Table* t) {
  const P07Rows& f = Rows();
  const kit::RowRefs rows = index.AllOk(label);
  const double truth = kit::Sum(rows, f.unknown_rois), hit = kit::Sum(rows, f.unknown_flagged),
               false_flags = kit::Sum(rows, f.known_flagged_unknown);
  const double recall = truth > 0 ? hit / truth : 0.0;
  const double precision = hit + false_flags > 0 ? hit / (hit + false_flags) : 0.0;
  sink->Add("unknown_recall/" + label, recall, Direction::kHigherIsBetter);
  sink->Add("unknown_precision/" + label, precision, Direction::kHigherIsBetter);
  t->rows.push_back({label, reports::FormatNumber(truth), reports::FormatNumber(hit), reports::FormatNumber(false_flags),
                     reports::FormatFixed(precision, 4), reports::FormatFixed(recall, 4)});
}

/// Table III after learning: how many ROIs of the learnt objects a learned copy names.
void AddLearntMetrics(const kit::RowIndex& index, const std::string& label, kit::MetricSink* sink, reports::Table* t) {
  const P07Rows& f = Rows();
  const kit::RowRefs rows = index.AllOk(label);
  const double truth = kit::Sum(rows, f.learnt_rois), named = kit::Sum(rows, f.learnt_named);
  const double recall = truth > 0 ? named / truth : 0.0;
  sink->Add("learnt_recall/" + label, recall, Direction::kHigherIsBetter);
  t->rows.push_back({label, reports::FormatNumber(truth), reports::FormatNumber(named), reports::FormatFixed(recall, 4)});
}

/// The stand-in database's density: keypoints per database image by category (the paper's Table I:
/// 65,000 features over 170 Semantic3D images, ~382 each). Every row carries the same counts.
void AddDatabaseDensity(const std::vector<ResultRow>& rows, kit::MetricSink* sink, reports::ExperimentReport* report) {
  const P07Rows& f = Rows();
  for (const ResultRow& r : rows) {
    const std::optional<double> all = f.database_keypoints.Get(r);
    if (!all) continue;
    sink->Add("database_keypoints_per_image", *all, Direction::kHigherIsBetter);
    reports::Table t;
    t.id = "database_density";
    t.title = "Keypoints per database image (cv::SIFT, OpenCV defaults); the paper's Semantic3D database: ~382 (65,000 / 170)";
    t.columns = {"category", "keypoints_per_image"};
    std::stringstream entries(f.database_keypoints_by_category.Get(r));
    for (std::string entry; std::getline(entries, entry, ';');) {
      const size_t eq = entry.find('=');
      if (eq != std::string::npos) t.rows.push_back({entry.substr(0, eq), entry.substr(eq + 1)});
    }
    report->tables.push_back(std::move(t));
    return;
  }
}

}  // namespace

std::vector<std::string> P07MetricNames(const P07Params& p) {
  std::vector<std::string> names{"database_keypoints_per_image"};
  const size_t plain = p.db.methods.size();
  const std::vector<std::string> labels = RowMethodLabels(p);
  for (size_t m = 0; m < labels.size(); ++m) {
    for (const KitchenScene& s : p.scenes) names.push_back("success_rate_pct/" + labels[m] + "/" + s.name);
    names.push_back("success_rate_pct/" + labels[m] + "/total");
    names.push_back("roi_accuracy/" + labels[m]);
    names.push_back("roi_top1_flag_aside/" + labels[m]);
    if (p.has_unknown && m < plain) {
      names.push_back("unknown_recall/" + labels[m]);
      names.push_back("unknown_precision/" + labels[m]);
    }
    if (m >= plain) names.push_back("learnt_recall/" + labels[m]);
    names.push_back("query_ms_mean/" + labels[m]);
  }
  if (p.report_roi_iou) names.insert(names.end(), {"roi_iou_mean", "roi_iou_50_share"});
  return names;
}

Status AggregateP07Rows(const std::vector<ResultRow>& rows, const P07Params& p, reports::ExperimentReport* report) {
  const P07Rows& f = Rows();
  const kit::RowIndex index(rows, &f.scene);
  kit::MetricSink sink(report);
  const std::vector<std::string> labels = RowMethodLabels(p);
  reports::Table unknown;
  unknown.id = "unknown_flag";
  unknown.title = "Unknown flag over the ROIs of objects the method does not know (Table III (a))";
  unknown.columns = {"method", "unknown_rois", "flagged", "known_rois_flagged", "precision", "recall"};
  reports::Table learnt;
  learnt.id = "learnt_objects";
  learnt.title = "Learned copies: ROIs of the learnt (formerly unknown) objects named right (Table III after learning)";
  learnt.columns = {"method", "learnt_object_rois", "named", "recall"};
  for (size_t m = 0; m < labels.size(); ++m) {
    report->tables.push_back(SceneTable(index, p, labels[m], &sink));
    if (p.has_unknown && m < p.db.methods.size()) AddUnknownMetrics(index, labels[m], &sink, &unknown);
    if (m >= p.db.methods.size()) AddLearntMetrics(index, labels[m], &sink, &learnt);
    sink.AddMeanTiming("query_ms_mean/" + labels[m], kit::Collect(index.AllOk(labels[m]), f.query));
  }
  if (!unknown.rows.empty()) report->tables.push_back(std::move(unknown));
  if (!learnt.rows.empty()) report->tables.push_back(std::move(learnt));
  if (p.report_roi_iou && !labels.empty()) {
    // The ROIs do not depend on the method: the first method's rows.
    const kit::RowRefs ok = index.AllOk(labels.front());
    const double rois = kit::Sum(ok, f.rois);
    const double mean = rois > 0 ? kit::Sum(ok, f.roi_iou_sum) / rois : 0.0;
    const double share = rois > 0 ? kit::Sum(ok, f.rois_iou_50) / rois : 0.0;
    sink.Add("roi_iou_mean", mean, Direction::kHigherIsBetter);
    sink.Add("roi_iou_50_share", share, Direction::kHigherIsBetter);
    reports::Table t;
    t.id = "roi_iou";
    t.title = "ROI boxes (clusters projected through the camera pose off by roi_extrinsic_error, unpadded) against "
              "their object's visible mask box";
    t.columns = {"rotation_error_deg", "translation_error_m", "rois", "iou_mean", "iou_at_least_0_5"};
    t.rows.push_back({reports::FormatNumber(p.roi_extrinsic_rotation_deg), reports::FormatNumber(p.roi_extrinsic_translation_m),
                      reports::FormatNumber(rois), reports::FormatFixed(mean, 4), reports::FormatFixed(share, 4)});
    report->tables.push_back(std::move(t));
  }
  AddDatabaseDensity(rows, &sink, report);
  return Status::Ok();
}

}  // namespace perceptbench::experiments::p07
