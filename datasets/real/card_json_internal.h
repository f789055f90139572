// Internal to datasets/real: reading card JSON with errors that name the file and the key.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "datasets/core/status.h"

namespace perceptbench::card_internal {

Result<nlohmann::json> ParseCard(const std::string& path);

/// A JSON object plus its location ("file: key.sub") for messages.
class CardReader {
 public:
  CardReader(const nlohmann::json& j, std::string file, std::string path = "")
      : j_(&j), file_(std::move(file)), path_(std::move(path)) {}
  Result<std::string> String(const std::string& key) const;
  Result<int> Int(const std::string& key) const;
  Result<bool> Bool(const std::string& key) const;
  Result<std::vector<int>> IntArray(const std::string& key) const;
  Result<std::vector<std::string>> StringArray(const std::string& key) const;
  Result<CardReader> Object(const std::string& key) const;
  Result<size_t> ArraySize(const std::string& key) const;
  Result<CardReader> Element(const std::string& key, size_t i) const;  // key[i], an object

 private:
  Result<const nlohmann::json*> Get(const std::string& key) const;
  std::string Where(const std::string& key) const { return file_ + ": " + (path_.empty() ? key : path_ + "." + key); }
  const nlohmann::json* j_;
  std::string file_;
  std::string path_;
};

}  // namespace perceptbench::card_internal
