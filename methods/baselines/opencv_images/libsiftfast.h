// libsiftfast (the SIFT implementation paper p07's ODUfinder used) behind the local-feature interface, as the
// detector "libsiftfast" and as `features: libsiftfast` of the methods that own a detector
// (opencv_features.h). Available when CMake found Debian's libotbsiftfast-8.1-1 (scripts/setup.sh installs
// it); otherwise the detector "libsiftfast" is not registered (a spec naming it gets the registry's unknown-method
// error, which lists the registered ones) and `features: libsiftfast` fails at load with a message saying how to
// get it.
// Conversion to the OpenCV conventions every other detector here follows: position (col, row) -> (u, v);
// cv::KeyPoint size = 2 x libsiftfast's scale (OpenCV's SIFT stores the diameter, 2 sigma); angle in degrees
// [0, 360) of minus its radians (cv::SIFT turns the other way: tests/methods/baselines/opencv_images/
// libsiftfast_test.cpp finds the two angles of a shared keypoint agree so); response 0 (libsiftfast keeps
// none); descriptor x 512, rounded, capped at 255, as Lowe's keys files and cv::SIFT's float descriptors hold
// them.
#pragma once

#include <opencv2/core.hpp>

#include <vector>

#include "datasets/core/status.h"
#include "methods/baselines/opencv_images/opencv_features.h"  // LibSiftFastAvailable, LibSiftFastParams

namespace perceptbench {

/// Keypoints and 128-float descriptors (one row each, CV_32F) of an 8-bit grey image, in libsiftfast's
/// order; calls are serialised (the library's global state). Unavailable when not built with it.
Status LibSiftFastDetectAndCompute(const cv::Mat& grey, const LibSiftFastParams& params,
                                   std::vector<cv::KeyPoint>* keypoints, cv::Mat* descriptors);

}  // namespace perceptbench
