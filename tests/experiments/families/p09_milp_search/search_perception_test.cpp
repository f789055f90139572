// Mode perception of p09_milp_search: the rendered detector identifies a product it faces from close
// by, threads that share a world's viewpoints give the one-thread counts, and drawn executions of a
// route follow the camera's odds.
#include "experiments/families/p09_milp_search/search_perception.h"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "experiments/runner/worker_context.h"

namespace perceptbench::experiments::p09 {
namespace {

// A free 10 x 10 m floor with two objects 4 m apart, four viewpoints around each at 0.8 m
// (bearings 0, 90, 180, 270 degrees).
search_worlds::SearchWorld OpenFloorWorld() {
  search_worlds::SearchWorld w;
  w.seed = 11;
  w.grid.resolution_m = 0.1;
  w.grid.width = w.grid.height = 100;
  w.grid.cells.assign(100 * 100, worlds::OccupancyGrid::kFree);
  w.start = {1, 1};
  w.objects = {{3, 5}, {7, 5}};
  for (int o = 0; o < 2; ++o) {
    for (int k = 0; k < 4; ++k) {
      const double a = k * 3.14159265358979323846 / 2;
      w.viewpoints.push_back(w.objects[o] + 0.8 * Eigen::Vector2d(std::cos(a), std::sin(a)));
      w.viewpoint_object.push_back(o);
    }
  }
  return w;
}

PerceptionParams FewViews() {
  PerceptionParams p;
  p.views_per_viewpoint = 2;
  return p;
}

TEST(P09PerceptionTest, AProductSeenFromCloseByIsIdentifiedAndNothingElseIs) {
  const search_worlds::SearchWorld world = OpenFloorWorld();
  PerceptionParams p = FewViews();
  p.jitter_position_m = p.jitter_yaw_deg = p.jitter_pitch_deg = 0;
  PerceptionCache cache;
  WorkerContext context(0);
  auto seen = cache.Get(world, search_worlds::SearchBuildingParams(), p, 3, "open_floor", context);
  ASSERT_TRUE(seen.ok()) << seen.status().message();
  const WorldPerception& w = **seen;
  ASSERT_EQ(w.successes.size(), 8u);
  int identified = 0, false_ids = 0;
  for (size_t v = 0; v < 8; ++v) {
    EXPECT_EQ(w.candidates[v], 2) << "viewpoint " << v << ": the target's colours are in every view";
    identified += w.successes[v] == 2 ? 1 : 0;
    false_ids += w.false_ids[v];
  }
  // A box shows a broad face to at least two of four bearings; a narrow side may fail.
  EXPECT_GE(identified, 4);
  EXPECT_EQ(false_ids, 0);
}

TEST(P09PerceptionTest, ThreadsSharingAWorldGiveTheOneThreadCounts) {
  const search_worlds::SearchWorld world = OpenFloorWorld();
  const PerceptionParams p = FewViews();
  PerceptionCache alone;
  WorkerContext context(0);
  auto one = alone.Get(world, search_worlds::SearchBuildingParams(), p, 3, "open_floor", context);
  ASSERT_TRUE(one.ok()) << one.status().message();
  PerceptionCache shared;
  Result<std::shared_ptr<const WorldPerception>> a = Unavailable("not run"), b = Unavailable("not run");
  std::thread t1([&] {
    WorkerContext c(1);
    a = shared.Get(world, search_worlds::SearchBuildingParams(), p, 3, "open_floor", c);
  });
  std::thread t2([&] {
    WorkerContext c(2);
    b = shared.Get(world, search_worlds::SearchBuildingParams(), p, 3, "open_floor", c);
  });
  t1.join();
  t2.join();
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->get(), b->get()) << "one perception per world";
  EXPECT_EQ((*a)->successes, (*one)->successes);
  EXPECT_EQ((*a)->candidates, (*one)->candidates);
  EXPECT_EQ((*a)->false_ids, (*one)->false_ids);
}

TEST(P09PerceptionTest, DrawnExecutionsFollowTheOdds) {
  WorldPerception w;
  w.views = 20;
  w.successes = {20, 0, 10, 10};
  w.candidates = w.false_ids = {0, 0, 0, 0};
  const Execution certain = ExecuteRoute({0}, w, 500, 1);
  EXPECT_EQ(certain.found_mean, 1.0);
  EXPECT_EQ(certain.found_sd, 0.0);
  EXPECT_EQ(certain.all_found, 1.0);
  const Execution never = ExecuteRoute({1, 0}, w, 500, 1);
  EXPECT_EQ(never.found_mean, 1.0);
  EXPECT_EQ(never.all_found, 0.0);
  EXPECT_EQ(never.found_expected, 1.0);
  // Two viewpoints at p = 0.5: found ~ Binomial(2, 0.5), mean 1, sd 0.707; 4000 draws put the mean
  // within 0.05 (4.5 standard errors).
  const Execution half = ExecuteRoute({2, 3}, w, 4000, 7);
  EXPECT_NEAR(half.found_mean, 1.0, 0.05);
  EXPECT_NEAR(half.found_sd, std::sqrt(0.5), 0.05);
  EXPECT_NEAR(half.all_found, 0.25, 0.03);
  EXPECT_EQ(half.p_route_mean, 0.5);
  // Common draws: the same seed gives the same outcome of a viewpoint whatever the rest of the route.
  const Execution a = ExecuteRoute({2}, w, 1000, 9), b = ExecuteRoute({2, 1}, w, 1000, 9);
  EXPECT_EQ(a.found_mean, b.found_mean);
}

}  // namespace
}  // namespace perceptbench::experiments::p09
