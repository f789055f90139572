// The boundary check of the image task families (local_features.h, image_retriever.h,
// object_detector_2d.h) for OpenCV methods: Sample::rgb as an 8-bit grey cv::Mat, and keypoint depth
// lookup. Included by the .cpp files of this folder only (it pulls in OpenCV's core).
#pragma once

#include <opencv2/core.hpp>

#include <string>

#include "datasets/core/status.h"
#include "methods/api/descriptor.h"
#include "methods/api/sample.h"

namespace perceptbench {

/// Smallest image side a method accepts, pixels (below it no detector has a neighbourhood to work on;
/// a choice).
inline constexpr int kMinImageSide = 8;

/// Sample::rgb as an 8-bit single-channel image (3 channels: OpenCV's RGB -> grey weights; 1 channel:
/// copied). InvalidInput naming `method` and the sample for no image, a side below kMinImageSide, a
/// channel count other than 1 or 3, inconsistent data size, or a depth image of another size.
Result<cv::Mat> GreyImage(const Sample& sample, const std::string& method);

/// Fills keypoint.x, y, z (camera frame, metres) from the sample's depth at the keypoint's nearest
/// pixel and its intrinsics; leaves them NaN without depth or intrinsics, or where depth is 0 or not
/// finite.
void SetKeypointPosition(const Sample& sample, Keypoint* keypoint);

}  // namespace perceptbench
