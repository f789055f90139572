#include "renderers/sequences/rendered_sequence.h"

#include <cmath>
#include <string>
#include <utility>

#include "build_info.h"
#include "datasets/cache/cache_key.h"
#include "datasets/cache/content_cache.h"
#include "datasets/cache/view_codec.h"
#include "datasets/core/param_checks.h"
#include "datasets/core/params_codec.h"
#include "datasets/core/rng.h"
#include "datasets/worlds/building_export.h"
#include "renderers/osmesa/osmesa_renderer.h"

namespace perceptbench {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

Status ValidateTrajectory(const Trajectory& trajectory) {
  if (trajectory.empty()) return InvalidInput("trajectory: no poses (a sequence needs at least one frame)");
  for (size_t k = 0; k < trajectory.size(); ++k) {
    const StampedPose& p = trajectory[k];
    const std::string at = "trajectory: pose " + std::to_string(k) + ": ";
    if (!std::isfinite(p.timestamp_s) || !p.translation.allFinite() || !p.rotation.coeffs().allFinite()) {
      return InvalidInput(at + "not finite");
    }
    if (std::abs(p.rotation.norm() - 1.0) > 1e-3) return InvalidInput(at + "quaternion is not unit");
    if (k > 0 && !(p.timestamp_s > trajectory[k - 1].timestamp_s)) {
      return InvalidInput(at + "timestamp is not after the previous pose's");
    }
  }
  return Status::Ok();
}

Status ValidateLighting(const std::vector<LightingParams>& lighting, size_t poses) {
  if (lighting.empty()) return Status::Ok();
  if (lighting.size() != poses) {
    return InvalidInput("lighting: " + std::to_string(lighting.size()) + " entries for " + std::to_string(poses) +
                        " poses (one per pose, or none)");
  }
  for (size_t k = 0; k < lighting.size(); ++k) {
    PB_RETURN_IF_ERROR(lighting[k].Validate().WithContext("lighting[" + std::to_string(k) + "]"));
  }
  return Status::Ok();
}

Status ValidateFrameObjects(const std::vector<std::vector<FrameObject>>& objects, size_t poses) {
  if (objects.empty()) return Status::Ok();
  if (objects.size() != poses) {
    return InvalidInput("frame_objects: " + std::to_string(objects.size()) + " lists for " + std::to_string(poses) +
                        " poses (one per pose, or none)");
  }
  for (size_t k = 0; k < objects.size(); ++k) {
    if (objects[k].size() > 65533) return InvalidInput("frame_objects[" + std::to_string(k) + "]: too many objects");
    for (const FrameObject& o : objects[k]) {
      if (o.mesh == nullptr) return InvalidInput("frame_objects[" + std::to_string(k) + "]: an object without a mesh");
    }
  }
  return Status::Ok();
}

RenderOptions SequenceRenderOptions(const RenderedSequenceParams& p) {
  RenderOptions options;
  options.rgb = true;
  options.mask = p.truth_images;
  options.normals = p.kinect_noise || p.truth_images;  // the noise model's incidence angles, or truth
  options.z_far_m = p.z_far_m;
  return options;
}

}  // namespace

