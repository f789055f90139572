// The report of the "sequence_odometry" family: ATE / RPE / failed frames / time per frame per
// (sequence, method), the ATE error over time per sequence and the top-down plots.
#include <cstdio>
#include <optional>
#include <string>

#include "experiments/families/kit/claims.h"
#include "experiments/families/kit/group_summaries.h"
#include "experiments/families/kit/metric_sink.h"
#include "experiments/families/kit/row_index.h"
#include "experiments/families/kit/trace_summaries.h"
#include "experiments/families/sequence_odometry/odometry_family.h"
#include "reports/text_format.h"

namespace perceptbench::experiments::odometry {

OdometryRows::OdometryRows()
    : method_name(schema.Label("method_name", "registered method name (the method column is its label)")),
      group(schema.Label("group", "the sequence's name (sequences[i].name)")),
      ate_alignment(schema.Label("ate_alignment", "se3 (Umeyama), or none on a straight true path (shared frame)")),
      estimate_tum(schema.Artifact("estimate_tum", "the estimated trajectory, a TUM RGB-D trajectory file")),
      truth_tum(schema.Artifact("truth_tum", "the camera's true trajectory, a TUM RGB-D trajectory file")),
      plot(schema.Artifact("plot", "top-down PNG: occupancy grid, true path (green), estimate (red), start (blue)")),
      frames(schema.Value("frames", "frames", "frames of the sequence")),
      failed_frames(schema.Value("failed_frames", "frames", "frames whose step failed (kept at the predicted pose)")),
      path_length_m(schema.Value("path_length_m", "m", "length of the camera's true path")),
      duration_s(schema.Value("duration_s", "s", "time from the first to the last frame")),
      ate_rmse_m(schema.Value("ate_rmse_m", "m", "ATE RMSE after SE(3) Umeyama alignment (Sturm 2012 eq. 3)")),
      ate_mean_m(schema.Value("ate_mean_m", "m", "mean ATE translational error")),
      ate_median_m(schema.Value("ate_median_m", "m", "median ATE translational error")),
      ate_max_m(schema.Value("ate_max_m", "m", "largest ATE translational error")),
      rpe_frame_m(schema.Value("rpe_frame_m", "m", "RPE RMSE over one frame, translation (Sturm 2012 eq. 2)")),
      rpe_frame_deg(schema.Value("rpe_frame_deg", "deg", "RPE RMSE over one frame, rotation")),
      rpe_second_m(schema.Value("rpe_second_m", "m", "RPE RMSE over rpe.delta_s seconds, translation")),
      rpe_second_deg(schema.Value("rpe_second_deg", "deg", "RPE RMSE over rpe.delta_s seconds, rotation")),
      ate_at(schema.ValueFamily("ate_m@f", "ate_m@f<frame, 5 digits>", "m", "ATE error of a sampled frame")),
      map_plot(schema.Artifact("map_plot", "top-down PNG of the method's map, 5 cm cells in its colours")),
      heading_drift_deg(schema.Value("heading_drift_deg", "deg",
                                     "|heading error| at the last frame (yaw of the optical axis, shared start)")),
      heading_drift_max_deg(schema.Value("heading_drift_max_deg", "deg", "largest |heading error| over the frames")),
      heading_drift_deg_per_m(schema.Value("heading_drift_deg_per_m", "deg/m",
                                           "heading_drift_deg over the true distance travelled to that frame")),
      icp_iterations(schema.Value("icp_iterations", "iterations",
                                  "mean of the method's icp_iterations diagnostic over the frames that report it")),
      map_cells(schema.Value("map_cells", "points", "points of the method's map")),
      map_rms_m(schema.Value("map_rms_m", "m",
                             "RMS top-down distance of map points 0.2-2 m above the floor to the true occupied cells")),
      heading_at(schema.ValueFamily("heading_deg@f", "heading_deg@f<frame, 5 digits>", "deg",
                                    "signed heading error of a sampled frame")),
      travelled_at(schema.ValueFamily("travelled_m@f", "travelled_m@f<frame, 5 digits>", "m",
                                      "true distance travelled to a sampled frame")),
      method_ms_per_frame(schema.Timing("method_ms_per_frame", "the method's stage times per frame (Step)")),
      frame_ms_per_frame(schema.Timing("frame_ms_per_frame", "wall time per frame of the whole loop, render included")),
      stage(schema.TimingFamily("stage.", "stage.<name>", "the method's stage times per frame")) {}

const OdometryRows& Rows() {
  static const OdometryRows kRows;
  return kRows;
}

std::string FrameKey(size_t frame) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "ate_m@f%05zu", frame);
  return buffer;
}

