// p09's simulated search worlds: seeded, the issue's values (spacing, viewpoint radii, free cells),
// grid travel times, and the errors for impossible placements.
#include "datasets/search_worlds/search_world.h"

#include <gtest/gtest.h>

#include <cmath>

namespace perceptbench::search_worlds {
namespace {

TEST(SearchWorldTest, SameSeedSameWorldAndTheIssuesGeometry) {
  SearchWorldParams p;
  p.num_objects = 7;
  p.viewpoints_per_object = 5;
  for (uint64_t seed : {1ull, 2ull, 3ull}) {
    Result<SearchWorld> a = MakeSearchWorld(p, seed), b = MakeSearchWorld(p, seed);
    ASSERT_TRUE(a.ok()) << a.status().message();
    ASSERT_TRUE(b.ok());
    EXPECT_EQ(a->travel_s, b->travel_s);
    EXPECT_EQ(a->grid.cells, b->grid.cells);
    ASSERT_EQ(a->objects.size(), 7u);
    ASSERT_EQ(a->viewpoints.size(), 35u);
    for (size_t i = 0; i < a->objects.size(); ++i) {
      for (size_t j = i + 1; j < a->objects.size(); ++j) EXPECT_GE((a->objects[i] - a->objects[j]).norm(), 2.0);
    }
    for (size_t v = 0; v < a->viewpoints.size(); ++v) {
      const double r = (a->viewpoints[v] - a->objects[a->viewpoint_object[v]]).norm();
      EXPECT_GE(r, 0.6 - 1e-9);
      EXPECT_LE(r, 1.5 + 1e-9);
      int ix = 0, iy = 0;
      ASSERT_TRUE(a->grid.CellOf(a->viewpoints[v], &ix, &iy));
      EXPECT_EQ(a->grid.at(ix, iy), worlds::OccupancyGrid::kFree);
    }
  }
  EXPECT_NE(MakeSearchWorld(p, 1)->travel_s, MakeSearchWorld(p, 2)->travel_s);
}

TEST(SearchWorldTest, TravelTimesAreGridPathsAtTheSpeed) {
  SearchWorldParams p;
  Result<SearchWorld> w = MakeSearchWorld(p, 11);
  ASSERT_TRUE(w.ok());
  std::vector<Eigen::Vector2d> locations{w->start};
  locations.insert(locations.end(), w->viewpoints.begin(), w->viewpoints.end());
  const int l = w->num_locations();
  for (int a = 0; a < l; ++a) {
    EXPECT_EQ(w->travel_s[a * l + a], 0.0);
    for (int b = 0; b < l; ++b) {
      const double t = w->travel_s[a * l + b];
      ASSERT_TRUE(std::isfinite(t));  // every viewpoint is reachable from the start
      EXPECT_NEAR(t, w->travel_s[b * l + a], 1e-9);
      // Never shorter than the straight line between the cell centres (one cell of slack each end).
      EXPECT_GE(t, ((locations[a] - locations[b]).norm() - 2 * p.resolution_m * std::sqrt(2.0)) / p.speed_m_s);
    }
  }
}

TEST(SearchWorldTest, GridDistancesGoAroundAWall) {
  worlds::OccupancyGrid grid;
  grid.resolution_m = 1.0;
  grid.width = 5;
  grid.height = 5;
  grid.cells.assign(25, worlds::OccupancyGrid::kFree);
  for (int y = 0; y < 4; ++y) grid.at(2, y) = worlds::OccupancyGrid::kOccupied;  // wall with a gap at y = 4
  const std::vector<double> d = GridDistances(grid, 0, 0);
  EXPECT_DOUBLE_EQ(d[0 * 5 + 1], 1.0);
  EXPECT_TRUE(std::isinf(d[0 * 5 + 2]));
  // (0,0) -> (4,0): up to the gap and back down: 3 straight + 2 diagonal-ish steps, longer than 4.
  EXPECT_GT(d[0 * 5 + 4], 8.0);
}

TEST(SearchWorldTest, ImpossibleSpacingAndBadParamsNameTheKey) {
  SearchWorldParams p;
  p.num_objects = 200;
  p.max_tries = 200;
  Result<SearchWorld> w = MakeSearchWorld(p, 1);
  ASSERT_FALSE(w.ok());
  EXPECT_EQ(w.status().code(), StatusCode::kInvalidInput);
  EXPECT_EQ(w.status().message().rfind("min_object_spacing_m", 0), 0u) << w.status().message();
  p = SearchWorldParams{};
  p.viewpoints_per_object = 0;
  EXPECT_EQ(MakeSearchWorld(p, 1).status().message().rfind("viewpoints_per_object", 0), 0u);
  p = SearchWorldParams{};
  p.num_objects = 0;
  EXPECT_EQ(MakeSearchWorld(p, 1).status().message().rfind("num_objects", 0), 0u);
}

TEST(SearchWorldTest, LayoutCheckAgreesWithMakeSearchWorldAtTheSpacingMargin) {
  // Spacings from easy to impossible for 7 objects on the 20 x 20 m floor: some seeds lay out, some
  // do not, and the cheap check gives MakeSearchWorld's verdict for each.
  SearchWorldParams p;
  p.num_objects = 7;
  p.viewpoints_per_object = 1;
  p.max_tries = 100;
  int laid_out = 0, refused = 0;
  for (double spacing : {4.0, 5.0, 6.0, 7.0, 8.0}) {
    p.min_object_spacing_m = spacing;
    for (uint64_t seed = 0; seed < 8; ++seed) {
      const Status check = CheckSearchWorldLayout(p, seed);
      const Result<SearchWorld> world = MakeSearchWorld(p, seed);
      const bool made = world.ok() || world.status().code() != StatusCode::kInvalidInput;
      EXPECT_EQ(check.ok(), made) << "spacing " << spacing << " seed " << seed << ": " << check.message();
      (check.ok() ? laid_out : refused)++;
      if (!check.ok()) EXPECT_EQ(check.message(), world.status().message());
    }
  }
  EXPECT_GT(laid_out, 0);
  EXPECT_GT(refused, 0);
}

TEST(SearchWorldTest, AnObjectWithoutAReachableViewpointNamesTheSeed) {
  SearchWorldParams p;
  p.num_objects = 1;
  p.viewpoint_min_radius_m = 30.0;  // every viewpoint falls outside the floor
  p.viewpoint_max_radius_m = 31.0;
  p.max_tries = 20;
  Result<SearchWorld> w = MakeSearchWorld(p, 5);
  ASSERT_FALSE(w.ok());
  EXPECT_EQ(w.status().code(), StatusCode::kUnavailable);
  EXPECT_NE(w.status().message().find("world seed 5"), std::string::npos) << w.status().message();
}

}  // namespace
}  // namespace perceptbench::search_worlds