Status RenderedSequenceParams::Validate() const {
  if (intrinsics.width < 8 || intrinsics.height < 8) return InvalidInput("intrinsics: at least 8 x 8 pixels");
  PB_RETURN_IF_ERROR(params::RequireGreater("intrinsics.fx", intrinsics.fx, 0.0));
  PB_RETURN_IF_ERROR(params::RequireGreater("intrinsics.fy", intrinsics.fy, 0.0));
  PB_RETURN_IF_ERROR(params::RequireFinite("intrinsics.cx", intrinsics.cx));
  PB_RETURN_IF_ERROR(params::RequireFinite("intrinsics.cy", intrinsics.cy));
  PB_RETURN_IF_ERROR(params::Nested("kinect", kinect.Validate()));
  PB_RETURN_IF_ERROR(params::RequireInRange("z_far_m", z_far_m, 0.1, 1000.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("camera_x_m", camera_x_m, -10.0, 10.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("camera_y_m", camera_y_m, -10.0, 10.0));
  PB_RETURN_IF_ERROR(params::Nested("laser_params", laser_params.Validate()));
  PB_RETURN_IF_ERROR(params::RequireInRange("laser_x_m", laser_x_m, -10.0, 10.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("laser_y_m", laser_y_m, -10.0, 10.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("laser_height_m", laser_height_m, 0.0, 10.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("laser_yaw_deg", laser_yaw_deg, -180.0, 180.0));
  PB_RETURN_IF_ERROR(params::Nested("odometry_noise", odometry_noise.Validate()));
  PB_RETURN_IF_ERROR(params::Nested("textures", textures.Validate()));
  if (window_frames < 1 || window_frames > 1000) return InvalidInput("window_frames: must be in [1, 1000]");
  return Status::Ok();
}

Pose BaseToCamera(const CameraMount& mount, const RenderedSequenceParams& params) {
  // Camera axes in the base frame at zero pitch: x right = -y, y down = -z, z forward = +x.
  Eigen::Matrix3d level;
  level << 0, 0, 1,  //
      -1, 0, 0,      //
      0, -1, 0;
  Pose T = Pose::Identity();
  // Pitching down turns base +x towards -z: a positive rotation about base +y.
  T.linear() = Eigen::AngleAxisd(mount.pitch_deg * kDegToRad, Eigen::Vector3d::UnitY()).toRotationMatrix() * level;
  T.translation() = Eigen::Vector3d(params.camera_x_m, params.camera_y_m, mount.height_m);
  return T;
}

Pose BaseToLaser(const RenderedSequenceParams& params) {
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(params.laser_yaw_deg * kDegToRad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(params.laser_x_m, params.laser_y_m, params.laser_height_m);
  return T;
}

RenderedSequence::RenderedSequence(RenderedSequenceInput input, const RenderedSequenceParams& params)
    : input_(std::move(input)), params_(params) {}

RenderedSequence::~RenderedSequence() = default;

Result<std::unique_ptr<RenderedSequence>> RenderedSequence::Create(RenderedSequenceInput input,
                                                                   const RenderedSequenceParams& params,
                                                                   Renderer* renderer, ContentCache* cache) {
  PB_RETURN_IF_ERROR(params.Validate());
  if (input.building == nullptr) return InvalidInput("rendered sequence: no building");
  PB_RETURN_IF_ERROR(ValidateTrajectory(input.T_world_camera));
  PB_RETURN_IF_ERROR(params::RequireInRange("mount.height_m", input.mount.height_m, 0.0, 10.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("mount.pitch_deg", input.mount.pitch_deg, -90.0, 90.0));
  PB_RETURN_IF_ERROR(ValidateLighting(input.lighting, input.T_world_camera.size()));
  PB_RETURN_IF_ERROR(ValidateFrameObjects(input.frame_objects, input.T_world_camera.size()));
  std::unique_ptr<RenderedSequence> s(new RenderedSequence(std::move(input), params));
  if (renderer == nullptr) {
    PB_ASSIGN_OR_RETURN(s->own_renderer_, CreateOsmesaRenderer());
    renderer = s->own_renderer_.get();
  }
  s->renderer_ = renderer;
  s->cache_ = cache;
  const Mesh mesh = worlds::BuildingMesh(*s->input_.building);
  PB_RETURN_IF_ERROR(s->UploadBuilding(mesh));
  s->T_base_camera_ = BaseToCamera(s->input_.mount, params);
  s->T_base_laser_ = BaseToLaser(params);
  const Pose T_camera_base = s->T_base_camera_.inverse();
  for (const StampedPose& p : s->input_.T_world_camera) {
    s->base_truth_.push_back(StampedPose::FromPose(p.timestamp_s, p.pose() * T_camera_base));
  }
  if (params.laser) {
    PB_ASSIGN_OR_RETURN(RayCaster scene, RayCaster::Build({{&mesh, Pose::Identity()}}, {1}));
    s->laser_scene_.emplace(std::move(scene));
  }
  if (params.odometry) {
    const uint64_t odometry_seed = StreamSeed(s->input_.seed, s->input_.trial_id, "odometry");
    s->odometry_ = SimulateOdometry(s->base_truth_, params.odometry_noise, odometry_seed, /*forward_is_z=*/false);
  }
  return s;
}

// The structure as textured meshes (or the label-coloured structure) and the objects, each uploaded
// once; `building_mesh` is BuildingMesh (everything, untextured).
Status RenderedSequence::UploadBuilding(const Mesh& building_mesh) {
  std::vector<Mesh> meshes;
  if (params_.textured) {
    const worlds::Building& b = *input_.building;
    PB_ASSIGN_OR_RETURN(worlds::TexturedStructure structure,
                        worlds::TextureStructure(b, params_.textures, StreamSeed(b.seed, "", "surface_textures")));
    for (Mesh& m : structure.meshes) {
      if (!m.triangles.empty()) meshes.push_back(std::move(m));
    }
    Mesh objects = worlds::ObjectsMesh(b);
    if (!objects.triangles.empty()) meshes.push_back(std::move(objects));
  } else {
    meshes.push_back(building_mesh);
  }
  for (const Mesh& m : meshes) {
    PB_ASSIGN_OR_RETURN(const MeshHandle handle, renderer_->Upload(m));
    meshes_.push_back(handle);
    if (cache_ != nullptr) mesh_digests_.push_back(MeshDigest(m));
  }
  return Status::Ok();
}

RenderOptions RenderedSequence::OptionsOf(size_t i) const {
  RenderOptions options = SequenceRenderOptions(params_);
  if (!input_.lighting.empty()) input_.lighting[i].ApplyTo(&options);
  return options;
}

// Everything the render of frame i (before the Kinect noise) depends on: the building (its meshes'
// digests, which its params and seed determine, and those too), the camera pose and render options
// (with the frame's lighting), the frame's objects, the frame's index, the renderer and the harness
// version. Not the trial's noise seed: trials along the same poses (the seeds of one run) share it.
std::string RenderedSequence::CacheKeyOf(size_t i) const {
  CacheKey key;
  key.model_digests = mesh_digests_;
  std::vector<CanonicalRenderItem> items;
  for (const std::string& digest : mesh_digests_) items.push_back({digest, Pose::Identity(), 1});
  if (!input_.frame_objects.empty()) {
    for (size_t k = 0; k < input_.frame_objects[i].size(); ++k) {
      const FrameObject& o = input_.frame_objects[i][k];
      const std::string digest = MeshDigest(*o.mesh);
      key.model_digests.push_back(digest);
      items.push_back({digest, o.T_world_obj, uint16_t(2 + k)});
    }
  }
  key.render_params = CanonicalRenderRequest(params_.intrinsics, input_.T_world_camera[i].pose(), items, OptionsOf(i));
  key.renderer_version = renderer_->Description() + "; perceptbench " PB_VERSION;
  key.extra = {{"kind", "rendered_sequence_render"},
               {"building", params::ToJson(input_.building->params).dump() + " seed " + std::to_string(input_.building->seed)},
               {"frame_index", std::to_string(i)}};
  return key.Hex();
}

Result<RenderedView> RenderedSequence::Render(size_t i) {
  std::vector<RenderItem> items;
  for (const MeshHandle mesh : meshes_) items.push_back(RenderItem{mesh, Pose::Identity(), 1});
  if (!input_.frame_objects.empty()) {
    // Uploaded when the frame is rendered (a cache hit needs none); a few boxes a frame.
    for (size_t k = 0; k < input_.frame_objects[i].size(); ++k) {
      const FrameObject& o = input_.frame_objects[i][k];
      PB_ASSIGN_OR_RETURN(const MeshHandle handle, renderer_->Upload(*o.mesh));
      items.push_back(RenderItem{handle, o.T_world_obj, uint16_t(2 + k)});
    }
  }
  PB_ASSIGN_OR_RETURN(RenderedView view,
                      renderer_->Render(params_.intrinsics, input_.T_world_camera[i].pose(), items, OptionsOf(i)));
  ++renders_;
  return view;
}

// The render of frame i comes from the cache when it holds it (rendered and stored otherwise); the
// noise is drawn after, so a frame is bit-identical whichever way its render came (the codec is
// lossless).
Result<RenderedView> RenderedSequence::View(size_t i) {
  std::optional<RenderedView> rendered;
  std::string key;
  if (cache_ != nullptr) {
    key = CacheKeyOf(i);
    PB_ASSIGN_OR_RETURN(std::optional<std::string> bytes, cache_->Get(key));
    if (bytes) {
      Result<RenderedView> cached = DeserializeRenderedView(*bytes);
      if (cached.ok()) {
        ++cache_hits_;
        rendered = std::move(cached).value();
      }
    }
  }
  if (!rendered) {
    PB_ASSIGN_OR_RETURN(rendered, Render(i));
    if (cache_ != nullptr) PB_RETURN_IF_ERROR(cache_->Put(key, SerializeRenderedView(*rendered)));
  }
  RenderedView view = std::move(*rendered);
  if (params_.kinect_noise) {
    const uint64_t seed = StreamSeed(input_.seed, input_.trial_id, "kinect_noise/" + std::to_string(i));
    PB_ASSIGN_OR_RETURN(view, ApplyKinectNoise(view, params_.kinect, seed));
  }
  if (!params_.truth_images) {
    view.mask = MaskImage();  // a sequence frame carries depth and colour only
    view.normals = NormalImage();
  }
  return view;
}

Result<SequenceFrame> RenderedSequence::Frame(size_t i) {
  if (i >= size()) return InvalidInput(Name() + ": frame " + std::to_string(i) + " out of range");
  for (const SequenceFrame& f : window_) {
    if (f.index == i) return f;
  }
  PB_ASSIGN_OR_RETURN(RenderedView view, View(i));
  SequenceFrame frame;
  frame.index = i;
  frame.timestamp_s = input_.T_world_camera[i].timestamp_s;
  frame.intrinsics = params_.intrinsics;
  frame.depth = std::move(view.depth);
  frame.rgb = std::move(view.rgb);
  frame.T_base_camera = T_base_camera_;
  frame.T_base_laser = T_base_laser_;
  if (laser_scene_) {
    const uint64_t seed = StreamSeed(input_.seed, input_.trial_id, "laser/" + std::to_string(i));
    PB_ASSIGN_OR_RETURN(LaserScan scan, ScanLaser(*laser_scene_, base_truth_[i].pose() * T_base_laser_,
                                                  params_.laser_params, seed));
    frame.laser = std::move(scan);
  }
  if (!odometry_.empty()) frame.odometry = odometry_[i].pose();
  window_.push_back(frame);
  while (window_.size() > static_cast<size_t>(params_.window_frames)) window_.pop_front();
  if (params_.truth_images) {
    truth_window_.push_back(FrameTruth{i, std::move(view.mask), std::move(view.normals)});
    while (truth_window_.size() > static_cast<size_t>(params_.window_frames)) truth_window_.pop_front();
  }
  return frame;
}

Result<FrameTruth> RenderedSequence::Truth(size_t i) {
  if (!params_.truth_images) return InvalidInput(Name() + ": truth images are off (truth_images)");
  for (int pass = 0; pass < 2; ++pass) {
    for (const FrameTruth& t : truth_window_) {
      if (t.index == i) return t;
    }
    // Frame(i) renders or reads it (a frame still in the window is rendered again only if its truth
    // left the window first, which the equal window sizes rule out).
    PB_RETURN_IF_ERROR(Frame(i).status());
  }
  return InternalError(Name() + ": frame " + std::to_string(i) + "'s truth is not in the window");
}

}  // namespace perceptbench
