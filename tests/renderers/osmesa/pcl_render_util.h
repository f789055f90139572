// Test/benchmark-only access to PCL's own renderer, pcl::apps::RenderViewsTesselatedSphere
// (libpcl_apps, VTK with an X window: run under `xvfb-run -a`). Defined only with PB_HAVE_PCL_APPS.
//
// What PCL does (apps/src/render_views_tesselated_sphere.cpp, PCL 1.13): centres the model at its
// area-weighted centroid, scales it so its largest bounding-box side is radius/2, renders it with a
// VTK camera of `view_angle` degrees (vertical) at distance `radius` for each camera position (Loop-
// subdivided icosahedron), reads the 24-bit z-buffer and picks every pixel back to 3D, undoes the
// scale and returns each view in camera coordinates (x right, y down, z forward) together with the
// pose "object -> camera" (without the scale). In real units the camera therefore sat at
// 2 * largest side from the centroid, not at `radius`; the returned clouds are exact surface points
// moved by the pose. Note: PCL uses the face centres of the subdivided icosahedron without
// normalising them, so the (scaled-world) camera distance is |first face centre| * radius (~0.72 m
// for radius 1 at level 1), and the pose's translation has that length.
//
// VTK 9 pitfall: vtkRenderWindow::New() only returns a real OpenGL window when the
// RenderingOpenGL2 object factory is registered in the executable (VTK_MODULE_INIT below).
// Without it libpcl_apps silently renders nothing: GetZbufferData returns zeros and every "view" is
// a flat 150x150 plane of picked points, with no error.
#pragma once

#ifdef PB_HAVE_PCL_APPS

#include <X11/Xlib.h>
#include <pcl/apps/render_views_tesselated_sphere.h>
#include <vtkAutoInit.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>
#include <thread>
#include <vector>

#include "datasets/mesh.h"

// Registers VTK's OpenGL render window factory in the including executable (include this header
// from exactly one translation unit per executable).
VTK_MODULE_INIT(vtkRenderingOpenGL2);

namespace perceptbench::testing {

/// True when an X display can be opened (DISPLAY set, e.g. by xvfb-run); VTK aborts without one.
inline bool XDisplayAvailable() {
  Display* d = XOpenDisplay(nullptr);
  if (d == nullptr) return false;
  XCloseDisplay(d);
  return true;
}

inline vtkSmartPointer<vtkPolyData> ToPolyData(const Mesh& mesh) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.vertices.size()));
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    points->SetPoint(static_cast<vtkIdType>(i), mesh.vertices[i].x(), mesh.vertices[i].y(), mesh.vertices[i].z());
  }
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  for (const auto& t : mesh.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    cells->InsertNextCell(3, ids);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(cells);
  return poly;
}

struct PclViews {
  std::vector<pcl::PointCloud<pcl::PointXYZ>::Ptr> clouds;  // camera frame, metres
  std::vector<Eigen::Matrix4f, Eigen::aligned_allocator<Eigen::Matrix4f>> poses;  // object -> camera
};

/// Runs PCL's renderer on its own thread: VTK's GLX context and our OSMesa contexts share Mesa's
/// per-thread dispatch, so they are kept on different threads.
inline PclViews RenderWithPcl(const Mesh& mesh, int resolution, int tesselation_level = 1, bool use_vertices = false,
                              float radius = 1.0f, float view_angle_deg = 57.0f) {
  PclViews out;
  std::thread worker([&] {
    pcl::apps::RenderViewsTesselatedSphere render;
    vtkSmartPointer<vtkPolyData> poly = ToPolyData(mesh);
    render.addModelFromPolyData(poly);
    render.setResolution(resolution);
    render.setTesselationLevel(tesselation_level);
    render.setUseVertices(use_vertices);
    render.setRadiusSphere(radius);
    render.setViewAngle(view_angle_deg);
    render.setGenOrganized(true);
    render.generateViews();
    render.getViews(out.clouds);
    render.getPoses(out.poses);
  });
  worker.join();
  return out;
}

}  // namespace perceptbench::testing

#endif  // PB_HAVE_PCL_APPS
