// The models of a BOP data set as CadModels: models/obj_<id:06d>.ply (millimetres on disk, as BOP
// specifies) scaled to metres, with the symmetries of models/models_info.json (BOP notation:
// symmetries_discrete 4x4 row-major with translation in mm, symmetries_continuous {axis, offset mm}).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "datasets/bop/bop_reader.h"
#include "datasets/core/status.h"
#include "datasets/mesh.h"

namespace perceptbench {

/// "obj_000005": the model id (and category) a BOP object gets.
std::string BopModelId(int obj_id);

/// Loads every object of `obj_ids` (each must be in `infos`, i.e. models_info.json) in that order.
/// Errors name the PLY file (missing or malformed) or the id absent from models_info.json.
Result<std::vector<CadModel>> LoadBopModels(const BopReader& reader, const std::map<int, BopModelInfo>& infos,
                                            const std::vector<int>& obj_ids);

}  // namespace perceptbench
