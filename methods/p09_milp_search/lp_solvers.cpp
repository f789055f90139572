#include "methods/p09_milp_search/lp_solvers.h"

#include <coin/Cbc_C_Interface.h>
#include <glpk.h>

#include <cfloat>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace perceptbench::p09 {
namespace {

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// CBC 2.10's Cbc_solve runs CbcMain1, which keeps its command parser state in globals: one CBC
// solve at a time per process.
std::mutex& CbcMutex() {
  static std::mutex mutex;
  return mutex;
}

double CoinBound(double v) { return std::isinf(v) ? (v > 0 ? DBL_MAX : -DBL_MAX) : v; }

Result<SolveResult> SolveWithCbc(const LinearModel& model, const SolveOptions& options) {
  const int n = model.num_columns();
  std::vector<std::vector<std::pair<int, double>>> by_column(static_cast<size_t>(n));
  for (int r = 0; r < model.num_rows(); ++r) {
    const LinearRow& row = model.rows[r];
    for (size_t i = 0; i < row.columns.size(); ++i) by_column[row.columns[i]].push_back({r, row.values[i]});
  }
  std::vector<CoinBigIndex> start{0};
  std::vector<int> index;
  std::vector<double> value, lower, upper, row_lower, row_upper;
  for (int c = 0; c < n; ++c) {
    for (const auto& [r, v] : by_column[c]) {
      index.push_back(r);
      value.push_back(v);
    }
    start.push_back(static_cast<CoinBigIndex>(index.size()));
    lower.push_back(CoinBound(model.column_lower[c]));
    upper.push_back(CoinBound(model.column_upper[c]));
  }
  for (const LinearRow& row : model.rows) {
    row_lower.push_back(CoinBound(row.lower));
    row_upper.push_back(CoinBound(row.upper));
  }
  std::lock_guard<std::mutex> lock(CbcMutex());
  std::unique_ptr<Cbc_Model, void (*)(Cbc_Model*)> cbc(Cbc_newModel(), &Cbc_deleteModel);
  Cbc_Model* m = cbc.get();
  Cbc_loadProblem(m, n, model.num_rows(), start.data(), index.data(), value.data(), lower.data(), upper.data(),
                  model.objective.data(), row_lower.data(), row_upper.data());
  for (int c = 0; c < n; ++c) {
    if (model.integer[c]) Cbc_setInteger(m, c);
  }
  Cbc_setObjSense(m, model.maximize ? -1.0 : 1.0);
  Cbc_setLogLevel(m, 0);
  Cbc_setParameter(m, "log", "0");
  Cbc_setParameter(m, "threads", "1");
  Cbc_setMaximumSeconds(m, options.time_limit_s);
  const auto t0 = std::chrono::steady_clock::now();
  Cbc_solve(m);
  SolveResult result;
  result.seconds = Seconds(t0);
  result.nodes = Cbc_getNodeCount(m);
  if (Cbc_isProvenInfeasible(m)) {
    result.status = "infeasible";
    return result;
  }
  if (Cbc_isAbandoned(m)) return InternalError("cbc: search abandoned (numerical difficulties)");
  const double* best = Cbc_bestSolution(m);
  result.has_solution = best != nullptr;
  if (result.has_solution) {
    result.x.assign(best, best + n);
    result.objective = 0.0;
    for (int c = 0; c < n; ++c) result.objective += model.objective[c] * result.x[c];
  }
  result.best_bound = Cbc_getBestPossibleObjValue(m);
  if (Cbc_isProvenOptimal(m) && result.has_solution) {
    result.status = "optimal";
    result.best_bound = result.objective;
  } else if (Cbc_isSecondsLimitReached(m)) {
    result.status = "time_limit";
  } else {
    return InternalError("cbc: no optimum and no time limit (status " + std::to_string(Cbc_status(m)) +
                         ", secondary " + std::to_string(Cbc_secondaryStatus(m)) + ")");
  }
  return result;
}

using GlpkProb = std::unique_ptr<glp_prob, void (*)(glp_prob*)>;

GlpkProb ToGlpk(const LinearModel& model) {
  GlpkProb p(glp_create_prob(), &glp_delete_prob);
  glp_set_obj_dir(p.get(), model.maximize ? GLP_MAX : GLP_MIN);
  auto bounds_type = [](double lo, double hi) {
    if (std::isinf(lo) && std::isinf(hi)) return GLP_FR;
    if (std::isinf(hi)) return GLP_LO;
    if (std::isinf(lo)) return GLP_UP;
    return lo == hi ? GLP_FX : GLP_DB;
  };
  auto finite = [](double v) { return std::isinf(v) ? 0.0 : v; };
  if (model.num_rows() > 0) glp_add_rows(p.get(), model.num_rows());
  if (model.num_columns() > 0) glp_add_cols(p.get(), model.num_columns());
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  for (int r = 0; r < model.num_rows(); ++r) {
    const LinearRow& row = model.rows[r];
    glp_set_row_name(p.get(), r + 1, row.name.c_str());
    glp_set_row_bnds(p.get(), r + 1, bounds_type(row.lower, row.upper), finite(row.lower), finite(row.upper));
    for (size_t i = 0; i < row.columns.size(); ++i) {
      ia.push_back(r + 1);
      ja.push_back(row.columns[i] + 1);
      ar.push_back(row.values[i]);
    }
  }
  for (int c = 0; c < model.num_columns(); ++c) {
    glp_set_col_name(p.get(), c + 1, model.column_names[c].c_str());
    const double lo = model.column_lower[c], hi = model.column_upper[c];
    glp_set_col_bnds(p.get(), c + 1, bounds_type(lo, hi), finite(lo), finite(hi));
    glp_set_obj_coef(p.get(), c + 1, model.objective[c]);
    if (model.integer[c]) glp_set_col_kind(p.get(), c + 1, (lo == 0.0 && hi == 1.0) ? GLP_BV : GLP_IV);
  }
  glp_load_matrix(p.get(), static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  return p;
}

int GlpkTimeLimitMs(double seconds) {
  const double ms = std::ceil(seconds * 1000.0);
  return ms > 2e9 ? 2000000000 : static_cast<int>(ms);
}

struct GlpkTreeInfo {
  long long nodes = 0;
  double bound = 0.0;
  bool has_bound = false;
};

void GlpkCallback(glp_tree* tree, void* info) {
  auto* data = static_cast<GlpkTreeInfo*>(info);
  int active = 0, current = 0, total = 0;
  glp_ios_tree_size(tree, &active, &current, &total);
  data->nodes = total;
  const int best = glp_ios_best_node(tree);
  if (best != 0) {
    data->bound = glp_ios_node_bound(tree, best);
    data->has_bound = true;
  }
}

Result<SolveResult> SolveGlpkLp(glp_prob* p, const SolveOptions& options) {
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.presolve = GLP_ON;
  parm.tm_lim = GlpkTimeLimitMs(options.time_limit_s);
  const auto t0 = std::chrono::steady_clock::now();
  const int ret = glp_simplex(p, &parm);
  SolveResult result;
  result.seconds = Seconds(t0);
  if (ret == GLP_ENOPFS || glp_get_status(p) == GLP_NOFEAS) {
    result.status = "infeasible";
    return result;
  }
  if (ret == GLP_ETMLIM) {
    result.status = "time_limit";
    return result;
  }
  if (ret != 0 || glp_get_status(p) != GLP_OPT) return InternalError("glpk simplex: failed (code " + std::to_string(ret) + ")");
  result.status = "optimal";
  result.has_solution = true;
  result.objective = result.best_bound = glp_get_obj_val(p);
  const int n = glp_get_num_cols(p);
  for (int c = 1; c <= n; ++c) result.x.push_back(glp_get_col_prim(p, c));
  return result;
}

Result<SolveResult> SolveGlpkMip(glp_prob* p, const SolveOptions& options) {
  GlpkTreeInfo info;
  glp_iocp parm;
  glp_init_iocp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.presolve = GLP_ON;
  parm.tm_lim = GlpkTimeLimitMs(options.time_limit_s);
  parm.cb_func = &GlpkCallback;
  parm.cb_info = &info;
  const auto t0 = std::chrono::steady_clock::now();
  const int ret = glp_intopt(p, &parm);
  SolveResult result;
  result.seconds = Seconds(t0);
  result.nodes = info.nodes;
  const int mip = glp_mip_status(p);
  if (ret == GLP_ENOPFS || ret == GLP_ENODFS || mip == GLP_NOFEAS) {
    result.status = "infeasible";
    return result;
  }
  if (ret != 0 && ret != GLP_ETMLIM) return InternalError("glpk intopt: failed (code " + std::to_string(ret) + ")");
  result.has_solution = (mip == GLP_OPT || mip == GLP_FEAS);
  if (result.has_solution) {
    result.objective = glp_mip_obj_val(p);
    const int n = glp_get_num_cols(p);
    for (int c = 1; c <= n; ++c) result.x.push_back(glp_mip_col_val(p, c));
  }
  if (ret == 0 && mip == GLP_OPT) {
    result.status = "optimal";
    result.best_bound = result.objective;
  } else {
    result.status = "time_limit";
    result.best_bound = info.has_bound ? info.bound : result.objective;
  }
  return result;
}

}  // namespace

Result<SolveResult> SolveModel(const LinearModel& model, MilpSolver solver, const SolveOptions& options) {
  if (!(options.time_limit_s > 0)) return InvalidInput("time_limit_s: must be > 0");
  if (solver == MilpSolver::kCbc && !options.relax) return SolveWithCbc(model, options);
  glp_term_out(GLP_OFF);
  GlpkProb p = ToGlpk(model);
  return options.relax ? SolveGlpkLp(p.get(), options) : SolveGlpkMip(p.get(), options);
}

Status WriteCplexLp(const LinearModel& model, const std::string& path) {
  glp_term_out(GLP_OFF);
  GlpkProb p = ToGlpk(model);
  if (glp_write_lp(p.get(), nullptr, path.c_str()) != 0) return IoError(path + ": cannot write the CPLEX-LP file");
  return Status::Ok();
}

Result<SolveResult> SolveCplexLpWithGlpk(const std::string& path, const SolveOptions& options) {
  glp_term_out(GLP_OFF);
  GlpkProb p(glp_create_prob(), &glp_delete_prob);
  if (glp_read_lp(p.get(), nullptr, path.c_str()) != 0) return IoError(path + ": cannot read the CPLEX-LP file");
  return options.relax ? SolveGlpkLp(p.get(), options) : SolveGlpkMip(p.get(), options);
}

std::string SolverVersion(MilpSolver solver) {
  if (solver == MilpSolver::kCbc) return std::string("cbc ") + Cbc_getVersion();
  return std::string("glpk ") + glp_version();
}

}  // namespace perceptbench::p09
