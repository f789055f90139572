#include "experiments/families/p15_vosch/p15_rows.h"

#include <cctype>
#include <limits>

#include "experiments/families/kit/claims.h"
#include "experiments/families/kit/classification_summary.h"

namespace perceptbench::experiments::p15 {

kit::ClassifiedFieldsOptions ClassifiedOptions(bool classify) {
  kit::ClassifiedFieldsOptions options;
  options.truth = "true object id (the paper classifies object instances)";
  options.predicted = "top-ranked object id";
  options.points = "points of the classified cloud";
  options.classify = classify;
  return options;
}

EntryFields::EntryFields(kit::RowSchema* schema)
    : descriptor(schema->Label("descriptor", "the paper's descriptor column of the method entry")),
      classifier(schema->Label("classifier", "the paper's classifier row of the method entry")) {}

void EntryFields::Set(const MethodEntry& entry, reports::ResultRow* row) const {
  descriptor.Set(row, entry.descriptor);
  classifier.Set(row, entry.classifier);
}

double AccuracyCount::Pct() const {
  return n ? 100.0 * correct / n : std::numeric_limits<double>::quiet_NaN();
}

AccuracyCount CountCorrect(const kit::RowRefs& ok, const kit::RowRefs& failed, const kit::ValueField& correct) {
  AccuracyCount out;
  out.n = static_cast<int>(ok.size() + failed.size());
  for (const reports::ResultRow* r : ok) out.correct += correct.Get(*r) == 1.0;
  return out;
}

reports::Claim ClaimHigherAccuracy(const std::string& id, const std::string& statement, const std::string& higher_name,
                                   const AccuracyCount& higher, const std::string& lower_name,
                                   const AccuracyCount& lower) {
  return kit::ClaimHigherProportion(id, statement, {higher_name, higher.correct, higher.n},
                                    {lower_name, lower.correct, lower.n});
}

std::string IdPart(const std::string& s) {
  std::string out;
  for (char c : s) {
    const unsigned char u = static_cast<unsigned char>(c);
    out += std::isalnum(u) ? static_cast<char>(std::tolower(u)) : '_';
  }
  return out;
}

kit::RowRefs Concat(const kit::RowRefs& a, const kit::RowRefs& b) {
  kit::RowRefs out = a;
  out.insert(out.end(), b.begin(), b.end());
  return out;
}

Result<reports::ConfusionMatrixFigure> ConfusionOf(const std::string& id, const std::string& title,
                                                   const std::vector<std::string>& labels,
                                                   const std::vector<reports::ResultRow>& rows,
                                                   const std::string& method, const kit::ClassifiedFields& f) {
  const kit::ScoredLabels scored = kit::CollectScored(rows, method, f.truth, f.predicted);
  PB_ASSIGN_OR_RETURN(const evaluators::ConfusionMatrix matrix,
                      evaluators::MakeConfusionMatrix(labels, scored.truth, scored.predicted));
  return kit::ConfusionFigure(id, title, matrix);
}

}  // namespace perceptbench::experiments::p15