namespace {

using reports::Direction;
using reports::ResultRow;

std::vector<kit::Headline> Headlines() {
  const OdometryRows& f = Rows();
  return {{&f.ate_rmse_m, Direction::kLowerIsBetter},    {&f.ate_max_m, Direction::kLowerIsBetter},
          {&f.rpe_frame_m, Direction::kLowerIsBetter},   {&f.rpe_frame_deg, Direction::kLowerIsBetter},
          {&f.rpe_second_m, Direction::kLowerIsBetter},  {&f.rpe_second_deg, Direction::kLowerIsBetter},
          {&f.failed_frames, Direction::kLowerIsBetter}, {&f.frames, Direction::kHigherIsBetter},
          {&f.path_length_m, Direction::kHigherIsBetter}, {&f.heading_drift_deg, Direction::kLowerIsBetter},
          {&f.heading_drift_deg_per_m, Direction::kLowerIsBetter}, {&f.icp_iterations, Direction::kLowerIsBetter},
          {&f.map_rms_m, Direction::kLowerIsBetter}};
}

std::vector<std::string> Groups(const OdometryParams& p) {
  std::vector<std::string> groups;
  for (const auto& s : p.sequences) groups.push_back(s.name);
  return groups;
}

/// Per sequence a line chart of `field`'s per-frame entries, one series per method: x from x_of(key, row, sequence),
/// an entry skipped where it gives none.
template <class Field, class XOf>
void AddSequenceCharts(const kit::RowIndex& index, const OdometryParams& p, const std::string& id_prefix,
                       const std::string& title, const std::string& x_label, const std::string& y_label,
                       const Field& field, XOf x_of, reports::ExperimentReport* report) {
  for (const auto& s : p.sequences) {
    reports::LineChartFigure chart;
    chart.id = id_prefix + kit::IdSlug(s.name);
    chart.title = title + ", " + s.name;
    chart.x_label = x_label;
    chart.y_label = y_label;
    for (const auto& m : p.methods) {
      for (const ResultRow* row : index.Ok(m.label, s.name)) {
        reports::LineSeries series{m.label, {}, {}};
        for (const auto& [key, value] : kit::Entries(*row, field)) {
          const std::optional<double> x = x_of(key, *row, s);
          if (!x) continue;
          series.x.push_back(*x);
          series.y.push_back(value);
        }
        if (!series.x.empty()) chart.series.push_back(std::move(series));
      }
    }
    if (!chart.series.empty()) report->line_charts.push_back(std::move(chart));
  }
}

/// Per sequence: the ATE error of the sampled frames over time, and the heading error against the true distance
/// travelled; one series per method.
void AddErrorAndHeadingCharts(const kit::RowIndex& index, const OdometryParams& p, reports::ExperimentReport* report) {
  AddSequenceCharts(
      index, p, "ate_over_time_", "ATE error over time", "time (s)", "ATE error (m)", Rows().ate_at,
      [&](const std::string& key, const ResultRow&, const auto& s) -> std::optional<double> {
        // processed frame i is pose i * frame_step of the route, at i * frame_step / rate seconds
        return std::stod(key) * p.frame_step / s.route.sensor_rate_hz;
      },
      report);
  AddSequenceCharts(
      index, p, "heading_over_distance_", "Heading error vs distance travelled", "distance travelled (m)",
      "heading error (deg)", Rows().heading_at,
      [](const std::string& key, const ResultRow& row, const auto&) {
        return Rows().travelled_at.At(Rows().travelled_at.prefix() + key).Get(row);
      },
      report);
}

/// A method's rows of the sequences of a claim's `tours`.
kit::RowRefs ClaimRows(const kit::RowIndex& index, const OdometryParams& p, const DriftClaimSpec& c,
                       const std::string& label) {
  kit::RowRefs out;
  for (const SequenceSpec& s : p.sequences) {
    const bool quasi = !s.building.IsManhattan();
    if ((c.tours == ClaimTours::kManhattan && quasi) || (c.tours == ClaimTours::kQuasi && !quasi)) continue;
    for (const ResultRow* row : index.Ok(label, s.name)) out.push_back(row);
  }
  return out;
}

/// `claims:`: "better's final heading drift is lower than than's", over the claim's tours.
void AddClaims(const kit::RowIndex& index, const OdometryParams& p, reports::ExperimentReport* report) {
  for (const DriftClaimSpec& c : p.claims) {
    const std::optional<kit::FieldSummary> better = kit::Summarize(ClaimRows(index, p, c, c.better), Rows().heading_drift_deg);
    for (const std::string& than : c.than) {
      const std::optional<kit::FieldSummary> other = kit::Summarize(ClaimRows(index, p, c, than), Rows().heading_drift_deg);
      if (!better || !other) continue;
      const std::string id = c.id + (c.than.size() > 1 ? "_vs_" + than : "");
      report->claims.push_back(kit::ClaimMeanDifference(
          id, c.statement + " (" + c.better + " vs " + than + ", final heading drift over the sequences)",
          {c.better + ", N = " + std::to_string(better->n), *better}, {than + ", N = " + std::to_string(other->n), *other},
          /*higher=*/false, "deg"));
    }
  }
}

void AddPlots(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) {
  const OdometryRows& f = Rows();
  for (const auto& r : rows) {
    if (f.plot.Get(r).empty()) continue;
    auto v = [&](const kit::ValueField& field) {
      const auto x = field.Get(r);
      return x ? reports::FormatForPeople(*x) : std::string("-");
    };
    reports::ImageFigure img;
    img.id = "plot_" + kit::IdSlug(r.trial_id + "_" + r.method);
    img.title = r.trial_id + ", " + r.method;
    img.caption = "Top down: occupancy grid of the floor (white free, black walls), true camera path green, " +
                  r.method + "'s estimate red (started at the true first pose, not aligned), start blue. ATE RMSE " +
                  v(f.ate_rmse_m) + " m over " + v(f.path_length_m) + " m, " + v(f.failed_frames) + " of " +
                  v(f.frames) + " frames failed.";
    img.path = f.plot.Get(r);
    report->images.push_back(std::move(img));
    if (f.map_plot.Get(r).empty()) continue;
    reports::ImageFigure map;
    map.id = "map_" + kit::IdSlug(r.trial_id + "_" + r.method);
    map.title = r.trial_id + ", " + r.method + ": map";
    map.caption = "Top down, 5 cm cells: the highest map point below 2 m in each cell in the method's colours (p05: "
                  "X walls red, Y walls green, floor and table tops blue, None grey) over the true floor grid (light "
                  "grey). Heading drift " + v(f.heading_drift_deg) + " deg; map points " + v(f.map_rms_m) +
                  " m RMS from the true structure.";
    map.path = f.map_plot.Get(r);
    report->images.push_back(std::move(map));
  }
}

}  // namespace

