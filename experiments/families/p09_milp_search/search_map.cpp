// p09 Fig. 3-style maps: the occupancy grid, each object in its own colour with a circle per
// viewpoint, the start, and the planned route.
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "experiments/families/p09_milp_search/search_family.h"

namespace perceptbench::experiments::p09 {
namespace {

constexpr int kPixelsPerCell = 3;  // 10 cm cells -> 600 x 600 px for the 20 m floor

cv::Scalar ObjectColour(int object) {
  static const cv::Scalar kColours[] = {{230, 25, 75},  {60, 180, 75},  {0, 130, 200},  {245, 130, 48},
                                        {145, 30, 180}, {70, 240, 240}, {240, 50, 230}, {128, 128, 0},
                                        {0, 0, 128},    {170, 110, 40}, {128, 0, 0},    {0, 128, 128}};
  const cv::Scalar& rgb = kColours[object % 12];
  return cv::Scalar(rgb[2], rgb[1], rgb[0]);  // OpenCV draws BGR
}

}  // namespace

std::string DrawSearchMap(const search_worlds::SearchWorld& world, const std::vector<int>& route) {
  const worlds::OccupancyGrid& g = world.grid;
  cv::Mat image(g.height * kPixelsPerCell, g.width * kPixelsPerCell, CV_8UC3, cv::Scalar(255, 255, 255));
  auto pixel = [&](const Eigen::Vector2d& xy) {  // world y up -> image row down
    const Eigen::Vector2d f = (xy - g.origin) / g.resolution_m * kPixelsPerCell;
    return cv::Point(static_cast<int>(f.x()), image.rows - 1 - static_cast<int>(f.y()));
  };
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      if (g.at(ix, iy) == worlds::OccupancyGrid::kFree) continue;
      const int row = image.rows - (iy + 1) * kPixelsPerCell;
      cv::rectangle(image, cv::Rect(ix * kPixelsPerCell, row, kPixelsPerCell, kPixelsPerCell), cv::Scalar(90, 90, 90),
                    cv::FILLED);
    }
  }
  for (size_t v = 0; v < world.viewpoints.size(); ++v) {
    cv::circle(image, pixel(world.viewpoints[v]), 6, ObjectColour(world.viewpoint_object[v]), 2);
  }
  for (size_t o = 0; o < world.objects.size(); ++o) {
    cv::circle(image, pixel(world.objects[o]), 5, ObjectColour(static_cast<int>(o)), cv::FILLED);
  }
  std::vector<cv::Point> path{pixel(world.start)};
  for (int v : route) path.push_back(pixel(world.viewpoints[v]));
  path.push_back(pixel(world.start));
  cv::polylines(image, path, false, cv::Scalar(0, 0, 0), 2);
  for (int v : route) cv::circle(image, pixel(world.viewpoints[v]), 4, cv::Scalar(0, 0, 0), cv::FILLED);
  const cv::Point s = pixel(world.start);
  cv::rectangle(image, cv::Rect(s.x - 6, s.y - 6, 12, 12), cv::Scalar(0, 0, 0), cv::FILLED);
  std::vector<uchar> png;
  cv::imencode(".png", image, png);
  return std::string(png.begin(), png.end());
}

}  // namespace perceptbench::experiments::p09
