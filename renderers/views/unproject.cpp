#include "renderers/views/unproject.h"

#include <cmath>

namespace perceptbench {

std::vector<Eigen::Vector3f> UnprojectValid(const RenderedView& view, std::vector<int>* pixel_indices) {
  const DepthImage& d = view.depth;
  const CameraIntrinsics& k = view.intrinsics;
  PB_CHECK(d.channels == 1 && d.data.size() == size_t(d.width) * d.height) << "UnprojectValid: malformed depth";
  std::vector<Eigen::Vector3f> points;
  if (pixel_indices != nullptr) pixel_indices->clear();
  std::vector<float> xs(d.width);
  for (int u = 0; u < d.width; ++u) xs[u] = static_cast<float>((u - k.cx) / k.fx);
  for (int v = 0; v < d.height; ++v) {
    const float y = static_cast<float>((v - k.cy) / k.fy);
    const float* row = &d.data[size_t(v) * d.width];
    for (int u = 0; u < d.width; ++u) {
      const float z = row[u];
      if (!(z > 0.0f) || !std::isfinite(z)) continue;
      points.emplace_back(xs[u] * z, y * z, z);
      if (pixel_indices != nullptr) pixel_indices->push_back(v * d.width + u);
    }
  }
  return points;
}

}  // namespace perceptbench
