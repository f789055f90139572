#include "experiments/families/kit/group_summaries.h"

#include <algorithm>

#include "reports/text_format.h"

namespace perceptbench::experiments::kit {
namespace {

void SortByX(reports::LineSeries* s) {
  std::vector<std::pair<double, double>> xy;
  for (size_t i = 0; i < s->x.size(); ++i) xy.emplace_back(s->x[i], s->y[i]);
  std::sort(xy.begin(), xy.end());
  for (size_t i = 0; i < xy.size(); ++i) std::tie(s->x[i], s->y[i]) = xy[i];
}

}  // namespace

namespace {

// "<field>/[<group>/]<method>".
std::string MeanMetricName(const ValueField& field, const std::string& group, const std::string& method) {
  return field.key() + "/" + (group.empty() ? "" : group + "/") + method;
}

}  // namespace

std::vector<std::string> MeansMetricNames(const std::vector<std::string>& methods, const std::vector<std::string>& groups,
                                          const std::vector<Headline>& headlines) {
  std::vector<std::string> names;
  for (const std::string& m : methods) {
    for (const std::string& g : groups) {
      for (const Headline& h : headlines) names.push_back(MeanMetricName(*h.field, g, m));
    }
  }
  return names;
}

reports::Table MeansByMethodAndGroup(const std::string& id, const std::string& title, const RowIndex& index,
                                     const std::vector<std::string>& methods, const std::vector<std::string>& groups,
                                     const std::vector<Headline>& headlines, const TimingField& timing,
                                     MetricSink* sink) {
  reports::Table table{id, title, {"method", "group", "rows_ok", "rows_failed"}, {}};
  for (const Headline& h : headlines) table.columns.push_back(h.field->key());
  table.columns.push_back(timing.key() + "_ms_mean");
  for (const std::string& m : methods) {
    for (const std::string& g : groups) {
      const RowRefs& rs = index.Ok(m, g);
      std::vector<std::string> line{m, g.empty() ? "all" : g, std::to_string(rs.size()),
                                    std::to_string(index.Failed(m))};
      for (const Headline& h : headlines) {
        const auto s = Summarize(rs, *h.field);
        if (s) sink->Add(MeanMetricName(*h.field, g, m), s->mean, h.direction);
        line.push_back(s ? reports::FormatFixed(s->mean, 4) : "");
      }
      const auto ms = Summarize(rs, timing);
      line.push_back(ms ? reports::FormatFixed(ms->mean, 2) : "");
      table.rows.push_back(std::move(line));
    }
  }
  return table;
}

std::vector<reports::LineChartFigure> MeanCurvesOverGroups(const RowIndex& index,
                                                           const std::vector<std::string>& methods,
                                                           const std::vector<const ValueField*>& fields,
                                                           const ValueField& x_field, const std::string& id_prefix,
                                                           const std::string& title_tail, const std::string& x_label) {
  std::vector<reports::LineChartFigure> charts;
  for (const ValueField* field : fields) {
    reports::LineChartFigure fig;
    fig.id = id_prefix + field->key();
    fig.title = field->key() + title_tail;
    fig.x_label = x_label;
    fig.y_label = field->key();
    for (const std::string& m : methods) {
      reports::LineSeries s{m, {}, {}};
      for (const std::string& g : index.Groups(m)) {
        const RowRefs& rs = index.Ok(m, g);
        const auto mean = Summarize(rs, *field);
        const auto x = x_field.Get(*rs.front());
        if (!mean || !x) continue;
        s.x.push_back(*x);
        s.y.push_back(mean->mean);
      }
      SortByX(&s);
      if (!s.x.empty()) fig.series.push_back(s);
    }
    if (!fig.series.empty()) charts.push_back(std::move(fig));
  }
  return charts;
}

}  // namespace perceptbench::experiments::kit
