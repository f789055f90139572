#include "methods/baselines/fixed_order_search/fixed_order_search.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

#include "datasets/core/check.h"
#include "datasets/core/params_codec.h"

namespace perceptbench {

Status FixedOrderSearchParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("views_per_room", views_per_room, 1, 360));
  PB_RETURN_IF_ERROR(params::RequireInRange("camera_height_m", camera_height_m, 0.0, 10.0));
  // LookAt needs a viewing direction off the vertical.
  PB_RETURN_IF_ERROR(params::RequireInRange("camera_pitch_down_deg", camera_pitch_down_deg, -80.0, 80.0));
  PB_RETURN_IF_ERROR(params::RequireFinite("min_score", min_score));
  return Status::Ok();
}

Result<std::unique_ptr<ActiveSearcher>> FixedOrderSearch::Create(const nlohmann::json& params_json) {
  return params::CreateMethod<ActiveSearcher, FixedOrderSearch, FixedOrderSearchParams>(params_json);
}

FixedOrderSearch::FixedOrderSearch(const FixedOrderSearchParams& params) : params_(params) {
  PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
}

nlohmann::json FixedOrderSearch::ParamsJson() const { return params::ToJson(params_); }

Status FixedOrderSearch::Begin(const SearchTask& task) {
  begun_ = false;
  planned_ = false;
  plan_.clear();
  times_ = StageTimes();
  PB_RETURN_IF_ERROR(CheckSearchTask(kName, task));
  task_ = task;
  begun_ = true;
  return Status::Ok();
}

SearchAction FixedOrderSearch::ViewOf(const SearchRoom& room, int k) const {
  constexpr double kPi = 3.14159265358979323846;
  const double yaw = 2.0 * kPi * k / params_.views_per_room;
  const double pitch = params_.camera_pitch_down_deg * kPi / 180.0;
  const Eigen::Vector3d eye(room.centre.x(), room.centre.y(), room.floor_z_m + params_.camera_height_m);
  const Eigen::Vector3d forward(std::cos(yaw) * std::cos(pitch), std::sin(yaw) * std::cos(pitch), -std::sin(pitch));
  SearchAction action;
  action.kind = SearchAction::Kind::kView;
  action.room = room.id;
  action.T_world_camera = LookAt(eye, eye + forward, Eigen::Vector3d::UnitZ());
  return action;
}

SearchDecision FixedOrderSearch::Step(const SearchObservation& observation) {
  SearchDecision decision;
  ScopedStageTimer timer(&decision.times, "decide");
  const std::vector<SearchRoom>& rooms = task_.knowledge.rooms;
  const auto known = [&](int id) {
    return std::any_of(rooms.begin(), rooms.end(), [id](const SearchRoom& r) { return r.id == id; });
  };
  if (!begun_) {
    decision.status = InvalidInput(std::string(kName) + ": Step before a successful Begin");
  } else if (observation.room != -1 && !known(observation.room)) {
    decision.status = InvalidInput(std::string(kName) + ": observation in unknown room " + std::to_string(observation.room));
  }
  if (!decision.status.ok()) return decision;
  if (!planned_) {  // the start room first, then the others by ascending id
    std::vector<const SearchRoom*> order;
    for (const SearchRoom& r : rooms) order.push_back(&r);
    std::stable_sort(order.begin(), order.end(), [&](const SearchRoom* a, const SearchRoom* b) {
      const bool a_start = a->id == observation.room, b_start = b->id == observation.room;
      return a_start != b_start ? a_start : a->id < b->id;
    });
    for (const SearchRoom* r : order) {
      for (int k = 0; k < params_.views_per_room; ++k) plan_.push_back(ViewOf(*r, k));
    }
    planned_ = true;
  }
  const ObjectSighting* best = nullptr;
  for (const ObjectSighting& s : observation.sightings) {
    if (s.label == task_.target_class && s.score >= params_.min_score && (best == nullptr || s.score > best->score)) {
      best = &s;
    }
  }
  if (best != nullptr) {
    decision.action.kind = SearchAction::Kind::kFound;
    decision.action.room = observation.room;
    decision.action.position = best->position;
  } else if (plan_.empty()) {
    decision.action.kind = SearchAction::Kind::kGiveUp;
  } else {
    decision.action = plan_.front();
    plan_.pop_front();
  }
  timer.Stop();
  times_.Merge(decision.times);
  return decision;
}

SearchSummary FixedOrderSearch::End() {
  SearchSummary summary;
  if (!begun_) summary.status = InvalidInput(std::string(kName) + ": End before a successful Begin");
  summary.times = times_;
  return summary;
}

}  // namespace perceptbench
