#include "methods/p01_cvfh/affordances/affordances.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "build_info.h"
#include "datasets/core/atomic_file.h"

namespace perceptbench::p01 {
namespace {

constexpr double kPi = 3.14159265358979323846;

double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / kPi;
}

using nlohmann::json;

Status CheckKeys(const json& j, const std::string& where, const std::set<std::string>& allowed) {
  if (!j.is_object()) return InvalidInput(where + ": expected an object");
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (!allowed.count(it.key())) {
      std::string valid;
      for (const auto& k : allowed) valid += (valid.empty() ? "" : ", ") + k;
      return InvalidInput(where + "." + it.key() + ": unknown key; valid keys: " + valid);
    }
  }
  return Status::Ok();
}

Result<std::vector<std::string>> StringList(const json& j, const std::string& where) {
  if (!j.is_array()) return InvalidInput(where + ": expected a list of strings");
  std::vector<std::string> out;
  for (size_t i = 0; i < j.size(); ++i) {
    if (!j[i].is_string()) return InvalidInput(where + "[" + std::to_string(i) + "]: expected a string");
    out.push_back(j[i].get<std::string>());
  }
  std::sort(out.begin(), out.end());
  if (std::adjacent_find(out.begin(), out.end()) != out.end()) return InvalidInput(where + ": duplicate entry");
  return out;
}

Status CheckSubset(const std::vector<std::string>& items, const std::vector<std::string>& of, const std::string& where,
                   const std::string& what) {
  for (const auto& a : items) {
    if (!std::binary_search(of.begin(), of.end(), a)) return InvalidInput(where + ": '" + a + "' is not " + what);
  }
  return Status::Ok();
}

}  // namespace

const std::vector<std::string>& PaperAffordances() {
  static const std::vector<std::string> a = {"rollable", "containment", "liquid_containment", "unstable",
                                             "stackable_onto"};
  return a;
}

bool PoseClassLabel::Contains(const Eigen::Vector3d& normal_obj) const {
  const double angle = AngleDeg(normal_obj, axis_obj);
  for (const auto& [lo, hi] : ranges_deg) {
    if (angle >= lo - 1e-9 && angle <= hi + 1e-9) return true;
  }
  return false;
}

const ModelAffordanceLabels* AffordanceLabels::Find(const CadModel& model) const {
  if (auto it = models.find(model.id); it != models.end()) return &it->second;
  if (auto it = models.find(model.category); it != models.end()) return &it->second;
  return nullptr;
}

