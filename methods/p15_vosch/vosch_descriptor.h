// p15: Kanezaki, Marton, Pangercic, Harada, Kuniyoshi, Beetz, "Voxelized Shape and Color Histograms for
// RGB-D" (IROS 2011 workshop): the GRSD2, C3-HLAC, rotation-invariant C3-HLAC, VOSCH and ConVOSCH
// descriptors of a voxelised coloured cloud (paper Sec. IV), public so experiments can time them
// (Table I) and tests can check their properties.
//
// Pipeline (Sec. VI-A parameters): finite points -> normals (pcl::NormalEstimation, 2 cm radius) ->
// 1 cm voxel grid (integer index floor(p / voxel_m), colour = mean RGB of the voxel's points, centroid)
// -> r_min / r_max at each voxel centroid (pcl::RSDEstimation, 1 cm radius, over all points with a
// normal) -> surface type per voxel -> histograms over the occupied voxels and their 3x3x3 neighbours.
//
// Additivity (Sec. IV-C): every histogram is a sum over "reference" voxels x of a term that depends on
// x and its 26 neighbours in the WHOLE grid. The histogram of a set of reference voxels is therefore
// the sum of the histograms of any partition of the set (an object split into parts, or the 7 cm
// subdivisions LSM trains on, Sec. V-A); the neighbours of a part's border voxels are looked up in the
// whole grid, as in Kanezaki's C3-HLAC subdivisions [9].
//
// Differences from PCL's GRSDEstimation (pcl/features/grsd.h), whose labelling rule we keep:
//  - PCL counts transition_matrix(i, j) + transition_matrix(j, i) per bin, which counts a same-type
//    pair of neighbours 4 times and a mixed pair twice; we count each ordered (voxel, neighbour) pair
//    once, so both kinds are counted twice (once from each side) and a voxel-free pair once.
//  - PCL outputs 21 bins including free-free (always 0); GRSD2 drops it (20 bins, Sec. IV-B).
//  - PCL uses pcl::VoxelGrid's leaf layout and its RSD's own search; we keep our own integer grid so
//    that subdivisions and 90-degree grid rotations map voxels exactly, and the thresholds are params.
// Both use RSD at the voxel centroid with the full cloud as search surface, and 26-neighbour adjacency
// instead of the ray casting of the original GRSD [7] (the GRSD2 change of Sec. IV-C).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/status.h"
#include "methods/api/sample.h"
#include "methods/api/stage_times.h"

