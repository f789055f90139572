#include "datasets/core/rendered_view.h"

#include <cmath>
#include <string>

#include "datasets/core/param_checks.h"

namespace perceptbench {
namespace {

Status RequireVector3(const std::string& key, const std::vector<double>& v, bool non_negative) {
  if (v.size() != 3) return params::FieldError(key, "must have 3 components (got " + std::to_string(v.size()) + ")");
  for (int i = 0; i < 3; ++i) {
    const std::string element = key + "[" + std::to_string(i) + "]";
    PB_RETURN_IF_ERROR(non_negative ? params::RequireAtLeast(element, v[i], 0) : params::RequireFinite(element, v[i]));
  }
  return Status::Ok();
}

}  // namespace

Status LightingParams::Validate() const {
  PB_RETURN_IF_ERROR(RequireVector3("direction_cam", direction_cam, false));
  if (std::sqrt(direction_cam[0] * direction_cam[0] + direction_cam[1] * direction_cam[1] +
                direction_cam[2] * direction_cam[2]) < 1e-6) {
    return params::FieldError("direction_cam", "must be a non-zero vector");
  }
  PB_RETURN_IF_ERROR(params::RequireAtLeast("intensity", intensity, 0));
  PB_RETURN_IF_ERROR(RequireVector3("colour", colour, true));
  return params::RequireInRange("ambient", ambient, 0, 1);
}

void LightingParams::ApplyTo(RenderOptions* options) const {
  PB_CHECK(direction_cam.size() == 3 && colour.size() == 3);
  // Normalised in float, as RenderOptions' default, so the default lighting gives the default options.
  options->light_dir_cam =
      Eigen::Vector3f(float(direction_cam[0]), float(direction_cam[1]), float(direction_cam[2])).normalized();
  options->light_rgb =
      Eigen::Vector3f(float(colour[0] * intensity), float(colour[1] * intensity), float(colour[2] * intensity));
  options->ambient = float(ambient);
}

}  // namespace perceptbench
