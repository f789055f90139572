#include "experiments/spec/experiment_spec.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>

#include "datasets/core/atomic_file.h"

namespace perceptbench::experiments {
namespace {

std::string WriteSpec(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / ("pb_spec_" + std::to_string(::getpid()));
  const std::string path = (dir / name).string();
  EXPECT_TRUE(WriteFileAtomic(path, text).ok());
  return path;
}

constexpr const char* kExampleSpec = R"(id: demo_table
title: Demo
task: render_check
paper:
  citation: "A. Author, 2011"
  source: Table I
  published:
    - {quantity: "rate", value: 92.5, unit: "%", metric: accuracy}
    - {quantity: "missing in paper", value: null}
seed: 7
repeats: 3
tolerances: {accuracy: 0.02}
dataset: {instances_per_category: 5}
quick:
  repeats: 1
  dataset: {instances_per_category: 1}
)";

TEST(ExperimentSpecTest, ReadsCommonKeysAndPublishedValues) {
  auto spec = LoadExperimentSpec(WriteSpec("a.yaml", kExampleSpec), RunSize::kFull);
  ASSERT_TRUE(spec.ok()) << spec.status().message();
  EXPECT_EQ(spec->id, "demo_table");
  EXPECT_EQ(spec->seed, 7u);
  EXPECT_EQ(spec->repeats, 3);
  ASSERT_EQ(spec->published.size(), 2u);
  EXPECT_DOUBLE_EQ(*spec->published[0].value, 92.5);
  EXPECT_FALSE(spec->published[1].value.has_value());
  EXPECT_DOUBLE_EQ(spec->tolerances.at("accuracy"), 0.02);
}

TEST(ExperimentSpecTest, ReadsPaperMatricesWithEmptyCellsAndNamedValues) {
  const std::string text = std::string(kExampleSpec) +
                           "grid: [[0.42, x, null], [0.61, 0.71, 0.73]]\n"
                           "counts: {car: 8, pole: 2}\n"
                           "bad_counts: {car: 8, tractor: 1}\n";
  auto spec = LoadExperimentSpec(WriteSpec("m.yaml", text), RunSize::kFull);
  ASSERT_TRUE(spec.ok()) << spec.status().message();
  const ConfigNode grid = spec->root.Child("grid").value();
  auto m = ReadPublishedMatrix(grid, 2, 3);
  ASSERT_TRUE(m.ok()) << m.status().message();
  EXPECT_DOUBLE_EQ(*(*m)[0][0], 0.42);
  EXPECT_FALSE((*m)[0][1].has_value());  // "x": the paper leaves the cell empty
  EXPECT_FALSE((*m)[0][2].has_value());  // null
  EXPECT_DOUBLE_EQ(*(*m)[1][2], 0.73);
  auto wrong_rows = ReadPublishedMatrix(grid, 3, 3);
  ASSERT_FALSE(wrong_rows.ok());
  EXPECT_NE(wrong_rows.status().message().find("expected 3 rows"), std::string::npos);
  auto wrong_cols = ReadPublishedMatrix(grid, 2, 4);
  ASSERT_FALSE(wrong_cols.ok());
  EXPECT_NE(wrong_cols.status().message().find("expected 4 values"), std::string::npos);

  const std::vector<std::string> classes = {"car", "pole"};
  auto counts = ReadPublishedByName(spec->root.Child("counts").value(), classes, "class", 0, 100);
  ASSERT_TRUE(counts.ok()) << counts.status().message();
  EXPECT_DOUBLE_EQ(counts->at("car"), 8);
  EXPECT_DOUBLE_EQ(counts->at("pole"), 2);
  auto bad = ReadPublishedByName(spec->root.Child("bad_counts").value(), classes, "class", 0, 100);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("unknown class; expected one of car, pole"), std::string::npos)
      << bad.status().message();
  EXPECT_FALSE(ReadPublishedByName(spec->root.Child("counts").value(), classes, "class", 0, 5).ok());  // 8 > 5
}

