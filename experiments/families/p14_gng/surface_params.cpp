// The "surface_reconstruction" family's experiment keys (surface_reconstruction.h lists them).
#include <algorithm>
#include <cmath>

#include "experiments/families/kit/mesh_folder_dataset.h"
#include "experiments/families/p14_gng/surface_family.h"
#include "experiments/families/spec_readers.h"
#include "methods/register_builtin.h"

namespace perceptbench::experiments::p14 {
namespace {

Status CheckDistinct(const std::vector<double>& values, const ConfigNode& node) {
  if (std::set<double>(values.begin(), values.end()).size() != values.size()) return node.Error("duplicate value");
  return Status::Ok();
}

Status ReadDataset(const ConfigNode& root, SurfaceParams* p) {
  PB_ASSIGN_OR_RETURN(ConfigNode dataset, root.Child("dataset"));
  std::string kind = "procedural";
  PB_RETURN_IF_ERROR(dataset.Read("kind", &kind));
  if (kind == "mesh_folder") {  // categories from the sidecar's labels, instances = a category's models
    PB_ASSIGN_OR_RETURN(p->folder, kit::ReadMeshFolderDataset(dataset));
    kit::MeshFolderCategories grouped = kit::GroupByCategory(*p->folder);
    p->categories = std::move(grouped.categories);
    p->by_category = std::move(grouped.models);
    return Status::Ok();
  }
  if (kind != "procedural") {
    return dataset.Child("kind").value().Error("surface_reconstruction supports dataset kinds 'procedural' and 'mesh_folder', got '" + kind + "'");
  }
  PB_ASSIGN_OR_RETURN(ConfigNode categories, dataset.Child("categories"));
  PB_ASSIGN_OR_RETURN(p->categories, ReadCategories(categories));
  if (p->categories.empty()) return categories.Error("list at least one category");
  return dataset.Read("instances_per_category", &p->instances_per_category, 1, 1000);
}

Status ReadSensor(const ConfigNode& root, SurfaceParams* p) {
  p->view.kind = ViewKind::kYawRing;
  p->view.count = 10;
  p->view.elevation_deg = 35.0;  // a table-top robot's look-down angle (not given by p14; a choice)
  p->view.radius_m = 1.0;        // metres; inside the Kinect's 0.5-4 m range (not given; a choice)
  if (auto v = root.OptionalChild("view")) PB_RETURN_IF_ERROR(ReadViewSampling(*v, &p->view));
  if (Status s = p->view.Validate(); !s.ok()) return root.Child("view").value().Error(s.message());
  if (auto camera = root.OptionalChild("camera")) PB_RETURN_IF_ERROR(ReadCameraSize(*camera, &p->width, &p->height));
  PB_RETURN_IF_ERROR(root.Read("max_points", &p->max_points, 10, 1000000));
  auto noise = root.OptionalChild("noise");
  if (!noise) return Status::Ok();
  PB_RETURN_IF_ERROR(noise->Read("model", &p->noise));
  if (p->noise != "none" && p->noise != "kinect" && p->noise != "gaussian") {
    return noise->Child("model").value().Error("expected none, kinect or gaussian, got '" + p->noise + "'");
  }
  PB_RETURN_IF_ERROR(noise->Read("sigma_mm", &p->gaussian_sigma_mm, 0.0, 100.0));
  PB_RETURN_IF_ERROR(noise->Read("added_sigma_mm", &p->added_sigma_mm));
  for (double s : p->added_sigma_mm) {
    if (!(s >= 0 && s <= 200)) return noise->Child("added_sigma_mm").value().Error("each value must be in [0, 200] mm");
  }
  if (p->added_sigma_mm.empty()) return Status::Ok();
  return CheckDistinct(p->added_sigma_mm, noise->Child("added_sigma_mm").value());
}

Status ReadTraceEpochs(const ConfigNode& root, SurfaceParams* p) {
  auto epochs = root.OptionalChild("trace_epochs");
  if (!epochs) return Status::Ok();
  PB_ASSIGN_OR_RETURN(auto list, epochs->AsDoubleList());
  for (double e : list) {
    if (!(e >= 1 && e <= 100000 && e == std::floor(e))) return epochs->Error("epochs are integers >= 1");
    p->trace_epochs.push_back(int(e));
  }
  if (!std::is_sorted(p->trace_epochs.begin(), p->trace_epochs.end()) ||
      std::adjacent_find(p->trace_epochs.begin(), p->trace_epochs.end()) != p->trace_epochs.end()) {
    return epochs->Error("epochs must be strictly increasing");
  }
  return Status::Ok();
}

Status ReadGroundTruthAndPictures(const ConfigNode& root, SurfaceParams* p) {
  if (auto gt = root.OptionalChild("ground_truth")) {
    p->ground_truth = true;
    PB_RETURN_IF_ERROR(gt->Read("enabled", &p->ground_truth));
    PB_RETURN_IF_ERROR(gt->Read("score_input", &p->score_input));
    p->score_input = p->score_input && p->ground_truth;
    double tol_mm = p->score.coverage_tolerance_m * 1e3, spacing_mm = p->score.sample_spacing_m * 1e3;
    PB_RETURN_IF_ERROR(gt->Read("coverage_tolerance_mm", &tol_mm, 0.01, 500.0));
    PB_RETURN_IF_ERROR(gt->Read("sample_spacing_mm", &spacing_mm, 0.1, 100.0));
    p->score.coverage_tolerance_m = tol_mm * 1e-3;
    p->score.sample_spacing_m = spacing_mm * 1e-3;
  }
  if (auto pictures = root.OptionalChild("pictures")) {
    std::vector<std::string> labels;
    PB_RETURN_IF_ERROR(pictures->Read("methods", &labels));
    p->picture_methods.insert(labels.begin(), labels.end());
    PB_RETURN_IF_ERROR(pictures->Read("width", &p->picture.width, 16, 4096));
    PB_RETURN_IF_ERROR(pictures->Read("height", &p->picture.height, 16, 4096));
    PB_RETURN_IF_ERROR(pictures->Read("yaw_deg", &p->picture.yaw_deg, -90.0, 90.0));
    PB_RETURN_IF_ERROR(pictures->Read("points", &p->picture_points));
  }
  return Status::Ok();
}

Status ReadMethods(const ConfigNode& root, const Registries& registries, SurfaceParams* p) {
  PB_ASSIGN_OR_RETURN(ConfigNode methods, root.Child("methods"));
  PB_ASSIGN_OR_RETURN(p->methods, ReadMethodSpecs(methods, [&](const ConfigNode& item, MethodSpec* m) {
                        return CheckCreatable(registries.surface_reconstructors, *m, item);
                      }));
  for (const auto& label : p->picture_methods) {
    bool found = false;
    for (const auto& m : p->methods) found = found || m.label == label;
    if (!found) return root.Child("pictures").value().Error("pictures.methods names unknown label '" + label + "'");
  }
  return Status::Ok();
}

}  // namespace

Status ReadSurfaceParams(const ExperimentSpec& spec, const Registries& registries, SurfaceParams* p) {
  const ConfigNode& root = spec.root;
  PB_RETURN_IF_ERROR(ReadDataset(root, p));
  PB_RETURN_IF_ERROR(ReadSensor(root, p));
  PB_RETURN_IF_ERROR(ReadTraceEpochs(root, p));
  PB_RETURN_IF_ERROR(ReadGroundTruthAndPictures(root, p));
  return ReadMethods(root, registries, p);
}

}  // namespace perceptbench::experiments::p14
