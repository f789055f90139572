#include "methods/api/search_planner.h"

#include <cmath>
#include <string>
#include <vector>

namespace perceptbench {

Status ValidateSearchProblem(const SearchProblem& problem) {
  if (problem.num_objects < 1) return InvalidInput("num_objects: must be >= 1 (got " + std::to_string(problem.num_objects) + ")");
  const int l = problem.num_locations();
  if (problem.travel_s.size() != static_cast<size_t>(l) * l) {
    return InvalidInput("travel_s: expected " + std::to_string(l * l) + " entries ((1 + viewpoints)^2), got " +
                        std::to_string(problem.travel_s.size()));
  }
  std::vector<int> per_object(static_cast<size_t>(problem.num_objects), 0);
  for (int v = 0; v < problem.num_viewpoints(); ++v) {
    const int o = problem.viewpoint_object[static_cast<size_t>(v)];
    if (o < 0 || o >= problem.num_objects) {
      return InvalidInput("viewpoint_object[" + std::to_string(v) + "]: object " + std::to_string(o) + " out of range");
    }
    ++per_object[static_cast<size_t>(o)];
  }
  for (int o = 0; o < problem.num_objects; ++o) {
    if (per_object[static_cast<size_t>(o)] == 0) {
      return InvalidInput("viewpoint_object: object " + std::to_string(o) + " has no viewpoint");
    }
  }
  for (double t : problem.travel_s) {
    if (std::isnan(t) || t < 0) return InvalidInput("travel_s: times must be >= 0 (NaN or negative entry)");
  }
  if (!std::isfinite(problem.recognition_s) || problem.recognition_s < 0) {
    return InvalidInput("recognition_s: must be finite and >= 0");
  }
  if (problem.r_min < 1) return InvalidInput("r_min: must be >= 1 (got " + std::to_string(problem.r_min) + ")");
  if (std::isnan(problem.t_max_s) || problem.t_max_s < 0) return InvalidInput("t_max_s: must be >= 0");
  return Status::Ok();
}

double RouteTime(const SearchProblem& problem, const std::vector<int>& route) {
  double t = 0.0;
  int at = 0;
  for (int v : route) {
    t += problem.Travel(at, 1 + v) + problem.recognition_s;
    at = 1 + v;
  }
  return t + problem.Travel(at, 0);
}

}  // namespace perceptbench
