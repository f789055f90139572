// Stand-in data of paper p03 ("Can a 3D classifier be trained without field samples?", Sec. V):
//
//  * "Field" segments: procedural urban objects of the seven classes placed along a straight street,
//    scanned from a vehicle driving along it by the HDL-64E model (renderers/sensors/lidar_model.h) at
//    3-40 m, segmented by ray-hit instance id (the ground is segmented away, its height z = 0 is known).
//    Stands in for the paper's hand-labelled Velodyne segments (car 134, pedestrian 47, tree 51,
//    building 13, trunk 32, pole 50, traffic sign 47 = 374).
//  * "CAD" templates: separate model instances (another generator seed, a per-class style bias) scanned
//    alone (no occlusion, no ground) by a clean, dense virtual range sensor from 8 equally spaced yaw
//    angles and voxel down-sampled (Fig. 2, Table VII: car 8, pedestrian 16, tree 2, building 8,
//    trunk 3, pole 2, traffic sign 4 = 43). A DomainGap in [0, 1] per component (shape, density, noise)
//    moves the templates from "drawn like the field data" (0) to the clean CAD domain (1).
//
// Frames: world z up, ground at z = 0, the street along +x with the vehicle on y = 0. Every segment's
// cloud is in its scan's sensor frame (x forward, y left, z up, metres); T_world_sensor is a pure
// translation (the vehicle drives along +x), so world = sensor + T_world_sensor.translation().
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/status.h"
#include "datasets/mesh.h"
#include "methods/api/sample.h"
#include "renderers/sensors/lidar_model.h"

namespace perceptbench::p03 {

/// The paper's seven classes in its table order (Sec. V-A); "building" is a facade section.
const std::vector<std::string>& UrbanClasses();

/// Sec. V-A class counts of the labelled Velodyne segments (374 in total).
std::map<std::string, int> PaperFieldCounts();

/// How many CAD models a class has and how many of the 8 yaw scans of each are kept as templates.
struct TemplateRecipe {
  int models = 1;
  int views = 1;
};
/// Table VII (43 templates): car 1x8, pedestrian 2x8, tree 2x1, building 1x8, trunk 3x1, pole 2x1,
/// traffic sign 4x1. The paper gives only the per-class totals and says the selection was manual; the
/// split into models x views is ours (8 views where the object has a front, 1 where it is nearly
/// rotation symmetric, as the paper describes for trees).
std::map<std::string, TemplateRecipe> PaperTemplateRecipes();

/// The yaw indices (of `yaw_count`) kept for model `model` of a recipe: `views` indices evenly spread,
/// the start shifted per model so the models of a class cover different sides (the deterministic rule
/// that replaces the paper's manual choice).
std::vector<int> KeptYaws(const TemplateRecipe& recipe, int model, int yaw_count);

/// One labelled segment or template.
struct Segment {
  std::string id;        // field "car_017"; template "cad/car_00/yaw_3"
  std::string label;     // one of UrbanClasses()
  std::string model_id;  // the mesh it was scanned from
  pcl::PointCloud<pcl::PointXYZRGB>::Ptr cloud;  // sensor frame, metres, finite points only
  Pose T_world_sensor = Pose::Identity();        // translation only (see the file comment)
  double ground_z_m = 0.0;                       // world z of the ground under the object
  double distance_m = 0.0;                       // horizontal sensor -> object centre, metres
  int yaw_index = -1;                            // templates: which of the yaw scans; field: -1
};

/// The Sample a classifier receives: cloud, T_world_sensor, ground_z_m, id and seed.
Sample ToSample(const Segment& segment, uint64_t seed);

/// An urban model: a procedural CAD library model (datasets/procedural/cad_library.h) for car,
/// pedestrian, tree, trunk, pole and traffic_sign; for building a facade section (wall with window
/// frames, sills, pilasters and cornice, 4-12 m wide, 3-9 m tall; the paper's buildings are "small
/// segmented sections of" walls). Model frame as the CAD library: centred, +z up, front at +x.
Result<CadModel> MakeUrbanModel(const std::string& label, int variant, uint64_t seed);

struct FieldParams {
  std::map<std::string, int> class_counts = PaperFieldCounts();  // Sec. V-A
  double min_distance_m = 3.0;   // horizontal sensor -> object distance range (issue 7)
  double max_distance_m = 40.0;
  double sensor_height_m = 1.73;  // HDL-64E on a car roof (KITTI); not given by p03
  double scan_spacing_m = 1.0;    // vehicle positions along the street: 10 Hz at 36 km/h (a choice)
  // Per-instance anisotropic size variation (x, y, z scale in [1 - v, 1 + v]) on top of the
  // generator's own seeded variants: the "wide shape variety" of field objects (a choice).
  double shape_variety = 0.15;
  double min_gap_m = 1.0;  // free space between neighbouring footprints along one side of the street
  double max_gap_m = 6.0;
  int min_segment_points = 30;  // a scan giving fewer object points is replaced by a nearer one
  LidarParams lidar;            // HDL-64E model, 2 cm range noise (the model's defaults)
  Status Validate() const;      // names the bad field
};

/// All field segments, in class order (UrbanClasses) then instance order; ids "<label>_<NNN>".
/// Deterministic for (params, seed).
Result<std::vector<Segment>> MakeFieldSegments(const FieldParams& params, uint64_t seed);

/// Size of the field-vs-CAD gap per component, each in [0, 1]: 0 = the templates are drawn like the
/// field data, 1 = the clean CAD domain.
struct DomainGap {
  double shape = 1.0;    // per-class style bias of the CAD models: scale 1 + shape * b_c
  double density = 1.0;  // scanner step: geometric blend of the HDL-64E steps (0) and dense_step_deg (1)
  double noise = 1.0;    // template range noise sigma = field sigma * (1 - noise)
};

struct CadTemplateParams {
  std::map<std::string, TemplateRecipe> recipes = PaperTemplateRecipes();  // Table VII
  int yaw_count = 8;              // Fig. 2: eight equally separated yaw angles
  double distance_m = 10.0;       // sensor -> model centre, horizontal; not given by p03 (a choice)
  double sensor_height_m = 1.73;  // as the field scanner
  double dense_step_deg = 0.1;    // clean scanner step (azimuth and elevation) at density gap 1; a choice
  double field_azimuth_step_deg = 0.1728;   // HDL-64E azimuth step (lidar_model.h)
  double field_elevation_step_deg = 0.425;  // HDL-64E mean ring spacing: 26.8 deg / 63
  double field_noise_sigma_m = 0.02;        // the field scanner's range noise
  // Largest per-class systematic size offset of the CAD models at shape gap 1 (each axis scaled by
  // 1 + gap.shape * b, b uniform in [-style_bias, style_bias], drawn once per class and axis): the web
  // models are another "style" than the local objects. A choice: the paper's models are not released.
  double style_bias = 0.2;
  double voxel_m = 0.05;  // pcl::VoxelGrid leaf of the "down-sampled" range images (Fig. 2); a choice
  DomainGap gap;
  Status Validate() const;
};

/// Every template, class order then model then kept yaw. Deterministic for (params, seed).
Result<std::vector<Segment>> MakeCadTemplates(const CadTemplateParams& params, uint64_t seed);

}  // namespace perceptbench::p03
