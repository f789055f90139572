#include "methods/p09_milp_search/iterative.h"

#include <utility>

namespace perceptbench::p09 {
namespace {

// Solves r_min, records the call; *fits says whether the plan is within t_max.
Status Try(int r_min, double t_max_s, const ConstrainedSolve& solve, IterativeResult* out, bool* fits) {
  Result<ConstrainedPlan> plan = solve(r_min);
  if (!plan.ok()) return plan.status();
  out->r_min_tried.push_back(r_min);
  out->nodes += plan->nodes;
  if (plan->status == "time_limit") out->any_time_limit = true;
  *fits = plan->has_plan && FitsTimeLimit(plan->time_s, t_max_s);
  if (*fits) {
    out->route = plan->route;
    out->time_s = plan->time_s;
    out->r_min = r_min;
  }
  return Status::Ok();
}

Status Linear(int from, int to, double t_max_s, const ConstrainedSolve& solve, IterativeResult* out) {
  for (int r = from; r <= to; ++r) {
    bool fits = false;
    PB_RETURN_IF_ERROR(Try(r, t_max_s, solve, out, &fits));
    if (!fits) break;
  }
  return Status::Ok();
}

}  // namespace

Result<IterativeResult> RunAlgorithm1(int num_objects, double t_max_s, RminSchedule schedule,
                                      const ConstrainedSolve& solve) {
  IterativeResult out;
  switch (schedule) {
    case RminSchedule::kLinear:
      PB_RETURN_IF_ERROR(Linear(1, num_objects, t_max_s, solve, &out));
      break;
    case RminSchedule::kTopFirst: {
      bool fits = false;
      PB_RETURN_IF_ERROR(Try(num_objects, t_max_s, solve, &out, &fits));
      if (!fits) PB_RETURN_IF_ERROR(Linear(1, num_objects - 1, t_max_s, solve, &out));
      break;
    }
    case RminSchedule::kBinary: {
      int lo = 0, hi = num_objects + 1;  // lo fits (stop plan), hi does not (R_min > n)
      while (hi - lo > 1) {
        const int mid = (lo + hi) / 2;
        bool fits = false;
        PB_RETURN_IF_ERROR(Try(mid, t_max_s, solve, &out, &fits));
        (fits ? lo : hi) = mid;
      }
      break;
    }
  }
  return out;
}

}  // namespace perceptbench::p09
