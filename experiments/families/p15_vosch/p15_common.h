// Shared pieces of the p15 (Kanezaki, Marton, Rusu et al., "Voxelized Shape and Color Histograms for
// RGB-D", IROS 2011 workshop) task families: the methods block (descriptor x classifier entries, each
// a registered ObjectClassifier) and small formatting helpers.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "experiments/families/method_specs.h"
#include "experiments/spec/config_node.h"
#include "methods/register_builtin.h"

namespace perceptbench::experiments::p15 {

/// One entry of the `methods:` list: a registered classifier with params and its row label
/// (MethodSpec), plus the paper's layout coordinates (descriptor column, classifier row) it fills.
struct MethodEntry : MethodSpec {
  std::string descriptor;  // paper's column: GRSD2, C3-HLAC, ConVOSCH, VOSCH (or e.g. VFH for head-to-head)
  std::string classifier;  // paper's row: LSM, SVM (or e.g. NN)
};

/// Reads `methods:`: [{name, label?, descriptor?, classifier?, params?}]; each is created once so an
/// unknown name or bad param fails at planning time, at that list element.
Result<std::vector<MethodEntry>> ReadMethods(const ConfigNode& methods, const Registries& registries);

/// reports::FormatFixedC (exactly "%.*f" in the C locale), or "n/a" for NaN and infinities.
std::string Fixed(double v, int digits);

/// The labels of `methods`, in file order (the rows' method column).
std::vector<std::string> Labels(const std::vector<MethodEntry>& methods);
/// The distinct descriptors / classifiers of `methods`, in order of first appearance (the paper's
/// table columns and rows).
std::vector<std::string> Descriptors(const std::vector<MethodEntry>& methods);
std::vector<std::string> Classifiers(const std::vector<MethodEntry>& methods);

}  // namespace perceptbench::experiments::p15
