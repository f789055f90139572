#include "experiments/families/p05_manhattan/p05_manhattan.h"

#include <chrono>

#include "datasets/core/rng.h"
#include "experiments/evaluators/manhattan_metrics.h"
#include "experiments/families/kit/trial_rows.h"
#include "experiments/families/p05_manhattan/p05_family.h"
#include "renderers/sequences/rendered_sequence.h"

namespace perceptbench::experiments {
namespace {

using p05fam::P05Params;
using p05fam::Rows;
using reports::ResultRow;
using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

/// One scorer's sums over its (frame, seed) samples, per budget.
struct ScorerSums {
  struct AtBudget {
    double error = 0, roll = 0, pitch = 0, yaw = 0;
    int64_t within = 0, found = 0;
  };
  std::vector<AtBudget> at;
};

/// The processed poses: every `step`-th of the planned sequence (with their lighting).
odometry::PlannedSequence EveryNth(const odometry::PlannedSequence& s, int step) {
  odometry::PlannedSequence out;
  out.building = s.building;
  for (size_t i = 0; i < s.T_world_camera.size(); i += size_t(step)) {
    out.T_world_camera.push_back(s.T_world_camera[i]);
    if (i < s.lighting.size()) out.lighting.push_back(s.lighting[i]);
  }
  return out;
}

class P05Manhattan final : public PlannedExperiment {
 public:
  P05Manhattan(const ExperimentSpec& spec, P05Params params) : spec_(spec), p_(std::move(params)) {
    for (const auto& s : p_.sequences) {
      // Checked by ReadP05Params.
      planned_.push_back(EveryNth(odometry::PlanSequence(s, spec_.seed).value(), p_.frame_step));
      ids_.push_back("sequence=" + s.name);
    }
  }

  const std::vector<std::string>& TrialIds() const override { return ids_; }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    const std::string trial_id = context.TrialId(ids_[index]);
    kit::TrialRows rows(ids_[index], {{Rows().group.key(), p_.sequences[index].name}});
    std::vector<std::string> labels;
    for (p05::Scorer s : p_.scorers) labels.push_back(p05fam::ScorerName(s));
    auto source = MakeSource(index, trial_id, context);
    if (!source.ok()) return rows.FailAll(labels, source.status());
    std::vector<ScorerSums> sums(p_.scorers.size());
    for (auto& s : sums) s.at.resize(p_.budgets.size());
    Counts counts;
    if (Status s = RunFrames(index, trial_id, **source, context, &sums, &counts); !s.ok()) {
      return rows.FailAll(labels, s);
    }
    for (size_t k = 0; k < p_.scorers.size(); ++k) {
      ResultRow row = rows.Start(labels[k]);
      SetRow(sums[k], counts, &row);
      rows.Add(std::move(row));
    }
    return rows.Take();
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    return p05fam::AggregateP05Rows(rows, p_, report);
  }
  const kit::RowSchema* RowFields() const override { return &Rows().schema; }
  std::optional<std::vector<std::string>> MetricNames() const override { return p05fam::P05MetricNames(p_); }

 private:
  struct Counts {
    int64_t frames = 0, failed = 0, samples = 0;
    double valid_pixels = 0, normals_ms = 0, sampling_ms = 0;
    std::string first_failure;
  };

  Result<std::unique_ptr<RenderedSequence>> MakeSource(size_t index, const std::string& trial_id,
                                                       WorkerContext& context) const {
    RenderedSequenceParams params;
    params.intrinsics = CameraIntrinsics::KinectV1(p_.width, p_.height);
    params.kinect_noise = p_.kinect_noise;
    params.kinect.max_range_m = p_.max_range_m;
    return odometry::RenderPlannedSequence(p_.sequences[index], planned_[index], params, spec_.seed, trial_id, context);
  }

