// The report of the "p05_normals" family (Fig. 3): per normal method, pooled over every frame of
// every sequence, the time per frame, the mean error and the share within within_deg per pixel class,
// the share of depth pixels given a normal, the labels' precision and recall (planar pixels, and every
// pixel with a true normal); and the kd-tree's time over the integral image's (the paper's "45x faster").
#include <map>
#include <string>
#include <utility>

#include "experiments/families/kit/metric_sink.h"
#include "experiments/families/kit/row_index.h"
#include "experiments/families/p05_manhattan/p05_normals_family.h"
#include "reports/text_format.h"

namespace perceptbench::experiments::p05fam {

P05NormalsRows::P05NormalsRows()
    : group(schema.Label("group", "the sequence's name (sequences[i].name)")),
      frames(schema.Value("frames", "frames", "processed frames (every frame_step-th pose)")),
      depth_pixels(schema.Value("depth_pixels", "pixels", "pixels with a depth return, over the frames")),
      estimated_pixels(schema.Value("estimated_pixels", "pixels", "depth pixels the method gave a normal")),
      pixels(schema.ValueFamily("pixels.", "pixels.<planar|edge|border>", "pixels", "pixels of the class (true normals)")),
      estimated(schema.ValueFamily("estimated.", "estimated.<class>", "pixels", "pixels of the class with an estimate")),
      within(schema.ValueFamily("within.", "within.<class>", "pixels", "estimates within within_deg of the truth")),
      error_sum_deg(schema.ValueFamily("error_sum_deg.", "error_sum_deg.<class>", "deg",
                                       "sum of the estimates' angles to the truth")),
      label_true_positive(schema.ValueFamily("label_true_positive.", "label_true_positive.<class>", "pixels",
                                             "pixels of the class labelled as the truth labels them (X, Y or Z)")),
      label_predicted(schema.ValueFamily("label_predicted.", "label_predicted.<class>", "pixels",
                                         "pixels of the class given a label X, Y or Z")),
      label_truth(schema.ValueFamily("label_truth.", "label_truth.<class>", "pixels",
                                     "pixels of the class the true normals label X, Y or Z")),
      normals_ms_per_frame(schema.Timing("normals_ms_per_frame", "the method's normals of one frame (fill included)")) {}

const P05NormalsRows& NormalsRows() {
  static const P05NormalsRows kRows;
  return kRows;
}

namespace {

using reports::Direction;
using reports::ResultRow;

double KeyedSum(const kit::RowRefs& rows, const kit::KeyedField<kit::ValueField>& f, const std::string& key) {
  return kit::Sum(rows, f.At(f.prefix() + key));
}

std::optional<double> Ratio(double a, double b) { return b > 0 ? std::optional<double>(a / b) : std::nullopt; }

/// One method's pooled numbers.
struct MethodSummary {
  std::optional<double> ms;
  std::map<std::string, std::optional<double>> error, within;  // by class name
  std::map<std::string, std::optional<double>> precision, recall;  // by class name, and "all"
  std::optional<double> estimated_share;
};

MethodSummary Summarise(const kit::RowRefs& rows) {
  const P05NormalsRows& f = NormalsRows();
  MethodSummary m;
  if (const auto t = kit::Summarize(rows, f.normals_ms_per_frame)) m.ms = t->mean;
  double true_positive = 0, predicted = 0, truth = 0;
  for (const auto& [c, name] : ScoredClasses()) {
    m.error[name] = Ratio(KeyedSum(rows, f.error_sum_deg, name), KeyedSum(rows, f.estimated, name));
    m.within[name] = Ratio(KeyedSum(rows, f.within, name), KeyedSum(rows, f.pixels, name));
    const double tp = KeyedSum(rows, f.label_true_positive, name), pr = KeyedSum(rows, f.label_predicted, name),
                 tr = KeyedSum(rows, f.label_truth, name);
    m.precision[name] = Ratio(tp, pr);
    m.recall[name] = Ratio(tp, tr);
    true_positive += tp;
    predicted += pr;
    truth += tr;
  }
  m.estimated_share = Ratio(kit::Sum(rows, f.estimated_pixels), kit::Sum(rows, f.depth_pixels));
  m.precision["all"] = Ratio(true_positive, predicted);
  m.recall["all"] = Ratio(true_positive, truth);
  return m;
}

std::string Cell(const std::optional<double>& v, int decimals) {
  return v ? reports::FormatFixed(*v, decimals) : std::string("-");
}

}  // namespace

std::vector<std::string> P05NormalsMetricNames(const P05NormalsParams& p) {
  std::vector<std::string> names;
  bool integral = false, kdtree = false;
  for (const auto& m : p.methods) {
    names.push_back("normals_ms/" + m.name);
    for (const auto& [c, name] : ScoredClasses()) {
      names.push_back(std::string(name) + "_error_deg/" + m.name);
      names.push_back(std::string(name) + "_within/" + m.name);
    }
    for (const char* n : {"estimated_share/", "label_precision/", "label_recall/", "planar_label_precision/",
                          "planar_label_recall/"}) {
      names.push_back(n + m.name);
    }
    integral = integral || m.kind == NormalKind::kIntegral;
    kdtree = kdtree || m.kind == NormalKind::kKdTree;
  }
  if (integral && kdtree) names.push_back("kdtree_over_integral_time");
  return names;
}

Status AggregateP05NormalsRows(const std::vector<ResultRow>& rows, const P05NormalsParams& p,
                               reports::ExperimentReport* report) {
  const P05NormalsRows& f = NormalsRows();
  const kit::RowIndex index(rows, &f.group);
  kit::MetricSink sink(report);
  reports::Table t;
  t.id = "fig3";
  t.title = "Fig. 3: per normal method, ms per frame, mean error (deg) and share within " +
            reports::FormatNumber(p.within_deg) + " deg of the true normals on planar / edge / border pixels, "
            "share of depth pixels with a normal, label precision and recall at " + reports::FormatNumber(p.label_deg) +
            " deg on planar pixels and on every pixel with a true normal";
  t.columns = {"method", "ms/frame", "planar error", "planar within", "edge error", "edge within", "border error",
               "border within", "with normal", "planar label precision", "planar label recall", "label precision",
               "label recall"};
  std::optional<double> integral_ms, kdtree_ms;
  for (const auto& m : p.methods) {
    const kit::RowRefs ok = index.AllOk(m.name);
    const MethodSummary s = Summarise(ok);
    sink.AddMeanTiming("normals_ms/" + m.name, kit::Collect(ok, f.normals_ms_per_frame));
    for (const auto& [c, name] : ScoredClasses()) {
      if (s.error.at(name)) sink.Add(std::string(name) + "_error_deg/" + m.name, *s.error.at(name), Direction::kLowerIsBetter);
      if (s.within.at(name)) sink.Add(std::string(name) + "_within/" + m.name, *s.within.at(name), Direction::kHigherIsBetter);
    }
    if (s.estimated_share) sink.Add("estimated_share/" + m.name, *s.estimated_share, Direction::kHigherIsBetter);
    for (const auto& [key, prefix] : {std::pair<const char*, const char*>{"all", ""}, {"planar", "planar_"}}) {
      if (s.precision.at(key)) sink.Add(std::string(prefix) + "label_precision/" + m.name, *s.precision.at(key), Direction::kHigherIsBetter);
      if (s.recall.at(key)) sink.Add(std::string(prefix) + "label_recall/" + m.name, *s.recall.at(key), Direction::kHigherIsBetter);
    }
    if (m.kind == NormalKind::kIntegral && !integral_ms) integral_ms = s.ms;
    if (m.kind == NormalKind::kKdTree && !kdtree_ms) kdtree_ms = s.ms;
    t.rows.push_back({m.name, Cell(s.ms, 1), Cell(s.error.at("planar"), 2), Cell(s.within.at("planar"), 3),
                      Cell(s.error.at("edge"), 2), Cell(s.within.at("edge"), 3), Cell(s.error.at("border"), 2),
                      Cell(s.within.at("border"), 3), Cell(s.estimated_share, 3), Cell(s.precision.at("planar"), 3),
                      Cell(s.recall.at("planar"), 3), Cell(s.precision.at("all"), 3), Cell(s.recall.at("all"), 3)});
  }
  // The first kd-tree method's time over the first integral method's (Fig. 3 caption: "45x faster").
  if (integral_ms && kdtree_ms && *integral_ms > 0) {
    sink.AddTiming("kdtree_over_integral_time", *kdtree_ms / *integral_ms, Direction::kHigherIsBetter);
  }
  report->tables.push_back(std::move(t));
  return Status::Ok();
}

}  // namespace perceptbench::experiments::p05fam
