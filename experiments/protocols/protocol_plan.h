// A planned experiment made of protocol variants (protocol.h): one child plan per (sweep value,
// fold), trial ids prefixed with the variant ("sigma_mm=1.5/fold=2/model=mug_03/view=007").
// Aggregation: folds pool their rows (one confusion matrix over all held-out folds, as k-fold
// cross-validation is usually reported) and add a per-fold table; sweeps suffix every metric with
// "@<name>=<value>", keep each value's tables and figures, and draw one metric-vs-value line chart per
// metric group (with the paper's points dashed where paper.published names such metrics).
#pragma once

#include <memory>

#include "experiments/protocols/protocol.h"
#include "experiments/runner/task_family.h"

namespace perceptbench::experiments {

/// Plans every variant of `spec` with `factory` (the family's planner) and checks each variant's
/// keys; the original document is then fully accepted. Errors name the variant.
Result<std::unique_ptr<PlannedExperiment>> PlanWithProtocol(const ExperimentSpec& spec, const ProtocolSpec& protocol,
                                                            const FamilyFactory& factory, const FamilyContext& context);

}  // namespace perceptbench::experiments
