// The keys of family p15_novel_views (p15_novel_views.h): database, turntable, conditions, viewpoints,
// camera, segmentation, descriptor_cache, methods, fixed_entries.
#include <algorithm>
#include <limits>

#include "experiments/families/p15_vosch/p15_novel_views.h"

namespace perceptbench::experiments::p15 {
namespace {

Status ReadLighting(const ConfigNode& node, Lighting* l) {
  std::vector<double> v;
  PB_RETURN_IF_ERROR(node.Read("direction_cam", &v));
  if (!v.empty()) {
    if (v.size() != 3) return node.Child("direction_cam").value().Error("expected [x, y, z]");
    l->direction_cam = Eigen::Vector3f(v[0], v[1], v[2]);
    if (l->direction_cam.norm() < 1e-6) return node.Child("direction_cam").value().Error("must be non-zero");
    l->direction_cam.normalize();
  }
  double ambient = l->ambient;
  PB_RETURN_IF_ERROR(node.Read("ambient", &ambient, 0.0, 1.0));
  l->ambient = ambient;
  v.clear();
  PB_RETURN_IF_ERROR(node.Read("colour", &v));
  if (!v.empty()) {
    if (v.size() != 3) return node.Child("colour").value().Error("expected [r, g, b]");
    for (int k = 0; k < 3; ++k) {
      if (!(v[k] >= 0 && v[k] <= 4)) return node.Child("colour").value().Error("components must be in [0, 4]");
      l->colour[k] = v[k];
    }
  }
  double intensity = l->intensity;
  PB_RETURN_IF_ERROR(node.Read("intensity", &intensity, 0.0, 10.0));
  l->intensity = intensity;
  return Status::Ok();
}

// Every name of `objects` (a list) is an id of the database (`ids`); else an error at its element.
Status CheckDatabaseIds(const ConfigNode& objects, const std::vector<std::string>& ids) {
  PB_ASSIGN_OR_RETURN(const std::vector<ConfigNode> items, objects.Elements());
  for (const ConfigNode& item : items) {
    PB_ASSIGN_OR_RETURN(const std::string id, item.AsString());
    if (std::find(ids.begin(), ids.end(), id) != ids.end()) continue;
    std::string known;
    for (const auto& k : ids) known += (known.empty() ? "" : ", ") + k;
    return item.Error("'" + id + "' is not an object of the database (its objects: " + known + ")");
  }
  return Status::Ok();
}

// One `conditions:` element; `before` are the conditions listed before it, `ids` the database's objects.
Status ReadCondition(const ConfigNode& item, const std::vector<Condition>& before, const std::vector<std::string>& ids,
                     Condition* c) {
  PB_ASSIGN_OR_RETURN(ConfigNode name, item.Child("name"));
  PB_ASSIGN_OR_RETURN(c->name, name.AsString());
  c->label = c->name;
  PB_RETURN_IF_ERROR(item.Read("label", &c->label));
  PB_ASSIGN_OR_RETURN(ConfigNode objects, item.Child("objects"));
  PB_ASSIGN_OR_RETURN(c->objects, objects.AsStringList());
  if (c->objects.empty()) return objects.Error("list at least one object");
  PB_RETURN_IF_ERROR(CheckDatabaseIds(objects, ids));
  PB_RETURN_IF_ERROR(item.Read("upright", &c->upright));
  if (auto l = item.OptionalChild("lighting")) PB_RETURN_IF_ERROR(ReadLighting(*l, &c->lighting));
  c->scene_of = c->name;
  if (auto of = item.OptionalChild("scene_of")) {
    PB_RETURN_IF_ERROR(item.Read("scene_of", &c->scene_of));
    const bool listed =
        std::any_of(before.begin(), before.end(), [&](const Condition& other) { return other.name == c->scene_of; });
    if (!listed) return of->Error("scene_of: '" + c->scene_of + "' is not a condition listed before this one");
  }
  for (const auto& other : before) {
    if (other.name == c->name) return name.Error("condition listed twice");
  }
  // Objects the spec names but the database lacks (YCB objects without the YCB data) are reported at run time.
  return Status::Ok();
}

Status ReadConditions(const ConfigNode& conditions, const std::vector<std::string>& ids, std::vector<Condition>* out) {
  PB_ASSIGN_OR_RETURN(auto items, conditions.Elements());
  if (items.empty()) return conditions.Error("list at least one condition");
  for (const auto& item : items) {
    Condition c;
    PB_RETURN_IF_ERROR(ReadCondition(item, *out, ids, &c));
    out->push_back(std::move(c));
  }
  return Status::Ok();
}

Status ReadViewpoints(const ConfigNode& viewpoints, std::vector<Viewpoint>* out) {
  PB_ASSIGN_OR_RETURN(auto vps, viewpoints.Elements());
  out->clear();
  for (const auto& vp : vps) {
    Viewpoint v;
    PB_RETURN_IF_ERROR(vp.Read("azimuth_deg", &v.azimuth_deg, -360.0, 360.0));
    PB_RETURN_IF_ERROR(vp.Read("height_m", &v.height_m, 0.8, 3.0));
    PB_RETURN_IF_ERROR(vp.Read("distance_m", &v.distance_m, 0.3, 5.0));
    out->push_back(v);
  }
  if (out->empty()) return viewpoints.Error("list at least one viewpoint");
  return Status::Ok();
}

Status ReadCamera(const ConfigNode& camera, NovelParams* p) {
  PB_RETURN_IF_ERROR(camera.Read("width", &p->width, 16, 4096));
  PB_RETURN_IF_ERROR(camera.Read("height", &p->height, 16, 4096));
  PB_RETURN_IF_ERROR(camera.Read("noise", &p->noise));
  if (p->noise != "kinect" && p->noise != "none") return camera.Child("noise").value().Error("expected kinect or none");
  PB_RETURN_IF_ERROR(camera.Read("rgb_noise", &p->rgb_noise));
  if (p->rgb_noise != "kinect" && p->rgb_noise != "none") {
    return camera.Child("rgb_noise").value().Error("expected kinect or none");
  }
  return Status::Ok();
}

Status ReadSegmentation(const ConfigNode& s, SegmentationParams* p) {
  TabletopSegmentationParams& t = p->tabletop;
  PB_RETURN_IF_ERROR(s.Read("plane_distance_m", &t.plane_distance_m, 1e-4, 1.0));
  PB_RETURN_IF_ERROR(s.Read("min_height_m", &t.min_height_m, 0.0, 1.0));
  PB_RETURN_IF_ERROR(s.Read("cluster_tolerance_m", &t.cluster_tolerance_m, 1e-3, 1.0));
  PB_RETURN_IF_ERROR(s.Read("min_cluster_points", &t.min_cluster_points, 1, 1000000));
  PB_RETURN_IF_ERROR(s.Read("min_visible_pixels", &p->min_visible_pixels, 0, 10000000));
  const Status valid = t.Validate();
  if (!valid.ok()) return s.Error(valid.message());
  return Status::Ok();
}

// fixed_entries: method labels, at most one per (descriptor, classifier) cell.
Status ReadFixedEntries(const ConfigNode& root, NovelParams* p) {
  PB_RETURN_IF_ERROR(root.Read("fixed_entries", &p->fixed_entries));
  auto entry = [&](const std::string& label) {
    return std::find_if(p->methods.begin(), p->methods.end(), [&](const MethodEntry& m) { return m.label == label; });
  };
  for (const auto& label : p->fixed_entries) {
    const auto it = entry(label);
    if (it == p->methods.end()) return root.Child("fixed_entries").value().Error("'" + label + "' is not a method label");
    for (const auto& other : p->fixed_entries) {
      const auto jt = entry(other);
      if (other != label && jt->descriptor == it->descriptor && jt->classifier == it->classifier) {
        return root.Child("fixed_entries").value().Error("'" + label + "' and '" + other +
                                                         "' fix the same (descriptor, classifier) cell");
      }
    }
  }
  return Status::Ok();
}

}  // namespace

TabletopSegmentationParams P15Tabletop() {
  TabletopSegmentationParams t;
  t.plane_distance_m = 0.01;     // RANSAC inlier threshold (Kinect noise at ~1 m is ~3 mm)
  t.plane_max_iterations = 200;  // RANSAC iterations
  t.plane_fit_stride = 1;        // the plane is fitted on every finite point ...
  t.optimize_plane = true;       // ... and refitted to its inliers (PCL SACSegmentation's default)
  t.height_arithmetic = PlaneHeightArithmetic::kFloat;
  t.min_height_m = 0.01;                                     // keep points this far above the plane ...
  t.max_height_m = std::numeric_limits<double>::infinity();  // ... at any height
  t.cluster_tolerance_m = 0.02;  // Euclidean clustering (2 cm: PCL's table-top tutorial value)
  t.min_cluster_points = 50;
  t.max_cluster_points = std::numeric_limits<int>::max();
  return t;
}

Status ReadNovelParams(const ExperimentSpec& spec, const Registries& registries, NovelParams* p) {
  const ConfigNode& root = spec.root;
  PB_ASSIGN_OR_RETURN(ConfigNode database, root.Child("database"));
  PB_RETURN_IF_ERROR(ReadDatabaseSpec(database, &p->database));
  if (auto t = root.OptionalChild("turntable")) PB_RETURN_IF_ERROR(ReadTurntableSpec(*t, &p->turntable));
  PB_ASSIGN_OR_RETURN(ConfigNode conditions, root.Child("conditions"));
  PB_RETURN_IF_ERROR(ReadConditions(conditions, p->database.ids, &p->conditions));
  if (auto viewpoints = root.OptionalChild("viewpoints")) PB_RETURN_IF_ERROR(ReadViewpoints(*viewpoints, &p->viewpoints));
  if (auto camera = root.OptionalChild("camera")) PB_RETURN_IF_ERROR(ReadCamera(*camera, p));
  if (auto s = root.OptionalChild("segmentation")) PB_RETURN_IF_ERROR(ReadSegmentation(*s, &p->segmentation));
  PB_RETURN_IF_ERROR(root.Read("descriptor_cache", &p->descriptor_cache));
  PB_ASSIGN_OR_RETURN(ConfigNode methods, root.Child("methods"));
  PB_ASSIGN_OR_RETURN(p->methods, ReadMethods(methods, registries));
  return ReadFixedEntries(root, p);
}

}  // namespace perceptbench::experiments::p15
