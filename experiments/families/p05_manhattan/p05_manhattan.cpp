#include "experiments/families/p05_manhattan/p05_manhattan.h"

#include <chrono>
#include <cmath>

#include "datasets/core/rng.h"
#include "datasets/worlds/dominant_frame.h"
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
    int64_t within = 0, found = 0, locked = 0;
  };
  std::vector<AtBudget> at;
};

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

/// The clutter of one processed frame: its box (none at box_share 0 or when none fitted) and the yaw
/// of the box's frame off the room's, degrees; at box_share 0 the yaw is drawn as a box's would be,
/// so the lock share there is the control (estimates nearer a frame that nothing in the view holds).
struct FrameClutter {
  std::optional<worlds::OffAxisBox> box;
  double yaw_off_deg = 0.0;
};

class P05Manhattan final : public PlannedExperiment {
 public:
  P05Manhattan(const ExperimentSpec& spec, P05Params params) : spec_(spec), p_(std::move(params)),
        tours_(p_.sequences, spec_.seed, p_.sensor.frame_step) {}

  const std::vector<std::string>& TrialIds() const override { return tours_.ids; }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    const std::string trial_id = context.TrialId(tours_.ids[index]);
    kit::TrialRows rows(tours_.ids[index], {{Rows().group.key(), p_.sequences[index].name}});
    std::vector<std::string> labels;
    for (p05::Scorer s : p_.scorers) labels.push_back(p05fam::ScorerName(s));
    auto clutter = PlanClutter(index, trial_id);
    if (!clutter.ok()) return rows.FailAll(labels, clutter.status());
    auto source = MakeSource(index, trial_id, *clutter, context);
    if (!source.ok()) return rows.FailAll(labels, source.status());
    std::vector<ScorerSums> sums(p_.scorers.size());
    for (auto& s : sums) s.at.resize(p_.budgets.size());
    Counts counts;
    if (Status s = RunFrames(index, trial_id, *clutter, **source, context, &sums, &counts); !s.ok()) {
      return rows.FailAll(labels, s);
    }
    for (size_t k = 0; k < p_.scorers.size(); ++k) {
      ResultRow row = rows.Start(labels[k]);
      SetRow(index, sums[k], counts, &row);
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
    int64_t frames = 0, failed = 0, samples = 0, box_frames = 0, unplaced = 0, no_wall = 0;
    double valid_pixels = 0, normals_ms = 0, sampling_ms = 0;
    double box_pixel_share = 0, box_normal_share = 0, box_side_m = 0;  // sums over box frames
  };

  /// Per processed frame its clutter (empty without a `clutter:` block), each box from the stream
  /// StreamSeed(seed, trial id, "clutter_box/<frame>").
  Result<std::vector<FrameClutter>> PlanClutter(size_t index, const std::string& trial_id) const {
    std::vector<FrameClutter> out;
    if (!p_.clutter.enabled) return out;
    const CameraIntrinsics k = p_.sensor.Intrinsics();
    const worlds::OffAxisBoxParams& bp = p_.clutter.box;
    for (size_t j = 0; j < tours_.planned[index].T_world_camera.size(); ++j) {
      const uint64_t seed = StreamSeed(spec_.seed, trial_id, "clutter_box/" + std::to_string(j));
      FrameClutter c;
      if (p_.clutter.box_share > 0) {
        PB_ASSIGN_OR_RETURN(c.box, worlds::PlaceOffAxisBox(*tours_.planned[index].building, p_.sequences[index].floor,
                                                           tours_.planned[index].T_world_camera[j].pose(), k,
                                                           p_.clutter.box_share, bp, seed));
        if (c.box) c.yaw_off_deg = c.box->yaw_off_deg;
      } else {
        Rng rng(seed);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        const double off = bp.yaw_off_min_deg + unit(rng) * (bp.yaw_off_max_deg - bp.yaw_off_min_deg);
        c.yaw_off_deg = unit(rng) < 0.5 ? -off : off;
      }
      out.push_back(std::move(c));
    }
    return out;
  }

