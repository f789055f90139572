#include "renderers/sensors/lidar_model.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <string>

#include "datasets/core/rng.h"

namespace perceptbench {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// Per-laser calibration of a Velodyne HDL-64E, laser_id 0..63: {vert_correction, rot_correction}
// in radians, as published in ros-drivers/velodyne, velodyne_pointcloud/params/64e_utexas.yaml
// (BSD). Elevation = vert_correction (up positive). The driver computes the beam's clockwise angle
// as rotation - rot_correction, so in this file's counter-clockwise azimuth the offset is
// +rot_correction.
constexpr double kUtexas[64][2] = {
    {-0.124932751059532, -0.0698131695389748},   {-0.118993431329727, -0.0392699092626572},
    {0.0055470340885222, 0.0698131695389748},    {0.0114863449707627, 0.104719758033752},
    {-0.113056324422359, 0.013962633907795},     {-0.107121199369431, 0.0392699092626572},
    {-0.148716226220131, 0.0},                   {-0.142765983939171, 0.0226892791688442},
    {-0.101187855005264, 0.0820304751396179},    {-0.0952560678124428, 0.113446399569511},
    {-0.136818811297417, 0.0698131695389748},    {-0.130874469876289, 0.104719758033752},
    {-0.05375986546278, -0.068067841231823},     {-0.0478330813348293, -0.0349065847694874},
    {-0.0893256440758705, -0.0837758108973503},  {-0.0833963677287102, -0.0479965545237064},
    {-0.0419059917330742, 0.00872664619237185},  {-0.035978376865387, 0.0392699092626572},
    {-0.0774680152535439, 0.0},                  {-0.0715404152870178, 0.0305432621389627},
    {-0.0300500374287367, 0.0855211317539215},   {-0.024120757356286, 0.109083078801632},
    {-0.0656133219599724, 0.0698131695389748},   {-0.0596865378320217, 0.104719758033752},
    {0.0174280721694231, -0.0610865242779255},   {0.0233724191784859, -0.0349065847694874},
    {-0.0181903336197138, -0.0785398185253143},  {-0.0122585473582149, -0.0471238903701305},
    {0.0293195936828852, 0.0104719763621688},    {0.0352698266506195, 0.0349065847694874},
    {-0.00632520206272602, -0.00436332309618592}, {-0.000390077300835401, 0.0296705979853868},
    {-0.396850973367691, -0.122173048555851},    {-0.387918144464493, -0.0610865242779255},
    {-0.200955957174301, 0.0959931090474129},    {-0.192023113369942, 0.148352980613708},
    {-0.378992766141891, -0.00872664619237185},  {-0.370074152946472, 0.0610865242779255},
    {-0.43128889799118, -0.0174532923847437},    {-0.423701733350754, 0.0349065847694874},
    {-0.361161530017853, 0.122173048555851},     {-0.352254241704941, 0.174532920122147},
    {-0.414742022752762, 0.104719758033752},     {-0.405792057514191, 0.165806278586388},
    {-0.28999200463295, -0.113446399569511},     {-0.281101644039154, -0.0567231997847557},
    {-0.343351542949677, -0.13962633907795},     {-0.334452718496323, -0.0872664600610733},
    {-0.272210210561752, 0.0},                   {-0.26331701874733, 0.0558505356311798},
    {-0.323895305395126, -0.0174532923847437},   {-0.316663861274719, 0.0349065847694874},
    {-0.254421383142471, 0.122173048555851},     {-0.245522528886795, 0.165806278586388},
    {-0.307772427797318, 0.104719758033752},     {-0.298882067203522, 0.157079637050629},
    {-0.183082059025764, -0.104719758033752},    {-0.17413204908371, -0.0610865242779255},
    {-0.236619830131531, -0.13962633907795},     {-0.22771255671978, -0.0785398185253143},
    {-0.16517236828804, 0.0},                    {-0.156202226877213, 0.0436332300305367},
    {-0.218799933791161, -0.0174532923847437},   {-0.209881335496902, 0.0314159244298935},
};

double WrapDeg(double a) {
  a = std::fmod(a, 360.0);
  if (a < 0) a += 360.0;
  if (a >= 360.0) a -= 360.0;
  return a;
}

}  // namespace

Status LidarParams::Validate() const {
  auto bad = [](const std::string& field, const std::string& why) {
    return InvalidInput("LidarParams." + field + ": " + why);
  };
  if (layout == BeamLayout::kCustom) {
    if (custom_elevations_deg.empty() || custom_elevations_deg.size() > 65535) {
      return bad("custom_elevations_deg", "needs 1 to 65535 beams for layout kCustom");
    }
    for (double e : custom_elevations_deg) {
      if (!(e > -90.0 && e < 90.0)) return bad("custom_elevations_deg", "elevations must be in (-90, 90)");
    }
  }
  if (!(azimuth_step_deg >= 0.001 && azimuth_step_deg <= 360.0)) {
    return bad("azimuth_step_deg", "must be in [0.001, 360]");
  }
  if (!std::isfinite(azimuth_start_deg)) return bad("azimuth_start_deg", "must be finite");
  if (!(range_noise_sigma_m >= 0.0 && std::isfinite(range_noise_sigma_m))) {
    return bad("range_noise_sigma_m", "must be >= 0");
  }
  if (!(max_range_m > 0.0 && std::isfinite(max_range_m))) return bad("max_range_m", "must be > 0 and finite");
  if (!(min_range_m >= 0.0 && min_range_m < max_range_m)) return bad("min_range_m", "must be in [0, max_range_m)");
  if (!(max_incidence_deg > 0.0 && max_incidence_deg <= 90.0)) return bad("max_incidence_deg", "must be in (0, 90]");
  return Status::Ok();
}

