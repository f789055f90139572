#include "datasets/real/pcl_test_clouds.h"

#include "datasets/core/data_root.h"
#include "datasets/real/card_json_internal.h"
#include "datasets/real/cards.h"

namespace perceptbench {

Result<std::vector<PclTestCloud>> LoadPclTestCloudCatalogue(const std::string& card_path) {
  const std::string path = card_path.empty() ? DatasetCardPath("pcl_test_clouds.json") : card_path;
  PB_ASSIGN_OR_RETURN(const nlohmann::json j, card_internal::ParseCard(path));
  const card_internal::CardReader r(j, path);
  PB_ASSIGN_OR_RETURN(const std::string data_path, r.String("data_path"));
  PB_ASSIGN_OR_RETURN(const size_t n, r.ArraySize("clouds"));
  std::vector<PclTestCloud> out;
  for (size_t i = 0; i < n; ++i) {
    PB_ASSIGN_OR_RETURN(const card_internal::CardReader e, r.Element("clouds", i));
    PclTestCloud c;
    PB_ASSIGN_OR_RETURN(c.name, e.String("name"));
    PB_ASSIGN_OR_RETURN(const std::string file, e.String("file"));
    c.file = data_path + "/" + file;
    PB_ASSIGN_OR_RETURN(c.kind, e.String("kind"));
    PB_ASSIGN_OR_RETURN(c.description, e.String("description"));
    PB_ASSIGN_OR_RETURN(const int w, e.Int("width"));
    PB_ASSIGN_OR_RETURN(const int h, e.Int("height"));
    if (w <= 0 || h <= 0) return InvalidInput(path + ": clouds[" + std::to_string(i) + "]: width/height must be positive");
    c.width = static_cast<uint32_t>(w);
    c.height = static_cast<uint32_t>(h);
    PB_ASSIGN_OR_RETURN(c.rgb, e.Bool("rgb"));
    for (const auto& prev : out) {
      if (prev.name == c.name) return InvalidInput(path + ": clouds[" + std::to_string(i) + "]: duplicate name '" + c.name + "'");
    }
    out.push_back(c);
  }
  return out;
}

Result<LoadedCloud> LoadPclTestCloud(const std::string& name) {
  PB_ASSIGN_OR_RETURN(const std::vector<PclTestCloud> catalogue, LoadPclTestCloudCatalogue());
  const PclTestCloud* entry = nullptr;
  std::string names;
  for (const auto& c : catalogue) {
    if (c.name == name) entry = &c;
    names += (names.empty() ? "" : ", ") + c.name;
  }
  if (entry == nullptr) return InvalidInput("unknown PCL test cloud '" + name + "' (known: " + names + ")");
  PB_ASSIGN_OR_RETURN(const std::string path, FindDataPath(entry->file));
  PB_ASSIGN_OR_RETURN(LoadedCloud cloud, LoadCloud(path));
  if (cloud.width != entry->width || cloud.height != entry->height || cloud.fields.rgb != entry->rgb) {
    return InvalidInput(path + ": cloud is " + std::to_string(cloud.width) + "x" + std::to_string(cloud.height) +
                        (cloud.fields.rgb ? " with" : " without") + " colour; the catalogue says " +
                        std::to_string(entry->width) + "x" + std::to_string(entry->height) +
                        (entry->rgb ? " with" : " without") + " colour");
  }
  return cloud;
}

}  // namespace perceptbench
