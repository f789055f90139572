#include "experiments/families/p03_lidar_templates/lidar_segments.h"

#include <pcl/filters/voxel_grid.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

#include "datasets/core/rng.h"
#include "datasets/procedural/mesh_ops.h"
#include "datasets/procedural/primitives.h"
#include "datasets/raycast/ray_caster.h"
#include "reports/text_format.h"

namespace perceptbench::p03 {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

double WrapDeg(double a) {
  a = std::fmod(a, 360.0);
  return a < 0 ? a + 360.0 : a;
}

// Signed smallest difference a - b in degrees, in (-180, 180].
double DiffDeg(double a, double b) {
  double d = std::fmod(a - b + 540.0, 360.0) - 180.0;
  return d <= -180.0 ? d + 360.0 : d;
}

double U(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

// One point per beam of the given directions that hits instance `target` (no hit of anything else in
// front of it). Directions are in the world frame (the sensor frame is a pure translation).
struct Beam {
  double az_deg, el_deg;
};

void CastBeams(const RayCaster& caster, const Eigen::Vector3d& origin, const std::vector<Beam>& beams, uint16_t target,
               double max_range_m, double noise_sigma_m, Rng& rng, pcl::PointCloud<pcl::PointXYZRGB>* out) {
  std::normal_distribution<double> noise(0.0, 1.0);
  for (const Beam& b : beams) {
    const double n = noise(rng);  // one draw per beam, hit or not (stable streams)
    const Eigen::Vector3d d(std::cos(b.el_deg * kDeg) * std::cos(b.az_deg * kDeg),
                            std::cos(b.el_deg * kDeg) * std::sin(b.az_deg * kDeg), std::sin(b.el_deg * kDeg));
    const auto hit = caster.Cast(origin, d, max_range_m);
    if (!hit || hit->instance_id != target) continue;
    const double range = hit->t_m + noise_sigma_m * n;
    if (range <= 0.0) continue;
    pcl::PointXYZRGB p;
    p.x = static_cast<float>(d.x() * range);
    p.y = static_cast<float>(d.y() * range);
    p.z = static_cast<float>(d.z() * range);
    p.r = p.g = p.b = 200;
    out->push_back(p);
  }
}

// Azimuth window (degrees, centre and half width) of a footprint circle seen from `origin`.
void AzimuthWindow(const Eigen::Vector3d& origin, const Eigen::Vector2d& centre, double radius, double* az_c,
                   double* half) {
  const Eigen::Vector2d v = centre - origin.head<2>();
  *az_c = WrapDeg(std::atan2(v.y(), v.x()) / kDeg);
  const double d = v.norm();
  *half = d <= radius + 0.2 ? 180.0 : std::asin(std::min(1.0, (radius + 0.2) / d)) / kDeg + 0.5;
}

struct Placed {
  CadModel model;
  Pose T_world_obj;
  Eigen::Vector2d centre;
  double radius = 0;  // horizontal footprint radius, metres
  double top_z = 0;
};

// Applies an anisotropic scale about the model origin (the CAD library's bounding-box centre).
CadModel Scaled(const CadModel& in, const Eigen::Vector3d& s) {
  CadModel out = in;
  auto mesh = std::make_shared<Mesh>(*in.mesh);
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  t.linear() = s.asDiagonal();
  procedural::TransformMesh(*mesh, t);
  out.mesh = mesh;
  return out;
}

Placed Place(const CadModel& model, double x, double y, double yaw) {
  Placed p;
  p.model = model;
  const Eigen::AlignedBox3f b = model.mesh->Bounds();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  p.T_world_obj = Pose::Identity();
  p.T_world_obj.linear() = R;
  const Eigen::Vector3d c = b.center().cast<double>();
  const Eigen::Vector3d rc = R * Eigen::Vector3d(c.x(), c.y(), 0);
  p.T_world_obj.translation() = Eigen::Vector3d(x - rc.x(), y - rc.y(), -b.min().z());
  p.centre = Eigen::Vector2d(x, y);
  p.radius = 0.5 * Eigen::Vector2d(b.sizes().x(), b.sizes().y()).norm();
  p.top_z = b.sizes().z();
  return p;
}

}  // namespace

const std::vector<std::string>& UrbanClasses() {
  static const std::vector<std::string> c = {"car", "pedestrian", "tree", "building", "trunk", "pole", "traffic_sign"};
  return c;
}

std::map<std::string, int> PaperFieldCounts() {
  return {{"car", 134}, {"pedestrian", 47}, {"tree", 51}, {"building", 13},
          {"trunk", 32}, {"pole", 50},      {"traffic_sign", 47}};
}

std::map<std::string, TemplateRecipe> PaperTemplateRecipes() {
  return {{"car", {1, 8}}, {"pedestrian", {2, 8}}, {"tree", {2, 1}},        {"building", {1, 8}},
          {"trunk", {3, 1}}, {"pole", {2, 1}},      {"traffic_sign", {4, 1}}};
}

std::vector<int> KeptYaws(const TemplateRecipe& recipe, int model, int yaw_count) {
  std::vector<int> kept;
  const int views = std::min(recipe.views, yaw_count);
  const double stride = static_cast<double>(yaw_count) / views;
  const double shift = stride * model / std::max(1, recipe.models);
  for (int j = 0; j < views; ++j) kept.push_back(static_cast<int>(std::lround(j * stride + shift)) % yaw_count);
  std::sort(kept.begin(), kept.end());
  kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
  return kept;
}

Sample ToSample(const Segment& segment, uint64_t seed) {
  Sample s;
  s.id = segment.id;
  s.cloud = segment.cloud;
  s.T_world_sensor = segment.T_world_sensor;
  s.ground_z_m = segment.ground_z_m;
  s.seed = seed;
  return s;
}

Status FieldParams::Validate() const {
  auto bad = [](const std::string& f, const std::string& why) { return InvalidInput("FieldParams." + f + ": " + why); };
  for (const auto& [label, n] : class_counts) {
    if (std::find(UrbanClasses().begin(), UrbanClasses().end(), label) == UrbanClasses().end()) {
      return bad("class_counts", "unknown class '" + label + "'");
    }
    if (n < 0 || n > 2000) return bad("class_counts." + label, "must be in [0, 2000]");
  }
  if (!(min_distance_m > 0 && max_distance_m > min_distance_m && max_distance_m <= 100)) {
    return bad("max_distance_m", "need 0 < min_distance_m < max_distance_m <= 100");
  }
  if (!(sensor_height_m > 0 && sensor_height_m < 10)) return bad("sensor_height_m", "must be in (0, 10)");
  if (!(scan_spacing_m > 0 && scan_spacing_m <= 20)) return bad("scan_spacing_m", "must be in (0, 20]");
  if (!(shape_variety >= 0 && shape_variety < 0.9)) return bad("shape_variety", "must be in [0, 0.9)");
  if (!(min_gap_m >= 0 && max_gap_m >= min_gap_m && max_gap_m < 100)) return bad("max_gap_m", "need 0 <= min_gap_m <= max_gap_m < 100");
  if (min_segment_points < 1) return bad("min_segment_points", "must be >= 1");
  return lidar.Validate().WithContext("FieldParams.lidar");
}

Status CadTemplateParams::Validate() const {
  auto bad = [](const std::string& f, const std::string& why) {
    return InvalidInput("CadTemplateParams." + f + ": " + why);
  };
  for (const auto& [label, r] : recipes) {
    if (std::find(UrbanClasses().begin(), UrbanClasses().end(), label) == UrbanClasses().end()) {
      return bad("recipes", "unknown class '" + label + "'");
    }
    if (r.models < 0 || r.models > 100 || r.views < 1 || r.views > yaw_count) {
      return bad("recipes." + label, "need 0 <= models <= 100 and 1 <= views <= yaw_count");
    }
  }
  if (yaw_count < 1 || yaw_count > 64) return bad("yaw_count", "must be in [1, 64]");
  if (!(distance_m > 1 && distance_m < 100)) return bad("distance_m", "must be in (1, 100)");
  if (!(sensor_height_m > 0 && sensor_height_m < 10)) return bad("sensor_height_m", "must be in (0, 10)");
  if (!(dense_step_deg > 0.01 && dense_step_deg <= 2)) return bad("dense_step_deg", "must be in (0.01, 2]");
  if (!(field_azimuth_step_deg > 0.01 && field_azimuth_step_deg <= 2)) return bad("field_azimuth_step_deg", "must be in (0.01, 2]");
  if (!(field_elevation_step_deg > 0.01 && field_elevation_step_deg <= 2)) return bad("field_elevation_step_deg", "must be in (0.01, 2]");
  if (!(field_noise_sigma_m >= 0 && field_noise_sigma_m < 1)) return bad("field_noise_sigma_m", "must be in [0, 1)");
  if (!(style_bias >= 0 && style_bias < 0.9)) return bad("style_bias", "must be in [0, 0.9)");
  if (!(voxel_m >= 0 && voxel_m < 1)) return bad("voxel_m", "must be in [0, 1) (0 = no down-sampling)");
  for (const auto& [name, v] : {std::pair<const char*, double>{"shape", gap.shape}, {"density", gap.density}, {"noise", gap.noise}}) {
    if (!(v >= 0 && v <= 1)) return bad(std::string("gap.") + name, "must be in [0, 1]");
  }
  return Status::Ok();
}

namespace {

// Lateral offset from the vehicle's lane centre and heading of a field object, by class (street
// layout, a choice). `side`: +1 left (y > 0), -1 right. Draws from `layout` in a fixed order.
void StreetPose(const std::string& label, int side, Rng& layout, double* lateral, double* yaw) {
  const double face_road = side > 0 ? -kPi / 2 : kPi / 2;  // +x of the model towards the vehicle
  if (label == "car") {
    *lateral = std::bernoulli_distribution(0.4)(layout) ? U(layout, 3.0, 4.0) : U(layout, 5.5, 7.0);  // lane / parked
    *yaw = (std::bernoulli_distribution(0.5)(layout) ? 0.0 : kPi) + U(layout, -0.1, 0.1);
  } else if (label == "pedestrian") {
    *lateral = U(layout, 6.5, 9.0);
    *yaw = U(layout, -kPi, kPi);
  } else if (label == "building") {
    *lateral = U(layout, 10.0, 14.0);
    *yaw = face_road + U(layout, -0.15, 0.15);
  } else if (label == "pole") {
    *lateral = U(layout, 6.0, 8.0);
    *yaw = face_road + U(layout, -0.2, 0.2);
  } else if (label == "traffic_sign") {
    *lateral = U(layout, 6.0, 8.0);
    *yaw = (std::bernoulli_distribution(0.5)(layout) ? 0.0 : kPi) + U(layout, -0.35, 0.35);
  } else {  // tree, trunk
    *lateral = U(layout, 6.5, 10.0);
    *yaw = U(layout, -kPi, kPi);
  }
}

// The field objects (label, instance) in class order, placed along the street in a seeded random
// order; `street_end_m`: the largest x used on either side.
struct Street {
  std::vector<std::pair<std::string, int>> objects;
  std::vector<Placed> placed;  // parallel to objects
  double street_end_m = 0.0;
};

Result<Street> PlaceStreet(const FieldParams& params, uint64_t seed) {
  Rng layout(StreamSeed(seed, "p03_field", "street_layout"));
  Street street;
  for (const auto& label : UrbanClasses()) {
    auto it = params.class_counts.find(label);
    for (int i = 0; it != params.class_counts.end() && i < it->second; ++i) street.objects.emplace_back(label, i);
  }
  std::vector<size_t> order(street.objects.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), layout);

