// CRH and roll recovery (p01 Sec. III-C); DFTs through Eigen's FFT module (kissfft backend).
// See crh.h and README.md (differences to pcl::CRHEstimation
// and pcl::CRHAlignment).
#include "methods/p01_cvfh/crh.h"

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numeric>

#include "datasets/core/check.h"

namespace perceptbench::p01 {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

Eigen::Matrix3d RotationToOpticalAxis(const Eigen::Vector3d& centroid) {
  PB_CHECK(centroid.z() > 0.0) << "region centroid behind the camera";
  const Eigen::Vector3d p = centroid.normalized();
  const Eigen::Vector3d axis = p.cross(Eigen::Vector3d::UnitZ());  // v of Eq. 6 (for unit pc)
  const double s = axis.norm();
  if (s < 1e-12) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(std::asin(std::min(s, 1.0)), axis / s).toRotationMatrix();
}

std::vector<float> ComputeCrh(const pcl::PointCloud<pcl::PointNormal>& cloud, const Eigen::Vector3f& centroid,
                              int bins) {
  PB_CHECK(bins > 0);
  std::vector<float> h(static_cast<size_t>(bins), 0.0f);
  const Eigen::Matrix3d R = RotationToOpticalAxis(centroid.cast<double>());
  const double bin_width = 2.0 * kPi / bins;
  for (const auto& p : cloud) {
    const Eigen::Vector3d n = R * p.getNormalVector3fMap().cast<double>();
    const double w = std::hypot(n.x(), n.y());  // projected magnitude (weight)
    if (!(w > 0.0)) continue;
    // Angle from up (-y): atan2(y, x) - atan2(-1, 0) = atan2(y, x) + pi / 2, wrapped to [0, 2 pi).
    double a = std::atan2(n.y(), n.x()) + 0.5 * kPi;
    if (a < 0) a += 2.0 * kPi;
    if (a >= 2.0 * kPi) a -= 2.0 * kPi;
    const int b = std::min(static_cast<int>(a / bin_width), bins - 1);
    h[b] += static_cast<float>(w);
  }
  return h;
}

std::vector<double> CrossPowerSpectrum(const std::vector<float>& scene, const std::vector<float>& model) {
  PB_CHECK(scene.size() == model.size()) << "CRH sizes differ: " << scene.size() << " vs " << model.size();
  const size_t n = scene.size();
  std::vector<double> R(n, 0.0);
  if (n == 0) return R;
  Eigen::FFT<double> fft;
  const std::vector<double> s(scene.begin(), scene.end());
  const std::vector<double> m(model.begin(), model.end());
  std::vector<std::complex<double>> S, M;
  fft.fwd(S, s);
  fft.fwd(M, m);
  std::vector<std::complex<double>> P(S.size());
  for (size_t i = 0; i < S.size(); ++i) P[i] = S[i] * std::conj(M[i]);
  fft.inv(R, P);  // Eigen's inverse is scaled by 1 / n
  R.resize(n);
  return R;
}

std::vector<double> SelectRollPeaks(const std::vector<double>& R, double peak_fraction, double band_deg,
                                    int max_peaks, bool refine_subbin) {
  std::vector<double> rolls;
  const int n = static_cast<int>(R.size());
  if (n == 0) return rolls;
  std::vector<int> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return R[a] > R[b]; });
  const double max_r = R[order.front()];
  const double bin_deg = 360.0 / n;
  std::vector<int> kept;
  for (int k : order) {
    if (R[k] < peak_fraction * max_r && !kept.empty()) break;
    bool far = true;
    for (int j : kept) {
      const int d = std::abs(k - j);
      if (std::min(d, n - d) * bin_deg < band_deg) {
        far = false;
        break;
      }
    }
    if (!far) continue;
    kept.push_back(k);
    double position = k;
    if (refine_subbin) {
      const double left = R[(k + n - 1) % n], mid = R[k], right = R[(k + 1) % n];
      const double curvature = left - 2.0 * mid + right;
      if (curvature < 0.0) position += std::clamp(0.5 * (left - right) / curvature, -0.5, 0.5);
      if (position < 0.0) position += n;
    }
    rolls.push_back(position * bin_deg * kPi / 180.0);
    if (max_peaks > 0 && static_cast<int>(kept.size()) >= max_peaks) break;
  }
  return rolls;
}

Eigen::Isometry3d RollAlignment(const Eigen::Vector3d& scene_centroid, const Eigen::Vector3d& model_centroid,
                                double roll_rad) {
  const Eigen::Matrix3d Rs = RotationToOpticalAxis(scene_centroid);
  const Eigen::Matrix3d Rm = RotationToOpticalAxis(model_centroid);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Rs.transpose() * Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * Rm;
  T.translation() = scene_centroid - T.linear() * model_centroid;
  return T;
}

}  // namespace perceptbench::p01
