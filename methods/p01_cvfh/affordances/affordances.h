// 0-order affordances and hidden 0-order affordances (paper p01, Aldoma, Vincze, Rusu, Sec. II and
// IV-C/D): per-model labels (which affordances an object offers, which of them some stable poses
// hide), per-stable-pose labels, and retrieval after recognition: the recognised pose is aligned
// with the scene's support-plane normal to find the current stable pose, which gives the usable and
// hidden affordances and, for a hidden one, a manipulation hint (a stable pose where it is usable).
//
// Labels are data (experiments/p01_cvfh/affordances.json), not code. The paper's operator labels
// every stable pose of a model in a GUI (Fig. 1); we label *pose classes* by the direction of the
// supporting face in the model frame (e.g. a mug's "upright" = the face normal within 30 deg of
// -z), and every computed stable plane takes the labels of the class it falls in. A stable plane that
// no class covers is an error (an unlabelled stable pose), as an operator could not skip one.
//
// Frames: model frame (CadModel; the procedural library's canonical pose is +z up); camera frame
// (x right, y down, z forward, metres).
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "datasets/mesh.h"
#include "methods/p01_cvfh/affordances/stable_planes.h"

namespace perceptbench::p01 {

/// The paper's set A (Sec. II-A), in snake_case: rollable, containment, liquid_containment,
/// unstable, stackable_onto.
const std::vector<std::string>& PaperAffordances();

/// A class of stable poses of one model, by the outward normal of the supporting face (model frame):
/// a plane belongs to the class when the angle between its normal and `axis_obj` lies in one of
/// `ranges_deg` (inclusive, degrees in [0, 180]).
struct PoseClassLabel {
  std::string name;                                   // e.g. "upright", "lying"
  Eigen::Vector3d axis_obj = Eigen::Vector3d::UnitZ();  // unit
  std::vector<std::pair<double, double>> ranges_deg;
  std::vector<std::string> usable;  // pose-dependent affordances usable in this class (the others are hidden)

  bool Contains(const Eigen::Vector3d& normal_obj) const;
};

/// Labels of one model (or category).
struct ModelAffordanceLabels {
  std::string key;                          // category or model id the labels apply to
  std::vector<std::string> affordances;     // every 0-order affordance the object offers, sorted
  std::vector<std::string> pose_dependent;  // the subset some stable poses hide (hidden 0-order), sorted
  std::vector<PoseClassLabel> pose_classes; // first match wins
};

/// All labels of a data file.
struct AffordanceLabels {
  std::vector<std::string> vocabulary;                  // the affordance set A of the file
  std::map<std::string, ModelAffordanceLabels> models;  // key -> labels
  /// Labels for a model: by model id first, then by category; nullptr when neither is labelled.
  const ModelAffordanceLabels* Find(const CadModel& model) const;
};

/// Parses the JSON labels file (format: experiments/p01_cvfh/affordances.json). `source` names the
/// file in messages; errors name the key path (unknown affordance, pose-dependent affordance not in
/// the model's list, usable affordance not pose-dependent, bad range, unknown key).
Result<AffordanceLabels> ParseAffordanceLabels(const std::string& json_text, const std::string& source);
/// Reads and parses a labels file. An empty path means the tree's experiments/p01_cvfh/affordances.json.
Result<AffordanceLabels> LoadAffordanceLabels(const std::string& path = "");

/// One stable plane of a model with its labels.
struct LabelledStablePlane {
  StablePlane plane;
  std::string pose_class;           // the PoseClassLabel name
  std::vector<std::string> usable;  // pose-dependent affordances usable here, sorted
  std::vector<std::string> hidden;  // pose-dependent affordances hidden here, sorted
};

/// A model ready for affordance retrieval (the training stage of Sec. II-A).
struct AffordanceModel {
  std::string model_id;
  std::vector<std::string> affordances;     // sorted
  std::vector<std::string> pose_dependent;  // sorted
  std::vector<LabelledStablePlane> planes;
};

/// Computes the stable planes of `model` and labels each by its pose class. Error when a stable
/// plane falls in no class (naming the model, the plane and its normal).
Result<AffordanceModel> BuildAffordanceModel(const CadModel& model, const ModelAffordanceLabels& labels,
                                             const StablePlaneParams& params = {});

/// Sec. IV-D: a stable pose where a hidden affordance is usable, and the face the grasp must leave free.
struct ManipulationHint {
  std::string affordance;        // the hidden affordance it makes usable
  int target_plane = -1;         // index into AffordanceModel::planes
  std::string target_pose_class;
  Eigen::Vector3d free_face_normal_obj = Eigen::Vector3d::Zero();  // support face of the target pose (model frame)
  double rotation_deg = 0.0;     // smallest rotation that turns the current support direction onto that face
};

/// What retrieval finds for one recognised object.
struct AffordanceRetrieval {
  int stable_plane = -1;            // index into AffordanceModel::planes; -1: the pose is no stable pose
  std::string pose_class;           // "" when stable_plane = -1
  double support_angle_deg = 180;   // angle between the matched face normal and the table's down direction
  std::vector<std::string> usable;  // sorted: pose-independent affordances + the pose's usable ones
  std::vector<std::string> hidden;  // sorted: pose-dependent affordances not usable now (all when -1)
  std::vector<ManipulationHint> hints;  // one per hidden affordance that some stable pose makes usable
};

/// Sec. IV-C: the stable pose of the model at rotation R_cam_obj standing on a plane whose unit
/// normal, pointing away from the support (towards the object side), is `up_cam` (camera frame):
/// the stable plane (over all its equivalent faces) whose normal, rotated into the camera, is
/// closest to -up_cam, if within `tolerance_deg` (not given in the paper; default 15 deg, above the
/// rotation error of a pose that passes MSSD <= 0.1 diameter for the paper's objects). Otherwise no
/// stable pose, and every pose-dependent affordance is hidden (the paper's rule).
AffordanceRetrieval RetrieveAffordances(const AffordanceModel& model, const Eigen::Matrix3d& R_cam_obj,
                                        const Eigen::Vector3d& up_cam, double tolerance_deg = 15.0);

/// Comma-joined list ("" when empty), for result rows.
std::string JoinNames(const std::vector<std::string>& names);

}  // namespace perceptbench::p01
