#include "experiments/families/p05_manhattan/p05_normals.h"

#include <chrono>
#include <cmath>

#include "experiments/families/kit/trial_rows.h"
#include "experiments/families/p05_manhattan/p05_normals_family.h"
#include "methods/p05_manhattan/manhattan_msac.h"
#include "methods/p05_manhattan/normal_baselines.h"

namespace perceptbench::experiments {
namespace {

using p05fam::NormalsRows;
using p05fam::P05NormalsParams;
using reports::ResultRow;
using Clock = std::chrono::steady_clock;

/// Label counts of one pixel class (pixels with a true normal).
struct LabelCounts {
  int64_t true_positive = 0, predicted = 0, truth = 0;
};

/// One method's sums over a trial's frames.
struct MethodSums {
  int64_t frames = 0, depth_pixels = 0, estimated_pixels = 0;
  std::vector<NormalErrorSums> by_class = std::vector<NormalErrorSums>(4);
  std::vector<LabelCounts> labels_by_class = std::vector<LabelCounts>(4);
  double normals_ms = 0.0;
};

/// The frame's true normals as an OrientedGrid (points from the depth, for LabelPixels' validity).
OrientedGrid TruthGrid(const FrameTruth& frame, const OrientedGrid& estimate) {
  OrientedGrid g;
  g.width = estimate.width;
  g.height = estimate.height;
  g.points = estimate.points;
  g.normals.resize(g.size());
  for (size_t i = 0; i < g.size(); ++i) {
    g.normals[i] = Eigen::Vector3f(frame.normals.data[3 * i], frame.normals.data[3 * i + 1], frame.normals.data[3 * i + 2]);
    if (!g.points[i].allFinite() || g.normals[i].squaredNorm() < 0.25f) g.normals[i].setConstant(NAN);
  }
  return g;
}

Result<OrientedGrid> Estimate(const p05fam::NormalMethodSpec& m, const SequenceFrame& frame) {
  switch (m.kind) {
    case p05fam::NormalKind::kIntegral:
      return p05::EstimateIntegralNormals(frame.depth, frame.intrinsics, m.integral, nullptr);
    case p05fam::NormalKind::kKdTree:
      return p05::EstimateKdTreeNormals(frame.depth, frame.intrinsics, m.radius_m, nullptr);
    case p05fam::NormalKind::kFals:
      return p05::EstimateFalsNormals(frame.depth, frame.intrinsics, m.window_px, nullptr);
  }
  return InternalError("p05 normals: unknown method kind");
}

class P05Normals final : public PlannedExperiment {
 public:
  P05Normals(const ExperimentSpec& spec, P05NormalsParams params) : spec_(spec), p_(std::move(params)),
        tours_(p_.sequences, spec_.seed, p_.sensor.frame_step) {}

  const std::vector<std::string>& TrialIds() const override { return tours_.ids; }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    const std::string trial_id = context.TrialId(tours_.ids[index]);
    kit::TrialRows rows(tours_.ids[index], {{NormalsRows().group.key(), p_.sequences[index].name}});
    std::vector<std::string> labels;
    for (const auto& m : p_.methods) labels.push_back(m.name);
    auto source = odometry::RenderPlannedSequence(p_.sequences[index], tours_.planned[index],
                                                  p_.sensor.RenderParams(/*truth_images=*/true), spec_.seed, trial_id,
                                                  context);
    if (!source.ok()) return rows.FailAll(labels, source.status());
    std::vector<MethodSums> sums(p_.methods.size());
    for (size_t j = 0; j < (*source)->size(); ++j) {
      if (Status s = context.stop().Check("p05 normals"); !s.ok()) return rows.FailAll(labels, s);
      auto frame = (*source)->Frame(j);
      if (!frame.ok()) return rows.FailAll(labels, frame.status());
      auto truth = (*source)->Truth(j);
      if (!truth.ok()) return rows.FailAll(labels, truth.status());
      const Eigen::Matrix3d R_gt = tours_.planned[index].T_world_camera[j].rotation.toRotationMatrix().transpose();
      if (Status s = ScoreFrame(*frame, *truth, R_gt, &sums); !s.ok()) return rows.FailAll(labels, s);
    }
    for (size_t k = 0; k < p_.methods.size(); ++k) {
      ResultRow row = rows.Start(labels[k]);
      SetRow(sums[k], &row);
      rows.Add(std::move(row));
    }
    return rows.Take();
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    return p05fam::AggregateP05NormalsRows(rows, p_, report);
  }
  const kit::RowSchema* RowFields() const override { return &NormalsRows().schema; }
  std::optional<std::vector<std::string>> MetricNames() const override { return p05fam::P05NormalsMetricNames(p_); }

