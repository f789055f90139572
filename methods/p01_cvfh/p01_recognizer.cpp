// The p01 recognition pipeline (see p01_recognizer.h). ICP is methods/common/icp.h (pcl::IterativeClosestPoint);
// the kd-tree is SerialKdTree; descriptors in cvfh.cpp / pcl_descriptors.cpp / esf_descriptor.cpp.
#include "methods/p01_cvfh/p01_recognizer.h"

#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>
#include <set>
#include <tuple>

#include "datasets/core/check.h"
#include "methods/api/oriented_cloud.h"
#include "datasets/core/params_codec.h"
#include "methods/p01_cvfh/crh.h"
#include "methods/p01_cvfh/histogram_metric.h"
#include "methods/p01_cvfh/pcl_descriptors.h"
#include "methods/p01_cvfh/roll_refinement.h"
#include "methods/api/serial_kdtree.h"
#include "methods/common/icp.h"
#include "methods/p01_cvfh/view_symmetry.h"

namespace perceptbench::p01 {

using Xyz = pcl::PointCloud<pcl::PointXYZ>;
using XyzTree = SerialKdTree<pcl::PointXYZ>;

struct P01Recognizer::Database {
  struct View {
    std::string view_id;
    std::string model_id;
    Eigen::Isometry3d T_cam_obj = Eigen::Isometry3d::Identity();
    Xyz::ConstPtr points;  // voxel-grid points of the view, its camera frame, metres
    std::shared_ptr<const XyzTree> tree;  // over `points`, built once at training (ranking stage)
  };
  struct Region {
    int view = 0;
    std::vector<float> histogram;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // view camera frame, metres
    std::vector<float> crh;
  };
  std::vector<View> views;
  std::vector<Region> regions;
  size_t removed_symmetric_views = 0;
};

const char* P01MethodName(P01Descriptor descriptor) {
  switch (descriptor) {
    case P01Descriptor::kCvfh:
      return "p01_cvfh";
    case P01Descriptor::kVfh263:
      return "p01_vfh";
    case P01Descriptor::kOurCvfh:
      return "p01_our_cvfh";
    case P01Descriptor::kEsf:
      return "p01_esf";
  }
  return "p01_unknown";
}

Status P01Params::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("voxel_leaf_m", voxel_leaf_m, 1e-4, 1.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("normal_radius_m", normal_radius_m, 0.0, 1.0));
  if (!(normal_radius_m > voxel_leaf_m)) {
    return params::FieldError("normal_radius_m", "must be > voxel_leaf_m (" + params::FormatNumber(voxel_leaf_m) +
                                                     "), got " + params::FormatNumber(normal_radius_m));
  }
  PB_RETURN_IF_ERROR(params::RequireInRange("min_points", min_points, 3, 1000000));
  if (descriptor == P01Descriptor::kCvfh || descriptor == P01Descriptor::kOurCvfh) {
    PB_RETURN_IF_ERROR(params::Nested("regions", regions.Validate()));
  }
  PB_RETURN_IF_ERROR(params::RequireInRange("esf_seed", esf_seed, 1, 2147483646));
  PB_RETURN_IF_ERROR(params::RequireInRange("our_cvfh_refine_clusters", our_cvfh_refine_clusters, 0.0, 100.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("symmetric_view_tolerance_deg", symmetric_view_tolerance_deg, 0.0, 90.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("symmetric_view_max_distance", symmetric_view_max_distance, 0.0, 1.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("num_candidates", num_candidates, 1, 1000));
  PB_RETURN_IF_ERROR(params::RequireInRange("roll_peak_fraction", roll_peak_fraction, 0.0, 1.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("roll_band_deg", roll_band_deg, 0.0, 180.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("max_roll_peaks", max_roll_peaks, 0, 90));
  PB_RETURN_IF_ERROR(params::RequireInRange("icp_iterations", icp_iterations, 0, 1000));
  PB_RETURN_IF_ERROR(params::RequireInRange("icp_max_correspondence_m", icp_max_correspondence_m, 1e-4, 1.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("icp_step_epsilon_m", icp_step_epsilon_m, 0.0, 0.1));
  PB_RETURN_IF_ERROR(params::RequireInRange("inlier_distance_m", inlier_distance_m, 1e-4, 1.0));
  return Status::Ok();
}

Result<std::vector<DescriptorRegion>> ComputeDescriptors(const pcl::PointCloud<pcl::PointNormal>& cloud,
                                                         const P01Params& params) {
  switch (params.descriptor) {
    case P01Descriptor::kCvfh:
      return ComputeCvfh(cloud, params.regions);
    case P01Descriptor::kVfh263:
      return ComputeVfh263(cloud, params.vfh_normalize_bins);
    case P01Descriptor::kOurCvfh:
      return ComputeOurCvfh(cloud, params.regions, params.our_cvfh_refine_clusters);
    case P01Descriptor::kEsf:
      return ComputeEsf(cloud, static_cast<uint32_t>(params.esf_seed));
  }
  return InternalError("unknown descriptor");
}

IcpCriteria P01IcpCriteria(const P01Params& params) {
  IcpCriteria c;
  c.max_iterations = params.icp_iterations;
  c.translation_epsilon_m = params.icp_step_epsilon_m;
  c.rotation_epsilon_rad = std::acos(1.0 - params.icp_step_epsilon_m * params.icp_step_epsilon_m);
  c.mse_relative_epsilon = 0.0;
  c.max_correspondence_m = params.icp_max_correspondence_m;
  return c;
}

namespace {

Xyz::Ptr PointsOf(const pcl::PointCloud<pcl::PointNormal>& cloud) {
  auto xyz = pcl::make_shared<Xyz>();
  xyz->resize(cloud.size());
  for (size_t i = 0; i < cloud.size(); ++i) (*xyz)[i].getVector3fMap() = cloud[i].getVector3fMap();
  xyz->width = static_cast<uint32_t>(xyz->size());
  xyz->height = 1;
  xyz->is_dense = true;
  return xyz;
}

/// The hypothesis attributes of p01_recognizer.h from the candidate and its kept roll.
void SetHypothesisAttributes(const std::string& view_id, double distance, int scene_region, const RefinedRoll& best,
                             Hypothesis* h) {
  int converged = 0, iterations = 0;
  for (const IcpOutcome& run : best.runs) {
    converged += run.converged;
    iterations += run.iterations;
  }
  h->attributes["nearest_view"] = view_id;
  h->attributes["distance"] = params::FormatNumber(distance);
  h->attributes["roll_deg"] = params::FormatNumber(best.roll_rad * 180.0 / 3.14159265358979323846);
  h->attributes["roll_peak_kept"] = std::to_string(best.peak);
  h->attributes["inliers"] = std::to_string(best.inliers);
  h->attributes["view_inliers"] = std::to_string(best.view_inliers);
  h->attributes["scene_region"] = std::to_string(scene_region);
  h->attributes["icp_iterations"] = std::to_string(best.icp.iterations);
  h->attributes["icp_stop"] = IcpStopName(best.icp.stop);
  h->attributes["icp_runs"] = std::to_string(best.runs.size());
  h->attributes["icp_runs_converged"] = std::to_string(converged);
  h->attributes["icp_runs_iterations"] = std::to_string(iterations);
}

Eigen::Isometry3d Orthonormalised(const Eigen::Isometry3d& T) {
  Eigen::Isometry3d out = T;
  Eigen::Quaterniond q(T.rotation());
  q.normalize();
  out.linear() = q.toRotationMatrix();
  return out;
}

}  // namespace

Result<std::unique_ptr<PoseEstimator>> P01Recognizer::Create(P01Descriptor descriptor, const nlohmann::json& j) {
  P01Params p;
  p.descriptor = descriptor;
  PB_RETURN_IF_ERROR(params::UpdateFromJson(j, &p));
  PB_RETURN_IF_ERROR(p.Validate());
  return std::unique_ptr<PoseEstimator>(std::make_unique<P01Recognizer>(p));
}
Result<std::unique_ptr<PoseEstimator>> P01Recognizer::CreateCvfh(const nlohmann::json& j) {
  return Create(P01Descriptor::kCvfh, j);
}
Result<std::unique_ptr<PoseEstimator>> P01Recognizer::CreateVfh(const nlohmann::json& j) {
  return Create(P01Descriptor::kVfh263, j);
}
Result<std::unique_ptr<PoseEstimator>> P01Recognizer::CreateOurCvfh(const nlohmann::json& j) {
  return Create(P01Descriptor::kOurCvfh, j);
}
Result<std::unique_ptr<PoseEstimator>> P01Recognizer::CreateEsf(const nlohmann::json& j) {
  return Create(P01Descriptor::kEsf, j);
}

P01Recognizer::P01Recognizer(const P01Params& params) : params_(params) {
  PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
}
P01Recognizer::~P01Recognizer() = default;

nlohmann::json P01Recognizer::ParamsJson() const { return params::ToJson(params_); }

size_t P01Recognizer::RemovedSymmetricViews() const {
  return database_ == nullptr ? 0 : database_->removed_symmetric_views;
}

namespace {

/// Symmetric Hausdorff distance of two descriptor sets under Eq. 7: the largest distance from a
/// histogram of either set to its nearest in the other (2 when a set is empty or sizes differ).
double SetDistance(const std::vector<DescriptorRegion>& a, const std::vector<DescriptorRegion>& b) {
  if (a.empty() || b.empty()) return 2.0;
  auto directed = [](const std::vector<DescriptorRegion>& x, const std::vector<DescriptorRegion>& y) {
    double worst = 0.0;
    for (const DescriptorRegion& p : x) {
      double best = 2.0;
      for (const DescriptorRegion& q : y) {
        if (p.histogram.size() == q.histogram.size()) best = std::min(best, P01HistogramDistance(p.histogram, q.histogram));
      }
      worst = std::max(worst, best);
    }
    return worst;
  };
  return std::max(directed(a, b), directed(b, a));
}

}  // namespace

std::pair<size_t, size_t> P01Recognizer::DatabaseSize() const {
  if (database_ == nullptr) return {0, 0};
  return {database_->views.size(), database_->regions.size()};
}

Status P01Recognizer::Train(const PoseTrainingSet& training) {
  const std::string name = Name();
  if (training.views.empty()) return InvalidInput(name + ": no training views (this method learns from views)");
  std::set<std::string> model_ids;
  for (const CadModel& m : training.models) {
    if (m.id.empty()) return InvalidInput(name + ": a model has an empty id");
    if (!model_ids.insert(m.id).second) return InvalidInput(name + ": model id \"" + m.id + "\" appears twice");
  }
  std::map<std::string, const CadModel*> model_of;
  for (const CadModel& m : training.models) model_of[m.id] = &m;
  // Kept views per model: (T_obj_cam, descriptor set), for the symmetric-duplicate test.
  std::map<std::string, std::vector<std::pair<Pose, std::vector<DescriptorRegion>>>> kept;
  const double symmetry_tolerance_rad = params_.symmetric_view_tolerance_deg * 3.14159265358979323846 / 180.0;
  auto db = std::make_shared<Database>();
  db->views.reserve(training.views.size());
  for (size_t i = 0; i < training.views.size(); ++i) {
    const TrainingView& v = training.views[i];
    const std::string context = name + ": training view " + std::to_string(i) + " of " +
                                std::to_string(training.views.size()) + " (\"" + v.view.id + "\", model \"" +
                                v.model_id + "\")";
    if (model_ids.count(v.model_id) == 0) return InvalidInput(context + ": model not in the training set's models");
    if (!v.T_cam_obj.matrix().allFinite()) return InvalidInput(context + ": non-finite T_cam_obj");
    Result<pcl::PointCloud<pcl::PointNormal>::Ptr> cloud =
        MakeOrientedCloud(v.view, name, OrientedCloudOptionsFrom(params_), nullptr);
    if (!cloud.ok()) return Status(cloud.status().code(), context + ": " + cloud.status().message());
    Result<std::vector<DescriptorRegion>> regions = ComputeDescriptors(*cloud.value(), params_);
    if (!regions.ok()) return Status(regions.status().code(), context + ": " + regions.status().message());
    const CadModel& model = *model_of.at(v.model_id);
    if (params_.remove_symmetric_views && !model.symmetries.empty()) {
      const Pose T_obj_cam = v.T_cam_obj.inverse();
      bool duplicate = false;
      for (const auto& [other_pose, other_regions] : kept[v.model_id]) {
        if (ViewsRelatedBySymmetry(other_pose, T_obj_cam, model.symmetries, symmetry_tolerance_rad) &&
            SetDistance(regions.value(), other_regions) <= params_.symmetric_view_max_distance) {
          duplicate = true;
          break;
        }
      }
      if (duplicate) {
        ++db->removed_symmetric_views;
        continue;
      }
      kept[v.model_id].emplace_back(T_obj_cam, regions.value());
    }
    const int view_index = static_cast<int>(db->views.size());
    for (const DescriptorRegion& r : regions.value()) {
      if (!(r.centroid.z() > 0.0f)) continue;  // CRH needs a centroid in front of the camera
      Database::Region entry;
      entry.view = view_index;
      entry.histogram = r.histogram;
      entry.centroid = r.centroid.cast<double>();
      entry.crh = ComputeCrh(*cloud.value(), r.centroid);
      db->regions.push_back(std::move(entry));
    }
    Database::View view;
    view.view_id = v.view.id;
    view.model_id = v.model_id;
    view.T_cam_obj = v.T_cam_obj;
    view.points = PointsOf(*cloud.value());
    auto view_tree = std::make_shared<XyzTree>();
    view_tree->setInputCloud(view.points);
    view.tree = std::move(view_tree);
    db->views.push_back(std::move(view));
  }
  if (db->regions.empty()) return InvalidInput(name + ": no training view gave a descriptor");
  database_ = std::move(db);
  return Status::Ok();
}

RecognitionResult P01Recognizer::Recognize(const Sample& sample) const {
  RecognitionResult result;
  const std::string name = Name();
  if (database_ == nullptr) {
    result.status = InvalidInput(name + ": not trained (Train must succeed before Recognize)");
    return result;
  }
  const Database& db = *database_;
  try {
    // ---- 1. preprocessing and descriptors ----
    Result<pcl::PointCloud<pcl::PointNormal>::Ptr> oriented =
        MakeOrientedCloud(sample, name, OrientedCloudOptionsFrom(params_), &result.times);
    if (!oriented.ok()) {
      result.status = oriented.status();
      return result;
    }
    const pcl::PointCloud<pcl::PointNormal>& cloud = *oriented.value();
    std::vector<DescriptorRegion> scene_regions;
    {
      ScopedStageTimer timer(&result.times, "descriptor");
      Result<std::vector<DescriptorRegion>> regions = ComputeDescriptors(cloud, params_);
      if (!regions.ok()) {
        result.status = Status(regions.status().code(), name + ": sample \"" + sample.id + "\": " +
                                                            regions.status().message());
        return result;
      }
      for (DescriptorRegion& r : regions.value()) {
        if (r.centroid.z() > 0.0f) scene_regions.push_back(std::move(r));
      }
      if (scene_regions.empty()) {
        result.status = InvalidInput(name + ": sample \"" + sample.id + "\": no descriptor in front of the camera");
        return result;
      }
    }

    // ---- 2. nearest neighbours: exact scan with Eq. 7, best N over all (scene, database) pairs ----
    struct Candidate {
      double distance;
      int scene_region;
      int db_region;
    };
    std::vector<Candidate> candidates;
    {
      ScopedStageTimer timer(&result.times, "search");
      candidates.reserve(scene_regions.size() * db.regions.size());
      for (size_t s = 0; s < scene_regions.size(); ++s) {
        for (size_t d = 0; d < db.regions.size(); ++d) {
          if (db.regions[d].histogram.size() != scene_regions[s].histogram.size()) continue;
          candidates.push_back(
              {P01HistogramDistance(scene_regions[s].histogram, db.regions[d].histogram), int(s), int(d)});
        }
      }
      const size_t keep = std::min(candidates.size(), static_cast<size_t>(params_.num_candidates));
      std::partial_sort(candidates.begin(), candidates.begin() + keep, candidates.end(),
                        [](const Candidate& a, const Candidate& b) {
                          return std::tie(a.distance, a.scene_region, a.db_region) <
                                 std::tie(b.distance, b.scene_region, b.db_region);
                        });
      candidates.resize(keep);
    }

    auto scene_points = PointsOf(cloud);
    // One kd-tree over the observation for every roll test, ICP and inlier count below.
    auto tree = std::make_shared<XyzTree>();
    tree->setInputCloud(scene_points);

    // ---- 3. roll peaks from the CRH ----
    std::vector<std::vector<double>> rolls(candidates.size());
    {
      ScopedStageTimer timer(&result.times, "crh");
      std::vector<std::vector<float>> scene_crh(scene_regions.size());
      for (size_t c = 0; c < candidates.size(); ++c) {
        const Candidate& cand = candidates[c];
        const DescriptorRegion& sr = scene_regions[cand.scene_region];
        const Database::Region& dr = db.regions[cand.db_region];
        if (scene_crh[cand.scene_region].empty()) scene_crh[cand.scene_region] = ComputeCrh(cloud, sr.centroid);
        const std::vector<double> R = CrossPowerSpectrum(scene_crh[cand.scene_region], dr.crh);
        rolls[c] = SelectRollPeaks(R, params_.roll_peak_fraction, params_.roll_band_deg, params_.max_roll_peaks,
                                   params_.roll_refine_peaks);
        if (rolls[c].empty()) rolls[c].push_back(0.0);
      }
    }

    // ---- 4. ICP from every roll peak, the peaks pruned by inliers, and 5. ranking by inliers ----
    struct Scored {
      Hypothesis h;
      int inliers;
      int view_inliers;
      size_t candidate;
    };
    std::vector<Scored> scored;
    {
      ScopedStageTimer timer(&result.times, "icp");
      const IcpCriteria criteria = P01IcpCriteria(params_);
      for (size_t c = 0; c < candidates.size(); ++c) {
        const Database::Region& dr = db.regions[candidates[c].db_region];
        const Database::View& view = db.views[dr.view];
        const RollCandidate roll_candidate{view.points.get(), view.tree.get(),
                                           scene_regions[candidates[c].scene_region].centroid.cast<double>(),
                                           dr.centroid};
        const RefinedRoll best = RefineRollPeaks(roll_candidate, rolls[c], IcpTarget{scene_points, tree}, criteria,
                                                 params_.inlier_distance_m);
        Scored s;
        s.inliers = best.inliers;
        s.view_inliers = best.view_inliers;
        s.candidate = c;
        s.h.model_id = view.model_id;
        s.h.T_cam_obj = Orthonormalised(best.T_scene_view * view.T_cam_obj);
        s.h.score = best.inliers;
        s.h.segment = -1;
        SetHypothesisAttributes(view.view_id, candidates[c].distance, candidates[c].scene_region, best, &s.h);
        scored.push_back(std::move(s));
      }
    }
    std::stable_sort(scored.begin(), scored.end(), [](const Scored& a, const Scored& b) {
      if (a.inliers != b.inliers) return a.inliers > b.inliers;
      if (a.view_inliers != b.view_inliers) return a.view_inliers > b.view_inliers;
      return a.candidate < b.candidate;
    });
    for (Scored& s : scored) result.hypotheses.push_back(std::move(s.h));
    if (result.hypotheses.empty()) {
      result.status = InternalError(name + ": sample \"" + sample.id + "\": no candidate matched");
    }
  } catch (const std::exception& e) {
    result.hypotheses.clear();
    result.status = InternalError(name + ": sample \"" + sample.id + "\": PCL threw: " + e.what());
  }
  return result;
}

}  // namespace perceptbench::p01