  const uint64_t model_seed = StreamSeed(seed, "p03_field", "models");
  street.placed.resize(street.objects.size());
  double cursor[2] = {0.0, 0.0};  // next free x on the left (y > 0) and right (y < 0) side
  for (size_t k : order) {
    const auto& [label, index] = street.objects[k];
    // Variants >= 1 of the generator (variant 0 is its nominal model, kept for nothing here).
    PB_ASSIGN_OR_RETURN(CadModel model, MakeUrbanModel(label, index + 1, model_seed));
    const double v = params.shape_variety;
    model = Scaled(model, {U(layout, 1 - v, 1 + v), U(layout, 1 - v, 1 + v), U(layout, 1 - v, 1 + v)});
    char id[64];
    std::snprintf(id, sizeof(id), "%s_%03d", label.c_str(), index);
    model.id = id;
    const int side = std::bernoulli_distribution(0.5)(layout) ? 1 : -1;
    double lateral = 0, yaw = 0;
    StreetPose(label, side, layout, &lateral, &yaw);
    const Eigen::AlignedBox3f b = model.mesh->Bounds();
    const double r = 0.5 * Eigen::Vector2d(b.sizes().x(), b.sizes().y()).norm();
    double& cur = cursor[side > 0 ? 0 : 1];
    const double x = cur + r + U(layout, params.min_gap_m, params.max_gap_m);
    cur = x + r;
    street.placed[k] = Place(model, x, side * lateral, yaw);
  }
  street.street_end_m = std::max(cursor[0], cursor[1]);
  return street;
}

// The ray caster of the street: one ground plane (id 0) under it and object k with id k + 1.
Result<RayCaster> StreetCaster(const Street& street, const FieldParams& params) {
  const double length = street.street_end_m + 2 * params.max_distance_m;
  Mesh ground = procedural::MakePlane(length + 20, 2 * params.max_distance_m + 40);
  std::vector<std::pair<const Mesh*, Pose>> items;
  std::vector<uint16_t> ids;
  Pose T_ground = Pose::Identity();
  T_ground.translation() = Eigen::Vector3d(length / 2 - params.max_distance_m, 0, 0);
  items.emplace_back(&ground, T_ground);
  ids.push_back(0);
  for (size_t k = 0; k < street.placed.size(); ++k) {
    items.emplace_back(street.placed[k].model.mesh.get(), street.placed[k].T_world_obj);
    ids.push_back(static_cast<uint16_t>(k + 1));
  }
  return RayCaster::Build(items, ids);
}

// Candidate vehicle positions (x, metres) for scanning `p`: the target distance is uniform in
// [max(min, lateral), max]; if the segment is too small (occluded, or out of the beams), nearer
// distances are tried. Positions snap to the scan spacing.
std::vector<double> ScanPositions(const Placed& p, const std::string& segment_id, const FieldParams& params,
                                  uint64_t seed) {
  Rng pick(StreamSeed(seed, segment_id, "p03_scan_position"));
  const double lateral = std::abs(p.centre.y());
  const double d_lo = std::max(params.min_distance_m, lateral + 0.01);
  const double d_target = U(pick, d_lo, std::max(d_lo + 0.01, params.max_distance_m));
  const int sign = std::bernoulli_distribution(0.5)(pick) ? 1 : -1;
  std::vector<double> candidates;
  for (double f : {1.0, 0.75, 0.55, 0.4, 0.3, 0.2, 0.1, 0.0}) {
    const double d = std::max(d_lo, f * d_target + (1 - f) * d_lo);
    const double along = std::sqrt(std::max(0.0, d * d - lateral * lateral));
    for (int sg : {sign, -sign}) {
      candidates.push_back(std::round((p.centre.x() + sg * along) / params.scan_spacing_m) * params.scan_spacing_m);
    }
  }
  return candidates;
}

// The points of object `k` (id k + 1) seen by the HDL-64E at vehicle position x = `xs`.
pcl::PointCloud<pcl::PointXYZRGB>::Ptr ScanFrom(double xs, size_t k, const Placed& p, const std::string& segment_id,
                                                const RayCaster& caster, const LidarBeams& beams,
                                                const FieldParams& params, uint64_t seed) {
  const int num_cols = LidarNumColumns(params.lidar);
  const Eigen::Vector3d origin(xs, 0, params.sensor_height_m);
  double az_c, half;
  AzimuthWindow(origin, p.centre, p.radius, &az_c, &half);
  std::vector<Beam> scan;
  for (int col = 0; col < num_cols; ++col) {
    for (size_t ring = 0; ring < beams.elevation_deg.size(); ++ring) {
      const double az = WrapDeg(params.lidar.azimuth_start_deg + col * params.lidar.azimuth_step_deg +
                                beams.azimuth_offset_deg[ring]);
      if (std::abs(DiffDeg(az, az_c)) <= half) scan.push_back({az, beams.elevation_deg[ring]});
    }
  }
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGB>>();
  Rng noise(StreamSeed(seed, segment_id, "p03_range_noise_x" + reports::FormatFixedC(xs, 2)));
  const double dist = (p.centre - origin.head<2>()).norm();
  CastBeams(caster, origin, scan, static_cast<uint16_t>(k + 1),
            std::min(params.lidar.max_range_m, std::hypot(dist + p.radius, p.top_z) + 1.0),
            params.lidar.range_noise_sigma_m, noise, cloud.get());
  return cloud;
}

// The segment of object `k`: the first scan position giving min_segment_points, else the fullest.
Result<Segment> ScanSegment(size_t k, const Street& street, const RayCaster& caster, const LidarBeams& beams,
                            const FieldParams& params, uint64_t seed) {
  const Placed& p = street.placed[k];
  Segment s;
  s.id = p.model.id;
  s.label = street.objects[k].first;
  s.model_id = p.model.id;
  pcl::PointCloud<pcl::PointXYZRGB>::Ptr best;
  double best_x = 0;
  for (double xs : ScanPositions(p, s.id, params, seed)) {
    auto cloud = ScanFrom(xs, k, p, s.id, caster, beams, params, seed);
    if (!best || cloud->size() > best->size()) {
      best = cloud;
      best_x = xs;
    }
    if (static_cast<int>(cloud->size()) >= params.min_segment_points) break;
  }
  if (static_cast<int>(best->size()) < params.min_segment_points) {
    return InternalError("MakeFieldSegments: segment " + s.id + " has " + std::to_string(best->size()) +
                         " points from every scan position (min_segment_points " +
                         std::to_string(params.min_segment_points) + ")");
  }
  best->width = static_cast<uint32_t>(best->size());
  best->height = 1;
  best->is_dense = true;
  s.cloud = best;
  s.T_world_sensor = Pose::Identity();
  s.T_world_sensor.translation() = Eigen::Vector3d(best_x, 0, params.sensor_height_m);
  s.ground_z_m = 0.0;
  s.distance_m = (p.centre - Eigen::Vector2d(best_x, 0)).norm();
  return s;
}

}  // namespace

