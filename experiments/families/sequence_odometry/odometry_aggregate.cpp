// The report of the "sequence_odometry" family: ATE / RPE / failed frames / time per frame per
// (sequence, method), the ATE error over time per sequence and the top-down plots.
#include <cstdio>
#include <string>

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
          {&f.path_length_m, Direction::kHigherIsBetter}};
}

std::vector<std::string> Groups(const OdometryParams& p) {
  std::vector<std::string> groups;
  for (const auto& s : p.sequences) groups.push_back(s.name);
  return groups;
}

/// Per sequence: the ATE error of the sampled frames over time, one series per method.
void AddErrorCharts(const kit::RowIndex& index, const OdometryParams& p, reports::ExperimentReport* report) {
  for (const auto& s : p.sequences) {
    reports::LineChartFigure chart;
    chart.id = "ate_over_time_" + kit::IdSlug(s.name);
    chart.title = "ATE error over time, " + s.name;
    chart.x_label = "time (s)";
    chart.y_label = "ATE error (m)";
    for (const auto& m : p.methods) {
      for (const ResultRow* row : index.Ok(m.label, s.name)) {
        reports::LineSeries series{m.label, {}, {}};
        for (const auto& [key, value] : kit::Entries(*row, Rows().ate_at)) {
          series.x.push_back(std::stod(key) / s.route.sensor_rate_hz);  // frame i is at i / rate seconds
          series.y.push_back(value);
        }
        if (!series.x.empty()) chart.series.push_back(std::move(series));
      }
    }
    if (!chart.series.empty()) report->line_charts.push_back(std::move(chart));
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
  AddErrorCharts(index, p, report);
  AddPlots(rows, report);
  return Status::Ok();
}

}  // namespace perceptbench::experiments::odometry
