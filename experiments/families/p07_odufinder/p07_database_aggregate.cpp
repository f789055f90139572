// The report of the "p07_database" family: Table I's layout per (database, method) (images, features,
// training time split into SIFT / k-means / index, the query time split into SIFT / clustering /
// quantisation / find), the speed goals beside our times, and the no-rebuild comparison with
// its claim (Sec. VI).
#include <algorithm>
#include <cmath>

#include "experiments/families/kit/claims.h"
#include "experiments/families/kit/metric_sink.h"
#include "experiments/families/kit/row_index.h"
#include "experiments/families/p07_odufinder/p07_database.h"
#include "reports/text_format.h"

namespace perceptbench::experiments::p07 {

DatabaseRows::DatabaseRows()
    : database(schema.Label("database", "the database of the experiment file (a Table I row)")),
      method_name(schema.Label("method_name", "registered method name (the method column is its label)")),
      adding(schema.Label("adding", "all_at_once (tree on every image) or add_without_rebuild")),
      objects(schema.Value("objects", "objects", "products in the database")),
      images(schema.Value("images", "images", "database images (Table I nr. images)")),
      features(schema.Value("features", "keypoints", "SIFT keypoints over every database image (Table I nr. features)")),
      leaves(schema.Value("leaves", "words", "leaves of the trained tree (the words)")),
      added_objects(schema.Value("added_objects", "objects", "objects added to the unchanged tree after training (0 for all_at_once)")),
      added_images(schema.Value("added_images", "images", "images added to the unchanged tree after training")),
      queries(schema.Value("queries", "images", "query renders recognised")),
      query_keypoints(schema.Value("query_keypoints", "keypoints", "mean SIFT keypoints per query image")),
      clusters_queried(schema.Value("clusters_queried", "clusters", "mean clusters of >= s_cluster keypoints per query")),
      top1(schema.Value("top1", "fraction", "queries whose top-1 label is their object (unknown flag aside)")),
      top5(schema.Value("top5", "fraction", "queries whose object is among the top 5 labels with evidence")),
      queries_added(schema.Value("queries_added", "images", "queries of the database's added_objects objects (in every method's row)")),
      top1_added(schema.Value("top1_added", "fraction", "top-1 over the queries of the added objects")),
      queries_old(schema.Value("queries_old", "images", "queries of the other objects")),
      top1_old(schema.Value("top1_old", "fraction", "top-1 over the queries of the other objects")),
      skipped_images(schema.Value("skipped_images", "images", "photo databases: images left out because they do not decode (named in the message)")),
      render(schema.Timing("render", "making and rendering every product, or reading every photo (not Table I's training: the paper downloaded its images)")),
      sift(schema.Timing("sift", "cv::SIFT over every database image")),
      tree(schema.Timing("tree", "hierarchical k-means of the tree on the training images' descriptors")),
      index(schema.Timing("index", "quantising the training images, their documents and the idf weights")),
      add(schema.Timing("add", "add_without_rebuild: quantising and adding the added images, idf recomputed")),
      query_sift(schema.Timing("query_sift", "mean cv::SIFT time per query image")),
      query_clustering(schema.Timing("query_clustering", "mean keypoint region growing time per query")),
      query_quantise(schema.Timing("query_quantise", "mean quantisation time of a query's documents")),
      query_find(schema.Timing("query_find", "mean database search time of a query's documents")) {}

const DatabaseRows& DbRows() {
  static const DatabaseRows kRows;
  return kRows;
}

namespace {

using reports::Direction;
using reports::ResultRow;

constexpr double kMarginPoints = 10.0;  // non-inferiority margin of the no-rebuild claim (see NoRebuildClaim)

double Get(const ResultRow& r, const kit::ValueField& f) { return f.Get(r).value_or(0.0); }
double Get(const ResultRow& r, const kit::TimingField& f) { return f.Get(r).value_or(0.0); }

std::string Key(const DatabaseSpec& db, const DatabaseMethod& m) { return db.name + "/" + m.spec.label; }

/// The ok row of (database, method), or null.
const ResultRow* RowOf(const kit::RowIndex& index, const DatabaseSpec& db, const DatabaseMethod& m) {
  const kit::RowRefs& ok = index.Ok(m.spec.label, db.name);
  return ok.empty() ? nullptr : ok.front();
}

double TrainMs(const ResultRow& r) { return Get(r, DbRows().tree) + Get(r, DbRows().index); }
double ClusterQueryMs(const ResultRow& r) {
  const DatabaseRows& f = DbRows();
  return Get(r, f.query_clustering) + Get(r, f.query_quantise) + Get(r, f.query_find);
}

/// Rendered databases always have query renders; a photo database only with a queries folder.
bool HasQueries(const DatabaseSpec& db) { return db.photos == nullptr || db.photo_queries != nullptr; }

void AddMetrics(const DatabaseSpec& db, const DatabaseMethod& m, const ResultRow& r, kit::MetricSink* sink) {
  const DatabaseRows& f = DbRows();
  const std::string k = Key(db, m);
  sink->Add("images/" + k, Get(r, f.images), Direction::kHigherIsBetter);
  sink->Add("features/" + k, Get(r, f.features), Direction::kHigherIsBetter);
  sink->Add("features_per_image/" + k, Get(r, f.features) / std::max(1.0, Get(r, f.images)), Direction::kHigherIsBetter);
  sink->AddTiming("sift_s/" + k, Get(r, f.sift) / 1000.0, Direction::kLowerIsBetter);
  sink->AddTiming("train_s/" + k, TrainMs(r) / 1000.0, Direction::kLowerIsBetter);
  sink->AddTiming("train_with_sift_s/" + k, (TrainMs(r) + Get(r, f.sift)) / 1000.0, Direction::kLowerIsBetter);
  if (HasQueries(db)) {
    sink->AddTiming("cluster_query_ms/" + k, ClusterQueryMs(r), Direction::kLowerIsBetter);
    sink->AddTiming("query_with_sift_ms/" + k, ClusterQueryMs(r) + Get(r, f.query_sift), Direction::kLowerIsBetter);
    sink->Add("top1/" + k, Get(r, f.top1), Direction::kHigherIsBetter);
    sink->Add("top5/" + k, Get(r, f.top5), Direction::kHigherIsBetter);
  }
  if (db.added_objects > 0) {
    if (HasQueries(db)) {
      sink->Add("top1_added/" + k, Get(r, f.top1_added), Direction::kHigherIsBetter);
      sink->Add("top1_old/" + k, Get(r, f.top1_old), Direction::kHigherIsBetter);
    }
    // The cost of adding the objects: the add itself, or (all_at_once) the rebuild of tree and index.
    const double ms = m.adding == Adding::kAddWithoutRebuild ? Get(r, f.add) : TrainMs(r);
    sink->AddTiming("adding_ms/" + k, ms, Direction::kLowerIsBetter);
  }
}

std::vector<std::string> Table1Row(const DatabaseSpec& db, const DatabaseMethod& m, const ResultRow& r) {
  const DatabaseRows& f = DbRows();
  const auto s = [](double ms) { return reports::FormatFixed(ms / 1000.0, 2); };
  const auto ms = [](double v) { return reports::FormatFixed(v, 2); };
  return {db.name, m.spec.label, reports::FormatNumber(Get(r, f.images)), reports::FormatNumber(Get(r, f.features)),
          reports::FormatFixed(Get(r, f.features) / std::max(1.0, Get(r, f.images)), 1), s(Get(r, f.sift)),
          s(Get(r, f.tree)), s(Get(r, f.index)), s(TrainMs(r)), s(TrainMs(r) + Get(r, f.sift)),
          ms(Get(r, f.query_sift)), ms(Get(r, f.query_clustering)), ms(Get(r, f.query_quantise)),
          ms(Get(r, f.query_find)), ms(ClusterQueryMs(r)), reports::FormatFixed(Get(r, f.query_keypoints), 1),
          reports::FormatFixed(Get(r, f.top1), 4), reports::FormatFixed(Get(r, f.top5), 4)};
}

/// Sec. VI: "the tree does not have to be rebuilt" for a few new objects. Decided on the added objects'
/// top-1, unchanged tree minus rebuilt tree (Newcombe's interval, points): confirmed when the whole
/// interval lies above -10 points (the 10-point half-width the suite's sample floor allows, README
/// "Three sizes"; a margin fixed before any run), refuted when it lies below.
void NoRebuildClaim(const DatabaseSpec& db, const ResultRow& added, const ResultRow& rebuilt,
                    reports::ExperimentReport* report) {
  const DatabaseRows& f = DbRows();
  const auto proportion = [&](const std::string& name, const ResultRow& r) {
    const int n = static_cast<int>(Get(r, f.queries_added));
    return kit::Proportion{name, static_cast<int>(std::lround(Get(r, f.top1_added) * n)), n};
  };
  reports::Claim c = kit::ClaimHigherProportion(
      "no_rebuild_" + db.name,
      "Sec. VI: objects added without rebuilding the tree are recognised about as well as after a rebuild "
      "(top-1 of the added objects, unchanged minus rebuilt tree, above -10 points)",
      proportion("added to the unchanged tree", added), proportion("tree rebuilt", rebuilt));
  if (c.interval_low && c.interval_high) {
    c.verdict = kit::VerdictFromInterval(*c.interval_low + kMarginPoints, *c.interval_high + kMarginPoints, true);
  }
  c.evidence += " (margin -10 points)";
  report->claims.push_back(std::move(c));
}

reports::Table SpeedGoals(const DatabaseParams& p, const reports::ExperimentReport& report) {
  reports::Table t;
  t.id = "speed_goals";
  t.title = "Issue 22's speed goals beside our times (the machine may be shared: see the run's provenance)";
  t.columns = {"quantity", "metric", "goal", "ours", "met"};
  for (const SpeedGoal& g : p.speed_goals) {
    std::string ours = "-", met = "-";
    for (const reports::Metric& m : report.metrics) {
      if (m.name != g.metric) continue;
      ours = reports::FormatFixed(m.value, 2);
      met = m.value <= g.at_most ? "yes" : "no";
    }
    t.rows.push_back({g.quantity, g.metric, "<= " + reports::FormatNumber(g.at_most) + " " + g.unit, ours, met});
  }
  return t;
}

}  // namespace

std::vector<std::string> DatabaseMetricNames(const DatabaseParams& p) {
  std::vector<std::string> names;
  for (const DatabaseSpec& db : p.databases) {
    for (const DatabaseMethod& m : db.methods) {
      const std::string k = Key(db, m);
      for (const char* n : {"images/", "features/", "features_per_image/", "sift_s/", "train_s/", "train_with_sift_s/"}) {
        names.push_back(n + k);
      }
      if (HasQueries(db)) {
        for (const char* n : {"cluster_query_ms/", "query_with_sift_ms/", "top1/", "top5/"}) names.push_back(n + k);
      }
      if (db.added_objects > 0) {
        if (HasQueries(db)) {
          for (const char* n : {"top1_added/", "top1_old/"}) names.push_back(n + k);
        }
        names.push_back("adding_ms/" + k);
      }
    }
  }
  return names;
}

Status AggregateDatabaseRows(const std::vector<ResultRow>& rows, const DatabaseParams& p,
                             reports::ExperimentReport* report) {
  const DatabaseRows& f = DbRows();
  const kit::RowIndex index(rows, &f.database);
  kit::MetricSink sink(report);
  reports::Table table1;
  table1.id = "table1";
  table1.title = "Table I layout: images, features, training time (s: SIFT, k-means, index; training = k-means + index) "
                 "and query time (ms per query image: SIFT, clustering, quantise, find; cluster query = the last three)";
  table1.columns = {"database", "method", "images", "features", "features_per_image", "sift_s", "tree_s", "index_s",
                    "training_s", "training_with_sift_s", "query_sift_ms", "query_clustering_ms", "query_quantise_ms",
                    "query_find_ms", "cluster_query_ms", "query_keypoints", "top1", "top5"};
  reports::Table adding;
  adding.id = "no_rebuild";
  adding.title = "Objects added to the unchanged tree vs a rebuilt tree: top-1 on the same queries, cost of adding";
  adding.columns = {"database", "method", "adding", "added_objects", "queries_added", "top1_added", "queries_old",
                    "top1_old", "adding_ms"};
  for (const DatabaseSpec& db : p.databases) {
    const ResultRow* without = nullptr;
    const ResultRow* rebuilt = nullptr;
    for (const DatabaseMethod& m : db.methods) {
      const ResultRow* r = RowOf(index, db, m);
      if (r == nullptr) continue;
      AddMetrics(db, m, *r, &sink);
      table1.rows.push_back(Table1Row(db, m, *r));
      if (db.added_objects == 0) continue;
      const bool later = m.adding == Adding::kAddWithoutRebuild;
      if (later && without == nullptr) without = r;
      if (!later && rebuilt == nullptr) rebuilt = r;
      adding.rows.push_back({db.name, m.spec.label, later ? "add_without_rebuild" : "all_at_once (rebuild)",
                             reports::FormatNumber(db.added_objects), reports::FormatNumber(Get(*r, f.queries_added)),
                             reports::FormatFixed(Get(*r, f.top1_added), 4), reports::FormatNumber(Get(*r, f.queries_old)),
                             reports::FormatFixed(Get(*r, f.top1_old), 4),
                             reports::FormatFixed(later ? Get(*r, f.add) : TrainMs(*r), 1)});
    }
    if (without != nullptr && rebuilt != nullptr) NoRebuildClaim(db, *without, *rebuilt, report);
  }
  report->tables.push_back(std::move(table1));
  if (!adding.rows.empty()) report->tables.push_back(std::move(adding));
  if (!p.speed_goals.empty()) report->tables.push_back(SpeedGoals(p, *report));
  return Status::Ok();
}

}  // namespace perceptbench::experiments::p07
