// The columns every classification row holds (truth, predicted, correct, points, the classify time and
// the method's stage times), declared once into a family's kit::RowSchema next to its own columns, and
// the one way to record a TimedClassification into them.
//
//   struct Rows {
//     kit::RowSchema schema;
//     kit::ClassifiedFields common{&schema, {"true class of the segment"}};
//     kit::LabelField fold = schema.Label("fold", "test fold of the segment");
//   };
//   kit::RecordOutcome(Rows().common, ClassifyTimed(method, sample), truth, &row);
#pragma once

#include <optional>
#include <string>

#include "experiments/families/kit/row_schema.h"
#include "experiments/families/kit/trained_classifiers.h"
#include "reports/result_model.h"

namespace perceptbench::experiments::kit {

/// What a family's common classification columns mean (the descriptions; the names are fixed) and
/// how a failed classification is recorded.
struct ClassifiedFieldsOptions {
  std::string truth = "the true label";                      // description of "truth"
  std::string predicted = "top-ranked label";                // description of "predicted"
  std::string points = "points of the classified cloud";     // description of "points"
  // Declares "classify" (the wall time of Classify(), ms); false where a row holds several
  // classifications, each with a timing column of its own.
  bool classify = true;
  // A failed row's "predicted" is "" (written as "" in results.csv); false leaves it absent.
  bool empty_predicted_on_failure = false;
};

/// The common classification columns of a family's rows.
struct ClassifiedFields {
  ClassifiedFields(RowSchema* schema, const ClassifiedFieldsOptions& options);
  LabelField truth;      // the true label (class or object id)
  LabelField predicted;  // the method's top-ranked label
  ValueField correct;    // 1 when predicted == truth, else 0
  ValueField points;     // points of the classified cloud (written by the family)
  std::optional<TimingField> classify;  // wall time of Classify(), ms (options.classify)
  KeyedField<TimingField> stage;        // "stage.<name>": the method's own stage times, ms
  bool empty_predicted_on_failure;      // options.empty_predicted_on_failure
};

/// Writes the method's stage times of `c` into `row`.
void RecordStages(const ClassifiedFields& f, const TimedClassification& c, reports::ResultRow* row);

/// Writes the outcome of `c` for a sample of class `truth`: its classify time (where declared) and
/// stage times, then `predicted` and `correct` when it succeeded, else marks the row failed with the
/// method's message (and `predicted` "" where the options say so). Returns c.ok().
bool RecordOutcome(const ClassifiedFields& f, const TimedClassification& c, const std::string& truth,
                   reports::ResultRow* row);

}  // namespace perceptbench::experiments::kit
