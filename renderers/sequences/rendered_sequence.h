// Kinect v1 RGB-D sequences rendered along a trajectory through a procedural building (issue 14,
// "Sequences"): a lazy FrameSource (datasets/core/sequence.h). Frame i is rendered by the OSMesa
// renderer when asked for, Kinect noise added (renderers/sensors/kinect_model.h, seeded per frame from
// StreamSeed(seed, trial id, "kinect_noise/<i>")), optionally with a planar laser scan ray cast in the
// building (renderers/sensors/laser_scan.h, StreamSeed(seed, trial id, "laser/<i>")) and wheel
// odometry (datasets/trajectories/odometry_model.h, StreamSeed(seed, trial id, "odometry")).
// The building's structure is drawn textured (worlds::TextureStructure: repeated designs and unique
// panels, SurfaceTextureParams::unique_share) unless `textured` is off (then the structure's label
// colours), and its objects with their vertex colours; a pose's lighting comes from
// RenderedSequenceInput::lighting (worlds::Route::lighting, one per pose), else RenderOptions' defaults.
// Neither changes the depth.
// Renders go through the content cache (datasets/cache) when one is given, before the noise, so the
// trials along the same poses (a run's seeds) render each pose once; a bounded window of the most
// recent frames stays in memory, so a 10,000-frame sequence never does.
//
// Frames: the trajectory is T_world_camera (camera x right, y down, z forward; world z up, metres), as
// worlds::MakeRouteTrajectory makes it. The robot base (x forward, y left, z up, on the floor) carries
// the camera at T_base_camera = translation(camera_x_m, camera_y_m, sensor_height_m) * (camera looking
// along base x, pitched sensor_pitch_deg down), and T_world_base = T_world_camera * T_base_camera^-1.
// For a level route (no roll, the route's height and pitch) the base is then level on the floor; for a
// hand-held route the "base" is the hand-held rig and tilts with it.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/rendered_view.h"
#include "datasets/core/sequence.h"
#include "datasets/core/status.h"
#include "datasets/raycast/ray_caster.h"
#include "datasets/trajectories/odometry_model.h"
#include "datasets/worlds/building.h"
#include "datasets/worlds/surface_textures.h"
#include "renderers/renderer.h"
#include "renderers/sensors/kinect_model.h"
#include "renderers/sensors/laser_scan.h"

namespace perceptbench {

class ContentCache;  // datasets/cache/content_cache.h

/// KinectNoiseParams{} with generator = kXoshiro128Lanes (the sequences' engine, see `kinect` below).
inline KinectNoiseParams SequenceKinectDefaults() {
  KinectNoiseParams k;
  k.generator = KinectNoiseParams::Generator::kXoshiro128Lanes;
  return k;
}

/// What the sensors of a rendered sequence are and where they sit on the robot. No paper gives these:
/// each default says its criterion.
struct RenderedSequenceParams {
  CameraIntrinsics intrinsics = CameraIntrinsics::KinectV1(640, 480);  // Kinect v1 at its native size
  bool kinect_noise = true;     // the Nguyen 2012 model on the depth (off: the exact render)
  // renderers/sensors/kinect_model.h defaults, but for the engine: the lanes engine (8 xoshiro128++
  // lanes and Box-Muller draws, the same N(0, 1), and the model's stages in vectorised float passes,
  // renderers/sensors/kinect_model_simd.h), the same model at ~1/10 of the reference stages' cost a
  // frame (issue 14 asks >= 300 noisy frames/s at 320 x 240). `generator: mt19937_64` in the sequence's
  // kinect params gives the engine of the single-view experiments, `xoshiro256pp_ziggurat` the
  // sequences' earlier one.
  KinectNoiseParams kinect = SequenceKinectDefaults();
  double z_far_m = 20.0;        // renders beyond this are no return; the Kinect's own cutoff (4 m) is in `kinect`
  // The structure textured (the building's look as place recognition meets it: aliasing designs and
  // distinctive panels); seeded by StreamSeed(building seed, "", "surface_textures"), so a building
  // looks the same in every sequence through it.
  bool textured = true;
  worlds::SurfaceTextureParams textures;  // datasets/worlds/surface_textures.h defaults
  // Camera on the base: height and pitch come from the route; this is the horizontal offset (metres,
  // base frame). 0: the camera above the base origin, the mount the route planner's clearance assumes.
  double camera_x_m = 0.0;
  double camera_y_m = 0.0;
  bool laser = false;           // a planar scan per frame
  LaserScanParams laser_params; // Hokuyo UTM-30LX (renderers/sensors/laser_scan.h)
  // Laser on the base (metres, degrees, base frame). 0.3 m high: inside the occupancy grid's height band
  // (OccupancyGridOptions z 0.1-2.0 m), so the scan sees what the map shows; level, facing forward.
  double laser_x_m = 0.0;
  double laser_y_m = 0.0;
  double laser_height_m = 0.3;
  double laser_yaw_deg = 0.0;
  bool odometry = false;        // wheel odometry per frame
  OdometryNoiseParams odometry_noise;  // ROS amcl's defaults (datasets/trajectories/odometry_model.h)
  // Frames kept in memory (most recent first out): 4 covers a method that looks back a few frames
  // (frame-to-frame odometry needs 1) at ~2 MB a frame at 640 x 480.
  int window_frames = 4;
  // Keep the render's truth images of each frame (RenderedSequence::Truth): off by default, a
  // sequence frame is what the sensor gives.
  bool truth_images = false;

