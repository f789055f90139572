// Mode "perception" of the p09_milp_search family (search_perception.h): the drawn executions on a
// row, and the report: found vs planned objects per planner, the stochastic gap with its interval,
// and the camera's success odds per world.
#include <algorithm>
#include <cmath>
#include <map>

#include "experiments/families/kit/metric_sink.h"
#include "experiments/families/kit/row_index.h"
#include "experiments/families/kit/trace_summaries.h"
#include "experiments/families/p09_milp_search/search_family.h"
#include "reports/text_format.h"

namespace perceptbench::experiments::p09 {

void RecordExecution(const std::vector<int>& route, const WorldPerception& perception, int executions,
                     uint64_t draw_seed, reports::ResultRow* row) {
  const auto& f = Rows();
  const Execution e = ExecuteRoute(route, perception, executions, draw_seed);
  f.found_mean.Set(row, e.found_mean);
  f.found_sd.Set(row, e.found_sd);
  f.found_expected.Set(row, e.found_expected);
  f.stochastic_gap.Set(row, double(route.size()) - e.found_mean);
  f.all_found.Set(row, e.all_found);
  f.p_route_mean.Set(row, e.p_route_mean);
  f.executions.Set(row, executions);
  double p_sum = 0, with_candidate = 0, false_ids = 0;
  const size_t v = perception.successes.size();
  for (size_t i = 0; i < v; ++i) {
    p_sum += perception.P(int(i));
    with_candidate += perception.candidates[i];
    false_ids += perception.false_ids[i];
  }
  if (v == 0 || perception.views == 0) return;
  f.p_world_mean.Set(row, p_sum / v);
  f.candidate_rate.Set(row, with_candidate / (v * perception.views));
  f.false_id_rate.Set(row, false_ids / (v * perception.views));
}

namespace {

using reports::ClaimVerdict;
using reports::Direction;
using reports::ResultRow;

std::string Num(double v) { return reports::FormatGeneralC(v); }

// The gap over every drawn execution of `rows` (planned - found per execution, the worlds held
// fixed): mean and the normal-approximation 95 % interval (1.96 standard errors) of the pooled
// executions, as the kit's claims use.
struct PooledGap {
  size_t rows = 0;
  double planned = 0, found = 0, gap = 0, low = 0, high = 0, all_found = 0;
};

PooledGap Pool(const kit::RowRefs& rows) {
  const auto& f = Rows();
  PooledGap g;
  std::vector<double> planned, found, sd, all;
  double executions = 0;
  for (const ResultRow* r : rows) {
    const auto m = f.found_mean.Get(*r), s = f.found_sd.Get(*r), e = f.executions.Get(*r), o = f.objects.Get(*r);
    if (!m || !s || !e || !o) continue;
    planned.push_back(*o), found.push_back(*m), sd.push_back(*s), all.push_back(f.all_found.Get(*r).value_or(0));
    executions = *e;
  }
  g.rows = planned.size();
  if (g.rows == 0 || executions < 1) return g;
  std::vector<double> gaps(g.rows);
  for (size_t i = 0; i < g.rows; ++i) {
    gaps[i] = planned[i] - found[i];
    g.planned += planned[i] / g.rows, g.found += found[i] / g.rows, g.all_found += all[i] / g.rows;
  }
  g.gap = g.planned - g.found;
  const double n = g.rows * executions;
  double ss = 0;
  for (size_t i = 0; i < g.rows; ++i) {
    ss += (executions - 1) * sd[i] * sd[i] + executions * (gaps[i] - g.gap) * (gaps[i] - g.gap);
  }
  const double half = n > 1 ? 1.96 * std::sqrt(ss / (n - 1) / n) : 0.0;
  g.low = g.gap - half, g.high = g.gap + half;
  return g;
}

// "<key>=<value>" groups of the mode: t_max fractions, else R_min values.
std::vector<std::pair<std::string, kit::RowRefs>> Groups(const kit::RowIndex& index, const SearchFamilyParams& p,
                                                         const std::string& method) {
  const auto& f = Rows();
  std::vector<std::pair<std::string, kit::RowRefs>> out;
  const kit::RowRefs all = index.AllOk(method);
  if (!p.t_max_fractions.empty()) {
    for (double frac : p.t_max_fractions) out.push_back({"t_max=" + Num(frac), kit::Where(all, f.t_max_fraction, frac)});
    return out;
  }
  std::vector<int> rs = p.r_min;
  if (rs.empty()) {
    for (int r = 1; r <= *std::max_element(p.objects.begin(), p.objects.end()); ++r) rs.push_back(r);
  }
  for (int r : rs) out.push_back({"r_min=" + std::to_string(r), kit::Where(all, f.r_min, r)});
  return out;
}

reports::Claim GapClaim(const std::string& method, const PooledGap& g) {
  reports::Claim c;
  c.id = "stochastic_gap_" + kit::IdSlug(method);
  c.statement = "Beyond the paper (its DMDP takes a visited viewpoint's object as identified, Sec. III-B): " + method +
                "'s plans, executed with the rendered detector's outcomes, find fewer objects than planned";
  c.deciding_value = g.gap;
  c.interval_low = g.low;
  c.interval_high = g.high;
  c.unit = "objects";
  c.verdict = g.low > 0 ? ClaimVerdict::kConfirmed : (g.high <= 0 ? ClaimVerdict::kRefuted : ClaimVerdict::kInconclusive);
  c.evidence = "planned " + Num(g.planned) + ", found " + Num(g.found) + " objects per plan (mean over " +
               std::to_string(g.rows) + " plans and their drawn executions): gap " + Num(g.gap) + " [" + Num(g.low) +
               ", " + Num(g.high) + "]";
  return c;
}

// Per world: the camera's odds over its viewpoints (from the first method's rows, one per world).
void AddOdds(const kit::RowIndex& index, const SearchFamilyParams& p, kit::MetricSink* sink,
             reports::ExperimentReport* report) {
  const auto& f = Rows();
  reports::Table odds{"viewpoint_odds", "The rendered detector per world (means over its viewpoints and views)",
                      {"world", "p_success_mean", "views_with_candidate", "false_identifications"}, {}};
  std::map<std::string, const ResultRow*> worlds;
  for (const auto& method : MethodLabels(p.methods)) {
    for (const ResultRow* r : index.AllOk(method)) {
      const std::string id = r->trial_id.substr(0, r->trial_id.rfind('/'));
      if (f.p_world_mean.Get(*r)) worlds.emplace(id, r);
    }
  }
  double sum = 0;
  for (const auto& [id, r] : worlds) {
    sum += *f.p_world_mean.Get(*r);
    odds.rows.push_back({id, Num(*f.p_world_mean.Get(*r)), Num(f.candidate_rate.Get(*r).value_or(0)),
                         Num(f.false_id_rate.Get(*r).value_or(0))});
  }
  report->tables.push_back(std::move(odds));
  if (!worlds.empty()) sink->Add("p_success_mean", sum / worlds.size(), Direction::kHigherIsBetter);
}

}  // namespace

std::vector<std::string> PerceptionMetricNames(const SearchFamilyParams& p) {
  std::vector<std::string> names = {"p_success_mean"};
  for (const auto& method : MethodLabels(p.methods)) {
    for (const char* what : {"planned_mean/", "found_mean/", "stochastic_gap/"}) names.push_back(what + method);
  }
  return names;
}

void AddPerception(const kit::RowIndex& index, const SearchFamilyParams& p, kit::MetricSink* sink,
                   reports::ExperimentReport* report) {
  reports::Table table{"stochastic_gap", "Planned vs found objects per plan (mean over plans; gap with its 95 % "
                       "interval over the drawn executions, the worlds held fixed)",
                       {"method", "group", "plans", "planned", "found", "gap", "gap_low", "gap_high", "all_found"}, {}};
  reports::LineChartFigure chart{"found_vs_planned", "Objects planned (deterministic DMDP) and found (drawn detection)",
                                 p.t_max_fractions.empty() ? "R_min (objects)" : "t_max / T*(n)", "objects per plan",
                                 {}, {}};
  for (const auto& method : MethodLabels(p.methods)) {
    reports::LineSeries planned{method + " planned", {}, {}}, found{method + " found", {}, {}};
    for (const auto& [group, rows] : Groups(index, p, method)) {
      const PooledGap g = Pool(rows);
      if (g.rows == 0) continue;
      table.rows.push_back({method, group, std::to_string(g.rows), Num(g.planned), Num(g.found), Num(g.gap),
                            Num(g.low), Num(g.high), Num(g.all_found)});
      const double x = std::stod(group.substr(group.find('=') + 1));
      planned.x.push_back(x), planned.y.push_back(g.planned);
      found.x.push_back(x), found.y.push_back(g.found);
    }
    chart.series.push_back(std::move(planned));
    chart.series.push_back(std::move(found));
    const PooledGap all = Pool(index.AllOk(method));
    if (all.rows == 0) continue;
    table.rows.push_back({method, "all", std::to_string(all.rows), Num(all.planned), Num(all.found), Num(all.gap),
                          Num(all.low), Num(all.high), Num(all.all_found)});
    sink->Add("planned_mean/" + method, all.planned, Direction::kHigherIsBetter);
    sink->Add("found_mean/" + method, all.found, Direction::kHigherIsBetter);
    sink->Add("stochastic_gap/" + method, all.gap, Direction::kLowerIsBetter);
    report->claims.push_back(GapClaim(method, all));
  }
  report->tables.push_back(std::move(table));
  report->line_charts.push_back(std::move(chart));
  AddOdds(index, p, sink, report);
}

}  // namespace perceptbench::experiments::p09
