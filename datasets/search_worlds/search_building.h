// A search world (search_world.h) as a one-room Worlds building (datasets/worlds/building.h) holding
// textured products (datasets/textures/product_texture.h), for rendering the p09 search with a camera
// (issue 23, experiment 5). The paper gives no geometry: every value here is the harness's.
//
// The room is the whole floor (one Room, polygon = the floor rectangle). The occupancy grid's
// occupied cells (outer walls, interior walls, obstacles) become solid boxes of wall_height_m, each
// drawn as its four sides and its top (SurfaceLabel::kWall quads, outward normals), over one floor
// quad. Each candidate object i is a stand (a plain box, label "stand") at objects[i] carrying the
// textured product i of a ProductLibrarySpec{categories, instances = n} (label = its category), at a
// seeded yaw. Frames: world, metres, z up; the grid's xy as in search_world.h.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "datasets/search_worlds/search_world.h"
#include "datasets/textures/product_texture.h"
#include "datasets/worlds/building.h"

namespace perceptbench::search_worlds {

struct SearchBuildingParams {
  // Products: "box" only by default, the library's largest printed surface (a cereal box): at the
  // farthest viewpoint (1.5 m) its front face spans ~70-100 px in a 640 x 480 Kinect-v1 image, room
  // for the >= 10 SIFT inliers identification needs; a can's label would span ~20 px.
  std::vector<std::string> categories = {"box"};
  textures::ProductTextureParams texture;
  double stand_height_m = 0.7;   // a table-height stand under each product (a common table height)
  double stand_side_m = 0.35;    // square footprint, inside the 0.6 m minimum viewpoint radius
  double wall_height_m = 2.5;    // a common room height
  /// Names the bad field.
  Status Validate() const;
};

struct SearchBuilding {
  worlds::Building building;
  std::vector<int> object_of_candidate;   // Building::objects index of candidate i's product
  std::vector<Eigen::Vector3d> centres;   // world centre of candidate i's product (its bounding box)
};

/// The building of `world`; products and yaws drawn from StreamSeed(world.seed, "", "products") and
/// StreamSeed(world.seed, "", "product_yaw"). Errors: invalid params (named), a product that cannot be made.
Result<SearchBuilding> MakeSearchBuilding(const SearchWorld& world, const SearchBuildingParams& params);

/// The occupied cells of `grid` as boxes of cells [x0, x1) x [y0, y1): maximal runs of occupied cells
/// per row, merged with the identical runs of the rows above. Every occupied cell is in exactly one box.
struct CellBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};
std::vector<CellBox> OccupiedBoxes(const worlds::OccupancyGrid& grid);

}  // namespace perceptbench::search_worlds
