// Internals of the "p03_lidar_classification" family (p03_lidar_family.h): its params, its row schema
// and its report, shared by the params reader (p03_params.cpp), the trials (p03_lidar_family.cpp) and
// the report (p03_aggregate.cpp, p03_paper_tables.cpp).
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "experiments/families/kit/classified_fields.h"
#include "experiments/families/kit/row_schema.h"
#include "experiments/families/method_specs.h"
#include "experiments/families/p03_lidar_templates/lidar_segments.h"
#include "experiments/spec/experiment_spec.h"

namespace perceptbench {
struct Registries;
}

namespace perceptbench::experiments::p03 {

/// Sec. V-B / Table XIII text: the classes merged into one for the "merged" accuracy.
const std::set<std::string>& MergedClasses();

/// One training condition: the field segments of the other folds, or CAD templates at a gap.
struct Condition {
  std::string name;  // "field" or "cad_gap0.50" (or "cad" for a single CAD condition)
  bool cad = false;
  perceptbench::p03::DomainGap gap;
  double gap_value = -1;  // the swept scalar; -1 when not swept
};

/// One `tables:` entry: which table of the paper, laid out how, with the paper's numbers.
struct TableSpec {
  std::string kind, id, title;
  std::string method;                   // confusion
  PublishedMatrix paper;                // confusion / grid / times matrix
  PublishedMatrix paper_std;            // grid
  std::optional<double> paper_accuracy;  // confusion: paper.published "accuracy/<method>"
  std::vector<std::string> row_labels, column_labels;  // grid
  std::vector<std::vector<std::string>> cell_methods;  // grid: method label per cell ("x" = none)
  std::vector<std::string> methods;                    // times, time_ratio
  std::map<std::string, double> paper_counts;          // template_counts / class_counts
  // time_ratio (Table V vs Table XII): the two training conditions compared, the paper's minutes of
  // each (one row per method, class order) and its template counts (Sec. V-B "an average of 251",
  // Table VII: 43).
  std::string field_condition = "field", cad_condition;
  PublishedMatrix paper_cad;
  std::optional<double> paper_field_templates, paper_cad_templates;
};

/// A real outdoor cloud of the PCL test data and its true class.
struct RealCloudSpec {
  std::string name, label;
};

struct P03Params {
  perceptbench::p03::FieldParams field;
  perceptbench::p03::CadTemplateParams cad;
  int folds = 4;  // stratified k-fold cross-validation (Sec. V: four folds)
  std::vector<Condition> conditions;
  std::vector<MethodSpec> methods;
  std::vector<TableSpec> tables;
  std::vector<RealCloudSpec> real_clouds;
};

/// Reads and validates the family's keys (see p03_lidar_family.h); every method is created once so a
/// bad name or param fails before any work. Errors name file:line:col.
Status ReadP03Params(const ExperimentSpec& spec, const Registries& registries, P03Params* p);

/// Every column of the family's rows.
struct P03Rows {
  P03Rows();
  kit::RowSchema schema;
  kit::ClassifiedFields common;  // truth, predicted, correct, points, classify, stage.<name>
  kit::LabelField fold, train, segment, nearest;
  kit::ValueField distance_m, extent_x_m, extent_y_m, extent_z_m;
};

/// The family's row fields (built once).
const P03Rows& Rows();

/// What the report is built from besides the rows.
struct P03ReportInput {
  const P03Params* params;
  const std::vector<int>* folds;                  // fold of each field segment
  const std::vector<std::string>* segment_labels;  // class of each field segment
  // Templates per class of each CAD condition this process trained on (empty for merged shards).
  std::map<std::string, std::map<std::string, int>> template_counts;
};

/// Metrics, confusion matrices, the paper's tables, the summary, the gap sweep and the real clouds.
/// Every metric name AggregateP03Rows reports (PlannedExperiment::MetricNames).
std::vector<std::string> P03MetricNames(const P03Params& params);

Status AggregateP03Rows(const std::vector<reports::ResultRow>& rows, const P03ReportInput& in,
                        reports::ExperimentReport* report);

}  // namespace perceptbench::experiments::p03