  /// Every processed frame: normals, then `seeds` sample sequences scored by every scorer. A frame
  /// with fewer than min_valid_pixels normals counts as failed and is skipped.
  Status RunFrames(size_t index, const std::string& trial_id, RenderedSequence& source, WorkerContext& context,
                   std::vector<ScorerSums>* sums, Counts* counts) const {
    for (size_t j = 0; j < source.size(); ++j) {
      PB_RETURN_IF_ERROR(context.stop().Check("p05 frames"));
      PB_ASSIGN_OR_RETURN(SequenceFrame frame, source.Frame(j));
      ++counts->frames;
      const auto t0 = Clock::now();
      Result<OrientedGrid> grid = p05::EstimateIntegralNormals(frame.depth, frame.intrinsics, p_.normals, nullptr);
      counts->normals_ms += MsSince(t0);
      if (!grid.ok()) return grid.status();
      const p05::ScoringSet set = p05::CollectValidPixels(*grid);
      if (set.size() < size_t(p_.min_valid_pixels)) {
        ++counts->failed;
        continue;
      }
      counts->valid_pixels += double(set.size());
      // Columns of R_cam_world: the world axes (the buildings' wall and floor normals) in the camera.
      const Eigen::Matrix3d R_gt = planned_[index].T_world_camera[j].rotation.toRotationMatrix().transpose();
      const auto t1 = Clock::now();
      for (int s = 0; s < p_.seeds; ++s) {
        const uint64_t seed = StreamSeed(spec_.seed, trial_id, "msac/" + std::to_string(j) + "/" + std::to_string(s));
        const auto best = p05::BestAtBudgets(set, p_.budgets, p_.scorers, p_.scoring, p_.min_n2_norm_m, seed);
        Accumulate(best, R_gt, sums);
        ++counts->samples;
      }
      counts->sampling_ms += MsSince(t1);
    }
    return Status::Ok();
  }

  void Accumulate(const std::vector<std::vector<p05::BudgetBest>>& best, const Eigen::Matrix3d& R_gt,
                  std::vector<ScorerSums>* sums) const {
    for (size_t k = 0; k < best.size(); ++k) {
      for (size_t b = 0; b < best[k].size(); ++b) {
        if (!best[k][b].found) continue;
        const ManhattanError e = ManhattanFrameError(R_gt, best[k][b].axes);
        ScorerSums::AtBudget& a = (*sums)[k].at[b];
        a.error += e.angle_deg;
        a.roll += e.roll_deg;
        a.pitch += e.pitch_deg;
        a.yaw += e.yaw_mod90_deg;
        a.within += e.angle_deg <= p_.share_deg ? 1 : 0;
        ++a.found;
      }
    }
  }

  void SetRow(const ScorerSums& sums, const Counts& counts, ResultRow* row) const {
    const auto& f = Rows();
    f.frames.Set(row, double(counts.frames));
    f.failed_frames.Set(row, double(counts.failed));
    f.samples.Set(row, double(counts.samples));
    if (counts.samples == 0) return kit::MarkFailed(row, InvalidInput("no frame has min_valid_pixels normals"), "frames");
    const int64_t ok_frames = counts.frames - counts.failed;
    f.valid_pixels.Set(row, counts.valid_pixels / double(ok_frames));
    f.normals_ms_per_frame.Set(row, counts.normals_ms / double(counts.frames));
    f.sampling_ms_per_frame.Set(row, counts.sampling_ms / double(ok_frames));
    for (size_t b = 0; b < p_.budgets.size(); ++b) {
      const std::string key = p05fam::BudgetKey(p_.budgets[b]);
      const ScorerSums::AtBudget& a = sums.at[b];
      f.found.At(f.found.prefix() + key).Set(row, double(a.found) / double(counts.samples));
      if (a.found == 0) continue;
      const double n = double(a.found);
      f.error_deg.At(f.error_deg.prefix() + key).Set(row, a.error / n);
      f.roll_deg.At(f.roll_deg.prefix() + key).Set(row, a.roll / n);
      f.pitch_deg.At(f.pitch_deg.prefix() + key).Set(row, a.pitch / n);
      f.yaw_deg.At(f.yaw_deg.prefix() + key).Set(row, a.yaw / n);
      f.share.At(f.share.prefix() + key).Set(row, double(a.within) / n);
    }
  }

  ExperimentSpec spec_;
  P05Params p_;
  std::vector<odometry::PlannedSequence> planned_;
  std::vector<std::string> ids_;
};

}  // namespace

Result<std::unique_ptr<PlannedExperiment>> PlanP05Manhattan(const ExperimentSpec& spec, const FamilyContext&) {
  p05fam::P05Params params;
  PB_RETURN_IF_ERROR(p05fam::ReadP05Params(spec, &params));
  return std::unique_ptr<PlannedExperiment>(new P05Manhattan(spec, std::move(params)));
}

}  // namespace perceptbench::experiments
