// The report of the "p04_edgelet_detection" family: per method and object the VOC AP, the detection rate at
// chosen FPPI values and the FPPI-vs-detection-rate curves (paper p04 Fig. 7), time per frame, and recall
// against the visible fraction (beyond the paper). Images are scored from the rows' truth and detection
// columns; an image whose row failed for a method is left out of that method's scores.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>

#include "experiments/evaluators/fppi_metrics.h"
#include "experiments/families/kit/metric_sink.h"
#include "experiments/families/kit/row_index.h"
#include "experiments/families/kit/trace_summaries.h"
#include "experiments/families/p04_edgelets/p04_family.h"
#include "reports/text_format.h"

namespace perceptbench::experiments::p04 {

P04Rows::P04Rows()
    : method_name(schema.Label("method_name", "registered method name (the method column is its label)")),
      truth(schema.Label("truth", "the image's target boxes: 'label visible_fraction x0 y0 x1 y1 ignored;...'")),
      detections(schema.Label("detections", "the method's boxes: 'label score x0 y0 x1 y1 0;...' (pixels)")),
      picture(schema.Artifact("picture", "PNG of the image with truth and best detections (evaluation.pictures)")),
      targets(schema.Value("targets", "objects", "target boxes scored (visible, not ignored)")),
      ignored(schema.Value("ignored", "objects", "targets below ignore_visible_below (neither hit nor miss)")),
      distractors(schema.Value("distractors", "objects", "untrained clutter objects in the image")),
      num_detections(schema.Value("detections_count", "boxes", "boxes the method returned")),
      true_positives(schema.Value("true_positives", "boxes", "detections matching a target at the IoU threshold")),
      false_positives(schema.Value("false_positives", "boxes", "detections matching no target (or a taken one)")),
      clutter_share(schema.Value("clutter_share", "fraction", "Canny edge pixels off the targets / all (Fig. 11)")),
      distance_m(schema.Value("distance_m", "m", "mean camera-to-target distance")),
      min_visible_fraction(schema.Value("min_visible_fraction", "fraction", "least visible target of the image")),
      detect(schema.Timing("detect", "wall time of Detect() per image")),
      stage(schema.TimingFamily("stage.", "stage.<name>", "the method's own stage times")),
      recall(schema.ValueFamily("recall.", "recall.<stage>/<object>", "count",
                                "recall diagnostics of p04_edgelets (evaluation.recall_stages)")) {}

const P04Rows& Rows() {
  static const P04Rows kRows;
  return kRows;
}

std::string EncodeBoxes(const std::vector<BoxRecord>& boxes) {
  std::string out;
  for (const BoxRecord& b : boxes) {
    if (!out.empty()) out += ';';
    out += b.label;
    for (double v : {b.score, b.x0, b.y0, b.x1, b.y1}) out += ' ' + reports::FormatGeneralC(v, 9);
    out += b.flag ? " 1" : " 0";
  }
  return out;
}

Result<std::vector<BoxRecord>> DecodeBoxes(const std::string& text) {
  std::vector<BoxRecord> out;
  std::stringstream all(text);
  for (std::string item; std::getline(all, item, ';');) {
    std::istringstream in(item);
    BoxRecord b;
    int flag = 0;
    if (!(in >> b.label >> b.score >> b.x0 >> b.y0 >> b.x1 >> b.y1 >> flag)) {
      return InvalidInput("p04 box record '" + item + "' is not 'label score x0 y0 x1 y1 flag'");
    }
    b.flag = flag != 0;
    out.push_back(std::move(b));
  }
  return out;
}

namespace {

using reports::Direction;
using reports::ResultRow;

std::string Fppi(double f) { return reports::FormatGeneralC(f); }
std::string Num(double v, int decimals = 3) { return std::isnan(v) ? "-" : reports::FormatFixedC(v, decimals); }

/// One method's images, in plan order, as the evaluators take them.
struct Scored {
  int images = 0;
  std::vector<evaluators::GroundTruthBox> truth;
  std::vector<double> visible;  // per truth box
  std::vector<evaluators::DetectionBox> detections;
};

Result<Scored> Collect(const kit::RowRefs& rows) {
  const P04Rows& f = Rows();
  Scored s;
  for (const ResultRow* r : rows) {
    PB_ASSIGN_OR_RETURN(std::vector<BoxRecord> truth, DecodeBoxes(f.truth.Get(*r)));
    PB_ASSIGN_OR_RETURN(std::vector<BoxRecord> dets, DecodeBoxes(f.detections.Get(*r)));
    for (const BoxRecord& b : truth) {
      s.truth.push_back({s.images, b.label, {b.x0, b.y0, b.x1, b.y1}, b.flag});
      s.visible.push_back(b.score);
    }
    for (const BoxRecord& b : dets) s.detections.push_back({s.images, b.label, {b.x0, b.y0, b.x1, b.y1}, b.score});
    ++s.images;
  }
  return s;
}

/// Recall per visible-fraction bin: a target counts as found when a detection of its label overlaps it at the
/// IoU threshold (any detection, whatever its score).
reports::Table RecallByVisibility(const std::vector<std::pair<std::string, Scored>>& methods, double iou) {
  const std::vector<double> edges = {0.0, 0.25, 0.5, 0.75, 1.0 + 1e-9};
  reports::Table t{"recall_by_visibility", "Recall against the target's visible fraction (any-score hits)",
                   {"method", "visible_fraction", "targets", "found", "recall"}, {}};
  for (const auto& [label, s] : methods) {
    for (size_t b = 0; b + 1 < edges.size(); ++b) {
      int n = 0, found = 0;
      for (size_t g = 0; g < s.truth.size(); ++g) {
        if (s.truth[g].ignore || s.visible[g] < edges[b] || s.visible[g] >= edges[b + 1]) continue;
        ++n;
        for (const auto& d : s.detections) {
          if (d.image == s.truth[g].image && d.label == s.truth[g].label &&
              evaluators::IntersectionOverUnion(d.box, s.truth[g].box) >= iou) {
            ++found;
            break;
          }
        }
      }
      const std::string bin = reports::FormatFixedC(edges[b], 2) + "-" + reports::FormatFixedC(std::min(1.0, edges[b + 1]), 2);
      t.rows.push_back({label, bin, std::to_string(n), std::to_string(found), n ? Num(double(found) / n) : "-"});
    }
  }
  return t;
}

/// Fig. 7 for one method: the per-object table rows, curve points, metrics and the chart.
/// `rate_means` gets, per FPPI point, the mean over the objects with occurrences of their detection rate there.
Status AddMethod(const std::string& label, const Scored& s, const P04Params& p, kit::MetricSink* sink,
                 reports::Table* objects, reports::Table* curves, reports::ExperimentReport* report,
                 std::map<double, double>* rate_means) {
  std::map<double, double> rate_sums;
  PB_ASSIGN_OR_RETURN(const auto fppi, evaluators::FppiCurves(s.truth, s.detections, s.images, p.iou_threshold));
  PB_ASSIGN_OR_RETURN(const auto voc, evaluators::VocAveragePrecision(s.truth, s.detections, p.iou_threshold));
  reports::LineChartFigure chart{"fppi_" + label, "Fig. 7: FPPI vs detection rate per object, " + label,
                                 "false positives per image", "detection rate", {}, {}};
  double ap_sum = 0;
  int ap_n = 0;
  for (const std::string& object : p.objects) {
    const evaluators::ClassFppiCurve* c = nullptr;
    for (const auto& x : fppi) c = x.label == object ? &x : c;
    const evaluators::ClassAveragePrecision* a = nullptr;
    for (const auto& x : voc.per_class) a = x.label == object ? &x : a;
    if (c == nullptr || c->num_positive == 0) continue;
    const double ap = a->average_precision;
    ap_sum += ap, ++ap_n;
    sink->Add("ap/" + object + "/" + label, ap, Direction::kHigherIsBetter);
    sink->Add("occurrences/" + object + "/" + label, c->num_positive, Direction::kHigherIsBetter);
    std::vector<std::string> row = {label, object, std::to_string(c->num_positive), std::to_string(a->num_detections),
                                    Num(ap)};
    for (double x : p.fppi_points) {
      const double rate = evaluators::DetectionRateAtFppi(*c, x);
      sink->Add("rate_at_fppi_" + Fppi(x) + "/" + object + "/" + label, rate, Direction::kHigherIsBetter);
      // The targets found at that FPPI (a count, for the claims' proportions).
      sink->Add("found_at_fppi_" + Fppi(x) + "/" + object + "/" + label, std::round(rate * c->num_positive),
                Direction::kHigherIsBetter);
      row.push_back(Num(rate));
      rate_sums[x] += rate;
    }
    const evaluators::FppiPoint& last = c->points.back();
    row.push_back(Num(last.detection_rate));
    row.push_back(Num(last.fppi));
    objects->rows.push_back(std::move(row));
    reports::LineSeries series{object, {}, {}};
    for (const auto& pt : c->points) {
      series.x.push_back(pt.fppi);
      series.y.push_back(pt.detection_rate);
      curves->rows.push_back({label, object, std::isinf(pt.score_threshold) ? "inf" : reports::FormatGeneralC(pt.score_threshold),
                              Num(pt.fppi, 4), Num(pt.detection_rate, 4)});
    }
    chart.series.push_back(std::move(series));
  }
  if (ap_n > 0) sink->Add("ap_mean/" + label, ap_sum / ap_n, Direction::kHigherIsBetter);
  for (double x : p.fppi_points) {
    if (ap_n == 0) break;
    (*rate_means)[x] = rate_sums[x] / ap_n;
    sink->Add("rate_at_fppi_" + Fppi(x) + "_mean/" + label, rate_sums[x] / ap_n, Direction::kHigherIsBetter);
  }
  if (!chart.series.empty()) report->line_charts.push_back(std::move(chart));
  return Status::Ok();
}

void AddPictures(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) {
  const P04Rows& f = Rows();
  for (const ResultRow& r : rows) {
    if (f.picture.Get(r).empty()) continue;
    reports::ImageFigure img;
    img.id = "picture_" + kit::IdSlug(r.trial_id + "_" + r.method);
    img.title = r.trial_id + ", " + r.method;
    img.caption = "Yellow: target boxes (thin: ignored, below ignore_visible_below). Green / red: the method's "
                  "highest-scoring boxes on / off a target of their label at the IoU threshold.";
    img.path = f.picture.Get(r);
    report->images.push_back(std::move(img));
  }
}

reports::Table ObjectTable(const P04Params& p) {
  reports::Table t{"per_object", "Per object: VOC AP, detection rate at FPPI points, rate and FPPI at the lowest score",
                   {"method", "object", "occurrences", "detections", "ap"}, {}};
  for (double x : p.fppi_points) t.columns.push_back("rate_at_fppi_" + Fppi(x));
  t.columns.push_back("max_rate");
  t.columns.push_back("fppi_at_max_rate");
  return t;
}

}  // namespace

std::vector<std::string> P04MetricNames(const P04Params& p) {
  std::vector<std::string> names;
  for (const MethodSpec& m : p.methods) {
    names.push_back("ap_mean/" + m.label);
    names.push_back("detect_ms_median/" + m.label);
    names.push_back("clutter_share_mean/" + m.label);
    names.push_back("true_positives/" + m.label);
    names.push_back("detections/" + m.label);
    names.push_back("targets/" + m.label);
    for (double x : p.fppi_points) names.push_back("rate_at_fppi_" + Fppi(x) + "_mean/" + m.label);
    for (const std::string& o : p.objects) {
      names.push_back("ap/" + o + "/" + m.label);
      names.push_back("occurrences/" + o + "/" + m.label);
      for (double x : p.fppi_points) {
        names.push_back("rate_at_fppi_" + Fppi(x) + "/" + o + "/" + m.label);
        names.push_back("found_at_fppi_" + Fppi(x) + "/" + o + "/" + m.label);
      }
    }
  }
  return names;
}

Status AggregateP04Rows(const std::vector<ResultRow>& rows, const P04Params& p, reports::ExperimentReport* report) {
  const P04Rows& f = Rows();
  const kit::RowIndex index(rows);
  kit::MetricSink sink(report);
  reports::Table objects = ObjectTable(p);
  reports::Table curves{"fppi_curves", "Fig. 7 curves: one point per distinct detection score",
                        {"method", "object", "score_threshold", "fppi", "detection_rate"}, {}};
  reports::Table images{"images", "Per method: images scored and failed, time per frame, clutter share",
                        {"method", "images", "failed", "detect_ms_median", "detections_per_image", "clutter_share_mean"},
                        {}};
  std::vector<std::pair<std::string, Scored>> scored;
  reports::Table selection{"operating_point",
                           "Operating point: the methods by their mean detection rate over the objects at the selection FPPI "
                           "(ties: the first listed); chosen: the highest",
                           {"method", "fppi", "objects", "occurrences", "rate_mean", "ap_mean", "chosen"},
                           {}};
  std::optional<size_t> best;
  double best_rate = -1;
  for (const MethodSpec& m : p.methods) {
    const kit::RowRefs ok = index.AllOk(m.label);
    PB_ASSIGN_OR_RETURN(Scored s, Collect(ok));
    const std::vector<double> ms = kit::Collect(ok, f.detect);
    sink.AddMedianTiming("detect_ms_median/" + m.label, ms);
    const std::optional<kit::FieldSummary> clutter = kit::Summarize(ok, f.clutter_share);
    if (clutter) sink.Add("clutter_share_mean/" + m.label, clutter->mean, Direction::kLowerIsBetter);
    const std::optional<kit::FieldSummary> dets = kit::Summarize(ok, f.num_detections);
    // Pooled over the method's scored images at its own acceptance threshold (all its boxes): precision =
    // true_positives / detections, recall = true_positives / targets (the claims' proportions, sweeps.yaml).
    sink.Add("true_positives/" + m.label, kit::Sum(ok, f.true_positives), Direction::kHigherIsBetter);
    sink.Add("detections/" + m.label, kit::Sum(ok, f.num_detections), Direction::kLowerIsBetter);
    sink.Add("targets/" + m.label, kit::Sum(ok, f.targets), Direction::kHigherIsBetter);
    std::vector<double> sorted = ms;
    std::sort(sorted.begin(), sorted.end());
    const double median = sorted.empty() ? NAN : sorted[sorted.size() / 2];
    images.rows.push_back({m.label, std::to_string(s.images), std::to_string(index.Failed(m.label)), Num(median, 2),
                           Num(dets ? dets->mean : NAN, 2), Num(clutter ? clutter->mean : NAN)});
    std::map<double, double> rate_means;
    if (s.images > 0) PB_RETURN_IF_ERROR(AddMethod(m.label, s, p, &sink, &objects, &curves, report, &rate_means));
    if (p.select_at_fppi) {
      const double rate = rate_means.count(*p.select_at_fppi) ? rate_means.at(*p.select_at_fppi) : NAN;
      int object_count = 0, occurrences = 0;
      double ap_sum = 0;
      for (const auto& r : objects.rows) {
        if (r[0] != m.label) continue;
        ++object_count, occurrences += std::stoi(r[2]), ap_sum += std::stod(r[4]);
      }
      if (!std::isnan(rate) && rate > best_rate) best_rate = rate, best = selection.rows.size();
      selection.rows.push_back({m.label, Fppi(*p.select_at_fppi), std::to_string(object_count),
                                std::to_string(occurrences), Num(rate), Num(object_count ? ap_sum / object_count : NAN),
                                ""});
    }
    scored.emplace_back(m.label, std::move(s));
  }
  if (best) selection.rows[*best].back() = "yes";
  if (p.select_at_fppi) report->tables.push_back(std::move(selection));
  report->tables.push_back(std::move(objects));
  report->tables.push_back(std::move(images));
  report->tables.push_back(RecallByVisibility(scored, p.iou_threshold));
  report->tables.push_back(std::move(curves));
  if (p.recall_stages) report->tables.push_back(RecallStagesTable(rows, p));
  AddPictures(rows, report);
  return Status::Ok();
}

}  // namespace perceptbench::experiments::p04
