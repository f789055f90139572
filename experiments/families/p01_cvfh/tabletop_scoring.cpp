// Recognition of one "p01_tabletop_recognition" scene: the paper's segmentation (Sec. IV-B), every
// cluster matched to its ground-truth object by the mask, every scored object recognised by every
// method and judged (model right; visual: VSD and MSSD <= visual_mssd_fraction x diameter; strict:
// MSSD <= correct_mssd_fraction x diameter; top-N; under the scoring symmetries, tabletop_family.h), and
// the hidden 0-order affordances of a strict-correct recognition (Sec. IV-C).
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>

#include "datasets/core/rng.h"
#include "experiments/families/kit/trial_rows.h"
#include "experiments/families/p01_cvfh/tabletop_family.h"
#include "renderers/views/organized_cloud.h"
#include "reports/text_format.h"

namespace perceptbench::experiments::p01 {
namespace {

using reports::ResultRow;
using Cloud = pcl::PointCloud<pcl::PointXYZRGB>;
using Clock = std::chrono::steady_clock;

/// The segmentation of the accepted draw and its clusters matched to the objects by the (noisy) mask.
struct Segmented {
  std::shared_ptr<Cloud> cloud;  // organized, row-major like the mask
  TabletopSegmentation seg;
  // Points of each object (by instance id) available to the clustering: finite, between min_height_m
  // and max_height_m above the fitted plane (what SegmentTabletop clusters). Fewer than
  // min_cluster_points: the object cannot come out as a cluster ("not segmentable").
  std::vector<int> above_plane;
  std::vector<int> cluster_of;    // per instance id: the cluster whose majority it is (largest share), -1
  std::vector<int> cluster_hits;  // per instance id: its points in that cluster
};

void CountAbovePlane(const RenderedView& view, const TabletopSegmentationParams& params, int n_obj, Segmented* s) {
  s->above_plane.assign(n_obj + 2, 0);
  for (size_t i = 0; i < s->cloud->size(); ++i) {
    const uint16_t id = view.mask.data[i];
    if (id < 1 || id > n_obj) continue;
    const auto& pt = (*s->cloud)[i];
    if (!std::isfinite(pt.z)) continue;
    const double h = s->seg.normal.dot(Eigen::Vector3d(pt.x, pt.y, pt.z)) + s->seg.d;
    if (h > params.min_height_m && h <= params.max_height_m) ++s->above_plane[id];
  }
}

/// Cluster -> ground-truth instance by the mask: the majority instance of its points.
void MatchClusters(const RenderedView& view, int n_obj, Segmented* s) {
  s->cluster_of.assign(n_obj + 1, -1);
  s->cluster_hits.assign(n_obj + 1, 0);
  for (size_t c = 0; c < s->seg.clusters.size(); ++c) {
    std::map<int, int> counts;
    for (int i : s->seg.clusters[c]) {
      ++counts[view.mask.data[static_cast<size_t>(i)]];  // organized cloud index = row-major pixel
    }
    int best = 0, best_count = 0;
    for (const auto& [id, count] : counts) {
      if (count > best_count) {
        best = id;
        best_count = count;
      }
    }
    if (best >= 1 && best <= n_obj && best_count > s->cluster_hits[best]) {
      s->cluster_hits[best] = best_count;
      s->cluster_of[best] = static_cast<int>(c);
    }
  }
}

/// The sample handed to the methods: cluster `c`'s points with the camera and the table height.
Sample ClusterSample(const TrialPlan& trial, const TrialInputs& in, const SceneDraw& draw, const Segmented& s,
                     int c) {
  auto part = std::make_shared<Cloud>();
  part->reserve(s.seg.clusters[c].size());
  for (int i : s.seg.clusters[c]) part->push_back((*s.cloud)[i]);
  part->width = part->size();
  part->height = 1;
  part->is_dense = true;
  Sample sample;
  char sid[160];
  std::snprintf(sid, sizeof(sid), "%s/cluster=%d", trial.id.c_str(), c);
  sample.id = sid;
  sample.cloud = part;
  sample.intrinsics = draw.view.intrinsics;
  sample.T_world_sensor = draw.scene.T_world_cams[0];
  sample.ground_z_m = draw.params.table_height_m;
  sample.seed = StreamSeed(in.seed, sample.id, "method");
  return sample;
}

/// One scored object's ground truth.
struct ObjectTruth {
  int k;  // index in the scene's objects
  const ObjectInstance* instance;
  const PreparedModel* model;
  Pose T_cam_obj;                          // true pose, camera frame
  aff::AffordanceRetrieval affordances;    // true stable pose and affordances (true table normal)
};

/// A row of object `t` with the scene, view and segmentation columns every method's row shares.
ResultRow StartObjectRow(const kit::TrialRows& rows, const std::string& method, const TrialPlan& trial,
                         const TrialInputs& in, const SceneDraw& draw, const Segmented& s, const ObjectTruth& t) {
  const TabletopRows& f = Rows();
  const TabletopParams& p = *in.params;
  ResultRow row = rows.Start(method);
  const int id = t.instance->instance_id;
  if (trial.bin >= 0) {
    f.bin.Set(&row, trial.bin);
    f.visible_fraction_mid.Set(&row, 0.5 * (p.visible_bins[trial.bin].first + p.visible_bins[trial.bin].second));
  }
  if (t.model->has_affordances) {
    f.true_pose.Set(&row, t.affordances.pose_class.empty() ? "(none)" : t.affordances.pose_class);
  }
  f.scene_objects.Set(&row, static_cast<double>(draw.scene.objects.size()));
  f.visible_px.Set(&row, draw.visible_px[t.k]);
  f.in_frame_fraction.Set(&row, draw.in_frame[t.k]);
  f.in_view.Set(&row, draw.in_view[t.k] ? 1.0 : 0.0);
  f.scene_draws.Set(&row, draw.draws);
  row.message = draw.composition_note;  // empty unless the scene holds fewer objects than drawn
  f.points_above_plane.Set(&row, s.above_plane[id]);
  f.segmentable.Set(&row, s.above_plane[id] >= p.segmentation.min_cluster_points ? 1.0 : 0.0);
  f.segmented.Set(&row, s.cluster_of[id] >= 0 ? 1.0 : 0.0);
  f.clusters_in_scene.Set(&row, static_cast<double>(s.seg.clusters.size()));
  f.scene_compose.Set(&row, draw.scene_ms);
  f.scene_render.Set(&row, draw.render_ms);
  f.segmentation_plane.Set(&row, s.seg.plane_ms);
  f.segmentation_cluster.Set(&row, s.seg.cluster_ms);
  return row;
}

/// A recognition that does not count: nothing correct, `predicted` says why.
void SetNotRecognised(const std::string& predicted, ResultRow* row) {
  const TabletopRows& f = Rows();
  f.correct.Set(row, 0.0);
  f.model_correct.Set(row, 0.0);
  f.visual_correct.Set(row, 0.0);
  f.topn_correct.Set(row, 0.0);
  f.predicted.Set(row, predicted);
}

/// MSSD of hypothesis pose `T` over the model's diameter (closed form for a spherical model).
double MssdFraction(const Pose& T, const ObjectTruth& t) { return MssdOverDiameter(*t.model, T, t.T_cam_obj); }

/// Sec. IV-C: the hidden 0-order affordances from the estimated pose and the segmentation's plane
/// normal, against the truth (true pose + true table normal).
void RecordAffordances(const Hypothesis& best, const ObjectTruth& t, const Eigen::Vector3d& up_est,
                       double tolerance_deg, ResultRow* row) {
  const TabletopRows& f = Rows();
  const aff::AffordanceModel& am = t.model->affordances;
  const aff::AffordanceRetrieval& truth = t.affordances;
  const aff::AffordanceRetrieval est = aff::RetrieveAffordances(am, best.T_cam_obj.rotation(), up_est, tolerance_deg);
  f.predicted_pose.Set(row, est.pose_class.empty() ? "(none)" : est.pose_class);
  f.usable.Set(row, aff::JoinNames(est.usable));
  f.hidden.Set(row, aff::JoinNames(est.hidden));
  std::string hint;
  for (const auto& h : est.hints) {
    hint += (hint.empty() ? "" : "; ") + h.affordance + " -> " + h.target_pose_class + " (" +
            reports::FormatFixedC(h.rotation_deg, 0) + " deg)";
  }
  f.hint.Set(row, hint);
  f.stable_pose_correct.Set(row, est.stable_plane == truth.stable_plane ? 1.0 : 0.0);
  f.affordances_correct.Set(row, (est.usable == truth.usable && est.hidden == truth.hidden) ? 1.0 : 0.0);
  for (const auto& a : am.affordances) {
    const bool u_est = std::binary_search(est.usable.begin(), est.usable.end(), a);
    const bool u_true = std::binary_search(truth.usable.begin(), truth.usable.end(), a);
    f.AffCorrect(a).Set(row, u_est == u_true ? 1.0 : 0.0);
    const bool pose_dependent = std::binary_search(am.pose_dependent.begin(), am.pose_dependent.end(), a);
    if (pose_dependent) f.AffHiddenTrue(a).Set(row, u_true ? 0.0 : 1.0);
  }
}

/// The method's ICP runs over all its hypotheses (attributes of p01_recognizer.h), when it reports them.
void RecordIcpRuns(const RecognitionResult& result, ResultRow* row) {
  const TabletopRows& f = Rows();
  double runs = 0, converged = 0, iterations = 0;
  bool any = false;
  for (const auto& h : result.hypotheses) {
    const auto r = h.attributes.find("icp_runs");
    const auto c = h.attributes.find("icp_runs_converged");
    const auto i = h.attributes.find("icp_runs_iterations");
    if (r == h.attributes.end() || c == h.attributes.end() || i == h.attributes.end()) continue;
    any = true;
    runs += std::stod(r->second);
    converged += std::stod(c->second);
    iterations += std::stod(i->second);
  }
  if (!any) return;
  f.icp_runs.Set(row, runs);
  f.icp_runs_converged.Set(row, converged);
  f.icp_runs_iterations.Set(row, iterations);
}

/// Judges the method's hypotheses for object `t` (best first) into `row`: strict, visual (VSD on the
/// draw's depth, rendered through `context`) and top-N (TabletopParams).
Status ScoreHypotheses(const RecognitionResult& result, const ObjectTruth& t, const TrialInputs& in,
                       const Segmented& s, const SceneDraw& draw, WorkerContext& context, ResultRow* row) {
  const TabletopRows& f = Rows();
  const TabletopParams& p = *in.params;
  const Hypothesis& best = result.hypotheses.front();
  const bool model_ok = best.model_id == t.instance->model_id;
  f.predicted.Set(row, best.model_id);
  f.model_correct.Set(row, model_ok ? 1.0 : 0.0);
  f.hypotheses.Set(row, static_cast<double>(result.hypotheses.size()));
  RecordIcpRuns(result, row);
  bool correct = false, visual = false;
  if (model_ok) {
    const double frac = MssdFraction(best.T_cam_obj, t);
    correct = frac <= p.correct_mssd_fraction;
    f.mssd_over_diameter.Set(row, frac);
    PB_ASSIGN_OR_RETURN(const double vsd, VsdError(*t.model, best.T_cam_obj, t.T_cam_obj, draw, p, context));
    f.vsd.Set(row, vsd);
    visual = vsd < p.vsd_threshold && frac <= p.visual_mssd_fraction;
    // Rotation error up to the scoring symmetries: the smallest over the symmetry transforms.
    double re = t.model->spherical ? 0.0 : 180.0;
    for (const auto& S : t.model->syms) {
      re = std::min(re, evaluators::RotationErrorDeg(best.T_cam_obj.rotation(), (t.T_cam_obj * S).rotation()));
    }
    f.rot_err_deg.Set(row, re);
    f.trans_err_mm.Set(row, 1000.0 * evaluators::TranslationError(best.T_cam_obj, t.T_cam_obj));
  }
  bool topn = false;
  for (const auto& h : result.hypotheses) {
    if (h.model_id == t.instance->model_id && MssdFraction(h.T_cam_obj, t) <= p.correct_mssd_fraction) {
      topn = true;
      break;
    }
  }
  f.correct.Set(row, correct ? 1.0 : 0.0);
  f.visual_correct.Set(row, visual ? 1.0 : 0.0);
  f.topn_correct.Set(row, topn ? 1.0 : 0.0);
  if (correct && t.model->has_affordances) RecordAffordances(best, t, s.seg.normal, p.stable_pose_tolerance_deg, row);
  return Status::Ok();
}

/// Method `m` on object `t`'s cluster (`sample`, none when the object was not segmented); the estimate
/// goes into `drawn` for the trial's picture.
Result<ResultRow> RecognizeObject(size_t m, const ObjectTruth& t, const Sample* sample, const TrialInputs& in,
                                  const Segmented& s, const SceneDraw& draw, WorkerContext& context, ResultRow row,
                                  DrawnEstimate* drawn) {
  const TabletopRows& f = Rows();
  drawn->k = t.k;
  if (sample == nullptr) {
    SetNotRecognised("(not segmented)", &row);
    return row;
  }
  f.cluster_points.Set(&row, static_cast<double>(sample->cloud->size()));
  f.cluster_purity.Set(&row, static_cast<double>(s.cluster_hits[t.instance->instance_id]) / sample->cloud->size());
  const auto t0 = Clock::now();
  const RecognitionResult result = (*in.methods)[m]->Recognize(*sample);
  f.recognize.Set(&row, std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  for (const auto& stage : result.times.stages) f.stage.At("stage." + stage.stage).Set(&row, stage.ms);
  if (!result.status.ok() || result.hypotheses.empty()) {
    // A method that finds nothing: a recognition failure (an ok row).
    row.message += (row.message.empty() ? "" : "; ") + (result.status.ok() ? "no hypothesis" : result.status.message());
    SetNotRecognised("(none)", &row);
    return row;
  }
  PB_RETURN_IF_ERROR(ScoreHypotheses(result, t, in, s, draw, context, &row));
  drawn->has_estimate = true;
  drawn->model_id = result.hypotheses.front().model_id;
  drawn->T_cam_obj = result.hypotheses.front().T_cam_obj;
  drawn->correct = f.correct.Get(row) == 1.0;
  return row;
}

/// Each method's picture of the trial into its rows' `picture` column (out[i] of method i % methods).
/// Outside a run (no trial in flight) there is no picture; another failure is noted in the rows.
void AddPictures(const std::vector<std::vector<DrawnEstimate>>& drawn, const SceneDraw& draw, const TrialInputs& in,
                 WorkerContext& context, std::vector<ResultRow>* out) {
  const size_t n_methods = in.params->methods.size();
  for (size_t m = 0; m < n_methods; ++m) {
    auto path = WriteRecognitionPicture(in.params->methods[m].label, drawn[m], draw, in, context);
    if (!path.ok() && path.status().code() == StatusCode::kUnavailable) continue;
    for (size_t i = m; i < out->size(); i += n_methods) {
      ResultRow& row = (*out)[i];
      if (path.ok()) {
        Rows().picture.Set(&row, *path);
      } else {
        row.message += (row.message.empty() ? "" : "; ") + ("picture: " + path.status().message());
      }
    }
  }
}

}  // namespace

Result<std::vector<ResultRow>> RecognizeScene(const TrialPlan& trial, const TrialInputs& in, const SceneDraw& draw,
                                              WorkerContext& context) {
  const TabletopRows& f = Rows();
  const TabletopParams& p = *in.params;
  Segmented s;
  s.cloud = std::make_shared<Cloud>();
  ToOrganizedCloud(draw.view, s.cloud.get());
  PB_ASSIGN_OR_RETURN(s.seg, SegmentTabletop(*s.cloud, p.segmentation));
  const int n_obj = static_cast<int>(draw.scene.objects.size());
  CountAbovePlane(draw.view, p.segmentation, n_obj, &s);
  MatchClusters(draw.view, n_obj, &s);
  const Pose T_world_cam = draw.scene.T_world_cams[0];
  const Eigen::Vector3d up_true = T_world_cam.rotation().transpose() * Eigen::Vector3d::UnitZ();
  std::vector<ResultRow> out;
  std::vector<std::vector<DrawnEstimate>> drawn(p.methods.size());
  // The occlusion sweep scores only its target (object 0); other modes score every object.
  const int n_scored = trial.bin >= 0 ? 1 : n_obj;
  for (int k = 0; k < n_scored; ++k) {
    const ObjectInstance& inst = draw.scene.objects[k];
    ObjectTruth t{k, &inst, &FindModel(*in.models, inst.model_id), T_world_cam.inverse() * inst.T_world_obj, {}};
    if (t.model->has_affordances) {
      t.affordances = aff::RetrieveAffordances(t.model->affordances, t.T_cam_obj.rotation(), up_true,
                                               p.stable_pose_tolerance_deg);
    }
    const int c = s.cluster_of[inst.instance_id];
    std::optional<Sample> sample;
    if (c >= 0) sample = ClusterSample(trial, in, draw, s, c);
    char tid[160];
    std::snprintf(tid, sizeof(tid), "%s/object=%d", trial.id.c_str(), k + 1);
    kit::TrialRows rows(tid, {{f.model.key(), inst.model_id},
                              {f.category.key(), t.model->model.category},
                              {f.role.key(), k == 0 ? "target" : "other"},
                              {f.scene.key(), trial.id}});
    for (size_t m = 0; m < p.methods.size(); ++m) {
      ResultRow row = StartObjectRow(rows, p.methods[m].label, trial, in, draw, s, t);
      drawn[m].emplace_back();
      PB_ASSIGN_OR_RETURN(ResultRow scored, RecognizeObject(m, t, sample ? &*sample : nullptr, in, s, draw, context,
                                                            std::move(row), &drawn[m].back()));
      out.push_back(std::move(scored));
    }
  }
  AddPictures(drawn, draw, in, context, &out);
  return out;
}

}  // namespace perceptbench::experiments::p01
