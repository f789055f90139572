// The per-model annotation keys of a mesh folder's `models.yaml` (mesh_folder.h): symmetries in BOP
// notation (models_info.json, Hodan et al. 2018) and affordance names, their validation, and the change of
// the symmetries from the file's frame into the loaded model's frame.
//
//   symmetries_discrete:      # 4x4 row-major rigid transforms T (model = T * model), translation in file units
//     - [-1, 0, 0, 0,  0, 1, 0, 0,  0, 0, -1, 0,  0, 0, 0, 1]
//   symmetries_continuous:    # rotation about `axis` through `offset` (file units, file frame) by any angle
//     - {axis: [0, 1, 0], offset: [0, 0, 0]}
//   affordances: [containment, graspable]   # snake_case names, stored and reported
//
// A discrete matrix must be rigid within kRigidToleranceSidecar (rotation part orthonormal with
// determinant +1, last row 0 0 0 1); its rotation is then snapped to the nearest rotation (SVD), so
// matrices printed with few digits (as in BOP's files) are accepted. An axis must be finite and non-zero.
// Errors are InvalidInput "<file>:<line>:<col>: <key>...: <what>".
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "datasets/mesh.h"

namespace YAML {
class Node;  // yaml-cpp, included by the .cpp only (heavy headers stay where used)
}

namespace perceptbench {

/// Largest deviation (absolute, per matrix entry) of R^T R from I, of det R from 1 and of the last row
/// from (0 0 0 1) that a sidecar's discrete symmetry may have.
inline constexpr double kRigidToleranceSidecar = 1e-3;

/// "<file>:<line>:<col>: " of `node` (1-based), the prefix of every sidecar error.
std::string SidecarAt(const std::string& file, const YAML::Node& node);

/// Appends the symmetries listed by `node` (the value of `symmetries_discrete`, or of
/// `symmetries_continuous` when `continuous`) to *out, in the file's frame and units.
Status ReadSidecarSymmetries(const std::string& file, const YAML::Node& node, bool continuous,
                             std::vector<Symmetry>* out);

/// Reads the value of `affordances`: a list of distinct snake_case names ([a-z0-9_]+), in the given order.
Status ReadSidecarAffordances(const std::string& file, const YAML::Node& node, std::vector<std::string>* out);

/// The symmetries in the loaded model's frame: translations and offsets scaled by `scale_m` (metres per
/// file unit), then conjugated by `A` (scaled file frame -> loaded frame, metres): T' = A T A^-1 for a
/// discrete one; axis' = A.linear() axis, offset' = A offset for a continuous one.
std::vector<Symmetry> SymmetriesToLoadedFrame(const std::vector<Symmetry>& file_frame, double scale_m,
                                              const Eigen::Isometry3d& A);

/// "2 discrete, 1 continuous", or "none", for reports.
std::string DescribeSymmetries(const std::vector<Symmetry>& symmetries);

}  // namespace perceptbench