namespace perceptbench::p15 {

/// Bin counts (Sec. IV).
inline constexpr int kGrsd2Bins = 20;      // 6 surface types: 21 unordered pairs minus free-free
inline constexpr int kC3HlacBins = 981;    // (6 + 21 + 13 * 36) + (6 + 12 + 13 * 36)
inline constexpr int kRiC3HlacBins = 117;  // (6 + 21 + 36) + (6 + 12 + 36), Eq. 5
inline constexpr int kVoschBins = kGrsd2Bins + kRiC3HlacBins;     // 137
inline constexpr int kConVoschBins = kGrsd2Bins + kC3HlacBins;    // 1001

/// The four descriptors the paper compares.
enum class DescriptorKind {
  kGrsd2,     // shape only (20)
  kC3Hlac,    // colour x position, rotation variant (981)
  kConVosch,  // GRSD2 ++ C3-HLAC (1001)
  kVosch,     // GRSD2 ++ rotation-invariant C3-HLAC (137)
};
/// Stable names: "grsd2", "c3hlac", "convosch", "vosch".
inline std::vector<std::pair<DescriptorKind, const char*>> EnumNames(DescriptorKind) {
  return {{DescriptorKind::kGrsd2, "grsd2"},
          {DescriptorKind::kC3Hlac, "c3hlac"},
          {DescriptorKind::kConVosch, "convosch"},
          {DescriptorKind::kVosch, "vosch"}};
}
int DescriptorBins(DescriptorKind kind);
std::string DescriptorName(DescriptorKind kind);

/// Voxel surface classes of GRSD (Sec. IV-B), in bin order. kFree is an empty neighbour cell.
enum class SurfaceType : uint8_t { kFree = 0, kPlane, kCylinder, kSphere, kRim, kNoise };
inline constexpr int kSurfaceTypes = 6;

/// How VoxelizeView finds the neighbours of normals (2 cm) and RSD (1 cm).
enum class SurfaceSearch {
  // Default. The surface points bucketed in the 1 cm voxel cells: a cell wholly inside a query ball
  // adds its precomputed point count / sum / sum of outer products, a cell wholly outside is skipped,
  // only the cells cut by the sphere are tested point by point. Same neighbourhoods as the k-d tree
  // (every point within the radius), covariance accumulated in double; normal from PCL's
  // solvePlaneParameters, r_min / r_max from PCL's computeRSD. Single thread, no k-d tree.
  kVoxelCells,
  // pcl::NormalEstimation + pcl::RSDEstimation over pcl::search::KdTree (the reference path).
  kPclKdTree,
};
/// Stable names: "voxel_cells", "pcl_kdtree".
inline std::vector<std::pair<SurfaceSearch, const char*>> EnumNames(SurfaceSearch) {
  return {{SurfaceSearch::kVoxelCells, "voxel_cells"}, {SurfaceSearch::kPclKdTree, "pcl_kdtree"}};
}

/// Feature-estimation settings shared by every p15 classifier.
struct VoschFeatureParams {
  /// Voxel edge, metres. 1 cm, paper Sec. VI-A.
  double voxel_m = 0.01;
  /// pcl::NormalEstimation radius, metres. 2 cm, Sec. VI-A.
  double normal_radius_m = 0.02;
  /// pcl::RSDEstimation radius around each voxel centroid, metres. 1 cm, Sec. VI-A.
  double rsd_radius_m = 0.01;
  /// RSD distance subdivisions; PCL's default 5 (the paper does not give it).
  int rsd_subdivisions = 5;
  /// RSD radii are capped here (metres); PCL's default 0.2 (not given by the paper).
  double rsd_plane_radius_m = 0.2;
  // Surface type from (r_min, r_max), PCL GRSDEstimation::getSimpleType's rule and defaults (Marton
  // et al. IJRR 2011; not given by the paper): plane if r_min > plane_min_radius_m, else cylinder if
  // r_max > cylinder_min_radius_m, else noise if r_min < noise_max_radius_m, else sphere if
  // r_max - r_min < sphere_max_radius_diff_m, else rim (PCL's "edge").
  double plane_min_radius_m = 0.100;
  double cylinder_min_radius_m = 0.175;
  double noise_max_radius_m = 0.015;
  double sphere_max_radius_diff_m = 0.050;
  /// Optional pcl::VoxelGrid leaf (metres) applied to the surface used for normals and RSD only (voxel
  /// colours always use every point); 0 = every point (the paper's setting). A speed knob.
  double surface_leaf_m = 0.0;
  /// Neighbour search of normals and RSD (an implementation choice, not the paper's: both give the
  /// same neighbourhoods; voxel_cells is ~3x faster, see SurfaceSearch).
  SurfaceSearch surface_search = SurfaceSearch::kVoxelCells;
  /// Fewer finite points fail the sample (a choice: a 2 cm normal needs a few neighbours).
  int min_points = 20;
  /// Fewer occupied voxels fail the sample (a choice: 200 copies of one point are not an object).
  int min_voxels = 3;

  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("voxel_m", voxel_m);
    f("normal_radius_m", normal_radius_m);
    f("rsd_radius_m", rsd_radius_m);
    f("rsd_subdivisions", rsd_subdivisions);
    f("rsd_plane_radius_m", rsd_plane_radius_m);
    f("plane_min_radius_m", plane_min_radius_m);
    f("cylinder_min_radius_m", cylinder_min_radius_m);
    f("noise_max_radius_m", noise_max_radius_m);
    f("sphere_max_radius_diff_m", sphere_max_radius_diff_m);
    f("surface_leaf_m", surface_leaf_m);
    f("surface_search", surface_search);
    f("min_points", min_points);
    f("min_voxels", min_voxels);
  }
};

/// The surface type of (r_min, r_max) (metres) under `params`' thresholds.
SurfaceType ClassifySurface(double r_min, double r_max, const VoschFeatureParams& params);

/// Per-channel colour binarisation thresholds for the second half of C3-HLAC (Sec. IV-A): an 8-bit
/// level L = round(255 * c) binarises to 1 when L > threshold (cv::threshold THRESH_BINARY).
struct ColorThresholds {
  std::array<int, 3> rgb = {127, 127, 127};
};

/// One occupied voxel: integer grid index, mean colour in [0, 1], surface type.
struct Voxel {
  std::array<int, 3> index = {0, 0, 0};
  std::array<float, 3> rgb = {0.0f, 0.0f, 0.0f};
  SurfaceType type = SurfaceType::kNoise;
  int num_points = 0;
};