  Result<std::unique_ptr<RenderedSequence>> MakeSource(size_t index, const std::string& trial_id,
                                                       const std::vector<FrameClutter>& clutter,
                                                       WorkerContext& context) const {
    // With clutter the truth mask tells which pixels show the box; in a quasi-Manhattan building the
    // exact normals give each frame's dominant frame.
    const RenderedSequenceParams params =
        p_.sensor.RenderParams(/*truth_images=*/p_.clutter.enabled || IsQuasi(index));
    std::vector<std::vector<FrameObject>> objects;
    for (const FrameClutter& c : clutter) {
      objects.emplace_back();
      if (c.box) objects.back().push_back({std::make_shared<Mesh>(worlds::OffAxisBoxMesh(*c.box)), c.box->T_world_box});
    }
    return odometry::RenderPlannedSequence(p_.sequences[index], tours_.planned[index], params, spec_.seed, trial_id, context,
                                           std::move(objects));
  }

  /// A building whose cross walls are not square to its corridor walls.
  bool IsQuasi(size_t index) const { return !tours_.planned[index].building->params.IsManhattan(); }

  /// Columns of R_cam_world: the axes of the frame the estimate is scored against, in the camera. In a
  /// Manhattan building the world axes (its wall and floor normals); in a quasi-Manhattan one the
  /// view's dominant frame (datasets/worlds/dominant_frame.h: the floor and the wall direction with
  /// most pixels of the exact normals, within the scorers' threshold T), nullopt when no wall is in view.
  Result<std::optional<Eigen::Matrix3d>> TrueFrame(size_t index, size_t j, RenderedSequence& source) const {
    const Eigen::Matrix3d R_world_cam = tours_.planned[index].T_world_camera[j].rotation.toRotationMatrix();
    if (!IsQuasi(index)) return std::optional<Eigen::Matrix3d>(R_world_cam.transpose());
    PB_ASSIGN_OR_RETURN(const FrameTruth truth, source.Truth(j));
    const worlds::ViewDominantFrame f = worlds::DominantFrameOfView(*tours_.planned[index].building, R_world_cam,
                                                                    truth.normals, p_.scoring.threshold_deg);
    if (f.direction < 0) return std::optional<Eigen::Matrix3d>();
    return std::optional<Eigen::Matrix3d>(R_world_cam.transpose() * f.R_world_frame);
  }

  /// The box's share of the image and of the scored normals (mask ids >= 2: frame objects).
  static void AddBoxShares(const FrameTruth& truth, const p05::ScoringSet& set, const worlds::OffAxisBox& box,
                           Counts* counts) {
    const auto& mask = truth.mask.data;
    int64_t on_box = 0, set_on_box = 0;
    for (size_t i = 0; i < mask.size(); ++i) on_box += mask[i] >= 2 ? 1 : 0;
    for (uint32_t pixel : set.pixel) set_on_box += mask[pixel] >= 2 ? 1 : 0;
    ++counts->box_frames;
    counts->box_pixel_share += mask.empty() ? 0.0 : double(on_box) / double(mask.size());
    counts->box_normal_share += double(set_on_box) / double(set.size());
    counts->box_side_m += box.side_m;
  }

