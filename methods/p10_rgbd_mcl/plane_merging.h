// Algorithm 2 of p10 (Fallon and Leonard 2012, Sec. II-B, "Planar Submap Determination"): the plane
// observations whose centroids lie within 5 m of a submap centre are merged: a seed plane takes every
// other plane whose normal is within 4 degrees of its own, which lies less than 5 cm from it along
// the normal and whose projected points overlap it by more than 80 %; the merged plane, centroid and
// convex hull are re-estimated from the members' points, weighted by their point counts.
//
// World frame, metres.
#pragma once

#include <Eigen/Core>
#include <array>
#include <utility>
#include <vector>

#include "datasets/core/status.h"
#include "methods/p10_rgbd_mcl/planes.h"

namespace perceptbench::p10 {

/// Which points the 80 % overlap counts: the candidate's projected points inside the seed's hull (the
/// printed "the 2nd polygon can be projected onto the first"), or the smaller plane's inside the
/// larger's.
enum class OverlapDirection { kCandidateInSeed, kSmallerInLarger };
inline std::array<std::pair<OverlapDirection, const char*>, 2> EnumNames(OverlapDirection) {
  return {{{OverlapDirection::kCandidateInSeed, "candidate_in_seed"},
           {OverlapDirection::kSmallerInLarger, "smaller_in_larger"}}};
}

struct PlaneMergingParams {
  double submap_radius_m = 5.0;     // Sec. II-B: planes within 5 m of the submap centre
  double max_angle_deg = 4.0;       // Sec. II-B: normals within 4 degrees
  double max_offset_m = 0.05;       // Sec. II-B: less than 5 cm of translation (candidate centroid to seed plane)
  double min_overlap = 0.8;         // Sec. II-B: more than 80 % overlap of the projected points
  OverlapDirection overlap = OverlapDirection::kCandidateInSeed;
  int max_support = 2000;           // support points kept per merged plane (memory only)

  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("submap_radius_m", submap_radius_m);
    f("max_angle_deg", max_angle_deg);
    f("max_offset_m", max_offset_m);
    f("min_overlap", min_overlap);
    f("overlap", overlap);
    f("max_support", max_support);
  }
};

/// Fraction of `from`'s support points whose projection onto `onto`'s plane falls inside its hull
/// (0 when `from` has no support).
double OverlapFraction(const PlanarPolygon& from, const PlanarPolygon& onto);

/// Algorithm 2 around `centre`: the merged planes of the observations within the radius. Seeds are
/// taken in decreasing point count (the paper: "choose a plane"); each seed is compared with every
/// remaining plane (not with the growing merge). Observations without support points are merged by
/// their hull corners. REQUIRES: params.Validate().ok() (checked).
std::vector<PlanarPolygon> MergePlanes(const std::vector<PlanarPolygon>& observations, const Eigen::Vector3d& centre,
                                       const PlaneMergingParams& params);

}  // namespace perceptbench::p10
