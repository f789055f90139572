#include "experiments/families/kit/classified_fields.h"

#include "experiments/families/kit/trial_rows.h"

namespace perceptbench::experiments::kit {

ClassifiedFields::ClassifiedFields(RowSchema* schema, const ClassifiedFieldsOptions& options)
    : truth(schema->Label("truth", options.truth)),
      predicted(schema->Label("predicted", options.predicted)),
      correct(schema->Value("correct", "", "1 when predicted equals truth, else 0")),
      points(schema->Value("points", "points", options.points)),
      classify(options.classify ? std::optional<TimingField>(schema->Timing("classify", "wall time of Classify()"))
                                : std::nullopt),
      stage(schema->TimingFamily("stage.", "stage.<name>", "the method's own stage times")),
      empty_predicted_on_failure(options.empty_predicted_on_failure) {}

void RecordStages(const ClassifiedFields& f, const TimedClassification& c, reports::ResultRow* row) {
  for (const auto& stage : c.result.times.stages) f.stage.At("stage." + stage.stage).Set(row, stage.ms);
}

bool RecordOutcome(const ClassifiedFields& f, const TimedClassification& c, const std::string& truth,
                   reports::ResultRow* row) {
  if (f.classify) f.classify->Set(row, c.classify_ms);
  RecordStages(f, c, row);
  if (!c.ok()) {
    MarkFailed(row, c.result.status);
    if (f.empty_predicted_on_failure) f.predicted.Set(row, "");
    return false;
  }
  f.predicted.Set(row, c.result.TopLabel());
  f.correct.Set(row, c.Correct(truth) ? 1.0 : 0.0);
  return true;
}

}  // namespace perceptbench::experiments::kit
