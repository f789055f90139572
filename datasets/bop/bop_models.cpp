#include "datasets/bop/bop_models.h"

#include <filesystem>

#include "datasets/mesh_io/mesh_loader.h"

namespace perceptbench {

std::string BopModelId(int obj_id) { return "obj_" + BopId(obj_id); }

Result<std::vector<CadModel>> LoadBopModels(const BopReader& reader, const std::map<int, BopModelInfo>& infos,
                                            const std::vector<int>& obj_ids) {
  MeshLoadOptions options;
  options.unit_scale_m = 0.001;  // BOP models are in millimetres
  std::vector<CadModel> models;
  for (int obj_id : obj_ids) {
    const auto info = infos.find(obj_id);
    if (info == infos.end()) {
      return InvalidInput(reader.dataset_dir() + "/models/models_info.json: no entry for obj_id " +
                          std::to_string(obj_id));
    }
    const std::string path = reader.ModelPath(obj_id);
    if (!std::filesystem::exists(path)) return NotFound(path + ": BOP model file does not exist");
    const std::string id = BopModelId(obj_id);
    PB_ASSIGN_OR_RETURN(CadModel model, LoadCadModel(path, id, id, options));
    model.symmetries = info->second.symmetries;
    model.metadata["bop_obj_id"] = std::to_string(obj_id);
    models.push_back(std::move(model));
  }
  return models;
}

}  // namespace perceptbench
