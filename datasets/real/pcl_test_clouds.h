// Catalogue of the Point Cloud Library's real test clouds in ../shared/data/pcl (card:
// datasets/real/cards/pcl_test_clouds.json).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "datasets/clouds/cloud_loader.h"
#include "datasets/core/status.h"

namespace perceptbench {

struct PclTestCloud {
  std::string name;         // e.g. "milk"
  std::string file;         // relative to the data root, e.g. "pcl/milk.pcd"
  std::string kind;         // "object_view", "scene", "outdoor_object", "object"
  std::string description;
  uint32_t width = 0;       // as shipped (height 1 = unorganized)
  uint32_t height = 0;
  bool rgb = false;
};

/// Reads the catalogue; with no argument, the card of this source tree.
Result<std::vector<PclTestCloud>> LoadPclTestCloudCatalogue(const std::string& card_path = "");

/// Loads one catalogued cloud by name from the data root (FindDataPath). NotFound naming the path
/// when the data is absent; InvalidInput when its size or colour differ from the card.
Result<LoadedCloud> LoadPclTestCloud(const std::string& name);

}  // namespace perceptbench