Result<AffordanceLabels> ParseAffordanceLabels(const std::string& json_text, const std::string& source) {
  json root;
  try {
    root = json::parse(json_text);
  } catch (const json::parse_error& e) {
    return InvalidInput(source + ": JSON parse error at byte " + std::to_string(e.byte));
  } catch (const json::exception& e) {  // out_of_range: a number like 1e999
    return InvalidInput(source + ": JSON parse error: " + e.what());
  }
  PB_RETURN_IF_ERROR(CheckKeys(root, source, {"affordances", "models", "note"}));
  if (!root.contains("affordances") || !root.contains("models")) {
    return InvalidInput(source + ": needs keys 'affordances' and 'models'");
  }
  AffordanceLabels labels;
  PB_ASSIGN_OR_RETURN(labels.vocabulary, StringList(root["affordances"], source + ".affordances"));
  const json& models = root["models"];
  if (!models.is_object() || models.empty()) return InvalidInput(source + ".models: expected a non-empty object");
  for (auto it = models.begin(); it != models.end(); ++it) {
    const std::string where = source + ".models." + it.key();
    const json& m = it.value();
    PB_RETURN_IF_ERROR(CheckKeys(m, where, {"affordances", "pose_dependent", "stable_poses", "note"}));
    ModelAffordanceLabels ml;
    ml.key = it.key();
    if (!m.contains("affordances")) return InvalidInput(where + ": missing key 'affordances'");
    PB_ASSIGN_OR_RETURN(ml.affordances, StringList(m["affordances"], where + ".affordances"));
    PB_RETURN_IF_ERROR(CheckSubset(ml.affordances, labels.vocabulary, where + ".affordances", "in 'affordances'"));
    if (m.contains("pose_dependent")) {
      PB_ASSIGN_OR_RETURN(ml.pose_dependent, StringList(m["pose_dependent"], where + ".pose_dependent"));
    }
    PB_RETURN_IF_ERROR(
        CheckSubset(ml.pose_dependent, ml.affordances, where + ".pose_dependent", "an affordance of this model"));
    if (!m.contains("stable_poses") || !m["stable_poses"].is_array() || m["stable_poses"].empty()) {
      return InvalidInput(where + ".stable_poses: expected a non-empty list of pose classes");
    }
    const json& poses = m["stable_poses"];
    for (size_t i = 0; i < poses.size(); ++i) {
      const std::string pw = where + ".stable_poses[" + std::to_string(i) + "]";
      const json& p = poses[i];
      PB_RETURN_IF_ERROR(CheckKeys(p, pw, {"name", "axis", "angle_ranges_deg", "usable", "note"}));
      PoseClassLabel pc;
      if (!p.contains("name") || !p["name"].is_string()) return InvalidInput(pw + ".name: expected a string");
      pc.name = p["name"].get<std::string>();
      if (!p.contains("axis") || !p["axis"].is_array() || p["axis"].size() != 3) {
        return InvalidInput(pw + ".axis: expected [x, y, z]");
      }
      for (int k = 0; k < 3; ++k) {
        if (!p["axis"][k].is_number()) return InvalidInput(pw + ".axis: expected numbers");
        pc.axis_obj[k] = p["axis"][k].get<double>();
      }
      if (!(pc.axis_obj.norm() > 1e-9) || !pc.axis_obj.allFinite()) return InvalidInput(pw + ".axis: zero axis");
      pc.axis_obj.normalize();
      if (!p.contains("angle_ranges_deg") || !p["angle_ranges_deg"].is_array() || p["angle_ranges_deg"].empty()) {
        return InvalidInput(pw + ".angle_ranges_deg: expected a list of [min, max] pairs");
      }
      for (const auto& r : p["angle_ranges_deg"]) {
        if (!r.is_array() || r.size() != 2 || !r[0].is_number() || !r[1].is_number()) {
          return InvalidInput(pw + ".angle_ranges_deg: expected [min, max] pairs of numbers");
        }
        const double lo = r[0].get<double>(), hi = r[1].get<double>();
        if (!(lo >= 0 && lo <= hi && hi <= 180)) return InvalidInput(pw + ".angle_ranges_deg: need 0 <= min <= max <= 180");
        pc.ranges_deg.emplace_back(lo, hi);
      }
      if (p.contains("usable")) {
        PB_ASSIGN_OR_RETURN(pc.usable, StringList(p["usable"], pw + ".usable"));
      }
      PB_RETURN_IF_ERROR(CheckSubset(pc.usable, ml.pose_dependent, pw + ".usable",
                                     "pose-dependent for this model (pose-independent ones are always usable)"));
      for (const auto& other : ml.pose_classes) {
        if (other.name == pc.name) return InvalidInput(pw + ".name: '" + pc.name + "' listed twice");
      }
      ml.pose_classes.push_back(std::move(pc));
    }
    labels.models.emplace(ml.key, std::move(ml));
  }
  return labels;
}

Result<AffordanceLabels> LoadAffordanceLabels(const std::string& path) {
  const std::string file = path.empty() ? std::string(PB_SOURCE_DIR) + "/experiments/p01_cvfh/affordances.json" : path;
  PB_ASSIGN_OR_RETURN(const std::string text, ReadFile(file));
  return ParseAffordanceLabels(text, file);
}

