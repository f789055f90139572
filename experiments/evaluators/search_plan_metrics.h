// Metrics of search plans (p09, issue 23): pure functions.
#pragma once

#include <vector>

namespace perceptbench::evaluators {

/// Two optimal mission times agree to 1e-6 relative (issue 23: "a DP checks every MILP optimum
/// (1e-6)"), with an absolute floor of 1e-6 s.
bool SameOptimum(double time_a_s, double time_b_s);

/// The route observes exactly `r_min` distinct objects, one viewpoint each (p09 Fig. 3: "each route
/// visits exactly R_min objects").
bool VisitsExactly(const std::vector<int>& viewpoint_object, const std::vector<int>& route, int r_min);

/// Root gap of a maximisation MILP: (z_LP - z_IP) / |z_IP| with z_LP the LP relaxation's objective
/// and z_IP the optimum (both sum C x, negative seconds); 0 when z_IP = 0.
double RootGap(double lp_relaxation, double optimum);

/// Index of the largest value (first on ties); -1 for an empty vector.
int ArgMax(const std::vector<double>& values);

}  // namespace perceptbench::evaluators
