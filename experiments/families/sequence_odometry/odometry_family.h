// Internals of the "sequence_odometry" family (sequence_odometry.h): its params and planned sequences,
// its row schema, the trajectory plot and the report, shared by the params reader
// (odometry_params.cpp), the trials (sequence_odometry.cpp), the plot (odometry_plot.cpp) and the
// report (odometry_aggregate.cpp).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "datasets/core/trajectory.h"
#include "datasets/worlds/building.h"
#include "datasets/worlds/occupancy_grid.h"
#include "datasets/worlds/routes.h"
#include "experiments/families/kit/row_schema.h"
#include "experiments/families/method_specs.h"
#include "experiments/spec/experiment_spec.h"
#include "reports/result_model.h"

namespace perceptbench {
struct Registries;
class RenderedSequence;
struct RenderedSequenceParams;
struct FrameObject;
namespace experiments {
class WorkerContext;
}
}

namespace perceptbench::experiments::odometry {

/// One sequence of the experiment file (sequences[i]).
struct SequenceSpec {
  std::string name;                 // trial id "sequence=<name>", the rows' group
  worlds::BuildingParams building;  // datasets/worlds/building_params.h defaults
  uint64_t building_seed = 1;
  int floor = 0;
  int tour_rooms = 0;               // the first N rooms of RoomTour(floor); 0 = all
  worlds::RouteParams route;        // datasets/worlds/routes.h defaults
  int frames = 0;                   // the first N poses of the route; 0 = all
};

/// A sequence generated at planning time: the building and the camera's true trajectory.
struct PlannedSequence {
  std::shared_ptr<const worlds::Building> building;
  Trajectory T_world_camera;  // the first `frames` poses of the route
  std::vector<LightingParams> lighting;  // per pose: the route's lap lighting (worlds::Route::lighting)
};

/// Builds the sequence's building (GenerateBuilding(building, building_seed)) and route
/// (MakeRoute, stream StreamSeed(seed, "sequence=<name>", "route")). Errors name the failing
/// part ("building: ...", "route: ...", "floor: ...").
Result<PlannedSequence> PlanSequence(const SequenceSpec& s, uint64_t seed);

/// Reads the `sequences:` list of `root` (the keys of SequenceSpec; at least one, unique names) and
/// plans each (PlanSequence), so a building or route that cannot be made fails at its key
/// (file:line:col). Shared with the p05_manhattan family.
Status ReadSequences(const ConfigNode& root, uint64_t seed, std::vector<SequenceSpec>* out);

/// The rendered frames of a planned sequence: `planned`'s poses and lighting, `s`'s route mount,
/// streams seeded by (seed, trial_id), on the worker's renderer and render cache; `frame_objects`
/// (one list per pose, or empty) are drawn into their frame alone (RenderedSequenceInput).
Result<std::unique_ptr<RenderedSequence>> RenderPlannedSequence(const SequenceSpec& s, const PlannedSequence& planned,
                                                                const RenderedSequenceParams& params, uint64_t seed,
                                                                const std::string& trial_id, WorkerContext& context,
                                                                std::vector<std::vector<FrameObject>> frame_objects = {});

/// Every `step`-th pose of a planned sequence (with its lighting), from the first.
PlannedSequence EveryNth(const PlannedSequence& s, int step);

/// Which sequences a claim is decided over, by their building's walls: every one, the Manhattan ones
/// (building.cross_wall_angle_deg 90) or the quasi-Manhattan ones (any other angle).
enum class ClaimTours { kAll, kManhattan, kQuasi };

/// `claims:` [{id, statement, better, than: [labels], tours: all|manhattan|quasi}]: "better's final
/// heading drift is lower than each of than's", decided over the sequences of `tours` (default all)
/// by kit::ClaimMeanDifference; a claim whose tours the file's size does not run is not reported.
struct DriftClaimSpec {
  std::string id, statement, better;
  std::vector<std::string> than;
  ClaimTours tours = ClaimTours::kAll;
};

struct OdometryParams {
  std::vector<SequenceSpec> sequences;
  /// Every frame_step-th pose of each sequence is rendered and processed (p05: every 4th of 25 fps).
  int frame_step = 1;
  int width = 640, height = 480;  // Kinect v1 native resolution
  bool kinect_noise = true;       // the Nguyen 2012 model (renderers/sensors/kinect_model.h)
  double max_range_m = 4.0;       // the model's range cutoff (KinectNoiseParams' default; p05: 7 m)
  std::vector<DriftClaimSpec> claims;
  // RPE interval in seconds besides one frame: 1 s is the TUM benchmark's choice for its RPE per
  // second (Sturm et al. 2012, Sec. VI-A: "drift per second").
  double rpe_delta_s = 1.0;
  int plot_size_px = 640;   // long side of the top-down plot (a readable size in report.html)
  int error_samples = 50;   // frames sampled evenly for the error-over-time chart (a chart's readable density)
  std::vector<MethodSpec> methods;
};

/// Reads and validates the family's keys; every method is created once and every sequence planned
/// (PlanSequence) so bad input fails before any work. Errors name file:line:col.
Status ReadOdometryParams(const ExperimentSpec& spec, const Registries& registries, OdometryParams* p);

/// "ate_m@f00010": the ATE error of frame 10 (error-over-time samples).
std::string FrameKey(size_t frame);

/// Every column of the family's rows.
struct OdometryRows {
  OdometryRows();
  kit::RowSchema schema;
  kit::LabelField method_name, group, ate_alignment, estimate_tum, truth_tum, plot;
  kit::ValueField frames, failed_frames, path_length_m, duration_s, ate_rmse_m, ate_mean_m, ate_median_m, ate_max_m,
      rpe_frame_m, rpe_frame_deg, rpe_second_m, rpe_second_deg;
  kit::KeyedField<kit::ValueField> ate_at;  // "ate_m@f<frame, 5 digits>"
  kit::LabelField map_plot;
  kit::ValueField heading_drift_deg, heading_drift_max_deg, heading_drift_deg_per_m, icp_iterations, map_cells,
      map_rms_m;
  kit::KeyedField<kit::ValueField> heading_at, travelled_at;  // "heading_deg@f<frame>", "travelled_m@f<frame>"
  kit::TimingField method_ms_per_frame, frame_ms_per_frame;
  kit::KeyedField<kit::TimingField> stage;  // "stage.<name>": the method's stage times per frame
};

/// The family's row fields (built once).
const OdometryRows& Rows();

/// The top-down plot (PNG bytes): the floor's occupancy grid as background (free white, walls black,
/// unknown grey), the true camera path in green, the estimate in red, the start as a blue circle.
/// Positions are world xy (the estimate starts at the true first pose).
Result<std::string> TrajectoryPlotPng(const worlds::Building& building, int floor, const Trajectory& truth,
                                      const Trajectory& estimate, int size_px);

/// The top-down map PNG: the cells of `grid` (the floor's true occupancy grid, 5 cm) in light grey
/// (occupied darker), each cell the colour of its highest map point below 2 m above `floor_z` (a
/// method's label colours; black for points without colours). Row 0 of the image is the highest y.
Result<std::string> MapPlotPng(const worlds::OccupancyGrid& grid, double floor_z,
                               const std::vector<Eigen::Vector3f>& points,
                               const std::vector<std::array<uint8_t, 3>>& colors, int size_px);

/// The RMS top-down distance (metres) of the map points 0.2-2 m above `floor_z` (walls and
/// furniture, not floor or ceiling) to the nearest occupied cell of `grid` (cell centre to cell
/// centre, exact distance transform; 0 inside an occupied cell; points outside the grid left out);
/// nullopt when no point is in the band.
std::optional<double> MapRmsToStructureM(const worlds::OccupancyGrid& grid, double floor_z,
                                         const std::vector<Eigen::Vector3f>& points);

/// The heading (yaw of the camera's optical axis about world z, degrees) of `estimate` minus that of
/// `truth` at each pair associated by timestamp, wrapped to (-180, 180]; in truth order.
std::vector<std::pair<size_t, double>> HeadingErrorsDeg(const Trajectory& truth, const Trajectory& estimate);

/// Every metric name AggregateOdometryRows reports.
std::vector<std::string> OdometryMetricNames(const OdometryParams& p);

/// Metrics, the summary table, the error-over-time charts and the plots.
Status AggregateOdometryRows(const std::vector<reports::ResultRow>& rows, const OdometryParams& p,
                             reports::ExperimentReport* report);

}  // namespace perceptbench::experiments::odometry
