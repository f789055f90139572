// Paper p01 (Aldoma, Vincze, Rusu 2011) Sec. IV-A/B: view-based recognition with 6-DOF pose of one
// segmented object, as a PoseEstimator. One pipeline, four registered descriptors:
//   p01_cvfh      the paper's CVFH (methods/p01_cvfh/cvfh.h, from Eqs. 1-5)
//   p01_vfh       the paper's VFH baseline, 263 bins (PCL VFHEstimation without its empty SDC block)
//   p01_our_cvfh  pcl::OURCVFHEstimation (head-to-head row)
//   p01_esf       pcl::ESFEstimation (head-to-head row; global, no normals / roll of its own)
//
// Train: every training view -> finite points -> 5 mm voxel grid -> normals -> descriptor set (one
// histogram per stable region, or one per view) + one CRH per region; the view's voxel points are
// kept for ICP. Recognize (the sample is one segmented object; the paper's dominant-plane +
// Euclidean segmentation happens before, in the experiment):
//   1. normals, descriptor set H and CRHs of the observation       (stages sanitize, downsample, normals, descriptor)
//   2. Eq. 7 distance of every h in H to every database histogram; the best N (region, view-region)
//      pairs over all regions (exact linear scan, see README)       (stage search)
//   3. per candidate: roll peaks of the CRH cross power spectrum (>= 0.9 max, 12 deg apart, <= 5)
//                                                                    (stage crh)
//   4. per candidate and roll peak: the CRH alignment of the view, refined by pcl::IterativeClosestPoint
//      view -> observation; the peaks are pruned after ICP (the paper's "set of orientations that can be
//      pruned in a subsequent test"): the refined alignment with the most inliers is kept (roll_refinement.h)
//                                                                    (stage icp)
//   5. candidates ranked by ICP inliers at 2 x voxel size (paper step 6), counted on the observation:
//      observed points with an aligned view point within 2 x voxel (README: why not view points)
// Every hypothesis: segment -1, score = inlier count, attributes nearest_view, distance (Eq. 7),
// roll_deg (the kept peak), roll_peak_kept (its index, 0 = highest), inliers (observed points
// explained), view_inliers (view points near the observation), scene_region, icp_iterations and icp_stop
// of the kept peak's ICP (IcpStopName of methods/common/icp.h: "converged", "iteration_cap", ...), and
// over the candidate's ICP runs (one per roll peak) icp_runs, icp_runs_converged and icp_runs_iterations
// (their sum of iterations).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "datasets/core/status.h"
#include "methods/api/pose_estimator.h"
#include "methods/common/icp.h"
#include "methods/p01_cvfh/cvfh.h"

namespace perceptbench::p01 {

/// Which descriptor the pipeline runs with (fixed by the registered name, not a param).
enum class P01Descriptor { kCvfh, kVfh263, kOurCvfh, kEsf };

struct P01Params {
  /// Set by the factory from the method name; not a JSON key.
  P01Descriptor descriptor = P01Descriptor::kCvfh;

