// The p15 object database stand-in (paper Sec. VI-C, Fig. 1: 63 household objects scanned by a
// Kinect on a robot head while a turntable rotates them in 15 degree steps): procedural household
// models, YCB meshes (/work/shared/data/ycb through FindDataPath) and look-alikes that differ from
// another object only in colour (a permutation of the RGB channels of its vertex colours and texture,
// so the pattern is kept and only the hues change: "different brands of milk boxes", Table III note).
//
// Model frame of every object: metres, bounding-box centre at the origin, +z up (the procedural
// library's and the re-oriented YCB meshes' upright pose).
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <memory>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "datasets/mesh.h"
#include "datasets/mesh_folder/mesh_folder.h"
#include "experiments/runner/worker_context.h"
#include "experiments/spec/config_node.h"

namespace perceptbench::experiments::p15 {

struct LookalikeSpec {
  std::string base;         // id of an object listed before it
  std::string permutation;  // a permutation of "rgb" other than "rgb", e.g. "gbr": new r = old g, ...
};

/// The `database:` block.
struct DatabaseSpec {
  std::vector<std::string> procedural_categories;  // procedural CAD categories (cad_library.h)
  int procedural_variants = 3;                     // variants 0..n-1 of each: ids "<category>_<vv>"
  std::vector<std::string> ycb;                    // YCB folder names, e.g. YcbMustardBottle
  std::shared_ptr<const MeshFolder> folder;        // kind mesh_folder: the user's models (ids from the folder)
  std::vector<LookalikeSpec> lookalikes;           // ids "<base>_<permutation>"
  std::vector<std::string> ids;                    // every object id the spec names, in build order
};
/// Reads {procedural: {categories, variants}, ycb: [..], lookalikes: [{base, permutation}]} or, for the
/// user's models, {kind: mesh_folder, path: FOLDER, lookalikes: [..]} (kit/mesh_folder_dataset.h). A YCB
/// name that is not a folder of <data root>/ycb (when that exists) is an error at its list element.
Status ReadDatabaseSpec(const ConfigNode& node, DatabaseSpec* spec);

struct DatabaseObject {
  std::string id;      // class label (the paper classifies object instances)
  std::string source;  // "procedural:mug:1", "ycb:YcbMustardBottle", "lookalike:mug_01:gbr"
  std::shared_ptr<const Mesh> mesh;
};

/// Builds the objects in spec order (procedural, ycb, mesh folder, lookalikes). Without the YCB data (no
/// <data root>/ycb) the YCB objects are left out and named in *notes (the experiment runs on the rest); a
/// YCB mesh missing from a YCB folder that exists (IoError naming it) or a malformed one is an error.
Result<std::vector<DatabaseObject>> BuildDatabase(const DatabaseSpec& spec, uint64_t seed, std::vector<std::string>* notes);

/// The turntable acquisition (paper Sec. VI-C1): a Kinect at `radius_m` from the object centre,
/// `elevation_deg` above its horizontal plane (a robot-head viewpoint), the object turned by step_deg.
struct TurntableSpec {
  double step_deg = 15.0;      // paper: 15 degree steps -> 24 views per object
  double elevation_deg = 40.0; // not given; a PR2 head ~0.5 m above a table top at ~0.8 m (a choice)
  double radius_m = 0.8;       // not given; chosen so views have a few thousand points (paper Table I: 4632)
  int width = 640, height = 480;  // Kinect v1 resolution
  std::string noise = "kinect";   // kinect (Nguyen 2012 model) | none
  // Colour camera noise: kinect (kinect_rgb_model.h at its default KinectRgbParams: shot and read noise
  // on a GRBG mosaic, bilinear demosaicing) | none (the render's noise-free colour).
  std::string rgb_noise = "none";
  int ViewCount() const;
  /// Names the bad field.
  Status Validate() const;
};
/// Reads {step_deg, elevation_deg, radius_m, width, height, noise, rgb_noise}.
Status ReadTurntableSpec(const ConfigNode& node, TurntableSpec* spec);

using Cloud = pcl::PointCloud<pcl::PointXYZRGB>;

/// View `view` (0-based, yaw = view * step_deg) of `object` alone, rendered (through the worker's
/// render cache), Kinect noise from StreamSeed(seed, stream_id, "kinect_noise") and colour noise from
/// StreamSeed(seed, stream_id, "kinect_rgb_noise"), returned as the
/// unorganized cloud of its valid points in the camera frame (x right, y down, z forward, metres).
Result<Cloud::Ptr> RenderTurntableView(WorkerContext& context, const DatabaseObject& object, const TurntableSpec& spec,
                                       int view, uint64_t seed, const std::string& stream_id);

/// Light colour / intensity as a post-render illumination model (paper Table III (d) "altered
/// lighting"): the OSMesa renderer shades Lambertian, rgb = albedo * (ambient + (1 - ambient) max(0, n.-l))
/// with a white light, so a light of colour c and intensity k gives exactly rgb * c * k (clamped to
/// 255). Direction and ambient are RenderOptions fields; colour and intensity are applied here.
void ApplyLightColour(const float colour[3], float intensity, RgbImage* rgb);

}  // namespace perceptbench::experiments::p15
