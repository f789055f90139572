// The `protocol:` block of an experiment file, for the two protocol parts every family gets for
// free (DESIGN.md data flow: "experiments/protocols: train/test splits, leave-one-out, folds, sweeps"):
//
//   protocol:
//     sweep:                      # one experiment file -> one variant per value
//       key: noise.sigma_mm       # dotted path of an existing key of this file ("methods[0].params.k")
//       values: [0.5, 1.0, 2.0]   # scalars; numbers draw a metric-vs-parameter line chart
//       name: sigma_mm            # optional: short name in trial ids and metric names (default: last part of key)
//       label: "Gaussian depth noise sigma (mm)"   # optional: the chart's x axis
//       metrics: [accuracy]       # optional: metric groups (name before the first '/') in the sweep's
//                                 # table and charts (default: every metric)
//     folds: 4                    # k-fold cross-validation: variant i gets protocol.fold = i
//
// Sweeps work with every family: the swept key is overwritten in each variant's document, which the
// family then reads as usual. Folds need the family's cooperation: a family that supports them reads
// `protocol.folds` (K) and `protocol.fold` (i, 0-based) and trains on every fold but i; a family that
// does not read them rejects the file ("does not support protocol.folds").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "experiments/spec/experiment_spec.h"

namespace perceptbench::experiments {

struct SweepSpec {
  std::string key;                  // dotted key path in the experiment file
  std::string name;                 // short name in trial ids / metric names
  std::string label;                // x-axis label of the curves
  std::vector<std::string> values;  // scalar texts as written in the file
  bool numeric = false;             // every value parses as a number
  std::vector<double> numbers;      // the values as numbers when numeric
  std::vector<std::string> metrics;  // metric groups shown in the sweep's table and charts; empty = all
};

struct ProtocolSpec {
  std::optional<SweepSpec> sweep;
  int folds = 0;  // 0 = no cross-validation
};

/// One concrete experiment the protocol expands into.
struct ProtocolVariant {
  std::string id_prefix;     // "sigma_mm=1.5/fold=2/": prepended to the family's trial ids
  int sweep_index = -1;      // index into SweepSpec::values, -1 without sweep
  int fold = -1;             // -1 without folds
  ExperimentSpec spec;       // the document with the swept key set and protocol.fold written
};

/// Reads `protocol.sweep` / `protocol.folds` of `spec` (marking them used); nullopt when the file has
/// neither. Errors name file:line:col and the key.
Result<std::optional<ProtocolSpec>> ReadProtocol(const ExperimentSpec& spec);

/// The variants of `spec` under `protocol`, in plan order (sweep value major, fold minor). Each
/// variant is a fresh load of the same file (same quick flag, seed and config hash) with the swept
/// key replaced and protocol.sweep removed; its own unknown keys are still to be checked.
Result<std::vector<ProtocolVariant>> ExpandProtocol(const ExperimentSpec& spec, const ProtocolSpec& protocol);

}  // namespace perceptbench::experiments