/// The occupied voxels of one view with an O(1) neighbour lookup.
class VoxelizedView {
 public:
  VoxelizedView() = default;
  /// From explicit voxels (tests, synthetic grids). REQUIRES: indices unique, no kFree type (checked).
  static VoxelizedView FromVoxels(double voxel_m, std::vector<Voxel> voxels);

  double voxel_m() const { return voxel_m_; }
  const std::vector<Voxel>& voxels() const { return voxels_; }
  size_t size() const { return voxels_.size(); }
  /// Position in voxels() of the voxel at `index`, -1 when that cell is empty.
  int Find(int ix, int iy, int iz) const;
  /// Smallest and largest occupied index per axis (REQUIRES: not empty).
  const std::array<int, 3>& min_index() const { return min_; }
  const std::array<int, 3>& max_index() const { return max_; }

 private:
  double voxel_m_ = 0.0;
  std::vector<Voxel> voxels_;
  std::array<int, 3> min_ = {0, 0, 0};
  std::array<int, 3> max_ = {0, 0, 0};
  std::array<int, 3> dims_ = {0, 0, 0};  // lookup grid size = max - min + 1
  std::vector<int> lookup_;              // dense, -1 = empty
};

/// Voxelises a sample's cloud as described at the top of this file. Errors (kInvalidInput, message
/// "<method>: sample \"<id>\": ..."): null / too few finite points / fewer than min_voxels voxels;
/// kInternal when PCL throws. `times` (may be null) gets "descriptor" for the time spent.
/// REQUIRES: params.Validate().ok() (checked).
Result<VoxelizedView> VoxelizeView(const Sample& sample, const VoschFeatureParams& params, const std::string& method,
                                   StageTimes* times);

/// The descriptor of `kind` summed over the reference voxels `reference` (positions in view.voxels();
/// null = every voxel). Unnormalised and additive. Layout: GRSD2 bins are the unordered type pairs
/// (i <= j, free-free dropped) in row-major order of SurfaceType; C3-HLAC is [q1 (6), q2 upper
/// triangle (21), q3(a_0..a_12) (13 x 36, row-major f(x) f(x+a)^T)] on the colours, then [q1 (6), q2
/// (12: upper off-diagonal minus the sin*cos pairs of one channel, which are 0), q3 (13 x 36)] on the
/// binarised colours; the rotation-invariant part puts q4 (36) in place of q3.
///
/// Rotation-invariant q4 (Eq. 5): the paper sums q3 over the 13 half-space displacements. A 90-degree
/// grid rotation maps some of them onto the opposite half (a -> -a), and q3(-a) = q3(a)^T, so the
/// literal sum is not invariant; we sum over all 26 displacements (= q4 + q4^T), which is exactly
/// invariant to the 24 grid rotations and keeps the 36 entries (117 bins).
std::vector<float> ComputeDescriptor(const VoxelizedView& view, DescriptorKind kind, const ColorThresholds& thresholds,
                                     const std::vector<int>* reference = nullptr);

/// The descriptors of cubic subdivisions of the view (Sec. V-A: `block_voxels`-voxel cubes whose
/// origins step by `block_stride_voxels`, i.e. 7 cm cubes overlapping by 5 cm at the defaults),
/// starting at the smallest occupied index and covering the largest; blocks with fewer than
/// `min_block_voxels` occupied voxels are skipped. Each block's histogram sums its reference voxels
/// (neighbours from the whole grid). REQUIRES: block_voxels >= 1, 1 <= stride <= block_voxels.
std::vector<std::vector<float>> SubdivisionDescriptors(const VoxelizedView& view, DescriptorKind kind,
                                                       const ColorThresholds& thresholds, int block_voxels,
                                                       int block_stride_voxels, int min_block_voxels);

/// 256-bin histograms of the voxels' 8-bit channel levels, added to `*hist` (r, g, b).
using ChannelHistogram = std::array<uint64_t, 256>;
void AccumulateColorHistogram(const VoxelizedView& view, std::array<ChannelHistogram, 3>* hist);

/// Otsu's threshold (Otsu 1979, ref. [19]) of a 256-level histogram: the level t maximising the
/// between-class variance of {<= t} and {> t}, the first such level on ties (as OpenCV's
/// THRESH_OTSU for 8-bit images; binarise with level > t). An empty or single-level histogram gives 0.
int OtsuThreshold(const ChannelHistogram& hist);

/// One-call convenience: VoxelizeView then ComputeDescriptor (timed into "descriptor").
Result<std::vector<float>> ComputeDescriptorFromSample(const Sample& sample, DescriptorKind kind,
                                                       const VoschFeatureParams& params,
                                                       const ColorThresholds& thresholds, StageTimes* times);

}  // namespace perceptbench::p15
