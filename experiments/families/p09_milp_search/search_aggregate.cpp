// The report of the "p09_milp_search" family, per mode: solve time over R_min (p09 Fig. 2), route
// maps (Fig. 3), MILP.7 vs [13] vs the LP (Theorem 1, Sec. IV), and Alg. 1 under time limits.
#include <algorithm>
#include <cmath>
#include <map>

#include "experiments/evaluators/search_plan_metrics.h"
#include "experiments/evaluators/timing_stats.h"
#include "experiments/families/kit/claims.h"
#include "experiments/families/kit/metric_sink.h"
#include "experiments/families/kit/row_index.h"
#include "experiments/families/kit/trace_summaries.h"
#include "experiments/families/p09_milp_search/search_family.h"
#include "reports/text_format.h"

namespace perceptbench::experiments::p09 {

SearchRows::SearchRows()
    : method_name(schema.Label("method_name", "registered planner name (the method column is its label)")),
      config(schema.Label("config", "n=<objects>/m=<viewpoints per object>")),
      group(schema.Label("group", "config + the trial's r_min or t_max fraction")),
      world_seed(schema.Label("world_seed", "seed of the search world (StreamSeed of the world id)")),
      solve_status(schema.Label("solve_status", "optimal | time_limit | infeasible | feasible | stop")),
      route(schema.Label("route", "observed viewpoint indices in visit order, space-separated")),
      map(schema.Artifact("map", "PNG of the world and the planned route (maps: true)")),
      lp_file(schema.Artifact("lp_file", "the planner's model in CPLEX-LP format (save_lp: true)")),
      n(schema.Value("n", "objects", "candidate objects")),
      m(schema.Value("m", "viewpoints", "viewpoints per object")),
      r_min(schema.Value("r_min", "objects", "the constraint R_min (Eq. 4)")),
      t_max_fraction(schema.Value("t_max_fraction", "fraction", "t_max over T*(n), the all-object tour")),
      t_max_s(schema.Value("t_max_s", "s", "mission time limit")),
      objects(schema.Value("objects", "objects", "objects the plan identifies")),
      mission_time_s(schema.Value("mission_time_s", "s", "planned mission time (travel + t_rec + return)")),
      dp_time_s(schema.Value("dp_time_s", "s", "DP reference: T*(r_min), or T* of the DP's plan within t_max")),
      dp_objects(schema.Value("dp_objects", "objects", "DP reference: most objects within t_max")),
      optimum_error_s(schema.Value("optimum_error_s", "s", "|mission time - DP optimum|")),
      matches_dp(schema.Value("matches_dp", "0/1", "mission time equals the DP optimum (1e-6 relative)")),
      nodes(schema.Value("nodes", "nodes", "branch-and-bound nodes")),
      gap(schema.Value("gap", "fraction", "final relative gap reported by the solver")),
      root_gap(schema.Value("root_gap", "fraction", "(z_LP - z*) / |z*|: the LP relaxation's gap")),
      variables(schema.Value("variables", "columns", "model columns")),
      binaries(schema.Value("binaries", "columns", "integer columns")),
      model_rows(schema.Value("model_rows", "rows", "model rows")),
      solver_calls(schema.Value("solver_calls", "solves", "MILP / LP solves of the plan")),
      stochastic_states(schema.Value("stochastic_states", "states", "states with mass on >= 2 actions (Eq. 3)")),
      time_limit(schema.Value("time_limit", "0/1", "a solve hit its cap (incumbent kept)")),
      infeasible(schema.Value("infeasible", "0/1", "no plan reaches r_min objects")),
      exact_r_min(schema.Value("exact_r_min", "0/1", "route observes exactly r_min distinct objects")),
      found_mean(schema.Value("found_mean", "objects", "perception: objects found per drawn execution of the route (mean)")),
      found_sd(schema.Value("found_sd", "objects", "perception: sample sd of the objects found over the executions")),
      found_expected(schema.Value("found_expected", "objects", "perception: sum of p(success) over the route")),
      stochastic_gap(schema.Value("stochastic_gap", "objects", "perception: planned objects - found_mean")),
      all_found(schema.Value("all_found", "fraction", "perception: executions that find every planned object")),
      p_route_mean(schema.Value("p_route_mean", "fraction", "perception: mean p(success) over the route's viewpoints")),
      executions(schema.Value("executions", "executions", "perception: drawn executions of the route")),
      p_world_mean(schema.Value("p_world_mean", "fraction", "perception: mean p(success) over the world's viewpoints")),
      candidate_rate(schema.Value("candidate_rate", "fraction", "perception: views with a candidate blob")),
      false_id_rate(schema.Value("false_id_rate", "fraction", "perception: views identified off the target")),
      plan(schema.Timing("plan", "wall time of Plan() (DMDP + model build + solve + optional LP relaxation)")),
      solve(schema.Timing("solve", "the planner's solve stage: MILP / LP solves (summed over Alg. 1's calls), or the DP")),
      dp(schema.Timing("dp", "wall time of the family's DP reference (DMDP + DP)")),
      stage(schema.TimingFamily("stage.", "stage.<name>", "the planner's own stage times")) {}

const SearchRows& Rows() {
  static const SearchRows kRows;
  return kRows;
}

namespace {

using reports::ClaimVerdict;
using reports::Direction;
using reports::ResultRow;

std::string Num(double v) { return reports::FormatForPeople(v); }  // report tables and captions

double Median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

std::string Config(int n, int m) { return "n=" + std::to_string(n) + "/m=" + std::to_string(m); }

kit::FieldSummary SummaryOf(const std::vector<double>& v) {
  kit::FieldSummary s;
  s.n = v.size();
  for (double x : v) s.mean += x / v.size();
  double ss = 0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.sd = v.size() > 1 ? std::sqrt(ss / (v.size() - 1)) : 0.0;
  return s;
}

// p09 Sec. V: "6 candidates with R_min = 4 objects, 7 candidates with R_min = 5" are the slow ones.
int PaperPeak(int n) { return n == 6 ? 4 : (n == 7 ? 5 : 0); }

// The peak R_min (highest mean log10 plan time among 2..n-1) per (method, n), and the paper's two
// claims on it, each decided by Welch's interval of a difference of mean log10 times.
void AddPeakClaims(const std::string& method, int n, const std::map<int, std::vector<double>>& log_ms,
                   kit::MetricSink* sink, reports::ExperimentReport* report) {
  if (n < 3 || !log_ms.count(1) || !log_ms.count(n)) return;
  int peak = 0, runner_up = 0;
  double best = -1e300, second = -1e300;
  for (int r = 2; r < n; ++r) {
    if (!log_ms.count(r)) continue;
    const double mean = SummaryOf(log_ms.at(r)).mean;
    if (mean > best) {
      second = best, runner_up = peak;
      best = mean, peak = r;
    } else if (mean > second) {
      second = mean, runner_up = r;
    }
  }
  if (peak == 0) return;
  const std::string suffix = kit::IdSlug(method) + "_n" + std::to_string(n);
  sink->Add("peak_r_min/" + method + "/n=" + std::to_string(n), peak, Direction::kHigherIsBetter);
  const int slow_end = SummaryOf(log_ms.at(1)).mean > SummaryOf(log_ms.at(n)).mean ? 1 : n;
  report->claims.push_back(kit::ClaimMeanDifference(
      "fast_at_ends_" + suffix,
      "Sec. V (" + method + ", n = " + std::to_string(n) + "): solving is fast at R_min = 1 and R_min = n and "
      "'increases dramatically' in between (our peak R_min = " + std::to_string(peak) + " vs the slower end R_min = " +
          std::to_string(slow_end) + ")",
      {"R_min = " + std::to_string(peak), SummaryOf(log_ms.at(peak))},
      {"R_min = " + std::to_string(slow_end), SummaryOf(log_ms.at(slow_end))}, true, "log10 ms"));
  const int paper = PaperPeak(n);
  if (paper == 0 || !log_ms.count(paper)) return;
  const int other = peak == paper ? runner_up : peak;
  if (other == 0) return;
  report->claims.push_back(kit::ClaimMeanDifference(
      "peak_at_paper_r_min_" + suffix,
      "Sec. V (" + method + "): with " + std::to_string(n) + " candidates the slowest R_min is " +
          std::to_string(paper) + " (ours: " + std::to_string(peak) + "; compared with R_min = " +
          std::to_string(other) + ")",
      {"R_min = " + std::to_string(paper), SummaryOf(log_ms.at(paper))},
      {"R_min = " + std::to_string(other), SummaryOf(log_ms.at(other))}, true, "log10 ms"));
}

// Every ok row with an r_min <= n must match the DP: an exact check (no sampling), so confirmed or refuted.
void AddOptimumClaim(const kit::RowIndex& index, const SearchFamilyParams& p, reports::ExperimentReport* report) {
  int checked = 0, mismatched = 0;
  for (const auto& method : MethodLabels(p.methods)) {
    for (const ResultRow* r : index.AllOk(method)) {
      const auto match = Rows().matches_dp.Get(*r);
      if (!match || Rows().solve_status.Get(*r) != "optimal" || Rows().method_name.Get(*r) == "p09_lp") continue;
      ++checked;
      mismatched += *match > 0.5 ? 0 : 1;
    }
  }
  if (checked == 0) return;
  reports::Claim c;
  c.id = "optimum_equals_dp";
  c.statement = "Theorem 1: MILP.7 computes the optimal deterministic policy (every proven optimum equals the DP's)";
  c.verdict = mismatched == 0 ? ClaimVerdict::kConfirmed : ClaimVerdict::kRefuted;
  c.evidence = std::to_string(checked - mismatched) + " of " + std::to_string(checked) +
               " proven optima equal the DP optimum (1e-6 relative)";
  c.deciding_value = mismatched;
  c.unit = "mismatches";
  report->claims.push_back(std::move(c));
}

// The deterministic case needs no MILP: the DP over the same DMDP gives every T*(R_min) at once; the
// MILP's solve time as a multiple of the DP's (DMDP + DP, the family's reference; both medians over
// each planner's ok rows; the DP planner itself left out).
void AddDpNote(const kit::RowIndex& index, const SearchFamilyParams& p, reports::ExperimentReport* report) {
  const auto& f = Rows();
  reports::Table notes{"notes", "The deterministic case needs no MILP", {"note"}, {}};
  for (const auto& spec : p.methods) {
    const std::string& method = spec.label;
    const kit::RowRefs rs = index.AllOk(method);
    if (rs.empty() || spec.name == "p09_dp") continue;
    const double solve = Median(kit::Collect(rs, f.solve)), dp = Median(kit::Collect(rs, f.dp));
    notes.rows.push_back({method + ": median solve " + Num(solve) + " ms = " + Num(solve / std::max(dp, 1e-6)) +
                          " x the DP's " + Num(dp) + " ms (the DP over the same DMDP, in topological order, gives "
                          "T*(R_min) for every R_min in one pass; every MILP optimum is checked against it)"});
  }
  report->tables.push_back(std::move(notes));
}

// p09 Fig. 2: median plan time over R_min, one curve per (n, m) and method; the peak per (method, n).
void AddSolveTime(const kit::RowIndex& index, const SearchFamilyParams& p, kit::MetricSink* sink,
                  reports::ExperimentReport* report) {
  const auto& f = Rows();
  reports::Table table{"solve_time", "Solve time per method, n, m, R_min (median over worlds; ok rows)",
                       {"method", "n", "m", "r_min", "worlds", "median_solve_ms", "max_solve_ms", "x_dp", "time_limit",
                        "nodes_median", "root_gap_mean", "matches_dp"}, {}};
  for (const auto& method : MethodLabels(p.methods)) {
    for (int n : p.objects) {
      reports::LineChartFigure chart{"solve_time_" + kit::IdSlug(method) + "_n" + std::to_string(n),
                                     method + ", n = " + std::to_string(n) + ": median solve time vs R_min (p09 Fig. 2)",
                                     "R_min (objects)", "median solve time (ms)", {}, {}};
      std::map<int, std::vector<double>> log_ms_by_r;  // over all m and worlds
      for (int m : p.viewpoints) {
        reports::LineSeries series{"m=" + std::to_string(m), {}, {}};
        for (int r = 1; r <= n; ++r) {
          const kit::RowRefs& rs = index.Ok(method, Config(n, m) + "/r_min=" + std::to_string(r));
          if (rs.empty()) continue;
          const std::vector<double> ms = kit::Collect(rs, f.solve);
          std::vector<double> nodes;
          for (const ResultRow* row : rs) {
            nodes.push_back(f.nodes.Get(*row).value_or(0));
            log_ms_by_r[r].push_back(std::log10(std::max(f.solve.Get(*row).value_or(0), 1e-4)));
          }
          const auto gap = kit::Summarize(rs, f.root_gap);
          table.rows.push_back({method, std::to_string(n), std::to_string(m), std::to_string(r), std::to_string(rs.size()),
                                Num(Median(ms)), Num(*std::max_element(ms.begin(), ms.end())),
                                Num(Median(ms) / std::max(Median(kit::Collect(rs, f.dp)), 1e-6)), Num(kit::Sum(rs, f.time_limit)), Num(Median(nodes)), gap ? Num(gap->mean) : "-",
                                Num(kit::Sum(rs, f.matches_dp))});
          series.x.push_back(r);
          series.y.push_back(Median(ms));
        }
        chart.series.push_back(std::move(series));
      }
      report->line_charts.push_back(std::move(chart));
      AddPeakClaims(method, n, log_ms_by_r, sink, report);
    }
  }
  report->tables.push_back(std::move(table));
  AddDpNote(index, p, report);
}

// p09 Fig. 3: one map per (R_min, method); each route identifies exactly R_min objects and returns.
void AddPolicies(const std::vector<ResultRow>& rows, const kit::RowIndex& index, const SearchFamilyParams& p,
                 reports::ExperimentReport* report) {
  const auto& f = Rows();
  reports::Table table{"policies", "Routes per R_min (p09 Fig. 3)",
                       {"method", "trial", "r_min", "objects", "route (viewpoints)", "mission_time_s", "exact_r_min"}, {}};
  int ok = 0, exact = 0;
  for (const ResultRow& r : rows) {
    if (r.status != reports::RowStatus::kOk || !f.r_min.Get(r)) continue;
    const bool feasible = f.solve_status.Get(r) != "infeasible";
    if (feasible) {
      ++ok;
      exact += f.exact_r_min.Get(r).value_or(0) > 0.5 ? 1 : 0;
    }
    table.rows.push_back({r.method, r.trial_id, Num(*f.r_min.Get(r)), feasible ? Num(*f.objects.Get(r)) : "-",
                          f.route.Has(r) ? f.route.Get(r) : "-",
                          feasible ? Num(*f.mission_time_s.Get(r)) : "infeasible",
                          feasible ? Num(*f.exact_r_min.Get(r)) : "-"});
    if (f.map.Get(r).empty()) continue;
    reports::ImageFigure img;
    img.id = "map_" + kit::IdSlug(r.trial_id + "_" + r.method);
    img.title = r.method + ", R_min = " + Num(*f.r_min.Get(r));
    img.caption = "Objects in colour (filled), a circle per viewpoint, the start as a black square, the route as "
                  "straight segments between the visited viewpoints (the robot follows grid paths). Mission time " +
                  (feasible ? Num(*f.mission_time_s.Get(r)) : std::string("-")) + " s.";
    img.path = f.map.Get(r);
    report->images.push_back(std::move(img));
  }
  report->tables.push_back(std::move(table));
  if (ok == 0) return;
  reports::Claim c;
  c.id = "routes_visit_exactly_r_min";
  c.statement = "Fig. 3: each policy visits exactly R_min objects, one viewpoint each, and returns to the start";
  c.verdict = exact == ok ? ClaimVerdict::kConfirmed : ClaimVerdict::kRefuted;
  c.evidence = std::to_string(exact) + " of " + std::to_string(ok) + " feasible routes observe exactly R_min objects";
  c.deciding_value = ok - exact;
  c.unit = "routes";
  report->claims.push_back(std::move(c));
  (void)index;
}

// The first method label with registered name `name` (and, when given, params.schedule).
std::string LabelOf(const SearchFamilyParams& p, const std::string& name, const std::string& schedule = "") {
  for (const auto& m : p.methods) {
    if (m.name != name) continue;
    const std::string s = m.params.contains("schedule") ? m.params["schedule"].get<std::string>() : "linear";
    if (schedule.empty() || s == schedule) return m.label;
  }
  return "";
}

// log10 of the solve times (ms, floored at 1e-4 ms): claims over decades of time.
std::vector<double> Log10Ms(const kit::RowRefs& rows, const kit::TimingField& field) {
  std::vector<double> v;
  for (const ResultRow* r : rows) {
    if (auto x = field.Get(*r)) v.push_back(std::log10(std::max(*x, 1e-4)));
  }
  return v;
}

// Theorem 1 / Sec. IV: MILP.7 vs [13]'s MILP vs LP.2 + Eq. 4 on the same models.
void AddFormulations(const kit::RowIndex& index, const SearchFamilyParams& p, kit::MetricSink* sink,
                     reports::ExperimentReport* report) {
  const auto& f = Rows();
  reports::Table table{"formulations", "Formulations on the same models (means over ok rows)",
                       {"method", "rows", "variables", "binaries", "model_rows", "median_solve_ms", "matches_dp",
                        "stochastic_plans"}, {}};
  for (const auto& method : MethodLabels(p.methods)) {
    const kit::RowRefs rs = index.AllOk(method);
    if (rs.empty()) continue;
    const auto mean = [&](const kit::ValueField& field) {
      const auto s = kit::Summarize(rs, field);
      return s ? Num(s->mean) : std::string("-");
    };
    int stochastic = 0;
    for (const ResultRow* r : rs) stochastic += f.stochastic_states.Get(*r).value_or(0) > 0 ? 1 : 0;
    const double median_ms = Median(kit::Collect(rs, f.solve));
    table.rows.push_back({method, std::to_string(rs.size()), mean(f.variables), mean(f.binaries), mean(f.model_rows),
                          Num(median_ms), Num(kit::Sum(rs, f.matches_dp)), std::to_string(stochastic)});
    sink->AddMedianTiming("solve_ms_median/" + method, kit::Collect(rs, f.solve));
    sink->Add("stochastic_fraction/" + method, double(stochastic) / rs.size(), Direction::kLowerIsBetter);
  }
  report->tables.push_back(std::move(table));
  const std::string milp7 = LabelOf(p, "p09_milp7_cbc"), milp13 = LabelOf(p, "p09_milp13_cbc"), lp = LabelOf(p, "p09_lp");
  if (!milp7.empty() && !milp13.empty()) {
    report->claims.push_back(kit::ClaimMeanDifference(
        "milp7_cheaper_than_milp13", "Sec. IV-V: the simplified MILP.7 (no Delta binaries) solves faster than [13]'s "
        "LP.2 + Eq. 4 + Eq. 6 on the same models (CBC, log10 solve ms)",
        {milp13, SummaryOf(Log10Ms(index.AllOk(milp13), f.solve))},
        {milp7, SummaryOf(Log10Ms(index.AllOk(milp7), f.solve))}, true, "log10 ms"));
  }
  if (!lp.empty()) {
    const kit::RowRefs rs = index.AllOk(lp);
    int stochastic = 0;
    for (const ResultRow* r : rs) stochastic += f.stochastic_states.Get(*r).value_or(0) > 0 ? 1 : 0;
    report->claims.push_back(kit::ClaimHigherProportion(
        "lp_policy_stochastic", "Sec. IV: adding Eq. 4 to LP.2 makes the optimal policy stochastic (share of models "
        "whose LP policy puts mass on two actions of a state, vs MILP.7's 0)",
        {lp + " stochastic", stochastic, int(rs.size())}, {"MILP.7 (binary x)", 0, int(rs.size())}));
  }
}

// Alg. 1 under t_max (not run in the paper): objects within t_max, calls and planning time per method.
void AddIterative(const kit::RowIndex& index, const SearchFamilyParams& p, kit::MetricSink* sink,
                  reports::ExperimentReport* report) {
  const auto& f = Rows();
  reports::Table table{"iterative", "Alg. 1, greedy and DP under t_max (means over worlds and configurations)",
                       {"method", "t_max_fraction", "rows", "objects", "dp_objects", "mission_time_s", "solver_calls",
                        "plan_ms_mean"}, {}};
  reports::LineChartFigure objects_chart{"iterative_objects", "Objects identified within t_max", "t_max / T*(n)",
                                         "objects (mean)", {}, {}};
  reports::LineChartFigure ms_chart{"iterative_plan_ms", "Planning time", "t_max / T*(n)", "plan time (ms, mean)", {}, {}};
  for (const auto& method : MethodLabels(p.methods)) {
    reports::LineSeries so{method, {}, {}}, sm{method, {}, {}};
    for (double frac : p.t_max_fractions) {
      kit::RowRefs rs = kit::Where(index.AllOk(method), f.t_max_fraction, frac);
      if (rs.empty()) continue;
      const auto obj = kit::Summarize(rs, f.objects), dp = kit::Summarize(rs, f.dp_objects);
      const auto time = kit::Summarize(rs, f.mission_time_s), calls = kit::Summarize(rs, f.solver_calls);
      const auto ms = kit::Summarize(rs, f.plan);
      table.rows.push_back({method, Num(frac), std::to_string(rs.size()), obj ? Num(obj->mean) : "-",
                            dp ? Num(dp->mean) : "-", time ? Num(time->mean) : "-", calls ? Num(calls->mean) : "-",
                            ms ? Num(ms->mean) : "-"});
      if (obj) so.x.push_back(frac), so.y.push_back(obj->mean);
      if (ms) sm.x.push_back(frac), sm.y.push_back(ms->mean);
    }
    objects_chart.series.push_back(std::move(so));
    ms_chart.series.push_back(std::move(sm));
    sink->Add("objects_mean/" + method, kit::Summarize(index.AllOk(method), f.objects).value_or(kit::FieldSummary{}).mean,
              Direction::kHigherIsBetter);
  }
  report->tables.push_back(std::move(table));
  report->line_charts.push_back(std::move(objects_chart));
  report->line_charts.push_back(std::move(ms_chart));
  const std::string linear = LabelOf(p, "p09_iterative", "linear"), greedy = LabelOf(p, "p09_greedy");
  const std::string binary = LabelOf(p, "p09_iterative", "binary");
  if (!linear.empty() && !greedy.empty()) {
    report->claims.push_back(kit::ClaimMeanDifference(
        "long_term_beats_greedy", "Sec. I: a long-term plan (Alg. 1) identifies more objects within t_max than the "
        "myopic best-next-viewpoint strategy",
        {linear, *kit::Summarize(index.AllOk(linear), f.objects)}, {greedy, *kit::Summarize(index.AllOk(greedy), f.objects)},
        true, "objects"));
  }
  if (!linear.empty() && !binary.empty()) {
    report->claims.push_back(kit::ClaimMeanDifference(
        "smart_order_avoids_hard_solves", "Sec. VI: choosing the R_min order (here bisection) reduces planning time "
        "against R_min = 1, 2, ... (log10 solve ms)",
        {binary, SummaryOf(Log10Ms(index.AllOk(binary), f.solve))},
        {linear, SummaryOf(Log10Ms(index.AllOk(linear), f.solve))}, false, "log10 ms"));
  }
}

}  // namespace

std::vector<std::string> SearchMetricNames(const SearchFamilyParams& p) {
  std::vector<std::string> names;
  for (const auto& method : MethodLabels(p.methods)) {
    names.push_back("failed_rows/" + method);
    names.push_back("time_limit_rows/" + method);
    switch (p.mode) {
      case SearchMode::kSolveTime:
        for (int n : p.objects) {
          if (n >= 3) names.push_back("peak_r_min/" + method + "/n=" + std::to_string(n));
        }
        break;
      case SearchMode::kPolicies: break;
      case SearchMode::kFormulations:
        names.push_back("solve_ms_median/" + method);
        names.push_back("stochastic_fraction/" + method);
        break;
      case SearchMode::kIterative: names.push_back("objects_mean/" + method); break;
      case SearchMode::kPerception: break;
    }
  }
  if (p.mode == SearchMode::kPerception) {
    for (auto& name : PerceptionMetricNames(p)) names.push_back(std::move(name));
  }
  return names;
}

Status AggregateSearchRows(const std::vector<ResultRow>& rows, const SearchFamilyParams& p,
                           const std::vector<std::string>& groups, reports::ExperimentReport* report) {
  const kit::RowIndex index(rows, &Rows().group);
  kit::MetricSink sink(report);
  for (const auto& method : MethodLabels(p.methods)) {
    sink.Add("failed_rows/" + method, index.Failed(method), Direction::kLowerIsBetter);
    double limits = 0;
    for (const ResultRow* r : index.AllOk(method)) limits += Rows().time_limit.Get(*r).value_or(0);
    sink.Add("time_limit_rows/" + method, limits, Direction::kLowerIsBetter);
  }
  AddOptimumClaim(index, p, report);
  switch (p.mode) {
    case SearchMode::kSolveTime: AddSolveTime(index, p, &sink, report); break;
    case SearchMode::kPolicies: AddPolicies(rows, index, p, report); break;
    case SearchMode::kFormulations: AddFormulations(index, p, &sink, report); break;
    case SearchMode::kIterative: AddIterative(index, p, &sink, report); break;
    case SearchMode::kPerception: AddPerception(index, p, &sink, report); break;
  }
  (void)groups;
  return Status::Ok();
}

}  // namespace perceptbench::experiments::p09
