// The clustering step of the vocabulary tree (methods/common/vocabulary_tree.h): one node's rows into at
// most k clusters. Float rows: k-means (Lloyd) under squared L2 with k-means++ seeding (Arthur and
// Vassilvitskii 2007). Binary rows (bytes): k-majority (Grana et al. 2013) under Hamming distance with
// the same seeding: each centre bit is 1 when more than half of its members have it set (a tie gives 0).
// 8-bit rows under L2 (SIFT's CV_8U descriptors) are clustered as the float rows of the same values
// (float centres; the same distances, centres and assignments as those floats would give).
// Deterministic for an Rng state: ties in the nearest centre go to the lower centre index.
#pragma once

#include <cstdint>
#include <vector>

#include "datasets/core/rng.h"

namespace perceptbench::vocabulary {

/// Rows of a descriptor matrix: row r starts at data + r * stride_bytes and holds `columns` floats,
/// or bytes: packed bits (binary) or 8-bit values under L2 (bytes_l2).
struct RowView {
  const uint8_t* data = nullptr;
  size_t stride_bytes = 0;
  int columns = 0;
  bool binary = false;
  bool bytes_l2 = false;  // byte rows clustered as floats (centres in float_centres); binary is false
  const float* FloatRow(int r) const { return reinterpret_cast<const float*>(data + r * stride_bytes); }
  const uint8_t* ByteRow(int r) const { return data + r * stride_bytes; }
};

/// Squared L2 distance of two float rows (OpenCV's SIMD kernel).
float SquaredL2(const float* a, const float* b, int n);
/// Hamming distance of two byte rows (OpenCV's SIMD kernel).
int Hamming(const uint8_t* a, const uint8_t* b, int n);

/// Clusters of the rows indices[0, count): centres (row-major, `columns` floats or bytes each: bytes in
/// `binary_centres` for binary rows, floats in `float_centres` otherwise) and each row's cluster.
/// Every returned cluster has at least one member; there are fewer than k when the rows have fewer than
/// k distinct values (one cluster when they are all equal).
struct Clusters {
  int num_clusters = 0;
  std::vector<float> float_centres;
  std::vector<uint8_t> binary_centres;
  std::vector<int> assignment;  // per row of indices, in [0, num_clusters)
};
/// Requires count >= 1, k >= 2, iterations >= 1. Stops early when no assignment changes.
Clusters ClusterRows(const RowView& rows, const int* indices, int count, int k, int iterations, Rng& rng);

}  // namespace perceptbench::vocabulary
