// The "image_retrieval" family's database: textured objects rendered from the database views and
// learnt by every method once per experiment (retrieval_family.h, TrainedRetrievers).
#include <algorithm>
#include <cmath>
#include <map>

#include "datasets/core/rng.h"
#include "experiments/families/image_retrieval/retrieval_family.h"
#include "experiments/runner/worker_context.h"

namespace perceptbench::experiments::retrieval {

Result<std::vector<CadModel>> MakeLibrary(const RetrievalParams& p) {
  if (!p.folder) return textures::MakeProductLibrary(p.library);
  std::vector<CadModel> models;
  for (const MeshFolderModel& m : p.folder->models) models.push_back(m.model);
  return models;
}

std::vector<Pose> FramedPoses(const std::vector<Pose>& poses, const Mesh& mesh, const CameraIntrinsics& intrinsics,
                              double fill) {
  if (fill <= 0.0 || mesh.vertices.empty()) return poses;
  const Eigen::AlignedBox3f box = mesh.Bounds();
  const Eigen::Vector3d centre = box.center().cast<double>();   // model frame, metres
  const double radius = 0.5 * double(box.diagonal().norm());    // bounding sphere about the box centre
  // A sphere of radius R at distance d projects to a disc of radius f R / sqrt(d^2 - R^2) pixels:
  // solve for the disc's diameter = fill x the image's shorter side (focal length of that side).
  const bool rows_shorter = intrinsics.height <= intrinsics.width;
  const double side_px = rows_shorter ? intrinsics.height : intrinsics.width;
  const double focal_px = rows_shorter ? intrinsics.fy : intrinsics.fx;
  const double ratio = 2.0 * focal_px / (fill * side_px);
  const double distance = radius * std::sqrt(1.0 + ratio * ratio);
  std::vector<Pose> framed = poses;
  for (Pose& pose : framed) {
    const Eigen::Vector3d back = -pose.linear().col(2);  // from the looked-at point towards the camera
    pose.translation() = centre + distance * back;
  }
  return framed;
}

namespace {

// Mean keypoints per image of each category (labels are model ids); empty when an image fails.
std::vector<std::pair<std::string, double>> MeanKeypoints(const LocalFeatureDetector& detector,
                                                          const std::vector<CadModel>& library,
                                                          const std::vector<LabeledSample>& database) {
  std::map<std::string, std::string> category_of;
  std::vector<std::string> order;
  for (const CadModel& m : library) {
    category_of[m.id] = m.category;
    if (std::find(order.begin(), order.end(), m.category) == order.end()) order.push_back(m.category);
  }
  std::map<std::string, std::pair<double, int>> sums;  // category -> (keypoints, images)
  for (const LabeledSample& s : database) {
    const LocalFeatureResult r = detector.Detect(s.sample);
    if (!r.status.ok()) return {};
    auto& [keypoints, images] = sums[category_of[s.label]];
    keypoints += r.features ? double(r.features->size()) : 0.0;
    ++images;
  }
  std::vector<std::pair<std::string, double>> means;
  double all_keypoints = 0.0;
  for (const std::string& c : order) {
    const auto& [keypoints, images] = sums[c];
    if (images > 0) means.emplace_back(c, keypoints / images);
    all_keypoints += keypoints;
  }
  if (!database.empty()) means.emplace_back("all", all_keypoints / double(database.size()));
  return means;
}

}  // namespace

RenderOptions ImageRenderOptions(const LightingParams& lighting) {
  RenderOptions ro;
  ro.rgb = true;
  ro.mask = false;
  ro.normals = false;
  lighting.ApplyTo(&ro);
  return ro;
}

TrainedRetrievers::TrainedRetrievers(const RetrievalParams& params,
                                     std::vector<std::unique_ptr<ImageRetriever>> methods, uint64_t seed)
    : p_(params), seed_(seed), methods_(std::move(methods)), cache_(std::make_shared<ExtractionCache>()) {
  for (auto& m : methods_) {
    HandExtractionCache(m.get(), cache_);
    slots_.push_back(std::make_unique<Slot>());
  }
}

Result<std::shared_ptr<const std::vector<CadModel>>> TrainedRetrievers::Library() {
  std::lock_guard<std::mutex> lock(library_mutex_);
  if (!library_ && library_status_.ok()) {
    auto made = MakeLibrary(p_);
    if (made.ok()) {
      library_ = std::make_shared<const std::vector<CadModel>>(std::move(made).value());
    } else {
      library_status_ = made.status();
    }
  }
  if (!library_status_.ok()) return library_status_;
  return library_;
}

Result<std::shared_ptr<const std::vector<LabeledSample>>> TrainedRetrievers::Database(WorkerContext& context) {
  std::lock_guard<std::mutex> lock(database_mutex_);
  if (database_) return database_;
  PB_ASSIGN_OR_RETURN(std::shared_ptr<const std::vector<CadModel>> library, Library());
  PB_ASSIGN_OR_RETURN(std::vector<Pose> poses, SampleViews(p_.database_views));
  const CameraIntrinsics intrinsics = CameraIntrinsics::KinectV1(p_.width, p_.height);
  const RenderOptions ro = ImageRenderOptions(p_.database_lighting);
  auto database = std::make_shared<std::vector<LabeledSample>>();
  database->reserve(library->size() * poses.size());
  for (const CadModel& model : *library) {
    const std::vector<Pose> model_poses = FramedPoses(poses, *model.mesh, intrinsics, p_.database_frame_fill);
    for (size_t v = 0; v < model_poses.size(); ++v) {
      PB_RETURN_IF_ERROR(context.stop().Check("rendering the retrieval database"));
      PB_ASSIGN_OR_RETURN(RenderedView view,
                          context.RenderCached(model.id, *model.mesh, intrinsics, model_poses[v], ro));
      LabeledSample s;
      s.label = model.id;
      s.sample.id = "database/" + model.id + "/view_" + std::to_string(v);
      s.sample.rgb = std::move(view.rgb);
      // One seed for the whole database (the vocabulary tree seeds its k-means from the first image's).
      s.sample.seed = StreamSeed(seed_, "database", "method");
      database->push_back(std::move(s));
    }
  }
  if (counter_) database_keypoints_ = MeanKeypoints(*counter_, *library, *database);
  database_ = std::move(database);
  return database_;
}

std::vector<std::pair<std::string, double>> TrainedRetrievers::DatabaseKeypoints() {
  std::lock_guard<std::mutex> lock(database_mutex_);
  return database_keypoints_;
}

Result<const ImageRetriever*> TrainedRetrievers::Trained(size_t m, WorkerContext& context) {
  Slot& slot = *slots_.at(m);
  std::lock_guard<std::mutex> lock(slot.mutex);
  if (!slot.done) {
    auto database = Database(context);
    Status s = database.ok() ? methods_[m]->Train(**database) : database.status();
    if (!context.stop().stop_requested()) {
      slot.done = true;
      slot.status = s;
      std::lock_guard<std::mutex> db_lock(database_mutex_);
      if (++trained_ == methods_.size()) database_.reset();  // every method has its own copy of what it needs
    } else if (!s.ok()) {
      return s;
    }
  }
  if (!slot.status.ok()) return slot.status;
  return methods_[m].get();
}

}  // namespace perceptbench::experiments::retrieval
