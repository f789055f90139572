// Depth image -> camera-frame points without PCL (see organized_cloud.h for PCL clouds).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "renderers/renderer.h"

namespace perceptbench {

/// Camera-frame points (OpenCV frame: x right, y down, z forward, metres) of every pixel with a
/// finite depth > 0, in row-major pixel order: p = ((u - cx) z / fx, (v - cy) z / fy, z).
/// If `pixel_indices` is given it receives v * width + u of each point.
std::vector<Eigen::Vector3f> UnprojectValid(const RenderedView& view, std::vector<int>* pixel_indices = nullptr);

}  // namespace perceptbench
