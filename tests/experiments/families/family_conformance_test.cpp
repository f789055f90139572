// The family conformance suite: the same checks over every registered task family, each on a tiny
// spec of its own (real renders, real methods):
//   - every registered family has a tiny spec here (a new family must add one);
//   - trial ids are stable across two plans and unique;
//   - an unknown key is rejected before any work, naming file:line:col and the key;
//   - 1 thread, and 2 shards of 2 threads merged, give identical rows (timings aside);
//   - a resumed run recomputes exactly the trials whose files are gone and gives the same rows;
//   - a family that declares its row fields (kit::RowSchema) writes only those.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "build_info.h"
#include "datasets/core/atomic_file.h"
#include "experiments/families/kit/row_schema.h"
#include "experiments/runner/runner.h"
#include "experiments/runner/trial_store.h"
#include "reports/csv_writer.h"
#include "reports/report_writer.h"
#include "tests/experiments/families/listed_metrics_check.h"

namespace perceptbench::experiments {
namespace {

namespace fs = std::filesystem;

/// The body of each family's tiny spec (after the common `id`, `title`, `task`, `paper`, `seed`).
const std::map<std::string, std::string>& TinySpecs() {
  static const std::map<std::string, std::string> kSpecs = {
      {"classification",
       R"(dataset: {kind: procedural, categories: [ball, torus], instances_per_category: 2, train_instances: 1}
train_views: {kind: icosahedron_vertices, level: 0, radius_m: 0.8}
test_views: {kind: yaw_ring, count: 2, elevation_deg: 20, radius_m: 0.8}
camera: {width: 160, height: 120}
noise: {model: kinect}
methods:
  - {name: pcl_vfh_nn}
)"},
      {"render_check", R"(dataset: {kind: procedural, categories: [box, mug], instances_per_category: 1}
views: {kind: icosahedron_vertices, level: 0, radius_m: 0.8}
camera: {width: 64, height: 48}
)"},
      {"p09_milp_search", R"(mode: solve_time
objects: [3]
viewpoints: [1]
worlds_per_config: 2
methods:
  - {name: p09_milp7_cbc, params: {time_limit_s: 5}}
  - {name: p09_dp}
)"},
      {"p04_edgelet_detection", R"(objects: [block, wood]
distractors: [can]
training: {views: {kind: hemisphere, count: 2}}
images: {count: 3, width: 96, height: 72, targets: [1, 2], distractors: [0, 1]}
methods:
  - {name: opencv_template_matching, params: {min_score: 0.3, max_per_template: 1}}
)"},
      {"p04_clusters", R"(objects: [block, wood]
distractors: [can]
training: {views: {kind: hemisphere, count: 2}}
images: {width: 160, height: 120}
clusters: {conditions: [isolated, touching], per_condition: 2}
methods:
  - {name: p04_edgelets}
  - {name: pcl_vfh_nn, params: {metric: histogram_intersection}}
)"},
      {"p04_edgelet_timing", R"(objects: [block, wood]
training: {views: {kind: hemisphere, count: 3}}
mode: first_detection
first_detection: {targets: [block, wood], library_sizes: [1, 2], seeds: 1}
methods:
  - {name: p04_edgelets}
)"},
      {"surface_reconstruction", R"(dataset: {kind: procedural, categories: [box], instances_per_category: 2}
view: {kind: yaw_ring, count: 2, elevation_deg: 35, radius_m: 0.9}
camera: {width: 160, height: 120}
max_points: 300
noise: {model: kinect, added_sigma_mm: [0, 3]}
trace_epochs: [1, 2]
ground_truth: {coverage_tolerance_mm: 5}
methods:
  - {name: p14_gng_modified, params: {max_epochs: 2, t_alpha_spacing: 0}}
)"},
      {"image_retrieval", R"(dataset: {kind: product_textures, categories: [box, can], instances_per_category: 1}
database_views: {kind: icosahedron_vertices, level: 0, radius_m: 0.6}
query_views: {kind: yaw_ring, count: 2, elevation_deg: 20, yaw_offset_deg: 15, radius_m: 0.6}
camera: {width: 160, height: 120}
conditions: {sharp: {}, blurred: {camera_effects: {defocus_radius_px: 1.5}, lighting: {intensity: 0.5}}}
query_condition: blurred
methods:
  - {name: opencv_bf_ratio}
  - {name: vocabulary_tree, params: {tree: {branching: 3, depth: 2}}}
)"},
      {"p07_retrieval", R"(dataset: {kind: product_textures, categories: [box, can], instances_per_category: 1}
unknown_objects: {categories: [box], instances_per_category: 1, seed: 5}
database_views: {kind: yaw_ring, count: 2, elevation_deg: 10, radius_m: 0.6}
camera: {width: 160, height: 120}
scenes:
  - {name: s1, objects: [box_00, can_00, unknown_box_00], cameras: 2}
  - {name: s2, objects: [box_00], cameras: 1}
segmentation: {min_cluster_points: 20}
learn: {methods: [odu], views: {kind: yaw_ring, count: 2}}
methods:
  - {name: p07_odufinder, label: odu, params: {s_cluster: 5, tree: {branching: 3, depth: 2}}}
  - {name: opencv_bf_ratio}
)"},
      {"p07_database", R"(camera: {width: 160, height: 120}
databases:
  small:
    products: {categories: [box, can], instances_per_category: 2}
    views: {kind: yaw_ring, count: 2, elevation_deg: 10, radius_m: 0.6}
    added_objects: 1
    methods:
      - {name: p07_odufinder, label: rebuilt, params: {s_cluster: 5, tree: {branching: 3, depth: 2}}}
      - {name: p07_odufinder, label: added, adding: add_without_rebuild, params: {s_cluster: 5, tree: {branching: 3, depth: 2}}}
queries: {views: {kind: yaw_ring, count: 1, elevation_deg: 20, radius_m: 0.6}}
)"},
      {"p07_shelf", R"(camera: {width: 160, height: 120}
catalogue: {products: {categories: [box], instances_per_category: 3}}
methods:
  - {name: p07_odufinder, label: fused, params: {s_cluster: 5, tree: {branching: 3, depth: 2}}}
  - {name: p07_odufinder, label: single, params: {scoring: single_document, tree: {branching: 3, depth: 2}}}
shelf: {targets: 2}
conditions:
  - {name: alone}
  - {name: pair, neighbours: 1, occlusion: 0.3}
compare: {fused: fused, single: single}
)"},
      {"p01_tabletop_recognition", R"(dataset: {kind: procedural, categories: [cylinder, ball, book]}
affordance_labels: )" + std::string(PB_SOURCE_DIR) +
                                       R"(/experiments/p01_cvfh/affordances.json
scenes: {objects_per_scene: [2, 2], num_occluders: 0, min_gap_m: 0.03}
train_views: {kind: icosahedron_vertices, level: 0, radius_m: 1.0}
camera: {width: 160, height: 120}
noise: {model: kinect}
segmentation: {min_cluster_points: 20}
methods:
  - {name: pcl_vfh_nn_pose, params: {max_hypotheses: 1}}
)"},
      {"p01_osd_segmentation",
       R"(segmentation: {plane_distance_m: 0.01, cluster_tolerance_m: 0.02, min_cluster_points: 150}
segmenters: [p01_tabletop_segmentation, pcl_organized_segmentation, pcl_lccp_segmentation]
scenes: [0, 25]
evaluation: {iou_threshold: 0.5, overlap_fraction: 0.1}
)"},
      {"p03_lidar_classification", R"(field:
  class_counts: {car: 3, pole: 3}
cad:
  templates: {car: {models: 1, views: 1}, pole: {models: 1, views: 1}}
evaluation: {training: field, folds: 2}
methods:
  - {name: pcl_vfh_nn, label: vfh, params: {voxel_leaf_m: 0.1, normal_radius_m: 0.35}}
tables:
  - {kind: confusion, id: table_x, method: vfh}
)"},
      {"p15_synthetic_noise", R"(dataset: {shapes: [cube, sphere], colours: [red, blue], points_per_object: 800}
protocol: {examples_per_object: 1, sigmas_mm: [0.5, 3.0], rotations: [none]}
methods:
  - {name: pcl_vfh_nn, label: vfh_nn, descriptor: VFH, classifier: NN}
)"},
      {"p15_turntable", R"(database:
  procedural: {categories: [can, box], variants: 1}
turntable: {step_deg: 180, radius_m: 0.8, width: 160, height: 120}
protocol: {leave_out: angle}
methods:
  - {name: pcl_vfh_nn}
)"},
      {"p15_novel_views", R"(database:
  procedural: {categories: [can, box], variants: 1}
turntable: {step_deg: 180, radius_m: 0.8, width: 160, height: 120}
conditions:
  - {name: first, label: "first", objects: [can_00, box_00]}
viewpoints:
  - {azimuth_deg: 0, height_m: 1.4, distance_m: 0.9}
camera: {width: 320, height: 240, noise: kinect}
methods:
  - {name: pcl_vfh_nn, label: vfh_nn, descriptor: VFH, classifier: NN}
)"},
      {"sequence_odometry", R"(sequences:
  - {name: tour, building: {num_floors: 1, cells_x: 3, cells_y: 3, furnished: false}, building_seed: 2, frames: 8}
  - {name: hand_held, building: {num_floors: 1, cells_x: 3, cells_y: 3}, building_seed: 3, tour_rooms: 2,
     route: {hand_held: true}, frames: 8}
camera: {width: 80, height: 60}
rpe: {delta_s: 0.1}
plots: {size_px: 128, error_samples: 4}
methods:
  - {name: pcl_gicp_odometry}
)"},
      {"p05_manhattan", R"(sequences:
  - {name: tour, building: {num_floors: 1, cells_x: 3, cells_y: 3, furnished: false}, building_seed: 2, frames: 8}
  - {name: other, building: {num_floors: 1, cells_x: 3, cells_y: 3, furnished: false}, building_seed: 3, frames: 8}
frame_step: 4
camera: {width: 80, height: 60}
budgets: [8, 16]
scorers: [ransac, variant]
seeds: 2
)"},
      {"p05_normals", R"(sequences:
  - {name: tour, building: {num_floors: 1, cells_x: 3, cells_y: 3, furnished: false}, building_seed: 2, frames: 8}
  - {name: other, building: {num_floors: 1, cells_x: 3, cells_y: 3, furnished: false}, building_seed: 3, frames: 8}
frame_step: 4
camera: {width: 80, height: 60}
normal_methods:
  - {name: integral, kind: integral}
  - {name: fals, kind: fals}
)"},
      {"p10_rgbd_mcl", R"(building: {num_floors: 1, cells_x: 3, cells_y: 3, furnished: false}
building_seed: 2
waypoints: {A: 1, B: 4}
runs:
  - {name: cart, path: AB, frames: 6, vo: {outages: [{start_s: 0.2, end_s: 0.3}]}}
seeds: 2
camera: {width: 80, height: 60}
plots: {size_px: 128}
methods:
  - {name: p10_mcl_planes, params: {particles: 20}}
  - {name: p10_vo_only, params: {particles: 20}}
)"},
      {"p10_planar_map", R"(building: {num_floors: 1, cells_x: 3, cells_y: 3}
building_seed: 2
waypoints: {A: 1, B: 4}
runs:
  - {name: pass, path: AB, frames: 6}
seeds: 2
camera: {width: 80, height: 60}
mapping: {octomap_frame_stride: 3, octomap_resolution_m: 0.2}
)"},
      {"p15_descriptor_timing", R"(synthetic: {points_per_object: 300, examples_per_object: 1}
database:
  procedural: {categories: [can, box], variants: 1}
turntable: {step_deg: 180, elevation_deg: 40, radius_m: 0.8, width: 160, height: 120, noise: kinect}
methods:
  - {name: p15_vosch_lsm, label: vosch_lsm, descriptor: VOSCH, classifier: LSM}
)"},
  };
  return kSpecs;
}

std::vector<std::string> RegisteredFamilies() {
  FamilyRegistry registry;
  RegisterBuiltinFamilies(registry);
  std::vector<std::string> names;
  for (const auto& [name, description] : registry.List()) names.push_back(name);
  return names;
}

class FamilyConformanceTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pb_family_conformance_" + std::to_string(::getpid()) + "_" + GetParam());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    RegisterBuiltinFamilies(families_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Writes the family's tiny spec (+ `extra` lines) and returns its path; empty when it has none.
  std::string WriteSpec(const std::string& extra = "") {
    auto it = TinySpecs().find(GetParam());
    if (it == TinySpecs().end()) return "";
    const std::string path = (dir_ / "spec.yaml").string();
    const std::string text =
        "id: tiny\ntitle: tiny\ntask: " + GetParam() + "\npaper: {citation: none}\nseed: 3\n" + it->second + extra;
    EXPECT_TRUE(WriteFileAtomic(path, text).ok());
    return path;
  }
  RunOptions Options(const std::string& out, int threads) {
    RunOptions o;
    o.out_root = (dir_ / out).string();
    o.threads = threads;
    o.progress = Progress::Mode::kQuiet;
    return o;
  }
  /// results.csv of <out>/tiny without timing columns.
  std::string Rows(const std::string& out) {
    auto report = reports::ReadExperimentDir((dir_ / out / "tiny").string());
    EXPECT_TRUE(report.ok()) << report.status().message();
    if (!report.ok()) return "";
    return reports::FormatResultsCsv(report->rows, false).value();
  }