  /// Ok, or InvalidInput whose message starts with the bad key.
  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("intrinsics", intrinsics);
    f("kinect_noise", kinect_noise);
    f("kinect", kinect);
    f("z_far_m", z_far_m);
    f("textured", textured);
    f("textures", textures);
    f("camera_x_m", camera_x_m);
    f("camera_y_m", camera_y_m);
    f("laser", laser);
    f("laser_params", laser_params);
    f("laser_x_m", laser_x_m);
    f("laser_y_m", laser_y_m);
    f("laser_height_m", laser_height_m);
    f("laser_yaw_deg", laser_yaw_deg);
    f("odometry", odometry);
    f("odometry_noise", odometry_noise);
    f("window_frames", window_frames);
    f("truth_images", truth_images);
  }
};

/// The camera's mount from the route: sensor height above the floor and pitch below the horizontal
/// (worlds::RouteParams::sensor_height_m / sensor_pitch_deg).
struct CameraMount {
  double height_m = 1.0;
  double pitch_deg = 0.0;
};

/// T_base_camera for a mount and the params' horizontal offset (see the file comment).
Pose BaseToCamera(const CameraMount& mount, const RenderedSequenceParams& params);
/// T_base_laser of the params.
Pose BaseToLaser(const RenderedSequenceParams& params);

/// An object drawn into one frame only (a clutter box placed for that view, worlds::OffAxisBox), with
/// instance id 2 + its index in the frame's list in FrameTruth::mask (the building is 1).
struct FrameObject {
  std::shared_ptr<const Mesh> mesh;
  Pose T_world_obj = Pose::Identity();  // model frame -> world frame
};

/// Where a rendered sequence's frames come from and what seeds them.
struct RenderedSequenceInput {
  std::shared_ptr<const worlds::Building> building;
  Trajectory T_world_camera;  // one frame per pose, in increasing time (the sequence's ground truth)
  CameraMount mount;
  uint64_t seed = 0;          // the experiment's seed
  std::string trial_id;       // the trial's stable id (streams are StreamSeed(seed, trial_id, ...))
  std::string name = "rendered_sequence";  // FrameSource::Name()
  /// The lighting of every pose (index-aligned with T_world_camera, as worlds::Route::lighting), or
  /// empty: RenderOptions' default light on every frame.
  std::vector<LightingParams> lighting;
  /// Objects of each pose's frame alone (index-aligned with T_world_camera), or empty: none.
  std::vector<std::vector<FrameObject>> frame_objects;
};

/// The render's truth of one frame (RenderedSequenceParams::truth_images), at the frame's depth
/// pixels (with Kinect noise: each pixel's source, cleared where the depth was dropped).
struct FrameTruth {
  size_t index = 0;
  MaskImage mask;       // instance ids: 0 none, 1 the building, 2 + k the frame's k-th FrameObject
  NormalImage normals;  // exact unit normals, camera frame, 3 channels; 0 where there is no return
};

class RenderedSequence : public FrameSource {
 public:
  /// Validates the params and the trajectory (non-empty, increasing times, finite poses), uploads the
  /// building's mesh, builds the laser's ray caster and the odometry when enabled. `renderer`: a
  /// renderer of the calling thread to draw with (borrowed; it must outlive the sequence), or nullptr
  /// to create an OSMesa renderer of its own. `cache`: the render cache (borrowed), or nullptr.
  static Result<std::unique_ptr<RenderedSequence>> Create(RenderedSequenceInput input, const RenderedSequenceParams& params,
                                                          Renderer* renderer = nullptr, ContentCache* cache = nullptr);
  ~RenderedSequence() override;

  std::string Name() const override { return input_.name; }
  size_t size() const override { return input_.T_world_camera.size(); }
  /// Frame i: from the in-memory window, else its render from the cache or the renderer (stored in
  /// the cache), with the noise drawn on it.
  /// The same frame is bit-identical whichever way it comes.
  Result<SequenceFrame> Frame(size_t i) override;
  const Trajectory& GroundTruth() const override { return input_.T_world_camera; }
  /// Frame i's truth images, from the window or as Frame(i) gets them. kInvalidInput without
  /// params.truth_images, or i out of range.
  Result<FrameTruth> Truth(size_t i);

  /// T_world_base at every frame (ground truth of the base; index-aligned with the frames).
  const Trajectory& BaseGroundTruth() const { return base_truth_; }
  /// Renders of the cache this sequence took (0 without a cache), and renders it drew itself.
  uint64_t cache_hits() const { return cache_hits_; }
  uint64_t renders() const { return renders_; }

 private:
  RenderedSequence(RenderedSequenceInput input, const RenderedSequenceParams& params);
  Result<RenderedView> View(size_t i);
  Result<RenderedView> Render(size_t i);  // the renderer's view of frame i, before the noise
  std::string CacheKeyOf(size_t i) const;
  RenderOptions OptionsOf(size_t i) const;
  Status UploadBuilding(const Mesh& building_mesh);

  RenderedSequenceInput input_;
  RenderedSequenceParams params_;
  std::unique_ptr<Renderer> own_renderer_;
  Renderer* renderer_ = nullptr;
  ContentCache* cache_ = nullptr;
  std::vector<MeshHandle> meshes_;        // what every frame draws: the structure's meshes, the objects
  std::vector<std::string> mesh_digests_;  // MeshDigest of each (cache keys; filled with a cache only)
  std::optional<RayCaster> laser_scene_;
  Pose T_base_camera_ = Pose::Identity(), T_base_laser_ = Pose::Identity();
  Trajectory base_truth_, odometry_;
  std::deque<SequenceFrame> window_;  // most recent last
  std::deque<FrameTruth> truth_window_;  // with truth_images: the same frames' truth
  uint64_t cache_hits_ = 0, renders_ = 0;
};

}  // namespace perceptbench
