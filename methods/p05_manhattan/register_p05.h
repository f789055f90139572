// The Manhattan-frame estimators (family "manhattan", methods/api/manhattan_estimator.h), registered
// explicitly by stable name.
#pragma once

#include "methods/api/manhattan_estimator.h"

namespace perceptbench::p05 {

/// Adds every built-in ManhattanEstimator to `registry` (once per registry).
void RegisterManhattanEstimators(ManhattanRegistry& registry);

/// A registry named "manhattan" with every built-in estimator.
const ManhattanRegistry& BuiltinManhattanRegistry();

}  // namespace perceptbench::p05
