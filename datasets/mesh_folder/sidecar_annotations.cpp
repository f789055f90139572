#include "datasets/mesh_folder/sidecar_annotations.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

namespace perceptbench {
namespace {

// `node` as exactly `n` finite numbers, else an error naming `what`.
Status Numbers(const std::string& file, const YAML::Node& node, size_t n, const std::string& what,
               std::vector<double>* out) {
  const std::string expected = what + ": expected a list of " + std::to_string(n) + " numbers";
  if (!node.IsSequence() || node.size() != n) return InvalidInput(SidecarAt(file, node) + expected);
  out->clear();
  for (const auto& item : node) {
    double v = 0;
    if (!item.IsScalar() || !YAML::convert<double>::decode(item, v) || !std::isfinite(v)) {
      return InvalidInput(SidecarAt(file, item) + expected + " (finite)");
    }
    out->push_back(v);
  }
  return Status::Ok();
}

// Largest deviation of a 4x4 matrix from a rigid motion (kRigidToleranceSidecar's measure).
double RigidDeviation(const Eigen::Matrix4d& m) {
  const Eigen::Matrix3d R = m.topLeftCorner<3, 3>();
  double d = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  d = std::max(d, std::abs(R.determinant() - 1.0));
  return std::max(d, (m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff());
}

// The rotation nearest to `R` (Frobenius norm), for an R already within kRigidToleranceSidecar of one.
Eigen::Matrix3d NearestRotation(const Eigen::Matrix3d& R) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  return svd.matrixU() * svd.matrixV().transpose();
}

Status ReadDiscrete(const std::string& file, const YAML::Node& item, const std::string& where, Symmetry* s) {
  std::vector<double> v;
  PB_RETURN_IF_ERROR(Numbers(file, item, 16, where + " (a row-major 4x4 matrix)", &v));
  s->kind = Symmetry::Kind::kDiscrete;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) s->transform(r, c) = v[4 * r + c];
  }
  const double deviation = RigidDeviation(s->transform);
  if (deviation > kRigidToleranceSidecar) {
    char text[160];
    std::snprintf(text, sizeof(text), ": not a rigid transform (deviation %.3g > %.0e: rotation part must be "
                  "orthonormal with determinant +1, last row 0 0 0 1)", deviation, kRigidToleranceSidecar);
    return InvalidInput(SidecarAt(file, item) + where + text);
  }
  s->transform.topLeftCorner<3, 3>() = NearestRotation(s->transform.topLeftCorner<3, 3>());
  s->transform.row(3) = Eigen::RowVector4d(0, 0, 0, 1);
  return Status::Ok();
}

Status ReadContinuous(const std::string& file, const YAML::Node& item, const std::string& where, Symmetry* s) {
  if (!item.IsMap()) return InvalidInput(SidecarAt(file, item) + where + ": expected {axis: [x, y, z], offset: [x, y, z]}");
  for (const auto& entry : item) {
    const std::string key = entry.first.as<std::string>();
    if (key != "axis" && key != "offset") {
      return InvalidInput(SidecarAt(file, entry.first) + where + ": unknown key '" + key + "' (expected axis, offset)");
    }
  }
  if (!item["axis"]) return InvalidInput(SidecarAt(file, item) + where + ": missing key 'axis'");
  std::vector<double> axis, offset = {0, 0, 0};
  PB_RETURN_IF_ERROR(Numbers(file, item["axis"], 3, where + ".axis", &axis));
  if (item["offset"]) PB_RETURN_IF_ERROR(Numbers(file, item["offset"], 3, where + ".offset", &offset));
  s->kind = Symmetry::Kind::kContinuous;
  s->axis = Eigen::Vector3d(axis[0], axis[1], axis[2]);
  if (!(s->axis.norm() > 1e-9)) return InvalidInput(SidecarAt(file, item["axis"]) + where + ".axis: must be non-zero");
  s->axis.normalize();
  s->offset = Eigen::Vector3d(offset[0], offset[1], offset[2]);
  return Status::Ok();
}

}  // namespace

std::string SidecarAt(const std::string& file, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) + ": ";
}

Status ReadSidecarSymmetries(const std::string& file, const YAML::Node& node, bool continuous,
                             std::vector<Symmetry>* out) {
  const std::string key = continuous ? "symmetries_continuous" : "symmetries_discrete";
  if (!node.IsSequence()) {
    return InvalidInput(SidecarAt(file, node) + key + ": expected a list" +
                        (continuous ? " of {axis, offset}" : " of 16-number matrices"));
  }
  for (size_t i = 0; i < node.size(); ++i) {
    const std::string where = key + "[" + std::to_string(i) + "]";
    Symmetry s;
    PB_RETURN_IF_ERROR(continuous ? ReadContinuous(file, node[i], where, &s) : ReadDiscrete(file, node[i], where, &s));
    out->push_back(s);
  }
  return Status::Ok();
}

Status ReadSidecarAffordances(const std::string& file, const YAML::Node& node, std::vector<std::string>* out) {
  if (!node.IsSequence()) return InvalidInput(SidecarAt(file, node) + "affordances: expected a list of names");
  std::set<std::string> seen;
  for (size_t i = 0; i < node.size(); ++i) {
    const std::string where = "affordances[" + std::to_string(i) + "]";
    if (!node[i].IsScalar()) return InvalidInput(SidecarAt(file, node[i]) + where + ": expected a name");
    const std::string name = node[i].as<std::string>();
    bool snake = !name.empty();
    for (char c : name) snake = snake && ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_');
    if (!snake) return InvalidInput(SidecarAt(file, node[i]) + where + ": '" + name + "' is not snake_case ([a-z0-9_]+)");
    if (!seen.insert(name).second) return InvalidInput(SidecarAt(file, node[i]) + where + ": '" + name + "' listed twice");
    out->push_back(name);
  }
  return Status::Ok();
}

std::vector<Symmetry> SymmetriesToLoadedFrame(const std::vector<Symmetry>& file_frame, double scale_m,
                                              const Eigen::Isometry3d& A) {
  std::vector<Symmetry> out;
  for (Symmetry s : file_frame) {
    if (s.kind == Symmetry::Kind::kContinuous) {
      s.axis = A.linear() * s.axis;
      s.offset = A * (s.offset * scale_m);
    } else {
      s.transform.topRightCorner<3, 1>() *= scale_m;
      s.transform = A.matrix() * s.transform * A.inverse(Eigen::Isometry).matrix();
    }
    out.push_back(s);
  }
  return out;
}

std::string DescribeSymmetries(const std::vector<Symmetry>& symmetries) {
  int discrete = 0, continuous = 0;
  for (const Symmetry& s : symmetries) (s.kind == Symmetry::Kind::kDiscrete ? discrete : continuous)++;
  if (discrete + continuous == 0) return "none";
  std::string out;
  if (discrete > 0) out = std::to_string(discrete) + " discrete";
  if (continuous > 0) out += (out.empty() ? "" : ", ") + std::to_string(continuous) + " continuous";
  return out;
}

}  // namespace perceptbench
