// The "p07_database" family's experiment keys (p07_database.h lists them).
#include <algorithm>

#include "experiments/families/p07_odufinder/p07_database.h"
#include "experiments/families/p07_odufinder/p07_family.h"
#include "experiments/families/p07_odufinder/p07_photo_database.h"
#include "experiments/families/spec_readers.h"
#include "methods/p07_odufinder/odufinder.h"
#include "methods/register_builtin.h"

namespace perceptbench::experiments::p07 {
namespace {

Status ReadAdding(const ConfigNode& item, Adding* adding) {
  std::string name;
  PB_RETURN_IF_ERROR(item.Read("adding", &name));
  if (name.empty()) return Status::Ok();
  for (const auto& [value, text] : EnumNames(Adding{})) {
    if (name == text) {
      *adding = value;
      return Status::Ok();
    }
  }
  return item.Child("adding").value().Error("adding must be all_at_once or add_without_rebuild, not '" + name + "'");
}

}  // namespace

Status ReadOduMethods(const ConfigNode& methods, const Registries& registries, DatabaseSpec* db) {
  std::vector<Adding> adding;
  PB_ASSIGN_OR_RETURN(std::vector<MethodSpec> specs, ReadMethodSpecs(methods, [&](const ConfigNode& item, MethodSpec* m) {
                        if (m->name != p07::OduFinder::kName) {
                          return item.Error("this family builds p07_odufinder databases, not '" + m->name + "'");
                        }
                        adding.push_back(Adding::kAllAtOnce);
                        PB_RETURN_IF_ERROR(ReadAdding(item, &adding.back()));
                        if (adding.back() == Adding::kAddWithoutRebuild && db->added_objects == 0) {
                          return item.Error("add_without_rebuild needs the database's added_objects > 0");
                        }
                        return CheckCreatable(registries.image_retrievers, *m, item);
                      }));
  if (specs.empty()) return methods.Error("list at least one method");
  for (size_t i = 0; i < specs.size(); ++i) db->methods.push_back({specs[i], adding[i]});
  return Status::Ok();
}

namespace {

/// `photos: {dir, queries}`: the folders listed now, so that a missing or empty one is a spec error.
Status ReadPhotos(const ConfigNode& node, DatabaseSpec* db) {
  PB_ASSIGN_OR_RETURN(ConfigNode photos, node.Child("photos"));
  if (node.Has("products")) return photos.Error("photos and products exclude each other (own photos or rendered products)");
  const auto list = [&](const std::string& key, std::shared_ptr<const PhotoFolder>* out) -> Status {
    std::string path;
    PB_RETURN_IF_ERROR(photos.Read(key, &path));
    if (path.empty()) return Status::Ok();
    Result<PhotoFolder> folder = ListPhotoFolder(path);
    if (!folder.ok()) return photos.Child(key).value().Error(folder.status().message());
    *out = std::make_shared<const PhotoFolder>(std::move(folder).value());
    return Status::Ok();
  };
  PB_RETURN_IF_ERROR(list("dir", &db->photos));
  if (db->photos == nullptr) return photos.Error("photos needs dir: the folder of <object label>/<image files>");
  PB_RETURN_IF_ERROR(list("queries", &db->photo_queries));
  if (db->photo_queries != nullptr) {
    for (const std::string& label : db->photo_queries->labels) {
      if (std::find(db->photos->labels.begin(), db->photos->labels.end(), label) == db->photos->labels.end()) {
        return photos.Child("queries").value().Error("query object folder '" + label + "' has no folder in " +
                                                     db->photos->dir + " (a query's label is its folder's name)");
      }
    }
  }
  PB_RETURN_IF_ERROR(photos.Read("max_side_px", &db->photo_max_side_px, 0, 100000));
  if (db->photo_max_side_px > 0 && db->photo_max_side_px < 16) return photos.Child("max_side_px").value().Error("at least 16 pixels (or 0: as they are)");
  const int objects = static_cast<int>(db->photos->labels.size());
  return node.Read("added_objects", &db->added_objects, 0, objects - 1);
}

}  // namespace

Status ReadDatabaseImages(const ConfigNode& node, uint64_t seed, DatabaseSpec* db) {
  if (node.Has("photos")) return ReadPhotos(node, db);
  PB_ASSIGN_OR_RETURN(ConfigNode products, node.Child("products"));
  PB_RETURN_IF_ERROR(ReadProductLibrary(products, &db->products));
  db->products.seed = seed;
  db->views.kind = ViewKind::kYawRing;  // one frontal photo per product unless the file says otherwise
  db->views.count = 1;
  db->views.elevation_deg = 0.0;
  db->views.radius_m = 0.6;
  if (auto views = node.OptionalChild("views")) PB_RETURN_IF_ERROR(ReadViewSampling(*views, &db->views));
  PB_RETURN_IF_ERROR(node.Read("frame_fill", &db->frame_fill, 0.0, 1.0));
  PB_RETURN_IF_ERROR(node.Read("background_grey", &db->background_grey, 0.0, 1.0));
  const int objects = static_cast<int>(db->products.categories.size()) * db->products.instances_per_category;
  PB_RETURN_IF_ERROR(node.Read("added_objects", &db->added_objects, 0, objects - 1));
  return node.Read("query_objects", &db->query_objects, 0, objects);
}

namespace {

Status ReadDatabase(const ConfigNode& node, const Registries& registries, uint64_t seed, DatabaseSpec* db) {
  PB_RETURN_IF_ERROR(ReadDatabaseImages(node, seed, db));
  PB_ASSIGN_OR_RETURN(ConfigNode methods, node.Child("methods"));
  return ReadOduMethods(methods, registries, db);
}

Status ReadQueries(const ConfigNode& root, QuerySpec* q) {
  q->views.kind = ViewKind::kYawRing;  // other yaws and a higher elevation than the database photos
  q->views.count = 2;
  q->views.elevation_deg = 20.0;
  q->views.yaw_offset_deg = 25.0;
  q->views.radius_m = 0.6;
  auto node = root.OptionalChild("queries");
  if (!node) return Status::Ok();
  if (auto views = node->OptionalChild("views")) PB_RETURN_IF_ERROR(ReadViewSampling(*views, &q->views));
  PB_RETURN_IF_ERROR(node->Read("frame_fill", &q->frame_fill, 0.01, 1.0));
  return node->Read("background_grey", &q->background_grey, 0.0, 1.0);
}

Status ReadSpeedGoals(const ConfigNode& root, DatabaseParams* p) {
  auto list = root.OptionalChild("speed_goals");
  if (!list) return Status::Ok();
  PB_ASSIGN_OR_RETURN(std::vector<ConfigNode> items, list->Elements());
  const std::vector<std::string> metrics = DatabaseMetricNames(*p);
  for (const ConfigNode& item : items) {
    SpeedGoal g;
    PB_RETURN_IF_ERROR(item.Read("quantity", &g.quantity));
    PB_RETURN_IF_ERROR(item.Read("metric", &g.metric));
    PB_RETURN_IF_ERROR(item.Read("unit", &g.unit));
    PB_RETURN_IF_ERROR(item.Read("at_most", &g.at_most, 0.0, 1e12));
    if (std::find(metrics.begin(), metrics.end(), g.metric) == metrics.end()) {
      return item.Error("speed goal metric '" + g.metric + "' is not a metric of this experiment");
    }
    p->speed_goals.push_back(std::move(g));
  }
  return Status::Ok();
}

}  // namespace

Status ReadDatabaseParams(const ExperimentSpec& spec, const Registries& registries, DatabaseParams* p) {
  const ConfigNode& root = spec.root;
  if (auto camera = root.OptionalChild("camera")) PB_RETURN_IF_ERROR(ReadCameraSize(*camera, &p->width, &p->height));
  PB_ASSIGN_OR_RETURN(ConfigNode map, root.Child("databases"));
  PB_ASSIGN_OR_RETURN(auto entries, map.Entries());
  if (entries.empty()) return map.Error("name at least one database");
  for (const auto& [name, node] : entries) {
    DatabaseSpec db;
    db.name = name;
    PB_RETURN_IF_ERROR(ReadDatabase(node, registries, spec.seed, &db));
    p->databases.push_back(std::move(db));
  }
  PB_RETURN_IF_ERROR(ReadQueries(root, &p->queries));
  return ReadSpeedGoals(root, p);
}

std::vector<bool> EvenlySpread(int n, int count) {
  std::vector<bool> picked(static_cast<size_t>(std::max(n, 0)), true);
  if (count <= 0 || count >= n) return picked;
  for (int i = 0; i < n; ++i) {
    const long long before = static_cast<long long>(i) * count / n, after = static_cast<long long>(i + 1) * count / n;
    picked[static_cast<size_t>(i)] = after > before;
  }
  return picked;
}

}  // namespace perceptbench::experiments::p07
