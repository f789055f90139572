// Grid layout of every floor: row cells_y / 2 is the corridor, the rows below and above it are two
// bands of rooms 1..max_room_cells cells long; on a multi-floor building the first cell of the lower
// band is the stairwell on every floor. Every room has a door to the corridor, so every room is
// reachable; neighbouring rooms get a second door with interroom_door_probability.
#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <tuple>

#include "datasets/worlds/layout_internal.h"

namespace perceptbench::worlds::internal {
namespace {

struct Grid {
  int nx = 0, ny = 0, corridor_row = 0;
  std::vector<double> v;  // row boundaries, ny + 1 values
  double cell = 0.0;
  std::vector<int> owner;  // room id per cell, row-major (row * nx + col)
  int& at(int row, int col) { return owner[row * nx + col]; }
  int get(int row, int col) const {
    return row < 0 || row >= ny || col < 0 || col >= nx ? -1 : owner[row * nx + col];
  }
};

Grid MakeGrid(const BuildingParams& p) {
  Grid g;
  g.nx = p.cells_x;
  g.ny = p.cells_y;
  g.corridor_row = p.cells_y / 2;
  g.cell = p.cell_size_m;
  g.v.push_back(0.0);
  for (int r = 0; r < g.ny; ++r) g.v.push_back(g.v.back() + (r == g.corridor_row ? p.corridor_width_m : p.cell_size_m));
  g.owner.assign(g.nx * g.ny, -1);
  return g;
}

RoomType DrawRoomType(const BuildingParams& p, Rng& rng) {
  std::vector<double> w;
  for (const auto& t : p.room_types) w.push_back(t.weight);
  std::discrete_distribution<int> pick(w.begin(), w.end());
  return p.room_types[pick(rng)].room_type;
}

int AddRoom(Building* b, Grid* g, int floor, RoomType type, int row0, int row1, int col0, int col1) {
  Room r;
  r.id = static_cast<int>(b->rooms.size());
  r.floor = floor;
  r.type = type;
  r.name = "f" + std::to_string(floor) + "_" + RoomTypeName(type) + "_" + std::to_string(r.id);
  r.uv = Eigen::AlignedBox2d(Eigen::Vector2d(col0 * g->cell, g->v[row0]), Eigen::Vector2d(col1 * g->cell, g->v[row1]));
  const Eigen::Vector2d lo = r.uv.min(), hi = r.uv.max();
  const Eigen::Vector2d uv[4] = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
  r.centre.setZero();
  for (int i = 0; i < 4; ++i) {
    r.polygon[i] = b->Shear(Eigen::Vector3d(uv[i].x(), uv[i].y(), 0)).head<2>();
    r.centre += r.polygon[i] / 4;
  }
  b->rooms.push_back(r);
  for (int row = row0; row < row1; ++row) {
    for (int col = col0; col < col1; ++col) g->at(row, col) = r.id;
  }
  return r.id;
}

// The corridor and the two bands of one floor.
void LayoutRooms(Building* b, Grid* g, int floor, Rng& rng) {
  const BuildingParams& p = b->params;
  AddRoom(b, g, floor, RoomType::kCorridor, g->corridor_row, g->corridor_row + 1, 0, g->nx);
  const int bands[2][2] = {{0, g->corridor_row}, {g->corridor_row + 1, g->ny}};
  for (int side = 0; side < 2; ++side) {
    int col = 0;
    if (side == 0 && p.num_floors > 1) {
      AddRoom(b, g, floor, RoomType::kStairwell, bands[side][0], bands[side][1], 0, 1);
      col = 1;
    }
    while (col < g->nx) {
      const int w = std::uniform_int_distribution<int>(1, std::min(p.max_room_cells, g->nx - col))(rng);
      AddRoom(b, g, floor, DrawRoomType(p, rng), bands[side][0], bands[side][1], col, col + w);
      col += w;
    }
  }
}

// Every cell boundary between different owners (or the outside) is a wall edge.
void AddEdges(const Grid& g, int floor, std::vector<WallEdge>* edges) {
  for (int r = 0; r <= g.ny; ++r) {
    for (int c = 0; c < g.nx; ++c) {
      const int lo = g.get(r - 1, c), hi = g.get(r, c);
      if (lo == hi) continue;
      edges->push_back({floor, true, {c * g.cell, g.v[r]}, {(c + 1) * g.cell, g.v[r]}, lo, hi, {}});
    }
  }
  for (int c = 0; c <= g.nx; ++c) {
    for (int r = 0; r < g.ny; ++r) {
      const int lo = g.get(r, c - 1), hi = g.get(r, c);
      if (lo == hi) continue;
      edges->push_back({floor, false, {c * g.cell, g.v[r]}, {c * g.cell, g.v[r + 1]}, lo, hi, {}});
    }
  }
}

Eigen::Vector2d EdgeNormalWorld(const Building& b, const WallEdge& e) {
  if (e.along_u) return Eigen::Vector2d::UnitY();
  return Eigen::Vector2d(1.0, -b.shear).normalized();
}

void AddDoor(Building* b, WallEdge* e, double s_centre) {
  const BuildingParams& p = b->params;
  Opening o{SurfaceLabel::kDoor, s_centre - p.door_width_m / 2, s_centre + p.door_width_m / 2, 0.0, p.door_height_m};
  e->openings.push_back(o);
  Door d;
  d.id = static_cast<int>(b->doors.size());
  d.floor = e->floor;
  d.room_a = e->room_a;
  d.room_b = e->room_b;
  const Eigen::Vector2d uv = e->a + (e->b - e->a).normalized() * s_centre;
  d.centre = b->Shear(Eigen::Vector3d(uv.x(), uv.y(), 0)).head<2>();
  d.normal = EdgeNormalWorld(*b, *e);
  d.width_m = p.door_width_m;
  d.height_m = p.door_height_m;
  b->doors.push_back(d);
  b->connections.push_back({d.room_a, d.room_b, false, d.id});
}

// A door position along an edge of length L: the middle, jittered while the opening keeps a wall
// thickness plus 5 cm from either end.
double DoorCentre(const BuildingParams& p, double length, Rng& rng) {
  const double jitter = std::max(0.0, length / 2 - p.door_width_m / 2 - p.wall_thickness_m - 0.05);
  return length / 2 + std::uniform_real_distribution<double>(-jitter, jitter)(rng);
}

void AddDoors(Building* b, std::vector<WallEdge>* edges, size_t first_edge, int corridor, Rng& rng) {
  const BuildingParams& p = b->params;
  std::map<std::pair<int, int>, std::vector<size_t>> shared;  // (room_lo, room_hi) -> edges
  for (size_t i = first_edge; i < edges->size(); ++i) {
    const WallEdge& e = (*edges)[i];
    if (e.room_a < 0 || e.room_b < 0) continue;
    shared[{std::min(e.room_a, e.room_b), std::max(e.room_a, e.room_b)}].push_back(i);
  }
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (auto& [rooms, list] : shared) {
    const bool to_corridor = rooms.first == corridor || rooms.second == corridor;
    const int other = rooms.first == corridor ? rooms.second : rooms.first;
    const bool stairwell = b->rooms[rooms.first].type == RoomType::kStairwell ||
                           b->rooms[rooms.second].type == RoomType::kStairwell;
    if (!to_corridor && (stairwell || unit(rng) >= p.interroom_door_probability)) continue;
    WallEdge& e = (*edges)[list[std::uniform_int_distribution<size_t>(0, list.size() - 1)(rng)]];
    if (to_corridor && b->rooms[other].type == RoomType::kStairwell) {
      AddDoor(b, &e, 0.75 * e.Length());  // beside the flight, which takes the cell's first half
    } else {
      AddDoor(b, &e, DoorCentre(p, e.Length(), rng));
    }
  }
}

void AddWindows(Building* b, std::vector<WallEdge>* edges, size_t first_edge, Rng& rng) {
  const BuildingParams& p = b->params;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (size_t i = first_edge; i < edges->size(); ++i) {
    WallEdge& e = (*edges)[i];
    if (e.room_a >= 0 && e.room_b >= 0) continue;
    if (e.Length() < p.window_width_m + 2 * p.wall_thickness_m + 0.1) continue;
    if (unit(rng) >= p.window_probability) continue;
    const double s = e.Length() / 2;
    e.openings.push_back({SurfaceLabel::kWindow, s - p.window_width_m / 2, s + p.window_width_m / 2, p.window_sill_m,
                          p.window_sill_m + p.window_height_m});
    Window w;
    w.id = static_cast<int>(b->windows.size());
    w.floor = e.floor;
    w.room = std::max(e.room_a, e.room_b);
    const Eigen::Vector2d uv = e.a + (e.b - e.a).normalized() * s;
    w.centre = b->Shear(Eigen::Vector3d(uv.x(), uv.y(), 0)).head<2>();
    w.width_m = p.window_width_m;
    w.sill_m = p.window_sill_m;
    w.height_m = p.window_height_m;
    b->windows.push_back(w);
  }
}

// The flight of the stairwell `lower` (floor f) up to `upper` (floor f + 1) and the slabs of both
// that leave its opening free; also the steps.
void AddStair(Building* b, Layout* layout, int lower, int upper) {
  const BuildingParams& p = b->params;
  const Room& r = b->rooms[lower];
  const double t = p.wall_thickness_m;
  const int n = static_cast<int>(std::ceil(p.floor_height_m / p.stair_max_riser_m - 1e-9));
  const double riser = p.floor_height_m / n;
  const double u0 = r.uv.min().x() + t / 2, u1 = r.uv.min().x() + p.cell_size_m / 2;
  const double v_front = r.uv.max().y() - t / 2 - p.stair_landing_m, v_back = r.uv.min().y() + t / 2;
  const double tread = (v_front - v_back) / n;
  const double z0 = b->FloorZ(r.floor);
  for (int i = 0; i < n; ++i) {
    layout->steps.emplace_back(Eigen::Vector3d(u0, v_front - (i + 1) * tread, z0),
                               Eigen::Vector3d(u1, v_front - i * tread, z0 + (i + 1) * riser));
    layout->step_floor.push_back(r.floor);
  }
  Stair s;
  s.id = static_cast<int>(b->stairs.size());
  s.floor_lower = r.floor;
  s.room_lower = lower;
  s.room_upper = upper;
  s.bottom = b->Shear(Eigen::Vector3d((u0 + u1) / 2, v_front, z0));
  s.top = b->Shear(Eigen::Vector3d((u0 + u1) / 2, v_back, z0 + p.floor_height_m));
  s.steps = n;
  s.width_m = u1 - u0;
  b->stairs.push_back(s);
  b->connections.push_back({lower, upper, true, s.id});
}

// Floor and ceiling rectangles; a stairwell's ceiling (below) and floor (above) leave the flight open.
void AddSlabs(const Building& b, Layout* layout) {
  std::map<int, int> stair_of_lower, stair_of_upper;
  for (const Stair& s : b.stairs) {
    stair_of_lower[s.room_lower] = s.id;
    stair_of_upper[s.room_upper] = s.id;
  }
  for (const Room& r : b.rooms) {
    for (bool ceiling : {false, true}) {
      const auto& index = ceiling ? stair_of_lower : stair_of_upper;
      if (!index.count(r.id)) {
        layout->slabs.push_back({r.id, ceiling, r.uv});
        continue;
      }
      const double u_mid = r.uv.min().x() + b.params.cell_size_m / 2;
      const double v_front = r.uv.max().y() - b.params.wall_thickness_m / 2 - b.params.stair_landing_m;
      layout->slabs.push_back({r.id, ceiling, Eigen::AlignedBox2d(Eigen::Vector2d(u_mid, r.uv.min().y()), r.uv.max())});
      layout->slabs.push_back({r.id, ceiling, Eigen::AlignedBox2d(Eigen::Vector2d(r.uv.min().x(), v_front),
                                                                  Eigen::Vector2d(u_mid, r.uv.max().y()))});
    }
  }
}

}  // namespace

Layout MakeLayout(Building* b, Rng& rng) {
  Layout layout;
  std::vector<int> stairwells;
  for (int f = 0; f < b->params.num_floors; ++f) {
    Grid g = MakeGrid(b->params);
    const int corridor = static_cast<int>(b->rooms.size());
    LayoutRooms(b, &g, f, rng);
    const size_t first_edge = layout.edges.size();
    AddEdges(g, f, &layout.edges);
    AddDoors(b, &layout.edges, first_edge, corridor, rng);
    AddWindows(b, &layout.edges, first_edge, rng);
    if (b->params.num_floors > 1) stairwells.push_back(g.get(0, 0));
  }
  for (size_t f = 0; f + 1 < stairwells.size(); ++f) AddStair(b, &layout, stairwells[f], stairwells[f + 1]);
  AddSlabs(*b, &layout);
  return layout;
}

}  // namespace perceptbench::worlds::internal
