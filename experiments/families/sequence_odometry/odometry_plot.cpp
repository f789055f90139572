// The top-down trajectory plot of one (sequence, method) row, drawn with OpenCV.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "datasets/worlds/occupancy_grid.h"
#include "experiments/families/sequence_odometry/odometry_family.h"

namespace perceptbench::experiments::odometry {
namespace {

/// World xy -> plot pixel: the grid's cells scaled by `scale` pixels, y up (row 0 is the highest y).
struct PlotFrame {
  Eigen::Vector2d origin;
  double resolution_m = 0.05, scale = 1.0;
  int height_px = 0;
  cv::Point ToPixel(const Eigen::Vector3d& p) const {
    const double u = (p.x() - origin.x()) / resolution_m * scale;
    const double v = height_px - (p.y() - origin.y()) / resolution_m * scale;
    return cv::Point(int(std::lround(u)), int(std::lround(v)));
  }
};

std::vector<cv::Point> Pixels(const Trajectory& t, const PlotFrame& frame) {
  std::vector<cv::Point> out;
  out.reserve(t.size());
  for (const auto& pose : t) out.push_back(frame.ToPixel(pose.translation));
  return out;
}

}  // namespace

Result<std::string> TrajectoryPlotPng(const worlds::Building& building, int floor, const Trajectory& truth,
                                      const Trajectory& estimate, int size_px) {
  const worlds::OccupancyGrid grid = worlds::MakeOccupancyGrid(building, floor);
  if (grid.width <= 0 || grid.height <= 0) return InvalidInput("plot: the floor's occupancy grid is empty");
  PlotFrame frame{grid.origin, grid.resolution_m, double(size_px) / std::max(grid.width, grid.height), 0};
  const int width_px = std::max(1, int(std::lround(grid.width * frame.scale)));
  frame.height_px = std::max(1, int(std::lround(grid.height * frame.scale)));
  cv::Mat cells(grid.height, grid.width, CV_8UC3);
  for (int iy = 0; iy < grid.height; ++iy) {
    for (int ix = 0; ix < grid.width; ++ix) {
      const int8_t c = grid.at(ix, iy);
      const uint8_t grey = c == worlds::OccupancyGrid::kFree ? 255 : c == worlds::OccupancyGrid::kOccupied ? 0 : 190;
      cells.at<cv::Vec3b>(grid.height - 1 - iy, ix) = cv::Vec3b(grey, grey, grey);
    }
  }
  cv::Mat plot;
  cv::resize(cells, plot, cv::Size(width_px, frame.height_px), 0, 0, cv::INTER_NEAREST);
  const int thickness = std::max(1, size_px / 320);
  const std::vector<std::vector<cv::Point>> truth_line = {Pixels(truth, frame)};
  const std::vector<std::vector<cv::Point>> estimate_line = {Pixels(estimate, frame)};
  cv::polylines(plot, truth_line, false, cv::Scalar(0, 160, 0), thickness, cv::LINE_AA);  // BGR green
  cv::polylines(plot, estimate_line, false, cv::Scalar(0, 0, 220), thickness, cv::LINE_AA);  // red
  if (!truth.empty()) {
    cv::circle(plot, frame.ToPixel(truth.front().translation), 4 * thickness, cv::Scalar(200, 0, 0), thickness,
               cv::LINE_AA);  // blue: the start
  }
  std::vector<uchar> bytes;
  if (!cv::imencode(".png", plot, bytes)) return InternalError("plot: PNG encoding failed");
  return std::string(bytes.begin(), bytes.end());
}

}  // namespace perceptbench::experiments::odometry
