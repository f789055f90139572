#include "experiments/families/p10_rgbd_mcl/p10_rgbd_mcl.h"

#include <cmath>

#include "datasets/core/rng.h"
#include "datasets/trajectories/odometry_model.h"
#include "datasets/trajectories/tum_io.h"
#include "datasets/worlds/building_export.h"
#include "experiments/families/kit/stage_times_per_frame.h"
#include "experiments/families/kit/trace_summaries.h"
#include "experiments/families/kit/trial_rows.h"
#include "experiments/families/p10_rgbd_mcl/p10_family.h"
#include "experiments/families/sequence_odometry/odometry_family.h"
#include "methods/api/sequence_runs.h"
#include "methods/register_builtin.h"

namespace perceptbench::experiments {
namespace {

using p10mcl::MclFamilyParams;
using p10mcl::Rows;
using reports::ResultRow;

/// The rendered frames with visual odometry in place of wheel odometry: the simulated odometer's
/// readings, or an odometry method run on the frames as they are asked for (in order; a failed step
/// is an outage: the reading repeats the last one).
class VoFrameSource final : public FrameSource {
 public:
  VoFrameSource(std::unique_ptr<RenderedSequence> frames, VisualOdometryReadings vo)
      : frames_(std::move(frames)), vo_(std::move(vo)) {}
  VoFrameSource(std::unique_ptr<RenderedSequence> frames, std::unique_ptr<OdometryEstimator> odometer)
      : frames_(std::move(frames)), odometer_(std::move(odometer)) {}
  std::string Name() const override { return frames_->Name(); }
  size_t size() const override { return frames_->size(); }
  Result<SequenceFrame> Frame(size_t i) override {
    PB_ASSIGN_OR_RETURN(SequenceFrame f, frames_->Frame(i));
    if (odometer_ == nullptr) {
      f.odometry = vo_.poses[i].pose();
      f.odometry_outage = vo_.outage[i];
      return f;
    }
    if (i != next_) return InvalidInput(Name() + ": frame " + std::to_string(i) + " out of order for the odometer");
    if (i == 0) {
      OdometrySetup setup;
      setup.T_world_first_camera = frames_->GroundTruth().front().pose();
      PB_RETURN_IF_ERROR(odometer_->Begin(setup));
    }
    const OdometryStepResult step = odometer_->Step(f);
    const bool outage = i > 0 && !step.status.ok();
    if (!outage) last_ = step.T_world_camera * f.T_base_camera.inverse();
    f.odometry = last_;
    f.odometry_outage = outage;
    ++next_;
    return f;
  }
  const Trajectory& GroundTruth() const override { return frames_->GroundTruth(); }

 private:
  std::unique_ptr<RenderedSequence> frames_;
  VisualOdometryReadings vo_;
  std::unique_ptr<OdometryEstimator> odometer_;
  size_t next_ = 0;
  Pose last_ = Pose::Identity();  // T_world_base of the last reading
};

double PathLength(const Trajectory& t) {
  double length = 0;
  for (size_t i = 1; i < t.size(); ++i) {
    length += (t[i].translation.head<2>() - t[i - 1].translation.head<2>()).norm();
  }
  return length;
}

/// The mean of a step diagnostic over the steps that report it; NaN when none does.
double MeanDiagnostic(const LocalizationRun& run, const std::string& key) {
  double sum = 0.0;
  int n = 0;
  for (const auto& step : run.steps) {
    for (const auto& [k, v] : step.diagnostics) {
      if (k == key) sum += v, ++n;
    }
  }
  return n > 0 ? sum / n : std::nan("");
}

void SetDiagnostics(const LocalizationRun& run, ResultRow* row) {
  const auto& f = Rows();
  const std::pair<const kit::ValueField*, const char*> means[] = {{&f.mean_points, "points"},
                                                                   {&f.mean_planes, "planes"},
                                                                   {&f.resampled_fraction, "resampled"},
                                                                   {&f.mean_effective_particles, "effective_particles"},
                                                                   {&f.floor_found_fraction, "floor_found"}};
  for (const auto& [field, key] : means) {
    const double v = MeanDiagnostic(run, key);
    if (std::isfinite(v)) field->Set(row, v);
  }
  double no_depth = 0, failed = 0;
  for (const auto& step : run.steps) {
    failed += step.status.ok() ? 0 : 1;
    for (const auto& [k, v] : step.diagnostics) no_depth += (k == "points" && v == 0.0) ? 1 : 0;
  }
  f.failed_frames.Set(row, failed);
  f.no_depth_frames.Set(row, no_depth);
}

void SetTimes(const LocalizationRun& run, double loop_ms, ResultRow* row) {
  const auto& f = Rows();
  std::vector<StageTimes> steps;
  for (const auto& step : run.steps) steps.push_back(step.times);
  kit::SetPerFrameTimes(steps, loop_ms, {&f.method_ms_per_frame, &f.frame_ms_per_frame, &f.stage}, row);
}

class P10RgbdMcl final : public PlannedExperiment {
 public:
  P10RgbdMcl(std::shared_ptr<const Registries> methods, const ExperimentSpec& spec, MclFamilyParams params)
      : spec_(spec), p_(std::move(params)), methods_(std::move(methods)) {
    building_ = p10mcl::PlanBuilding(p_).value();  // checked by ReadMclParams
    planes_ = std::make_shared<const Mesh>(worlds::StructureMesh(*building_, /*planes_only=*/true));
    for (const auto& run : p_.runs) {
      planned_.push_back(p10mcl::PlanRun(*building_, p_, run, spec_.seed).value());
      for (int k = 0; k < p_.seeds; ++k) {
        ids_.push_back("run=" + run.name + "/seed=" + std::to_string(k));
        trials_.push_back({planned_.size() - 1, k});
      }
    }
  }

