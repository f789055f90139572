// The model set of the "p01_tabletop_recognition" family: loading (procedural CAD or YCB meshes),
// the per-model data scoring needs (evaluation points, symmetries, diameter, affordances) and the
// methods' training views.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "datasets/core/data_root.h"
#include "datasets/core/rng.h"
#include "datasets/mesh_io/mesh_loader.h"
#include "datasets/procedural/cad_library.h"
#include "experiments/evaluators/nearest_neighbor.h"
#include "experiments/families/p01_cvfh/tabletop_family.h"
#include "renderers/views/organized_cloud.h"

namespace perceptbench::experiments::p01 {
namespace {

/// "YcbMasterChefCan" -> "ycb_master_chef_can" (a snake_case model id).
std::string YcbModelId(const std::string& name) {
  std::string id;
  for (char ch : name) {
    if (std::isupper(static_cast<unsigned char>(ch)) && !id.empty()) id += '_';
    id += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  }
  return id;
}

Result<std::vector<CadModel>> LoadModels(const TabletopParams& p, uint64_t seed) {
  if (p.dataset_kind == "bop") return LoadBopModelSet(p);
  std::vector<CadModel> models;
  if (p.dataset_kind == "procedural") {
    for (const auto& c : p.categories) {
      PB_ASSIGN_OR_RETURN(CadModel m, procedural::MakeCadModel(c, p.variant, seed));
      models.push_back(std::move(m));
    }
    return models;
  }
  if (p.dataset_kind == "mesh_folder") {
    for (const MeshFolderModel& m : p.folder->models) models.push_back(m.model);
    return models;
  }
  PB_ASSIGN_OR_RETURN(const std::string ycb, FindDataPath("ycb"));  // NotFound: the real data is absent
  for (const auto& name : p.ycb_objects) {
    const std::string path = ycb + "/" + name + "/textured_simple_reoriented.obj";
    if (!std::filesystem::is_regular_file(path)) return IoError("missing input: " + path + " does not exist");
    const std::string id = YcbModelId(name);
    PB_ASSIGN_OR_RETURN(CadModel m, LoadCadModel(path, id, id));
    models.push_back(std::move(m));
  }
  return models;
}

/// Marks `pm` spherical when two continuous symmetry axes cross at one point (PreparedModel).
void DetectSphericalSymmetry(PreparedModel* pm) {
  const std::vector<Symmetry>& symmetries = pm->model.symmetries;
  for (size_t a = 0; a < symmetries.size() && !pm->spherical; ++a) {
    for (size_t b = a + 1; b < symmetries.size() && !pm->spherical; ++b) {
      const Symmetry& sa = symmetries[a];
      const Symmetry& sb = symmetries[b];
      if (sa.kind != Symmetry::Kind::kContinuous || sb.kind != Symmetry::Kind::kContinuous) continue;
      const bool crossing = sa.axis.normalized().cross(sb.axis.normalized()).norm() > 1e-3;
      // Both axes pass through sa.offset: sb's axis line contains sa.offset.
      const Eigen::Vector3d d = sa.offset - sb.offset;
      const bool common_point = (d - d.dot(sb.axis.normalized()) * sb.axis.normalized()).norm() < 1e-6;
      if (crossing && common_point) {
        pm->spherical = true;
        pm->centre = sa.offset;
      }
    }
  }
}

/// Vertex distance within which a candidate rotation counts as mapping the mesh onto itself, metres
/// (float vertices of models up to ~1 m: rounding is ~1e-7 m; 10 um is far below any tessellation).
constexpr double kSymmetryVertexTolerance = 1e-5;

/// Whether T maps every vertex of `mesh` to within kSymmetryVertexTolerance of a vertex.
bool MapsVerticesOntoVertices(const Mesh& mesh, const evaluators::NearestNeighborIndex& index, const Eigen::Isometry3d& T) {
  for (const Eigen::Vector3f& v : mesh.vertices) {
    if (!(index.NearestDistance(T * v.cast<double>()) <= kSymmetryVertexTolerance)) return false;
  }
  return true;
}

/// Whether `symmetries` already imply `T`: one of their transforms (SymmetryTransformations, continuous
/// axes discretised in steps of ~1.1 degrees) is within 1 degree and 1 mm of it.
bool Implied(const std::vector<Symmetry>& symmetries, const Eigen::Isometry3d& T) {
  const auto transforms = evaluators::SymmetryTransformations(symmetries);
  if (!transforms.ok()) return false;
  for (const Eigen::Isometry3d& S : transforms.value()) {
    if (evaluators::RotationErrorDeg(S.rotation(), T.rotation()) < 1.0 &&
        (S.translation() - T.translation()).norm() < 1e-3) {
      return true;
    }
  }
  return false;
}

/// `labels`: the affordance labels file, nullptr without one.
Result<PreparedModel> PrepareModel(const CadModel& m, const aff::AffordanceLabels* labels, bool geometric) {
  PreparedModel pm;
  pm.model = m;
  const auto& verts = m.mesh->vertices;
  const size_t stride = std::max<size_t>(1, verts.size() / 1500);  // about 1500 evaluation points
  for (size_t i = 0; i < verts.size(); i += stride) pm.points.push_back(verts[i].cast<double>());
  pm.scoring_symmetries = geometric ? GeometricSymmetries(m) : m.symmetries;
  auto syms = evaluators::SymmetryTransformations(pm.scoring_symmetries);
  if (!syms.ok()) return syms.status().WithContext(m.id);
  pm.syms = std::move(syms).value();
  DetectSphericalSymmetry(&pm);
  pm.diameter = m.mesh->Diameter();
  if (labels == nullptr) return pm;
  const aff::ModelAffordanceLabels* l = labels->Find(m);
  if (l == nullptr) return pm;
  PB_ASSIGN_OR_RETURN(pm.affordances, aff::BuildAffordanceModel(m, *l));
  pm.has_affordances = true;
  return pm;
}

}  // namespace

std::vector<Symmetry> GeometricSymmetries(const CadModel& model) {
  std::vector<Symmetry> out = model.symmetries;
  if (model.mesh == nullptr || model.mesh->vertices.empty()) return out;
  std::vector<Eigen::Vector3d> vertices;
  vertices.reserve(model.mesh->vertices.size());
  for (const Eigen::Vector3f& v : model.mesh->vertices) vertices.push_back(v.cast<double>());
  const evaluators::NearestNeighborIndex index(vertices);
  const Eigen::AlignedBox3f box = model.mesh->Bounds();
  const Eigen::Vector3d centre = box.center().cast<double>();
  const Eigen::Vector3d sides = box.sizes().cast<double>();
  const double pi = 3.14159265358979323846;
  for (int a = 0; a < 3; ++a) {
    std::vector<double> angles = {pi};
    const double s1 = sides[(a + 1) % 3], s2 = sides[(a + 2) % 3];
    if (std::abs(s1 - s2) <= kSymmetryVertexTolerance) angles = {pi, pi / 2, -pi / 2};
    for (double angle : angles) {
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::Unit(a)).toRotationMatrix();
      T.translation() = centre - T.linear() * centre;
      if (Implied(out, T) || !MapsVerticesOntoVertices(*model.mesh, index, T)) continue;
      Symmetry s;
      s.kind = Symmetry::Kind::kDiscrete;
      s.transform = T.matrix();
      out.push_back(s);
    }
  }
  return out;
}

