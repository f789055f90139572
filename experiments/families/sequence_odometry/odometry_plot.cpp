// The top-down trajectory and map plots of one (sequence, method) row, drawn with OpenCV, and the
// row's top-down measures (heading error, map distance to the true structure).
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <limits>

#include "experiments/evaluators/trajectory_metrics.h"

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

namespace {

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;
constexpr double kBandLowM = 0.2, kBandHighM = 2.0;  // above the floor: walls and furniture, no floor or ceiling

// The cell of world xy in `grid`; false outside.
bool CellOf(const worlds::OccupancyGrid& grid, const Eigen::Vector3f& p, int* ix, int* iy) {
  *ix = int(std::floor((p.x() - grid.origin.x()) / grid.resolution_m));
  *iy = int(std::floor((p.y() - grid.origin.y()) / grid.resolution_m));
  return *ix >= 0 && *iy >= 0 && *ix < grid.width && *iy < grid.height;
}

double HeadingDeg(const Eigen::Quaterniond& R_world_camera) {
  const Eigen::Vector3d axis = R_world_camera.toRotationMatrix().col(2);  // the optical axis
  return std::atan2(axis.y(), axis.x()) * kDegPerRad;
}

}  // namespace

std::vector<std::pair<size_t, double>> HeadingErrorsDeg(const Trajectory& truth, const Trajectory& estimate) {
  std::vector<std::pair<size_t, double>> out;
  for (const auto& [g, e] : evaluators::AssociateByTimestamp(truth, estimate)) {
    double d = HeadingDeg(estimate[e].rotation) - HeadingDeg(truth[g].rotation);
    d = std::remainder(d, 360.0);
    if (d <= -180.0) d += 360.0;
    out.push_back({g, d});
  }
  return out;
}

std::optional<double> MapRmsToStructureM(const worlds::OccupancyGrid& grid, double floor_z,
                                         const std::vector<Eigen::Vector3f>& points) {
  if (grid.width <= 0 || grid.height <= 0) return std::nullopt;
  // Distance (cells) of every cell to the nearest occupied one: zero pixels of `free` are occupied.
  cv::Mat free(grid.height, grid.width, CV_8U);
  for (int iy = 0; iy < grid.height; ++iy) {
    for (int ix = 0; ix < grid.width; ++ix) free.at<uint8_t>(iy, ix) = grid.at(ix, iy) == worlds::OccupancyGrid::kOccupied ? 0 : 255;
  }
  cv::Mat distance;
  cv::distanceTransform(free, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  double sum_sq = 0.0;
  size_t n = 0;
  for (const Eigen::Vector3f& p : points) {
    const double h = p.z() - floor_z;
    int ix = 0, iy = 0;
    if (h < kBandLowM || h > kBandHighM || !CellOf(grid, p, &ix, &iy)) continue;
    const double d = distance.at<float>(iy, ix) * grid.resolution_m;
    sum_sq += d * d;
    ++n;
  }
  if (n == 0) return std::nullopt;
  return std::sqrt(sum_sq / double(n));
}

Result<std::string> MapPlotPng(const worlds::OccupancyGrid& grid, double floor_z,
                               const std::vector<Eigen::Vector3f>& points,
                               const std::vector<std::array<uint8_t, 3>>& colors, int size_px) {
  if (grid.width <= 0 || grid.height <= 0) return InvalidInput("map plot: the floor's occupancy grid is empty");
  cv::Mat cells(grid.height, grid.width, CV_8UC3);
  for (int iy = 0; iy < grid.height; ++iy) {
    for (int ix = 0; ix < grid.width; ++ix) {
      const uint8_t grey = grid.at(ix, iy) == worlds::OccupancyGrid::kOccupied ? 200 : 245;
      cells.at<cv::Vec3b>(grid.height - 1 - iy, ix) = cv::Vec3b(grey, grey, grey);
    }
  }
  // Per cell the highest point below the band's top (the ceiling left out), in its colour (black without).
  std::vector<float> top(size_t(grid.width) * grid.height, -std::numeric_limits<float>::infinity());
  for (size_t i = 0; i < points.size(); ++i) {
    int ix = 0, iy = 0;
    if (points[i].z() - floor_z > kBandHighM || !CellOf(grid, points[i], &ix, &iy)) continue;
    float& z = top[size_t(iy) * grid.width + ix];
    if (points[i].z() <= z) continue;
    z = points[i].z();
    const std::array<uint8_t, 3> rgb = i < colors.size() ? colors[i] : std::array<uint8_t, 3>{0, 0, 0};
    cells.at<cv::Vec3b>(grid.height - 1 - iy, ix) = cv::Vec3b(rgb[2], rgb[1], rgb[0]);  // BGR
  }
  const double scale = double(size_px) / std::max(grid.width, grid.height);
  cv::Mat plot;
  cv::resize(cells, plot,
             cv::Size(std::max(1, int(std::lround(grid.width * scale))), std::max(1, int(std::lround(grid.height * scale)))),
             0, 0, cv::INTER_NEAREST);
  std::vector<uchar> bytes;
  if (!cv::imencode(".png", plot, bytes)) return InternalError("map plot: PNG encoding failed");
  return std::string(bytes.begin(), bytes.end());
}

}  // namespace perceptbench::experiments::odometry
