// Back-ends for LinearModel (linear_model.h), labelled CPLEX substitutes (p09 used ILOG CPLEX with
// default options): COIN-OR CBC 2.10 (C API) and GLPK 5.0 (glp_intopt / glp_simplex). Every solve is
// single-threaded and capped; a solve that hits the cap is a result (status "time_limit" with the
// incumbent, if any, and the gap), not an error. Models are written in CPLEX-LP format with GLPK's
// glp_write_lp.
#pragma once

#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "methods/p09_milp_search/linear_model.h"

namespace perceptbench::p09 {

enum class MilpSolver { kCbc, kGlpk };

struct SolveOptions {
  double time_limit_s = 120.0;  // wall-clock cap per solve, seconds (> 0)
  bool relax = false;           // true: solve the LP relaxation (integer kinds ignored; GLPK simplex)
};

struct SolveResult {
  /// "optimal", "time_limit" (cap reached; has_solution says whether an incumbent exists),
  /// "infeasible".
  std::string status;
  bool has_solution = false;
  double objective = 0.0;   // of the returned x
  double best_bound = 0.0;  // proven bound on the optimum (= objective when optimal)
  std::vector<double> x;    // column values (empty without a solution)
  long long nodes = 0;      // branch-and-bound nodes (0 for an LP)
  double seconds = 0.0;     // wall-clock of the solver call
};

/// Solves `model` with `solver`. relax = true always uses GLPK's simplex. Errors: solver failure
/// (numerical trouble, abandoned search) as InternalError naming the solver.
Result<SolveResult> SolveModel(const LinearModel& model, MilpSolver solver, const SolveOptions& options);

/// Writes `model` in CPLEX-LP format to `path` (GLPK glp_write_lp). Errors: IoError naming the path.
Status WriteCplexLp(const LinearModel& model, const std::string& path);

/// Reads a CPLEX-LP file with GLPK (glp_read_lp) and solves it with glp_intopt (or its LP
/// relaxation when options.relax). Errors: unreadable file (IoError naming the path).
Result<SolveResult> SolveCplexLpWithGlpk(const std::string& path, const SolveOptions& options);

/// "cbc 2.10.8" / "glpk 5.0": the linked library versions (for reports).
std::string SolverVersion(MilpSolver solver);

}  // namespace perceptbench::p09
