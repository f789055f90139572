#include "methods/p09_milp_search/exact_plans.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "datasets/core/check.h"
#include "methods/p09_milp_search/iterative.h"

namespace perceptbench::p09 {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void Enumerate(const SearchProblem& problem, int at, uint32_t mask, double elapsed, int r_min, double* best) {
  if (CountObjects(mask) >= r_min) *best = std::min(*best, elapsed + problem.Travel(at, 0));
  for (int v = 0; v < problem.num_viewpoints(); ++v) {
    const int object = problem.viewpoint_object[v];
    if (mask & (1u << object)) continue;
    Enumerate(problem, 1 + v, mask | (1u << object), elapsed + problem.Travel(at, 1 + v) + problem.recognition_s,
              r_min, best);
  }
}

}  // namespace

DpTable SolveDp(const Dmdp& dmdp, int num_objects) {
  DpTable t;
  t.arrival_s.assign(static_cast<size_t>(dmdp.num_states), kInf);
  t.via_action.assign(static_cast<size_t>(dmdp.num_states), -1);
  t.best_time_s.assign(static_cast<size_t>(num_objects) + 1, kInf);
  t.best_state.assign(static_cast<size_t>(num_objects) + 1, -1);
  t.arrival_s[0] = 0.0;
  for (int s = 0; s < dmdp.num_states; ++s) {  // topological order
    if (!std::isfinite(t.arrival_s[s])) continue;
    for (int k = dmdp.first_action[s]; k < dmdp.first_action[s + 1]; ++k) {
      const DmdpAction& a = dmdp.actions[k];
      const double time = t.arrival_s[s] - a.cost;
      if (a.to == dmdp.final_state()) {
        const int count = CountObjects(dmdp.identified[s]);
        if (time < t.best_time_s[count]) {
          t.best_time_s[count] = time;
          t.best_state[count] = s;
        }
      } else if (time < t.arrival_s[a.to]) {
        t.arrival_s[a.to] = time;
        t.via_action[a.to] = k;
      }
    }
  }
  // ">= k objects": the best over k' >= k.
  for (int k = num_objects - 1; k >= 0; --k) {
    if (t.best_time_s[k + 1] < t.best_time_s[k]) {
      t.best_time_s[k] = t.best_time_s[k + 1];
      t.best_state[k] = t.best_state[k + 1];
    }
  }
  return t;
}

std::vector<int> DpRoute(const Dmdp& dmdp, const DpTable& table, int r_min) {
  std::vector<int> route;
  if (r_min < 0 || r_min >= static_cast<int>(table.best_state.size())) return route;
  int s = table.best_state[r_min];
  if (s < 0) return route;
  while (table.via_action[s] >= 0) {
    const DmdpAction& a = dmdp.actions[table.via_action[s]];
    route.push_back(a.viewpoint);
    s = a.from;
  }
  std::reverse(route.begin(), route.end());
  return route;
}

int DpMaxObjectsWithin(const DpTable& table, double t_max_s) {
  int best = 0;
  for (int k = 0; k < static_cast<int>(table.best_time_s.size()); ++k) {
    if (FitsTimeLimit(table.best_time_s[k], t_max_s)) best = k;
  }
  return best;
}

std::vector<int> GreedyRoute(const SearchProblem& problem, double t_max_s) {
  std::vector<int> route;
  uint32_t mask = 0;
  int at = 0;
  double elapsed = 0.0;
  while (true) {
    int next = -1;
    for (int v = 0; v < problem.num_viewpoints(); ++v) {
      if (mask & (1u << problem.viewpoint_object[v])) continue;
      const double done = elapsed + problem.Travel(at, 1 + v) + problem.recognition_s + problem.Travel(1 + v, 0);
      if (!FitsTimeLimit(done, t_max_s)) continue;
      if (next < 0 || problem.Travel(at, 1 + v) < problem.Travel(at, 1 + next)) next = v;
    }
    if (next < 0) return route;
    elapsed += problem.Travel(at, 1 + next) + problem.recognition_s;
    mask |= 1u << problem.viewpoint_object[next];
    at = 1 + next;
    route.push_back(next);
  }
}

double ExhaustiveBestTime(const SearchProblem& problem, int r_min) {
  PB_CHECK(problem.num_objects <= 5) << "the exhaustive oracle is for n <= 5";
  double best = kInf;
  Enumerate(problem, 0, 0, 0.0, r_min, &best);
  return best;
}

}  // namespace perceptbench::p09
