// Strict, location-aware reading of experiment YAML files (DESIGN.md "Experiments are data").
// Every error is one line "file:line:col: key.path: message". Unknown keys, duplicate keys, wrong
// types and out-of-range values are rejected before any work starts (reliability.md G4).
#pragma once

#include <yaml-cpp/yaml.h>

#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/status.h"

namespace perceptbench::experiments {

/// Limits applied while loading an untrusted YAML document.
struct ConfigLimits {
  size_t max_file_bytes = 1 << 20;  // 1 MiB: experiment files are a few kB
  size_t max_nodes = 100000;        // caps alias expansion ("billion laughs")
};

/// One node of a loaded document plus its key path. Cheap to copy (shares the document).
class ConfigNode {
 public:
  ConfigNode() = default;  // an empty node; only useful as a placeholder to assign to
  static Result<ConfigNode> LoadFile(const std::string& path, const ConfigLimits& limits = {});
  static Result<ConfigNode> LoadString(const std::string& text, const std::string& name,
                                       const ConfigLimits& limits = {});

  /// Wraps an already-parsed document (e.g. after merging a `quick:` block); re-checks structure.
  static Result<ConfigNode> FromYaml(YAML::Node root, const std::string& name, const ConfigLimits& limits = {});
  /// The underlying yaml-cpp node (shares storage with the document).
  const YAML::Node& yaml() const { return node_; }

  bool IsMap() const { return node_.IsMap(); }
  bool IsSequence() const { return node_.IsSequence(); }
  bool IsScalar() const { return node_.IsScalar(); }
  const std::string& path() const { return path_; }  // e.g. "methods[1].params.radius_m"
  const std::string& file() const;

  /// True if the map has `key` (marks nothing as used).
  bool Has(const std::string& key) const;
  /// The child under `key`; an error naming the key when absent or when this is not a map.
  Result<ConfigNode> Child(const std::string& key) const;
  /// The child under `key`, or nullopt when absent.
  std::optional<ConfigNode> OptionalChild(const std::string& key) const;
  /// Elements of a sequence (error if not a sequence).
  Result<std::vector<ConfigNode>> Elements() const;
  /// All entries of a map, in file order (each marked used).
  Result<std::vector<std::pair<std::string, ConfigNode>>> Entries() const;

  /// Scalar conversions with range checks; errors name the location and the expected type.
  Result<std::string> AsString() const;
  Result<double> AsDouble(double min = -std::numeric_limits<double>::infinity(),
                          double max = std::numeric_limits<double>::infinity()) const;
  Result<long long> AsInt(long long min = std::numeric_limits<long long>::min(),
                          long long max = std::numeric_limits<long long>::max()) const;
  Result<bool> AsBool() const;
  Result<std::vector<std::string>> AsStringList() const;
  Result<std::vector<double>> AsDoubleList() const;

  /// Reads `key` into *out when present (leaves the default otherwise). For optional fields.
  Status Read(const std::string& key, std::string* out) const;
  Status Read(const std::string& key, double* out, double min = -std::numeric_limits<double>::infinity(),
              double max = std::numeric_limits<double>::infinity()) const;
  Status Read(const std::string& key, int* out, int min = std::numeric_limits<int>::min(),
              int max = std::numeric_limits<int>::max()) const;
  Status Read(const std::string& key, long long* out) const;
  Status Read(const std::string& key, bool* out) const;
  Status Read(const std::string& key, std::vector<std::string>* out) const;
  Status Read(const std::string& key, std::vector<double>* out) const;

  /// Marks this node's whole subtree as read (for free-form blocks such as published tables).
  void AcceptSubtree() const;
  /// This node as JSON (scalars become numbers, bools or strings as yaml-cpp resolves them).
  std::string ToJsonText() const;
  /// "file:line:col: path: message" as an InvalidInput status.
  Status Error(const std::string& message) const;
  /// After all reads: the first key anywhere in the document that nobody read is an error.
  Status CheckAllKeysUsed() const;

 private:
  struct Document;
  ConfigNode(std::shared_ptr<Document> doc, YAML::Node node, std::string path);
  void MarkUsed() const;

  std::shared_ptr<Document> doc_;
  YAML::Node node_;
  std::string path_;
};

}  // namespace perceptbench::experiments
