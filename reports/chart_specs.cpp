// Vega-Lite specs of the typed figures of the result model (html_parts.h).
#include <algorithm>
#include <cmath>
#include <limits>

#include "reports/html_parts.h"

namespace perceptbench::reports::html {
namespace {

using nlohmann::json;

// A JSON number for chart data, or null for non-finite values (Vega treats null as missing).
json ChartNum(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

}  // namespace

json ConfusionSpec(const ConfusionMatrixFigure& f) {
  json values = json::array();
  for (size_t r = 0; r < f.labels.size(); ++r) {
    double total = 0;
    for (double c : f.counts[r]) total += std::isfinite(c) ? c : 0;
    for (size_t c = 0; c < f.labels.size(); ++c) {
      const double count = f.counts[r][c];
      values.push_back({{"truth", f.labels[r]},
                        {"predicted", f.labels[c]},
                        {"count", ChartNum(count)},
                        {"fraction", ChartNum(total > 0 ? count / total : 0.0)}});
    }
  }
  const size_t n = std::max<size_t>(f.labels.size(), 1);
  const int step = std::clamp(static_cast<int>(420 / n), 10, 44);
  json layers = json::array();
  layers.push_back({{"mark", "rect"},
                    {"encoding",
                     {{"color",
                       {{"field", "fraction"},
                        {"type", "quantitative"},
                        {"title", "Fraction of row"},
                        {"scale", {{"scheme", "blues"}, {"domain", {0, 1}}}}}},
                      {"tooltip",
                       {{{"field", "truth"}, {"type", "nominal"}, {"title", "Truth"}},
                        {{"field", "predicted"}, {"type", "nominal"}, {"title", "Predicted"}},
                        {{"field", "count"}, {"type", "quantitative"}, {"title", "Count"}},
                        {{"field", "fraction"}, {"type", "quantitative"}, {"format", ".3f"}}}}}}});
  if (f.labels.size() <= 20) {
    layers.push_back(
        {{"mark", {{"type", "text"}, {"fontSize", 10}}},
         {"encoding",
          {{"text", {{"field", "count"}, {"type", "quantitative"}}},
           {"color", {{"condition", {{"test", "datum.fraction > 0.5"}, {"value", "white"}}},
                      {"value", "black"}}}}}});
  }
  return {{"data", {{"values", values}}},
          {"width", {{"step", step}}},
          {"height", {{"step", step}}},
          {"encoding",
           {{"x", {{"field", "predicted"}, {"type", "nominal"}, {"sort", f.labels}, {"title", "Predicted"}}},
            {"y", {{"field", "truth"}, {"type", "nominal"}, {"sort", f.labels}, {"title", "Truth"}}}}},
          {"layer", layers}};
}

json LineSpec(const LineChartFigure& f) {
  json values = json::array();
  auto add = [&](const std::vector<LineSeries>& list, const char* source) {
    for (const LineSeries& s : list) {
      for (size_t i = 0; i < s.x.size(); ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
        values.push_back({{"series", s.name}, {"source", source}, {"x", s.x[i]}, {"y", s.y[i]}});
      }
    }
  };
  add(f.series, "ours");
  add(f.published, "paper");
  return {{"width", 560},
          {"height", 300},
          {"data", {{"values", values}}},
          {"mark", {{"type", "line"}, {"point", true}}},
          {"encoding",
           {{"x", {{"field", "x"}, {"type", "quantitative"}, {"title", f.x_label}}},
            {"y", {{"field", "y"}, {"type", "quantitative"}, {"title", f.y_label}}},
            {"color", {{"field", "series"}, {"type", "nominal"}, {"title", "Series"}}},
            {"strokeDash",
             {{"field", "source"},
              {"type", "nominal"},
              {"title", "Source"},
              {"scale", {{"domain", {"ours", "paper"}}, {"range", {{1, 0}, {6, 4}}}}}}},
            {"tooltip",
             {{{"field", "series"}, {"type", "nominal"}},
              {{"field", "source"}, {"type", "nominal"}},
              {{"field", "x"}, {"type", "quantitative"}, {"title", f.x_label}},
              {{"field", "y"}, {"type", "quantitative"}, {"title", f.y_label}}}}}}};
}

json BarSpec(const BarChartFigure& f) {
  json values = json::array();
  bool any_upper = false;
  for (size_t i = 0; i < f.labels.size(); ++i) {
    json v = {{"label", f.labels[i]}, {"value", ChartNum(f.values[i])}};
    if (!f.upper.empty() && std::isfinite(f.upper[i])) {
      v["upper"] = f.upper[i];
      any_upper = true;
    }
    values.push_back(v);
  }
  json tooltip = json::array({{{"field", "label"}, {"type", "nominal"}},
                              {{"field", "value"}, {"type", "quantitative"}, {"title", f.value_label}}});
  if (any_upper) tooltip.push_back({{"field", "upper"}, {"type", "quantitative"}, {"title", "whisker"}});
  json layers = json::array();
  layers.push_back({{"mark", "bar"},
                    {"encoding",
                     {{"x", {{"field", "value"}, {"type", "quantitative"}, {"title", f.value_label}}},
                      {"tooltip", tooltip}}}});
  if (any_upper) {
    const json valid = {{"filter", "isValid(datum.upper)"}};
    layers.push_back({{"transform", {valid}},
                      {"mark", {{"type", "rule"}, {"color", "#333"}}},
                      {"encoding",
                       {{"x", {{"field", "value"}, {"type", "quantitative"}}}, {"x2", {{"field", "upper"}}}}}});
    layers.push_back({{"transform", {valid}},
                      {"mark", {{"type", "tick"}, {"color", "#333"}, {"thickness", 2}}},
                      {"encoding", {{"x", {{"field", "upper"}, {"type", "quantitative"}}}}}});
  }
  return {{"width", 480},
          {"height", {{"step", 22}}},
          {"data", {{"values", values}}},
          {"encoding", {{"y", {{"field", "label"}, {"type", "nominal"}, {"sort", nullptr}, {"title", nullptr}}}}},
          {"layer", layers}};
}

std::map<std::string, json> ComparisonSpecs(const std::vector<Comparison>& comparisons) {
  std::map<std::string, json> values_by_unit;
  for (const Comparison& c : comparisons) {
    if (!c.published && !c.ours) continue;
    json& values = values_by_unit[c.unit];
    if (values.is_null()) values = json::array();
    if (c.published && std::isfinite(*c.published)) {
      values.push_back({{"quantity", c.quantity}, {"source", "paper"}, {"value", *c.published}});
    }
    if (c.ours && std::isfinite(*c.ours)) {
      values.push_back({{"quantity", c.quantity}, {"source", "ours"}, {"value", *c.ours}});
    }
  }
  std::map<std::string, json> specs;
  for (auto& [unit, values] : values_by_unit) {
    if (values.empty()) continue;
    specs[unit] = {{"title", unit.empty() ? std::string("Published vs ours")
                                          : "Published vs ours (" + unit + ")"},
                   {"width", 480},
                   {"height", {{"step", 22}}},
                   {"data", {{"values", values}}},
                   {"mark", {{"type", "point"}, {"filled", true}, {"size", 80}}},
                   {"encoding",
                    {{"y", {{"field", "quantity"}, {"type", "nominal"}, {"sort", nullptr}, {"title", nullptr}}},
                     {"x", {{"field", "value"}, {"type", "quantitative"}, {"title", unit.empty() ? "value" : unit},
                            {"scale", {{"zero", false}}}}},
                     {"color", {{"field", "source"}, {"type", "nominal"}, {"title", "Source"},
                                {"scale", {{"domain", {"paper", "ours"}}}}}},
                     {"shape", {{"field", "source"}, {"type", "nominal"}}},
                     {"tooltip",
                      {{{"field", "quantity"}, {"type", "nominal"}},
                       {{"field", "source"}, {"type", "nominal"}},
                       {{"field", "value"}, {"type", "quantitative"}}}}}}};
  }
  return specs;
}

json TrajectoryPlotSpec(const TrajectoryPlotFigure& f) {
  // Points carry their index within the series ("i"), so lines follow the path's order.
  json plan = json::array(), paths = json::array();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double lo_x = kInf, lo_y = kInf, hi_x = -kInf, hi_y = -kInf;
  auto add = [&](const std::vector<LineSeries>& list, bool close, json* out) {
    for (size_t s = 0; s < list.size(); ++s) {
      const LineSeries& series = list[s];
      const size_t n = series.x.size() + (close && !series.x.empty() ? 1 : 0);
      for (size_t i = 0; i < n; ++i) {
        const size_t k = i % series.x.size();
        if (!std::isfinite(series.x[k]) || !std::isfinite(series.y[k])) continue;
        lo_x = std::min(lo_x, series.x[k]), hi_x = std::max(hi_x, series.x[k]);
        lo_y = std::min(lo_y, series.y[k]), hi_y = std::max(hi_y, series.y[k]);
        out->push_back({{"series", series.name}, {"outline", static_cast<int>(s)}, {"i", static_cast<int>(i)},
                        {"x", series.x[k]}, {"y", series.y[k]}});
      }
    }
  };
  add(f.floor_plan, true, &plan);
  add(f.paths, false, &paths);
  // Equal scales: the longer side 560 px, the other in proportion (at least 120 px).
  if (!(lo_x <= hi_x)) lo_x = lo_y = 0.0, hi_x = hi_y = 1.0;  // nothing to draw
  const double size_x = hi_x - lo_x, size_y = hi_y - lo_y;
  const double px_per_m = 560.0 / std::max({size_x, size_y, 1e-9});
  const int width = std::max(120, static_cast<int>(std::lround(size_x * px_per_m)));
  const int height = std::max(120, static_cast<int>(std::lround(size_y * px_per_m)));
  const json domain_x = json::array({lo_x, hi_x}), domain_y = json::array({lo_y, hi_y});
  const json x = {{"field", "x"}, {"type", "quantitative"}, {"title", "x (m)"}, {"scale", {{"domain", domain_x}, {"nice", false}}}};
  const json y = {{"field", "y"}, {"type", "quantitative"}, {"title", "y (m)"}, {"scale", {{"domain", domain_y}, {"nice", false}}}};
  const json order = {{"field", "i"}, {"type", "quantitative"}};
  json layers = json::array();
  layers.push_back({{"data", {{"values", plan}}},
                    {"mark", {{"type", "line"}, {"color", "#999"}, {"strokeWidth", 1}}},
                    {"encoding", {{"x", x}, {"y", y}, {"order", order}, {"detail", {{"field", "outline"}, {"type", "nominal"}}}}}});
  layers.push_back({{"data", {{"values", paths}}},
                    {"mark", {{"type", "line"}, {"strokeWidth", 2}}},
                    {"encoding",
                     {{"x", x},
                      {"y", y},
                      {"order", order},
                      {"color", {{"field", "series"}, {"type", "nominal"}, {"title", "Path"}}},
                      {"tooltip",
                       {{{"field", "series"}, {"type", "nominal"}},
                        {{"field", "x"}, {"type", "quantitative"}, {"format", ".2f"}},
                        {{"field", "y"}, {"type", "quantitative"}, {"format", ".2f"}}}}}}});
  return {{"width", width}, {"height", height}, {"layer", layers}};
}

}  // namespace perceptbench::reports::html
