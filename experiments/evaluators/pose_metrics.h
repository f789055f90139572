// 6-DoF pose-error functions, ported from bop_toolkit_lib/pose_error.py (thodan/bop_toolkit) and checked
// against its formulas on hand-computed fixtures (tests/experiments/evaluators/pose_metrics_test.cpp).
//
// One signature family (house style, aesthetics.md synthesis item 9):
//   double Error(const Pose& T_est, const Pose& T_gt, const ModelPoints& points, ...)
// Poses are T_cam_obj (model frame -> camera frame; BOP cam_R_m2c / cam_t_m2c), metres. Camera frame:
// x right, y down, z forward. Model points are in the model frame, metres (BOP uses mm; every length here
// is metres, so BOP thresholds given as fractions of the diameter carry over unchanged).
// Empty `points` or a non-finite pose gives NaN for the point-based errors (documented, never UB).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "datasets/core/camera.h"    // Pose, CameraIntrinsics (header-only use)
#include "datasets/core/status.h"
#include "datasets/mesh.h"       // Symmetry (BOP models_info.json symmetries_discrete / _continuous)

namespace perceptbench::evaluators {

/// Model points in the model frame, metres (BOP models_eval vertices).
using ModelPoints = std::vector<Eigen::Vector3d>;
/// Symmetry transforms S (model frame -> model frame) with the model looking the same under each;
/// the first one is the identity. Produced by SymmetryTransformations().
using SymmetryTransforms = std::vector<Eigen::Isometry3d>;

/// BOP's default step for discretising continuous symmetries (scripts/eval_bop19_pose.py
/// "max_sym_disc_step": 0.01, a fraction of the object diameter).
constexpr double kBopMaxSymDiscStep = 0.01;

/// The set of symmetry transforms of an object, as bop_toolkit_lib/misc.py get_symmetry_transformations:
/// - discrete set D = {identity} + every kDiscrete transform;
/// - every kContinuous symmetry (axis a through `offset` o) is discretised into
///   n = ceil(pi / max_sym_disc_step) rotations R_i = Rot(a, i * 2 pi / n), i = 0..n-1, t_i = o - R_i o.
///   A vertex at distance r <= diameter / 2 from the axis then moves at most
///   r * 2 pi / n <= pi * diameter / n <= max_sym_disc_step * diameter between consecutive steps;
/// - the result is every composition C * S_d (continuous after discrete: R = R_c R_d, t = R_c t_d + t_c)
///   for S_d in D and C in the flat list of all discretised continuous transforms, or D itself when there
///   are no continuous symmetries. (Like bop_toolkit, several continuous symmetries are not composed with
///   each other.) With the default step one continuous axis gives 315 transforms.
/// Bad input (Status kInvalidInput): max_sym_disc_step <= 0 or non-finite, a zero or non-finite axis, or a
/// discrete transform that is not rigid (rotation part not orthonormal within 1e-6).
Result<SymmetryTransforms> SymmetryTransformations(const std::vector<Symmetry>& symmetries,
                                                   double max_sym_disc_step = kBopMaxSymDiscStep);

/// Rotation error in degrees, in [0, 180]: the angle of R_est^T R_gt,
/// acos(clamp((trace(R_est^T R_gt) - 1) / 2, -1, 1)) (bop pose_error.re; the clamp avoids NaN from rounding).
double RotationErrorDeg(const Eigen::Matrix3d& R_est, const Eigen::Matrix3d& R_gt);
double RotationErrorDeg(const Pose& T_est, const Pose& T_gt);

/// Translation error ||t_gt - t_est||_2, metres (bop pose_error.te).
double TranslationError(const Eigen::Vector3d& t_est, const Eigen::Vector3d& t_gt);
double TranslationError(const Pose& T_est, const Pose& T_gt);

/// ADD, Average Distance of model points (Hinterstoisser et al., ACCV 2012; bop pose_error.add):
///   mean_x || T_est x - T_gt x ||, metres. NaN for empty points.
double Add(const Pose& T_est, const Pose& T_gt, const ModelPoints& points);

/// ADI / ADD-S, for objects with indistinguishable views (Hinterstoisser et al., ACCV 2012;
/// bop pose_error.adi): mean over the GT-posed points of the distance to the nearest estimate-posed point,
///   mean_{x} min_{y} || T_gt x - T_est y ||, metres.
/// Exact nearest neighbours through NearestNeighborIndex (bop uses scipy cKDTree, also exact). NaN for
/// empty points.
double Adi(const Pose& T_est, const Pose& T_gt, const ModelPoints& points);

/// MSSD, Maximum Symmetry-aware Surface Distance (Hodan et al., BOP Challenge 2019; bop pose_error.mssd):
///   min_{S in syms} max_x || T_est x - T_gt S x ||, metres.
/// An empty `syms` is treated as {identity}. NaN for empty points. BOP19 divides it by the diameter
/// before thresholding (see pose_recall.h).
double Mssd(const Pose& T_est, const Pose& T_gt, const ModelPoints& points, const SymmetryTransforms& syms);

/// MSPD, Maximum Symmetry-aware Projection Distance (BOP Challenge 2019; bop pose_error.mspd), pixels:
///   min_{S in syms} max_x || proj(K, T_est x) - proj(K, T_gt S x) ||,
/// proj(K, p) = (fx p.x / p.z + cx, fy p.y / p.z + cy) as bop misc.project_pts (zero skew). Like bop, points
/// behind the camera are projected anyway (a point with z = 0 gives inf). An empty `syms` is treated as
/// {identity}; NaN for empty points. BOP19 multiplies it by 640 / image width before thresholding.
double Mspd(const Pose& T_est, const Pose& T_gt, const CameraIntrinsics& K, const ModelPoints& points,
            const SymmetryTransforms& syms);

/// Mean 2D reprojection distance of model points in pixels (Brachmann et al., CVPR 2016; bop
/// pose_error.proj): mean_x || proj(K, T_est x) - proj(K, T_gt x) ||. NaN for empty points.
double ProjectionError(const Pose& T_est, const Pose& T_gt, const CameraIntrinsics& K, const ModelPoints& points);

}  // namespace perceptbench::evaluators
