// p09's mathematical programs over the DMDP (dmdp.h). Column k of every model is x_{s,a} of
// dmdp.actions[k] (the occupation measure, Sec. IV). Flow balance with gamma = 1 and alpha_{s0} = 1,
// one row per non-final state (the final state's row is left out: it has no actions, so
// "0 - inflow = 0" would make the model infeasible, p09 note Sec. 2.7).
#pragma once

#include <vector>

#include "methods/p09_milp_search/dmdp.h"
#include "methods/p09_milp_search/linear_model.h"

namespace perceptbench::p09 {

/// MILP.7: maximise sum C x s.t. flow balance, sum R x >= r_min (Eq. 4), x binary.
LinearModel BuildMilp7(const Dmdp& dmdp, int r_min);
/// LP.2 + Eq. 4: MILP.7 with x >= 0 continuous (its policy, Eq. 3, may be stochastic).
LinearModel BuildLp2Eq4(const Dmdp& dmdp, int r_min);
/// [13]'s MILP: LP.2 + Eq. 4 + Eq. 6: continuous x >= 0, binary Delta_{s,a} (columns
/// num_actions .. 2 num_actions - 1), sum_a Delta_{s,a} <= 1 per state, x_{s,a} - X Delta_{s,a} <= 0.
/// big_m = X; X = 1 suffices since gamma = 1 and every flow is <= 1 (p09 note E9.3).
LinearModel BuildMilp13(const Dmdp& dmdp, int r_min, double big_m);

/// The state path of an x vector: from s0 follow the action with the largest x while it is above
/// `min_x` (0.5 for a MILP; a small positive value reads the LP's stochastic policy by its most
/// likely action, ties to the first action). `single_path` is true when
/// x is integral (within 1e-6), the followed actions reach the final state, and no other x is non-zero
/// (Theorem 1: one simple path s0 -> final).
struct FollowedPath {
  std::vector<int> actions;  // indices into dmdp.actions, s0 first, the stop action last
  std::vector<int> route;    // observed viewpoints in order
  bool reaches_final = false;
  bool single_path = false;
};
FollowedPath FollowPath(const Dmdp& dmdp, const std::vector<double>& x, double min_x = 0.5);

/// States whose outgoing x has positive mass (> 1e-7) on two or more actions (Eq. 3's stochastic
/// policy).
int CountStochasticStates(const Dmdp& dmdp, const std::vector<double>& x);

}  // namespace perceptbench::p09
