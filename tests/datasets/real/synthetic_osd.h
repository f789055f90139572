// Test helper: a tiny database laid out like the published mOSD (README.md, learn/, test/) with
// synthetic Kinect-like scenes, for tests of the loader and of the families that read it.
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>

#include "datasets/clouds/cloud_loader.h"
#include "datasets/core/atomic_file.h"

namespace perceptbench::testing_osd {

/// A 640 x 480 scene seen by a camera with f = 525 px at the image centre: a table plane at z = 1 m
/// (label 1) and two boxes whose 60 x 60 px front faces stand `box_height_m` in front of it (labels 20
/// and 30); pixels outside a 560 x 400 window are NaN (label 0). `organized` false: the finite points
/// only, as an N x 1 cloud (as two published test scenes are).
inline pcl::PointCloud<pcl::PointXYZRGBL> SyntheticScene(bool organized, double box_height_m = 0.1) {
  pcl::PointCloud<pcl::PointXYZRGBL> cloud;
  cloud.width = 640;
  cloud.height = 480;
  cloud.resize(640 * 480);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      pcl::PointXYZRGBL& p = cloud[v * 640 + u];
      p.r = p.g = p.b = 128;
      if (u < 40 || u >= 600 || v < 40 || v >= 440) {
        p.x = p.y = p.z = nan;
        p.label = 0;
        continue;
      }
      const bool box1 = u >= 200 && u < 260 && v >= 200 && v < 260;
      const bool box2 = u >= 400 && u < 460 && v >= 200 && v < 260;
      const float z = (box1 || box2) ? static_cast<float>(1.0 - box_height_m) : 1.0f;
      p.x = (u - 319.5f) * z / 525.0f;
      p.y = (v - 239.5f) * z / 525.0f;
      p.z = z;
      p.label = box1 ? 20 : box2 ? 30 : 1;
    }
  }
  cloud.is_dense = false;
  if (organized) return cloud;
  pcl::PointCloud<pcl::PointXYZRGBL> flat;
  for (const auto& p : cloud) {
    if (std::isfinite(p.z)) flat.push_back(p);
  }
  flat.width = flat.size();
  flat.height = 1;
  flat.is_dense = true;
  return flat;
}

/// The published README's scene-type lines (both splits).
inline const char* kReadme = R"(Modified Object Segmentation Database (mOSD)
> Learnset:
>   - learn  0-16 => Boxes
>   - learn 17-24 => Stacked Boxes
>
> Testset:
>   - test  0-15 => Boxes
>   - test 16-23 => Stacked Boxes
>   - test 55-65 => Complex Scene
)";

/// Writes <root>/osd/README.md, learn/learn0.pcd (organized), test/test3.pcd (organized) and
/// test/test16.pcd (unorganized); `box_height_m` sets the boxes of test3 (another value: other data).
inline bool WriteDatabase(const std::filesystem::path& root, double box_height_m = 0.1) {
  const std::filesystem::path osd = root / "osd";
  std::filesystem::create_directories(osd / "learn");
  std::filesystem::create_directories(osd / "test");
  return WriteFileAtomic((osd / "README.md").string(), kReadme).ok() &&
         SavePcd(SyntheticScene(true), (osd / "learn" / "learn0.pcd").string()).ok() &&
         SavePcd(SyntheticScene(true, box_height_m), (osd / "test" / "test3.pcd").string()).ok() &&
         SavePcd(SyntheticScene(false), (osd / "test" / "test16.pcd").string()).ok();
}

/// Points PERCEPTBENCH_DATA at a folder while alive; restores the earlier value (or its absence) after.
class ScopedDataRoot {
 public:
  ScopedDataRoot() {
    if (const char* old = std::getenv("PERCEPTBENCH_DATA")) old_ = old;
  }
  ~ScopedDataRoot() {
    if (old_) {
      ::setenv("PERCEPTBENCH_DATA", old_->c_str(), 1);
    } else {
      ::unsetenv("PERCEPTBENCH_DATA");
    }
  }
  ScopedDataRoot(const ScopedDataRoot&) = delete;
  ScopedDataRoot& operator=(const ScopedDataRoot&) = delete;
  void Set(const std::filesystem::path& root) const { ::setenv("PERCEPTBENCH_DATA", root.c_str(), 1); }

 private:
  std::optional<std::string> old_;
};

}  // namespace perceptbench::testing_osd
