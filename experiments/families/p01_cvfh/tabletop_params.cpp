// The "p01_tabletop_recognition" family's experiment keys (tabletop_recognition.h lists them) and the
// paper's Table I (paper.tables entry "table1").
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "experiments/families/kit/mesh_folder_dataset.h"
#include "experiments/families/p01_cvfh/tabletop_family.h"
#include "experiments/families/spec_readers.h"
#include "methods/register_builtin.h"

namespace perceptbench::experiments::p01 {
namespace {

namespace fs = std::filesystem;

size_t ModelCount(const TabletopParams& p) {
  if (p.folder) return p.folder->models.size();
  if (p.dataset_kind == "bop") return p.bop.obj_ids.size();
  return p.dataset_kind == "ycb" ? p.ycb_objects.size() : p.categories.size();
}

Status ReadDataset(const ExperimentSpec& spec, TabletopParams* p) {
  const ConfigNode& root = spec.root;
  PB_ASSIGN_OR_RETURN(ConfigNode dataset, root.Child("dataset"));
  PB_RETURN_IF_ERROR(dataset.Read("kind", &p->dataset_kind));
  if (p->dataset_kind == "procedural") {
    PB_ASSIGN_OR_RETURN(ConfigNode categories, dataset.Child("categories"));
    PB_ASSIGN_OR_RETURN(p->categories, ReadCategories(categories));
    if (p->categories.size() < 2) return categories.Error("need at least two categories");
    PB_RETURN_IF_ERROR(dataset.Read("variant", &p->variant, 0, 999));
  } else if (p->dataset_kind == "ycb") {
    PB_ASSIGN_OR_RETURN(ConfigNode objects, dataset.Child("objects"));
    PB_ASSIGN_OR_RETURN(p->ycb_objects, ReadDataFolderNames(objects, "ycb"));
    if (p->ycb_objects.size() < 2) return objects.Error("need at least two objects");
  } else if (p->dataset_kind == "mesh_folder") {
    PB_ASSIGN_OR_RETURN(p->folder, kit::ReadMeshFolderDataset(dataset));
    if (p->folder->models.size() < 2) {
      return dataset.Child("path").value().Error(p->folder->path + ": need at least two models, found " +
                                                 std::to_string(p->folder->models.size()));
    }
  } else if (p->dataset_kind == "bop") {
    PB_RETURN_IF_ERROR(ReadBopDataset(dataset, p));
  } else {
    return dataset.Child("kind").value().Error("expected procedural, ycb, mesh_folder or bop, got '" + p->dataset_kind +
                                               "'");
  }
  if (auto labels = root.OptionalChild("affordance_labels")) {
    PB_ASSIGN_OR_RETURN(std::string rel, labels->AsString());
    fs::path path(rel);
    if (path.is_relative()) path = fs::path(spec.file).parent_path() / path;
    p->affordance_labels = path.string();
  }
  return Status::Ok();
}

/// The three ways to give the scenes: an explicit list, a randomized count, or visibility bins.
/// Returns how many of them the file gives (exactly one is valid).
Result<int> ReadSceneModes(const ConfigNode& scenes, TabletopParams* p) {
  int modes = 0;
  if (auto list = scenes.OptionalChild("objects_per_scene")) {
    PB_ASSIGN_OR_RETURN(auto counts, list->AsDoubleList());
    for (double c : counts) {
      if (c < 1 || c > 30 || c != std::floor(c)) return list->Error("object counts must be integers in [1, 30]");
      p->objects_per_scene.push_back(static_cast<int>(c));
    }
    if (p->objects_per_scene.empty()) return list->Error("list at least one scene");
    ++modes;
  }
  if (scenes.Has("count")) {
    PB_RETURN_IF_ERROR(scenes.Read("count", &p->scene_count, 1, 100000));
    ++modes;
  }
  PB_RETURN_IF_ERROR(scenes.Read("min_objects", &p->min_objects, 1, 30));
  PB_RETURN_IF_ERROR(scenes.Read("max_objects", &p->max_objects, 1, 30));
  if (p->min_objects > p->max_objects) return scenes.Error("min_objects > max_objects");
  if (auto bins = scenes.OptionalChild("visible_fraction_bins")) {
    PB_ASSIGN_OR_RETURN(auto items, bins->Elements());
    for (const auto& item : items) {
      PB_ASSIGN_OR_RETURN(auto pair, item.AsDoubleList());
      if (pair.size() != 2 || !(pair[0] >= 0 && pair[0] < pair[1] && pair[1] <= 1)) {
        return item.Error("expected [low, high] with 0 <= low < high <= 1");
      }
      p->visible_bins.emplace_back(pair[0], pair[1]);
    }
    if (p->visible_bins.empty()) return bins->Error("list at least one bin");
    PB_RETURN_IF_ERROR(scenes.Read("scenes_per_bin", &p->scenes_per_bin, 1, 100000));
    if (p->scenes_per_bin < 1) return scenes.Error("visible_fraction_bins needs scenes_per_bin");
    ++modes;
  }
  return modes;
}

Status ReadScenes(const ConfigNode& root, TabletopParams* p) {
  PB_ASSIGN_OR_RETURN(ConfigNode scenes, root.Child("scenes"));
  PB_ASSIGN_OR_RETURN(int modes, ReadSceneModes(scenes, p));
  if (modes != 1) return scenes.Error("give exactly one of objects_per_scene, count, visible_fraction_bins");
  PB_RETURN_IF_ERROR(scenes.Read("num_occluders", &p->scene.num_occluders, 0, 29));
  PB_RETURN_IF_ERROR(scenes.Read("occluder_max_gap_m", &p->scene.occluder_max_gap_m, 0.0, 2.0));
  PB_RETURN_IF_ERROR(scenes.Read("min_gap_m", &p->scene.min_gap_m, 0.0, 1.0));
  PB_RETURN_IF_ERROR(scenes.Read("upright", &p->scene.upright));
  if (scenes.Has("resting_weighting")) {
    std::string weighting;
    PB_RETURN_IF_ERROR(scenes.Read("resting_weighting", &weighting));
    bool known = false;
    for (const auto& [value, name] : EnumNames(RestingPoseWeighting{})) {
      if (weighting == name) {
        p->scene.resting.weighting = value;
        known = true;
      }
    }
    if (!known) {
      return scenes.Child("resting_weighting").value().Error("expected face_area or quasi_static, got '" + weighting + "'");
    }
  }
  PB_RETURN_IF_ERROR(scenes.Read("max_scene_attempts", &p->scene.max_scene_attempts, 1, 100000));
  PB_RETURN_IF_ERROR(scenes.Read("table_size_x_m", &p->scene.table_size_x_m, 0.1, 10.0));
  PB_RETURN_IF_ERROR(scenes.Read("table_size_y_m", &p->scene.table_size_y_m, 0.1, 10.0));
  PB_RETURN_IF_ERROR(scenes.Read("min_in_frame_fraction", &p->min_in_frame_fraction, 0.0, 1.0));
  PB_RETURN_IF_ERROR(scenes.Read("min_visible_px", &p->min_visible_px, -1, 10000000));
  return scenes.Read("max_view_redraws", &p->max_view_redraws, 1, 100000);
}

Status ReadSensingAndPipeline(const ConfigNode& root, const Registries& registries, TabletopParams* p) {
  if (auto camera = root.OptionalChild("camera")) PB_RETURN_IF_ERROR(ReadCameraSize(*camera, &p->width, &p->height));
  if (auto noise = root.OptionalChild("noise")) {
    PB_RETURN_IF_ERROR(noise->Read("model", &p->noise));
    if (p->noise != "none" && p->noise != "kinect") {
      return noise->Child("model").value().Error("expected none or kinect, got '" + p->noise + "'");
    }
  }
  p->train_views.subdivision_level = 1;  // 42 views (paper Sec. IV-A)
  if (auto v = root.OptionalChild("train_views")) PB_RETURN_IF_ERROR(ReadViewSampling(*v, &p->train_views));
  if (auto seg = root.OptionalChild("segmentation")) {
    PB_RETURN_IF_ERROR(ReadTabletopSegmentationParams(*seg, &p->segmentation));
  }
  if (auto eval = root.OptionalChild("evaluation")) {
    PB_RETURN_IF_ERROR(eval->Read("correct_mssd_fraction", &p->correct_mssd_fraction, 1e-6, 10.0));
    PB_RETURN_IF_ERROR(eval->Read("stable_pose_tolerance_deg", &p->stable_pose_tolerance_deg, 0.0, 90.0));
    PB_RETURN_IF_ERROR(eval->Read("visual_mssd_fraction", &p->visual_mssd_fraction, 1e-6, 10.0));
    PB_RETURN_IF_ERROR(eval->Read("vsd_tau_m", &p->vsd_tau_m, 1e-6, 10.0));
    PB_RETURN_IF_ERROR(eval->Read("vsd_delta_m", &p->vsd_delta_m, 0.0, 10.0));
    PB_RETURN_IF_ERROR(eval->Read("vsd_threshold", &p->vsd_threshold, 1e-6, 1.0));
    PB_RETURN_IF_ERROR(eval->Read("symmetries", &p->scoring_symmetries));
    if (p->scoring_symmetries != "geometric" && p->scoring_symmetries != "appearance") {
      return eval->Child("symmetries").value().Error("expected geometric or appearance, got '" +
                                                     p->scoring_symmetries + "'");
    }
  }
  PB_ASSIGN_OR_RETURN(ConfigNode methods, root.Child("methods"));
  PB_ASSIGN_OR_RETURN(p->methods, ReadMethodSpecs(methods, [&](const ConfigNode& item, MethodSpec* m) {
                        return CheckCreatable(registries.pose_estimators, *m, item);
                      }));
  return Status::Ok();
}

/// paper.tables: this family lays out `table1` (one column per method label: objects recognised per
/// scene); any other table id is an error at its entry.
Status ReadPaperTable(const ExperimentSpec& spec, TabletopParams* p) {
  for (const PaperTable& table : spec.paper_tables) {
    if (table.id != kPaperTableId) {
      return table.node.Error("paper.tables: p01_tabletop_recognition lays out table '" + std::string(kPaperTableId) +
                              "' only, not '" + table.id + "'");
    }
    p->paper_table_title = table.title;
    for (const PaperTableColumn& c : table.columns) {
      PaperColumn col{c.key, c.header, {}};
      for (double v : c.values) col.per_scene.push_back(static_cast<int>(v));
      bool known = false;
      for (const auto& m : p->methods) known = known || m.label == col.method;
      if (!known) return c.node.Child("key").value().Error("not a method label of this experiment");
      p->paper_columns.push_back(std::move(col));
    }
  }
  return Status::Ok();
}

/// Checks across blocks, and the scene params every trial starts from.
Status FinishScenes(const ConfigNode& root, TabletopParams* p) {
  const ConfigNode scenes = root.Child("scenes").value();
  for (int n : p->objects_per_scene) {
    if (static_cast<size_t>(n) > ModelCount(*p)) return scenes.Error("a scene needs more objects than there are models");
  }
  if (static_cast<size_t>(p->max_objects) > ModelCount(*p) && p->scene_count > 0) {
    return scenes.Child("max_objects").value().Error("more objects per scene than models (each model appears once)");
  }
  if (p->min_visible_px < 0) p->min_visible_px = p->segmentation.min_cluster_points;
  p->scene.visibility_intrinsics = CameraIntrinsics::KinectV1(std::min(p->width, 320), std::min(p->height, 240));
  p->scene.num_cameras = 1;
  const Status valid_scene = p->scene.Validate();
  if (!valid_scene.ok()) return scenes.Error(valid_scene.message());
  return Status::Ok();
}

}  // namespace

Status ReadTabletopParams(const ExperimentSpec& spec, const Registries& registries, TabletopParams* p) {
  PB_RETURN_IF_ERROR(ReadDataset(spec, p));
  if (p->dataset_kind != "bop") PB_RETURN_IF_ERROR(ReadScenes(spec.root, p));
  PB_RETURN_IF_ERROR(ReadSensingAndPipeline(spec.root, registries, p));
  PB_RETURN_IF_ERROR(ReadPaperTable(spec, p));
  if (p->dataset_kind == "bop") return ReadBopScenes(spec.root, p);
  return FinishScenes(spec.root, p);
}

}  // namespace perceptbench::experiments::p01
