// The "p07_retrieval" family's experiment keys (p07_family.h lists them).
#include <algorithm>
#include <set>

#include "datasets/procedural/cad_library.h"
#include "experiments/families/p07_odufinder/p07_family.h"
#include "experiments/families/spec_readers.h"
#include "methods/register_builtin.h"

namespace perceptbench::experiments::p07 {

Status ReadProductLibrary(const ConfigNode& node, textures::ProductLibrarySpec* spec) {
  PB_RETURN_IF_ERROR(node.Read("categories", &spec->categories));
  PB_RETURN_IF_ERROR(node.Read("instances_per_category", &spec->instances_per_category, 1, 2000));
  PB_RETURN_IF_ERROR(node.Read("flavours_per_family", &spec->flavours_per_family, 1, 50));
  std::string style;
  PB_RETURN_IF_ERROR(node.Read("style", &style));
  if (!style.empty()) {
    bool known = false;
    for (const auto& [value, name] : EnumNames(textures::ArtworkStyle{})) {
      if (style == name) spec->texture.style = value, known = true;
    }
    if (!known) return node.Child("style").value().Error("style must be rich, minimal or dense, not '" + style + "'");
  }
  if (Status s = spec->Validate(); !s.ok()) return node.Error(s.message());
  return Status::Ok();
}

namespace {

Status ReadDatabase(const ConfigNode& root, uint64_t seed, P07Params* p) {
  PB_ASSIGN_OR_RETURN(ConfigNode dataset, root.Child("dataset"));
  PB_ASSIGN_OR_RETURN(ConfigNode kind_node, dataset.Child("kind"));
  PB_ASSIGN_OR_RETURN(std::string kind, kind_node.AsString());
  if (kind != "product_textures") return kind_node.Error("p07_retrieval supports dataset kind 'product_textures'");
  PB_RETURN_IF_ERROR(ReadProductLibrary(dataset, &p->db.library));
  p->db.library.seed = seed;
  p->db.categories = p->db.library.categories;
  for (const std::string& category : p->db.library.categories) {
    for (int v = 0; v < p->db.library.instances_per_category; ++v) {
      p->db.objects.push_back({category, procedural::CadModelId(category, v)});
    }
  }
  if (auto unknown = root.OptionalChild("unknown_objects")) {
    p->has_unknown = true;
    PB_RETURN_IF_ERROR(ReadProductLibrary(*unknown, &p->unknown_library));
    int unknown_seed = 1;
    PB_RETURN_IF_ERROR(unknown->Read("seed", &unknown_seed, 0, 1 << 30));
    p->unknown_library.seed = static_cast<uint64_t>(unknown_seed);
  }
  p->db.database_views.kind = ViewKind::kYawRing;  // Sec. VII-A: 3-4 views per object
  p->db.database_views.count = 4;
  p->db.database_views.elevation_deg = 10.0;
  p->db.database_views.radius_m = 0.6;
  if (auto views = root.OptionalChild("database_views")) PB_RETURN_IF_ERROR(ReadViewSampling(*views, &p->db.database_views));
  PB_RETURN_IF_ERROR(root.Read("database_frame_fill", &p->db.database_frame_fill, 0.0, 1.0));
  p->db.width = 640;
  p->db.height = 480;
  if (auto camera = root.OptionalChild("camera")) PB_RETURN_IF_ERROR(ReadCameraSize(*camera, &p->db.width, &p->db.height));
  return Status::Ok();
}

Status ReadScenes(const ConfigNode& root, P07Params* p) {
  std::set<std::string> known;
  for (const auto& o : p->db.objects) known.insert(o.id);
  if (p->has_unknown) {
    for (const std::string& category : p->unknown_library.categories) {
      for (int v = 0; v < p->unknown_library.instances_per_category; ++v) {
        known.insert("unknown_" + procedural::CadModelId(category, v));
      }
    }
  }
  PB_ASSIGN_OR_RETURN(ConfigNode scenes, root.Child("scenes"));
  PB_ASSIGN_OR_RETURN(std::vector<ConfigNode> items, scenes.Elements());
  if (items.empty()) return scenes.Error("list at least one scene");
  std::set<std::string> names;
  for (const ConfigNode& item : items) {
    KitchenScene s;
    PB_RETURN_IF_ERROR(item.Read("name", &s.name));
    if (s.name.empty() || !names.insert(s.name).second) return item.Error("each scene needs a distinct name");
    PB_RETURN_IF_ERROR(item.Read("objects", &s.objects));
    if (s.objects.empty()) return item.Error("list at least one object");
    for (const std::string& id : s.objects) {
      if (!known.count(id)) return item.Child("objects").value().Error("unknown object id '" + id + "'");
    }
    PB_RETURN_IF_ERROR(item.Read("cameras", &s.cameras, 1, 1000));
    p->scenes.push_back(std::move(s));
  }
  return Status::Ok();
}

Status ReadTable(const ConfigNode& root, P07Params* p) {
  TabletopSceneParams& t = p->table;
  t.upright = true;  // products stand on their base, as on a kitchen table
  t.table_size_x_m = 1.0;
  t.table_size_y_m = 0.7;
  if (auto table = root.OptionalChild("table")) {
    PB_RETURN_IF_ERROR(table->Read("table_size_x_m", &t.table_size_x_m, 0.2, 5.0));
    PB_RETURN_IF_ERROR(table->Read("table_size_y_m", &t.table_size_y_m, 0.2, 5.0));
    PB_RETURN_IF_ERROR(table->Read("camera_height_min_m", &t.camera_height_min_m, 0.8, 2.5));
    PB_RETURN_IF_ERROR(table->Read("camera_height_max_m", &t.camera_height_max_m, 0.8, 2.5));
    PB_RETURN_IF_ERROR(table->Read("camera_tilt_min_deg", &t.camera_tilt_min_deg, 0.0, 89.0));
    PB_RETURN_IF_ERROR(table->Read("camera_tilt_max_deg", &t.camera_tilt_max_deg, 0.0, 89.0));
    if (Status s = t.Validate(); !s.ok()) return table->Error(s.message());
  }
  if (auto seg = root.OptionalChild("segmentation")) PB_RETURN_IF_ERROR(ReadTabletopSegmentationParams(*seg, &p->segmentation));
  if (auto error = root.OptionalChild("roi_extrinsic_error")) {
    p->report_roi_iou = true;
    PB_RETURN_IF_ERROR(error->Read("rotation_deg", &p->roi_extrinsic_rotation_deg, 0.0, 45.0));
    PB_RETURN_IF_ERROR(error->Read("translation_m", &p->roi_extrinsic_translation_m, 0.0, 1.0));
  }
  return root.Read("roi_padding_px", &p->roi_padding_px, 0, 200);
}

Status ReadMethodsAndLearning(const ConfigNode& root, const Registries& registries, P07Params* p) {
  PB_ASSIGN_OR_RETURN(ConfigNode methods, root.Child("methods"));
  PB_ASSIGN_OR_RETURN(p->db.methods, ReadMethodSpecs(methods, [&](const ConfigNode& item, MethodSpec* m) {
                        return CheckCreatable(registries.image_retrievers, *m, item);
                      }));
  if (p->db.methods.empty()) return methods.Error("list at least one method");
  auto learn = root.OptionalChild("learn");
  if (!learn) return Status::Ok();
  if (!p->has_unknown) return learn->Error("learn needs unknown_objects (the objects to learn)");
  PB_RETURN_IF_ERROR(learn->Read("methods", &p->learn_methods));
  for (const std::string& label : p->learn_methods) {
    bool found = false;
    for (const MethodSpec& m : p->db.methods) found = found || m.label == label;
    if (!found) return learn->Child("methods").value().Error("no method labelled '" + label + "'");
  }
  p->learn_sources = {LearnSource::kInHand};
  if (auto sources = learn->OptionalChild("sources")) {
    PB_ASSIGN_OR_RETURN(std::vector<ConfigNode> items, sources->Elements());
    if (items.empty()) return sources->Error("list at least one source (in_hand, flagged_views)");
    p->learn_sources.clear();
    for (const ConfigNode& item : items) {
      PB_ASSIGN_OR_RETURN(std::string name, item.AsString());
      LearnSource source;
      if (name == "in_hand") {
        source = LearnSource::kInHand;
      } else if (name == "flagged_views") {
        source = LearnSource::kFlaggedViews;
      } else {
        return item.Error("unknown source '" + name + "' (in_hand, flagged_views)");
      }
      if (std::find(p->learn_sources.begin(), p->learn_sources.end(), source) != p->learn_sources.end()) {
        return item.Error("source '" + name + "' listed twice");
      }
      p->learn_sources.push_back(source);
    }
  }
  p->learn_views.kind = ViewKind::kYawRing;  // in-hand rotation about the upright axis (Sec. VI)
  p->learn_views.count = 12;                 // every 30 degrees (the paper gives no step; issue 22)
  p->learn_views.elevation_deg = 10.0;
  p->learn_views.radius_m = 0.6;
  if (auto views = learn->OptionalChild("views")) PB_RETURN_IF_ERROR(ReadViewSampling(*views, &p->learn_views));
  return Status::Ok();
}

}  // namespace

Status ReadP07Params(const ExperimentSpec& spec, const Registries& registries, P07Params* p) {
  const ConfigNode& root = spec.root;
  PB_RETURN_IF_ERROR(ReadDatabase(root, spec.seed, p));
  PB_RETURN_IF_ERROR(ReadScenes(root, p));
  PB_RETURN_IF_ERROR(ReadTable(root, p));
  return ReadMethodsAndLearning(root, registries, p);
}

Result<std::vector<CadModel>> MakeUnknownModels(const P07Params& p) {
  if (!p.has_unknown) return std::vector<CadModel>{};
  PB_ASSIGN_OR_RETURN(std::vector<CadModel> models, textures::MakeProductLibrary(p.unknown_library));
  for (CadModel& m : models) m.id = "unknown_" + m.id;
  return models;
}

std::string LearnedLabel(const std::string& label, LearnSource source) {
  return label + (source == LearnSource::kInHand ? "_learned" : "_learned_flagged");
}

std::vector<LearnedCopy> LearnedCopies(const P07Params& p) {
  std::vector<LearnedCopy> copies;
  for (const std::string& label : p.learn_methods) {
    for (size_t m = 0; m < p.db.methods.size(); ++m) {
      if (p.db.methods[m].label != label) continue;
      for (const LearnSource source : p.learn_sources) copies.push_back({m, source});
    }
  }
  return copies;
}

std::vector<std::string> RowMethodLabels(const P07Params& p) {
  std::vector<std::string> labels = MethodLabels(p.db.methods);
  for (const LearnedCopy& c : LearnedCopies(p)) labels.push_back(LearnedLabel(p.db.methods[c.method].label, c.source));
  return labels;
}

}  // namespace perceptbench::experiments::p07