  /// Every processed frame: normals, then `seeds` sample sequences scored by every scorer. A frame
  /// with fewer than min_valid_pixels normals counts as failed and is skipped, a quasi-Manhattan frame
  /// with no wall in view (no dominant frame) as no_wall and is skipped.
  Status RunFrames(size_t index, const std::string& trial_id, const std::vector<FrameClutter>& clutter,
                   RenderedSequence& source, WorkerContext& context, std::vector<ScorerSums>* sums,
                   Counts* counts) const {
    for (size_t j = 0; j < source.size(); ++j) {
      PB_RETURN_IF_ERROR(context.stop().Check("p05 frames"));
      const FrameClutter* c = clutter.empty() ? nullptr : &clutter[j];
      if (c != nullptr && p_.clutter.box_share > 0 && !c->box) {
        ++counts->unplaced;
        continue;
      }
      PB_ASSIGN_OR_RETURN(SequenceFrame frame, source.Frame(j));
      PB_ASSIGN_OR_RETURN(const std::optional<Eigen::Matrix3d> true_frame, TrueFrame(index, j, source));
      if (!true_frame) {
        ++counts->no_wall;
        continue;
      }
      const Eigen::Matrix3d& R_gt = *true_frame;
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
      if (c != nullptr && c->box) {
        PB_ASSIGN_OR_RETURN(const FrameTruth truth, source.Truth(j));
        AddBoxShares(truth, set, *c->box, counts);
      }
      // The box's axes in the camera: the room's turned by its yaw about world z.
      std::optional<Eigen::Matrix3d> R_box;
      if (c != nullptr) R_box = R_gt * Eigen::AngleAxisd(c->yaw_off_deg * kDegToRad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      const auto t1 = Clock::now();
      for (int s = 0; s < p_.seeds; ++s) {
        const uint64_t seed = StreamSeed(spec_.seed, trial_id, "msac/" + std::to_string(j) + "/" + std::to_string(s));
        const auto best = p05::BestAtBudgets(set, p_.budgets, p_.scorers, p_.scoring, p_.min_n2_norm_m, seed);
        Accumulate(best, R_gt, R_box, sums);
        ++counts->samples;
      }
      counts->sampling_ms += MsSince(t1);
    }
    return Status::Ok();
  }

  /// `R_box` (clutter only): the box's frame; an estimate nearer it than the room's is locked on it.
  void Accumulate(const std::vector<std::vector<p05::BudgetBest>>& best, const Eigen::Matrix3d& R_gt,
                  const std::optional<Eigen::Matrix3d>& R_box, std::vector<ScorerSums>* sums) const {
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
        if (R_box) a.locked += ManhattanFrameError(*R_box, best[k][b].axes).angle_deg < e.angle_deg ? 1 : 0;
      }
    }
  }

  void SetRow(size_t index, const ScorerSums& sums, const Counts& counts, ResultRow* row) const {
    const auto& f = Rows();
    f.frames.Set(row, double(counts.frames));
    f.failed_frames.Set(row, double(counts.failed));
    f.samples.Set(row, double(counts.samples));
    if (IsQuasi(index)) f.no_wall_frames.Set(row, double(counts.no_wall));
    if (p_.clutter.enabled) SetClutterColumns(counts, row);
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
      if (!p_.clutter.enabled) continue;
      f.locked_box.At(f.locked_box.prefix() + key).Set(row, double(a.locked) / n);
      f.locked_box_count.At(f.locked_box_count.prefix() + key).Set(row, double(a.locked));
    }
  }

  static void SetClutterColumns(const Counts& counts, ResultRow* row) {
    const auto& f = Rows();
    f.box_frames.Set(row, double(counts.box_frames));
    f.unplaced_frames.Set(row, double(counts.unplaced));
    if (counts.box_frames == 0) return;
    const double n = double(counts.box_frames);
    f.box_pixel_share.Set(row, counts.box_pixel_share / n);
    f.box_normal_share.Set(row, counts.box_normal_share / n);
    f.box_side_m.Set(row, counts.box_side_m / n);
  }

  ExperimentSpec spec_;
  P05Params p_;
  p05fam::ProcessedTours tours_;
};

}  // namespace

Result<std::unique_ptr<PlannedExperiment>> PlanP05Manhattan(const ExperimentSpec& spec, const FamilyContext&) {
  p05fam::P05Params params;
  PB_RETURN_IF_ERROR(p05fam::ReadP05Params(spec, &params));
  return std::unique_ptr<PlannedExperiment>(new P05Manhattan(spec, std::move(params)));
}

}  // namespace perceptbench::experiments
