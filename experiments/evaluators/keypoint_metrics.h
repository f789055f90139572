// Local-feature metrics on two views with known pixel correspondences (Mikolajczyk et al., "A
// Comparison of Affine Region Detectors", IJCV 2005; Mikolajczyk and Schmid, "A Performance Evaluation
// of Local Descriptors", PAMI 2005), without their planar-homography assumption: where a point of view a
// appears in view b is given by a correspondence function (for rendered views, the depth-and-pose
// correspondences of renderers/views/image_truth.h, e.g. through DenseCorrespondenceMap).
//  - Repeatability: keypoints of a whose surface point is seen in b and keypoints of b whose point is
//    seen in a form the common part; a pair (i, j) corresponds when a_i maps to within max_distance_px of
//    b_j (the epsilon-repeatability of Schmid, Mohr and Bauckhage, IJCV 2000, 1.5 px; positions only, not
//    the region-overlap error, which needs the local affine map); pairs are made one-to-one greedily in
//    increasing distance; repeatability = #correspondences / min(#a in common part, #b in common part).
//  - Matching score: #correct matches / min(#a, #b in the common part), a match (i, j) being correct
//    when i and j are in the common part and a_i maps to within max_distance_px of b_j.
//  - Recall vs 1 - precision (Mikolajczyk and Schmid 2005, Sec. 3.3 / Eq. 1-2): the matches with a
//    distance <= a threshold; recall = #correct / #correspondences, 1 - precision = #false / (#correct +
//    #false), one point per distinct match distance in increasing order. Recall can exceed 1 only when
//    more than one match is correct for one keypoint (threshold matching); nearest-neighbour matches
//    from a give at most one per keypoint of a.
// Pixel coordinates: u right, v down, pixel centres at integers (renderers/views/image_truth.h).
#pragma once

#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "datasets/core/status.h"

namespace perceptbench::evaluators {

struct ImagePoint {
  double u = 0, v = 0;  // pixels
};

/// Where the surface point seen at (u, v) in one view appears in the other; nullopt when it is not seen
/// there (occluded, outside the image or off the surface).
using CorrespondenceFunction = std::function<std::optional<ImagePoint>(const ImagePoint&)>;

/// A per-pixel correspondence map of view a (width x height), filled with Set for each pixel of a that
/// has a correspondence (e.g. every PixelCorrespondence of DepthCorrespondences with stride 1:
/// Set(c.u_a, c.v_a, {c.u_b, c.v_b})). At a sub-pixel position it interpolates bilinearly when the four
/// surrounding pixels are set, else takes the nearest pixel if that one is set.
class DenseCorrespondenceMap {
 public:
  DenseCorrespondenceMap(int width, int height);
  void Set(int u, int v, const ImagePoint& in_b);  // (u, v) must be inside the map (checked)
  std::optional<ImagePoint> operator()(const ImagePoint& in_a) const;
  /// A CorrespondenceFunction that holds a copy of this map.
  CorrespondenceFunction AsFunction() const;

 private:
  std::optional<ImagePoint> At(int u, int v) const;
  int width_, height_;
  std::vector<double> u_b_, v_b_;  // NaN where not set
};

struct KeypointMatchParams {
  double max_distance_px = 1.5;  // Schmid et al. 2000's epsilon-repeatability
};

struct Repeatability {
  int num_common_a = 0, num_common_b = 0;  // keypoints in the common part
  std::vector<std::pair<int, int>> correspondences;  // one-to-one (index in a, index in b)
  double repeatability = 0;  // #correspondences / min(num_common_a, num_common_b); NaN when undefined
  bool undefined = false;    // min(num_common_a, num_common_b) == 0
};

/// Repeatability of keypoints `a` (view a) and `b` (view b); a_to_b and b_to_a map between the views.
/// Status for a non-finite position or a max_distance_px that is not > 0.
Result<Repeatability> KeypointRepeatability(const std::vector<ImagePoint>& a, const std::vector<ImagePoint>& b,
                                            const CorrespondenceFunction& a_to_b,
                                            const CorrespondenceFunction& b_to_a,
                                            const KeypointMatchParams& params = {});

/// A descriptor match between keypoint `a` of view a and `b` of view b, with its descriptor distance
/// (or a ratio; lower = more similar).
struct DescriptorMatch {
  int a = 0, b = 0;
  double distance = 0;
};

/// Matching score of `matches` (all of them count, whatever their distance). Status as
/// KeypointRepeatability, or for a keypoint index out of range.
Result<double> MatchingScore(const std::vector<ImagePoint>& a, const std::vector<ImagePoint>& b,
                             const std::vector<DescriptorMatch>& matches, const CorrespondenceFunction& a_to_b,
                             const CorrespondenceFunction& b_to_a, const KeypointMatchParams& params = {});

struct RecallPrecisionPoint {
  double max_distance = 0;  // matches with distance <= this
  double recall = 0;
  double one_minus_precision = 0;
  int correct = 0, wrong = 0;
};

/// Recall vs 1 - precision over the match distance. Status as MatchingScore, for a non-finite distance,
/// or when the views have no correspondence (recall undefined).
Result<std::vector<RecallPrecisionPoint>> RecallVsOneMinusPrecision(
    const std::vector<ImagePoint>& a, const std::vector<ImagePoint>& b, const std::vector<DescriptorMatch>& matches,
    const CorrespondenceFunction& a_to_b, const CorrespondenceFunction& b_to_a, const KeypointMatchParams& params = {});

}  // namespace perceptbench::evaluators
