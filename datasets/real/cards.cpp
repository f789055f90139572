#include "datasets/real/cards.h"

#include "build_info.h"
#include "datasets/core/atomic_file.h"
#include "datasets/real/card_json_internal.h"

namespace perceptbench {

std::string DatasetCardPath(const std::string& file_name) {
  return std::string(PB_SOURCE_DIR) + "/datasets/real/cards/" + file_name;
}

namespace card_internal {

Result<nlohmann::json> ParseCard(const std::string& path) {
  PB_ASSIGN_OR_RETURN(const std::string text, ReadFile(path));
  try {
    nlohmann::json j = nlohmann::json::parse(text);
    if (!j.is_object()) return InvalidInput(path + ": expected a JSON object");
    return j;
  } catch (const nlohmann::json::parse_error& e) {
    return InvalidInput(path + ": JSON parse error at byte " + std::to_string(e.byte) + ": " + e.what());
  } catch (const nlohmann::json::exception& e) {  // out_of_range: a number like 1e999
    return InvalidInput(path + ": JSON parse error: " + e.what());
  }
}

Result<const nlohmann::json*> CardReader::Get(const std::string& key) const {
  if (!j_->is_object()) return InvalidInput(file_ + ": " + (path_.empty() ? "top level" : path_) + ": expected an object");
  const auto it = j_->find(key);
  if (it == j_->end()) return InvalidInput(Where(key) + ": missing key");
  return &*it;
}

Result<std::string> CardReader::String(const std::string& key) const {
  PB_ASSIGN_OR_RETURN(const nlohmann::json* v, Get(key));
  if (!v->is_string()) return InvalidInput(Where(key) + ": expected a string");
  return v->get<std::string>();
}

Result<int> CardReader::Int(const std::string& key) const {
  PB_ASSIGN_OR_RETURN(const nlohmann::json* v, Get(key));
  if (!v->is_number_integer()) return InvalidInput(Where(key) + ": expected an integer");
  return v->get<int>();
}

Result<bool> CardReader::Bool(const std::string& key) const {
  PB_ASSIGN_OR_RETURN(const nlohmann::json* v, Get(key));
  if (!v->is_boolean()) return InvalidInput(Where(key) + ": expected true or false");
  return v->get<bool>();
}

Result<std::vector<int>> CardReader::IntArray(const std::string& key) const {
  PB_ASSIGN_OR_RETURN(const nlohmann::json* v, Get(key));
  if (!v->is_array()) return InvalidInput(Where(key) + ": expected an array of integers");
  std::vector<int> out;
  for (size_t i = 0; i < v->size(); ++i) {
    if (!(*v)[i].is_number_integer()) return InvalidInput(Where(key) + "[" + std::to_string(i) + "]: expected an integer");
    out.push_back((*v)[i].get<int>());
  }
  return out;
}

Result<CardReader> CardReader::Object(const std::string& key) const {
  PB_ASSIGN_OR_RETURN(const nlohmann::json* v, Get(key));
  if (!v->is_object()) return InvalidInput(Where(key) + ": expected an object");
  return CardReader(*v, file_, path_.empty() ? key : path_ + "." + key);
}

Result<size_t> CardReader::ArraySize(const std::string& key) const {
  PB_ASSIGN_OR_RETURN(const nlohmann::json* v, Get(key));
  if (!v->is_array()) return InvalidInput(Where(key) + ": expected an array");
  return v->size();
}

Result<CardReader> CardReader::Element(const std::string& key, size_t i) const {
  PB_ASSIGN_OR_RETURN(const nlohmann::json* v, Get(key));
  const std::string where = Where(key) + "[" + std::to_string(i) + "]";
  if (!v->is_array() || i >= v->size()) return InvalidInput(where + ": no such element");
  if (!(*v)[i].is_object()) return InvalidInput(where + ": expected an object");
  return CardReader((*v)[i], file_, (path_.empty() ? key : path_ + "." + key) + "[" + std::to_string(i) + "]");
}

}  // namespace card_internal
}  // namespace perceptbench
