#include "datasets/worlds/building_params.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "datasets/core/param_checks.h"
#include "datasets/core/params_codec.h"
#include "datasets/procedural/cad_library.h"

namespace perceptbench::worlds {
namespace {

using params::FieldError;
using params::FormatNumber;
using params::RequireGreater;
using params::RequireInRange;

Status RequireIntInRange(const std::string& key, int value, int lower, int upper) {
  if (value >= lower && value <= upper) return Status::Ok();
  return FieldError(key, "must be in [" + std::to_string(lower) + ", " + std::to_string(upper) + "] (got " +
                             std::to_string(value) + ")");
}

// Sizes: every opening and the stair flight fit into the walls and cells that hold them.
Status ValidateSizes(const BuildingParams& p) {
  PB_RETURN_IF_ERROR(RequireInRange("wall_thickness_m", p.wall_thickness_m, 0.01, 1.0));
  PB_RETURN_IF_ERROR(RequireInRange("cell_size_m", p.cell_size_m, 1.0, 100.0));
  PB_RETURN_IF_ERROR(RequireInRange("corridor_width_m", p.corridor_width_m, 0.8, 100.0));
  PB_RETURN_IF_ERROR(RequireInRange("cross_wall_angle_deg", p.cross_wall_angle_deg, 45.0, 135.0));
  PB_RETURN_IF_ERROR(RequireInRange("floor_height_m", p.floor_height_m, 1.5, 20.0));
  PB_RETURN_IF_ERROR(RequireInRange("ceiling_height_m", p.ceiling_height_m, 1.0, p.floor_height_m));
  PB_RETURN_IF_ERROR(RequireGreater("door_width_m", p.door_width_m, 0.3));
  // The stairwell door sits in the quarter of its cell beside the flight.
  if (!(p.door_width_m + 2 * p.wall_thickness_m < p.cell_size_m / 2)) {
    return FieldError("door_width_m", "must be < cell_size_m / 2 - 2 * wall_thickness_m = " +
                                          FormatNumber(p.cell_size_m / 2 - 2 * p.wall_thickness_m));
  }
  PB_RETURN_IF_ERROR(RequireInRange("door_height_m", p.door_height_m, 1.0, p.ceiling_height_m - 0.05));
  PB_RETURN_IF_ERROR(RequireGreater("window_width_m", p.window_width_m, 0.1));
  if (!(p.window_width_m + 2 * p.wall_thickness_m < p.cell_size_m)) {
    return FieldError("window_width_m", "must be < cell_size_m - 2 * wall_thickness_m");
  }
  PB_RETURN_IF_ERROR(RequireInRange("window_sill_m", p.window_sill_m, 0.0, p.ceiling_height_m));
  PB_RETURN_IF_ERROR(RequireGreater("window_height_m", p.window_height_m, 0.1));
  if (!(p.window_sill_m + p.window_height_m < p.ceiling_height_m - 0.05)) {
    return FieldError("window_height_m", "window_sill_m + window_height_m must be < ceiling_height_m - 0.05");
  }
  return Status::Ok();
}

Status ValidateStairs(const BuildingParams& p) {
  PB_RETURN_IF_ERROR(RequireInRange("stair_max_riser_m", p.stair_max_riser_m, 0.05, 0.5));
  PB_RETURN_IF_ERROR(RequireInRange("stair_min_tread_m", p.stair_min_tread_m, 0.05, 1.0));
  PB_RETURN_IF_ERROR(RequireInRange("stair_landing_m", p.stair_landing_m, p.door_width_m, 10.0));
  if (p.num_floors < 2) return Status::Ok();
  const double band_depth = (p.cells_y / 2) * p.cell_size_m;
  const double run = band_depth - p.stair_landing_m - p.wall_thickness_m;
  const int steps = static_cast<int>(std::ceil(p.floor_height_m / p.stair_max_riser_m - 1e-9));
  if (!(run > 0.0)) {
    return FieldError("stair_landing_m", "leaves no run for the flight in the " + FormatNumber(band_depth) +
                                             " m deep stairwell (cells_y / 2 * cell_size_m)");
  }
  if (!(run / steps >= p.stair_min_tread_m)) {
    return FieldError("cell_size_m", "the stairwell (" + FormatNumber(band_depth) + " m deep) leaves a tread of " +
                                         FormatNumber(run / steps) + " m for " + std::to_string(steps) +
                                         " steps, less than stair_min_tread_m = " + FormatNumber(p.stair_min_tread_m));
  }
  return Status::Ok();
}

Status ValidateContents(const BuildingParams& p) {
  if (p.room_types.empty()) return FieldError("room_types", "must list at least one room type");
  double room_weight = 0.0;
  for (size_t i = 0; i < p.room_types.size(); ++i) {
    const std::string key = "room_types[" + std::to_string(i) + "]";
    const RoomType t = p.room_types[i].room_type;
    if (t == RoomType::kCorridor || t == RoomType::kStairwell) {
      return FieldError(key + ".room_type", "corridor and stairwell are placed by the layout, not drawn");
    }
    PB_RETURN_IF_ERROR(params::RequireAtLeast(key + ".weight", p.room_types[i].weight, 0.0));
    room_weight += p.room_types[i].weight;
  }
  if (!(room_weight > 0.0)) return FieldError("room_types", "weights must not all be 0");
  const std::vector<std::string> classes = procedural::CadCategories(procedural::CadEnvironment::kIndoor);
  for (size_t i = 0; i < p.cooccurrence.size(); ++i) {
    const std::string key = "cooccurrence[" + std::to_string(i) + "]";
    const CooccurrenceEntry& e = p.cooccurrence[i];
    if (std::find(classes.begin(), classes.end(), e.object_class) == classes.end()) {
      std::string valid;
      for (const auto& c : classes) valid += (valid.empty() ? "" : ", ") + c;
      return FieldError(key + ".object_class", "unknown indoor class \"" + e.object_class + "\"; valid: " + valid);
    }
    PB_RETURN_IF_ERROR(params::RequireAtLeast(key + ".weight", e.weight, 0.0));
  }
  PB_RETURN_IF_ERROR(RequireIntInRange("objects_per_surface_min", p.objects_per_surface_min, 0, 50));
  PB_RETURN_IF_ERROR(RequireIntInRange("objects_per_surface_max", p.objects_per_surface_max, p.objects_per_surface_min, 50));
  PB_RETURN_IF_ERROR(RequireIntInRange("cad_variants", p.cad_variants, 1, 100));
  PB_RETURN_IF_ERROR(RequireInRange("furniture_clearance_m", p.furniture_clearance_m, 0.0, 2.0));
  return Status::Ok();
}

}  // namespace

std::string RoomTypeName(RoomType type) { return params::EnumToString(type); }

std::vector<CooccurrenceEntry> DefaultCooccurrence() {
  using R = RoomType;
  return {{R::kOffice, "book", 3},      {R::kOffice, "mug", 2},     {R::kOffice, "cup", 1},
          {R::kOffice, "box", 1},       {R::kOffice, "can", 1},     {R::kOffice, "bottle", 1},
          {R::kKitchen, "bowl", 3},     {R::kKitchen, "plate", 3},  {R::kKitchen, "mug", 2},
          {R::kKitchen, "cup", 2},      {R::kKitchen, "bottle", 2}, {R::kKitchen, "can", 2},
          {R::kLab, "box", 2},          {R::kLab, "open_box", 2},   {R::kLab, "cylinder", 2},
          {R::kLab, "cone", 1},         {R::kLab, "torus", 1},      {R::kLab, "die", 1},
          {R::kLab, "bottle", 1},       {R::kMeetingRoom, "cup", 2}, {R::kMeetingRoom, "bottle", 2},
          {R::kMeetingRoom, "book", 1}, {R::kMeetingRoom, "plate", 1}};
}

std::vector<RoomTypeWeight> DefaultRoomTypeWeights() {
  return {{RoomType::kOffice, 3}, {RoomType::kLab, 1}, {RoomType::kKitchen, 1}, {RoomType::kMeetingRoom, 1}};
}

Status BuildingParams::Validate() const {
  PB_RETURN_IF_ERROR(RequireIntInRange("num_floors", num_floors, 1, 20));
  PB_RETURN_IF_ERROR(RequireIntInRange("cells_x", cells_x, 2, 100));
  PB_RETURN_IF_ERROR(RequireIntInRange("cells_y", cells_y, 3, 99));
  PB_RETURN_IF_ERROR(RequireIntInRange("max_room_cells", max_room_cells, 1, cells_x));
  PB_RETURN_IF_ERROR(ValidateSizes(*this));
  PB_RETURN_IF_ERROR(RequireInRange("interroom_door_probability", interroom_door_probability, 0.0, 1.0));
  PB_RETURN_IF_ERROR(RequireInRange("window_probability", window_probability, 0.0, 1.0));
  PB_RETURN_IF_ERROR(ValidateStairs(*this));
  return ValidateContents(*this);
}

}  // namespace perceptbench::worlds
