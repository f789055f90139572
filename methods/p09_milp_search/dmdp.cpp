#include "methods/p09_milp_search/dmdp.h"

#include <cmath>
#include <string>
#include <vector>

namespace perceptbench::p09 {

Result<Dmdp> BuildDmdp(const SearchProblem& problem) {
  PB_RETURN_IF_ERROR(ValidateSearchProblem(problem));
  if (problem.num_objects > kMaxDmdpObjects) {
    return InvalidInput("num_objects: at most " + std::to_string(kMaxDmdpObjects) + " for the DMDP (got " +
                        std::to_string(problem.num_objects) + ")");
  }
  const int num_locations = problem.num_locations();
  const size_t num_masks = size_t{1} << problem.num_objects;
  std::vector<int> index(num_masks * num_locations, -1);  // (mask, location) -> state
  Dmdp dmdp;
  auto state_of = [&](int location, uint32_t mask) {
    int& slot = index[mask * num_locations + location];
    if (slot < 0) {
      slot = dmdp.num_states++;
      dmdp.location.push_back(location);
      dmdp.identified.push_back(mask);
    }
    return slot;
  };
  state_of(0, 0);
  // BFS: every observation adds one object, so BFS order is a topological order of the DAG.
  std::vector<DmdpAction> pending_stop;
  for (int s = 0; s < dmdp.num_states; ++s) {
    dmdp.first_action.push_back(dmdp.num_actions());
    const int at = dmdp.location[s];
    const uint32_t mask = dmdp.identified[s];
    for (int v = 0; v < problem.num_viewpoints(); ++v) {
      const int object = problem.viewpoint_object[v];
      if (mask & (1u << object)) continue;
      const double travel = problem.Travel(at, 1 + v);
      if (!std::isfinite(travel)) continue;
      const int to = state_of(1 + v, mask | (1u << object));
      dmdp.actions.push_back({s, to, v, -(travel + problem.recognition_s), 1.0});
    }
    const double back = problem.Travel(at, 0);
    if (std::isfinite(back)) dmdp.actions.push_back({s, -1, -1, -back, 0.0});
  }
  dmdp.first_action.push_back(dmdp.num_actions());
  for (DmdpAction& a : dmdp.actions) {
    if (a.viewpoint < 0) a.to = dmdp.final_state();
  }
  return dmdp;
}

}  // namespace perceptbench::p09
