// report.html's head-to-head section (html_parts.h HeadToHeadSection).
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "reports/html_parts.h"

namespace perceptbench::reports::html {
namespace {

using nlohmann::json;

// Accuracy per method with its 95 % interval (point and rule), or without a correctness field the
// first error's median per method (bars).
json HeadToHeadChartSpec(const HeadToHead& h) {
  json values = json::array();
  const bool accuracy = !h.correct_field.empty();
  for (const HeadToHeadMethod& s : h.summary) {
    if (accuracy && s.accuracy) {
      values.push_back({{"method", s.method}, {"value", *s.accuracy},
                        {"low", s.accuracy_low.value_or(*s.accuracy)}, {"high", s.accuracy_high.value_or(*s.accuracy)}});
    } else if (!accuracy && !s.median_errors.empty() && s.median_errors[0] && std::isfinite(*s.median_errors[0])) {
      values.push_back({{"method", s.method}, {"value", *s.median_errors[0]}});
    }
  }
  const std::string unit = accuracy || h.error_units.empty() ? "" : h.error_units[0];
  const std::string title = accuracy ? "accuracy (95 % interval)"
                                     : "median " + h.error_fields[0] + (unit.empty() ? "" : " (" + unit + ")");
  const json y = {{"field", "method"}, {"type", "nominal"}, {"sort", nullptr}, {"title", nullptr}};
  const json x = {{"field", "value"}, {"type", "quantitative"}, {"title", title}};
  json layers = json::array();
  if (accuracy) {
    layers.push_back({{"mark", {{"type", "rule"}, {"color", "#333"}}},
                      {"encoding", {{"x", {{"field", "low"}, {"type", "quantitative"}}}, {"x2", {{"field", "high"}}}}}});
    layers.push_back({{"mark", {{"type", "point"}, {"filled", true}, {"size", 80}}}, {"encoding", {{"x", x}}}});
  } else {
    layers.push_back({{"mark", "bar"}, {"encoding", {{"x", x}}}});
  }
  return {{"width", 480}, {"height", {{"step", 22}}}, {"data", {{"values", values}}},
          {"encoding", {{"y", y}}}, {"layer", layers}};
}

std::string MethodsTable(const HeadToHead& h) {
  std::string t = "<table class=\"head-to-head-methods\">\n<tr><th>method</th><th>trials</th>";
  if (!h.correct_field.empty()) t += "<th>accuracy</th><th>95 % interval</th>";
  for (size_t e = 0; e < h.error_fields.size(); ++e) {
    t += "<th>median " + H(h.error_fields[e]) + (h.error_units[e].empty() ? "" : " (" + H(h.error_units[e]) + ")") +
         "</th>";
  }
  t += "</tr>\n";
  for (const HeadToHeadMethod& s : h.summary) {
    t += "<tr><td>" + H(s.method) + "</td><td class=\"num\">" + std::to_string(s.trials) + "</td>";
    if (!h.correct_field.empty()) {
      t += "<td class=\"num\">" + People(s.accuracy) + "</td><td class=\"num\">" +
           (s.accuracy_low && s.accuracy_high ? Interval(*s.accuracy_low, *s.accuracy_high) : "&ndash;") + "</td>";
    }
    for (const auto& e : s.median_errors) t += "<td class=\"num\">" + People(e) + "</td>";
    t += "</tr>\n";
  }
  return t + "</table>\n";
}

std::string TestsTable(const HeadToHead& h) {
  std::string t = "<table class=\"head-to-head-tests\">\n" +
                  Th({"quantity", "method A", "method B", "test", "pairs", "statistic", "effect (A &minus; B)", "p",
                      "p (Holm)", "favours"});
  for (const PairedTest& p : h.tests) {
    const bool mcnemar = p.test.rfind("McNemar", 0) == 0;
    const std::string statistic = mcnemar ? "b = " + People(p.stat_a) + ", c = " + People(p.stat_b)
                                          : "W+ = " + People(p.stat_a) + ", W&minus; = " + People(p.stat_b);
    t += "<tr><td>" + H(p.quantity) + "</td><td>" + H(p.method_a) + "</td><td>" + H(p.method_b) + "</td><td>" +
         H(p.test) + "</td><td class=\"num\">" + std::to_string(p.pairs) + "</td><td class=\"num\">" + statistic +
         "</td><td class=\"num\">" + SignedPeople(p.effect, p.effect_unit) + "</td><td class=\"num p-value\">" +
         People(p.p) + "</td><td class=\"num p-value\">" + People(p.p_holm) + "</td><td" +
         (p.favours.empty() ? ">&ndash;" : " class=\"good\">" + H(p.favours)) + "</td></tr>\n";
  }
  return t + "</table>\n";
}

// Per class: a header row of quantities over the methods, then one row per class.
std::string ClassesTable(const HeadToHead& h) {
  std::string t = "<table class=\"head-to-head-classes\">\n<tr><th rowspan=\"2\">" + H(h.class_field) +
                  "</th><th rowspan=\"2\">trials</th>";
  for (size_t q = 0; q < h.quantities.size(); ++q) {
    t += "<th colspan=\"" + std::to_string(h.methods.size()) + "\">" + H(h.quantities[q]) +
         (h.quantity_units[q].empty() ? "" : " (" + H(h.quantity_units[q]) + ")") + "</th>";
  }
  t += "</tr>\n<tr>";
  for (size_t q = 0; q < h.quantities.size(); ++q) {
    for (const std::string& m : h.methods) t += "<th>" + H(m) + "</th>";
  }
  t += "</tr>\n";
  for (const HeadToHeadClass& c : h.classes) {
    t += "<tr><td>" + H(c.label) + "</td><td class=\"num\">" + std::to_string(c.trials) + "</td>";
    for (const auto& per_method : c.values) {
      for (const auto& v : per_method) t += "<td class=\"num\">" + People(v) + "</td>";
    }
    t += "</tr>\n";
  }
  return t + "</table>\n";
}

}  // namespace

std::string HeadToHeadSection(const HeadToHead& h, ChartSet* charts) {
  std::string b = "<h2 id=\"head-to-head\">Head-to-head</h2>\n<p>" + std::to_string(h.methods.size()) +
                  " methods on the same " + std::to_string(h.trials) +
                  " trials (those with a row of every method). Paired tests per pair of methods: ";
  if (!h.correct_field.empty()) {
    b += "McNemar's exact test on <code>" + H(h.correct_field) + "</code> (a failed row counts as wrong)";
  }
  if (!h.error_fields.empty()) {
    b += std::string(h.correct_field.empty() ? "" : "; ") +
         "the Wilcoxon signed-rank test on each error (pairs where both have a value)";
  }
  b += ". p-values are two-sided; p (Holm) is adjusted over the pairs of each quantity, and a method is "
       "favoured where it is below 0.05.</p>\n";
  if (!h.summary.empty()) b += charts->Add(HeadToHeadChartSpec(h), "head_to_head");
  b += "<h3>Methods</h3>\n" + MethodsTable(h);
  b += "<h3>Paired tests</h3>\n" + TestsTable(h);
  if (!h.class_field.empty()) {
    b += MaybeFolded("Per " + H(h.class_field), ClassesTable(h), h.classes.size());
  }
  return b + "<p class=\"meta\">Also in <a href=\"tables/head_to_head_methods.csv\">tables/head_to_head_*.csv</a> "
             "(full precision).</p>\n";
}

}  // namespace perceptbench::reports::html
