#include "methods/p09_milp_search/formulations.h"

#include <cmath>
#include <string>
#include <vector>

namespace perceptbench::p09 {
namespace {

constexpr double kIntegralTol = 1e-6;  // |x - round(x)| below this counts as integral
constexpr double kPositiveTol = 1e-7;  // x above this counts as used (Eq. 3)

// x columns (one per action) + the flow balance rows + the reward row (Eq. 4).
LinearModel FlowModel(const Dmdp& dmdp, int r_min, bool binary) {
  LinearModel model;
  model.maximize = true;
  for (int k = 0; k < dmdp.num_actions(); ++k) {
    const DmdpAction& a = dmdp.actions[k];
    model.AddColumn("x" + std::to_string(a.from) + "_" + std::to_string(k), a.cost, 0.0,
                    binary ? 1.0 : kLpInfinity, binary);
  }
  model.rows.resize(static_cast<size_t>(dmdp.num_states));
  for (int s = 0; s < dmdp.num_states; ++s) {
    LinearRow& row = model.rows[s];
    row.name = "balance" + std::to_string(s);
    row.lower = row.upper = (s == 0) ? 1.0 : 0.0;  // alpha_{s0} = 1
  }
  for (int k = 0; k < dmdp.num_actions(); ++k) {
    const DmdpAction& a = dmdp.actions[k];
    model.rows[a.from].columns.push_back(k);
    model.rows[a.from].values.push_back(1.0);
    if (a.to != dmdp.final_state()) {
      model.rows[a.to].columns.push_back(k);
      model.rows[a.to].values.push_back(-1.0);  // gamma = 1, p = 1
    }
  }
  LinearRow reward;
  reward.name = "reward";
  reward.lower = r_min;
  for (int k = 0; k < dmdp.num_actions(); ++k) {
    if (dmdp.actions[k].reward != 0.0) {
      reward.columns.push_back(k);
      reward.values.push_back(dmdp.actions[k].reward);
    }
  }
  model.rows.push_back(std::move(reward));
  return model;
}

}  // namespace

LinearModel BuildMilp7(const Dmdp& dmdp, int r_min) { return FlowModel(dmdp, r_min, true); }

LinearModel BuildLp2Eq4(const Dmdp& dmdp, int r_min) { return FlowModel(dmdp, r_min, false); }

LinearModel BuildMilp13(const Dmdp& dmdp, int r_min, double big_m) {
  LinearModel model = FlowModel(dmdp, r_min, false);
  const int n = dmdp.num_actions();
  for (int k = 0; k < n; ++k) {
    model.AddColumn("d" + std::to_string(dmdp.actions[k].from) + "_" + std::to_string(k), 0.0, 0.0, 1.0, true);
  }
  for (int s = 0; s < dmdp.num_states; ++s) {
    LinearRow one;
    one.name = "select" + std::to_string(s);
    one.upper = 1.0;
    for (int k = dmdp.first_action[s]; k < dmdp.first_action[s + 1]; ++k) {
      one.columns.push_back(n + k);
      one.values.push_back(1.0);
    }
    model.rows.push_back(std::move(one));
  }
  for (int k = 0; k < n; ++k) {
    LinearRow link;
    link.name = "bigm" + std::to_string(k);
    link.upper = 0.0;
    link.columns = {k, n + k};
    link.values = {1.0, -big_m};
    model.rows.push_back(std::move(link));
  }
  return model;
}

FollowedPath FollowPath(const Dmdp& dmdp, const std::vector<double>& x, double min_x) {
  FollowedPath path;
  bool integral = true;
  for (int k = 0; k < dmdp.num_actions(); ++k) {
    if (std::abs(x[k] - std::round(x[k])) > kIntegralTol) integral = false;
  }
  std::vector<bool> on_path(static_cast<size_t>(dmdp.num_actions()), false);
  int s = 0;
  while (s != dmdp.final_state()) {
    int best = -1;
    for (int k = dmdp.first_action[s]; k < dmdp.first_action[s + 1]; ++k) {
      if (best < 0 || x[k] > x[best]) best = k;
    }
    if (best < 0 || x[best] <= min_x) break;
    path.actions.push_back(best);
    on_path[best] = true;
    if (dmdp.actions[best].viewpoint >= 0) path.route.push_back(dmdp.actions[best].viewpoint);
    s = dmdp.actions[best].to;
  }
  path.reaches_final = (s == dmdp.final_state());
  bool others_zero = true;
  for (int k = 0; k < dmdp.num_actions(); ++k) {
    if (!on_path[k] && std::abs(x[k]) > kIntegralTol) others_zero = false;
  }
  path.single_path = integral && path.reaches_final && others_zero;
  return path;
}

int CountStochasticStates(const Dmdp& dmdp, const std::vector<double>& x) {
  int count = 0;
  for (int s = 0; s < dmdp.num_states; ++s) {
    int used = 0;
    for (int k = dmdp.first_action[s]; k < dmdp.first_action[s + 1]; ++k) used += x[k] > kPositiveTol ? 1 : 0;
    count += used >= 2 ? 1 : 0;
  }
  return count;
}

}  // namespace perceptbench::p09