TEST(ExperimentSpecTest, QuickOverridesMergeAndChangeTheHash) {
  const std::string path = WriteSpec("b.yaml", kExampleSpec);
  auto full = LoadExperimentSpec(path, RunSize::kFull);
  auto quick = LoadExperimentSpec(path, RunSize::kQuick);
  ASSERT_TRUE(full.ok() && quick.ok());
  EXPECT_EQ(quick->repeats, 1);
  int n = 0;
  ASSERT_TRUE(quick->root.Child("dataset").value().Read("instances_per_category", &n).ok());
  EXPECT_EQ(n, 1);
  EXPECT_NE(full->config_hash, quick->config_hash);
}

TEST(ExperimentSpecTest, EachSizeMergesItsOwnBlockOverTheFileAsWritten) {
  const std::string text = std::string(kExampleSpec) + "default:\n  dataset: {instances_per_category: 3}\n";
  const std::string path = WriteSpec("sizes.yaml", text);
  std::map<RunSize, ExperimentSpec> specs;
  for (RunSize size : kAllRunSizes) {
    auto spec = LoadExperimentSpec(path, size);
    ASSERT_TRUE(spec.ok()) << ToString(size) << ": " << spec.status().message();
    EXPECT_EQ(spec->size, size);
    specs.emplace(size, *spec);
  }
  auto instances = [&](RunSize size) {
    int n = 0;
    EXPECT_TRUE(specs.at(size).root.Child("dataset").value().Read("instances_per_category", &n).ok());
    return n;
  };
  EXPECT_EQ(instances(RunSize::kQuick), 1);
  EXPECT_EQ(instances(RunSize::kDefault), 3);
  EXPECT_EQ(instances(RunSize::kFull), 5);
  EXPECT_EQ(specs.at(RunSize::kDefault).repeats, 3);  // default: leaves repeats as written; quick: sets 1
  EXPECT_EQ(specs.at(RunSize::kQuick).repeats, 1);
  EXPECT_NE(specs.at(RunSize::kDefault).config_hash, specs.at(RunSize::kFull).config_hash);
  // No default: block: the default size is the file as written.
  auto plain = LoadExperimentSpec(WriteSpec("plain.yaml", kExampleSpec), RunSize::kDefault);
  ASSERT_TRUE(plain.ok()) << plain.status().message();
  EXPECT_EQ(plain->config_hash, specs.at(RunSize::kFull).config_hash);
}

TEST(ExperimentSpecTest, RunSizeNamesRoundTrip) {
  for (RunSize size : kAllRunSizes) EXPECT_EQ(ParseRunSize(ToString(size)), size);
  EXPECT_FALSE(ParseRunSize("medium").has_value());
  EXPECT_FALSE(ParseRunSize("").has_value());
}

TEST(ExperimentSpecTest, HashIgnoresKeyOrderAndCommentsButNotValuesOrSeed) {
  auto a = LoadExperimentSpec(WriteSpec("c1.yaml", kExampleSpec), RunSize::kFull);
  std::string reordered = std::string("# a comment\n") + kExampleSpec;
  auto b = LoadExperimentSpec(WriteSpec("c2.yaml", reordered), RunSize::kFull);
  std::string changed = kExampleSpec;
  changed.replace(changed.find("repeats: 3"), 10, "repeats: 4");
  auto c = LoadExperimentSpec(WriteSpec("c3.yaml", changed), RunSize::kFull);
  auto d = LoadExperimentSpec(WriteSpec("c4.yaml", kExampleSpec), RunSize::kFull, 8);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok() && d.ok());
  EXPECT_EQ(a->config_hash, b->config_hash);
  EXPECT_NE(a->config_hash, c->config_hash);
  EXPECT_NE(a->config_hash, d->config_hash);
}

TEST(ExperimentSpecTest, HashIgnoresReportOnlyKeys) {
  auto a = LoadExperimentSpec(WriteSpec("r1.yaml", kExampleSpec), RunSize::kFull);
  std::string retitled = kExampleSpec;  // a corrected published value, another title, a note added later
  retitled.replace(retitled.find("value: 92.5"), 11, "value: 93.0");
  retitled.replace(retitled.find("title: Demo"), 11, "title: Another\nstand_in_note: a note added later");
  auto b = LoadExperimentSpec(WriteSpec("r2.yaml", retitled), RunSize::kFull);
  ASSERT_TRUE(a.ok()) << a.status().message();
  ASSERT_TRUE(b.ok()) << b.status().message();
  EXPECT_EQ(a->config_hash, b->config_hash);
}

