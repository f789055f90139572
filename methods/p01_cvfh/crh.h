// Paper p01 Sec. III-C: the Camera Roll Histogram (CRH, Eq. 6) and roll recovery from the DFT cross
// power spectrum of two CRHs. Eigen's FFT module does the transforms (PCL's bundled kiss_fft
// returned NaN here: PCL_DEFINITIONS set -Dkiss_fft_scalar=double, apparently not what
// libpcl_common was built with).
//
// Frames: sensor frame (x right, y down, z forward, metres), sensor at the origin; "up" is -y.
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace perceptbench::p01 {

/// 90 bins of 4 degrees (paper Sec. III-C).
inline constexpr int kCrhBins = 90;

/// The rotation that takes the direction of `centroid` (sensor frame) onto the camera's z axis by
/// the smallest angle: axis pc x z, angle asin(||pc x z|| / ||pc||) (Eq. 6; the paper writes
/// theta = -asin(...), which with its axis pc x z rotates away from z — PCL's CRHEstimation negates
/// the axis; we use the rotation that does what the text says). REQUIRES centroid.z() > 0.
Eigen::Matrix3d RotationToOpticalAxis(const Eigen::Vector3d& centroid);

/// The CRH of `cloud` for the region centred at `centroid`: every normal rotated by
/// RotationToOpticalAxis(centroid), orthographically projected on the x-y plane, binned by its angle
/// from the camera's up vector (-y, angles growing from -y towards +x, i.e. atan2 order) and
/// weighted by its projected length. `bins` bins over 360 degrees; absolute weights (no
/// normalisation: the correlation below is scale-free in its peak positions).
std::vector<float> ComputeCrh(const pcl::PointCloud<pcl::PointNormal>& cloud, const Eigen::Vector3f& centroid,
                              int bins = kCrhBins);

/// Circular cross-correlation R[k] = sum_i scene[i] * model[(i - k) mod n], computed as the inverse
/// DFT of DFT(scene) * conj(DFT(model)) (the paper's "cross power spectrum", not magnitude-
/// normalised). R peaks at k where the scene histogram is the model's shifted by k bins, i.e. the
/// scene is the model rolled by k * 360 / n degrees about the optical axis. REQUIRES equal sizes.
std::vector<double> CrossPowerSpectrum(const std::vector<float>& scene, const std::vector<float>& model);

/// Roll-peak selection (Sec. III-C): bins with R >= peak_fraction * max(R), highest first, each
/// kept only if it is at least band_deg (circularly) from every kept one; at most max_peaks (0 = no
/// cap). Returns roll angles in radians in [0, 2 pi), best first. Empty only when R is empty.
/// With refine_subbin, each kept peak k is moved to the vertex of the parabola through R[k-1],
/// R[k], R[k+1] (within +-0.5 bin; not in the paper, whose rolls are multiples of 4 degrees).
std::vector<double> SelectRollPeaks(const std::vector<double>& R, double peak_fraction, double band_deg,
                                    int max_peaks, bool refine_subbin = false);

/// The model-view -> scene rigid transform for a region match rolled by `roll_rad` (Sec. III-C):
/// R = Rs^T Rz(roll) Rm with Rs, Rm = RotationToOpticalAxis of the scene / model centroids, and the
/// translation that puts the model centroid on the scene centroid.
Eigen::Isometry3d RollAlignment(const Eigen::Vector3d& scene_centroid, const Eigen::Vector3d& model_centroid,
                                double roll_rad);

}  // namespace perceptbench::p01
