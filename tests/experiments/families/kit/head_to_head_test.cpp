// Head-to-head comparisons (experiments/families/kit/head_to_head.h) over hand-made rows whose paired
// tests have known values (McNemar b = 10, c = 2: p = 158 / 4096; Hollander & Wolfe's differences:
// Wilcoxon W+ = 40, W- = 5, exact p = 20 / 512).
#include "experiments/families/kit/head_to_head.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace perceptbench::experiments::kit {
namespace {

struct H2hFixture {
  RowSchema schema;
  std::vector<reports::ResultRow> rows;
};

reports::ResultRow H2hRow(const std::string& trial, const std::string& method, const std::string& truth,
                          double correct, double error) {
  reports::ResultRow r;
  r.trial_id = trial;
  r.method = method;
  r.labels["truth"] = truth;
  r.values["correct"] = correct;
  r.values["rot_err_deg"] = error;
  return r;
}

// 14 paired trials of methods a, b, c (c answers like a); trials 0-6 are mugs, 7-13 boxes. a is right
// on 0-9 and 12-13, b on 10-13. a's error exceeds b's by Hollander & Wolfe's differences on trials
// 0-8 and equals it after. Trial 14 has no row of b, trial 15 a skipped row of c: neither is paired.
H2hFixture MakeH2hFixture() {
  H2hFixture f;
  f.schema.Label("truth", "true class");
  f.schema.Value("correct", "", "1 when right");
  f.schema.Value("rot_err_deg", "deg", "rotation error");
  const std::vector<double> hw = {0.952, -0.147, 1.022, 0.43, 0.62, 0.59, 0.49, -0.08, 0.01};
  for (int i = 0; i < 14; ++i) {
    const std::string trial = "t=" + std::to_string(100 + i);
    const std::string truth = i < 7 ? "mug" : "box";
    const double a_correct = (i < 10 || i >= 12) ? 1 : 0, b_correct = i >= 10 ? 1 : 0;
    const double b_error = 10.0, a_error = b_error + (i < 9 ? hw[i] : 0.0);
    f.rows.push_back(H2hRow(trial, "a", truth, a_correct, a_error));
    f.rows.push_back(H2hRow(trial, "b", truth, b_correct, b_error));
    f.rows.push_back(H2hRow(trial, "c", truth, a_correct, a_error));
  }
  f.rows.push_back(H2hRow("t=114", "a", "mug", 1, 1));
  f.rows.push_back(H2hRow("t=114", "c", "mug", 1, 1));
  for (const char* m : {"a", "b", "c"}) f.rows.push_back(H2hRow("t=115", m, "mug", 0, 1));
  f.rows.back().status = reports::RowStatus::kSkipped;
  return f;
}

HeadToHeadSpec H2hSpec() {
  HeadToHeadSpec s;
  s.correct = "correct";
  s.errors = {"rot_err_deg"};
  s.class_label = "truth";
  return s;
}

const reports::PairedTest& H2hFindTest(const reports::HeadToHead& h, const std::string& quantity, const std::string& a,
                                    const std::string& b) {
  for (const auto& t : h.tests) {
    if (t.quantity == quantity && t.method_a == a && t.method_b == b) return t;
  }
  ADD_FAILURE() << "no test " << quantity << " " << a << " vs " << b;
  return h.tests.front();
}

TEST(HeadToHeadTest, PairsTrialsAndSummarisesEachMethod) {
  const H2hFixture f = MakeH2hFixture();
  auto h = BuildHeadToHead(H2hSpec(), f.rows, &f.schema);
  ASSERT_TRUE(h.ok()) << h.status().message();
  EXPECT_EQ(h->methods, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(h->trials, 14);
  ASSERT_EQ(h->summary.size(), 3u);
  EXPECT_NEAR(*h->summary[0].accuracy, 12.0 / 14, 1e-12);
  EXPECT_NEAR(*h->summary[1].accuracy, 4.0 / 14, 1e-12);
  EXPECT_LT(*h->summary[0].accuracy_low, 12.0 / 14);
  EXPECT_GT(*h->summary[0].accuracy_high, 12.0 / 14);
  EXPECT_NEAR(*h->summary[1].median_errors[0], 10.0, 1e-12);
  EXPECT_EQ(h->error_units, (std::vector<std::string>{"deg"}));
}

TEST(HeadToHeadTest, McNemarAndWilcoxonWithHolmOverThePairs) {
  const H2hFixture f = MakeH2hFixture();
  auto h = BuildHeadToHead(H2hSpec(), f.rows, &f.schema);
  ASSERT_TRUE(h.ok()) << h.status().message();
  ASSERT_EQ(h->tests.size(), 6u);  // 3 pairs x (correct, rot_err_deg)
  const auto& ab = H2hFindTest(*h, "correct", "a", "b");
  EXPECT_EQ(ab.test, "McNemar exact");
  EXPECT_DOUBLE_EQ(ab.stat_a, 10);
  EXPECT_DOUBLE_EQ(ab.stat_b, 2);
  EXPECT_NEAR(ab.p, 0.03857421875, 1e-12);
  // Holm over p = (0.0386, 1, 0.0386): the two small ones times 3, then the running maximum.
  EXPECT_NEAR(ab.p_holm, 3 * 0.03857421875, 1e-12);
  EXPECT_EQ(ab.favours, "");  // not significant after the correction
  EXPECT_DOUBLE_EQ(H2hFindTest(*h, "correct", "a", "c").p, 1.0);
  const auto& error_ab = H2hFindTest(*h, "rot_err_deg", "a", "b");
  EXPECT_EQ(error_ab.test, "Wilcoxon signed-rank exact");
  EXPECT_EQ(error_ab.pairs, 9);  // zero differences dropped
  EXPECT_DOUBLE_EQ(error_ab.stat_a, 40);
  EXPECT_DOUBLE_EQ(error_ab.stat_b, 5);
  EXPECT_NEAR(error_ab.p, 0.0390625, 1e-12);
  EXPECT_EQ(error_ab.effect_unit, "deg");
  EXPECT_NEAR(error_ab.effect, 0.005, 1e-9);  // median of 14 differences, 5 of them zero
}

TEST(HeadToHeadTest, TwoMethodsNeedNoCorrectionAndNameTheBetterOne) {
  const H2hFixture f = MakeH2hFixture();
  HeadToHeadSpec spec = H2hSpec();
  spec.methods = {"b", "a"};
  auto h = BuildHeadToHead(spec, f.rows, &f.schema);
  ASSERT_TRUE(h.ok()) << h.status().message();
  ASSERT_EQ(h->tests.size(), 2u);
  EXPECT_EQ(h->tests[0].method_a, "b");
  EXPECT_DOUBLE_EQ(h->tests[0].p_holm, h->tests[0].p);
  EXPECT_EQ(h->tests[0].favours, "a");  // a is right more often (p = 0.0386)
  EXPECT_EQ(h->tests[1].favours, "b");  // b's errors are the smaller (p = 0.0391)
}

TEST(HeadToHeadTest, PerClassRows) {
  const H2hFixture f = MakeH2hFixture();
  auto h = BuildHeadToHead(H2hSpec(), f.rows, &f.schema);
  ASSERT_TRUE(h.ok()) << h.status().message();
  EXPECT_EQ(h->quantities, (std::vector<std::string>{"accuracy", "median rot_err_deg"}));
  ASSERT_EQ(h->classes.size(), 2u);
  EXPECT_EQ(h->classes[0].label, "box");  // sorted
  EXPECT_EQ(h->classes[0].trials, 7);
  EXPECT_NEAR(*h->classes[0].values[0][0], 5.0 / 7, 1e-12);  // a on boxes
  EXPECT_NEAR(*h->classes[0].values[0][1], 4.0 / 7, 1e-12);  // b on boxes
  EXPECT_NEAR(*h->classes[1].values[0][0], 1.0, 1e-12);      // a on mugs
  EXPECT_NEAR(*h->classes[1].values[0][1], 0.0, 1e-12);      // b on mugs
  const auto tables = HeadToHeadTables(*h);
  ASSERT_EQ(tables.size(), 3u);
  EXPECT_EQ(tables[1].id, "head_to_head_classes");
  EXPECT_EQ(tables[1].columns[2], "accuracy/a");
  EXPECT_EQ(tables[2].columns[9], "p");
}

TEST(HeadToHeadTest, FailedRowCountsAsWrong) {
  RowSchema schema;
  schema.Value("correct", "", "1 when right");
  std::vector<reports::ResultRow> rows;
  for (int i = 0; i < 4; ++i) {
    for (const char* m : {"x", "y"}) {
      reports::ResultRow r;
      r.trial_id = "t=" + std::to_string(i);
      r.method = m;
      r.values["correct"] = 1;
      if (i == 0 && std::string(m) == "y") {
        r.status = reports::RowStatus::kFailed;
        r.values.clear();
      }
      rows.push_back(r);
    }
  }
  HeadToHeadSpec spec;
  spec.correct = "correct";
  auto h = BuildHeadToHead(spec, rows, &schema);
  ASSERT_TRUE(h.ok()) << h.status().message();
  EXPECT_EQ(h->trials, 4);
  EXPECT_NEAR(*h->summary[1].accuracy, 0.75, 1e-12);
  EXPECT_DOUBLE_EQ(h->tests[0].stat_a, 1);  // only x right on trial 0
}

TEST(HeadToHeadTest, FieldsAreCheckedAgainstTheSchema) {
  auto node = ConfigNode::LoadString("head_to_head: {correct: correct, errors: [nope], class: truth}\n", "h.yaml");
  ASSERT_TRUE(node.ok());
  HeadToHeadSpec spec = H2hSpec();
  spec.errors = {"nope"};
  spec.node = node->Child("head_to_head").value();
  const H2hFixture f = MakeH2hFixture();
  const Status s = CheckHeadToHeadFields(spec, &f.schema);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("h.yaml:1:"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("'nope' is not a value field"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("correct, rot_err_deg"), std::string::npos) << s.message();
  spec.errors = {"rot_err_deg"};
  EXPECT_TRUE(CheckHeadToHeadFields(spec, &f.schema).ok());
  spec.class_label = "correct";  // a value, not a label
  EXPECT_FALSE(CheckHeadToHeadFields(spec, &f.schema).ok());
  EXPECT_FALSE(CheckHeadToHeadFields(spec, nullptr).ok());
}

TEST(HeadToHeadTest, UnknownMethodIsAnErrorListingTheRows) {
  auto node = ConfigNode::LoadString("head_to_head: {correct: correct, methods: [a, zz]}\n", "h.yaml");
  ASSERT_TRUE(node.ok());
  HeadToHeadSpec spec = H2hSpec();
  spec.methods = {"a", "zz"};
  spec.node = node->Child("head_to_head").value();
  const H2hFixture f = MakeH2hFixture();
  auto h = BuildHeadToHead(spec, f.rows, &f.schema);
  ASSERT_FALSE(h.ok());
  EXPECT_NE(h.status().message().find("no rows for method 'zz' (the rows have: a, b, c)"), std::string::npos)
      << h.status().message();
}

}  // namespace
}  // namespace perceptbench::experiments::kit
