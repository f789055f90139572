#include "experiments/families/sequence_odometry/sequence_odometry.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "datasets/core/rng.h"
#include "renderers/sequences/rendered_sequence.h"
#include "datasets/trajectories/tum_io.h"
#include "experiments/evaluators/trajectory_metrics.h"
#include "experiments/families/kit/stage_times_per_frame.h"
#include "experiments/families/kit/trace_summaries.h"
#include "experiments/families/kit/trial_rows.h"
#include "experiments/families/sequence_odometry/odometry_family.h"
#include "methods/api/sequence_runs.h"
#include "methods/register_builtin.h"

namespace perceptbench::experiments {
namespace {

using odometry::OdometryParams;
using odometry::Rows;
using reports::ResultRow;
using Clock = std::chrono::steady_clock;

double PathLength(const Trajectory& t) {
  double length = 0;
  for (size_t i = 1; i < t.size(); ++i) length += (t[i].translation - t[i - 1].translation).norm();
  return length;
}

/// ATE after SE(3) alignment; when the true path is a straight line (the alignment is not unique: a
/// short stretch of corridor), the errors in the shared world frame instead (the estimate starts at the
/// true first pose, OdometrySetup), with `ate_alignment` saying which.
Result<evaluators::AteResult> AlignedOrSharedFrameAte(const Trajectory& truth, const Trajectory& estimate,
                                                      ResultRow* row) {
  Result<evaluators::AteResult> aligned = evaluators::AbsoluteTrajectoryError(truth, estimate);
  if (aligned.ok() || aligned.status().message().find("degenerate") == std::string::npos) {
    Rows().ate_alignment.Set(row, "se3");
    return aligned;
  }
  evaluators::AteResult shared;
  for (const auto& [g, e] : evaluators::AssociateByTimestamp(truth, estimate)) {
    shared.errors_m.push_back((truth[g].translation - estimate[e].translation).norm());
  }
  shared.translation_m = evaluators::SummarizeErrors(shared.errors_m);
  Rows().ate_alignment.Set(row, "none");
  return shared;
}

/// ATE, RPE over one frame and over `delta_s`, and the error-over-time samples. A missing RPE per
/// second (a sequence shorter than delta_s) leaves its columns empty; a failed ATE fails the row.
Status SetErrors(const Trajectory& truth, const Trajectory& estimate, const OdometryParams& p, ResultRow* row) {
  const auto& f = Rows();
  PB_ASSIGN_OR_RETURN(evaluators::AteResult ate, AlignedOrSharedFrameAte(truth, estimate, row));
  f.ate_rmse_m.Set(row, ate.translation_m.rmse);
  f.ate_mean_m.Set(row, ate.translation_m.mean);
  f.ate_median_m.Set(row, ate.translation_m.median);
  f.ate_max_m.Set(row, ate.translation_m.max);
  // errors_m follows the associated pairs in ground-truth order: the pairs name the frames.
  const auto pairs = evaluators::AssociateByTimestamp(truth, estimate);
  const size_t n = std::min(pairs.size(), ate.errors_m.size());
  const size_t samples = std::min<size_t>(n, size_t(p.error_samples));
  for (size_t k = 0; k < samples; ++k) {
    const size_t j = samples == 1 ? 0 : k * (n - 1) / (samples - 1);
    f.ate_at.At(odometry::FrameKey(pairs[j].first)).Set(row, ate.errors_m[j]);
  }
  if (auto rpe = evaluators::RelativePoseError(truth, estimate, 1, false); rpe.ok()) {
    f.rpe_frame_m.Set(row, rpe->translation_m.rmse);
    f.rpe_frame_deg.Set(row, rpe->rotation_deg.rmse);
  }
  if (auto rpe = evaluators::RelativePoseError(truth, estimate, p.rpe_delta_s, true); rpe.ok()) {
    f.rpe_second_m.Set(row, rpe->translation_m.rmse);
    f.rpe_second_deg.Set(row, rpe->rotation_deg.rmse);
  }
  return Status::Ok();
}

/// Heading drift (final and largest |error|, final per metre travelled) and its samples against the
/// distance travelled, at the frames the ATE samples.
void SetHeading(const Trajectory& truth, const Trajectory& estimate, const OdometryParams& p, ResultRow* row) {
  const auto& f = Rows();
  const std::vector<std::pair<size_t, double>> errors = odometry::HeadingErrorsDeg(truth, estimate);
  if (errors.empty()) return;
  std::vector<double> travelled(truth.size(), 0.0);
  for (size_t i = 1; i < truth.size(); ++i) {
    travelled[i] = travelled[i - 1] + (truth[i].translation - truth[i - 1].translation).norm();
  }
  double largest = 0.0;
  for (const auto& e : errors) largest = std::max(largest, std::abs(e.second));
  const auto& [last, final_deg] = errors.back();
  f.heading_drift_deg.Set(row, std::abs(final_deg));
  f.heading_drift_max_deg.Set(row, largest);
  if (travelled[last] > 0.0) f.heading_drift_deg_per_m.Set(row, std::abs(final_deg) / travelled[last]);
  const size_t n = errors.size();
  const size_t samples = std::min<size_t>(n, size_t(p.error_samples));
  for (size_t k = 0; k < samples; ++k) {
    const size_t j = samples == 1 ? 0 : k * (n - 1) / (samples - 1);
    const std::string digits = odometry::FrameKey(errors[j].first).substr(f.ate_at.prefix().size());
    f.heading_at.At(f.heading_at.prefix() + digits).Set(row, errors[j].second);
    f.travelled_at.At(f.travelled_at.prefix() + digits).Set(row, travelled[errors[j].first]);
  }
}

/// The mean of a per-step diagnostic over the steps that report it; nullopt when none does.
std::optional<double> MeanDiagnostic(const OdometryRun& run, const std::string& key) {
  double sum = 0.0;
  size_t n = 0;
  for (const auto& step : run.steps) {
    for (const auto& [k, v] : step.diagnostics) {
      if (k != key) continue;
      sum += v;
      ++n;
    }
  }
  if (n == 0) return std::nullopt;
  return sum / double(n);
}

/// Per-frame times: the method's own (its steps' stage sums) and the whole loop's (render included).
void SetTimes(const OdometryRun& run, double loop_ms, ResultRow* row) {
  const auto& f = Rows();
  std::vector<StageTimes> steps;
  for (const auto& step : run.steps) steps.push_back(step.times);
  kit::SetPerFrameTimes(steps, loop_ms, {&f.method_ms_per_frame, &f.frame_ms_per_frame, &f.stage}, row);
}

class SequenceOdometry final : public PlannedExperiment {
 public:
  SequenceOdometry(std::shared_ptr<const Registries> methods, const ExperimentSpec& spec, OdometryParams params)
      : spec_(spec), p_(std::move(params)), methods_(std::move(methods)) {
    for (const auto& s : p_.sequences) {
      // Planned (checked by ReadOdometryParams), then every frame_step-th pose.
      planned_.push_back(odometry::EveryNth(odometry::PlanSequence(s, spec_.seed).value(), p_.frame_step));
      ids_.push_back("sequence=" + s.name);
    }
  }

