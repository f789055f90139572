// The rendered identification of search_perception.h: reference models, the per-view pipeline, the
// per-world cache shared by the worker threads, and the drawn executions of a route.
#include "experiments/families/p09_milp_search/search_perception.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <map>
#include <mutex>
#include <random>

#include "datasets/core/rng.h"
#include "datasets/worlds/surface_textures.h"
#include "experiments/runner/worker_context.h"

namespace perceptbench::experiments::p09 {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr uint16_t kStandIds = 200, kStructureIds = 1000;  // mask ids; candidate i's product is i + 1

// One mesh of the scene with its pose and mask id, uploaded per thread under `key`.
struct SceneMesh {
  std::string key;
  std::shared_ptr<const Mesh> mesh;
  Pose T_world_obj = Pose::Identity();
  uint16_t instance_id = 0;
};

// A product's appearance model: its H-S histogram and the SIFT features of its reference views.
struct TargetModel {
  cv::Mat hist;  // CV_32F hue_bins x saturation_bins, peak scaled to 255
  std::vector<std::vector<cv::KeyPoint>> keypoints;
  std::vector<cv::Mat> descriptors;
};

cv::Mat AsMat(const RgbImage& rgb) {
  return cv::Mat(rgb.height, rgb.width, CV_8UC3, const_cast<uint8_t*>(rgb.data.data())).clone();
}

// Pixels with a reliable hue (S >= min_saturation, V >= min_value) of an HSV image.
cv::Mat HueMask(const cv::Mat& hsv, const PerceptionParams& p) {
  cv::Mat mask;
  cv::inRange(hsv, cv::Scalar(0, p.min_saturation, p.min_value), cv::Scalar(180, 256, 256), mask);
  return mask;
}

const int kChannels[] = {0, 1};
const float kHueRange[] = {0, 180}, kSatRange[] = {0, 256};
const float* kRanges[] = {kHueRange, kSatRange};

Result<TargetModel> MakeTargetModel(const CadModel& product, const std::string& key, const PerceptionParams& p,
                                    WorkerContext& context) {
  TargetModel model;
  const Eigen::Vector3d centre = product.mesh->Bounds().center().cast<double>();
  const int hist_size[] = {p.hue_bins, p.saturation_bins};
  auto sift = cv::SIFT::create();
  RenderOptions options;
  for (int r = 0; r < p.reference_views; ++r) {
    const double a = 2 * kPi * r / p.reference_views;
    const Eigen::Vector3d eye = centre + p.reference_distance_m * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
    PB_ASSIGN_OR_RETURN(RenderedView view,
                        context.RenderCached(key, *product.mesh, CameraIntrinsics::KinectV1(p.width, p.height),
                                             LookAt(eye, centre, Eigen::Vector3d::UnitZ()), options));
    const cv::Mat rgb = AsMat(view.rgb);
    cv::Mat on_object(view.mask.height, view.mask.width, CV_16UC1, view.mask.data.data());
    on_object = on_object > 0;
    cv::Mat hsv;
    cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
    const cv::Mat hist_mask = on_object & HueMask(hsv, p);
    cv::calcHist(&hsv, 1, kChannels, hist_mask, model.hist, 2, hist_size, kRanges, true, r > 0);
    const cv::Rect box = cv::boundingRect(on_object);
    std::vector<cv::KeyPoint> keypoints;
    cv::Mat descriptors, grey;
    if (!box.empty()) {
      cv::cvtColor(rgb(box), grey, cv::COLOR_RGB2GRAY);
      sift->detectAndCompute(grey, on_object(box), keypoints, descriptors);
      for (auto& k : keypoints) k.pt += cv::Point2f(box.x, box.y);
    }
    model.keypoints.push_back(std::move(keypoints));
    model.descriptors.push_back(descriptors);
  }
  if (!model.hist.empty()) cv::normalize(model.hist, model.hist, 0, 255, cv::NORM_MINMAX);
  return model;
}

// Candidate blobs of the target's back-projection, largest first (at most max_candidates).
std::vector<cv::Rect> Candidates(const cv::Mat& rgb, const TargetModel& target, const PerceptionParams& p) {
  std::vector<cv::Rect> out;
  if (target.hist.empty()) return out;
  cv::Mat hsv, back;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  cv::calcBackProject(&hsv, 1, kChannels, target.hist, back, kRanges);
  cv::Mat blobs = (back >= p.backprojection_threshold) & HueMask(hsv, p);
  cv::morphologyEx(blobs, blobs, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(blobs, labels, stats, centroids, 8);
  std::vector<std::pair<int, cv::Rect>> found;
  for (int i = 1; i < n; ++i) {
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (area < p.min_blob_px) continue;
    found.push_back({area, cv::Rect(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                                    stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT))});
  }
  std::stable_sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  const cv::Rect image(0, 0, rgb.cols, rgb.rows);
  for (size_t i = 0; i < found.size() && int(i) < p.max_candidates; ++i) {
    cv::Rect r = found[i].second;
    const int dx = int(std::lround(p.crop_margin * r.width)), dy = int(std::lround(p.crop_margin * r.height));
    out.push_back(cv::Rect(r.x - dx, r.y - dy, r.width + 2 * dx, r.height + 2 * dy) & image);
  }
  return out;
}

// The view's outcome: 1 the target identified on its own pixels, -1 identified off them, 0 not.
int Identify(const cv::Mat& rgb, const cv::Mat& target_pixels, const std::vector<cv::Rect>& candidates,
             const TargetModel& target, const PerceptionParams& p, cv::Ptr<cv::SIFT>& sift) {
  int outcome = 0;
  cv::BFMatcher matcher(cv::NORM_L2);
  for (const cv::Rect& crop : candidates) {
    cv::Mat grey, descriptors;
    std::vector<cv::KeyPoint> keypoints;
    cv::cvtColor(rgb(crop), grey, cv::COLOR_RGB2GRAY);
    sift->detectAndCompute(grey, cv::noArray(), keypoints, descriptors);
    if (int(keypoints.size()) < p.min_inliers) continue;
    for (size_t r = 0; r < target.descriptors.size(); ++r) {
      if (target.descriptors[r].rows < 2) continue;
      std::vector<std::vector<cv::DMatch>> knn;
      matcher.knnMatch(descriptors, target.descriptors[r], knn, 2);
      std::vector<cv::Point2f> from, to;
      for (const auto& m : knn) {
        if (m.size() < 2 || m[0].distance >= p.ratio * m[1].distance) continue;
        from.push_back(target.keypoints[r][m[0].trainIdx].pt);
        to.push_back(keypoints[m[0].queryIdx].pt + cv::Point2f(crop.x, crop.y));
      }
      if (int(from.size()) < p.min_inliers) continue;
      std::vector<uchar> inlier;
      const cv::Mat h = cv::findHomography(from, to, cv::RANSAC, p.ransac_px, inlier);
      if (h.empty()) continue;
      int inliers = 0, on_target = 0;
      for (size_t i = 0; i < inlier.size(); ++i) {
        if (!inlier[i]) continue;
        ++inliers;
        const cv::Point q(int(to[i].x), int(to[i].y));
        on_target += target_pixels.at<uchar>(std::clamp(q.y, 0, rgb.rows - 1), std::clamp(q.x, 0, rgb.cols - 1)) ? 1 : 0;
      }
      if (inliers < p.min_inliers) continue;
      if (2 * on_target >= inliers) return 1;
      outcome = -1;
    }
  }
  return outcome;
}

}  // namespace

