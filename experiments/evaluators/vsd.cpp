#include "experiments/evaluators/vsd.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "experiments/evaluators/pose_recall.h"

namespace perceptbench::evaluators {
namespace {

Status CheckImage(const DepthImage& im, const char* name) {
  if (im.empty() || im.width <= 0 || im.height <= 0) return InvalidInput(std::string("Vsd: ") + name + " is empty");
  if (im.channels != 1) return InvalidInput(std::string("Vsd: ") + name + " must have 1 channel");
  if (im.data.size() != size_t(im.width) * im.height) {
    return InvalidInput(std::string("Vsd: ") + name + " data size does not match width x height");
  }
  return Status::Ok();
}

// visibility.py _estimate_visib_mask, visib_mode "bop19".
bool Visible(double d_test, double d_model, double delta) {
  return d_model > 0.0 && (d_model - d_test <= delta || d_test == 0.0);
}

}  // namespace

VsdParams::VsdParams() : taus(BopVsdTaus()) {}

Status VsdParams::Validate() const {
  if (!std::isfinite(delta_m) || delta_m < 0.0) return InvalidInput("VsdParams.delta_m: must be finite and >= 0");
  if (taus.empty()) return InvalidInput("VsdParams.taus: must not be empty");
  for (size_t i = 0; i < taus.size(); ++i) {
    if (!std::isfinite(taus[i]) || taus[i] <= 0.0) {
      return InvalidInput("VsdParams.taus[" + std::to_string(i) + "]: must be finite and > 0");
    }
  }
  return Status::Ok();
}

Image<double> DepthToDistance(const DepthImage& depth, const CameraIntrinsics& K) {
  Image<double> dist(depth.width, depth.height, 1, 0.0);
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const double d = depth.data[size_t(v) * depth.width + u];
      const double x = (u - K.cx) / K.fx * d;
      const double y = (v - K.cy) / K.fy * d;
      dist.data[size_t(v) * depth.width + u] = std::sqrt(x * x + y * y + d * d);
    }
  }
  return dist;
}

Result<std::vector<double>> Vsd(const DepthImage& depth_test, const DepthImage& depth_est,
                                const DepthImage& depth_gt, const CameraIntrinsics& K, double diameter_m,
                                const VsdParams& params) {
  PB_RETURN_IF_ERROR(params.Validate());
  PB_RETURN_IF_ERROR(CheckImage(depth_test, "depth_test"));
  PB_RETURN_IF_ERROR(CheckImage(depth_est, "depth_est"));
  PB_RETURN_IF_ERROR(CheckImage(depth_gt, "depth_gt"));
  if (depth_est.width != depth_test.width || depth_est.height != depth_test.height ||
      depth_gt.width != depth_test.width || depth_gt.height != depth_test.height) {
    return InvalidInput("Vsd: depth_test, depth_est and depth_gt must have the same size");
  }
  if (params.normalized_by_diameter && !(diameter_m > 0.0 && std::isfinite(diameter_m))) {
    return InvalidInput("Vsd: diameter_m must be > 0 when normalized_by_diameter");
  }
  const Image<double> dist_test = DepthToDistance(depth_test, K);
  const Image<double> dist_est = DepthToDistance(depth_est, K);
  const Image<double> dist_gt = DepthToDistance(depth_gt, K);

  size_t union_count = 0, inter_count = 0;
  std::vector<double> dists;  // |D_gt - D_est| over the intersection (normalised if requested)
  for (size_t i = 0; i < dist_test.data.size(); ++i) {
    const double t = dist_test.data[i], g = dist_gt.data[i], e = dist_est.data[i];
    const bool visib_gt = Visible(t, g, params.delta_m);
    const bool visib_est = Visible(t, e, params.delta_m) || (visib_gt && e > 0.0);
    if (visib_gt || visib_est) ++union_count;
    if (visib_gt && visib_est) {
      ++inter_count;
      double d = std::abs(g - e);
      if (params.normalized_by_diameter) d /= diameter_m;
      dists.push_back(d);
    }
  }
  std::vector<double> errors;
  errors.reserve(params.taus.size());
  if (union_count == 0) {
    errors.assign(params.taus.size(), 1.0);
    return errors;
  }
  const double comp_count = static_cast<double>(union_count - inter_count);
  for (double tau : params.taus) {
    double cost = 0.0;
    for (double d : dists) cost += params.cost == VsdCost::kStep ? (d >= tau ? 1.0 : 0.0) : std::min(1.0, d / tau);
    errors.push_back((cost + comp_count) / static_cast<double>(union_count));
  }
  return errors;
}

}  // namespace perceptbench::evaluators