  const std::vector<std::string>& TrialIds() const override { return ids_; }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    const auto& f = Rows();
    const odometry::SequenceSpec& s = p_.sequences[index];
    kit::TrialRows rows(ids_[index], {{f.group.key(), s.name}});
    const std::string trial_id = context.TrialId(ids_[index]);
    auto source = MakeSource(index, trial_id, context);
    const std::string truth_path = WriteTum(context, "groundtruth.txt", planned_[index].T_world_camera);
    for (const auto& m : p_.methods) {
      ResultRow row = rows.Start(m.label);
      f.method_name.Set(&row, m.name);
      f.frames.Set(&row, double(planned_[index].T_world_camera.size()));
      f.path_length_m.Set(&row, PathLength(planned_[index].T_world_camera));
      f.duration_s.Set(&row, planned_[index].T_world_camera.back().timestamp_s -
                                 planned_[index].T_world_camera.front().timestamp_s);
      f.truth_tum.Set(&row, truth_path);
      if (!source.ok()) {
        kit::MarkFailed(&row, source.status(), "sequence");
      } else {
        RunMethod(index, m, trial_id, **source, context, &row);
      }
      rows.Add(std::move(row));
    }
    return rows.Take();
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    return odometry::AggregateOdometryRows(rows, p_, report);
  }
  const kit::RowSchema* RowFields() const override { return &Rows().schema; }
  std::optional<std::vector<std::string>> MetricNames() const override { return odometry::OdometryMetricNames(p_); }

 private:
  Result<std::unique_ptr<RenderedSequence>> MakeSource(size_t index, const std::string& trial_id,
                                                       WorkerContext& context) const {
    RenderedSequenceParams params;
    params.intrinsics = CameraIntrinsics::KinectV1(p_.width, p_.height);
    params.kinect_noise = p_.kinect_noise;
    params.kinect.max_range_m = p_.max_range_m;
    return odometry::RenderPlannedSequence(p_.sequences[index], planned_[index], params, spec_.seed, trial_id, context);
  }

