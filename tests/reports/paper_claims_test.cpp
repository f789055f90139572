#include "reports/paper_claims.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "reports/csv_writer.h"
#include "reports/file_io.h"
#include "reports/html_writer.h"
#include "tests/reports/sample_report.h"
#include "tests/reports/test_util.h"

namespace perceptbench::reports {
namespace {

using testing::FullReport;
using testing::TempDir;
using testing::TinyReport;

// Two experiments of p01 (given out of order) with the sample's three claims each, one of p03 with one of them,
// and one experiment without claims.
std::vector<ExperimentReport> ThreePaperReports() {
  ExperimentReport a = FullReport(), b = FullReport(), c = FullReport(), none = TinyReport();
  a.id = "p01_table2";
  b.id = "p01_fig5";
  c.id = "p03_field";
  c.claims.resize(1);
  none.id = "p04_fig6";
  none.claims.clear();
  return {a, c, none, b};
}

TEST(PaperClaimsTest, PaperKeyIsTheIdUpToTheFirstUnderscore) {
  EXPECT_EQ(PaperKeyOf("p05_fig6"), "p05");
  EXPECT_EQ(PaperKeyOf("sanity_odometry_baseline"), "sanity");
  EXPECT_EQ(PaperKeyOf("h2h"), "h2h");
}

TEST(PaperClaimsTest, OneTablePerPaperWithEveryClaimSortedByExperiment) {
  const std::map<std::string, Table> tables = PaperClaimTables(ThreePaperReports());
  ASSERT_EQ(tables.size(), 2u);  // p04 has no claim: no table
  const Table& p01 = tables.at("p01");
  EXPECT_EQ(p01.id, "p01_claims");
  ASSERT_EQ(p01.columns.size(), 10u);
  EXPECT_EQ(p01.columns[0], "experiment");
  EXPECT_EQ(p01.columns[4], "verdict");
  ASSERT_EQ(p01.rows.size(), 6u);
  // p01_fig5 sorts before p01_table2; within an experiment the claims keep their order.
  EXPECT_EQ(p01.rows[0][0], "p01_fig5");
  EXPECT_EQ(p01.rows[0][2], "cvfh_beats_vfh");
  EXPECT_EQ(p01.rows[1][2], "esf_beats_cvfh");
  EXPECT_EQ(p01.rows[3][0], "p01_table2");
  EXPECT_EQ(p01.rows[0][4], "confirmed");
  EXPECT_EQ(p01.rows[1][4], "refuted");
  EXPECT_EQ(p01.rows[2][4], "inconclusive");
  EXPECT_EQ(p01.rows[0][6], "16.12903226");  // FormatNumber's 10 significant digits
  EXPECT_EQ(p01.rows[0][7], "1.2345678");
  EXPECT_EQ(p01.rows[0][9], "points");
  EXPECT_EQ(p01.rows[2][6], "");  // no deciding value, no interval
  EXPECT_EQ(p01.rows[2][7], "");
  ASSERT_EQ(tables.at("p03").rows.size(), 1u);
}

TEST(PaperClaimsTest, WritesOneCsvPerPaperAndRemovesStaleOnes) {
  TempDir dir;
  namespace fs = std::filesystem;
  fs::create_directories(fs::path(dir.str()) / "claims");
  ASSERT_TRUE(AtomicWriteText((fs::path(dir.str()) / "claims" / "p09_claims.csv").string(), "stale\n").ok());
  ASSERT_TRUE(AtomicWriteText((fs::path(dir.str()) / "claims" / "notes.txt").string(), "kept\n").ok());
  ASSERT_TRUE(WritePaperClaimTables(dir.str(), ThreePaperReports()).ok());
  EXPECT_FALSE(fs::exists(dir / "claims/p09_claims.csv"));  // no p09 experiment with claims any more
  EXPECT_TRUE(fs::exists(dir / "claims/notes.txt"));
  EXPECT_FALSE(fs::exists(dir / "claims/p04_claims.csv"));
  auto text = ReadText(dir / "claims/p01_claims.csv");
  ASSERT_TRUE(text.ok());
  auto table = ParseTableCsv(*text, "p01_claims.csv");
  ASSERT_TRUE(table.ok()) << table.status().message();
  EXPECT_EQ(table->rows.size(), 6u);
  EXPECT_EQ(table->rows[0][3], "Sec. V: CVFH recognises more objects than VFH (26 vs 21 of 31)");
  EXPECT_TRUE(fs::exists(dir / "claims/p03_claims.csv"));
}

TEST(PaperClaimsTest, IndexFoldsEachPapersClaimsUnderItsTableAndWritesTheCsv) {
  TempDir dir;
  ASSERT_TRUE(WriteIndexHtml(dir.str(), ThreePaperReports()).ok());
  auto html = ReadText(dir / "index.html");
  ASSERT_TRUE(html.ok());
  const size_t p01 = html->find("data-paper-claims=\"p01\"");
  ASSERT_NE(p01, std::string::npos);
  EXPECT_NE(html->find("p01 claims: 6 (2 confirmed, 2 refuted, 2 inconclusive)"), std::string::npos) << *html;
  EXPECT_NE(html->find("href=\"claims/p01_claims.csv\""), std::string::npos);
  EXPECT_NE(html->find("CVFH 26/31 vs VFH 21/31: +16.1 points"), std::string::npos);  // the evidence
  EXPECT_NE(html->find("data-paper-claims=\"p03\""), std::string::npos);
  EXPECT_EQ(html->find("data-paper-claims=\"p04\""), std::string::npos);  // no claims, no section
  // The p01 section comes after p01's dashboard table and before p03's heading.
  EXPECT_LT(html->find("id=\"paper-p01\""), p01);
  EXPECT_LT(p01, html->find("id=\"paper-p03\""));
  EXPECT_TRUE(std::filesystem::exists(dir / "claims/p01_claims.csv"));
}

}  // namespace
}  // namespace perceptbench::reports
