#include "datasets/scenes/placement_internal.h"

#include <cmath>
#include <random>
#include <set>

namespace perceptbench::scenes_internal {

constexpr double kPi = 3.14159265358979323846;

Oriented Orient(const Mesh& mesh, const Eigen::Matrix3d& R) {
  Oriented o;
  o.R = R;
  double min_z = std::numeric_limits<double>::infinity();
  Eigen::AlignedBox2d box;
  std::vector<Eigen::Vector2d> xy;
  xy.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) {
    const Eigen::Vector3d p = R * v.cast<double>();
    min_z = std::min(min_z, p.z());
    xy.emplace_back(p.x(), p.y());
    box.extend(xy.back());
  }
  o.min_z = min_z;
  o.centre = box.center();
  for (const auto& p : xy) o.radius = std::max(o.radius, (p - o.centre).norm());
  return o;
}

bool OverlapsAny(const Footprint& f, const std::vector<Footprint>& placed, double gap) {
  for (const auto& g : placed) {
    if ((f.c - g.c).norm() < f.r + g.r + gap) return true;
  }
  return false;
}

Result<std::vector<PreparedModel>> PrepareModels(const std::vector<CadModel>& models, bool upright,
                                                 const RestingPoseOptions& resting,
                                                 const std::string& reserved_id) {
  if (models.empty()) return InvalidInput("scene generation: no models given");
  std::set<std::string> ids;
  std::vector<PreparedModel> out;
  for (size_t i = 0; i < models.size(); ++i) {
    const CadModel& m = models[i];
    const std::string where = "scene generation: model " + std::to_string(i) + " ('" + m.id + "')";
    if (m.id.empty()) return InvalidInput(where + ": empty id");
    if (!ids.insert(m.id).second) return InvalidInput(where + ": duplicate id");
    if (m.id == reserved_id) return InvalidInput(where + ": id is reserved for the support");
    if (m.mesh == nullptr || m.mesh->vertices.empty()) return InvalidInput(where + ": empty mesh");
    PB_RETURN_IF_ERROR(m.mesh->Validate().WithContext(where));
    PreparedModel p;
    p.model = &m;
    p.obj_id = static_cast<int>(i) + 1;
    if (!upright) {
      PB_ASSIGN_OR_RETURN(p.resting, ComputeStableRestingPoses(m, resting));
      p.weighting = resting.weighting;
    }
    out.push_back(std::move(p));
  }
  return out;
}

Eigen::Matrix3d DrawRestingFace(const PreparedModel& m, Rng& rng) {
  if (m.resting.empty()) return Eigen::Matrix3d::Identity();
  std::vector<double> w;
  for (const auto& r : m.resting) w.push_back(RestingPoseWeight(r, m.weighting));
  std::discrete_distribution<int> pick(w.begin(), w.end());
  return m.resting[pick(rng)].R_support_obj;
}

Eigen::Matrix3d WithRandomYaw(const Eigen::Matrix3d& R_rest, Rng& rng) {
  const double yaw = std::uniform_real_distribution<double>(0.0, 2 * kPi)(rng);
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R_rest;
}

std::vector<int> ChooseModels(int num_models, int num_objects, Rng& rng) {
  std::vector<int> out;
  if (num_objects < 0) {
    for (int i = 0; i < num_models; ++i) out.push_back(i);
    return out;
  }
  std::uniform_int_distribution<int> pick(0, num_models - 1);
  for (int i = 0; i < num_objects; ++i) out.push_back(i == 0 ? 0 : pick(rng));
  return out;
}

}  // namespace perceptbench::scenes_internal
