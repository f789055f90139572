// ReadMapServer (occupancy_grid.h): map_server's YAML + binary PGM, validated field by field.
#include <yaml-cpp/yaml.h>

#include <cctype>
#include <filesystem>

#include "datasets/core/atomic_file.h"
#include "datasets/worlds/occupancy_grid.h"

namespace perceptbench::worlds {
namespace {

Result<double> NumberField(const YAML::Node& root, const std::string& file, const char* key) {
  const YAML::Node n = root[key];
  if (!n) return InvalidInput(file + ": missing key '" + std::string(key) + "'");
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    return InvalidInput(file + ": " + key + ": expected a number");
  }
}

// P5 header "P5 <w> <h> <maxval>" (comments allowed), then w * h bytes.
Status ParsePgm(const std::string& file, const std::string& data, int* w, int* h, size_t* offset) {
  size_t pos = 0;
  auto token = [&]() -> std::string {
    while (pos < data.size()) {
      if (data[pos] == '#') {
        while (pos < data.size() && data[pos] != '\n') ++pos;
      } else if (std::isspace(static_cast<unsigned char>(data[pos]))) {
        ++pos;
      } else {
        break;
      }
    }
    const size_t start = pos;
    while (pos < data.size() && !std::isspace(static_cast<unsigned char>(data[pos]))) ++pos;
    return data.substr(start, pos - start);
  };
  if (token() != "P5") return InvalidInput(file + ": not a binary PGM (P5)");
  try {
    *w = std::stoi(token());
    *h = std::stoi(token());
    if (std::stoi(token()) != 255) return InvalidInput(file + ": only 8-bit PGM (maxval 255) is supported");
  } catch (const std::exception&) {
    return InvalidInput(file + ": malformed PGM header");
  }
  if (*w <= 0 || *h <= 0) return InvalidInput(file + ": empty image");
  *offset = pos + 1;
  if (data.size() < *offset + static_cast<size_t>(*w) * *h) return InvalidInput(file + ": truncated image data");
  return Status::Ok();
}

}  // namespace

Result<OccupancyGrid> ReadMapServer(const std::string& yaml_path) {
  PB_ASSIGN_OR_RETURN(const std::string text, ReadFile(yaml_path));
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return InvalidInput(yaml_path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) return InvalidInput(yaml_path + ": expected a map");
  if (!root["image"] || !root["image"].IsScalar()) return InvalidInput(yaml_path + ": missing key 'image'");
  const YAML::Node origin = root["origin"];
  if (!origin || !origin.IsSequence() || origin.size() != 3) {
    return InvalidInput(yaml_path + ": origin: expected [x, y, yaw]");
  }
  OccupancyGrid g;
  PB_ASSIGN_OR_RETURN(g.resolution_m, NumberField(root, yaml_path, "resolution"));
  PB_ASSIGN_OR_RETURN(const double negate, NumberField(root, yaml_path, "negate"));
  PB_ASSIGN_OR_RETURN(const double occupied_thresh, NumberField(root, yaml_path, "occupied_thresh"));
  PB_ASSIGN_OR_RETURN(const double free_thresh, NumberField(root, yaml_path, "free_thresh"));
  if (!(g.resolution_m > 0)) return InvalidInput(yaml_path + ": resolution: must be > 0");
  try {
    g.origin = Eigen::Vector2d(origin[0].as<double>(), origin[1].as<double>());
  } catch (const YAML::Exception&) {
    return InvalidInput(yaml_path + ": origin: expected numbers");
  }
  std::filesystem::path image = root["image"].as<std::string>();
  if (image.is_relative()) image = std::filesystem::path(yaml_path).parent_path() / image;
  PB_ASSIGN_OR_RETURN(const std::string data, ReadFile(image.string()));
  size_t offset = 0;
  PB_RETURN_IF_ERROR(ParsePgm(image.string(), data, &g.width, &g.height, &offset));
  g.cells.resize(static_cast<size_t>(g.width) * g.height);
  for (int row = 0; row < g.height; ++row) {
    for (int ix = 0; ix < g.width; ++ix) {
      const double v = static_cast<unsigned char>(data[offset + static_cast<size_t>(row) * g.width + ix]);
      const double p = negate != 0 ? v / 255.0 : (255.0 - v) / 255.0;
      g.at(ix, g.height - 1 - row) =
          p > occupied_thresh ? OccupancyGrid::kOccupied : p < free_thresh ? OccupancyGrid::kFree : OccupancyGrid::kUnknown;
    }
  }
  return g;
}

}  // namespace perceptbench::worlds
