// Triangle mesh and CAD model: the data model every renderer and method reads.
// Units: metres. Frame: the model's own frame (origin and axes as the model defines them).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "datasets/core/image.h"
#include "datasets/core/status.h"

namespace perceptbench {

/// Indexed triangle mesh. Optional per-vertex attributes are either empty or sized like `vertices`.
struct Mesh {
  std::vector<Eigen::Vector3f> vertices;      // metres, model frame
  std::vector<Eigen::Vector3i> triangles;     // counter-clockwise seen from outside
  std::vector<Eigen::Vector3f> normals;       // unit, per vertex (optional)
  std::vector<Eigen::Vector3f> colors;        // linear RGB in [0, 1], per vertex (optional)
  std::vector<Eigen::Vector2f> uvs;           // texture coordinates in [0, 1] (optional)
  std::shared_ptr<const RgbImage> texture;    // shared, immutable (optional)

  /// Axis-aligned bounds; requires a non-empty mesh.
  Eigen::AlignedBox3f Bounds() const;
  /// Largest distance between two vertices (BOP's "diameter"), metres. Exact, O(n^2) in vertices.
  double Diameter() const;
  /// Total surface area, m^2.
  double SurfaceArea() const;
  /// Checks the invariants (indices in range, finite vertices, attribute sizes); names the broken one.
  Status Validate() const;
  /// Fills `normals` with area-weighted vertex normals.
  void ComputeVertexNormals();
  /// Appends another mesh (attributes are kept only if both have them).
  void Append(const Mesh& other);
};

/// A rotational or discrete symmetry, BOP style (models_info.json): a 4x4 transform or an axis.
struct Symmetry {
  enum class Kind { kDiscrete, kContinuous } kind = Kind::kDiscrete;
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();  // kDiscrete: T such that model = T * model
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();          // kContinuous: axis through `offset`
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
};

/// A named object with its mesh and metadata (category, affordances, source file).
struct CadModel {
  std::string id;        // stable snake_case id, unique within a library (e.g. "mug_03")
  std::string category;  // class label (e.g. "mug")
  std::shared_ptr<const Mesh> mesh;
  Eigen::Vector3f center_of_mass = Eigen::Vector3f::Zero();  // metres, model frame
  std::vector<Symmetry> symmetries;
  std::map<std::string, std::string> metadata;  // free-form, e.g. {"affordance", "graspable,containment"}
};

}  // namespace perceptbench
