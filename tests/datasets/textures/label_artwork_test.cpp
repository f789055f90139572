#include "datasets/textures/label_artwork.h"

#include <gtest/gtest.h>

#include <set>

namespace perceptbench::textures {
namespace {

TEST(LabelArtworkTest, IsAPureFunctionOfStyleSizeAndSeed) {
  auto a = MakeLabelArtwork(ArtworkStyle::kRich, 320, 200, 7);
  auto b = MakeLabelArtwork(ArtworkStyle::kRich, 320, 200, 7);
  auto c = MakeLabelArtwork(ArtworkStyle::kRich, 320, 200, 8);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  EXPECT_EQ(a->width, 320);
  EXPECT_EQ(a->height, 200);
  EXPECT_EQ(a->data, b->data);
  long differing = 0;
  for (size_t i = 0; i < a->data.size(); ++i) differing += a->data[i] != c->data[i];
  EXPECT_GT(differing, long(a->data.size() / 4)) << "another seed draws another design";
}

TEST(LabelArtworkTest, RichIsEdgeRichAndMinimalHasFewEdges) {
  double rich_min = 1, minimal_max = 0;
  for (uint64_t seed = 0; seed < 20; ++seed) {
    auto rich = MakeLabelArtwork(ArtworkStyle::kRich, 512, 384, seed);
    auto minimal = MakeLabelArtwork(ArtworkStyle::kMinimal, 512, 384, seed);
    ASSERT_TRUE(rich.ok() && minimal.ok());
    rich_min = std::min(rich_min, EdgePixelFraction(*rich));
    minimal_max = std::max(minimal_max, EdgePixelFraction(*minimal));
    std::set<uint32_t> colours;
    for (size_t i = 0; i < minimal->data.size(); i += 3) {
      colours.insert(minimal->data[i] << 16 | minimal->data[i + 1] << 8 | minimal->data[i + 2]);
    }
    EXPECT_LE(colours.size(), 2u) << "minimal: a base colour and at most one band";
  }
  // One full-width band has 2 edge rows of 512 px in 512 x 384 (0.52%).
  RecordProperty("rich_min", std::to_string(rich_min));
  RecordProperty("minimal_max", std::to_string(minimal_max));
  EXPECT_LT(minimal_max, 0.008);
  EXPECT_GT(rich_min, 0.015);
}

TEST(LabelArtworkTest, DenseAddsSmallPrintToTheRichDesign) {
  int denser = 0;
  for (uint64_t seed = 0; seed < 10; ++seed) {
    auto rich = MakeLabelArtwork(ArtworkStyle::kRich, 512, 384, seed);
    auto dense = MakeLabelArtwork(ArtworkStyle::kDense, 512, 384, seed);
    auto again = MakeLabelArtwork(ArtworkStyle::kDense, 512, 384, seed);
    ASSERT_TRUE(rich.ok() && dense.ok() && again.ok());
    EXPECT_EQ(dense->data, again->data) << "a pure function of its arguments";
    denser += EdgePixelFraction(*dense) > 1.3 * EdgePixelFraction(*rich);
  }
  EXPECT_EQ(denser, 10) << "the small print adds at least 30 % more edge pixels to every design";
}

// p07 Fig. 7's flavours: the panel (a third of the width, a fifth of the height, lower middle) is the
// only difference from the plain artwork, and two flavours differ inside it.
TEST(LabelArtworkTest, FlavourPanelChangesOnlyItsRectangle) {
  const int w = 300, h = 200;
  const RgbImage plain = MakeLabelArtwork(ArtworkStyle::kRich, w, h, 17).value();
  EXPECT_EQ(MakeFlavouredArtwork(ArtworkStyle::kRich, w, h, 17, 0).value().data, plain.data) << "0 = no panel";
  const RgbImage a = MakeFlavouredArtwork(ArtworkStyle::kRich, w, h, 17, 5).value();
  const RgbImage b = MakeFlavouredArtwork(ArtworkStyle::kRich, w, h, 17, 6).value();
  int inside_changed = 0, flavours_differ = 0;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const bool inside = u >= w / 3 && u < w / 3 + w / 3 && v >= h * 3 / 5 && v < h * 3 / 5 + h / 5;
      for (int c = 0; c < 3; ++c) {
        if (!inside) {
          ASSERT_EQ(a.at(u, v, c), plain.at(u, v, c)) << "outside the panel at " << u << "," << v;
        } else {
          inside_changed += a.at(u, v, c) != plain.at(u, v, c);
          flavours_differ += a.at(u, v, c) != b.at(u, v, c);
        }
      }
    }
  }
  EXPECT_GT(inside_changed, 100);
  EXPECT_GT(flavours_differ, 100);
}

TEST(LabelArtworkTest, SizeOutOfRangeIsAnErrorNamingIt) {
  auto small = MakeLabelArtwork(ArtworkStyle::kRich, 4, 100, 1);
  ASSERT_FALSE(small.ok());
  EXPECT_NE(small.status().message().find("4x100"), std::string::npos) << small.status().message();
  EXPECT_FALSE(MakeLabelArtwork(ArtworkStyle::kMinimal, 100, 9000, 1).ok());
  EXPECT_TRUE(MakeLabelArtwork(ArtworkStyle::kRich, 8, 8, 1).ok()) << "tiny but valid";
}

}  // namespace
}  // namespace perceptbench::textures
