#include "reports/csv_writer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/reports/sample_report.h"

namespace perceptbench::reports {
namespace {

using testing::TinyReport;

constexpr const char* kTinyResultsCsv =
    "trial_id,method,status,message,class,predicted,correct,error_deg,time_ms.describe,time_ms.match\n"
    "model=box/view=0,cvfh,ok,,box,box,1,0.3,12.346,0.500\n"
    "model=box/view=1,cvfh,ok,,box,\"mug, tall\",0,1e-07,1000.000,\n"
    "model=box/view=1,vfh,failed,\"empty cloud: \"\"0 points\"\"\",box,,,nan,,\n";

TEST(ResultsCsvTest, ExactText) {
  auto csv = FormatResultsCsv(TinyReport().rows);
  ASSERT_TRUE(csv.ok()) << csv.status().message();
  EXPECT_EQ(*csv, kTinyResultsCsv);
}

TEST(ResultsCsvTest, WithoutTimingsForDeterminismChecks) {
  auto csv = FormatResultsCsv(TinyReport().rows, /*include_timings=*/false);
  ASSERT_TRUE(csv.ok());
  EXPECT_EQ(*csv,
            "trial_id,method,status,message,class,predicted,correct,error_deg\n"
            "model=box/view=0,cvfh,ok,,box,box,1,0.3\n"
            "model=box/view=1,cvfh,ok,,box,\"mug, tall\",0,1e-07\n"
            "model=box/view=1,vfh,failed,\"empty cloud: \"\"0 points\"\"\",box,,,nan\n");
}

TEST(ResultsCsvTest, EmptyRowsGiveHeaderOnly) {
  auto csv = FormatResultsCsv({});
  ASSERT_TRUE(csv.ok());
  EXPECT_EQ(*csv, "trial_id,method,status,message\n");
  auto rows = ParseResultsCsv(*csv, "empty.csv");
  ASSERT_TRUE(rows.ok()) << rows.status().message();
  EXPECT_TRUE(rows->empty());
}

TEST(ResultsCsvTest, RoundTripWithColumns) {
  const ExperimentReport r = TinyReport();
  const ResultsCsvColumns cols = ColumnsOf(r.rows);
  EXPECT_EQ(cols.labels, (std::vector<std::string>{"class", "predicted"}));
  EXPECT_EQ(cols.values, (std::vector<std::string>{"correct", "error_deg"}));
  EXPECT_EQ(cols.timings, (std::vector<std::string>{"describe", "match"}));
  auto rows = ParseResultsCsv(kTinyResultsCsv, "results.csv", &cols);
  ASSERT_TRUE(rows.ok()) << rows.status().message();
  ASSERT_EQ(rows->size(), 3u);
  const ResultRow& c = (*rows)[2];
  EXPECT_EQ(c.trial_id, "model=box/view=1");
  EXPECT_EQ(c.method, "vfh");
  EXPECT_EQ(c.status, RowStatus::kFailed);
  EXPECT_EQ(c.message, "empty cloud: \"0 points\"");
  EXPECT_EQ(c.labels, (std::map<std::string, std::string>{{"class", "box"}}));  // absent predicted stays absent
  ASSERT_EQ(c.values.size(), 1u);
  EXPECT_TRUE(std::isnan(c.values.at("error_deg")));
  EXPECT_TRUE(c.timings_ms.empty());
  EXPECT_EQ((*rows)[1].labels.at("predicted"), "mug, tall");
  EXPECT_DOUBLE_EQ((*rows)[0].timings_ms.at("describe"), 12.346);
  // Rewriting what was read gives the same bytes (merge relies on this).
  auto again = FormatResultsCsv(*rows);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(*again, kTinyResultsCsv);
}

TEST(ResultsCsvTest, InfersKindsWithoutColumns) {
  auto rows = ParseResultsCsv(kTinyResultsCsv, "results.csv");
  ASSERT_TRUE(rows.ok()) << rows.status().message();
  EXPECT_EQ((*rows)[0].labels.at("predicted"), "box");
  EXPECT_EQ((*rows)[0].values.at("correct"), 1.0);
}

TEST(ResultsCsvTest, EmptyLabelValueIsKeptDistinctFromAbsent) {
  ResultRow row;
  row.trial_id = "t";
  row.method = "m";
  row.labels = {{"note", ""}};
  auto csv = FormatResultsCsv({row});
  ASSERT_TRUE(csv.ok());
  EXPECT_EQ(*csv, "trial_id,method,status,message,note\nt,m,ok,,\"\"\n");
  const ResultsCsvColumns cols{{"note"}, {}, {}};
  auto back = ParseResultsCsv(*csv, "r.csv", &cols);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ((*back)[0].labels.at("note"), "");
}

TEST(ResultsCsvTest, RejectsBadRows) {
  ResultRow a;
  a.trial_id = "t1";
  a.method = "m";
  ResultRow dup = a;
  auto s = FormatResultsCsv({a, dup});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().message(), "row 1 (trial 't1', method 'm'): duplicate (trial_id, method)");

