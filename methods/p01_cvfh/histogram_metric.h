// Paper p01 (Aldoma, Vincze, Rusu 2011), Sec. IV-B, Eq. 7: the histogram distance used to match CVFH
// (and, through the same pipeline, VFH / OUR-CVFH / ESF) descriptors. PCL- and JSON-free.
#pragma once

#include <cstddef>
#include <vector>

#include "datasets/core/check.h"

namespace perceptbench::p01 {

/// d(A, B) = 1 - (1 + sum_i min(A_i, B_i)) / (1 + sum_i max(A_i, B_i))   (Eq. 7)
///
/// In [0, 1) for non-negative histograms; 0 iff A == B. The "+1" terms keep it defined for two empty
/// histograms (d = 0). Unlike L1 / L2, a few outlier bins (missing object parts) change the ratio
/// only by their share of the whole mass ("distributes the outliers weight over the whole histogram").
/// Sums are accumulated in double. The pointer form reads `bins` values at a and b (descriptor rows);
/// the vector form REQUIRES a.size() == b.size() (checked).
inline double P01HistogramDistance(const float* a, const float* b, size_t bins) {
  double sum_min = 0.0;
  double sum_max = 0.0;
  for (size_t i = 0; i < bins; ++i) {
    const double x = a[i];
    const double y = b[i];
    if (x < y) {
      sum_min += x;
      sum_max += y;
    } else {
      sum_min += y;
      sum_max += x;
    }
  }
  return 1.0 - (1.0 + sum_min) / (1.0 + sum_max);
}
inline double P01HistogramDistance(const std::vector<float>& a, const std::vector<float>& b) {
  PB_CHECK(a.size() == b.size()) << "histogram sizes differ: " << a.size() << " vs " << b.size();
  return P01HistogramDistance(a.data(), b.data(), a.size());
}

}  // namespace perceptbench::p01
