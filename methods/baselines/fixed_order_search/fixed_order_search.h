// fixed_order_search: the active-search baseline (issue 14). Visits the rooms in a fixed order, the
// room the agent starts in first, then the others by ascending id, ignoring priors and connectivity;
// in each room it looks around from the room's centre in views_per_room headings (evenly spaced,
// starting along world +x), and claims "found" at the first sighting of the target class with a
// score of at least min_score. After the last view of the last room it gives up.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <deque>
#include <memory>
#include <string>

#include "datasets/core/status.h"
#include "methods/api/active_searcher.h"

namespace perceptbench {

struct FixedOrderSearchParams {
  /// Headings per room: a Kinect v1's 57-62.7 degree horizontal field of view covers the full turn in
  /// ceil(360 / 57) = 7 views.
  int views_per_room = 7;
  /// Camera height above the room's floor, metres (a choice: about the head camera of the PR2-class
  /// robots of p09 and p12).
  double camera_height_m = 1.2;
  /// Camera pitch below the horizon, degrees: table tops (0.7-0.9 m) 1-3 m in front of a camera at
  /// 1.2 m lie 6-22 degrees below it.
  double camera_pitch_down_deg = 15.0;
  /// Sightings of the target with a lower score are ignored.
  double min_score = 0.5;

  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("views_per_room", views_per_room);
    f("camera_height_m", camera_height_m);
    f("camera_pitch_down_deg", camera_pitch_down_deg);
    f("min_score", min_score);
  }
};

class FixedOrderSearch final : public ActiveSearcher {
 public:
  static constexpr const char* kName = "fixed_order_search";
  static Result<std::unique_ptr<ActiveSearcher>> Create(const nlohmann::json& params);
  /// REQUIRES: params.Validate().ok() (checked).
  explicit FixedOrderSearch(const FixedOrderSearchParams& params);

  std::string Name() const override { return kName; }
  nlohmann::json ParamsJson() const override;
  Status Begin(const SearchTask& task) override;
  /// Actions: kView (the plan), kFound, kGiveUp. Stage "decide".
  SearchDecision Step(const SearchObservation& observation) override;
  SearchSummary End() override;

 private:
  // The view of heading k (0 <= k < views_per_room) from room `room`'s centre.
  SearchAction ViewOf(const SearchRoom& room, int k) const;

  FixedOrderSearchParams params_;
  bool begun_ = false;
  bool planned_ = false;
  SearchTask task_;
  std::deque<SearchAction> plan_;
  StageTimes times_;
};

}  // namespace perceptbench
