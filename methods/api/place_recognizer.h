// Task family "place_recognition" (p11; the thumbnail baseline): database frames with ids, then a
// query frame -> the database ids ranked by how likely the query shows the same place.
//
// Stateful over a sequence (DESIGN.md "State over a sequence is per trial"): one instance per trial.
// Begin empties the database; AddDatabase and Query are the steps, in any interleaving (a route run
// online queries each frame against the frames before it, then adds it). There is no End: every
// Query result is complete on its own. Instances share no state (no statics, no caches across
// instances), so trials on different threads or shards give identical results.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "datasets/core/sequence.h"
#include "datasets/core/status.h"
#include "methods/api/stage_times.h"

namespace perceptbench {

/// One ranked database entry.
struct PlaceMatch {
  std::string id;      // as given to AddDatabase
  double score = 0.0;  // higher is better; comparable within one method and one query only
};

/// What Query returns. On failure `status` is not ok and `ranking` is empty.
struct PlaceQueryResult {
  /// Best first, ties by id ascending (deterministic). Every database entry unless the method
  /// documents a cut (then the best ones).
  std::vector<PlaceMatch> ranking;
  Status status;
  StageTimes times;  // e.g. "descriptor", "search"

  std::string TopId() const { return ranking.empty() ? std::string() : ranking.front().id; }
};

/// What Begin gets.
struct PlaceRecognitionSetup {
  /// Seed of the method's random draws, if it has any: StreamSeed(experiment seed, trial id, "place_method").
  uint64_t seed = 0;
};

/// A place recognizer. Made by its registered factory from JSON params (method_registry.h). Not
/// thread-safe: one trial's thread calls it.
class PlaceRecognizer {
 public:
  virtual ~PlaceRecognizer() = default;
  /// The registered, stable snake_case name (e.g. "thumbnail_nn").
  virtual std::string Name() const = 0;
  /// The resolved params; Create(Name(), ParamsJson()) gives an identical method.
  virtual nlohmann::json ParamsJson() const = 0;
  /// Empties the database and starts a trial.
  virtual Status Begin(const PlaceRecognitionSetup& setup) = 0;
  /// Adds one database frame under `id`. Errors (the database is unchanged): an empty or duplicate
  /// id, a frame without the images the method needs, a call before Begin; the message names the id.
  virtual Status AddDatabase(const SequenceFrame& frame, const std::string& id) = 0;
  /// Ranks the database for one query frame. Never throws or crashes on bad input: an empty
  /// database, a frame without the images the method needs or a call before Begin give a non-ok
  /// status. Does not change the database.
  virtual PlaceQueryResult Query(const SequenceFrame& frame) = 0;
};

}  // namespace perceptbench
