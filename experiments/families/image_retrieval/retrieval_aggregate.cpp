// The report of the "image_retrieval" family: top-1, top-k, mAP and time per query for each method,
// the summary table and a per-category table. A protocol sweep over the query condition aggregates
// each condition's rows here (metric names get "@condition=<name>") and lays them side by side.
#include "experiments/families/image_retrieval/retrieval_family.h"
#include "experiments/families/kit/group_summaries.h"
#include "experiments/families/kit/metric_sink.h"
#include "experiments/families/kit/row_index.h"
#include "reports/text_format.h"

namespace perceptbench::experiments::retrieval {

RetrievalRows::RetrievalRows()
    : method_name(schema.Label("method_name", "registered method name (the method column is its label)")),
      category(schema.Label("category", "product category of the query object")),
      object(schema.Label("object", "object id of the query image (the right answer)")),
      query_view(schema.Label("query_view", "index of the query view (query_views)")),
      predicted(schema.Label("predicted", "the method's top-ranked object id")),
      nearest_id(schema.Label("nearest_id", "the best-matching database image")),
      top1(schema.Value("top1", "fraction", "top-1: the top-ranked object is the query's (1 / n when n objects tie at the top)")),
      tied_at_top(schema.Value("tied_at_top", "objects", "objects sharing the best score (0: the query matched nothing)")),
      top_k_hit(schema.Value("top_k", "0/1", "the query's object is among the top_k ranked")),
      truth_rank(schema.Value("truth_rank", "rank", "1-based rank of the query's object (unranked: the mean rank of the unranked objects)")),
      average_precision(schema.Value("average_precision", "", "AP of the ranking (one relevant object: 1 / rank)")),
      query(schema.Timing("query", "wall time of Query(), including features on a cache miss")),
      search(schema.Timing("search", "the method's stages other than image and features: the retrieval proper")),
      stage(schema.TimingFamily("stage.", "stage.<name>", "the method's own stage times")) {}

const RetrievalRows& Rows() {
  static const RetrievalRows kRows;
  return kRows;
}

namespace {

using reports::Direction;
using reports::ResultRow;

std::vector<kit::Headline> Headlines() {
  const RetrievalRows& f = Rows();
  return {{&f.top1, Direction::kHigherIsBetter},
          {&f.top_k_hit, Direction::kHigherIsBetter},
          {&f.average_precision, Direction::kHigherIsBetter},
          {&f.truth_rank, Direction::kLowerIsBetter}};
}

/// Per method and category: queries and top-1 (which product kinds the methods confuse).
reports::Table PerCategory(const kit::RowIndex& index, const RetrievalReportInput& in) {
  const RetrievalRows& f = Rows();
  reports::Table t;
  t.id = "per_category";
  t.title = "Top-1 per method and category (ok rows)";
  t.columns = {"method", "category", "queries", "top1"};
  for (const MethodSpec& m : in.params->methods) {
    const kit::RowRefs& rows = index.Ok(m.label);
    for (const std::string& c : in.params->categories) {
      const auto s = kit::Summarize(kit::Where(rows, f.category, c), f.top1);
      t.rows.push_back({m.label, c, std::to_string(s ? s->n : 0), s ? reports::FormatFixed(s->mean, 4) : "-"});
    }
  }
  return t;
}

}  // namespace

std::vector<std::string> RetrievalMetricNames(const RetrievalReportInput& in) {
  const std::vector<std::string> methods = MethodLabels(in.params->methods);
  std::vector<std::string> names = kit::MeansMetricNames(methods, {""}, Headlines());
  for (const std::string& m : methods) {
    names.push_back("search_ms_mean/" + m);
    names.push_back("query_ms_mean/" + m);
  }
  names.push_back("features_ms_mean");
  return names;
}

Status AggregateRetrievalRows(const std::vector<ResultRow>& rows, const RetrievalReportInput& in,
                              reports::ExperimentReport* report) {
  const RetrievalRows& f = Rows();
  const kit::RowIndex index(rows);
  const std::vector<std::string> methods = MethodLabels(in.params->methods);
  kit::MetricSink sink(report);
  const std::string title = "Condition '" + in.params->condition + "': " + std::to_string(in.objects) +
                            " objects; means per method (ok rows); top_k = " + std::to_string(in.params->top_k);
  report->tables.push_back(
      kit::MeansByMethodAndGroup("summary", title, index, methods, {""}, Headlines(), f.search, &sink));
  std::vector<double> features;
  for (const std::string& m : methods) {
    const kit::RowRefs all = index.AllOk(m);
    sink.AddMeanTiming("search_ms_mean/" + m, kit::Collect(all, f.search));
    sink.AddMeanTiming("query_ms_mean/" + m, kit::Collect(all, f.query));
    for (double ms : kit::Collect(all, f.stage.At("stage.features"))) features.push_back(ms);
  }
  // A query image's features are computed once (the first method to ask) and shared.
  if (!features.empty()) sink.AddMeanTiming("features_ms_mean", features);
  report->tables.push_back(PerCategory(index, in));
  return Status::Ok();
}

}  // namespace perceptbench::experiments::retrieval