Result<std::vector<Segment>> MakeFieldSegments(const FieldParams& params, uint64_t seed) {
  PB_RETURN_IF_ERROR(params.Validate());
  PB_ASSIGN_OR_RETURN(const LidarBeams beams, LidarBeamTable(params.lidar));
  PB_ASSIGN_OR_RETURN(const Street street, PlaceStreet(params, seed));
  PB_ASSIGN_OR_RETURN(const RayCaster caster, StreetCaster(street, params));
  std::vector<Segment> segments;
  for (size_t k = 0; k < street.objects.size(); ++k) {
    PB_ASSIGN_OR_RETURN(Segment s, ScanSegment(k, street, caster, beams, params, seed));
    segments.push_back(std::move(s));
  }
  return segments;
}

Result<std::vector<Segment>> MakeCadTemplates(const CadTemplateParams& params, uint64_t seed) {
  PB_RETURN_IF_ERROR(params.Validate());
  const uint64_t model_seed = StreamSeed(seed, "p03_cad", "models");
  // Geometric blend of the field scanner's steps (gap 0) and the dense scanner's (gap 1).
  const double g = params.gap.density;
  const double az_step = std::pow(params.field_azimuth_step_deg, 1 - g) * std::pow(params.dense_step_deg, g);
  const double el_step = std::pow(params.field_elevation_step_deg, 1 - g) * std::pow(params.dense_step_deg, g);
  const double sigma = params.field_noise_sigma_m * (1 - params.gap.noise);
  std::vector<Segment> out;
  for (const auto& label : UrbanClasses()) {
    auto it = params.recipes.find(label);
    if (it == params.recipes.end()) continue;
    const TemplateRecipe& recipe = it->second;
    Rng style(StreamSeed(seed, label, "p03_cad_style"));
    const double sb = params.style_bias;
    const Eigen::Vector3d bias(U(style, -sb, sb), U(style, -sb, sb), U(style, -sb, sb));
    for (int m = 0; m < recipe.models; ++m) {
      // Variant m of the generator under the CAD seed (variant 0 = the generator's nominal model).
      PB_ASSIGN_OR_RETURN(CadModel model, MakeUrbanModel(label, m, model_seed));
      model = Scaled(model, Eigen::Vector3d::Ones() + params.gap.shape * bias);
      const Placed p = Place(model, 0, 0, 0);
      PB_ASSIGN_OR_RETURN(const RayCaster caster, RayCaster::Build({{p.model.mesh.get(), p.T_world_obj}}, {1}));
      const Eigen::AlignedBox3d box = caster.bounds();
      for (int yaw : KeptYaws(recipe, m, params.yaw_count)) {
        const double theta = 2 * kPi * yaw / params.yaw_count;
        const Eigen::Vector3d origin(params.distance_m * std::cos(theta), params.distance_m * std::sin(theta),
                                     params.sensor_height_m);
        // The angular window of the model's bounding box, on a uniform grid.
        double az_c, half;
        AzimuthWindow(origin, p.centre, p.radius, &az_c, &half);
        double el_lo = 90, el_hi = -90;
        for (int c = 0; c < 8; ++c) {
          const Eigen::Vector3d corner = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)) - origin;
          const double el = std::atan2(corner.z(), corner.head<2>().norm()) / kDeg;
          el_lo = std::min(el_lo, el);
          el_hi = std::max(el_hi, el);
        }
        std::vector<Beam> scan;
        const int n_az = static_cast<int>(std::ceil(2 * half / az_step));
        const int n_el = static_cast<int>(std::ceil((el_hi - el_lo + 1.0) / el_step));
        for (int i = 0; i <= n_az; ++i) {
          for (int j = 0; j <= n_el; ++j) scan.push_back({WrapDeg(az_c - half + i * az_step), el_lo - 0.5 + j * el_step});
        }
        char id[96];
        std::snprintf(id, sizeof(id), "cad/%s/yaw_%d", model.id.c_str(), yaw);
        Rng noise(StreamSeed(seed, id, "p03_template_noise"));
        auto raw = std::make_shared<pcl::PointCloud<pcl::PointXYZRGB>>();
        CastBeams(caster, origin, scan, 1, 200.0, sigma, noise, raw.get());
        raw->width = static_cast<uint32_t>(raw->size());
        raw->height = 1;
        raw->is_dense = true;
        auto cloud = raw;
        if (params.voxel_m > 0 && !raw->empty()) {
          cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGB>>();
          pcl::VoxelGrid<pcl::PointXYZRGB> grid;
          grid.setInputCloud(raw);
          grid.setLeafSize(params.voxel_m, params.voxel_m, params.voxel_m);
          grid.filter(*cloud);
        }
        if (cloud->empty()) return InternalError(std::string("MakeCadTemplates: template ") + id + " has no points");
        Segment s;
        s.id = id;
        s.label = label;
        s.model_id = model.id;
        s.cloud = cloud;
        s.T_world_sensor.translation() = origin;
        s.ground_z_m = 0.0;
        s.distance_m = params.distance_m;
        s.yaw_index = yaw;
        out.push_back(std::move(s));
      }
    }
  }
  return out;
}

}  // namespace perceptbench::p03
