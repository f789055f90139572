// ReadBuildingParams (building_params.h): a YAML or JSON file of building params, every error naming
// the file and the key (or the YAML line).
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "datasets/core/params_codec.h"
#include "datasets/worlds/building_params.h"

namespace perceptbench::worlds {
namespace {

// A YAML scalar as JSON: null, bool, integer, number, else string (YAML 1.2 core schema's forms).
nlohmann::json ScalarJson(const YAML::Node& n) {
  const std::string& s = n.Scalar();
  if (n.Tag() == "!") return s;  // quoted: always a string
  if (s.empty() || s == "~" || s == "null") return nullptr;
  if (s == "true" || s == "True") return true;
  if (s == "false" || s == "False") return false;
  try {
    size_t used = 0;
    const long long i = std::stoll(s, &used);
    if (used == s.size()) return i;
    const double d = std::stod(s, &used);
    if (used == s.size()) return d;
  } catch (const std::exception&) {
  }
  return s;
}

nlohmann::json YamlJson(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: {
      nlohmann::json j = nlohmann::json::object();
      for (const auto& kv : n) j[kv.first.Scalar()] = YamlJson(kv.second);
      return j;
    }
    case YAML::NodeType::Sequence: {
      nlohmann::json j = nlohmann::json::array();
      for (const auto& e : n) j.push_back(YamlJson(e));
      return j;
    }
    case YAML::NodeType::Scalar: return ScalarJson(n);
    default: return nullptr;
  }
}

}  // namespace

Result<BuildingParams> ParseBuildingParams(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = YamlJson(YAML::Load(text));  // JSON is YAML too
  } catch (const YAML::ParserException& e) {
    return InvalidInput(source + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (j.is_null()) j = nlohmann::json::object();  // an empty file: the defaults
  if (!j.is_object()) return InvalidInput(source + ": expected a mapping of building params");
  Result<BuildingParams> p = params::FromJson<BuildingParams>(j);
  if (!p.ok()) return p.status().WithContext(source);
  return p;
}

Result<BuildingParams> ReadBuildingParams(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return IoError(path + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseBuildingParams(text.str(), path);
}

}  // namespace perceptbench::worlds