  // ---- preprocessing ----
  /// pcl::VoxelGrid leaf, metres: 5 mm "for all our experiments" (paper Sec. III-A).
  double voxel_leaf_m = 0.005;
  /// pcl::NormalEstimation radius, metres. Not given by the paper. Criterion: the radius of the sweep
  /// 10-40 mm (5 mm steps) whose normals have the smallest mean angular error against the renderer's
  /// true camera-frame normals on the noisy validation views (tests/methods/p01_cvfh/
  /// p01_validation_views.h; checked by p01_settings_validation_test.cpp). Measured on 24 views: 8.89,
  /// 6.16, 6.16, 6.93, 8.00, 9.25, 10.52 deg for 10, 15, ..., 40 mm (15 mm lowest, 20 mm within 0.003
  /// deg). experiments/p01_cvfh/normal_radius_sweep.yaml publishes recognition against the radius.
  double normal_radius_m = 0.015;
  /// Fewer usable points fail the sample (a choice; descriptors need a handful).
  int min_points = 20;
  // ---- descriptor ----
  /// Stable regions and histogram (p01_cvfh, p01_our_cvfh only; JSON key "regions").
  CvfhOptions regions;
  /// p01_vfh only: PCL VFH's normalize_bins (PCL default true; Rusu 2010's VFH is scale invariant).
  bool vfh_normalize_bins = true;
  /// p01_esf only: seed of ESF's 20000 random point triples (any fixed value; >= 1).
  int esf_seed = 1;
  /// p01_our_cvfh only: pcl::OURCVFHEstimation::setRefineClusters factor; 0 = refinement off (every
  /// point of a smooth region stays in it). Not PCL's default 1: that aborts the process on views
  /// whose refined region has 1-2 points (a noisy ball; README "OUR-CVFH"). In [0, 100].
  double our_cvfh_refine_clusters = 0.0;
  // ---- training (Sec. IV-A) ----
  /// "Indistinguishable views [...] of symmetric objects [...] are considered just once": a training
  /// view is dropped when a kept view of the same model is related to it by a model symmetry
  /// (CadModel::symmetries; pose test within symmetric_view_tolerance_deg, up to roll) AND their
  /// descriptor sets are within symmetric_view_max_distance (Eq. 7, symmetric Hausdorff over
  /// regions). Models without symmetries keep every view.
  bool remove_symmetric_views = true;
  /// Angle tolerance of the pose test, degrees (camera centre as seen from the model, and viewing
  /// direction). A choice: icosahedron vertices related by a symmetry coincide to rounding.
  double symmetric_view_tolerance_deg = 1.0;
  /// Eq. 7 distance below which two symmetry-related views count as indistinguishable. A choice:
  /// it guards against a declared symmetry the tessellated mesh does not have (README).
  double symmetric_view_max_distance = 0.25;
  // ---- matching ----
  /// N: candidates post-processed (paper Table I: 5 and 10). In [1, 1000].
  int num_candidates = 10;
  // ---- roll (Sec. III-C) ----
  /// t_p as a fraction of max(R): 0.9 (paper).
  double roll_peak_fraction = 0.9;
  /// t_b, degrees: 12 (paper).
  double roll_band_deg = 12.0;
  /// Most roll peaks tried per candidate (paper: "typically up to 5"; 0 = no cap). The cap bounds
  /// the work on roll-symmetric views (ball, bowl) whose R is flat.
  int max_roll_peaks = 5;
  /// Refine each roll peak to sub-bin precision by a parabola through its neighbours (not in the
  /// paper: its rolls are multiples of the 4-degree bin; ICP follows either way).
  bool roll_refine_peaks = true;
  // ---- ICP (Sec. IV-B step 5; the paper gives no settings) ----
  // Criterion for the two values below: ICP must converge (stop by the step test icp_step_epsilon_m, not
  // by the cap) on >= 99 % of the ICP runs of recognition on the validation views (tests/methods/
  // p01_cvfh/p01_validation_views.h: 18 views, N = 10, every roll peak; checked for p01_cvfh and p01_vfh
  // by p01_settings_validation_test.cpp). Hypotheses report icp_runs / icp_runs_converged /
  // icp_runs_iterations, the experiments' scores table the converged fraction and the mean iterations.
  /// The iteration cap: the smallest of {300, 1000} that keeps >= 99 % converged at the distance below
  /// (measured: 300 gives 99.5 % for CVFH, 100 % for VFH; the median run takes ~45 iterations).
  int icp_iterations = 300;
  /// Correspondences farther than this are ignored, metres: the smallest of {1.5, 2, 3, 4, 5} cm at
  /// which >= 99 % converge with a cap of 1000 (measured, CVFH / VFH: 100 / 95.3, 100 / 97.3,
  /// 100 / 98.9, 100 / 100, 100 / 100 %; the shorter distances abort with too few correspondences or
  /// reach the cap when the nearest training view is far from the observed one).
  double icp_max_correspondence_m = 0.04;
  /// ICP stops early once an iteration moves the view by at most this, metres, and its rotation cosine
  /// is at least 1 - icp_step_epsilon_m^2 (PCL's rotation test when none is set; the cosine comes from
  /// the float step, so this passes for a rotation below ~3e-4 rad, 0.02 deg). A choice: 0.1 mm, far
  /// below the 5 mm voxel.
  double icp_step_epsilon_m = 1e-4;
  /// Inlier distance for ranking, metres: 2 x voxel (paper step 6).
  double inlier_distance_m = 0.01;

