// Random planning problems for the p09 tests: objects and viewpoints in a 20 m square, Euclidean
// travel at 0.5 m/s, t_rec = 5 s (independent of datasets/search_worlds, so the planners are checked
// on geometry the world generator does not make).
#pragma once

#include <cstdint>

#include "methods/api/search_planner.h"

namespace perceptbench::testing {

SearchProblem RandomSearchProblem(uint64_t seed, int num_objects, int viewpoints_per_object);

}  // namespace perceptbench::testing
