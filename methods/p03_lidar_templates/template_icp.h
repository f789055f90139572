// p03_template_icp: classification by template alignment (paper p03, Sec. IV; "Can a 3D classifier be
// trained without field samples?"). Every training sample is a template; a test segment is
// pre-aligned with each template, aligned by ICP (6, 4, 3 or 0 DOF), scored by Eq. 1 or Eq. 2, and the
// nearest template gives the class (1-NN). One registered name; the variant is in the params
// (`alignment`, `residual`), so Table IV / XI's grid is 7 param sets of one method.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <memory>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "methods/api/object_classifier.h"
#include "methods/p03_lidar_templates/alignment.h"
#include "methods/p03_lidar_templates/segment.h"

namespace perceptbench {

struct TemplateIcpParams {
  /// Sec. IV-A variant. Default icp_2d: the paper's best (Tables IV, XI).
  p03::Alignment alignment = p03::Alignment::kIcp2d;
  /// Sec. IV-B metric. Default eq2_symmetric: the paper's best (Tables IV, XI).
  p03::Residual residual = p03::Residual::kEq2Symmetric;
  /// pcl::VoxelGrid leaf for both test and template clouds, metres; 0 = no fixed leaf. The paper
  /// down-samples "by voxelisation" without a size; 0 here because a fixed leaf is scale-specific
  /// (LIDAR segments: set 0.1-0.3 m in the experiment; tabletop views would vanish at that size).
  double voxel_leaf_m = 0.0;
  /// After the fixed leaf, clouds with more points are voxelised again with a growing leaf until at
  /// most this many remain (0 = no cap). Not in the paper: bounds the cost per template (the issue's
  /// goal: ICP 2D vs 43 templates < 1 s). 64 = what experiments/p03_lidar_templates/*.yaml use (a
  /// car's visible side at ~0.35 m); it also keeps the classifier conformance suite (168 tabletop
  /// templates) at seconds. Cost per template grows about linearly with it.
  int max_points = 64;
  /// Outer ICP iterations (nearest neighbours re-found each time; each one is a full LM solve, so
  /// few are needed). Not given in the paper; 10 = what the p03 experiments use.
  int max_iterations = 10;
  /// ICP stops when one iteration moves less than this (metres) and rotates less than
  /// rotation_epsilon_rad. Not given in the paper; 0.1 mm / 1e-4 rad are far below any voxel size.
  double translation_epsilon_m = 1e-4;
  double rotation_epsilon_rad = 1e-4;
  /// ... or when the mean squared pair distance changed by less than this fraction between two
  /// iterations (scale-free; PCL's "euclidean fitness" test). Not given in the paper.
  double mse_relative_epsilon = 1e-3;
  /// Correspondences farther than this are dropped, metres; 0 = none dropped (paper: "rejection:
  /// none, since segmentation has been performed").
  double max_correspondence_m = 0.0;
  /// Number of ICP starts, evenly spaced in yaw over 360 degrees (the lowest ICP objective wins).
  /// Paper: not given (presumably one start at yaw 0 after centring); 1 = that.
  int yaw_starts = 1;
  /// Eq. 1 / Eq. 2 with squared distances instead of plain ones. The printed equations show no
  /// square (the extraction lost symbols); false = plain norms as printed.
  bool squared_norm = false;
  /// Fewer finite points (or after downsampling, fewer than 4) fail the sample. A choice: ICP
  /// needs >= 4 pairs (PCL's LM estimator) and 6 for 6 DOF.
  int min_points = 10;

  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("alignment", alignment);
    f("residual", residual);
    f("voxel_leaf_m", voxel_leaf_m);
    f("max_points", max_points);
    f("max_iterations", max_iterations);
    f("translation_epsilon_m", translation_epsilon_m);
    f("rotation_epsilon_rad", rotation_epsilon_rad);
    f("mse_relative_epsilon", mse_relative_epsilon);
    f("max_correspondence_m", max_correspondence_m);
    f("yaw_starts", yaw_starts);
    f("squared_norm", squared_norm);
    f("min_points", min_points);
  }
};

class TemplateIcpClassifier final : public ObjectClassifier {
 public:
  static constexpr const char* kName = "p03_template_icp";

  static Result<std::unique_ptr<ObjectClassifier>> Create(const nlohmann::json& params);
  /// REQUIRES: params.Validate().ok() (checked).
  explicit TemplateIcpClassifier(const TemplateIcpParams& params);

  std::string Name() const override { return kName; }
  nlohmann::json ParamsJson() const override;
  /// Each training sample becomes a template (segment -> downsampled -> pre-aligned).
  Status Train(const std::vector<LabeledSample>& training) override;
  /// Stages: "prealign" (input check, downsampling, pre-alignment, index), "icp" (all templates),
  /// "score" (Eq. 1 / 2 for all templates), "search" (ranking). Ranking: every trained label by its
  /// best template's residual (distance; score = -distance), ties by label; nearest_id = template.
  ClassificationResult Classify(const Sample& sample) const override;

  /// A segment prepared as a template / test cloud is (pre-aligned, downsampled). Exposed for tests
  /// and the benchmark.
  struct Prepared {
    p03::Cloud::Ptr cloud;     // pre-aligned, downsampled, metres
    Eigen::Vector3d offset;    // translation applied by the pre-alignment
  };
  Result<Prepared> Prepare(const Sample& sample) const;
  p03::IcpSettings Settings() const;

 private:
  struct Template {
    std::string id;
    std::string label;
    p03::Cloud::Ptr cloud;
    p03::PointIndex index;
  };
  TemplateIcpParams params_;
  std::vector<Template> templates_;
};

}  // namespace perceptbench
