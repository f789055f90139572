// Rotating multi-beam LIDAR like a Velodyne HDL-64E (the sensor of paper p03), simulated by ray
// casting against the scene with the CPU BVH (datasets/raycast).
//
// Sensor frame: x forward, y left, z up (Velodyne/ROS convention), metres; the rotation axis is z.
// Azimuth is measured from +x towards +y (counter-clockwise seen from above), degrees in [0, 360).
// Rings: ring 0 is the lowest beam, ring 63 the highest (ROS velodyne_pointcloud convention).
// Every beam starts at the sensor origin (the ~cm laser offsets of a real unit are ignored).
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/status.h"
#include "datasets/raycast/ray_caster.h"

namespace perceptbench {

struct LidarParams {
  enum class BeamLayout {
    // 64 beams, two blocks of 32 with uniform spacing inside each block: upper +2.0 to -8.33 deg
    // (1/3 deg spacing), lower -8.83 to -24.8 deg (~0.515 deg). An approximation of the HDL-64E S2
    // data sheet (26.8 deg vertical field of view, +2 to -24.8 deg; upper block ~1/3 deg, lower ~1/2 deg).
    kHdl64eUniformBlocks,
    // The per-laser vertical and rotational corrections of a real HDL-64E, from the calibration file
    // published in ros-drivers/velodyne, velodyne_pointcloud/params/64e_utexas.yaml (vert_correction,
    // rot_correction; +2.02 to -24.71 deg). Distance corrections and laser offsets are not applied.
    kHdl64eUtexasCalibration,
    // `custom_elevations_deg`, no azimuth offsets.
    kCustom,
  };
  BeamLayout layout = BeamLayout::kHdl64eUniformBlocks;
  std::vector<double> custom_elevations_deg;  // kCustom only; any order, 1 to 65535 beams

  // 0.1728 deg = BlenSor's HDL-64E default at 10 Hz: 2083 columns x 64 = 133k rays per revolution,
  // matching the ~130,000 points per scan of paper p03 (Sec. V). The S2's finest step is 0.09 deg (5 Hz).
  double azimuth_step_deg = 0.1728;
  double azimuth_start_deg = 0.0;  // azimuth of column 0, degrees
  bool apply_rotational_correction = true;  // kHdl64eUtexasCalibration: per-laser azimuth offsets

  double range_noise_sigma_m = 0.02;  // metres, 1 sigma; HDL-64E S2 distance accuracy < 2 cm (data sheet)
  double max_range_m = 120.0;         // returns beyond are dropped (HDL-64E: 120 m at 80% reflectivity)
  double min_range_m = 0.0;           // returns nearer are dropped; not given by p03, off by default
  double max_incidence_deg = 90.0;    // drop returns whose beam meets the surface more obliquely than
                                      // this (angle to the normal); 90 = off (not given by p03)

  /// Ok, or a message naming the offending field.
  Status Validate() const;
  // The one field list of the params codec (datasets/core/params_codec.h): JSON keys = member names.
  template <class F>
  void VisitFields(F&& f) {
    f("layout", layout);
    f("custom_elevations_deg", custom_elevations_deg);
    f("azimuth_step_deg", azimuth_step_deg);
    f("azimuth_start_deg", azimuth_start_deg);
    f("apply_rotational_correction", apply_rotational_correction);
    f("range_noise_sigma_m", range_noise_sigma_m);
    f("max_range_m", max_range_m);
    f("min_range_m", min_range_m);
    f("max_incidence_deg", max_incidence_deg);
  }
};

/// The names of LidarParams::BeamLayout in experiment files and JSON (params codec).
inline std::array<std::pair<LidarParams::BeamLayout, const char*>, 3> EnumNames(LidarParams::BeamLayout) {
  return {{{LidarParams::BeamLayout::kHdl64eUniformBlocks, "hdl64e_uniform_blocks"},
           {LidarParams::BeamLayout::kHdl64eUtexasCalibration, "hdl64e_utexas_calibration"},
           {LidarParams::BeamLayout::kCustom, "custom"}}};
}

/// One return. Points come ordered by column (azimuth step), then by ring ascending.
struct LidarPoint {
  Eigen::Vector3f p_sensor = Eigen::Vector3f::Zero();  // sensor frame, metres (with range noise)
  float range_m = 0.0f;                                 // measured range (with noise), metres
  uint16_t ring = 0;                                    // 0 = lowest beam
  float azimuth_deg = 0.0f;                             // beam azimuth, [0, 360)
  uint16_t instance_id = 0;                             // id of the hit item (0 = background/support
                                                        // if the caller tagged them so)
};

/// Elevation per ring (degrees, ring 0 = lowest), and the azimuth offset per ring (degrees, added
/// to the column azimuth; zero except for the calibration layout).
struct LidarBeams {
  std::vector<double> elevation_deg;
  std::vector<double> azimuth_offset_deg;
};
Result<LidarBeams> LidarBeamTable(const LidarParams& params);

/// Number of azimuth columns per revolution: round(360 / azimuth_step_deg).
int LidarNumColumns(const LidarParams& params);

/// One full revolution from a sensor at T_world_sensor. Range noise is drawn per column from
/// StreamSeed(seed, "column_<k>", "lidar_range_noise"), so the result is identical for any thread
/// count (columns run in parallel with TBB).
Result<std::vector<LidarPoint>> ScanLidar(const RayCaster& scene, const Pose& T_world_sensor,
                                          const LidarParams& params, uint64_t seed);

}  // namespace perceptbench