  fs::path dir_;
  FamilyRegistry families_;
};

TEST_P(FamilyConformanceTest, HasATinySpec) {
  EXPECT_TRUE(TinySpecs().count(GetParam()))
      << "add a tiny spec for family '" << GetParam() << "' to tests/experiments/families/family_conformance_test.cpp";
}

TEST_P(FamilyConformanceTest, TrialIdsAreStableAndUnique) {
  const std::string path = WriteSpec();
  ASSERT_FALSE(path.empty());
  auto spec = LoadExperimentSpec(path, RunSize::kFull);
  ASSERT_TRUE(spec.ok()) << spec.status().message();
  auto first = families_.Plan(*spec);
  auto second = families_.Plan(*LoadExperimentSpec(path, RunSize::kFull));
  ASSERT_TRUE(first.ok()) << first.status().message();
  ASSERT_TRUE(second.ok()) << second.status().message();
  const auto& ids = (*first)->TrialIds();
  ASSERT_FALSE(ids.empty());
  EXPECT_EQ(ids, (*second)->TrialIds());
  EXPECT_EQ(std::set<std::string>(ids.begin(), ids.end()).size(), ids.size());
}

TEST_P(FamilyConformanceTest, UnknownKeyIsRejectedWithItsPosition) {
  const std::string path = WriteSpec("no_such_key: 1\n");
  ASSERT_FALSE(path.empty());
  const int line = 6 + int(std::count(TinySpecs().at(GetParam()).begin(), TinySpecs().at(GetParam()).end(), '\n'));
  auto outcome = RunExperiment(path, families_, Options("unknown", 1));
  ASSERT_FALSE(outcome.ok());
  EXPECT_EQ(outcome.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(outcome.status().message().find(path + ":" + std::to_string(line) + ":1: no_such_key: unknown key"),
            std::string::npos)
      << outcome.status().message();
  EXPECT_FALSE(fs::exists(dir_ / "unknown" / "tiny" / "trials")) << "work started before the spec was checked";
}

TEST_P(FamilyConformanceTest, ThreadsShardsAndResumeGiveIdenticalRows) {
  const std::string path = WriteSpec();
  ASSERT_FALSE(path.empty());
  auto whole = RunExperiment(path, families_, Options("whole", 1));
  ASSERT_TRUE(whole.ok()) << whole.status().message();
  const std::string expected = Rows("whole");
  ASSERT_FALSE(expected.empty());

  for (int i = 0; i < 2; ++i) {
    RunOptions o = Options("parts", 2);
    o.shard = {i, 2};
    auto part = RunExperiment(path, families_, o);
    ASSERT_TRUE(part.ok()) << part.status().message();
  }
  auto merged = MergeShards({(dir_ / "parts").string()}, families_, (dir_ / "merged").string(), "test");
  ASSERT_TRUE(merged.ok()) << merged.status().message();
  EXPECT_EQ(Rows("merged"), expected);

  // Resume: every other trial file is gone (a run killed part-way); only those are recomputed.
  auto spec = LoadExperimentSpec(path, RunSize::kFull);
  auto plan = families_.Plan(*spec);
  ASSERT_TRUE(plan.ok());
  const TrialStore store((dir_ / "whole" / "tiny" / "trials").string());
  size_t removed = 0;
  for (size_t i = 0; i < (*plan)->TrialIds().size(); i += 2) {
    removed += fs::remove(store.PathFor((*plan)->TrialIds()[i]));
  }
  ASSERT_GT(removed, 0u);
  RunOptions o = Options("whole", 2);
  o.resume = true;
  auto resumed = RunExperiment(path, families_, o);
  ASSERT_TRUE(resumed.ok()) << resumed.status().message();
  EXPECT_EQ(resumed->computed, removed);
  EXPECT_EQ(resumed->resumed, (*plan)->TrialIds().size() - removed);
  EXPECT_EQ(Rows("whole"), expected);
}

TEST_P(FamilyConformanceTest, RowsHoldOnlyDeclaredFields) {
  const std::string path = WriteSpec();
  ASSERT_FALSE(path.empty());
  auto plan = families_.Plan(*LoadExperimentSpec(path, RunSize::kFull));
  ASSERT_TRUE(plan.ok()) << plan.status().message();
  const kit::RowSchema* schema = (*plan)->RowFields();
  ASSERT_NE(schema, nullptr) << GetParam() << " must declare its row fields (PlannedExperiment::RowFields)";
  WorkerContext context(0);
  const auto rows = (*plan)->RunTrial(0, context);
  ASSERT_FALSE(rows.empty());
  for (const auto& row : rows) EXPECT_TRUE(schema->CheckRow(row).ok()) << schema->CheckRow(row).message();
}

TEST_P(FamilyConformanceTest, ListedMetricNamesCoverEveryReportedMetric) {
  const std::string path = WriteSpec();
  ASSERT_FALSE(path.empty());
  auto spec = LoadExperimentSpec(path, RunSize::kFull);
  ASSERT_TRUE(spec.ok()) << spec.status().message();
  auto plan = families_.Plan(*spec);
  ASSERT_TRUE(plan.ok()) << plan.status().message();
  const std::optional<std::vector<std::string>> listed = (*plan)->MetricNames();
  if (!listed) GTEST_SKIP() << GetParam() << " does not list its metrics before the run";
  test_util::ExpectListedMetricsCoverTheReport(**plan, *listed);

  // A tolerance naming a metric the family does not report fails before any work.
  const std::string bad = WriteSpec("tolerances:\n  no_such_metric: 0.1\n");
  auto outcome = RunExperiment(bad, families_, Options("bad_tolerance", 1));
  ASSERT_FALSE(outcome.ok());
  EXPECT_NE(outcome.status().message().find("tolerance for a metric this experiment does not report"), std::string::npos)
      << outcome.status().message();
  EXPECT_FALSE(fs::exists(dir_ / "bad_tolerance" / "tiny" / "trials")) << "work started before the spec was checked";
}

INSTANTIATE_TEST_SUITE_P(EveryFamily, FamilyConformanceTest, ::testing::ValuesIn(RegisteredFamilies()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace perceptbench::experiments