Result<std::vector<PreparedModel>> PrepareModels(const TabletopParams& p, uint64_t seed) {
  PB_ASSIGN_OR_RETURN(std::vector<CadModel> models, LoadModels(p, seed));
  aff::AffordanceLabels labels;
  const bool with_labels = !p.affordance_labels.empty();
  if (with_labels) {
    PB_ASSIGN_OR_RETURN(labels, aff::LoadAffordanceLabels(p.affordance_labels));
  }
  std::vector<PreparedModel> prepared;
  for (const auto& m : models) {
    PB_ASSIGN_OR_RETURN(PreparedModel pm,
                        PrepareModel(m, with_labels ? &labels : nullptr, p.scoring_symmetries == "geometric"));
    prepared.push_back(std::move(pm));
  }
  return prepared;
}

Result<PoseTrainingSet> RenderTrainingSet(const std::vector<PreparedModel>& models, const TabletopParams& p,
                                          uint64_t seed, WorkerContext& context) {
  PB_ASSIGN_OR_RETURN(std::vector<Pose> poses, SampleViews(p.train_views));
  PoseTrainingSet training;
  const CameraIntrinsics K = TrainingCamera(p);
  RenderOptions options;
  options.mask = false;
  for (const auto& pm : models) {
    training.models.push_back(pm.model);
    for (size_t k = 0; k < poses.size(); ++k) {
      PB_RETURN_IF_ERROR(context.stop().Check("rendering the training views"));
      PB_ASSIGN_OR_RETURN(RenderedView view, context.RenderCached(pm.model.id, *pm.model.mesh, K, poses[k], options));
      auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGB>>();
      ToOrganizedCloud(view, cloud.get());
      TrainingView tv;
      tv.model_id = pm.model.id;
      char id[160];
      std::snprintf(id, sizeof(id), "%s/view_%03zu", pm.model.id.c_str(), k);
      tv.view.id = id;
      tv.view.cloud = cloud;
      tv.view.intrinsics = K;
      tv.view.seed = StreamSeed(seed, id, "method");
      tv.T_cam_obj = poses[k].inverse();
      training.views.push_back(std::move(tv));
    }
  }
  return training;
}

double MssdOverDiameter(const PreparedModel& m, const Pose& T_est, const Pose& T_true) {
  if (m.spherical) return (T_est * m.centre - T_true * m.centre).norm() / m.diameter;
  return evaluators::Mssd(T_est, T_true, m.points, m.syms) / m.diameter;
}

const PreparedModel& FindModel(const std::vector<PreparedModel>& models, const std::string& id) {
  for (const auto& pm : models) {
    if (pm.model.id == id) return pm;
  }
  PB_CHECK(false) << "unknown model " << id;
  return models.front();
}

}  // namespace perceptbench::experiments::p01