std::vector<std::string> OdometryMetricNames(const OdometryParams& p) {
  const std::vector<std::string> methods = MethodLabels(p.methods);
  std::vector<std::string> names = kit::MeansMetricNames(methods, Groups(p), Headlines());
  for (const std::string& m : methods) {
    names.push_back("method_ms_per_frame_mean/" + m);
    names.push_back("failed_frames_total/" + m);
  }
  return names;
}

Status AggregateOdometryRows(const std::vector<ResultRow>& rows, const OdometryParams& p,
                             reports::ExperimentReport* report) {
  const OdometryRows& f = Rows();
  const kit::RowIndex index(rows, &f.group);
  const std::vector<std::string> methods = MethodLabels(p.methods);
  kit::MetricSink sink(report);
  report->tables.push_back(kit::MeansByMethodAndGroup("summary", "Per sequence and method (ok rows)", index, methods,
                                                      Groups(p), Headlines(), f.method_ms_per_frame, &sink));
  for (const std::string& m : methods) {
    const kit::RowRefs ok = index.AllOk(m);
    sink.AddMeanTiming("method_ms_per_frame_mean/" + m, kit::Collect(ok, f.method_ms_per_frame));
    double failed = 0;
    for (const ResultRow* row : ok) failed += f.failed_frames.Get(*row).value_or(0.0);
    if (!ok.empty()) sink.Add("failed_frames_total/" + m, failed, Direction::kLowerIsBetter);
  }
  AddErrorAndHeadingCharts(index, p, report);
  AddClaims(index, p, report);
  AddPlots(rows, report);
  return Status::Ok();
}

}  // namespace perceptbench::experiments::odometry
