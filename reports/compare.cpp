#include "reports/compare.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "reports/data_compare.h"
#include "reports/file_io.h"
#include "reports/html_writer.h"
#include "reports/text_format.h"

namespace perceptbench::reports {
namespace {

double MedianOf(const Metric& m) { return m.repeats.empty() ? m.value : Median(m.repeats); }

int VerdictRank(Verdict v) {  // display order: the ones to look at first
  switch (v) {
    case Verdict::kRegressed:
      return 0;
    case Verdict::kMissing:
      return 1;
    case Verdict::kImproved:
      return 2;
    case Verdict::kNew:
      return 3;
    case Verdict::kOk:
      return 4;
  }
  return 5;
}

MetricComparison CompareAccuracy(const Metric& b, const Metric& n, const CompareOptions& o) {
  MetricComparison c;
  c.base = b.value;
  c.next = n.value;
  c.delta = n.value - b.value;
  const bool base_nan = std::isnan(b.value), next_nan = std::isnan(n.value);
  if (base_nan || next_nan) {
    if (base_nan && next_nan) {
      c.note = "both NaN";
    } else if (next_nan) {
      c.verdict = Verdict::kRegressed;
      c.note = "new value is NaN";
    } else {
      c.verdict = Verdict::kImproved;
      c.note = "baseline value was NaN";
    }
    return c;
  }
  // Positive `bad` = moved in the bad direction.
  const double bad = b.direction == Direction::kHigherIsBetter ? b.value - n.value : n.value - b.value;
  const double eps = o.relative_epsilon * std::max(1.0, std::fabs(b.value));
  if (bad > b.tolerance + eps) {
    c.verdict = Verdict::kRegressed;
    c.note = "worse by " + FormatNumber(bad) + " > tolerance " + FormatNumber(b.tolerance);
  } else if (-bad > b.tolerance + eps) {
    c.verdict = Verdict::kImproved;
    c.note = "better by " + FormatNumber(-bad);
  }
  return c;
}

MetricComparison CompareTiming(const Metric& b, const Metric& n, const CompareOptions& o) {
  MetricComparison c;
  const double bm = MedianOf(b), nm = MedianOf(n);
  c.base = bm;
  c.next = nm;
  c.delta = nm - bm;
  if (bm > 0 && std::isfinite(bm) && std::isfinite(nm)) c.ratio = nm / bm;
  if (!o.compare_timings) {
    c.note = "timings not compared";
    return c;
  }
  if (!std::isfinite(bm) || !std::isfinite(nm)) {
    c.note = "non-finite median";
    if (std::isfinite(bm) && !std::isfinite(nm)) c.verdict = Verdict::kRegressed;
    return c;
  }
  const bool lower_better = b.direction == Direction::kLowerIsBetter;
  // Ratio in the bad direction (>1 = worse), and the absolute worsening.
  double bad_ratio;
  if (bm > 0 && nm > 0) {
    bad_ratio = lower_better ? nm / bm : bm / nm;
  } else {
    bad_ratio = (lower_better ? nm > bm : nm < bm) ? INFINITY : (nm == bm ? 1.0 : 0.0);
  }
  const double bad_abs = lower_better ? nm - bm : bm - nm;
  const bool enough = static_cast<int>(b.repeats.size()) >= o.timing_utest_min_repeats &&
                      static_cast<int>(n.repeats.size()) >= o.timing_utest_min_repeats;
  bool significant = true;
  if (enough) {
    c.p_value = MannWhitneyUPValue(b.repeats, n.repeats);
    significant = *c.p_value < o.timing_utest_alpha;
  }
  const std::string ratio_text = c.ratio ? "ratio " + FormatFixed(*c.ratio, 3) : "ratio undefined";
  if (bad_ratio > o.timing_noise_ratio && bad_abs > o.timing_min_delta_ms) {
    if (significant) {
      c.verdict = Verdict::kRegressed;
      c.note = ratio_text + " past " + FormatNumber(o.timing_noise_ratio);
    } else {
      c.note = ratio_text + " but not significant (U test p " + FormatFixed(*c.p_value, 3) + ")";
    }
  } else if (bad_ratio < 1.0 / o.timing_noise_ratio && -bad_abs > o.timing_min_delta_ms && significant) {
    c.verdict = Verdict::kImproved;
    c.note = ratio_text;
  } else if (bad_ratio > o.timing_noise_ratio) {
    c.note = ratio_text + " but under " + FormatNumber(o.timing_min_delta_ms) + " ms";
  }
  return c;
}

std::string Opt(const std::optional<double>& v) { return v ? FormatNumber(*v) : "-"; }

}  // namespace

const char* ToString(Verdict v) {
  switch (v) {
    case Verdict::kOk:
      return "ok";
    case Verdict::kImproved:
      return "improved";
    case Verdict::kRegressed:
      return "regressed";
    case Verdict::kMissing:
      return "missing";
    case Verdict::kNew:
      return "new";
  }
  return "unknown";
}

Status CompareOptions::Validate() const {
  if (!(timing_noise_ratio > 1.0)) return InvalidInput("CompareOptions.timing_noise_ratio must be > 1");
  if (!(timing_min_delta_ms >= 0)) return InvalidInput("CompareOptions.timing_min_delta_ms must be >= 0");
  if (timing_utest_min_repeats < 2) return InvalidInput("CompareOptions.timing_utest_min_repeats must be >= 2");
  if (!(timing_utest_alpha > 0 && timing_utest_alpha < 1)) {
    return InvalidInput("CompareOptions.timing_utest_alpha must be in (0, 1)");
  }
  if (!(relative_epsilon >= 0)) return InvalidInput("CompareOptions.relative_epsilon must be >= 0");
  return Status::Ok();
}

bool CompareResult::HasRegression() const {
  return Count(Verdict::kRegressed) > 0 || (missing_is_regression && Count(Verdict::kMissing) > 0);
}

int CompareResult::Count(Verdict v) const {
  return static_cast<int>(std::count_if(metrics.begin(), metrics.end(),
                                        [v](const MetricComparison& m) { return m.verdict == v; }));
}

double MannWhitneyUPValue(const std::vector<double>& a, const std::vector<double>& b) {
  const size_t n1 = a.size(), n2 = b.size(), n = n1 + n2;
  if (n1 == 0 || n2 == 0) return 1.0;
  std::vector<std::pair<double, int>> all;
  all.reserve(n);
  for (double x : a) all.push_back({x, 0});
  for (double x : b) all.push_back({x, 1});
  std::sort(all.begin(), all.end(), [](const auto& l, const auto& r) { return l.first < r.first; });
  double rank_sum_a = 0, tie_term = 0;
  for (size_t i = 0; i < n;) {
    size_t j = i;
    while (j < n && all[j].first == all[i].first) ++j;
    const double avg_rank = 0.5 * static_cast<double>(i + 1 + j);  // ranks i+1 .. j
    const double t = static_cast<double>(j - i);
    tie_term += t * t * t - t;
    for (size_t k = i; k < j; ++k) {
      if (all[k].second == 0) rank_sum_a += avg_rank;
    }
    i = j;
  }
  const double dn1 = static_cast<double>(n1), dn2 = static_cast<double>(n2), dn = static_cast<double>(n);
  const double u1 = rank_sum_a - dn1 * (dn1 + 1) / 2;
  const double mu = dn1 * dn2 / 2;
  const double var = dn1 * dn2 / 12.0 * ((dn + 1) - tie_term / (dn * (dn - 1)));
  if (!(var > 0)) return 1.0;
  const double z = std::max(0.0, std::fabs(u1 - mu) - 0.5) / std::sqrt(var);
  return std::min(1.0, std::erfc(z / std::sqrt(2.0)));
}

CompareResult Compare(const ExperimentReport& base, const ExperimentReport& next, const CompareOptions& options) {
  PB_CHECK(options.Validate().ok()) << options.Validate().message();
  CompareResult result;
  result.experiment_id = base.id.empty() ? next.id : base.id;
  result.missing_is_regression = options.missing_is_regression;
  std::map<std::string, const Metric*> next_by_name;
  for (const Metric& m : next.metrics) next_by_name[m.name] = &m;
  std::set<std::string> seen;
  for (const Metric& b : base.metrics) {
    seen.insert(b.name);
    MetricComparison c;
    auto it = next_by_name.find(b.name);
    if (it == next_by_name.end()) {
      c.base = b.is_timing ? MedianOf(b) : b.value;
      c.verdict = Verdict::kMissing;
      if (options.missing_is_regression) {
        c.note = "absent from the new run (counts as a regression)";
      } else {
        c.note = "absent from the new run";
      }
    } else {
      const Metric& n = *it->second;
      c = b.is_timing ? CompareTiming(b, n, options) : CompareAccuracy(b, n, options);
      std::string changed;
      if (n.is_timing != b.is_timing) changed += " kind changed;";
      if (n.direction != b.direction) changed += " direction changed;";
      if (!b.is_timing && n.tolerance != b.tolerance) {
        changed += " tolerance changed to " + FormatNumber(n.tolerance) + ";";
      }
      if (!changed.empty()) c.note += (c.note.empty() ? "" : ";") + changed + " baseline's used";
    }
    c.name = b.name;
    c.is_timing = b.is_timing;
    c.direction = b.direction;
    c.tolerance = b.tolerance;
    result.metrics.push_back(std::move(c));
  }
  for (const Metric& n : next.metrics) {
    if (seen.count(n.name)) continue;
    MetricComparison c;
    c.name = n.name;
    c.is_timing = n.is_timing;
    c.direction = n.direction;
    c.tolerance = n.tolerance;
    c.next = n.is_timing ? MedianOf(n) : n.value;
    c.verdict = Verdict::kNew;
    c.note = "not in the baseline";
    result.metrics.push_back(std::move(c));
  }
  // Provenance: every flattened key whose text differs.
  std::map<std::string, std::string> bp, np;
  for (auto& [k, v] : FlattenJson(*base.provenance)) bp[k] = v;
  for (auto& [k, v] : FlattenJson(*next.provenance)) np[k] = v;
  std::set<std::string> keys;
  for (const auto& kv : bp) keys.insert(kv.first);
  for (const auto& kv : np) keys.insert(kv.first);
  for (const std::string& k : keys) {
    auto bi = bp.find(k), ni = np.find(k);
    std::optional<std::string> bv, nv;
    if (bi != bp.end()) bv = bi->second;
    if (ni != np.end()) nv = ni->second;
    if (bv != nv) result.provenance_changes.push_back({k, bv, nv});
  }
  result.data_note = DataDifference(*base.provenance, *next.provenance);
  return result;
}

std::vector<CompareResult> CompareAll(const std::vector<ExperimentReport>& base,
                                      const std::vector<ExperimentReport>& next, const CompareOptions& options) {
  std::map<std::string, const ExperimentReport*> b, n;
  for (const auto& r : base) b[r.id] = &r;
  for (const auto& r : next) n[r.id] = &r;
  std::set<std::string> ids;
  for (const auto& kv : b) ids.insert(kv.first);
  for (const auto& kv : n) ids.insert(kv.first);
  const ExperimentReport empty;
  std::vector<CompareResult> results;
  for (const std::string& id : ids) {
    const ExperimentReport* br = b.count(id) ? b[id] : nullptr;
    const ExperimentReport* nr = n.count(id) ? n[id] : nullptr;
    CompareResult r = Compare(br ? *br : empty, nr ? *nr : empty, options);
    r.experiment_id = id;
    if (!br || !nr) {  // one side has none: not informative
      r.provenance_changes.clear();
      r.data_note.clear();
    }
    r.no_baseline = !br;
    if (br && nr && RunSizeOf(*br) != RunSizeOf(*nr)) {
      auto size = [](const ExperimentReport& e) { return RunSizeOf(e).empty() ? "not recorded" : RunSizeOf(e); };
      r.size_note = "base size " + size(*br) + ", new size " + size(*nr);
    }
    results.push_back(std::move(r));
  }
  return results;
}

bool HasRegression(const std::vector<CompareResult>& results) {
  return std::any_of(results.begin(), results.end(), [](const CompareResult& r) { return r.HasRegression(); });
}

std::vector<std::string> ExperimentsWithoutBaseline(const std::vector<CompareResult>& results) {
  std::vector<std::string> ids;
  for (const auto& r : results) {
    if (r.no_baseline) ids.push_back(r.experiment_id);
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

namespace {
std::vector<const MetricComparison*> DisplayOrder(const CompareResult& r) {
  std::vector<const MetricComparison*> rows;
  for (const auto& m : r.metrics) rows.push_back(&m);
  std::stable_sort(rows.begin(), rows.end(), [](const MetricComparison* a, const MetricComparison* b) {
    return VerdictRank(a->verdict) < VerdictRank(b->verdict);
  });
  return rows;
}
}  // namespace

std::string FormatCompareTable(const std::vector<CompareResult>& results) {
  size_t w_exp = 10, w_metric = 6;
  for (const auto& r : results) {
    w_exp = std::max(w_exp, r.experiment_id.size());
    for (const auto& m : r.metrics) w_metric = std::max(w_metric, m.name.size());
  }
  std::string out = fmt::format("{:<{}}  {:<{}}  {:>14}  {:>14}  {:>14}  {:<9}  {}\n", "experiment", w_exp,
                                "metric", w_metric, "base", "new", "delta", "verdict", "note");
  int counts[5] = {0, 0, 0, 0, 0};
  for (const auto& r : results) {
    for (const MetricComparison* m : DisplayOrder(r)) {
      ++counts[static_cast<int>(m->verdict)];
      std::string delta = Opt(m->delta);
      if (m->ratio) delta += " (x" + FormatFixed(*m->ratio, 2) + ")";
      out += fmt::format("{:<{}}  {:<{}}  {:>14}  {:>14}  {:>14}  {:<9}  {}\n", r.experiment_id, w_exp, m->name,
                         w_metric, Opt(m->base), Opt(m->next), delta, ToString(m->verdict), m->note);
    }
  }
  for (const auto& r : results) {
    if (!r.data_note.empty()) out += r.experiment_id + ": " + r.data_note + "\n";
    if (!r.size_note.empty()) out += r.experiment_id + ": run sizes differ (" + r.size_note + ")\n";
  }
  const std::vector<std::string> no_baseline = ExperimentsWithoutBaseline(results);
  if (!no_baseline.empty()) {
    out += fmt::format("NO BASELINE: {} experiment{} of the new run {} no baseline (nothing of {} was compared):\n",
                       no_baseline.size(), no_baseline.size() == 1 ? "" : "s",
                       no_baseline.size() == 1 ? "has" : "have", no_baseline.size() == 1 ? "it" : "them");
    for (const std::string& id : no_baseline) out += "  " + id + "\n";
  }
  out += fmt::format("compare: {} regressed, {} improved, {} ok, {} missing, {} new",
                     counts[static_cast<int>(Verdict::kRegressed)], counts[static_cast<int>(Verdict::kImproved)],
                     counts[static_cast<int>(Verdict::kOk)], counts[static_cast<int>(Verdict::kMissing)],
                     counts[static_cast<int>(Verdict::kNew)]);
  if (!no_baseline.empty()) out += fmt::format(", {} without a baseline", no_baseline.size());
  return out + "\n";
}

std::string RenderCompareHtml(const std::vector<CompareResult>& results, const std::string& base_label,
                              const std::string& next_label) {
  auto H = [](const std::string& s) { return HtmlEscape(s); };
  int regressed = 0, missing = 0;
  for (const auto& r : results) {
    regressed += r.Count(Verdict::kRegressed);
    missing += r.Count(Verdict::kMissing);
  }
  std::string b = "<h1>Regression compare</h1>\n<p class=\"meta\">Baseline <code>" + H(base_label) +
                  "</code> &rarr; new <code>" + H(next_label) + "</code></p>\n";
  b += regressed ? "<p class=\"bad\">" + std::to_string(regressed) + " metric" + (regressed == 1 ? "" : "s") +
                       " regressed.</p>\n"
                 : "";
  if (missing) {
    const bool counts = !results.empty() && results[0].missing_is_regression;
    b += "<p class=\"" + std::string(counts ? "bad" : "warn") + "\">" + std::to_string(missing) + " metric" +
         (missing == 1 ? "" : "s") + " missing from the new run" + (counts ? " (counts as a regression)" : "") +
         ".</p>\n";
  }
  if (!HasRegression(results)) b += "<p class=\"good\">No regression.</p>\n";
  const std::vector<std::string> no_baseline = ExperimentsWithoutBaseline(results);
  if (!no_baseline.empty()) {
    b += "<h2 id=\"no-baseline\">No baseline</h2>\n<p class=\"bad\">" + std::to_string(no_baseline.size()) +
         " experiment" + (no_baseline.size() == 1 ? " has" : "s have") +
         " no baseline; nothing of " + (no_baseline.size() == 1 ? "it" : "them") + " was compared:</p>\n<ul>\n";
    for (const std::string& id : no_baseline) b += "<li><code>" + H(id) + "</code></li>\n";
    b += "</ul>\n";
  }
  for (const auto& r : results) {
    if (!r.data_note.empty()) b += "<p class=\"warn\">" + H(r.experiment_id) + ": " + H(r.data_note) + "</p>\n";
    if (!r.size_note.empty()) {
      b += "<p class=\"warn\">" + H(r.experiment_id) + ": run sizes differ (" + H(r.size_note) + ")</p>\n";
    }
  }
  // Regressions first across experiments, then the rest by experiment.
  std::vector<std::pair<const CompareResult*, const MetricComparison*>> rows;
  for (const auto& r : results) {
    for (const MetricComparison* m : DisplayOrder(r)) rows.push_back({&r, m});
  }
  std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
    return (a.second->verdict == Verdict::kRegressed) > (b.second->verdict == Verdict::kRegressed);
  });
  b += "<table>\n<tr><th>experiment</th><th>metric</th><th>kind</th><th>base</th><th>new</th><th>delta</th>"
       "<th>ratio</th><th>tolerance</th><th>verdict</th><th>note</th></tr>\n";
  for (const auto& [r, m] : rows) {
    b += "<tr class=\"verdict-" + std::string(ToString(m->verdict)) + "\"><td>" + H(r->experiment_id) + "</td><td>" +
         H(m->name) + "</td><td>" + (m->is_timing ? "timing" : "accuracy") + "</td><td class=\"num\">" +
         Opt(m->base) + "</td><td class=\"num\">" + Opt(m->next) + "</td><td class=\"num\">" + Opt(m->delta) +
         "</td><td class=\"num\">" + (m->ratio ? FormatFixed(*m->ratio, 3) : "-") + "</td><td class=\"num\">" +
         (m->is_timing ? "ratio gate" : FormatNumber(m->tolerance)) + "</td><td>" +
         (m->verdict == Verdict::kRegressed ? "<span class=\"bad\">regressed</span>"
                                            : std::string(ToString(m->verdict))) +
         "</td><td>" + H(m->note) + "</td></tr>\n";
  }
  b += "</table>\n";
  bool any_prov = false;
  for (const auto& r : results) any_prov = any_prov || !r.provenance_changes.empty();
  if (any_prov) {
    b += "<h2>Provenance changes</h2>\n<table>\n<tr><th>experiment</th><th>key</th><th>base</th><th>new</th></tr>\n";
    for (const auto& r : results) {
      for (const auto& p : r.provenance_changes) {
        b += "<tr><td>" + H(r.experiment_id) + "</td><td><code>" + H(p.key) + "</code></td><td>" +
             (p.base ? H(*p.base) : "&ndash;") + "</td><td>" + (p.next ? H(*p.next) : "&ndash;") + "</td></tr>\n";
      }
    }
    b += "</table>\n";
  }
  return RenderPage("perceptbench compare", b, {});
}

Status WriteCompareHtml(const std::string& path, const std::vector<CompareResult>& results,
                        const std::string& base_label, const std::string& next_label) {
  return AtomicWriteText(path, RenderCompareHtml(results, base_label, next_label));
}

}  // namespace perceptbench::reports
