#include "experiments/spec/config_node.h"

#include <nlohmann/json.hpp>
#include <yaml-cpp/depthguard.h>  // YAML::DeepRecursion

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <sstream>

#include "datasets/core/atomic_file.h"
#include "datasets/core/bounded_read.h"

namespace perceptbench::experiments {

struct ConfigNode::Document {
  std::string file;
  YAML::Node root;
  std::set<std::string> used_paths;
  std::vector<std::string> accepted_prefixes;
};

namespace {

std::string Location(const std::string& file, const YAML::Mark& mark) {
  if (mark.is_null()) return file;
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

std::string ChildPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string ElementPath(const std::string& parent, size_t i) { return parent + "[" + std::to_string(i) + "]"; }

// Experiment files nest a few levels (methods[1].params.x); deeper is hostile or broken input.
constexpr int kMaxNesting = 64;

// Whether `s` is UTF-8 text as nlohmann::json requires of every string it writes (ToJsonText and the
// config hash write every scalar; yaml-cpp passes any bytes through).
bool IsUtf8(const std::string& s) {
  try {
    (void)nlohmann::json(s).dump();
    return true;
  } catch (const nlohmann::json::type_error&) {
    return false;
  }
}

// Walks the document once: rejects duplicate keys and non-scalar keys, nesting deeper than kMaxNesting,
// keys and values that are not UTF-8 text, counts nodes (alias expansion).
Status CheckStructure(const std::string& file, const YAML::Node& node, const std::string& path, size_t* count,
                      size_t max_nodes, int depth = 0) {
  if (++*count > max_nodes) {
    return InvalidInput(file + ": more than " + std::to_string(max_nodes) + " nodes (alias expansion?)");
  }
  if (depth > kMaxNesting) {
    return InvalidInput(Location(file, node.Mark()) + ": " + path + ": nesting deeper than " +
                        std::to_string(kMaxNesting) + " levels");
  }
  if (node.IsScalar() && !IsUtf8(node.Scalar())) {
    return InvalidInput(Location(file, node.Mark()) + ": " + (path.empty() ? "" : path + ": ") + "not UTF-8 text");
  }
  if (node.IsMap()) {
    std::set<std::string> seen;
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) return InvalidInput(Location(file, kv.first.Mark()) + ": " + path + ": keys must be scalars");
      const std::string key = kv.first.Scalar();
      if (!IsUtf8(key)) {
        return InvalidInput(Location(file, kv.first.Mark()) + ": " + (path.empty() ? "" : path + ": ") +
                            "a key that is not UTF-8 text");
      }
      if (key == "<<" && kv.first.Tag() != "!") {  // yaml-cpp would keep it as an ordinary key
        return InvalidInput(Location(file, kv.first.Mark()) + ": " + ChildPath(path, key) +
                            ": YAML merge keys ('<<') are not supported; write the keys out");
      }
      if (!seen.insert(key).second) {
        return InvalidInput(Location(file, kv.first.Mark()) + ": " + ChildPath(path, key) + ": duplicate key");
      }
      PB_RETURN_IF_ERROR(CheckStructure(file, kv.second, ChildPath(path, key), count, max_nodes, depth + 1));
    }
  } else if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) {
      PB_RETURN_IF_ERROR(CheckStructure(file, node[i], ElementPath(path, i), count, max_nodes, depth + 1));
    }
  }
  return Status::Ok();
}

nlohmann::json ToJson(const YAML::Node& node) {
  if (node.IsMap()) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& kv : node) j[kv.first.Scalar()] = ToJson(kv.second);
    return j;
  }
  if (node.IsSequence()) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& e : node) j.push_back(ToJson(e));
    return j;
  }
  if (!node.IsScalar()) return nullptr;
  const std::string& s = node.Scalar();
  if (node.Tag() == "!") return s;  // quoted: always a string
  if (s == "true" || s == "True") return true;
  if (s == "false" || s == "False") return false;
  if (s == "null" || s == "~" || s.empty()) return nullptr;
  char* end = nullptr;
  errno = 0;
  const long long i = std::strtoll(s.c_str(), &end, 10);
  if (errno == 0 && end != s.c_str() && *end == '\0') return i;
  errno = 0;
  const double d = std::strtod(s.c_str(), &end);
  // nan and inf stay text: JSON has no such numbers (they would become null), so a parameter reader
  // says "expected a number, got string \"nan\"".
  if (errno == 0 && end != s.c_str() && *end == '\0' && std::isfinite(d)) return d;
  return s;
}

}  // namespace

