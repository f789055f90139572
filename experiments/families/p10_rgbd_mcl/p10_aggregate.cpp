// The report of the "p10_rgbd_mcl" family: the row schema, the planar errors, the headline metrics per
// (run, method), Table I in the paper's layout beside its values, and the paper's claims ("2D RMS
// error of the order of 50 cm", "no major failure ... the entire particle set diverging", Sec. IV).
#include <boost/math/distributions/students_t.hpp>

#include <algorithm>
#include <cmath>

#include "experiments/evaluators/proportion_intervals.h"
#include "experiments/families/kit/claims.h"
#include "experiments/families/kit/group_summaries.h"
#include "experiments/families/kit/row_index.h"
#include "experiments/families/p10_rgbd_mcl/p10_family.h"
#include "reports/text_format.h"

namespace perceptbench::experiments::p10mcl {

MclRows::MclRows()
    : method_name(schema.Label("method_name", "registered method name (the method column is its label)")),
      group(schema.Label("group", "the run (Table I's platform)")),
      platform(schema.Label("platform", "Table I's platform")),
      path(schema.Label("path", "the waypoint letters of the run (Table I's path)")),
      estimate_tum(schema.Artifact("estimate_tum", "the estimate as a TUM trajectory of T_world_base")),
      plot(schema.Artifact("plot", "top-down plot: truth green, estimate red (seed 0 of each run)")),
      seed(schema.Value("seed", "", "the trial's seed index within the run")),
      frames(schema.Value("frames", "frames", "frames of the run (10 Hz)")),
      duration_s(schema.Value("duration_s", "s", "the run's duration")),
      distance_m(schema.Value("distance_m", "m", "the base's true planar path length")),
      rms_2d_m(schema.Value("rms_2d_m", "m", "2D RMS position error vs the exact truth (Table I's metric)")),
      mean_2d_m(schema.Value("mean_2d_m", "m", "mean 2D position error")),
      max_2d_m(schema.Value("max_2d_m", "m", "max 2D position error")),
      final_2d_m(schema.Value("final_2d_m", "m", "2D position error at the last frame")),
      yaw_rms_deg(schema.Value("yaw_rms_deg", "deg", "RMS heading error")),
      within_fraction(schema.Value("within_fraction", "fraction", "frames with 2D error <= errors.within_m")),
      diverged(schema.Value("diverged", "0/1", "error > divergence_m for divergence_s or longer")),
      longest_over_s(schema.Value("longest_over_s", "s", "longest stretch with error > divergence_m")),
      failed_frames(schema.Value("failed_frames", "frames", "steps with a non-ok status")),
      vo_outage_frames(schema.Value("vo_outage_frames", "frames", "frames propagated by Eq. 8 (VO outage)")),
      no_depth_frames(schema.Value("no_depth_frames", "frames", "frames predicted only (no valid grid point)")),
      mean_points(schema.Value("mean_points", "points", "grid points used per frame (Sec. III-C: 160-200)")),
      mean_planes(schema.Value("mean_planes", "planes", "planes of the submap per frame")),
      resampled_fraction(schema.Value("resampled_fraction", "fraction", "frames with residual resampling")),
      mean_effective_particles(schema.Value("mean_effective_particles", "particles", "ESS before resampling")),
      floor_found_fraction(schema.Value("floor_found_fraction", "fraction", "frames whose floor fit succeeded")),
      method_ms_per_frame(schema.Timing("method_ms_per_frame", "the method's stage times per frame")),
      frame_ms_per_frame(schema.Timing("frame_ms_per_frame",
                                       "producing the frames (rendering, noise: one pass shared by the trial's "
                                       "methods) plus the method's steps, per frame")),
      stage(schema.TimingFamily("stage.", "stage.<name>", "the method's own stage times per frame")) {}

const MclRows& Rows() {
  static const MclRows kRows;
  return kRows;
}

PlanarErrors ComputePlanarErrors(const std::vector<double>& times_s, const std::vector<Eigen::Vector3d>& truth,
                                 const std::vector<Eigen::Vector3d>& estimate, const MclFamilyParams& p) {
  PlanarErrors e;
  double sum2 = 0, sum = 0, yaw2 = 0, within = 0, over_since = -1;
  for (size_t i = 0; i < truth.size(); ++i) {
    const double d = (truth[i].head<2>() - estimate[i].head<2>()).norm();
    const double dyaw = std::remainder(truth[i].z() - estimate[i].z(), 2 * M_PI);
    sum += d, sum2 += d * d, yaw2 += dyaw * dyaw;
    e.max_m = std::max(e.max_m, d);
    within += d <= p.within_m ? 1 : 0;
    if (d > p.divergence_m) {
      if (over_since < 0) over_since = times_s[i];
      e.longest_over_s = std::max(e.longest_over_s, times_s[i] - over_since);
    } else {
      over_since = -1;
    }
  }
  const double n = double(truth.size());
  e.rms_m = std::sqrt(sum2 / n);
  e.mean_m = sum / n;
  e.final_m = (truth.back().head<2>() - estimate.back().head<2>()).norm();
  e.yaw_rms_deg = std::sqrt(yaw2 / n) * 180.0 / M_PI;
  e.within_fraction = within / n;
  e.diverged = e.longest_over_s >= p.divergence_s && e.longest_over_s > 0;
  return e;
}

namespace {

using reports::Direction;
using reports::FormatFixed;
using reports::ResultRow;

std::vector<kit::Headline> Headlines() {
  const MclRows& f = Rows();
  return {{&f.rms_2d_m, Direction::kLowerIsBetter},        {&f.mean_2d_m, Direction::kLowerIsBetter},
          {&f.max_2d_m, Direction::kLowerIsBetter},        {&f.final_2d_m, Direction::kLowerIsBetter},
          {&f.yaw_rms_deg, Direction::kLowerIsBetter},     {&f.within_fraction, Direction::kHigherIsBetter},
          {&f.diverged, Direction::kLowerIsBetter},        {&f.duration_s, Direction::kHigherIsBetter},
          {&f.distance_m, Direction::kHigherIsBetter},     {&f.mean_points, Direction::kHigherIsBetter},
          {&f.mean_planes, Direction::kHigherIsBetter},    {&f.resampled_fraction, Direction::kLowerIsBetter},
          {&f.vo_outage_frames, Direction::kLowerIsBetter}};
}

std::vector<std::string> RunNames(const MclFamilyParams& p) {
  std::vector<std::string> names;
  for (const auto& r : p.runs) names.push_back(r.name);
  return names;
}

/// The two-sided 95 % Student-t interval of a mean over n >= 2 samples; [mean, mean] for n = 1.
evaluators::Interval MeanInterval(const kit::FieldSummary& s) {
  if (s.n < 2) return {s.mean, s.mean};
  const boost::math::students_t t(double(s.n - 1));
  const double half = boost::math::quantile(boost::math::complement(t, 0.025)) * s.sd / std::sqrt(double(s.n));
  return {s.mean - half, s.mean + half};
}

/// The paper's value for `metric` (paper.published), if the file gives one.
std::optional<double> PaperValue(const ExperimentSpec& spec, const std::string& metric) {
  for (const auto& v : spec.published) {
    if (v.metric == metric) return v.value;
  }
  return std::nullopt;
}

int DivergedCount(const kit::RowRefs& rows) {
  int n = 0;
  for (const ResultRow* r : rows) n += Rows().diverged.Get(*r).value_or(0.0) > 0.5 ? 1 : 0;
  return n;
}

/// Table I: one line per (run, method), the paper's RMS beside our mean over the seeds with its 95 %
/// interval, and the columns the issue adds (max error, time within, divergence).
reports::Table TableOne(const kit::RowIndex& index, const MclFamilyParams& p, const ExperimentSpec& spec,
                        kit::MetricSink* sink) {
  const MclRows& f = Rows();
  reports::Table t{"table1",
                   "Table I: 2D RMS error of RGB-D MCL vs the exact truth (paper: vs LIDAR SLAM), mean over seeds "
                   "with its 95 % Student-t interval",
                   {"platform", "path", "method", "duration_s", "distance_m", "paper_rms_m", "rms_m", "rms_ci95_low",
                    "rms_ci95_high", "max_m", "within_" + FormatFixed(p.within_m, 2) + "m", "diverged", "seeds_ok",
                    "failed"},
                   {}};
  for (const auto& run : p.runs) {
    std::string letters;
    for (const auto& l : run.path) letters += l;
    for (const auto& m : MethodLabels(p.methods)) {
      const kit::RowRefs& rs = index.Ok(m, run.name);
      auto num = [&](const kit::ValueField& field, int decimals) {
        auto s = kit::Summarize(rs, field);
        return s ? FormatFixed(s->mean, decimals) : std::string("-");
      };
      const std::string metric = "rms_2d_m/" + run.name + "/" + m;
      const auto paper = PaperValue(spec, metric);
      std::string low = "-", high = "-";
      if (auto s = kit::Summarize(rs, f.rms_2d_m)) {
        const evaluators::Interval ci = MeanInterval(*s);
        low = FormatFixed(ci.low, 3), high = FormatFixed(ci.high, 3);
        sink->Add("rms_2d_ci95_low/" + run.name + "/" + m, ci.low, Direction::kLowerIsBetter);
        sink->Add("rms_2d_ci95_high/" + run.name + "/" + m, ci.high, Direction::kLowerIsBetter);
      }
      t.rows.push_back({run.platform, letters, m, num(f.duration_s, 1), num(f.distance_m, 2),
                        paper ? FormatFixed(*paper, 4) : std::string("n/a"), num(f.rms_2d_m, 3), low, high,
                        num(f.max_2d_m, 3), num(f.within_fraction, 3),
                        std::to_string(DivergedCount(rs)) + "/" + std::to_string(rs.size()), std::to_string(rs.size()),
                        std::to_string(index.FailedRows(m, run.name).size())});
    }
  }
  return t;
}

/// "RMS of the order of 50 cm": per run, the 95 % interval of the mean RMS against claim_rms_m.
reports::Claim RmsClaim(const std::string& run, const std::string& method, const kit::FieldSummary& s,
                        const MclFamilyParams& p) {
  const evaluators::Interval ci = MeanInterval(s);
  reports::Claim c;
  c.id = "rms_order_50cm_" + run + "_" + method;
  c.statement = "Sec. IV: \"2D RMS error of the order of 50cm\" (" + run + ", " + method +
                "; bound: mean RMS below " + FormatFixed(p.claim_rms_m, 2) + " m, twice 0.5 m)";
  c.verdict = kit::VerdictFromInterval(ci.low - p.claim_rms_m, ci.high - p.claim_rms_m, /*above=*/false);
  c.evidence = "mean RMS " + FormatFixed(s.mean, 3) + " m over " + std::to_string(s.n) + " seeds, 95 % interval [" +
               FormatFixed(ci.low, 3) + ", " + FormatFixed(ci.high, 3) + "] m";
  c.deciding_value = s.mean;
  c.interval_low = ci.low, c.interval_high = ci.high;
  c.unit = "m";
  return c;
}

/// "No major failure (the entire particle set diverging)": refuted by any diverged seed; confirmed when
/// none diverged (the Wilson 95 % upper bound of the divergence rate is in the evidence).
reports::Claim DivergenceClaim(const std::string& method, int diverged, int n, const MclFamilyParams& p) {
  const evaluators::Interval ci = evaluators::WilsonInterval(diverged, n);
  reports::Claim c;
  c.id = "no_divergence_" + method;
  c.statement = "Sec. IV: \"no major failure of the localizer (i.e. the entire particle set diverging)\" (" + method +
                "; diverged: error > " + FormatFixed(p.divergence_m, 1) + " m for " + FormatFixed(p.divergence_s, 1) +
                " s)";
  c.verdict = diverged > 0 ? reports::ClaimVerdict::kRefuted
                           : (n > 0 ? reports::ClaimVerdict::kConfirmed : reports::ClaimVerdict::kInconclusive);
  c.evidence = std::to_string(diverged) + " of " + std::to_string(n) + " trials diverged; Wilson 95 % interval [" +
               FormatFixed(ci.low, 3) + ", " + FormatFixed(ci.high, 3) + "]";
  c.deciding_value = n > 0 ? double(diverged) / n : 0.0;
  c.interval_low = ci.low, c.interval_high = ci.high;
  c.unit = "fraction";
  return c;
}

void AddClaims(const kit::RowIndex& index, const MclFamilyParams& p, reports::ExperimentReport* report) {
  reports::Table t{"table1_claims", "Table I claims (Sec. IV) on our runs",
                   {"claim", "run", "method", "deciding value", "95 % interval", "verdict", "evidence"}, {}};
  auto add = [&](const reports::Claim& c, const std::string& run, const std::string& method) {
    t.rows.push_back({c.statement, run, method, c.deciding_value ? FormatFixed(*c.deciding_value, 3) : "-",
                      "[" + FormatFixed(c.interval_low.value_or(0), 3) + ", " + FormatFixed(c.interval_high.value_or(0), 3) +
                          "]",
                      reports::ToString(c.verdict), c.evidence});
    report->claims.push_back(c);
  };
  for (const auto& m : MethodLabels(p.methods)) {
    if (m.find("vo_only") != std::string::npos) continue;  // dead reckoning claims nothing
    int diverged = 0, n = 0;
    for (const auto& run : p.runs) {
      const kit::RowRefs& rs = index.Ok(m, run.name);
      if (auto s = kit::Summarize(rs, Rows().rms_2d_m)) add(RmsClaim(run.name, m, *s, p), run.name, m);
      diverged += DivergedCount(rs);
      n += int(rs.size());
    }
    add(DivergenceClaim(m, diverged, n, p), "all", m);
  }
  report->tables.push_back(std::move(t));
}

}  // namespace

std::vector<std::string> MclMetricNames(const MclFamilyParams& p) {
  const std::vector<std::string> methods = MethodLabels(p.methods);
  std::vector<std::string> names = kit::MeansMetricNames(methods, RunNames(p), Headlines());
  for (const auto& run : p.runs) {
    for (const auto& m : methods) {
      names.push_back("rms_2d_ci95_low/" + run.name + "/" + m);
      names.push_back("rms_2d_ci95_high/" + run.name + "/" + m);
    }
  }
  for (const auto& m : methods) names.push_back("method_ms_per_frame/" + m);
  return names;
}

Status AggregateMclRows(const std::vector<ResultRow>& rows, const MclFamilyParams& p, const ExperimentSpec& spec,
                        reports::ExperimentReport* report) {
  const MclRows& f = Rows();
  const kit::RowIndex index(rows, &f.group);
  const std::vector<std::string> methods = MethodLabels(p.methods);
  kit::MetricSink sink(report);
  report->tables.push_back(kit::MeansByMethodAndGroup("summary", "Means per method and run (ok rows, over seeds)",
                                                      index, methods, RunNames(p), Headlines(),
                                                      f.method_ms_per_frame, &sink));
  for (const auto& m : methods) sink.AddMeanTiming("method_ms_per_frame/" + m, kit::Collect(index.AllOk(m), f.method_ms_per_frame));
  report->tables.push_back(TableOne(index, p, spec, &sink));
  AddClaims(index, p, report);
  return Status::Ok();
}

}  // namespace perceptbench::experiments::p10mcl
