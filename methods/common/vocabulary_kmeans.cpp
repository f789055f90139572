#include "methods/common/vocabulary_kmeans.h"

#include <opencv2/core/hal/hal.hpp>

#include <algorithm>
#include <cstring>
#include <limits>

#include "datasets/core/check.h"

namespace perceptbench::vocabulary {
namespace {

// Row r of a float or bytes_l2 view as floats: the row itself, or its bytes converted into `scratch`
// (`columns` floats).
const float* FloatValues(const RowView& rows, int r, float* scratch) {
  if (!rows.bytes_l2) return rows.FloatRow(r);
  const uint8_t* row = rows.ByteRow(r);
  for (int j = 0; j < rows.columns; ++j) scratch[j] = row[j];
  return scratch;
}

// Distance of row r to centre c, squared for float and byte-L2 rows (k-means' objective) and plain
// Hamming for binary rows, as double.
double RowCentreDistance(const RowView& rows, int r, const Clusters& clusters, int c, float* scratch) {
  const size_t n = static_cast<size_t>(rows.columns);
  if (rows.binary) return Hamming(rows.ByteRow(r), clusters.binary_centres.data() + c * n, rows.columns);
  return SquaredL2(FloatValues(rows, r, scratch), clusters.float_centres.data() + c * n, rows.columns);
}

void AppendCentre(const RowView& rows, int r, Clusters* clusters) {
  if (rows.binary) {
    const uint8_t* row = rows.ByteRow(r);
    clusters->binary_centres.insert(clusters->binary_centres.end(), row, row + rows.columns);
  } else {
    std::vector<float> scratch(static_cast<size_t>(rows.columns));
    const float* row = FloatValues(rows, r, scratch.data());
    clusters->float_centres.insert(clusters->float_centres.end(), row, row + rows.columns);
  }
  ++clusters->num_clusters;
}

// k-means++ seeding: the first centre uniformly, each next one with probability proportional to D^2,
// D the distance to the nearest centre so far (Hamming distance for binary rows); stops when every row
// equals a centre.
void SeedCentres(const RowView& rows, const int* indices, int count, int k, Rng& rng, Clusters* clusters) {
  std::uniform_int_distribution<int> first(0, count - 1);
  AppendCentre(rows, indices[first(rng)], clusters);
  std::vector<double> d2(static_cast<size_t>(count), std::numeric_limits<double>::infinity());
  std::vector<float> scratch(static_cast<size_t>(rows.columns));
  while (clusters->num_clusters < k) {
    const int last = clusters->num_clusters - 1;
    double total = 0.0;
    for (int i = 0; i < count; ++i) {
      const double d = RowCentreDistance(rows, indices[i], *clusters, last, scratch.data());
      d2[i] = std::min(d2[i], rows.binary ? d * d : d);
      total += d2[i];
    }
    if (!(total > 0.0)) return;
    std::uniform_real_distribution<double> draw(0.0, total);
    const double u = draw(rng);
    double cumulative = 0.0;
    int pick = count - 1;
    for (int i = 0; i < count; ++i) {
      cumulative += d2[i];
      if (cumulative > u && d2[i] > 0.0) {
        pick = i;
        break;
      }
    }
    while (d2[pick] <= 0.0) --pick;  // rounding at the end of the sum: the last row not yet a centre
    AppendCentre(rows, indices[pick], clusters);
  }
}

// Nearest centre of every row; true when an assignment changed.
bool Assign(const RowView& rows, const int* indices, int count, Clusters* clusters) {
  bool changed = false;
  std::vector<float> scratch(static_cast<size_t>(rows.columns));
  RowView converted = rows;  // a byte-L2 row converted once, then read as a float row
  for (int i = 0; i < count; ++i) {
    int row = indices[i];
    if (rows.bytes_l2) {
      FloatValues(rows, row, scratch.data());
      converted = RowView{reinterpret_cast<const uint8_t*>(scratch.data()), 0, rows.columns, false, false};
      row = 0;
    }
    int best = 0;
    double best_d = RowCentreDistance(converted, row, *clusters, 0, nullptr);
    for (int c = 1; c < clusters->num_clusters; ++c) {
      const double d = RowCentreDistance(converted, row, *clusters, c, nullptr);
      if (d < best_d) {
        best_d = d;
        best = c;
      }
    }
    if (clusters->assignment[i] != best) changed = true;
    clusters->assignment[i] = best;
  }
  return changed;
}

// Each non-empty cluster's centre from its members: the mean (float) or the bitwise majority (binary).
void UpdateCentres(const RowView& rows, const int* indices, int count, Clusters* clusters) {
  const int k = clusters->num_clusters;
  const size_t n = static_cast<size_t>(rows.columns);
  const size_t dims = rows.binary ? n * 8 : n;
  std::vector<double> sums(static_cast<size_t>(k) * dims, 0.0);
  std::vector<int> members(static_cast<size_t>(k), 0);
  for (int i = 0; i < count; ++i) {
    const int c = clusters->assignment[i];
    ++members[c];
    double* sum = sums.data() + c * dims;
    if (rows.binary) {
      const uint8_t* row = rows.ByteRow(indices[i]);
      for (size_t b = 0; b < dims; ++b) sum[b] += (row[b / 8] >> (7 - b % 8)) & 1;
    } else if (rows.bytes_l2) {
      const uint8_t* row = rows.ByteRow(indices[i]);
      for (size_t j = 0; j < dims; ++j) sum[j] += static_cast<float>(row[j]);
    } else {
      const float* row = rows.FloatRow(indices[i]);
      for (size_t j = 0; j < dims; ++j) sum[j] += row[j];
    }
  }
  for (int c = 0; c < k; ++c) {
    if (members[c] == 0) continue;  // an empty cluster keeps its centre and is dropped at the end
    const double* sum = sums.data() + c * dims;
    if (rows.binary) {
      uint8_t* centre = clusters->binary_centres.data() + c * n;
      std::memset(centre, 0, n);
      for (size_t b = 0; b < dims; ++b) {
        if (2.0 * sum[b] > members[c]) centre[b / 8] |= static_cast<uint8_t>(1u << (7 - b % 8));
      }
    } else {
      float* centre = clusters->float_centres.data() + c * n;
      for (size_t j = 0; j < dims; ++j) centre[j] = static_cast<float>(sum[j] / members[c]);
    }
  }
}

// Drops clusters without members and renumbers the rest in order.
void DropEmpty(const RowView& rows, int count, Clusters* clusters) {
  const size_t n = static_cast<size_t>(rows.columns);
  std::vector<int> members(static_cast<size_t>(clusters->num_clusters), 0);
  for (int i = 0; i < count; ++i) ++members[clusters->assignment[i]];
  std::vector<int> renumber(members.size(), -1);
  int kept = 0;
  for (int c = 0; c < clusters->num_clusters; ++c) {
    if (members[c] == 0) continue;
    if (kept != c) {
      if (rows.binary) {
        std::memcpy(clusters->binary_centres.data() + kept * n, clusters->binary_centres.data() + c * n, n);
      } else {
        std::memcpy(clusters->float_centres.data() + kept * n, clusters->float_centres.data() + c * n,
                    n * sizeof(float));
      }
    }
    renumber[c] = kept++;
  }
  for (int i = 0; i < count; ++i) clusters->assignment[i] = renumber[clusters->assignment[i]];
  clusters->num_clusters = kept;
  clusters->binary_centres.resize(rows.binary ? kept * n : 0);
  clusters->float_centres.resize(rows.binary ? 0 : kept * n);
}

}  // namespace

float SquaredL2(const float* a, const float* b, int n) { return cv::hal::normL2Sqr_(a, b, n); }

int Hamming(const uint8_t* a, const uint8_t* b, int n) { return cv::hal::normHamming(a, b, n); }

Clusters ClusterRows(const RowView& rows, const int* indices, int count, int k, int iterations, Rng& rng) {
  PB_CHECK(count >= 1 && k >= 2 && iterations >= 1) << "ClusterRows: count " << count << ", k " << k;
  Clusters clusters;
  SeedCentres(rows, indices, count, k, rng, &clusters);
  clusters.assignment.assign(static_cast<size_t>(count), -1);
  for (int it = 0; it < iterations; ++it) {
    const bool changed = Assign(rows, indices, count, &clusters);
    UpdateCentres(rows, indices, count, &clusters);
    if (!changed) break;
  }
  DropEmpty(rows, count, &clusters);
  return clusters;
}

}  // namespace perceptbench::vocabulary