 private:
  /// Every method on one frame, against the frame's true normals and room frame R_gt (R_cam_world).
  Status ScoreFrame(const SequenceFrame& frame, const FrameTruth& frame_truth, const Eigen::Matrix3d& R_gt,
                    std::vector<MethodSums>* sums) const {
    std::vector<NormalPixelClass> classes;
    OrientedGrid truth;
    std::vector<ManhattanLabel> true_labels;
    for (size_t k = 0; k < p_.methods.size(); ++k) {
      const auto t0 = Clock::now();
      PB_ASSIGN_OR_RETURN(OrientedGrid grid, Estimate(p_.methods[k], frame));
      const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
      if (classes.empty()) {
        truth = TruthGrid(frame_truth, grid);
        classes = ClassifyNormalPixels(truth.normals, truth.width, truth.height, p_.classes);
        true_labels = p05::LabelPixels(truth, R_gt, p_.label_deg);
      }
      MethodSums& s = (*sums)[k];
      ++s.frames;
      s.normals_ms += ms;
      const auto scores = ScoreNormals(grid.normals, truth.normals, classes, p_.within_deg);
      for (size_t c = 0; c < scores.size(); ++c) s.by_class[c].Add(scores[c]);
      const std::vector<ManhattanLabel> labels = p05::LabelPixels(grid, R_gt, p_.label_deg);
      for (size_t i = 0; i < grid.size(); ++i) {
        if (!grid.points[i].allFinite()) continue;
        ++s.depth_pixels;
        s.estimated_pixels += grid.normals[i].allFinite() ? 1 : 0;
        if (classes[i] == NormalPixelClass::kNoTruth) continue;
        LabelCounts& c = s.labels_by_class[size_t(classes[i])];
        const bool predicted = labels[i] != ManhattanLabel::kNone;
        const bool labelled = true_labels[i] != ManhattanLabel::kNone;
        c.predicted += predicted ? 1 : 0;
        c.truth += labelled ? 1 : 0;
        c.true_positive += predicted && labels[i] == true_labels[i] ? 1 : 0;
      }
    }
    return Status::Ok();
  }

  void SetRow(const MethodSums& s, ResultRow* row) const {
    const auto& f = NormalsRows();
    f.frames.Set(row, double(s.frames));
    f.depth_pixels.Set(row, double(s.depth_pixels));
    f.estimated_pixels.Set(row, double(s.estimated_pixels));
    for (const auto& [c, name] : p05fam::ScoredClasses()) {
      const NormalErrorSums& e = s.by_class[size_t(c)];
      f.pixels.At(f.pixels.prefix() + name).Set(row, double(e.pixels));
      f.estimated.At(f.estimated.prefix() + name).Set(row, double(e.estimated));
      f.within.At(f.within.prefix() + name).Set(row, double(e.within));
      f.error_sum_deg.At(f.error_sum_deg.prefix() + name).Set(row, e.error_deg);
      const LabelCounts& l = s.labels_by_class[size_t(c)];
      f.label_true_positive.At(f.label_true_positive.prefix() + name).Set(row, double(l.true_positive));
      f.label_predicted.At(f.label_predicted.prefix() + name).Set(row, double(l.predicted));
      f.label_truth.At(f.label_truth.prefix() + name).Set(row, double(l.truth));
    }
    if (s.frames > 0) f.normals_ms_per_frame.Set(row, s.normals_ms / double(s.frames));
  }

  ExperimentSpec spec_;
  P05NormalsParams p_;
  p05fam::ProcessedTours tours_;
};

}  // namespace

Result<std::unique_ptr<PlannedExperiment>> PlanP05Normals(const ExperimentSpec& spec, const FamilyContext&) {
  p05fam::P05NormalsParams params;
  PB_RETURN_IF_ERROR(p05fam::ReadP05NormalsParams(spec, &params));
  return std::unique_ptr<PlannedExperiment>(new P05Normals(spec, std::move(params)));
}

}  // namespace perceptbench::experiments