Result<LidarBeams> LidarBeamTable(const LidarParams& params) {
  PB_RETURN_IF_ERROR(params.Validate());
  std::vector<double> elev, offset;
  switch (params.layout) {
    case LidarParams::BeamLayout::kHdl64eUniformBlocks:
      for (int i = 0; i < 32; ++i) elev.push_back(-24.8 + i * (24.8 - 8.83) / 31.0);  // lower block
      for (int i = 0; i < 32; ++i) elev.push_back(-8.33 + i * (8.33 + 2.0) / 31.0);   // upper block
      offset.assign(64, 0.0);
      break;
    case LidarParams::BeamLayout::kHdl64eUtexasCalibration:
      for (const auto& laser : kUtexas) {
        elev.push_back(laser[0] / kDeg);
        offset.push_back(params.apply_rotational_correction ? laser[1] / kDeg : 0.0);
      }
      break;
    case LidarParams::BeamLayout::kCustom:
      elev = params.custom_elevations_deg;
      offset.assign(elev.size(), 0.0);
      break;
  }
  // Rings by ascending elevation (stable for equal angles).
  std::vector<size_t> order(elev.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return elev[a] < elev[b]; });
  LidarBeams beams;
  for (size_t i : order) {
    beams.elevation_deg.push_back(elev[i]);
    beams.azimuth_offset_deg.push_back(offset[i]);
  }
  return beams;
}

int LidarNumColumns(const LidarParams& params) {
  return std::max(1, static_cast<int>(std::lround(360.0 / params.azimuth_step_deg)));
}

Result<std::vector<LidarPoint>> ScanLidar(const RayCaster& scene, const Pose& T_world_sensor,
                                          const LidarParams& params, uint64_t seed) {
  PB_ASSIGN_OR_RETURN(const LidarBeams beams, LidarBeamTable(params));
  if (!T_world_sensor.matrix().allFinite()) return InvalidInput("ScanLidar: non-finite T_world_sensor");
  const int num_cols = LidarNumColumns(params);
  const int num_rings = static_cast<int>(beams.elevation_deg.size());
  const Eigen::Matrix3d R = T_world_sensor.linear();
  const Eigen::Vector3d origin = T_world_sensor.translation();
  const double cos_max_inc = std::cos(params.max_incidence_deg * kDeg);
  std::vector<double> sin_el(num_rings), cos_el(num_rings);
  for (int r = 0; r < num_rings; ++r) {
    sin_el[r] = std::sin(beams.elevation_deg[r] * kDeg);
    cos_el[r] = std::cos(beams.elevation_deg[r] * kDeg);
  }
  std::vector<std::vector<LidarPoint>> columns(num_cols);
  tbb::parallel_for(tbb::blocked_range<int>(0, num_cols), [&](const tbb::blocked_range<int>& range) {
    for (int k = range.begin(); k != range.end(); ++k) {
      Rng rng(StreamSeed(seed, "column_" + std::to_string(k), "lidar_range_noise"));
      std::normal_distribution<double> noise(0.0, 1.0);
      std::vector<LidarPoint>& out = columns[k];
      out.reserve(num_rings);
      for (int r = 0; r < num_rings; ++r) {
        // One draw per beam whether or not it returns, so a change in the scene does not shift
        // the noise of other beams.
        const double n = noise(rng);
        const double az = WrapDeg(params.azimuth_start_deg + k * params.azimuth_step_deg +
                                  beams.azimuth_offset_deg[r]);
        const Eigen::Vector3d d(cos_el[r] * std::cos(az * kDeg), cos_el[r] * std::sin(az * kDeg), sin_el[r]);
        const Eigen::Vector3d d_world = R * d;
        const auto hit = scene.Cast(origin, d_world, params.max_range_m);
        if (!hit) continue;
        if (params.max_incidence_deg < 90.0 && std::abs(hit->normal.dot(d_world)) < cos_max_inc) continue;
        const double range_m = hit->t_m + params.range_noise_sigma_m * n;
        if (range_m > params.max_range_m || range_m < params.min_range_m || range_m <= 0.0) continue;
        LidarPoint p;
        p.p_sensor = (d * range_m).cast<float>();
        p.range_m = static_cast<float>(range_m);
        p.ring = static_cast<uint16_t>(r);
        p.azimuth_deg = static_cast<float>(az);
        if (p.azimuth_deg >= 360.0f) p.azimuth_deg = 0.0f;  // float rounding of 359.99999...
        p.instance_id = hit->instance_id;
        out.push_back(p);
      }
    }
  });
  std::vector<LidarPoint> points;
  size_t total = 0;
  for (const auto& c : columns) total += c.size();
  points.reserve(total);
  for (const auto& c : columns) points.insert(points.end(), c.begin(), c.end());
  return points;
}

}  // namespace perceptbench
