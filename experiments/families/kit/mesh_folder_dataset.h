// The `dataset: {kind: mesh_folder, path: ...}` block every family that takes models reads the same way
// (classification, p01 recognition, the p15 database, p14), and what each writes about it in its report:
// the table "dataset_models" (name -> id mapping, category, units, warnings) and the folder's warnings
// (suspicious units, a missing .mtl or texture) in the report's provenance "warnings".
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "datasets/mesh_folder/mesh_folder.h"
#include "experiments/spec/config_node.h"
#include "reports/result_model.h"

namespace perceptbench::experiments::kit {

/// Loads the folder named by `dataset.path` (absolute, or relative to the data root; mesh_folder.h). An
/// error at the `path` key (file:line:col) when the folder cannot be read. Every model's warning is
/// printed on stderr ("warning: ...") here, before any work.
Result<std::shared_ptr<const MeshFolder>> ReadMeshFolderDataset(const ConfigNode& dataset);

/// The models of a folder by category: categories sorted by name, each with the indices (into
/// folder.models) of its models in id order.
struct MeshFolderCategories {
  std::vector<std::string> categories;
  std::vector<std::vector<size_t>> models;  // models[c]: indices of category c's models
};
MeshFolderCategories GroupByCategory(const MeshFolder& folder);

/// The table "dataset_models": name, id, category, source_file, units, unit_scale_m, largest_extent_m,
/// up_axis, symmetries ("1 discrete, 1 continuous" or "none"), affordances, warning; one row per model in id order.
reports::Table DatasetModelsTable(const MeshFolder& folder);

/// Adds DatasetModelsTable and every model's warning (provenance "warnings", shown at the top of
/// report.html and kept in summary.json) to `report`.
void AddMeshFolderReport(const MeshFolder& folder, reports::ExperimentReport* report);

}  // namespace perceptbench::experiments::kit
