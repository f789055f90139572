// p09 Sec. III-B, deterministic case: the observation-planning DMDP over reachable states only.
// State = (location, identified set): location 0 = start, 1 + v = viewpoint v; the set is a bit mask
// of objects. Actions from (loc, S): "go to viewpoint v of an object i not in S and observe"
// (C = -(travel + t_rec), R = 1, next state (1 + v, S + {i})) and "stop" (C = -travel(loc -> start),
// R = 0, next state final). The final, absorbing state has no actions and index num_states.
#pragma once

#include <cstdint>
#include <vector>

#include "datasets/core/status.h"
#include "methods/api/search_planner.h"

namespace perceptbench::p09 {

struct DmdpAction {
  int from = 0;        // state index
  int to = 0;          // state index; Dmdp::final_state() for stop
  int viewpoint = -1;  // observed viewpoint, -1 for stop
  double cost = 0.0;   // C(s, a) <= 0, negative seconds
  double reward = 0.0; // R(s, a): 1 for an observation, 0 for stop
};

struct Dmdp {
  int num_states = 0;               // non-final states; state 0 = (start, {})
  std::vector<int> location;        // per state: 0 = start, 1 + v = viewpoint v
  std::vector<uint32_t> identified; // per state: bit i = object i identified
  std::vector<DmdpAction> actions;  // grouped by `from`, states in topological (BFS) order
  std::vector<int> first_action;    // actions of state s: [first_action[s], first_action[s + 1])
  int final_state() const { return num_states; }
  int num_actions() const { return static_cast<int>(actions.size()); }
};

/// Largest object count BuildDmdp accepts (2^n identified sets).
inline constexpr int kMaxDmdpObjects = 16;

/// Builds the reachable DMDP of `problem` (sizes as p09's note: 6 objects, 1 viewpoint each: 193 states,
/// 679 actions). Actions over an infinite travel time are left out. Errors: an invalid problem, or
/// more than kMaxDmdpObjects objects.
Result<Dmdp> BuildDmdp(const SearchProblem& problem);

/// Objects in an identified-set mask.
inline int CountObjects(uint32_t mask) { return __builtin_popcount(mask); }

}  // namespace perceptbench::p09