Status PerceptionParams::Validate() const {
  if (views_per_viewpoint < 1 || views_per_viewpoint > 1000) return InvalidInput("views_per_viewpoint: in [1, 1000]");
  if (width < 32 || height < 32 || width > 4096 || height > 4096) return InvalidInput("width, height: in [32, 4096] px");
  if (!(camera_height_m > 0 && camera_height_m < 5)) return InvalidInput("camera_height_m: in (0, 5) m");
  if (!(jitter_position_m >= 0 && jitter_yaw_deg >= 0 && jitter_pitch_deg >= 0)) {
    return InvalidInput("jitter_position_m, jitter_yaw_deg, jitter_pitch_deg: >= 0");
  }
  if (reference_views < 1 || !(reference_distance_m > 0)) return InvalidInput("reference_views >= 1, reference_distance_m > 0");
  if (hue_bins < 1 || hue_bins > 180 || saturation_bins < 1 || saturation_bins > 256) {
    return InvalidInput("hue_bins in [1, 180], saturation_bins in [1, 256]");
  }
  if (backprojection_threshold < 1 || backprojection_threshold > 255) return InvalidInput("backprojection_threshold: in [1, 255]");
  if (min_blob_px < 1 || max_candidates < 1) return InvalidInput("min_blob_px, max_candidates: >= 1");
  if (!(ratio > 0 && ratio <= 1)) return InvalidInput("ratio: in (0, 1]");
  if (min_inliers < 4) return InvalidInput("min_inliers: >= 4 (a homography needs four)");
  if (!(ransac_px > 0) || !(crop_margin >= 0)) return InvalidInput("ransac_px > 0, crop_margin >= 0");
  if (executions < 1 || executions > 1000000) return InvalidInput("executions: in [1, 1000000]");
  return Status::Ok();
}