  void RunMethod(size_t index, const MethodSpec& m, const std::string& trial_id, FrameSource& source,
                 WorkerContext& context, ResultRow* row) const {
    const auto& f = Rows();
    auto method = methods_->odometry.Create(m.name, m.params);
    if (!method.ok()) return kit::MarkFailed(row, method.status(), "method");
    OdometrySetup setup;
    setup.T_world_first_camera = planned_[index].T_world_camera.front().pose();
    setup.seed = StreamSeed(spec_.seed, trial_id, "odometry_method");
    const auto t0 = Clock::now();
    const OdometryRun run = RunOdometry(**method, source, setup, context.stop());
    const double loop_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    if (!run.begin.ok()) return kit::MarkFailed(row, run.begin, "begin");
    if (!run.stopped.ok()) return kit::MarkFailed(row, run.stopped, "stopped");
    size_t failed = 0;
    for (const auto& step : run.steps) failed += step.status.ok() ? 0 : 1;
    f.failed_frames.Set(row, double(failed));
    SetTimes(run, loop_ms, row);
    if (!run.result.status.ok()) return kit::MarkFailed(row, run.result.status, "end");
    const std::string stem = kit::IdSlug(m.label);
    f.estimate_tum.Set(row, WriteTum(context, stem + ".estimate.txt", run.result.trajectory));
    if (Status s = SetErrors(planned_[index].T_world_camera, run.result.trajectory, p_, row); !s.ok()) {
      return kit::MarkFailed(row, s, "trajectory error");
    }
    SetHeading(planned_[index].T_world_camera, run.result.trajectory, p_, row);
    if (auto iterations = MeanDiagnostic(run, "icp_iterations")) f.icp_iterations.Set(row, *iterations);
    if (!run.result.map.empty()) {
      const worlds::Building& building = *planned_[index].building;
      const int floor = p_.sequences[index].floor;
      const worlds::OccupancyGrid grid = worlds::MakeOccupancyGrid(building, floor);
      const double floor_z = building.FloorZ(floor);
      f.map_cells.Set(row, double(run.result.map.points.size()));
      if (auto rms = odometry::MapRmsToStructureM(grid, floor_z, run.result.map.points)) f.map_rms_m.Set(row, *rms);
      auto map_png = odometry::MapPlotPng(grid, floor_z, run.result.map.points, run.result.map.colors, p_.plot_size_px);
      auto map_path = map_png.ok() ? context.WriteArtifact(stem + ".map.png", *map_png)
                                   : Result<std::string>(map_png.status());
      f.map_plot.Set(row, map_path.ok() ? *map_path : "");
      if (!map_path.ok()) row->message = "map plot: " + map_path.status().message();
    }
    auto png = odometry::TrajectoryPlotPng(*planned_[index].building, p_.sequences[index].floor,
                                           planned_[index].T_world_camera, run.result.trajectory, p_.plot_size_px);
    auto path = png.ok() ? context.WriteArtifact(stem + ".plot.png", *png) : Result<std::string>(png.status());
    f.plot.Set(row, path.ok() ? *path : "");
    if (!path.ok()) row->message = "plot: " + path.status().message();
  }

  /// A trajectory as a TUM file artifact; "" when it cannot be written (outside a run).
  static std::string WriteTum(WorkerContext& context, const std::string& name, const Trajectory& t) {
    auto path = context.WriteArtifact(name, FormatTumTrajectory(t));
    return path.ok() ? *path : "";
  }

  ExperimentSpec spec_;
  OdometryParams p_;
  std::shared_ptr<const Registries> methods_;
  std::vector<odometry::PlannedSequence> planned_;
  std::vector<std::string> ids_;
};

}  // namespace

namespace odometry {

Result<std::unique_ptr<RenderedSequence>> RenderPlannedSequence(const SequenceSpec& s, const PlannedSequence& planned,
                                                                const RenderedSequenceParams& params, uint64_t seed,
                                                                const std::string& trial_id, WorkerContext& context,
                                                                std::vector<std::vector<FrameObject>> frame_objects) {
  RenderedSequenceInput in;
  in.frame_objects = std::move(frame_objects);
  in.building = planned.building;
  in.T_world_camera = planned.T_world_camera;
  in.lighting = planned.lighting;
  in.mount = {s.route.sensor_height_m, s.route.sensor_pitch_deg};
  in.seed = seed;
  in.trial_id = trial_id;
  in.name = s.name;
  PB_ASSIGN_OR_RETURN(Renderer * renderer, context.GetRenderer());
  return RenderedSequence::Create(std::move(in), params, renderer, context.render_cache());
}

}  // namespace odometry

Result<std::unique_ptr<PlannedExperiment>> PlanSequenceOdometry(const ExperimentSpec& spec,
                                                                const FamilyContext& context) {
  OdometryParams params;
  PB_RETURN_IF_ERROR(odometry::ReadOdometryParams(spec, *context.methods, &params));
  return std::unique_ptr<PlannedExperiment>(new SequenceOdometry(context.methods, spec, std::move(params)));
}

}  // namespace perceptbench::experiments