TEST(ExperimentSpecTest, ReadsTheSuiteOutsideTheHash) {
  std::string nightly = kExampleSpec;
  nightly.replace(nightly.find("title: Demo"), 11, "title: Demo\nsuite: nightly");
  auto plain = LoadExperimentSpec(WriteSpec("s0.yaml", kExampleSpec), RunSize::kFull);
  auto spec = LoadExperimentSpec(WriteSpec("s1.yaml", nightly), RunSize::kFull);
  ASSERT_TRUE(plain.ok()) << plain.status().message();
  ASSERT_TRUE(spec.ok()) << spec.status().message();
  EXPECT_EQ(plain->suite, Suite::kDefault);
  EXPECT_EQ(spec->suite, Suite::kNightly);
  EXPECT_EQ(spec->config_hash, plain->config_hash);  // moving a file between suites keeps its trials resumable
  for (Suite suite : {Suite::kDefault, Suite::kNightly}) EXPECT_EQ(ParseSuite(ToString(suite)), suite);

  std::string bad = kExampleSpec;
  bad.replace(bad.find("title: Demo"), 11, "title: Demo\nsuite: weekly");
  auto error = LoadExperimentSpec(WriteSpec("s2.yaml", bad), RunSize::kFull);
  ASSERT_FALSE(error.ok());
  EXPECT_NE(error.status().message().find("s2.yaml:3:8: suite: suite must be default or nightly, got 'weekly'"),
            std::string::npos)
      << error.status().message();
}

TEST(ExperimentSpecTest, ReadsAGapWhyOutsideTheHash) {
  std::string with_why = kExampleSpec;
  with_why.replace(with_why.find("metric: accuracy}"), 17,
                   "metric: accuracy, why: {kind: stand_in, text: \"flat colours: 38 of 63 classes below rank 50\"}}");
  auto plain = LoadExperimentSpec(WriteSpec("w0.yaml", kExampleSpec), RunSize::kFull);
  auto spec = LoadExperimentSpec(WriteSpec("w1.yaml", with_why), RunSize::kFull);
  ASSERT_TRUE(plain.ok()) << plain.status().message();
  ASSERT_TRUE(spec.ok()) << spec.status().message();
  ASSERT_TRUE(spec->published[0].why.has_value());
  EXPECT_EQ(spec->published[0].why->kind, "stand_in");
  EXPECT_EQ(spec->published[0].why->text, "flat colours: 38 of 63 classes below rank 50");
  EXPECT_FALSE(spec->published[1].why.has_value());
  EXPECT_FALSE(plain->published[0].why.has_value());
  EXPECT_EQ(spec->config_hash, plain->config_hash);  // the baselines stay valid
}

TEST(ExperimentSpecTest, AnUnknownWhyKindIsAnErrorAtTheKind) {
  const std::map<std::string, std::string> cases = {
      {"why: {kind: guess, text: t}", "w2.yaml:8:80: paper.published[0].why.kind: unknown why kind 'guess'; "
                                      "expected one of bug_fixed, protocol, stand_in, open"},
      {"why: {kind: open}", "paper.published[0].why: missing required key 'text'"},
      {"why: {kind: open, text: \"\"}", "paper.published[0].why.text: say why in a line"}};
  for (const auto& [why, expected] : cases) {
    std::string text = kExampleSpec;
    text.replace(text.find("metric: accuracy}"), 17, "metric: accuracy, " + why + "}");
    auto spec = LoadExperimentSpec(WriteSpec("w2.yaml", text), RunSize::kFull);
    ASSERT_FALSE(spec.ok()) << why;
    EXPECT_NE(spec.status().message().find(expected), std::string::npos) << spec.status().message();
  }
}