ConfigNode::ConfigNode(std::shared_ptr<Document> doc, YAML::Node node, std::string path)
    : doc_(std::move(doc)), node_(std::move(node)), path_(std::move(path)) {}

Result<ConfigNode> ConfigNode::LoadFile(const std::string& path, const ConfigLimits& limits) {
  PB_ASSIGN_OR_RETURN(std::string text, ReadFileAtMost(path, limits.max_file_bytes));
  return LoadString(text, path, limits);
}

Result<ConfigNode> ConfigNode::LoadString(const std::string& text, const std::string& name,
                                          const ConfigLimits& limits) {
  if (text.size() > limits.max_file_bytes) return InvalidInput(name + ": document over the size limit");
  YAML::Node root;
  try {
    std::vector<YAML::Node> documents = YAML::LoadAll(text);
    if (documents.size() > 1) {
      return InvalidInput(Location(name, documents[1].Mark()) + ": a second YAML document ('---'); the file must hold one");
    }
    if (!documents.empty()) root = documents.front();
  } catch (const YAML::DeepRecursion& e) {
    return InvalidInput(Location(name, e.mark) + ": nesting deeper than " + std::to_string(kMaxNesting) + " levels");
  } catch (const YAML::Exception& e) {
    return InvalidInput(Location(name, e.mark) + ": " + e.msg);
  }
  return FromYaml(root, name, limits);
}

Result<ConfigNode> ConfigNode::FromYaml(YAML::Node root, const std::string& name, const ConfigLimits& limits) {
  if (!root.IsMap()) return InvalidInput(name + ": the document must be a mapping of keys");
  size_t count = 0;
  PB_RETURN_IF_ERROR(CheckStructure(name, root, "", &count, limits.max_nodes));
  auto doc = std::make_shared<Document>();
  doc->file = name;
  doc->root = root;
  return ConfigNode(std::move(doc), root, "");
}

const std::string& ConfigNode::file() const { return doc_->file; }

void ConfigNode::MarkUsed() const { doc_->used_paths.insert(path_); }

bool ConfigNode::Has(const std::string& key) const { return node_.IsMap() && node_[key]; }

Result<ConfigNode> ConfigNode::Child(const std::string& key) const {
  if (!node_.IsMap()) return Error("expected a mapping with key '" + key + "'");
  const YAML::Node child = node_[key];
  if (!child) return Error("missing required key '" + key + "'");
  ConfigNode c(doc_, child, ChildPath(path_, key));
  c.MarkUsed();
  return c;
}

std::optional<ConfigNode> ConfigNode::OptionalChild(const std::string& key) const {
  if (!Has(key)) return std::nullopt;
  return Child(key).value();
}

Result<std::vector<ConfigNode>> ConfigNode::Elements() const {
  if (!node_.IsSequence()) return Error("expected a list");
  std::vector<ConfigNode> out;
  for (size_t i = 0; i < node_.size(); ++i) {
    out.emplace_back(ConfigNode(doc_, node_[i], ElementPath(path_, i)));
    out.back().MarkUsed();
  }
  return out;
}

Result<std::vector<std::pair<std::string, ConfigNode>>> ConfigNode::Entries() const {
  if (!node_.IsMap()) return Error("expected a mapping");
  std::vector<std::pair<std::string, ConfigNode>> out;
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    out.emplace_back(key, ConfigNode(doc_, kv.second, ChildPath(path_, key)));
    out.back().second.MarkUsed();
  }
  return out;
}

Result<std::string> ConfigNode::AsString() const {
  if (!node_.IsScalar()) return Error("expected a string");
  return node_.Scalar();
}

Result<double> ConfigNode::AsDouble(double min, double max) const {
  if (!node_.IsScalar()) return Error("expected a number");
  const std::string& s = node_.Scalar();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || errno != 0 || *end != '\0' || node_.Tag() == "!") return Error("expected a number, got '" + s + "'");
  if (!(v >= min && v <= max)) {
    std::ostringstream os;
    os << "value " << s << " is out of range [" << min << ", " << max << "]";
    return Error(os.str());
  }
  return v;
}

