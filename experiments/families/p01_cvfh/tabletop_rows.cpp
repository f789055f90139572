// The row schema of the "p01_tabletop_recognition" family: one row per (scored object, method).
#include "experiments/families/p01_cvfh/tabletop_family.h"

namespace perceptbench::experiments::p01 {

TabletopRows::TabletopRows()
    : model(schema.Label("model", "model id of the object")),
      category(schema.Label("category", "category of the object's model")),
      role(schema.Label("role", "target (object 0, the occluded one) or other")),
      scene(schema.Label("scene", "trial id of the object's scene")),
      true_pose(schema.Label("true_pose", "pose class of the true stable pose, (none) off every stable plane")),
      predicted(schema.Label("predicted", "model id of the best hypothesis, (none) or (not segmented)")),
      predicted_pose(schema.Label("predicted_pose", "pose class retrieved from the estimated pose (correct only)")),
      usable(schema.Label("usable", "affordances usable in the estimated pose, comma-joined")),
      hidden(schema.Label("hidden", "pose-dependent affordances hidden in the estimated pose, comma-joined")),
      hint(schema.Label("hint", "Sec. IV-D: hidden affordance -> stable pose that makes it usable (rotation)")),
      picture(schema.Artifact("picture", "PNG of the scene with the method's estimates drawn over it (per trial)")),
      bin(schema.Value("bin", "", "occlusion-sweep bin index of the scene")),
      visible_fraction_mid(schema.Value("visible_fraction_mid", "fraction", "middle of the scene's visibility bin")),
      scene_objects(schema.Value("scene_objects", "objects", "objects in the scene")),
      visible_px(schema.Value("visible_px", "px", "rendered (noisy) mask pixels of the object")),
      in_frame_fraction(schema.Value("in_frame_fraction", "fraction", "model points projecting inside the image")),
      in_view(schema.Value("in_view", "0/1", "in view of the camera (both acceptance thresholds met)")),
      scene_draws(schema.Value("scene_draws", "draws", "scene draws until the accepted one")),
      points_above_plane(schema.Value("points_above_plane", "points", "object points in the clustered height band")),
      segmentable(schema.Value("segmentable", "0/1", "points_above_plane >= min_cluster_points")),
      segmented(schema.Value("segmented", "0/1", "a cluster is matched to the object (mask majority)")),
      clusters_in_scene(schema.Value("clusters_in_scene", "clusters", "clusters the segmentation found")),
      cluster_points(schema.Value("cluster_points", "points", "points of the object's cluster")),
      cluster_purity(schema.Value("cluster_purity", "fraction", "cluster points on the object (mask)")),
      correct(schema.Value("correct", "0/1", "best hypothesis: right model and MSSD <= fraction x diameter")),
      model_correct(schema.Value("model_correct", "0/1", "best hypothesis names the right model")),
      visual_correct(schema.Value("visual_correct", "0/1",
                                  "best hypothesis: right model, e_VSD < threshold and MSSD <= visual fraction x diameter")),
      topn_correct(schema.Value("topn_correct", "0/1", "some hypothesis is correct")),
      hypotheses(schema.Value("hypotheses", "hypotheses", "hypotheses the method returned")),
      mssd_over_diameter(schema.Value("mssd_over_diameter", "fraction", "BOP19 MSSD of the best over the diameter")),
      vsd(schema.Value("vsd", "fraction", "BOP18 e_VSD of the best (right model only)")),
      rot_err_deg(schema.Value("rot_err_deg", "deg", "rotation error of the best up to the symmetries")),
      trans_err_mm(schema.Value("trans_err_mm", "mm", "translation error of the best")),
      icp_runs(schema.Value("icp_runs", "runs", "ICP runs of the method over all its hypotheses")),
      icp_runs_converged(schema.Value("icp_runs_converged", "runs", "of those, stopped by the convergence test")),
      icp_runs_iterations(schema.Value("icp_runs_iterations", "iterations", "ICP iterations used, summed over the runs")),
      stable_pose_correct(schema.Value("stable_pose_correct", "0/1", "retrieved stable pose is the true one")),
      affordances_correct(schema.Value("affordances_correct", "0/1", "usable and hidden sets are the true ones")),
      aff_correct(schema.ValueFamily("aff.", "aff.<affordance>_correct", "0/1", "the affordance's usability right")),
      aff_hidden_true(schema.ValueFamily("aff.", "aff.<affordance>_hidden_true", "0/1",
                                         "a pose-dependent affordance is hidden in the true pose")),
      scene_compose(schema.Timing("scene.compose", "scene composition, all draws")),
      scene_render(schema.Timing("scene.render", "rendering and sensor model, all draws")),
      recognize(schema.Timing("recognize", "wall time of Recognize()")),
      segmentation_plane(schema.Timing("stage.segmentation_plane", "dominant plane of the scene")),
      segmentation_cluster(schema.Timing("stage.segmentation_cluster", "Euclidean clustering of the scene")),
      stage(schema.TimingFamily("stage.", "stage.<name>", "the method's own stage times")) {}

kit::ValueField TabletopRows::AffCorrect(const std::string& affordance) const {
  return aff_correct.At("aff." + affordance + "_correct");
}

kit::ValueField TabletopRows::AffHiddenTrue(const std::string& affordance) const {
  return aff_hidden_true.At("aff." + affordance + "_hidden_true");
}

const TabletopRows& Rows() {
  static const TabletopRows kRows;
  return kRows;
}

}  // namespace perceptbench::experiments::p01