TEST(ExperimentSpecTest, ReadsHeadToHeadOutsideTheHash) {
  auto plain = LoadExperimentSpec(WriteSpec("h0.yaml", kExampleSpec), RunSize::kFull);
  const std::string block = "head_to_head:\n  correct: correct\n  errors: [rot_err_deg, trans_err_mm]\n"
                            "  class: truth\n  methods: [a, b]\n";
  auto spec = LoadExperimentSpec(WriteSpec("h1.yaml", std::string(kExampleSpec) + block), RunSize::kFull);
  ASSERT_TRUE(plain.ok()) << plain.status().message();
  ASSERT_TRUE(spec.ok()) << spec.status().message();
  ASSERT_TRUE(spec->head_to_head.has_value());
  EXPECT_EQ(spec->head_to_head->correct, "correct");
  EXPECT_EQ(spec->head_to_head->errors, (std::vector<std::string>{"rot_err_deg", "trans_err_mm"}));
  EXPECT_EQ(spec->head_to_head->class_label, "truth");
  EXPECT_EQ(spec->head_to_head->methods, (std::vector<std::string>{"a", "b"}));
  EXPECT_FALSE(plain->head_to_head.has_value());
  EXPECT_EQ(spec->config_hash, plain->config_hash);  // report only: finished trials stay resumable
}

TEST(ExperimentSpecTest, HeadToHeadErrorsNameTheKey) {
  const std::map<std::string, std::string> cases = {
      {"head_to_head: {class: truth}\n", "name a `correct` field, `errors` fields or both"},
      {"head_to_head: {correct: correct, methods: [a]}\n", "head_to_head.methods: list at least two methods"},
      {"head_to_head: {errors: [e, e]}\n", "head_to_head.errors: a field is listed twice"},
      {"head_to_head: [correct]\n", "head_to_head: expected a mapping"}};
  int i = 0;
  for (const auto& [block, message] : cases) {
    auto spec = LoadExperimentSpec(WriteSpec("he" + std::to_string(i++) + ".yaml", std::string(kExampleSpec) + block),
                                   RunSize::kFull);
    ASSERT_FALSE(spec.ok()) << block;
    EXPECT_NE(spec.status().message().find(message), std::string::npos) << spec.status().message();
  }
}

TEST(ExperimentSpecTest, StaleQuickOverrideIsAnError) {
  std::string text = std::string(kExampleSpec) + "  views: {level: 0}\n";
  auto spec = LoadExperimentSpec(WriteSpec("d.yaml", text), RunSize::kFull);
  ASSERT_FALSE(spec.ok());
  EXPECT_NE(spec.status().message().find("quick.views: overrides a key the experiment does not have"), std::string::npos)
      << spec.status().message();
}

TEST(ExperimentSpecTest, StaleDefaultOverrideIsAnErrorAtEverySize) {
  const std::string text = std::string(kExampleSpec) + "default:\n  views: {level: 0}\n";
  const std::string path = WriteSpec("stale_default.yaml", text);
  for (RunSize size : kAllRunSizes) {
    auto spec = LoadExperimentSpec(path, size);
    ASSERT_FALSE(spec.ok()) << ToString(size);
    EXPECT_NE(spec.status().message().find(":18:3: default.views: overrides a key the experiment does not have"),
              std::string::npos)
        << spec.status().message();
  }
}

TEST(ExperimentSpecTest, OversizedFileIsRejectedFromItsSizeBeforeReading) {
  const std::string path = WriteSpec("huge.yaml", kExampleSpec);
  std::filesystem::resize_file(path, 256ull << 20);  // 256 MiB, sparse
  auto spec = LoadExperimentSpec(path, RunSize::kFull);
  std::filesystem::remove(path);
  ASSERT_FALSE(spec.ok());
  EXPECT_EQ(spec.status().code(), StatusCode::kInvalidInput);
  EXPECT_EQ(spec.status().message(), path + ": file is 268435456 bytes, over the limit of 1048576");
}

TEST(ExperimentSpecTest, SecondYamlDocumentIsAnError) {
  auto spec = LoadExperimentSpec(WriteSpec("two_docs.yaml", std::string(kExampleSpec) + "---\nid: other\n"), RunSize::kFull);
  ASSERT_FALSE(spec.ok());
  EXPECT_NE(spec.status().message().find("two_docs.yaml:18:1: a second YAML document"), std::string::npos)
      << spec.status().message();
}

TEST(ExperimentSpecTest, OverlongIdIsRejectedBeforeItNamesAFolder) {
  std::string text = kExampleSpec;
  text.replace(text.find("demo_table"), 10, std::string(300, 'a'));
  auto spec = LoadExperimentSpec(WriteSpec("long_id.yaml", text), RunSize::kFull);
  ASSERT_FALSE(spec.ok());
  EXPECT_NE(spec.status().message().find("long_id.yaml:1:5: id: id is 300 characters long, over the limit of 100"),
            std::string::npos)
      << spec.status().message();
}