  ResultRow reserved = a;
  reserved.labels = {{"status", "x"}};
  EXPECT_EQ(FormatResultsCsv({reserved}).status().message(),
            "row 0 (trial 't1', method 'm'): label key 'status' is a fixed column name");

  ResultRow prefixed = a;
  prefixed.values = {{"time_ms.x", 1}};
  EXPECT_FALSE(FormatResultsCsv({prefixed}).ok());

  ResultRow both1 = a, both2 = a;
  both2.trial_id = "t2";
  both1.labels = {{"k", "v"}};
  both2.values = {{"k", 1}};
  EXPECT_EQ(FormatResultsCsv({both1, both2}).status().message(),
            "key 'k' is used both as a label and a value");

  ResultRow empty_method = a;
  empty_method.method = "";
  EXPECT_FALSE(FormatResultsCsv({empty_method}).ok());
}

TEST(ResultsCsvTest, RejectsMalformedFiles) {
  EXPECT_EQ(ParseResultsCsv("", "r.csv").status().message(), "r.csv: empty file (no header)");
  EXPECT_EQ(ParseResultsCsv("trial,method,status,message\n", "r.csv").status().message(),
            "r.csv:1: column 1 must be 'trial_id'");
  EXPECT_EQ(ParseResultsCsv("trial_id,method,status,message\nt,m,great,\n", "r.csv").status().message(),
            "r.csv: record 1: bad status 'great'");
  EXPECT_EQ(ParseResultsCsv("trial_id,method,status,message\nt,m,ok\n", "r.csv").status().message(),
            "r.csv: record 1: has 3 fields, header has 4");
  const ResultsCsvColumns cols{{}, {"v"}, {}};
  EXPECT_EQ(ParseResultsCsv("trial_id,method,status,message,v\nt,m,ok,,0;5\n", "r.csv", &cols).status().message(),
            "r.csv: record 1: column 'v': not a number: '0;5'");
  EXPECT_EQ(ParseResultsCsv("trial_id,method,status,message,w\nt,m,ok,,1\n", "r.csv", &cols).status().message(),
            "r.csv:1: column 'w' is not in summary.json's columns");
  EXPECT_FALSE(ParseResultsCsv("trial_id,method,status,message\nt,m,ok,\nt,m,ok,\n", "r.csv").ok());  // dup
}

TEST(TableCsvTest, ExactTextAndRoundTrip) {
  const Table t = TinyReport().tables[0];
  auto csv = FormatTableCsv(t);
  ASSERT_TRUE(csv.ok());
  EXPECT_EQ(*csv, "method,accuracy\ncvfh,0.5\nvfh,\"\"\n");
  auto back = ParseTableCsv(*csv, "t.csv");
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->columns, t.columns);
  EXPECT_EQ(back->rows, t.rows);
}

TEST(TableCsvTest, RejectsRaggedRowsAndUnsafeIds) {
  Table t{"ok_id", "", {"a", "b"}, {{"1"}}};
  EXPECT_EQ(FormatTableCsv(t).status().message(), "table 'ok_id': row 0 has 1 cells, expected 2");
  t.rows = {{"1", "2"}};
  t.id = "../escape";
  EXPECT_FALSE(FormatTableCsv(t).ok());
  EXPECT_FALSE(IsSafeFileStem(".hidden"));
  EXPECT_FALSE(IsSafeFileStem("a/b"));
  EXPECT_TRUE(IsSafeFileStem("table_1.fig-2"));
}

}  // namespace
}  // namespace perceptbench::reports