  Status Validate() const;

  /// Keys depend on `descriptor` (regions / vfh_normalize_bins / esf_seed only where used).
  template <class F>
  void VisitFields(F&& f) {
    f("voxel_leaf_m", voxel_leaf_m);
    f("normal_radius_m", normal_radius_m);
    f("min_points", min_points);
    if (descriptor == P01Descriptor::kCvfh || descriptor == P01Descriptor::kOurCvfh) f("regions", regions);
    if (descriptor == P01Descriptor::kVfh263) f("vfh_normalize_bins", vfh_normalize_bins);
    if (descriptor == P01Descriptor::kEsf) f("esf_seed", esf_seed);
    if (descriptor == P01Descriptor::kOurCvfh) f("our_cvfh_refine_clusters", our_cvfh_refine_clusters);
    f("remove_symmetric_views", remove_symmetric_views);
    f("symmetric_view_tolerance_deg", symmetric_view_tolerance_deg);
    f("symmetric_view_max_distance", symmetric_view_max_distance);
    f("num_candidates", num_candidates);
    f("roll_peak_fraction", roll_peak_fraction);
    f("roll_band_deg", roll_band_deg);
    f("max_roll_peaks", max_roll_peaks);
    f("roll_refine_peaks", roll_refine_peaks);
    f("icp_iterations", icp_iterations);
    f("icp_max_correspondence_m", icp_max_correspondence_m);
    f("icp_step_epsilon_m", icp_step_epsilon_m);
    f("inlier_distance_m", inlier_distance_m);
  }
};

/// The registered name of each descriptor's pipeline ("p01_cvfh", "p01_vfh", "p01_our_cvfh",
/// "p01_esf").
const char* P01MethodName(P01Descriptor descriptor);

/// The ICP step (Sec. IV-B step 5; AlignIcp with kSvdPointToPoint, i.e. pcl::IterativeClosestPoint)
/// of `params`: icp_iterations, icp_max_correspondence_m and the step test icp_step_epsilon_m; PCL's
/// rotation test when none is set (step rotation cosine >= 1 - icp_step_epsilon_m^2, so
/// rotation_epsilon_rad = acos of that: 1.4e-4 rad for 0.1 mm) and no relative MSE test (PCL's
/// default; its fixed 1e-12 m^2 absolute test stays). Exposed for tests.
IcpCriteria P01IcpCriteria(const P01Params& params);

/// Descriptor set of one oriented cloud (shared by Train and Recognize; exposed for tests and the
/// benchmark). REQUIRES params valid.
Result<std::vector<DescriptorRegion>> ComputeDescriptors(const pcl::PointCloud<pcl::PointNormal>& cloud,
                                                         const P01Params& params);

class P01Recognizer final : public PoseEstimator {
 public:
  /// The registered factories.
  static Result<std::unique_ptr<PoseEstimator>> CreateCvfh(const nlohmann::json& params);
  static Result<std::unique_ptr<PoseEstimator>> CreateVfh(const nlohmann::json& params);
  static Result<std::unique_ptr<PoseEstimator>> CreateOurCvfh(const nlohmann::json& params);
  static Result<std::unique_ptr<PoseEstimator>> CreateEsf(const nlohmann::json& params);
  static Result<std::unique_ptr<PoseEstimator>> Create(P01Descriptor descriptor, const nlohmann::json& params);

  /// REQUIRES: params.Validate().ok() (checked).
  explicit P01Recognizer(const P01Params& params);
  ~P01Recognizer() override;

  std::string Name() const override { return P01MethodName(params_.descriptor); }
  nlohmann::json ParamsJson() const override;
  /// Needs views (model meshes are not used); model ids unique, every view's model known.
  Status Train(const PoseTrainingSet& training) override;
  RecognitionResult Recognize(const Sample& sample) const override;

  /// Database size after Train: (views, descriptors).
  std::pair<size_t, size_t> DatabaseSize() const;
  /// Training views dropped as symmetric duplicates by the last Train (remove_symmetric_views).
  size_t RemovedSymmetricViews() const;

 private:
  struct Database;
  P01Params params_;
  std::shared_ptr<const Database> database_;
};

}  // namespace perceptbench::p01
