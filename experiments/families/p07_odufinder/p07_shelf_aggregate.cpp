// The report of the "p07_shelf" family: Fig. 7's quantities per (condition, method): instance
// top-1 / 5 / 10 of the target, the share of the products in view found in the top n, the target's
// visible share and SIFT keypoints; the claims that fusion beats single-document retrieval when
// several products share the image and under occlusion (Sec. V-C).
#include <map>

#include "experiments/evaluators/proportion_intervals.h"
#include "experiments/families/kit/claims.h"
#include "experiments/families/kit/metric_sink.h"
#include "experiments/families/kit/row_index.h"
#include "experiments/families/p07_odufinder/p07_shelf.h"
#include "reports/text_format.h"

namespace perceptbench::experiments::p07 {

ShelfRows::ShelfRows()
    : method_name(schema.Label("method_name", "registered method name (the method column is its label)")),
      target(schema.Label("target", "the target product's id")),
      neighbours(schema.Label("neighbours", "the neighbour products placed, ';'-separated (conditions use the first ones)")),
      distance_m(schema.Value("distance_m", "m", "camera to the target's centre")),
      yaw_deg(schema.Value("yaw_deg", "deg", "camera yaw off the catalogue's frontal view")),
      rank(schema.ValueFamily("rank.", "rank.<condition>", "rank", "the target's rank among labels with evidence (0: not ranked)")),
      family_top1(schema.ValueFamily("family_top1.", "family_top1.<condition>", "0/1", "the top-1 label is of the target's family")),
      found(schema.ValueFamily("found.", "found.<condition>", "fraction", "products in view found in the top n (n = products in view)")),
      in_view(schema.ValueFamily("in_view.", "in_view.<condition>", "products", "products with a visible pixel, the target included")),
      visible(schema.ValueFamily("visible.", "visible.<condition>", "fraction", "the target's mask pixels / its pixels alone")),
      target_keypoints(schema.ValueFamily("target_keypoints.", "target_keypoints.<condition>", "keypoints", "SIFT keypoints on the target's mask")),
      keypoints(schema.ValueFamily("keypoints.", "keypoints.<condition>", "keypoints", "SIFT keypoints in the image")),
      clusters(schema.ValueFamily("clusters.", "clusters.<condition>", "clusters", "clusters queried (>= s_cluster keypoints)")),
      clustered_keypoints(schema.ValueFamily("clustered_keypoints.", "clustered_keypoints.<condition>", "keypoints",
                                             "keypoints in the queried clusters (cluster_purity)")),
      majority_keypoints(schema.ValueFamily("majority_keypoints.", "majority_keypoints.<condition>", "keypoints",
                                            "keypoints of queried clusters on their cluster's majority product (cluster_purity)")),
      merged_clusters(schema.ValueFamily("merged_clusters.", "merged_clusters.<condition>", "clusters",
                                         "queried clusters in which a second product holds >= 20 % of the keypoints (p07_cluster_purity.h)")),
      covered_products(schema.ValueFamily("covered_products.", "covered_products.<condition>", "products",
                                          "products in view that are the majority of a queried cluster of purity >= 0.8 (p07_cluster_purity.h)")),
      query(schema.Timing("query", "every condition's Query() of the trial")) {}

const ShelfRows& ShRows() {
  static const ShelfRows kRows;
  return kRows;
}

namespace {

using reports::Direction;
using reports::ResultRow;

struct ConditionCount {
  int n = 0, top1 = 0, top5 = 0, top10 = 0, family_top1 = 0;
  double found = 0, visible = 0, target_keypoints = 0, keypoints = 0;
};

ConditionCount Count(const kit::RowRefs& rows, const std::string& condition) {
  const ShelfRows& f = ShRows();
  ConditionCount c;
  for (const ResultRow* r : rows) {
    const std::optional<double> rank = f.rank.At(f.rank.prefix() + condition).Get(*r);
    if (!rank) continue;
    ++c.n;
    c.top1 += *rank == 1;
    c.top5 += *rank >= 1 && *rank <= 5;
    c.top10 += *rank >= 1 && *rank <= 10;
    c.family_top1 += f.family_top1.At(f.family_top1.prefix() + condition).Get(*r).value_or(0) == 1.0;
    c.found += f.found.At(f.found.prefix() + condition).Get(*r).value_or(0);
    c.visible += f.visible.At(f.visible.prefix() + condition).Get(*r).value_or(0);
    c.target_keypoints += f.target_keypoints.At(f.target_keypoints.prefix() + condition).Get(*r).value_or(0);
    c.keypoints += f.keypoints.At(f.keypoints.prefix() + condition).Get(*r).value_or(0);
  }
  return c;
}

double Share(int k, int n) { return n > 0 ? double(k) / n : 0.0; }
double Mean(double sum, int n) { return n > 0 ? sum / n : 0.0; }

/// The over-segmentation against the masks, pooled over a condition's views (rows without clusters
/// grown, e.g. single-document methods, hold none).
struct PurityCount {
  int views = 0;
  double clusters = 0, clustered = 0, majority = 0, merged = 0, covered = 0, in_view = 0;
};
PurityCount CountPurity(const kit::RowRefs& rows, const std::string& condition) {
  const ShelfRows& f = ShRows();
  PurityCount c;
  for (const ResultRow* r : rows) {
    const std::optional<double> clustered = f.clustered_keypoints.At(f.clustered_keypoints.prefix() + condition).Get(*r);
    if (!clustered) continue;
    ++c.views;
    c.clustered += *clustered;
    c.clusters += f.clusters.At(f.clusters.prefix() + condition).Get(*r).value_or(0);
    c.majority += f.majority_keypoints.At(f.majority_keypoints.prefix() + condition).Get(*r).value_or(0);
    c.merged += f.merged_clusters.At(f.merged_clusters.prefix() + condition).Get(*r).value_or(0);
    c.covered += f.covered_products.At(f.covered_products.prefix() + condition).Get(*r).value_or(0);
    c.in_view += f.in_view.At(f.in_view.prefix() + condition).Get(*r).value_or(0);
  }
  return c;
}
double Ratio(double a, double b) { return b > 0 ? a / b : 0.0; }

/// "0.40-0.60": a visible-share bin in metric names and tables.
std::string BinName(const std::pair<double, double>& bin) {
  return reports::FormatFixed(bin.first, 2) + "-" + reports::FormatFixed(bin.second, 2);
}

/// The bin of a visible share (low < share <= high; the first bin's low inclusive), or -1.
int BinOf(const std::vector<std::pair<double, double>>& bins, double share) {
  for (size_t b = 0; b < bins.size(); ++b) {
    if ((share > bins[b].first || (b == 0 && share >= bins[b].first)) && share <= bins[b].second) return static_cast<int>(b);
  }
  return -1;
}

void AddClusterPurity(const kit::RowIndex& index, const ShelfParams& p, kit::MetricSink* sink,
                      reports::ExperimentReport* report) {
  reports::Table t;
  t.id = "cluster_purity";
  t.title = "The over-segmentation's queried clusters against the true masks (beyond the paper): purity = keypoints "
            "on the cluster's majority product / clustered keypoints (pooled); merged = clusters in which a second "
            "product holds >= 20 % of the keypoints; covered = products in view that are the majority of a cluster "
            "of purity >= 0.8";
  t.columns = {"condition", "method", "views", "clusters_per_view", "purity", "merged_share", "products_covered"};
  for (const ShelfCondition& c : p.conditions) {
    for (const DatabaseMethod& m : p.catalogue.methods) {
      const PurityCount n = CountPurity(index.AllOk(m.spec.label), c.name);
      if (n.views == 0) continue;
      const std::string k = c.name + "/" + m.spec.label;
      // Purity and the merged share are of clusters: none without a queried cluster.
      const bool any = n.clusters > 0;
      if (any) {
        sink->Add("purity/" + k, Ratio(n.majority, n.clustered), Direction::kHigherIsBetter);
        sink->Add("merged/" + k, Ratio(n.merged, n.clusters), Direction::kLowerIsBetter);
      }
      sink->Add("covered/" + k, Ratio(n.covered, n.in_view), Direction::kHigherIsBetter);
      t.rows.push_back({c.name, m.spec.label, std::to_string(n.views), reports::FormatFixed(Ratio(n.clusters, n.views), 2),
                        any ? reports::FormatFixed(Ratio(n.majority, n.clustered), 4) : "",
                        any ? reports::FormatFixed(Ratio(n.merged, n.clusters), 4) : "",
                        reports::FormatFixed(Ratio(n.covered, n.in_view), 4)});
    }
  }
  report->tables.push_back(std::move(t));
}

void AddTop1ByVisible(const kit::RowIndex& index, const ShelfParams& p, kit::MetricSink* sink,
                      reports::ExperimentReport* report) {
  const ShelfRows& f = ShRows();
  reports::Table t;
  t.id = "top1_by_visible";
  t.title = "Instance top-1 against the target's visible share (beyond the paper): every condition's views, binned "
            "(low < share <= high), Wilson 95 % interval";
  t.columns = {"visible_share", "method", "views", "top1", "top1_ci95_low", "top1_ci95_high"};
  reports::LineChartFigure chart;
  chart.id = "top1_by_visible";
  chart.title = "Instance top-1 vs the target's visible share (bin middles)";
  chart.x_label = "visible share of the target";
  chart.y_label = "top-1";
  for (const DatabaseMethod& m : p.catalogue.methods) {
    std::vector<int> n(p.visible_bins.size(), 0), top1(p.visible_bins.size(), 0);
    for (const ResultRow* r : index.AllOk(m.spec.label)) {
      for (const ShelfCondition& c : p.conditions) {
        const std::optional<double> rank = f.rank.At(f.rank.prefix() + c.name).Get(*r);
        const std::optional<double> visible = f.visible.At(f.visible.prefix() + c.name).Get(*r);
        if (!rank || !visible) continue;
        const int b = BinOf(p.visible_bins, *visible);
        if (b < 0) continue;
        ++n[static_cast<size_t>(b)];
        top1[static_cast<size_t>(b)] += *rank == 1;
      }
    }
    reports::LineSeries series;
    series.name = m.spec.label;
    for (size_t b = 0; b < p.visible_bins.size(); ++b) {
      const std::string bin = BinName(p.visible_bins[b]);
      const evaluators::Interval ci = evaluators::WilsonInterval(top1[b], n[b]);
      if (n[b] > 0) {
        sink->Add("top1_by_visible/" + bin + "/" + m.spec.label, Share(top1[b], n[b]), Direction::kHigherIsBetter);
        series.x.push_back(0.5 * (p.visible_bins[b].first + p.visible_bins[b].second));
        series.y.push_back(Share(top1[b], n[b]));
      }
      t.rows.push_back({bin, m.spec.label, std::to_string(n[b]), reports::FormatFixed(Share(top1[b], n[b]), 4),
                        n[b] > 0 ? reports::FormatFixed(ci.low, 4) : "", n[b] > 0 ? reports::FormatFixed(ci.high, 4) : ""});
    }
    chart.series.push_back(std::move(series));
  }
  report->tables.push_back(std::move(t));
  report->line_charts.push_back(std::move(chart));
}

}  // namespace

std::vector<std::string> ShelfMetricNames(const ShelfParams& p) {
  std::vector<std::string> names;
  for (const ShelfCondition& c : p.conditions) {
    names.push_back("target_keypoints/" + c.name);
    names.push_back("visible/" + c.name);
    for (const DatabaseMethod& m : p.catalogue.methods) {
      for (const char* q : {"top1/", "top5/", "top10/", "family_top1/", "found/"}) {
        names.push_back(q + c.name + "/" + m.spec.label);
      }
    }
  }
  for (const DatabaseMethod& m : p.catalogue.methods) {
    for (const ShelfCondition& c : p.conditions) {
      if (!p.cluster_purity) break;
      for (const char* q : {"purity/", "merged/", "covered/"}) names.push_back(q + c.name + "/" + m.spec.label);
    }
    for (const auto& bin : p.visible_bins) names.push_back("top1_by_visible/" + BinName(bin) + "/" + m.spec.label);
  }
  return names;
}

Status AggregateShelfRows(const std::vector<ResultRow>& rows, const ShelfParams& p, reports::ExperimentReport* report) {
  const kit::RowIndex index(rows);
  kit::MetricSink sink(report);
  reports::Table t;
  t.id = "fig7";
  t.title = "Fig. 7 quantities: the target's instance top-1 / 5 / 10, products in view found in the top n, the "
            "target's visible share and SIFT keypoints, per condition and method (unknown flag aside)";
  t.columns = {"condition", "method", "views", "top1", "top5", "top10", "family_top1", "in_view_found", "visible",
               "target_keypoints", "image_keypoints"};
  for (const ShelfCondition& c : p.conditions) {
    bool first = true;
    std::map<std::string, ConditionCount> by_label;
    for (const DatabaseMethod& m : p.catalogue.methods) {
      const ConditionCount n = Count(index.AllOk(m.spec.label), c.name);
      by_label[m.spec.label] = n;
      const std::string k = c.name + "/" + m.spec.label;
      sink.Add("top1/" + k, Share(n.top1, n.n), Direction::kHigherIsBetter);
      sink.Add("top5/" + k, Share(n.top5, n.n), Direction::kHigherIsBetter);
      sink.Add("top10/" + k, Share(n.top10, n.n), Direction::kHigherIsBetter);
      sink.Add("family_top1/" + k, Share(n.family_top1, n.n), Direction::kHigherIsBetter);
      sink.Add("found/" + k, Mean(n.found, n.n), Direction::kHigherIsBetter);
      if (first) {
        sink.Add("target_keypoints/" + c.name, Mean(n.target_keypoints, n.n), Direction::kHigherIsBetter);
        sink.Add("visible/" + c.name, Mean(n.visible, n.n), Direction::kHigherIsBetter);
        first = false;
      }
      t.rows.push_back({c.name, m.spec.label, std::to_string(n.n), reports::FormatFixed(Share(n.top1, n.n), 4),
                        reports::FormatFixed(Share(n.top5, n.n), 4), reports::FormatFixed(Share(n.top10, n.n), 4),
                        reports::FormatFixed(Share(n.family_top1, n.n), 4),
                        reports::FormatFixed(Mean(n.found, n.n), 4), reports::FormatFixed(Mean(n.visible, n.n), 3),
                        reports::FormatFixed(Mean(n.target_keypoints, n.n), 1), reports::FormatFixed(Mean(n.keypoints, n.n), 1)});
    }
    if (p.fused_label.empty()) continue;
    const ConditionCount& a = by_label[p.fused_label];
    if (c.name == p.family_condition) {
      report->claims.push_back(kit::ClaimHigherProportion(
          "family_beats_instance_" + c.name,
          "Sec. VII-B (Fig. 7, row 4): the right family (make) is found more often than the right flavour (" + c.name +
              ", " + p.fused_label + ")",
          {"family top-1", a.family_top1, a.n}, {"instance top-1", a.top1, a.n}));
    }
    if (c.neighbours == 0 && c.occlusion == 0) continue;
    const ConditionCount& b = by_label[p.single_label];
    report->claims.push_back(kit::ClaimHigherProportion(
        "fusion_beats_single_" + c.name,
        "Sec. V-C: summing the votes of the over-segmentation's clusters finds the target more often than one "
        "document of the whole image (" + c.name + ": " + std::to_string(c.neighbours) + " neighbours, " +
            reports::FormatFixed(100.0 * c.occlusion, 0) + " % of its width covered)",
        {p.fused_label + " top-1", a.top1, a.n}, {p.single_label + " top-1", b.top1, b.n}));
  }
  report->tables.push_back(std::move(t));
  if (p.cluster_purity) AddClusterPurity(index, p, &sink, report);
  if (!p.visible_bins.empty()) AddTop1ByVisible(index, p, &sink, report);
  return Status::Ok();
}

}  // namespace perceptbench::experiments::p07