TEST(ExperimentSpecTest, DeepNestingIsReportedAsSuch) {
  for (int levels : {70, 500, 5000}) {
    const std::string text = "id: deep\nx: " + std::string(levels, '[') + std::string(levels, ']') + "\n";
    auto spec = LoadExperimentSpec(WriteSpec("deep.yaml", text), RunSize::kFull);
    ASSERT_FALSE(spec.ok()) << levels;
    EXPECT_NE(spec.status().message().find("nesting deeper than 64 levels"), std::string::npos)
        << levels << ": " << spec.status().message();
  }
}

TEST(ExperimentSpecTest, MergeKeyIsReportedAsUnsupported) {
  const std::string text = std::string(kExampleSpec) + "defaults: &d {instances_per_category: 5}\nmore:\n  <<: *d\n";
  auto spec = LoadExperimentSpec(WriteSpec("merge_key.yaml", text), RunSize::kFull);
  ASSERT_FALSE(spec.ok());
  EXPECT_NE(spec.status().message().find("merge_key.yaml:19:3: more.<<: YAML merge keys ('<<') are not supported"),
            std::string::npos)
      << spec.status().message();
}

// paper.tables: a table the paper prints, column by column; the family that lays it out checks the keys.
TEST(ExperimentSpecTest, ReadsPaperTablesColumnByColumn) {
  std::string text = kExampleSpec;
  const std::string tables = R"(  tables:
    - id: table1
      title: "Table I"
      columns:
        - {key: cvfh_n5, header: "CVFH N=5", values: [2, 1, 3]}
        - {key: vfh_n5, values: [1, 1, 2]}
)";
  text.insert(text.find("seed: 7"), tables);
  auto spec = LoadExperimentSpec(WriteSpec("tables.yaml", text), RunSize::kFull);
  ASSERT_TRUE(spec.ok()) << spec.status().message();
  ASSERT_EQ(spec->paper_tables.size(), 1u);
  const PaperTable& t = spec->paper_tables[0];
  EXPECT_EQ(t.id, "table1");
  EXPECT_EQ(t.title, "Table I");
  ASSERT_EQ(t.columns.size(), 2u);
  EXPECT_EQ(t.columns[0].key, "cvfh_n5");
  EXPECT_EQ(t.columns[0].header, "CVFH N=5");
  EXPECT_EQ(t.columns[0].values, (std::vector<double>{2, 1, 3}));
  EXPECT_EQ(t.columns[1].header, "vfh_n5");  // the key where no header is given

  // A duplicate table id is reported at its position.
  const std::string twice = tables + "    - {id: table1, columns: [{key: a, values: [1]}]}\n";
  text = kExampleSpec;
  text.insert(text.find("seed: 7"), twice);
  auto dup = LoadExperimentSpec(WriteSpec("tables_dup.yaml", text), RunSize::kFull);
  ASSERT_FALSE(dup.ok());
  EXPECT_NE(dup.status().message().find("tables_dup.yaml:16:12: "), std::string::npos) << dup.status().message();
  EXPECT_NE(dup.status().message().find("duplicate table id 'table1'"), std::string::npos) << dup.status().message();
}

TEST(ExperimentSpecTest, BadIdAndMissingFileAreClear) {
  std::string text = kExampleSpec;
  text.replace(0, 14, "id: Demo-Table");
  auto spec = LoadExperimentSpec(WriteSpec("e.yaml", text), RunSize::kFull);
  ASSERT_FALSE(spec.ok());
  EXPECT_NE(spec.status().message().find("e.yaml:1:5: id: id must be snake_case"), std::string::npos)
      << spec.status().message();
  auto missing = LoadExperimentSpec("/nonexistent/x.yaml", RunSize::kFull);
  EXPECT_EQ(missing.status().code(), StatusCode::kNotFound);
  EXPECT_EQ(missing.status().message(), "/nonexistent/x.yaml: no such file");
}

}  // namespace
}  // namespace perceptbench::experiments