  const std::vector<std::string>& TrialIds() const override { return ids_; }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    const auto& f = Rows();
    const auto [r, seed] = trials_[index];
    const p10mcl::RunSpec& run = p_.runs[r];
    kit::TrialRows rows(ids_[index], {{f.group.key(), run.name}});
    const std::string trial_id = context.TrialId(ids_[index]);
    auto frames = MakeFrames(r, trial_id, context);
    std::string path;
    for (const auto& letter : run.path) path += letter;
    std::vector<ResultRow> started;
    for (const auto& m : p_.methods) {
      ResultRow row = rows.Start(m.label);
      f.method_name.Set(&row, m.name);
      f.platform.Set(&row, run.platform);
      f.path.Set(&row, path);
      f.seed.Set(&row, double(seed));
      if (!frames.ok()) kit::MarkFailed(&row, frames.status(), "sequence");
      started.push_back(std::move(row));
    }
    if (frames.ok()) RunMethods(seed, trial_id, **frames, context, &started);
    for (ResultRow& row : started) rows.Add(std::move(row));
    return rows.Take();
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    return p10mcl::AggregateMclRows(rows, p_, spec_, report);
  }
  const kit::RowSchema* RowFields() const override { return &Rows().schema; }
  std::optional<std::vector<std::string>> MetricNames() const override { return p10mcl::MclMetricNames(p_); }

 private:
  struct Frames {
    std::unique_ptr<VoFrameSource> source;
    Trajectory base_truth;  // T_world_base per frame
    bool outage_at_start = false;  // an outage covers frame 0: no first odometer reading
  };

  Result<std::unique_ptr<Frames>> MakeFrames(size_t r, const std::string& trial_id, WorkerContext& context) const {
    PB_ASSIGN_OR_RETURN(std::unique_ptr<RenderedSequence> seq,
                        p10mcl::RenderRun(building_, planned_[r], p_.runs[r], p_, spec_.seed, trial_id, context));
    auto out = std::make_unique<Frames>();
    out->base_truth = seq->BaseGroundTruth();
    if (const auto& m = p_.runs[r].vo_method) {
      PB_ASSIGN_OR_RETURN(std::unique_ptr<OdometryEstimator> odometer, methods_->odometry.Create(m->name, m->params));
      out->source = std::make_unique<VoFrameSource>(std::move(seq), std::move(odometer));
      return out;
    }
    VisualOdometryReadings vo =
        SimulateVisualOdometry(out->base_truth, p_.runs[r].vo, StreamSeed(spec_.seed, trial_id, "visual_odometry"));
    out->outage_at_start = !vo.outage.empty() && vo.outage.front();
    out->source = std::make_unique<VoFrameSource>(std::move(seq), std::move(vo));
    return out;
  }

  LocalizationSetup Setup(const Frames& frames, const std::string& trial_id) const {
    LocalizationSetup setup;
    setup.map.floor = p_.floor;
    setup.map.planes = planes_;
    const Eigen::Vector3d truth = PlanarPose(frames.base_truth.front().pose(), /*forward_is_z=*/false);
    const double yaw_sigma = p_.initial_sigma_yaw_deg * M_PI / 180.0;
    const Eigen::Vector3d sigma(p_.initial_sigma_xy_m, p_.initial_sigma_xy_m, yaw_sigma);
    Rng rng(StreamSeed(spec_.seed, trial_id, "initial_belief"));
    std::normal_distribution<double> n01(0.0, 1.0);
    Eigen::Vector3d mean = truth;
    for (int k = 0; k < 3; ++k) mean[k] += sigma[k] * n01(rng);
    mean.z() = std::atan2(std::sin(mean.z()), std::cos(mean.z()));
    setup.initial = PoseBelief::Gaussian(mean, sigma.cwiseAbs2().asDiagonal());
    setup.seed = StreamSeed(spec_.seed, trial_id, "localizer");
    return setup;
  }

