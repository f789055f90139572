// report.html's gallery and trial logs (reports/gallery.h): worst first with ties in the family's order,
// thumbnails linking to full-size pictures, a cap with the rest counted, the order stated on the page;
// and "<number> (<number>)" table cells in people's numbers.
#include "reports/gallery.h"

#include <gtest/gtest.h>

#include "reports/html_writer.h"
#include "reports/text_format.h"
#include "tests/reports/sample_report.h"

namespace perceptbench::reports {
namespace {

size_t Occurrences(const std::string& hay, const std::string& needle) {
  size_t n = 0;
  for (size_t p = hay.find(needle); p != std::string::npos; p = hay.find(needle, p + 1)) ++n;
  return n;
}

Gallery PlantedGallery(int items) {
  Gallery g{"recognition", "Scenes", "worst first: most objects wrong", "green: correct", {}};
  for (int i = 0; i < items; ++i) {
    const std::string n = std::to_string(i);
    // Badness 0, 2, 1, 0, 2, 1, ...: items 1 and 4 are the worst, 1 before 4 (plan order).
    g.items.push_back({"scene " + n, "caption " + n, "artifacts/s" + n + "/m.png", "artifacts/s" + n + "/m.thumb.png",
                       double((i * 2) % 3)});
  }
  return g;
}

TEST(GalleryTest, WorstFirstKeepsTheFamilysOrderOnTies) {
  const Gallery g = PlantedGallery(6);
  const auto order = WorstFirst(g);
  ASSERT_EQ(order.size(), 6u);
  std::vector<std::string> titles;
  for (const GalleryItem* item : order) titles.push_back(item->title);
  EXPECT_EQ(titles, (std::vector<std::string>{"scene 1", "scene 4", "scene 2", "scene 5", "scene 0", "scene 3"}));
}

TEST(GalleryTest, ReportShowsThumbnailsLinkingToPicturesWorstFirstUpToTheCap) {
  ExperimentReport r = testing::FullReport();
  r.galleries.push_back(PlantedGallery(static_cast<int>(kGalleryShown) + 5));
  auto html = RenderReportHtml(r, "h");
  ASSERT_TRUE(html.ok()) << html.status().message();
  EXPECT_NE(html->find("<h2 id=\"gallery\">Gallery</h2>"), std::string::npos);
  EXPECT_NE(html->find("href=\"#gallery\""), std::string::npos);
  EXPECT_NE(html->find("Order: worst first: most objects wrong"), std::string::npos);
  EXPECT_EQ(Occurrences(*html, "<figure class=\"thumb\">"), kGalleryShown);
  EXPECT_NE(html->find("<a href=\"artifacts/s1/m.png\"><img alt=\"scene 1\" src=\"artifacts/s1/m.thumb.png\""),
            std::string::npos);
  EXPECT_LT(html->find("artifacts/s1/m.thumb.png"), html->find("artifacts/s4/m.thumb.png"));
  EXPECT_LT(html->find("artifacts/s4/m.thumb.png"), html->find("artifacts/s2/m.thumb.png"));
  EXPECT_NE(html->find("5 more in <code>artifacts/</code>"), std::string::npos);
  // Badness 0 items come last: of those, the five after the cap are not shown.
  EXPECT_EQ(html->find("artifacts/s27/m.thumb.png"), std::string::npos);
  // The page may load its own folder's images, nothing from the network.
  EXPECT_NE(html->find("img-src 'self' data: blob:"), std::string::npos);
  EXPECT_EQ(RenderReportHtml(testing::FullReport(), "h")->find("id=\"gallery\""), std::string::npos);
}

TEST(GalleryTest, TrialLogsAreLinked) {
  ExperimentReport r = testing::FullReport();
  r.trial_logs = {{"scene=01", "artifacts/scene=01-1a2b3c4d/log.txt"}};
  auto html = RenderReportHtml(r, "h");
  ASSERT_TRUE(html.ok());
  EXPECT_NE(html->find("<a href=\"artifacts/scene=01-1a2b3c4d/log.txt\"><code>scene=01</code></a>"), std::string::npos);
  EXPECT_EQ(RenderReportHtml(testing::FullReport(), "h")->find("trial-logs"), std::string::npos);
}

TEST(GalleryTest, NumberPairCellsAreNumbersForPeople) {
  const auto pair = ParseNumberPair("100.00 (37.50)");
  ASSERT_TRUE(pair);
  EXPECT_EQ(pair->first, 100.0);
  EXPECT_EQ(pair->second, 37.5);
  EXPECT_FALSE(ParseNumberPair("100.00"));
  EXPECT_FALSE(ParseNumberPair("26/31 (83.87)"));
  EXPECT_FALSE(ParseNumberPair("1 (2) "));
  ExperimentReport r = testing::FullReport();
  r.tables.push_back({"table2", "Table II", {"classifier", "vosch"}, {{"svm", "100.00 (37.50)"}}});
  auto html = RenderReportHtml(r, "h");
  ASSERT_TRUE(html.ok());
  EXPECT_NE(html->find("<td class=\"num\">100 (37.5)</td>"), std::string::npos);
}

}  // namespace
}  // namespace perceptbench::reports
