// The training views of render_bench and the LOD test and benchmark: the YCB mustard bottle (15.7k
// triangles) seen from the 80 face centres of PCL's level-1 tesselated sphere at twice its largest
// bounding-box side, in PCL's square window with a 57 degree view angle.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "datasets/core/data_root.h"
#include "datasets/mesh_io/mesh_loader.h"
#include "renderers/views/view_sampling.h"

namespace perceptbench::testing {

struct TrainingViews {
  Mesh mesh;
  Pose T_world_obj = Pose::Identity();  // moves the mesh's box centre to the origin
  std::vector<Pose> poses;               // T_world_cam
  std::string error;                     // why the mesh could not be had (data root missing), else empty
};

inline TrainingViews MustardTrainingViews() {
  TrainingViews v;
  auto path = FindDataPath("ycb/YcbMustardBottle/textured_simple_reoriented.obj");
  if (!path.ok()) return {{}, {}, {}, path.status().message()};
  auto mesh = LoadMesh(*path);
  if (!mesh.ok()) return {{}, {}, {}, mesh.status().message()};
  v.mesh = std::move(mesh).value();
  const Eigen::AlignedBox3f box = v.mesh.Bounds();
  v.T_world_obj.translation() = -box.center().cast<double>();
  ViewSamplingParams vp;
  vp.kind = ViewKind::kIcosahedronFaces;
  vp.subdivision_level = 1;
  vp.radius_m = 2.0 * box.sizes().maxCoeff();
  v.poses = SampleViews(vp).value();
  return v;
}

/// PCL's square window: 57 degree vertical view angle, principal point at the centre.
inline CameraIntrinsics PclWindow(int size) {
  CameraIntrinsics k;
  k.width = k.height = size;
  k.fx = k.fy = (size / 2.0) / std::tan(57.0 / 2.0 * M_PI / 180.0);
  k.cx = k.cy = (size - 1) / 2.0;
  return k;
}

}  // namespace perceptbench::testing