Execution ExecuteRoute(const std::vector<int>& route, const WorldPerception& perception, int executions,
                       uint64_t draw_seed) {
  Execution e;
  const size_t viewpoints = perception.successes.size();
  for (int v : route) e.found_expected += perception.P(v);
  e.p_route_mean = route.empty() ? 0.0 : e.found_expected / route.size();
  Rng rng(draw_seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> draws(viewpoints);
  double sum = 0, sum_sq = 0, all = 0;
  for (int k = 0; k < executions; ++k) {
    for (double& d : draws) d = u(rng);
    int found = 0;
    for (int v : route) found += draws[v] < perception.P(v) ? 1 : 0;
    sum += found;
    sum_sq += double(found) * found;
    all += found == int(route.size()) ? 1 : 0;
  }
  e.found_mean = sum / executions;
  e.found_sd = executions > 1 ? std::sqrt(std::max(0.0, (sum_sq - sum * sum / executions) / (executions - 1))) : 0.0;
  e.all_found = all / executions;
  return e;
}

// ---- the per-world work, shared by the threads that need a world ----

namespace {

// One world's perception in progress: prepared once (building, meshes, reference models), then its
// viewpoints taken one at a time by whichever thread asks next.
struct Job {
  std::mutex mutex;
  std::condition_variable changed;
  bool preparing = false, prepared = false;
  Status status;
  search_worlds::SearchBuilding building;
  std::vector<SceneMesh> scene;
  std::vector<TargetModel> targets;
  std::shared_ptr<WorldPerception> result = std::make_shared<WorldPerception>();
  int next = 0, done = 0;
};

// The world's meshes (textured structure, stands, products) with keys unique to the world's seed.
Result<std::vector<SceneMesh>> SceneOf(const search_worlds::SearchBuilding& sb) {
  const worlds::Building& b = sb.building;
  const std::string prefix = "p09_search/" + std::to_string(b.seed) + "/";
  PB_ASSIGN_OR_RETURN(worlds::TexturedStructure structure,
                      worlds::TextureStructure(b, worlds::SurfaceTextureParams(), StreamSeed(b.seed, "", "surface_textures")));
  std::vector<SceneMesh> scene;
  for (size_t i = 0; i < structure.meshes.size(); ++i) {
    if (structure.meshes[i].triangles.empty()) continue;
    scene.push_back({prefix + "structure_" + std::to_string(i),
                     std::make_shared<const Mesh>(std::move(structure.meshes[i])), Pose::Identity(),
                     uint16_t(kStructureIds + i)});
  }
  int stands = 0;
  for (size_t i = 0; i < b.objects.size(); ++i) {
    const worlds::WorldObject& o = b.objects[i];
    const auto it = std::find(sb.object_of_candidate.begin(), sb.object_of_candidate.end(), int(i));
    const uint16_t id = it == sb.object_of_candidate.end() ? uint16_t(kStandIds + stands++)
                                                           : uint16_t(1 + (it - sb.object_of_candidate.begin()));
    scene.push_back({prefix + o.model_id, b.models.at(o.model_id).mesh, o.T_world_obj, id});
  }
  return scene;
}

Status Prepare(const search_worlds::SearchWorld& world, const search_worlds::SearchBuildingParams& bp,
               const PerceptionParams& p, WorkerContext& context, Job* job) {
  PB_ASSIGN_OR_RETURN(job->building, search_worlds::MakeSearchBuilding(world, bp));
  PB_ASSIGN_OR_RETURN(job->scene, SceneOf(job->building));
  const worlds::Building& b = job->building.building;
  for (int object : job->building.object_of_candidate) {
    PB_RETURN_IF_ERROR(context.stop().Check("p09 perception: reference views"));
    const worlds::WorldObject& o = b.objects[object];
    PB_ASSIGN_OR_RETURN(TargetModel target,
                        MakeTargetModel(b.models.at(o.model_id), "p09_search/" + std::to_string(b.seed) + "/" + o.model_id,
                                        p, context));
    job->targets.push_back(std::move(target));
  }
  const size_t v = world.viewpoints.size();
  job->result->views = p.views_per_viewpoint;
  job->result->successes.assign(v, 0);
  job->result->candidates.assign(v, 0);
  job->result->false_ids.assign(v, 0);
  return Status::Ok();
}

// Camera of view k at viewpoint v: the viewpoint at camera height, looking at the product's centre,
// then jittered (position, yaw about the camera's y axis, pitch about its x axis).
Pose JitteredCamera(const Eigen::Vector2d& viewpoint, const Eigen::Vector3d& target, const PerceptionParams& p,
                    uint64_t jitter_seed) {
  Rng rng(jitter_seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double dx = n01(rng), dy = n01(rng), yaw = n01(rng), pitch = n01(rng);
  const Eigen::Vector3d eye(viewpoint.x() + p.jitter_position_m * dx, viewpoint.y() + p.jitter_position_m * dy,
                            p.camera_height_m);
  Pose T = LookAt(eye, target, Eigen::Vector3d::UnitZ());
  T.linear() = T.linear() * (Eigen::AngleAxisd(p.jitter_yaw_deg * kPi / 180 * yaw, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(p.jitter_pitch_deg * kPi / 180 * pitch, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  return T;
}

// Viewpoint v's views: counts into (successes, candidates, false_ids).
Status PerceiveViewpoint(const search_worlds::SearchWorld& world, const Job& job, const PerceptionParams& p,
                         uint64_t seed, const std::string& world_id, int v, WorkerContext& context, int counts[3]) {
  PB_ASSIGN_OR_RETURN(Renderer * renderer, context.GetRenderer());
  std::vector<RenderItem> items;
  for (const SceneMesh& m : job.scene) {
    PB_ASSIGN_OR_RETURN(MeshHandle handle, context.UploadOnce(m.key, *m.mesh));
    items.push_back({handle, m.T_world_obj, m.instance_id});
  }
  const int object = world.viewpoint_object[v];
  const CameraIntrinsics intrinsics = CameraIntrinsics::KinectV1(p.width, p.height);
  cv::Ptr<cv::SIFT> sift = cv::SIFT::create();
  for (int k = 0; k < p.views_per_viewpoint; ++k) {
    const std::string view_id = std::to_string(v) + "/" + std::to_string(k);
    PB_RETURN_IF_ERROR(context.stop().Check("p09 perception: " + world_id + " view " + view_id));
    const Pose T = JitteredCamera(world.viewpoints[v], job.building.centres[object], p,
                                  StreamSeed(seed, world_id, "jitter/" + view_id));
    PB_ASSIGN_OR_RETURN(RenderedView view, renderer->Render(intrinsics, T, items, RenderOptions()));
    const cv::Mat rgb = AsMat(view.rgb);
    const cv::Mat mask(view.mask.height, view.mask.width, CV_16UC1, view.mask.data.data());
    const cv::Mat target_pixels = mask == double(object + 1);
    const std::vector<cv::Rect> candidates = Candidates(rgb, job.targets[object], p);
    counts[1] += candidates.empty() ? 0 : 1;
    const int outcome = Identify(rgb, target_pixels, candidates, job.targets[object], p, sift);
    counts[0] += outcome == 1 ? 1 : 0;
    counts[2] += outcome == -1 ? 1 : 0;
  }
  return Status::Ok();
}

}  // namespace

struct PerceptionCache::Impl {
  std::mutex mutex;
  std::map<std::string, std::shared_ptr<Job>> jobs;
};

PerceptionCache::PerceptionCache() : impl_(std::make_unique<Impl>()) {}
PerceptionCache::~PerceptionCache() = default;

Result<std::shared_ptr<const WorldPerception>> PerceptionCache::Get(
    const search_worlds::SearchWorld& world, const search_worlds::SearchBuildingParams& building,
    const PerceptionParams& p, uint64_t seed, const std::string& world_id, WorkerContext& context) const {
  std::shared_ptr<Job> job;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    std::shared_ptr<Job>& slot = impl_->jobs[world_id];
    if (!slot) slot = std::make_shared<Job>();
    job = slot;
  }
  std::unique_lock<std::mutex> lock(job->mutex);
  if (!job->prepared && !job->preparing) {
    job->preparing = true;
    lock.unlock();
    const Status prepared = Prepare(world, building, p, context, job.get());
    lock.lock();
    job->status = prepared;
    job->prepared = true;
    job->changed.notify_all();
  }
  job->changed.wait(lock, [&] { return job->prepared; });
  const int viewpoints = static_cast<int>(world.viewpoints.size());
  while (job->status.ok() && job->next < viewpoints) {
    const int v = job->next++;
    lock.unlock();
    int counts[3] = {0, 0, 0};
    const Status seen = PerceiveViewpoint(world, *job, p, seed, world_id, v, context, counts);
    lock.lock();
    if (!seen.ok() && job->status.ok()) job->status = seen;
    job->result->successes[v] = counts[0];
    job->result->candidates[v] = counts[1];
    job->result->false_ids[v] = counts[2];
    ++job->done;
    job->changed.notify_all();
  }
  job->changed.wait(lock, [&] { return !job->status.ok() || job->done == viewpoints; });
  if (!job->status.ok()) return job->status;
  if (!job->scene.empty()) {  // the last one out frees the meshes and models
    job->scene.clear();
    job->targets.clear();
    job->building = {};
  }
  return std::shared_ptr<const WorldPerception>(job->result);
}

}  // namespace perceptbench::experiments::p09
