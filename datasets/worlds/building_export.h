// Exports of a building (issue 14): one mesh of everything, the planes-only model (walls, floors,
// ceilings and the wall pieces of openings; no stairs, furniture or objects: the map a localizer gets),
// a JSON description and one ROS map_server occupancy grid per floor.
#pragma once

#include <string>

#include "datasets/core/status.h"
#include "datasets/mesh.h"
#include "datasets/worlds/building.h"
#include "datasets/worlds/occupancy_grid.h"

namespace perceptbench::worlds {

/// The structure's quads as triangles (two per quad, flat normals, a colour per label); with
/// `planes_only` without the stairs. World frame, metres.
Mesh StructureMesh(const Building& building, bool planes_only);
/// Every object's mesh posed in the world (vertex colours; light grey where a model has none).
Mesh ObjectsMesh(const Building& building);
/// The structure with stairs plus ObjectsMesh.
Mesh BuildingMesh(const Building& building);

/// The description: generator, seed, params, floors (z, occupancy file), rooms (id, name, floor, type,
/// polygon, centre, area), doors, windows, stairs, the connectivity graph (edges via doors and stairs),
/// objects (id, model, label, floor, room, support, T_world_obj as a row-major 4x4) and label counts.
std::string BuildingJson(const Building& building);

/// The planes-only model as JSON: every quad's label, floor, room, corners and plane (n, d with n.p = d).
std::string PlanesJson(const Building& building);

/// Writes into `dir` (created): building.ply, building.json, planes_only.ply, planes_only.json and
/// floor_<k>.pgm / floor_<k>.yaml for every floor, each atomically.
Status ExportBuilding(const Building& building, const std::string& dir, const OccupancyGridOptions& grid = {});

}  // namespace perceptbench::worlds
