// Recall diagnostics of the "p04_edgelet_detection" family (evaluation.recall_stages): for every scored target
// of an image and every p04_edgelets method, where the search loses it (methods/p04_edgelets/recall_stages.h),
// summed per object over the images into the table recall_stages. The target's instance is the training view
// of its object whose projection of the model's vertices is best fitted by an affine map of the target's
// projection (least squares, smallest RMS residual), with that affine.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "experiments/families/kit/row_index.h"
#include "experiments/families/p04_edgelets/p04_family.h"
#include "methods/baselines/opencv_images/image_input.h"
#include "methods/p04_edgelets/recall_stages.h"

namespace perceptbench::experiments::p04 {
namespace {

using perceptbench::p04::Affine;
using perceptbench::p04::EdgeletDetector;

// Model vertices used for the affine fit: at most this many, an even stride over the mesh.
constexpr size_t kFitVertices = 400;

// Pixels of the model's vertices (stride as above) seen by a camera at T_cam_obj; points behind it are NaN.
std::vector<std::array<double, 2>> Projected(const Mesh& mesh, const Pose& T_cam_obj, const CameraIntrinsics& k,
                                             double du, double dv) {
  std::vector<std::array<double, 2>> out;
  const size_t step = std::max<size_t>(1, mesh.vertices.size() / kFitVertices);
  for (size_t i = 0; i < mesh.vertices.size(); i += step) {
    const Eigen::Vector3d p = T_cam_obj * mesh.vertices[i].cast<double>();
    if (!(p.z() > 0)) {
      out.push_back({NAN, NAN});
      continue;
    }
    const Eigen::Vector2d uv = k.Project(p);
    out.push_back({uv.x() - du, uv.y() - dv});
  }
  return out;
}

// The instance of `target` among the detector's views: the best-fitting view of its object and its affine.
std::optional<perceptbench::p04::InstanceTruth> BestView(const EdgeletDetector& detector, const TargetPlacement& target,
                                                        const std::map<std::string, ViewPlacement>& placements,
                                                        const CameraIntrinsics& test_k,
                                                        const CameraIntrinsics& view_k) {
  const std::vector<std::array<double, 2>> dst = Projected(*target.mesh, target.T_cam_obj, test_k, 0, 0);
  std::optional<perceptbench::p04::InstanceTruth> best;
  double best_rms = std::numeric_limits<double>::infinity();
  const auto& views = detector.Views();
  for (size_t v = 0; v < views.size(); ++v) {
    if (views[v].label != target.object) continue;
    auto it = placements.find(views[v].id);
    if (it == placements.end()) continue;
    const std::vector<std::array<double, 2>> all_src =
        Projected(*target.mesh, it->second.T_obj_cam.inverse(), view_k, it->second.u0, it->second.v0);
    std::vector<std::array<double, 2>> src, to;
    for (size_t i = 0; i < all_src.size(); ++i) {
      if (std::isfinite(all_src[i][0]) && std::isfinite(dst[i][0])) src.push_back(all_src[i]), to.push_back(dst[i]);
    }
    const std::optional<Affine> H = perceptbench::p04::LeastSquaresAffine(src, to);
    if (!H) continue;
    double sq = 0;
    for (size_t i = 0; i < src.size(); ++i) {
      const perceptbench::p04::Edgelet q = H->Map({src[i][0], src[i][1], 0});
      sq += (q.x - to[i][0]) * (q.x - to[i][0]) + (q.y - to[i][1]) * (q.y - to[i][1]);
    }
    const double rms = std::sqrt(sq / src.size());
    if (rms < best_rms) best_rms = rms, best = perceptbench::p04::InstanceTruth{int(v), *H};
  }
  return best;
}

}  // namespace

Status RecordRecallStages(const ObjectDetector2d& detector, const Sample& image,
                          const std::vector<TargetPlacement>& targets,
                          const std::map<std::string, ViewPlacement>& placements, const CameraIntrinsics& view_k,
                          reports::ResultRow* row) {
  const auto* edgelets_detector = dynamic_cast<const EdgeletDetector*>(&detector);
  if (edgelets_detector == nullptr) return Status::Ok();
  if (!image.intrinsics) return InvalidInput("recall_stages: the image has no intrinsics");
  PB_ASSIGN_OR_RETURN(cv::Mat grey, GreyImage(image, "recall_stages"));
  PB_ASSIGN_OR_RETURN(std::vector<perceptbench::p04::Edgelet> test, edgelets_detector->Edgelets(grey));
  perceptbench::p04::SearchTrace trace;
  edgelets_detector->SearchEdgelets(test, image.seed, &trace);
  std::map<std::string, perceptbench::p04::RecallStages> per_object;
  for (const TargetPlacement& t : targets) {
    const auto truth = BestView(*edgelets_detector, t, placements, *image.intrinsics, view_k);
    if (!truth) continue;
    per_object[t.object] += perceptbench::p04::MeasureRecallStages(*edgelets_detector, test, *truth, trace);
  }
  for (const auto& [object, stages] : per_object) {
    for (const auto& [name, value] : perceptbench::p04::StageValues(stages)) {
      Rows().recall.At("recall." + name + "/" + object).Set(row, double(value));
    }
  }
  return Status::Ok();
}

reports::Table RecallStagesTable(const std::vector<reports::ResultRow>& rows, const P04Params& p) {
  reports::Table t{"recall_stages",
                   "Where the edgelet search loses the targets (methods/p04_edgelets/recall_stages.h), summed over "
                   "the images per object",
                   {"method", "object"}, {}};
  for (const auto& [name, value] : perceptbench::p04::StageValues({})) t.columns.push_back(name);
  const kit::RowIndex index(rows);
  for (const MethodSpec& m : p.methods) {
    std::map<std::string, std::map<std::string, double>> sums;  // object -> stage -> count
    for (const reports::ResultRow* r : index.AllOk(m.label)) {
      for (const auto& [key, value] : kit::Entries(*r, Rows().recall)) {
        const size_t slash = key.find('/');
        sums[key.substr(slash + 1)][key.substr(0, slash)] += value;
      }
    }
    for (const auto& [object, stages] : sums) {
      std::vector<std::string> line = {m.label, object};
      for (const auto& [name, value] : perceptbench::p04::StageValues({})) {
        auto it = stages.find(name);
        line.push_back(std::to_string(int64_t(it == stages.end() ? 0 : it->second)));
      }
      t.rows.push_back(std::move(line));
    }
  }
  return t;
}

}  // namespace perceptbench::experiments::p04