  /// Every method over one pass of the frames (RunLocalizationLockstep), a row each.
  void RunMethods(int seed, const std::string& trial_id, Frames& frames, WorkerContext& context,
                  std::vector<ResultRow>* rows) const {
    const auto& f = Rows();
    const Trajectory& truth = frames.base_truth;
    std::vector<std::unique_ptr<Localizer>> made;
    std::vector<Localizer*> methods;
    std::vector<size_t> row_of;  // methods[k] fills (*rows)[row_of[k]]
    for (size_t i = 0; i < p_.methods.size(); ++i) {
      ResultRow* row = &(*rows)[i];
      f.frames.Set(row, double(truth.size()));
      f.duration_s.Set(row, truth.back().timestamp_s - truth.front().timestamp_s);
      f.distance_m.Set(row, PathLength(truth));
      if (frames.outage_at_start) {
        kit::MarkFailed(row, InvalidInput("an outage covers frame 0: the filter has no first reading"),
                        "visual odometry");
        continue;
      }
      auto method = methods_->localizers.Create(p_.methods[i].name, p_.methods[i].params);
      if (!method.ok()) {
        kit::MarkFailed(row, method.status(), "method");
        continue;
      }
      made.push_back(std::move(*method));
      methods.push_back(made.back().get());
      row_of.push_back(i);
    }
    if (methods.empty()) return;
    const LockstepLocalizationRuns runs =
        RunLocalizationLockstep(methods, *frames.source, Setup(frames, trial_id), context.stop());
    for (size_t k = 0; k < methods.size(); ++k) {
      FillRow(runs.runs[k], runs.frame_ms + runs.step_ms[k], seed, p_.methods[row_of[k]].label, truth, context,
              &(*rows)[row_of[k]]);
    }
  }

  void FillRow(const LocalizationRun& run, double loop_ms, int seed, const std::string& label, const Trajectory& truth,
               WorkerContext& context, ResultRow* row) const {
    const auto& f = Rows();
    if (!run.begin.ok()) return kit::MarkFailed(row, run.begin, "begin");
    if (!run.stopped.ok()) return kit::MarkFailed(row, run.stopped, "stopped");
    SetTimes(run, loop_ms, row);
    SetDiagnostics(run, row);
    double outages = 0;
    for (const auto& step : run.steps) {
      for (const auto& [k, v] : step.diagnostics) outages += k == "vo_outage" ? v : 0.0;
    }
    f.vo_outage_frames.Set(row, outages);
    if (!run.steps.empty() && !run.steps.front().status.ok()) {
      return kit::MarkFailed(row, run.steps.front().status, "frame 0");
    }
    if (!run.result.status.ok()) return kit::MarkFailed(row, run.result.status, "end");
    std::vector<double> times;
    std::vector<Eigen::Vector3d> truth_xy, estimate_xy;
    Trajectory estimate;
    for (const auto& step : run.steps) {
      times.push_back(step.timestamp_s);
      truth_xy.push_back(PlanarPose(truth[step.index].pose(), /*forward_is_z=*/false));
      estimate_xy.push_back(step.pose);
      estimate.push_back(StampedPose::FromPose(step.timestamp_s, step.T_world_base()));
    }
    SetErrors(p10mcl::ComputePlanarErrors(times, truth_xy, estimate_xy, p_), row);
    const std::string stem = kit::IdSlug(label);
    auto tum = context.WriteArtifact(stem + ".estimate.txt", FormatTumTrajectory(estimate));
    f.estimate_tum.Set(row, tum.ok() ? *tum : "");
    if (seed != 0) return;
    auto png = odometry::TrajectoryPlotPng(*building_, p_.floor, truth, estimate, p_.plot_size_px);
    auto plot = png.ok() ? context.WriteArtifact(stem + ".plot.png", *png) : Result<std::string>(png.status());
    f.plot.Set(row, plot.ok() ? *plot : "");
  }

  static void SetErrors(const p10mcl::PlanarErrors& e, ResultRow* row) {
    const auto& f = Rows();
    f.rms_2d_m.Set(row, e.rms_m);
    f.mean_2d_m.Set(row, e.mean_m);
    f.max_2d_m.Set(row, e.max_m);
    f.final_2d_m.Set(row, e.final_m);
    f.yaw_rms_deg.Set(row, e.yaw_rms_deg);
    f.within_fraction.Set(row, e.within_fraction);
    f.diverged.Set(row, e.diverged ? 1.0 : 0.0);
    f.longest_over_s.Set(row, e.longest_over_s);
  }

  ExperimentSpec spec_;
  MclFamilyParams p_;
  std::shared_ptr<const Registries> methods_;
  std::shared_ptr<const worlds::Building> building_;
  std::shared_ptr<const Mesh> planes_;
  std::vector<p10mcl::PlannedRun> planned_;
  std::vector<std::pair<size_t, int>> trials_;  // (run, seed) per trial
  std::vector<std::string> ids_;
};

}  // namespace

Result<std::unique_ptr<PlannedExperiment>> PlanP10RgbdMcl(const ExperimentSpec& spec, const FamilyContext& context) {
  p10mcl::MclFamilyParams params;
  PB_RETURN_IF_ERROR(p10mcl::ReadMclParams(spec, *context.methods, &params));
  return std::unique_ptr<PlannedExperiment>(new P10RgbdMcl(context.methods, spec, std::move(params)));
}

}  // namespace perceptbench::experiments
