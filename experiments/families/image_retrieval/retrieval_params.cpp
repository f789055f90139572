// The "image_retrieval" family's experiment keys (textured_retrieval.h lists them).
#include <nlohmann/json.hpp>

#include "datasets/core/params_codec.h"
#include "datasets/procedural/cad_library.h"
#include "experiments/families/image_retrieval/retrieval_family.h"
#include "experiments/families/kit/mesh_folder_dataset.h"
#include "experiments/families/spec_readers.h"
#include "methods/register_builtin.h"

namespace perceptbench::experiments::retrieval {
namespace {

/// A Params struct with VisitFields (lighting, camera effects, texture) read from a YAML block
/// through the params codec, starting from *out; an error names the block's file:line:col.
template <class P>
Status ReadCodecBlock(const ConfigNode& node, P* out) {
  node.AcceptSubtree();  // the codec rejects unknown keys below
  P parsed = *out;
  Status s = params::UpdateFromJson(nlohmann::json::parse(node.ToJsonText()), &parsed);
  if (s.ok()) s = parsed.Validate();
  if (!s.ok()) return node.Error(s.message());
  *out = std::move(parsed);
  return Status::Ok();
}

Status ReadDataset(const ConfigNode& root, uint64_t seed, RetrievalParams* p) {
  PB_ASSIGN_OR_RETURN(ConfigNode dataset, root.Child("dataset"));
  std::string kind;
  PB_ASSIGN_OR_RETURN(ConfigNode kind_node, dataset.Child("kind"));
  PB_ASSIGN_OR_RETURN(kind, kind_node.AsString());
  if (kind == "mesh_folder") {  // the user's models, textured through their OBJ + MTL (mesh_folder.h)
    PB_ASSIGN_OR_RETURN(p->folder, kit::ReadMeshFolderDataset(dataset));
    for (const MeshFolderModel& m : p->folder->models) p->objects.push_back({m.model.category, m.model.id});
    p->categories = kit::GroupByCategory(*p->folder).categories;
    return Status::Ok();
  }
  if (kind != "product_textures") {
    return kind_node.Error("image_retrieval supports dataset kinds 'product_textures' and 'mesh_folder', got '" +
                           kind + "'");
  }
  PB_RETURN_IF_ERROR(dataset.Read("categories", &p->library.categories));
  PB_RETURN_IF_ERROR(dataset.Read("instances_per_category", &p->library.instances_per_category, 1, 1000));
  if (auto texture = dataset.OptionalChild("texture")) PB_RETURN_IF_ERROR(ReadCodecBlock(*texture, &p->library.texture));
  p->library.seed = seed;
  if (Status s = p->library.Validate(); !s.ok()) return dataset.Error(s.message());
  p->categories = p->library.categories;
  for (const std::string& category : p->library.categories) {
    for (int v = 0; v < p->library.instances_per_category; ++v) {
      p->objects.push_back({category, procedural::CadModelId(category, v)});
    }
  }
  return Status::Ok();
}

Status ReadViews(const ConfigNode& root, const std::string& key, ViewSamplingParams* views) {
  PB_ASSIGN_OR_RETURN(ConfigNode node, root.Child(key));
  return ReadViewSampling(node, views);
}

/// Every entry of `conditions` is read and checked; the one named by query_condition is kept.
Status ReadConditions(const ConfigNode& root, RetrievalParams* p) {
  PB_ASSIGN_OR_RETURN(ConfigNode conditions, root.Child("conditions"));
  PB_ASSIGN_OR_RETURN(auto entries, conditions.Entries());
  if (entries.empty()) return conditions.Error("name at least one condition");
  PB_ASSIGN_OR_RETURN(ConfigNode chosen, root.Child("query_condition"));
  PB_ASSIGN_OR_RETURN(p->condition, chosen.AsString());
  bool found = false;
  std::string names;
  for (const auto& [name, node] : entries) {
    QueryCondition c;
    if (auto effects = node.OptionalChild("camera_effects")) PB_RETURN_IF_ERROR(ReadCodecBlock(*effects, &c.effects));
    if (auto lighting = node.OptionalChild("lighting")) PB_RETURN_IF_ERROR(ReadCodecBlock(*lighting, &c.lighting));
    names += (names.empty() ? "" : ", ") + name;
    if (name != p->condition) continue;
    p->query = c;
    found = true;
  }
  if (!found) return chosen.Error("unknown condition '" + p->condition + "'; conditions: " + names);
  return Status::Ok();
}

Status ReadMethods(const ConfigNode& root, const Registries& registries, RetrievalParams* p) {
  PB_ASSIGN_OR_RETURN(ConfigNode methods, root.Child("methods"));
  PB_ASSIGN_OR_RETURN(p->methods, ReadMethodSpecs(methods, [&](const ConfigNode& item, MethodSpec* m) {
                        return CheckCreatable(registries.image_retrievers, *m, item);
                      }));
  if (p->methods.empty()) return methods.Error("list at least one method");
  return Status::Ok();
}

}  // namespace

Status ReadRetrievalParams(const ExperimentSpec& spec, const Registries& registries, RetrievalParams* p) {
  const ConfigNode& root = spec.root;
  PB_RETURN_IF_ERROR(ReadDataset(root, spec.seed, p));
  PB_RETURN_IF_ERROR(ReadViews(root, "database_views", &p->database_views));
  PB_RETURN_IF_ERROR(ReadViews(root, "query_views", &p->query_views));
  PB_RETURN_IF_ERROR(root.Read("database_frame_fill", &p->database_frame_fill, 0.0, 1.0));
  if (auto camera = root.OptionalChild("camera")) PB_RETURN_IF_ERROR(ReadCameraSize(*camera, &p->width, &p->height));
  if (auto lighting = root.OptionalChild("database_lighting")) {
    PB_RETURN_IF_ERROR(ReadCodecBlock(*lighting, &p->database_lighting));
  }
  PB_RETURN_IF_ERROR(ReadConditions(root, p));
  PB_RETURN_IF_ERROR(root.Read("top_k", &p->top_k, 1, 1000));
  return ReadMethods(root, registries, p);
}

}  // namespace perceptbench::experiments::retrieval
