// Params of the procedural building generator (issue 14, "Buildings"). No paper gives these sizes:
// every default is a typical office-building dimension, documented where it is declared.
//
// Layout frame (u, v): u runs along the corridor, v across it, metres; world x = u + v * cot(angle),
// world y = v, where angle = cross_wall_angle_deg (90 = Manhattan: the layout frame is the world
// frame). World z is up; floor k's floor surface is at z = k * floor_height_m.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "datasets/core/status.h"

namespace perceptbench::worlds {

/// What a room is used for; stable snake_case names (JSON, CSV).
enum class RoomType { kCorridor, kOffice, kKitchen, kLab, kMeetingRoom, kStairwell };
inline std::vector<std::pair<RoomType, const char*>> EnumNames(RoomType) {
  return {{RoomType::kCorridor, "corridor"}, {RoomType::kOffice, "office"},
          {RoomType::kKitchen, "kitchen"},   {RoomType::kLab, "lab"},
          {RoomType::kMeetingRoom, "meeting_room"}, {RoomType::kStairwell, "stairwell"}};
}
/// The stable name of a room type.
std::string RoomTypeName(RoomType type);

/// How often a room of `room_type` holds objects of `object_class` (a CAD library indoor category):
/// each object placed on a supporting surface of such a room is of this class with probability
/// weight / (sum of the room type's weights). The table is what p12's search prior states.
struct CooccurrenceEntry {
  RoomType room_type = RoomType::kOffice;
  std::string object_class = "mug";
  double weight = 1.0;  // relative, >= 0
  template <class F>
  void VisitFields(F&& f) {
    f("room_type", room_type);
    f("object_class", object_class);
    f("weight", weight);
  }
};

/// Relative frequency of a room type among the rooms beside the corridor (not the stairwell).
struct RoomTypeWeight {
  RoomType room_type = RoomType::kOffice;
  double weight = 1.0;  // relative, >= 0
  template <class F>
  void VisitFields(F&& f) {
    f("room_type", room_type);
    f("weight", weight);
  }
};

/// The default co-occurrence table (office: books and mugs, kitchen: bowls and plates, ...).
std::vector<CooccurrenceEntry> DefaultCooccurrence();
/// The default room-type mix: office 3, lab 1, kitchen 1, meeting room 1.
std::vector<RoomTypeWeight> DefaultRoomTypeWeights();

struct BuildingParams {
  // --- floors and grid ---
  int num_floors = 2;                // >= 1; with >= 2 a stairwell connects every floor to the next
  int cells_x = 6;                   // grid cells along the corridor
  int cells_y = 3;                   // grid rows (>= 3); row cells_y / 2 is the corridor
  double cell_size_m = 4.0;          // side of a room cell, metres
  double corridor_width_m = 2.0;     // depth of the corridor row, metres
  int max_room_cells = 2;            // a room spans 1..max_room_cells cells along the corridor
  double cross_wall_angle_deg = 90.0;  // angle between corridor walls and cross walls; 90 = Manhattan
  // --- heights and walls ---
  double floor_height_m = 3.0;       // floor to floor
  double ceiling_height_m = 2.7;     // floor to ceiling (the slab is floor_height_m - ceiling_height_m)
  double wall_thickness_m = 0.1;     // interior and exterior walls alike
  // --- openings ---
  double door_width_m = 0.9;
  double door_height_m = 2.1;
  double interroom_door_probability = 0.3;  // per pair of neighbouring rooms (one door at most)
  double window_width_m = 1.2;
  double window_sill_m = 0.9;        // sill above the floor
  double window_height_m = 1.2;
  double window_probability = 0.7;   // per exterior wall cell of a room
  // --- stairs (a straight flight in half of the stairwell, landing at the corridor side) ---
  double stair_max_riser_m = 0.2;
  double stair_min_tread_m = 0.18;
  double stair_landing_m = 1.0;
  // --- furniture and objects ---
  bool furnished = true;             // false: the bare structure (walls, slabs, stairs) only
  std::vector<RoomTypeWeight> room_types = DefaultRoomTypeWeights();
  std::vector<CooccurrenceEntry> cooccurrence = DefaultCooccurrence();
  int objects_per_surface_min = 1;   // objects drawn per supporting surface (uniform in [min, max])
  int objects_per_surface_max = 3;
  int cad_variants = 3;              // CAD library variants 0..n-1 drawn per class
  bool objects_upright = false;      // true: canonical +z up; false: a stable resting face (by area)
  double furniture_clearance_m = 0.3;  // gap between furniture, and from walls and door zones

  /// Ok, or InvalidInput whose message starts with the key that cannot be laid out.
  /// Cross walls square to the corridor walls: a Manhattan building (else quasi-Manhattan).
  bool IsManhattan() const { return cross_wall_angle_deg == 90.0; }
  Status Validate() const;

  template <class F>
  void VisitFields(F&& f) {
    f("num_floors", num_floors);
    f("cells_x", cells_x);
    f("cells_y", cells_y);
    f("cell_size_m", cell_size_m);
    f("corridor_width_m", corridor_width_m);
    f("max_room_cells", max_room_cells);
    f("cross_wall_angle_deg", cross_wall_angle_deg);
    f("floor_height_m", floor_height_m);
    f("ceiling_height_m", ceiling_height_m);
    f("wall_thickness_m", wall_thickness_m);
    f("door_width_m", door_width_m);
    f("door_height_m", door_height_m);
    f("interroom_door_probability", interroom_door_probability);
    f("window_width_m", window_width_m);
    f("window_sill_m", window_sill_m);
    f("window_height_m", window_height_m);
    f("window_probability", window_probability);
    f("stair_max_riser_m", stair_max_riser_m);
    f("stair_min_tread_m", stair_min_tread_m);
    f("stair_landing_m", stair_landing_m);
    f("furnished", furnished);
    f("room_types", room_types);
    f("cooccurrence", cooccurrence);
    f("objects_per_surface_min", objects_per_surface_min);
    f("objects_per_surface_max", objects_per_surface_max);
    f("cad_variants", cad_variants);
    f("objects_upright", objects_upright);
    f("furniture_clearance_m", furniture_clearance_m);
  }
};

/// Building params from YAML or JSON text (a mapping; missing keys keep their defaults), validated.
/// Errors (InvalidInput) start with `source` and name the key: "<source>: cells_y: must be in ...",
/// "<source>: cell_size: unknown key", or the YAML line: "<source>:<line>: ...". A CLI exits 2 on them.
Result<BuildingParams> ParseBuildingParams(const std::string& text, const std::string& source);
/// ParseBuildingParams of the file at `path` (source = path); IoError when it cannot be read.
Result<BuildingParams> ReadBuildingParams(const std::string& path);

}  // namespace perceptbench::worlds
