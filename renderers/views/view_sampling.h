// Camera poses around an object for rendering training/test views. Object frame: z up, origin at
// the point the cameras look at (for robot_head: the object's base point on the table top).
// Returned poses are T_obj_cam (camera frame, OpenCV convention x right, y down, z forward, metres,
// expressed in the object frame): pass them as T_world_cam with the object at T_world_obj = I.
#pragma once

#include <string>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/status.h"

namespace perceptbench {

enum class ViewKind {
  kIcosahedronVertices,  // vertices of an icosahedron subdivided L times: 10 * 4^L + 2 (L=1: 42, paper p01)
  kIcosahedronFaces,     // face centres of the same sphere: 20 * 4^L (L=1: 80), like PCL's
                         // RenderViewsTesselatedSphere with setUseVertices(false)
  kYawRing,              // `count` views at equal yaw steps and a fixed elevation (paper p03: 8)
  kTurntable,            // yaw steps of `step_deg` over 360 degrees at a fixed elevation (paper p15: 15)
  kRobotHead,            // a head camera at 1.2-1.6 m looking down 30-60 degrees at the table point
  kHemisphere,           // `count` views on the upper hemisphere (Fibonacci spiral, equal area per view) between
                         // `min_elevation_deg` and the zenith (paper p04, Fig. 5: 46-111 views per object)
};

/// Stable snake_case names: icosahedron_vertices, icosahedron_faces, yaw_ring, turntable, robot_head,
/// hemisphere.
std::string ToString(ViewKind kind);
/// Inverse of ToString; InvalidInput listing the valid names on an unknown one.
Result<ViewKind> ParseViewKind(const std::string& name);

struct ViewSamplingParams {
  ViewKind kind = ViewKind::kIcosahedronVertices;
  // ---- icosahedron_vertices / icosahedron_faces ----
  int subdivision_level = 1;  // L in [0, 6]; L = 1 gives the 42 views of paper p01
  // ---- icosahedron_*, yaw_ring, turntable, hemisphere ----
  double radius_m = 1.0;  // metres from the camera centre to the object origin (PCL's default 1 m;
                          // not given by the papers)
  // ---- yaw_ring / turntable ----
  int count = 8;               // yaw_ring, hemisphere: number of views (paper p03 uses 8)
  double elevation_deg = 30.0; // camera elevation above the object's xy plane, degrees, in (-90, 90);
                               // default not from a paper
  double step_deg = 15.0;      // turntable: yaw step, degrees in (0, 360] (paper p15: 15 degrees)
  double yaw_offset_deg = 0.0; // yaw_ring/turntable/robot_head/hemisphere: yaw of the first view, degrees
  // hemisphere: lowest camera elevation above the object's xy plane, degrees, in [0, 90). Paper p04 says only
  // "coarsely sampled around the viewing hemisphere"; 10 degrees keeps every camera clearly above a table the
  // object stands on (below ~10 degrees the table top projects to a thin band and the view is edge-on).
  double min_elevation_deg = 10.0;
  // ---- robot_head: a grid of head heights x tilts x `count` yaws around the table point ----
  double table_height_m = 0.75;      // table top above the floor, metres (typical table; not from a paper)
  double head_height_min_m = 1.2;    // camera height above the floor, metres (issue #3: 1.2-1.6 m)
  double head_height_max_m = 1.6;
  int head_height_steps = 3;         // heights sampled evenly in [min, max] (1 = min only)
  double tilt_min_deg = 30.0;        // look-down angle below the horizontal, degrees (issue #3: 30-60)
  double tilt_max_deg = 60.0;
  int tilt_steps = 3;                // tilts sampled evenly in [min, max] (1 = min only)

  /// Checks the fields the chosen kind reads; the message names the bad field.
  Status Validate() const;
};

/// Number of poses SampleViews returns for valid params.
int ViewCount(const ViewSamplingParams& params);

/// Camera poses T_obj_cam looking at the object origin, deterministic (no randomness). Cameras use
/// object +z as "up" (image rows run downwards along -z), and object +y where the view is within
/// ~2.6 degrees of vertical.
Result<std::vector<Pose>> SampleViews(const ViewSamplingParams& params);

}  // namespace perceptbench
