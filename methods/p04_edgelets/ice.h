// p04 verification (Sec. III-B): the edgelet distance (Eq. 2), closest-edgelet correspondences with a
// cut-off (Eq. 1), Iterative Closest Edgelet refinement of an affine map from a view into the test
// image, and the detection cost E (Eq. 3).
#pragma once

#include <array>
#include <optional>
#include <utility>
#include <vector>

#include "methods/p04_edgelets/edgelets.h"

namespace perceptbench::p04 {

/// A 2D affine map (x, y) -> (a x + b y + tx, c x + d y + ty), pixels.
struct Affine {
  double a = 1, b = 0, tx = 0, c = 0, d = 1, ty = 0;
  /// The edgelet mapped: centre by the map, orientation by its linear part (mod pi).
  Edgelet Map(const Edgelet& e) const;
  double Determinant() const { return a * d - b * c; }
  /// Singular values of the linear part, larger first.
  std::pair<double, double> SingularValues() const;
};

/// The least-squares affine taking src[i] to dst[i] (positions only; the paper's "affine homography
/// ... for |c| >= 4"). nullopt for fewer than 3 pairs or (near-)collinear src points (the spread of
/// src across its principal line below 1e-3 px RMS). The plain least-squares fit is solved in closed
/// form: cv::estimateAffine2D only offers robust (RANSAC / LMEDS) fits.
std::optional<Affine> LeastSquaresAffine(const std::vector<std::array<double, 2>>& src,
                                         const std::vector<std::array<double, 2>>& dst);

/// Eq. 2: |a.pos - b.pos|_2 + lambda |a.ori - b.ori|, the orientation difference of undirected
/// edgelets taken modulo pi (so in [0, pi/2]). lambda in pixels per radian.
double EdgeletDistance(const Edgelet& a, const Edgelet& b, double lambda);

/// The test edgelets of one image in square cells of `cell_px`, for closest-edgelet queries.
class EdgeletGrid {
 public:
  /// REQUIRES: cell_px > 0.
  EdgeletGrid(const std::vector<Edgelet>& edgelets, double cell_px);
  const std::vector<Edgelet>& edgelets() const { return edgelets_; }
  /// Eq. 1: the index of the test edgelet closest to `e` by EdgeletDistance if that distance is below
  /// beta, else -1 (with *distance set); edgelets with removed[j] != 0 are skipped (removed may be null).
  int Closest(const Edgelet& e, double lambda, double beta, const std::vector<char>* removed, double* distance) const;

 private:
  std::vector<Edgelet> edgelets_;
  double cell_px_;
  int cols_ = 0, rows_ = 0;
  double x0_ = 0, y0_ = 0;
  std::vector<std::vector<int>> cells_;
};

/// Which way up the scale ratio of Eq. 3 is (the print is garbled).
enum class CostRatio { kDistinctOverMatched, kMatchedOverDistinct };
inline std::array<std::pair<CostRatio, const char*>, 2> EnumNames(CostRatio) {
  return {{{CostRatio::kDistinctOverMatched, "distinct_over_matched"},
           {CostRatio::kMatchedOverDistinct, "matched_over_distinct"}}};
}

struct IceSettings {
  double lambda = 10;  // px per radian
  double beta = 8;     // px
  int steps = 10;
  CostRatio ratio = CostRatio::kDistinctOverMatched;
};

/// Eq. 3 over given correspondences: [sum_i min(d_i, beta) / |view|] x ratio, with an unmatched view
/// edgelet (match[i] < 0) costing beta and ratio = |distinct matched test edgelets| / |matched view
/// edgelets| (or its inverse); ratio 1 when nothing matched. match and distance have one entry per
/// view edgelet.
double DetectionCost(const std::vector<int>& match, const std::vector<double>& distance, const IceSettings& s);

struct IceResult {
  Affine H;
  std::vector<int> match;        // per view edgelet: test edgelet index or -1 (Eq. 1 under H)
  std::vector<double> distance;  // per view edgelet: Eq. 2 to its match (beta when none)
  double cost = 0;               // Eq. 3
  int steps = 0;                 // refits made
};

/// ICE: correspondences under H (Eq. 1), the least-squares affine of all matched pairs, repeated up
/// to s.steps times or until no mapped view edgelet moves by 1e-3 px; then Eq. 1 and Eq. 3 under the
/// final map. A refit that fails (under 3 matches, collinear) keeps the previous map.
IceResult RefineIce(const std::vector<Edgelet>& view, const EdgeletGrid& grid, const Affine& H0, const IceSettings& s,
                    const std::vector<char>* removed);

}  // namespace perceptbench::p04
