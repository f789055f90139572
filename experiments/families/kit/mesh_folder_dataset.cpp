#include "experiments/families/kit/mesh_folder_dataset.h"

#include <nlohmann/json.hpp>

#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <utility>

#include "datasets/mesh_folder/sidecar_annotations.h"
#include "reports/text_format.h"

namespace perceptbench::experiments::kit {
namespace {

// "a, b" in the sidecar's order, "" when there are none.
std::string JoinAffordances(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The terminal gets each distinct warning once per process: a run plans every size of its file, and several
// experiments may read one folder. The dataset_models table and summary.json keep them per experiment.
void PrintWarningOnce(const std::string& warning) {
  static std::mutex mutex;
  static std::set<std::string> printed;
  std::lock_guard<std::mutex> lock(mutex);
  if (printed.insert(warning).second) std::cerr << "warning: " << warning << "\n";
}

}  // namespace

Result<std::shared_ptr<const MeshFolder>> ReadMeshFolderDataset(const ConfigNode& dataset) {
  PB_ASSIGN_OR_RETURN(ConfigNode path_node, dataset.Child("path"));
  PB_ASSIGN_OR_RETURN(const std::string path, path_node.AsString());
  auto folder = LoadMeshFolder(path);
  if (!folder.ok()) return path_node.Error(folder.status().message());
  for (const MeshFolderModel& m : folder->models) {
    if (!m.warning.empty()) PrintWarningOnce(m.warning);
  }
  return std::make_shared<const MeshFolder>(std::move(folder).value());
}

MeshFolderCategories GroupByCategory(const MeshFolder& folder) {
  std::map<std::string, std::vector<size_t>> by_category;
  for (size_t i = 0; i < folder.models.size(); ++i) by_category[folder.models[i].model.category].push_back(i);
  MeshFolderCategories out;
  for (auto& [category, models] : by_category) {
    out.categories.push_back(category);
    out.models.push_back(std::move(models));
  }
  return out;
}

reports::Table DatasetModelsTable(const MeshFolder& folder) {
  using reports::FormatFixedC;
  reports::Table table{"dataset_models",
                       "Models read from " + folder.path + " (name -> id, category, units; warnings)",
                       {"name", "id", "category", "source_file", "units", "unit_scale_m", "largest_extent_m", "up_axis",
                        "symmetries", "affordances", "warning"},
                       {}};
  for (const MeshFolderModel& m : folder.models) {
    table.rows.push_back({m.name, m.model.id, m.model.category, m.source_file, m.units, FormatFixedC(m.unit_scale_m, 6),
                          FormatFixedC(m.largest_extent_m, 4), m.up_axis, DescribeSymmetries(m.model.symmetries),
                          JoinAffordances(m.affordances), m.warning});
  }
  return table;
}

void AddMeshFolderReport(const MeshFolder& folder, reports::ExperimentReport* report) {
  report->tables.push_back(DatasetModelsTable(folder));
  nlohmann::json& provenance = *report->provenance;
  for (const MeshFolderModel& m : folder.models) {
    if (m.warning.empty()) continue;
    if (!provenance.contains("warnings")) provenance["warnings"] = nlohmann::json::array();
    provenance["warnings"].push_back(m.warning);
  }
}

}  // namespace perceptbench::experiments::kit
