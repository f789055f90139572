// A solver-neutral (MI)LP: columns with bounds and kinds, sparse rows with ranges, one objective.
// The p09 formulations (formulations.h) build it; cbc / glpk back-ends (lp_solvers.h) solve it.
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace perceptbench::p09 {

inline constexpr double kLpInfinity = std::numeric_limits<double>::infinity();

struct LinearRow {
  std::string name;
  std::vector<int> columns;
  std::vector<double> values;
  double lower = -kLpInfinity;  // lower == upper: an equality row
  double upper = kLpInfinity;
};

struct LinearModel {
  bool maximize = true;
  std::vector<std::string> column_names;  // CPLEX-LP-safe names (letters, digits, '_')
  std::vector<double> objective;
  std::vector<double> column_lower;
  std::vector<double> column_upper;
  std::vector<bool> integer;  // true: integer column (binary with bounds [0, 1])
  std::vector<LinearRow> rows;

  int num_columns() const { return static_cast<int>(objective.size()); }
  int num_rows() const { return static_cast<int>(rows.size()); }
  int num_integers() const {
    int n = 0;
    for (bool b : integer) n += b ? 1 : 0;
    return n;
  }
  /// Appends a column; returns its index.
  int AddColumn(std::string name, double cost, double lower, double upper, bool is_integer) {
    column_names.push_back(std::move(name));
    objective.push_back(cost);
    column_lower.push_back(lower);
    column_upper.push_back(upper);
    integer.push_back(is_integer);
    return num_columns() - 1;
  }
};

}  // namespace perceptbench::p09
