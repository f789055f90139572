// The histogram part of p15's descriptors (PCL-free; VoxelizeView lives in vosch_voxelize.cpp).
#include "methods/p15_vosch/vosch_descriptor.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "datasets/core/check.h"
#include "datasets/core/param_checks.h"

namespace perceptbench::p15 {

int DescriptorBins(DescriptorKind kind) {
  switch (kind) {
    case DescriptorKind::kGrsd2:
      return kGrsd2Bins;
    case DescriptorKind::kC3Hlac:
      return kC3HlacBins;
    case DescriptorKind::kConVosch:
      return kConVoschBins;
    case DescriptorKind::kVosch:
      return kVoschBins;
  }
  return 0;
}

std::string DescriptorName(DescriptorKind kind) {
  for (const auto& [k, name] : EnumNames(DescriptorKind{})) {
    if (k == kind) return name;
  }
  return "?";
}

Status VoschFeatureParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("voxel_m", voxel_m, 1e-4, 1.0));
  PB_RETURN_IF_ERROR(params::RequireGreater("normal_radius_m", normal_radius_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("normal_radius_m", normal_radius_m, 0.0, 1.0));
  PB_RETURN_IF_ERROR(params::RequireGreater("rsd_radius_m", rsd_radius_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("rsd_radius_m", rsd_radius_m, 0.0, 1.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("rsd_subdivisions", rsd_subdivisions, 1, 100));
  PB_RETURN_IF_ERROR(params::RequireGreater("rsd_plane_radius_m", rsd_plane_radius_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("plane_min_radius_m", plane_min_radius_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("cylinder_min_radius_m", cylinder_min_radius_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("noise_max_radius_m", noise_max_radius_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("sphere_max_radius_diff_m", sphere_max_radius_diff_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("surface_leaf_m", surface_leaf_m, 0.0, 1.0));
  if (surface_leaf_m >= normal_radius_m) {
    return params::FieldError("surface_leaf_m", "must be < normal_radius_m (" + params::FormatNumber(normal_radius_m) +
                                                    "), got " + params::FormatNumber(surface_leaf_m));
  }
  PB_RETURN_IF_ERROR(params::RequireAtLeast("min_points", min_points, 3));  // a normal needs 3 points
  PB_RETURN_IF_ERROR(params::RequireAtLeast("min_voxels", min_voxels, 1));
  return Status::Ok();
}

SurfaceType ClassifySurface(double r_min, double r_max, const VoschFeatureParams& p) {
  // The order of PCL's GRSDEstimation::getSimpleType.
  if (r_min > p.plane_min_radius_m) return SurfaceType::kPlane;
  if (r_max > p.cylinder_min_radius_m) return SurfaceType::kCylinder;
  if (r_min < p.noise_max_radius_m) return SurfaceType::kNoise;
  if (r_max - r_min < p.sphere_max_radius_diff_m) return SurfaceType::kSphere;
  return SurfaceType::kRim;
}

// ---------------------------------------------------------------------------------------------------
// VoxelizedView

VoxelizedView VoxelizedView::FromVoxels(double voxel_m, std::vector<Voxel> voxels) {
  VoxelizedView view;
  view.voxel_m_ = voxel_m;
  view.voxels_ = std::move(voxels);
  if (view.voxels_.empty()) return view;
  view.min_ = view.max_ = view.voxels_.front().index;
  for (const Voxel& v : view.voxels_) {
    PB_CHECK(v.type != SurfaceType::kFree) << "an occupied voxel cannot be of type free";
    for (int a = 0; a < 3; ++a) {
      view.min_[a] = std::min(view.min_[a], v.index[a]);
      view.max_[a] = std::max(view.max_[a], v.index[a]);
    }
  }
  for (int a = 0; a < 3; ++a) view.dims_[a] = view.max_[a] - view.min_[a] + 1;
  const size_t cells = size_t(view.dims_[0]) * size_t(view.dims_[1]) * size_t(view.dims_[2]);
  PB_CHECK(cells < (size_t(1) << 31)) << "voxel grid of " << cells << " cells is too large";
  view.lookup_.assign(cells, -1);
  for (size_t i = 0; i < view.voxels_.size(); ++i) {
    const auto& idx = view.voxels_[i].index;
    const size_t cell = (size_t(idx[2] - view.min_[2]) * view.dims_[1] + size_t(idx[1] - view.min_[1])) * view.dims_[0] +
                        size_t(idx[0] - view.min_[0]);
    PB_CHECK(view.lookup_[cell] < 0) << "voxel index (" << idx[0] << ", " << idx[1] << ", " << idx[2] << ") twice";
    view.lookup_[cell] = static_cast<int>(i);
  }
  return view;
}

int VoxelizedView::Find(int ix, int iy, int iz) const {
  if (voxels_.empty()) return -1;
  const int x = ix - min_[0], y = iy - min_[1], z = iz - min_[2];
  if (x < 0 || y < 0 || z < 0 || x >= dims_[0] || y >= dims_[1] || z >= dims_[2]) return -1;
  return lookup_[(size_t(z) * dims_[1] + size_t(y)) * dims_[0] + size_t(x)];
}

// ---------------------------------------------------------------------------------------------------
// Histogram kernels

namespace {

constexpr double kHalfPi = 1.57079632679489661923;

struct Offset {
  int dx, dy, dz;
};

/// The 26 neighbour displacements; the first 13 are the half space (dz > 0, or dz == 0 and dy > 0, or
/// dz == dy == 0 and dx > 0), the last 13 their negations in the same order.
const std::array<Offset, 26>& Neighbours() {
  static const std::array<Offset, 26> offsets = [] {
    std::array<Offset, 26> o{};
    int n = 0;
    for (int dz = -1; dz <= 1; ++dz) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const bool half = dz > 0 || (dz == 0 && dy > 0) || (dz == 0 && dy == 0 && dx > 0);
          if (half) o[n++] = {dx, dy, dz};
        }
      }
    }
    for (int i = 0; i < 13; ++i) o[13 + i] = {-o[i].dx, -o[i].dy, -o[i].dz};
    return o;
  }();
  return offsets;
}

/// Bin of the unordered surface-type pair {a, b} in GRSD2 (free-free has none: -1).
const std::array<std::array<int, kSurfaceTypes>, kSurfaceTypes>& PairBins() {
  static const auto bins = [] {
    std::array<std::array<int, kSurfaceTypes>, kSurfaceTypes> b{};
    int n = 0;
    for (int i = 0; i < kSurfaceTypes; ++i) {
      for (int j = i; j < kSurfaceTypes; ++j) {
        const int bin = (i == 0 && j == 0) ? -1 : n++;
        b[i][j] = b[j][i] = bin;
      }
    }
    PB_CHECK(n == kGrsd2Bins) << n;
    return b;
  }();
  return bins;
}

/// (a, b) pairs of the binarised q2: a < b, minus the sin/cos pair of one channel (always 0). 12.
const std::vector<std::pair<int, int>>& BinaryQ2Pairs() {
  static const auto pairs = [] {
    std::vector<std::pair<int, int>> p;
    for (int a = 0; a < 6; ++a) {
      for (int b = a + 1; b < 6; ++b) {
        if (b == a + 1 && a % 2 == 0) continue;  // (r1, r2), (g1, g2), (b1, b2)
        p.emplace_back(a, b);
      }
    }
    PB_CHECK(p.size() == 12) << p.size();
    return p;
  }();
  return pairs;
}

using Feature6 = std::array<double, 6>;

/// f(x) of Sec. IV-A: [sin(pi/2 r), cos(pi/2 r), sin(pi/2 g), cos(pi/2 g), sin(pi/2 b), cos(pi/2 b)].
Feature6 ColorFeature(const Voxel& v) {
  Feature6 f;
  for (int c = 0; c < 3; ++c) {
    f[2 * c] = std::sin(kHalfPi * v.rgb[c]);
    f[2 * c + 1] = std::cos(kHalfPi * v.rgb[c]);
  }
  return f;
}

int Level8(float c) { return static_cast<int>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f)); }

/// f(x) on the binarised colours: sin(pi/2 b) = b, cos(pi/2 b) = 1 - b exactly for b in {0, 1}.
Feature6 BinaryFeature(const Voxel& v, const ColorThresholds& t) {
  Feature6 f;
  for (int c = 0; c < 3; ++c) {
    const double b = Level8(v.rgb[c]) > t.rgb[c] ? 1.0 : 0.0;
    f[2 * c] = b;
    f[2 * c + 1] = 1.0 - b;
  }
  return f;
}

/// Precomputed per-voxel features and neighbour positions of a view.
struct Prepared {
  std::vector<Feature6> f, fb;
  std::vector<std::array<int, 26>> nb;  // position of each neighbour, -1 = free
};

Prepared Prepare(const VoxelizedView& view, const ColorThresholds& t, bool need_color) {
  Prepared p;
  const auto& voxels = view.voxels();
  const auto& off = Neighbours();
  p.nb.resize(voxels.size());
  if (need_color) {
    p.f.resize(voxels.size());
    p.fb.resize(voxels.size());
  }
  for (size_t i = 0; i < voxels.size(); ++i) {
    const auto& idx = voxels[i].index;
    for (int k = 0; k < 26; ++k) p.nb[i][k] = view.Find(idx[0] + off[k].dx, idx[1] + off[k].dy, idx[2] + off[k].dz);
    if (need_color) {
      p.f[i] = ColorFeature(voxels[i]);
      p.fb[i] = BinaryFeature(voxels[i], t);
    }
  }
  return p;
}

void AddGrsd2(const VoxelizedView& view, const Prepared& p, int i, double* out) {
  const auto& bins = PairBins();
  const auto& voxels = view.voxels();
  const int ti = static_cast<int>(voxels[i].type);
  for (int k = 0; k < 26; ++k) {
    const int n = p.nb[i][k];
    const int tn = n < 0 ? 0 : static_cast<int>(voxels[n].type);
    out[bins[ti][tn]] += 1.0;
  }
}

/// q1 (6) and q2 (21 or, binarised, 12) of one voxel; returns the number of values written.
int AddQ1Q2(const Feature6& f, bool binary, double* out) {
  int o = 0;
  for (int a = 0; a < 6; ++a) out[o++] += f[a];
  if (!binary) {
    for (int a = 0; a < 6; ++a) {
      for (int b = a; b < 6; ++b) out[o++] += f[a] * f[b];
    }
  } else {
    for (const auto& [a, b] : BinaryQ2Pairs()) out[o++] += f[a] * f[b];
  }
  return o;
}

void AddOuter(const Feature6& f, const Feature6& g, double* out) {
  for (int a = 0; a < 6; ++a) {
    const double fa = f[a];
    for (int b = 0; b < 6; ++b) out[a * 6 + b] += fa * g[b];
  }
}

/// C3-HLAC (981) of one reference voxel (Eqs. 1-3, colour then binarised).
void AddC3Hlac(const Prepared& p, int i, double* out) {
  for (int pass = 0; pass < 2; ++pass) {
    const bool binary = pass == 1;
    const auto& F = binary ? p.fb : p.f;
    out += AddQ1Q2(F[i], binary, out);
    for (int k = 0; k < 13; ++k) {
      const int n = p.nb[i][k];
      if (n >= 0) AddOuter(F[i], F[n], out);
      out += 36;
    }
  }
}

/// Rotation-invariant C3-HLAC (117) of one reference voxel (Eq. 5 over all 26 displacements).
void AddRiC3Hlac(const Prepared& p, int i, double* out) {
  for (int pass = 0; pass < 2; ++pass) {
    const bool binary = pass == 1;
    const auto& F = binary ? p.fb : p.f;
    out += AddQ1Q2(F[i], binary, out);
    for (int k = 0; k < 26; ++k) {
      const int n = p.nb[i][k];
      if (n >= 0) AddOuter(F[i], F[n], out);
    }
    out += 36;
  }
}

void AddVoxel(DescriptorKind kind, const VoxelizedView& view, const Prepared& p, int i, double* out) {
  switch (kind) {
    case DescriptorKind::kGrsd2:
      AddGrsd2(view, p, i, out);
      break;
    case DescriptorKind::kC3Hlac:
      AddC3Hlac(p, i, out);
      break;
    case DescriptorKind::kConVosch:
      AddGrsd2(view, p, i, out);
      AddC3Hlac(p, i, out + kGrsd2Bins);
      break;
    case DescriptorKind::kVosch:
      AddGrsd2(view, p, i, out);
      AddRiC3Hlac(p, i, out + kGrsd2Bins);
      break;
  }
}

std::vector<float> ToFloat(const std::vector<double>& v) { return std::vector<float>(v.begin(), v.end()); }

}  // namespace

std::vector<float> ComputeDescriptor(const VoxelizedView& view, DescriptorKind kind, const ColorThresholds& thresholds,
                                     const std::vector<int>* reference) {
  const int bins = DescriptorBins(kind);
  std::vector<double> sum(bins, 0.0);
  if (view.size() == 0) return ToFloat(sum);
  const Prepared p = Prepare(view, thresholds, kind != DescriptorKind::kGrsd2);
  if (reference == nullptr) {
    for (int i = 0; i < static_cast<int>(view.size()); ++i) AddVoxel(kind, view, p, i, sum.data());
  } else {
    for (int i : *reference) {
      PB_CHECK(i >= 0 && i < static_cast<int>(view.size())) << "reference voxel " << i << " out of range";
      AddVoxel(kind, view, p, i, sum.data());
    }
  }
  return ToFloat(sum);
}

std::vector<std::vector<float>> SubdivisionDescriptors(const VoxelizedView& view, DescriptorKind kind,
                                                       const ColorThresholds& thresholds, int block_voxels,
                                                       int block_stride_voxels, int min_block_voxels) {
  PB_CHECK(block_voxels >= 1 && block_stride_voxels >= 1 && block_stride_voxels <= block_voxels)
      << "block " << block_voxels << ", stride " << block_stride_voxels;
  std::vector<std::vector<float>> out;
  if (view.size() == 0) return out;
  const int B = block_voxels, S = block_stride_voxels;
  // Block origins per axis: min, min + S, ... until a block reaches the largest index.
  std::array<int, 3> count{};
  for (int a = 0; a < 3; ++a) {
    const int extent = view.max_index()[a] - view.min_index()[a] + 1;
    count[a] = extent <= B ? 1 : 1 + (extent - B + S - 1) / S;
  }
  const int bins = DescriptorBins(kind);
  const Prepared p = Prepare(view, thresholds, kind != DescriptorKind::kGrsd2);
  // Each voxel's contribution once, then added to every block that holds it.
  std::unordered_map<int, std::pair<int, std::vector<double>>> blocks;  // block id -> (voxels, sum)
  std::vector<double> contribution(bins);
  for (int i = 0; i < static_cast<int>(view.size()); ++i) {
    std::fill(contribution.begin(), contribution.end(), 0.0);
    AddVoxel(kind, view, p, i, contribution.data());
    std::array<int, 3> lo{}, hi{};
    for (int a = 0; a < 3; ++a) {
      const int r = view.voxels()[i].index[a] - view.min_index()[a];  // >= 0
      // Blocks k with k S <= r <= k S + B - 1.
      lo[a] = r - B + 1 <= 0 ? 0 : (r - B + S) / S;  // ceil((r - B + 1) / S)
      hi[a] = std::min(count[a] - 1, r / S);
    }
    for (int kz = lo[2]; kz <= hi[2]; ++kz) {
      for (int ky = lo[1]; ky <= hi[1]; ++ky) {
        for (int kx = lo[0]; kx <= hi[0]; ++kx) {
          const int id = (kz * count[1] + ky) * count[0] + kx;
          auto& block = blocks[id];
          if (block.second.empty()) block.second.assign(bins, 0.0);
          block.first += 1;
          for (int b = 0; b < bins; ++b) block.second[b] += contribution[b];
        }
      }
    }
  }
  std::vector<int> ids;
  ids.reserve(blocks.size());
  for (const auto& [id, block] : blocks) {
    if (block.first >= min_block_voxels) ids.push_back(id);
  }
  std::sort(ids.begin(), ids.end());  // deterministic order
  out.reserve(ids.size());
  for (int id : ids) out.push_back(ToFloat(blocks[id].second));
  return out;
}

void AccumulateColorHistogram(const VoxelizedView& view, std::array<ChannelHistogram, 3>* hist) {
  for (const Voxel& v : view.voxels()) {
    for (int c = 0; c < 3; ++c) (*hist)[c][Level8(v.rgb[c])] += 1;
  }
}

int OtsuThreshold(const ChannelHistogram& hist) {
  double total = 0.0, sum_all = 0.0;
  for (int i = 0; i < 256; ++i) {
    total += double(hist[i]);
    sum_all += i * double(hist[i]);
  }
  if (total <= 0.0) return 0;
  const double mu = sum_all / total;
  double q1 = 0.0, sum1 = 0.0, best_sigma = 0.0;
  int best = 0;
  for (int t = 0; t < 256; ++t) {
    const double p = double(hist[t]) / total;
    q1 += p;
    sum1 += t * p;
    const double q2 = 1.0 - q1;
    if (std::min(q1, q2) < 1.1920929e-07 || std::max(q1, q2) > 1.0 - 1.1920929e-07) continue;  // FLT_EPSILON
    const double mu1 = sum1 / q1;
    const double mu2 = (mu - q1 * mu1) / q2;
    const double sigma = q1 * q2 * (mu1 - mu2) * (mu1 - mu2);  // between-class variance
    if (sigma > best_sigma) {
      best_sigma = sigma;
      best = t;
    }
  }
  return best;
}

}  // namespace perceptbench::p15
