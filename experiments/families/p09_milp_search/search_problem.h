// The planning instance of a seeded search world (datasets/search_worlds) as a SearchProblem
// (methods/api/search_planner.h): the adaptor between the world and the planners, used by the
// p09_milp_search family and its benchmark. Header-only (no link dependency beyond the two types).
#pragma once

#include "datasets/search_worlds/search_world.h"
#include "methods/api/search_planner.h"

namespace perceptbench::experiments::p09 {

/// The world's objects, viewpoint groups, travel-time matrix and recognition time; the budget
/// (r_min, t_max_s) keeps its defaults (r_min = 1, no mission time) for the caller to set.
inline SearchProblem ProblemOfWorld(const search_worlds::SearchWorld& world) {
  SearchProblem problem;
  problem.num_objects = static_cast<int>(world.objects.size());
  problem.viewpoint_object = world.viewpoint_object;
  problem.travel_s = world.travel_s;
  problem.recognition_s = world.recognition_s;
  return problem;
}

}  // namespace perceptbench::experiments::p09
