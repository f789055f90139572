#include "methods/p05_manhattan/register_p05.h"

#include "methods/p05_manhattan/msac_estimator.h"

namespace perceptbench::p05 {

void RegisterManhattanEstimators(ManhattanRegistry& registry) {
  registry.Add(ManhattanMsacEstimator::kName,
               "p05 Olufs 2011: Manhattan frame from normals by random 3-pixel hypotheses (N1 = a, N2 = projected "
               "B2 - B1), scorer ransac | msac | variant (outliers cost 10 T), T = 5 deg, 192 draws; labels X/Y/Z/None",
               &ManhattanMsacEstimator::Create);
}

const ManhattanRegistry& BuiltinManhattanRegistry() {
  static const ManhattanRegistry* registry = [] {
    auto* r = new ManhattanRegistry("manhattan");
    RegisterManhattanEstimators(*r);
    return r;
  }();
  return *registry;
}

}  // namespace perceptbench::p05