Result<long long> ConfigNode::AsInt(long long min, long long max) const {
  if (!node_.IsScalar()) return Error("expected an integer");
  const std::string& s = node_.Scalar();
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || errno != 0 || *end != '\0' || node_.Tag() == "!") return Error("expected an integer, got '" + s + "'");
  if (v < min || v > max) {
    return Error("value " + s + " is out of range [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  return v;
}

Result<bool> ConfigNode::AsBool() const {
  if (!node_.IsScalar()) return Error("expected true or false");
  const std::string& s = node_.Scalar();
  if (s == "true") return true;
  if (s == "false") return false;
  return Error("expected true or false, got '" + s + "'");
}

Result<std::vector<std::string>> ConfigNode::AsStringList() const {
  PB_ASSIGN_OR_RETURN(auto elements, Elements());
  std::vector<std::string> out;
  for (const auto& e : elements) {
    PB_ASSIGN_OR_RETURN(std::string s, e.AsString());
    out.push_back(std::move(s));
  }
  return out;
}

Result<std::vector<double>> ConfigNode::AsDoubleList() const {
  PB_ASSIGN_OR_RETURN(auto elements, Elements());
  std::vector<double> out;
  for (const auto& e : elements) {
    PB_ASSIGN_OR_RETURN(double d, e.AsDouble());
    out.push_back(d);
  }
  return out;
}

Status ConfigNode::Read(const std::string& key, std::string* out) const {
  if (auto c = OptionalChild(key)) {
    PB_ASSIGN_OR_RETURN(*out, c->AsString());
  }
  return Status::Ok();
}

Status ConfigNode::Read(const std::string& key, double* out, double min, double max) const {
  if (auto c = OptionalChild(key)) {
    PB_ASSIGN_OR_RETURN(*out, c->AsDouble(min, max));
  }
  return Status::Ok();
}

Status ConfigNode::Read(const std::string& key, int* out, int min, int max) const {
  if (auto c = OptionalChild(key)) {
    PB_ASSIGN_OR_RETURN(long long v, c->AsInt(min, max));
    *out = static_cast<int>(v);
  }
  return Status::Ok();
}

Status ConfigNode::Read(const std::string& key, long long* out) const {
  if (auto c = OptionalChild(key)) {
    PB_ASSIGN_OR_RETURN(*out, c->AsInt());
  }
  return Status::Ok();
}

Status ConfigNode::Read(const std::string& key, bool* out) const {
  if (auto c = OptionalChild(key)) {
    PB_ASSIGN_OR_RETURN(*out, c->AsBool());
  }
  return Status::Ok();
}

Status ConfigNode::Read(const std::string& key, std::vector<std::string>* out) const {
  if (auto c = OptionalChild(key)) {
    PB_ASSIGN_OR_RETURN(*out, c->AsStringList());
  }
  return Status::Ok();
}

Status ConfigNode::Read(const std::string& key, std::vector<double>* out) const {
  if (auto c = OptionalChild(key)) {
    PB_ASSIGN_OR_RETURN(*out, c->AsDoubleList());
  }
  return Status::Ok();
}

void ConfigNode::AcceptSubtree() const {
  MarkUsed();
  doc_->accepted_prefixes.push_back(path_);
}

std::string ConfigNode::ToJsonText() const { return ToJson(node_).dump(); }

Status ConfigNode::Error(const std::string& message) const {
  return InvalidInput(Location(doc_->file, node_.Mark()) + ": " + (path_.empty() ? "" : path_ + ": ") + message);
}

Status ConfigNode::CheckAllKeysUsed() const {
  auto accepted = [&](const std::string& path) {
    for (const auto& p : doc_->accepted_prefixes) {
      if (path == p || (path.rfind(p, 0) == 0 && (path[p.size()] == '.' || path[p.size()] == '['))) return true;
    }
    return false;
  };
  std::function<Status(const YAML::Node&, const std::string&)> walk = [&](const YAML::Node& node,
                                                                          const std::string& path) -> Status {
    if (accepted(path)) return Status::Ok();
    if (node.IsMap()) {
      std::string known;
      for (const auto& kv : node) {
        const std::string p = ChildPath(path, kv.first.Scalar());
        if (doc_->used_paths.count(p)) known += (known.empty() ? "" : ", ") + kv.first.Scalar();
      }
      for (const auto& kv : node) {
        const std::string p = ChildPath(path, kv.first.Scalar());
        if (!doc_->used_paths.count(p)) {
          return InvalidInput(Location(doc_->file, kv.first.Mark()) + ": " + p + ": unknown key" +
                              (known.empty() ? "" : " (keys read here: " + known + ")"));
        }
        PB_RETURN_IF_ERROR(walk(kv.second, p));
      }
    } else if (node.IsSequence()) {
      for (size_t i = 0; i < node.size(); ++i) PB_RETURN_IF_ERROR(walk(node[i], ElementPath(path, i)));
    }
    return Status::Ok();
  };
  return walk(node_, path_);
}

}  // namespace perceptbench::experiments
