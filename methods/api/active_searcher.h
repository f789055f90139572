// Task family "active_search" (p09, p12 object search in a building; p06's arena agent): an episode
// in which a searcher, given what it knows of the building and a target, picks the next action; a
// SearchWorld answers each action with an observation; the episode ends when the searcher says
// "found" or "give up", or the world's action budget is spent.
//
// The loop (RunSearchEpisode, methods/api/search_episode.h):
//   searcher.Begin(task); obs = world.Start();
//   repeat: decision = searcher.Step(obs); if found / give up: stop; obs = world.Act(decision.action)
//   searcher.End()
//
// Stateful over an episode (DESIGN.md "State over a sequence is per trial"): one searcher and one
// world per trial; instances share no state, and every random draw comes from SearchTask::seed, so
// trials on different threads or shards give identical episodes.
//
// Frames: world z up, metres; a view pose is T_world_camera (camera x right, y down, z forward).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/sequence.h"
#include "datasets/core/status.h"
#include "methods/api/stage_times.h"

namespace perceptbench {

/// One room as the searcher knows it (worlds::Room without the geometry it need not know).
struct SearchRoom {
  int id = 0;                 // unique; SearchAction::room and SearchObservation::room refer to it
  std::string name;           // e.g. "f1_office_12"
  std::string type;           // worlds::RoomTypeName, e.g. "office", "corridor"
  int floor = 0;
  double floor_z_m = 0.0;     // world z of the room's floor
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // world xy, metres
};

/// A prior: how often objects of `object_class` are in rooms of `room_type` (relative weight >= 0),
/// as the worlds' co-occurrence table states it (datasets/worlds/building_params.h).
struct SearchPrior {
  std::string room_type;
  std::string object_class;
  double weight = 0.0;
};

/// What the searcher knows before the episode: rooms, which rooms connect (doors, stairs), optional priors.
struct SearchKnowledge {
  std::vector<SearchRoom> rooms;
  std::vector<std::pair<int, int>> connections;  // room ids, undirected
  std::vector<SearchPrior> priors;               // may be empty
};

/// What Begin gets.
struct SearchTask {
  SearchKnowledge knowledge;
  std::string target_class;  // the object class to find, e.g. "mug"
  uint64_t seed = 0;         // StreamSeed(experiment seed, trial id, "searcher")
};

/// One thing the world's detector reports in a view: what it takes for an object of `label`.
struct ObjectSighting {
  std::string label;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world, metres
  double score = 1.0;                                  // detector confidence, higher is better
};

/// What the world answers: where the agent is and what it sees.
struct SearchObservation {
  int room = -1;                          // SearchRoom::id the agent is in, -1 when unknown
  Pose T_world_camera = Pose::Identity(); // the camera's pose after the action
  /// The camera's frame at that pose; empty images for a world that does not render (a room-level world).
  SequenceFrame frame;
  /// The world's detector output for this view (a recognizer on `frame`, or the visible ground-truth
  /// objects for an oracle detector: the family states which).
  std::vector<ObjectSighting> sightings;
  double travelled_m = 0.0;  // path length of the action that led here, metres
  Status status;             // not ok when the action was impossible (unknown room, unreachable pose)
};

/// What the searcher asks for next.
struct SearchAction {
  enum class Kind {
    kGoToRoom,  // move to `room` (the world plans the path) and look from its entry pose
    kView,      // move to and take a view at `T_world_camera`
    kFound,     // claim the target at `position`; ends the episode
    kGiveUp,    // no more actions; ends the episode
  };
  Kind kind = Kind::kGiveUp;
  int room = -1;
  Pose T_world_camera = Pose::Identity();
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world, metres (kFound)
};
/// Stable names: "go_to_room", "view", "found", "give_up".
inline std::vector<std::pair<SearchAction::Kind, const char*>> EnumNames(SearchAction::Kind) {
  return {{SearchAction::Kind::kGoToRoom, "go_to_room"},
          {SearchAction::Kind::kView, "view"},
          {SearchAction::Kind::kFound, "found"},
          {SearchAction::Kind::kGiveUp, "give_up"}};
}

/// What Step returns.
struct SearchDecision {
  SearchAction action;
  Status status;  // not ok on bad input (the episode then ends)
  StageTimes times;
};

/// What End returns.
struct SearchSummary {
  Status status;
  StageTimes times;  // summed over the steps
};

/// An active searcher. Made by its registered factory from JSON params (method_registry.h). Not
/// thread-safe: one trial's thread calls it. Call order: Begin, Step* (one per observation), End.
class ActiveSearcher {
 public:
  virtual ~ActiveSearcher() = default;
  /// The registered, stable snake_case name (e.g. "fixed_order_search").
  virtual std::string Name() const = 0;
  /// The resolved params; Create(Name(), ParamsJson()) gives an identical method.
  virtual nlohmann::json ParamsJson() const = 0;
  /// Resets all state and takes the task. Errors: no rooms, duplicate room ids, a connection to an
  /// unknown room, an empty target class.
  virtual Status Begin(const SearchTask& task) = 0;
  /// The next action after `observation` (the world's answer to the previous action, or its start).
  /// Never throws or crashes on bad input: an observation naming an unknown room or a call before
  /// Begin gives a non-ok status.
  virtual SearchDecision Step(const SearchObservation& observation) = 0;
  virtual SearchSummary End() = 0;
};

/// The checks every searcher's Begin starts with (ActiveSearcher::Begin's contract): at least one
/// room, unique room ids, connections between known room ids, a non-empty target class. Errors
/// (kInvalidInput) start with "<method>: " and name the offending id.
Status CheckSearchTask(const std::string& method, const SearchTask& task);

/// The world of an episode: answers actions with observations. Owns the ground truth (where the
/// objects are) and the budget; one instance per trial.
class SearchWorld {
 public:
  virtual ~SearchWorld() = default;
  /// The observation at the start pose (resets the world's state).
  virtual SearchObservation Start() = 0;
  /// Carries out a kGoToRoom or kView action (kFound and kGiveUp never reach the world).
  virtual SearchObservation Act(const SearchAction& action) = 0;
};

}  // namespace perceptbench