Result<AffordanceModel> BuildAffordanceModel(const CadModel& model, const ModelAffordanceLabels& labels,
                                             const StablePlaneParams& params) {
  PB_ASSIGN_OR_RETURN(const StablePlaneSet set, ComputeStablePlanes(model, params));
  AffordanceModel out;
  out.model_id = model.id;
  out.affordances = labels.affordances;
  out.pose_dependent = labels.pose_dependent;
  for (size_t i = 0; i < set.planes.size(); ++i) {
    const StablePlane& plane = set.planes[i];
    const PoseClassLabel* cls = nullptr;
    for (const auto& pc : labels.pose_classes) {
      if (pc.Contains(plane.normal_obj)) {
        cls = &pc;
        break;
      }
    }
    if (cls == nullptr) {
      char buf[160];
      std::snprintf(buf, sizeof(buf), "stable plane %zu (normal %.3f %.3f %.3f)", i, plane.normal_obj.x(),
                    plane.normal_obj.y(), plane.normal_obj.z());
      return InvalidInput("BuildAffordanceModel: model '" + model.id + "': " + buf +
                          " falls in no pose class of labels '" + labels.key + "' (unlabelled stable pose)");
    }
    LabelledStablePlane lp;
    lp.plane = plane;
    lp.pose_class = cls->name;
    lp.usable = cls->usable;
    for (const auto& a : labels.pose_dependent) {
      if (!std::binary_search(lp.usable.begin(), lp.usable.end(), a)) lp.hidden.push_back(a);
    }
    out.planes.push_back(std::move(lp));
  }
  return out;
}

AffordanceRetrieval RetrieveAffordances(const AffordanceModel& model, const Eigen::Matrix3d& R_cam_obj,
                                        const Eigen::Vector3d& up_cam, double tolerance_deg) {
  AffordanceRetrieval r;
  // The table's "down" direction in the model frame: the support face's outward normal should point there.
  const Eigen::Vector3d down_obj = (R_cam_obj.transpose() * -up_cam).normalized();
  double best = 180.0;
  for (size_t i = 0; i < model.planes.size(); ++i) {
    for (const auto& n : model.planes[i].plane.equivalent_normals_obj) {
      const double a = AngleDeg(n, down_obj);
      if (a < best) {
        best = a;
        r.stable_plane = static_cast<int>(i);
      }
    }
  }
  r.support_angle_deg = best;
  if (best > tolerance_deg) r.stable_plane = -1;
  std::vector<std::string> usable;
  for (const auto& a : model.affordances) {
    if (!std::binary_search(model.pose_dependent.begin(), model.pose_dependent.end(), a)) usable.push_back(a);
  }
  if (r.stable_plane >= 0) {
    const LabelledStablePlane& lp = model.planes[r.stable_plane];
    r.pose_class = lp.pose_class;
    usable.insert(usable.end(), lp.usable.begin(), lp.usable.end());
    r.hidden = lp.hidden;
  } else {
    r.hidden = model.pose_dependent;
  }
  std::sort(usable.begin(), usable.end());
  r.usable = usable;
  // Manipulation hints (Sec. IV-D): for each hidden affordance, the stable pose making it usable that
  // needs the smallest rotation of the current support direction.
  for (const auto& a : r.hidden) {
    ManipulationHint best_hint;
    best_hint.affordance = a;
    best_hint.rotation_deg = 1e9;
    for (size_t i = 0; i < model.planes.size(); ++i) {
      const auto& lp = model.planes[i];
      if (!std::binary_search(lp.usable.begin(), lp.usable.end(), a)) continue;
      for (const auto& n : lp.plane.equivalent_normals_obj) {
        const double rot = AngleDeg(n, down_obj);
        if (rot < best_hint.rotation_deg) {
          best_hint.rotation_deg = rot;
          best_hint.target_plane = static_cast<int>(i);
          best_hint.target_pose_class = lp.pose_class;
          best_hint.free_face_normal_obj = n;
        }
      }
    }
    if (best_hint.target_plane >= 0) r.hints.push_back(best_hint);
  }
  return r;
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ",") + n;
  return s;
}

}  // namespace perceptbench::p01
