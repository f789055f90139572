#include "experiments/evaluators/search_plan_metrics.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace perceptbench::evaluators {

bool SameOptimum(double time_a_s, double time_b_s) {
  return std::abs(time_a_s - time_b_s) <= 1e-6 * std::max(1.0, std::abs(time_b_s));
}

bool VisitsExactly(const std::vector<int>& viewpoint_object, const std::vector<int>& route, int r_min) {
  std::set<int> objects;
  for (int v : route) {
    if (v < 0 || v >= static_cast<int>(viewpoint_object.size())) return false;
    objects.insert(viewpoint_object[v]);
  }
  return objects.size() == route.size() && static_cast<int>(route.size()) == r_min;
}

double RootGap(double lp_relaxation, double optimum) {
  return optimum == 0.0 ? 0.0 : (lp_relaxation - optimum) / std::abs(optimum);
}

int ArgMax(const std::vector<double>& values) {
  if (values.empty()) return -1;
  return static_cast<int>(std::max_element(values.begin(), values.end()) - values.begin());
}

}  // namespace perceptbench::evaluators
