#include "experiments/protocols/protocol.h"

#include <cstdlib>
#include <regex>
#include <set>

namespace perceptbench::experiments {
namespace {

// One step of a dotted key path: a map key, optionally followed by [index] steps.
struct PathStep {
  std::string key;           // empty for a pure index step
  std::optional<size_t> index;
};

Result<std::vector<PathStep>> ParseKeyPath(const std::string& path) {
  static const std::regex kPart(R"(([A-Za-z0-9_]+)((\[[0-9]+\])*))");
  static const std::regex kIndex(R"(\[([0-9]+)\])");
  std::vector<PathStep> steps;
  size_t start = 0;
  while (start <= path.size()) {
    const size_t dot = path.find('.', start);
    const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    std::smatch m;
    if (!std::regex_match(part, m, kPart)) {
      return InvalidInput("'" + path + "' is not a key path (expected e.g. noise.sigma_mm or methods[0].params.k)");
    }
    steps.push_back({m[1].str(), std::nullopt});
    const std::string indices = m[2].str();
    for (std::sregex_iterator it(indices.begin(), indices.end(), kIndex), end; it != end; ++it) {
      steps.push_back({"", static_cast<size_t>(std::stoul((*it)[1].str()))});
    }
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return steps;
}

// Replaces the node at `steps` under `root` by `value`; the node must exist (like quick overrides,
// a sweep may only change a key the experiment has).
Status SetExisting(YAML::Node root, const std::vector<PathStep>& steps, const YAML::Node& value) {
  YAML::Node node = root;
  for (size_t i = 0; i < steps.size(); ++i) {
    const PathStep& s = steps[i];
    const bool last = i + 1 == steps.size();
    if (s.index) {
      if (!node.IsSequence() || *s.index >= node.size()) return InvalidInput("index [" + std::to_string(*s.index) + "] does not exist");
      if (last) {
        node[*s.index] = value;
        return Status::Ok();
      }
      node.reset(node[*s.index]);
    } else {
      if (!node.IsMap() || !node[s.key]) return InvalidInput("key '" + s.key + "' does not exist");
      if (last) {
        node[s.key] = value;
        return Status::Ok();
      }
      node.reset(node[s.key]);
    }
  }
  return Status::Ok();
}

bool ParseNumber(const std::string& text, double* out) {
  if (text.empty()) return false;
  char* end = nullptr;
  *out = std::strtod(text.c_str(), &end);
  return end && *end == '\0';
}

// Keys read by LoadExperimentSpec itself: changing them per variant would not take effect.
const std::set<std::string>& CommonKeys() {
  static const std::set<std::string> keys = {"id", "title", "task", "paper", "stand_in_note", "seed", "repeats",
                                             "tolerances", "timing_noise_ratio", "quick", "protocol", "suite"};
  return keys;
}

}  // namespace

Result<std::optional<ProtocolSpec>> ReadProtocol(const ExperimentSpec& spec) {
  auto protocol = spec.root.OptionalChild("protocol");
  if (!protocol) return std::optional<ProtocolSpec>();
  if (!protocol->IsMap()) return protocol->Error("expected a mapping (sweep, folds, ...)");
  ProtocolSpec out;
  if (auto sweep = protocol->OptionalChild("sweep")) {
    SweepSpec s;
    PB_ASSIGN_OR_RETURN(ConfigNode key, sweep->Child("key"));
    PB_ASSIGN_OR_RETURN(s.key, key.AsString());
    auto steps = ParseKeyPath(s.key);
    if (!steps.ok()) return key.Error(steps.status().message());
    if (CommonKeys().count(steps->front().key)) {
      return key.Error("'" + steps->front().key + "' is read before the protocol applies; sweep a family key instead");
    }
    s.name = steps->back().key.empty() ? s.key : steps->back().key;
    PB_RETURN_IF_ERROR(sweep->Read("name", &s.name));
    if (!std::regex_match(s.name, std::regex("[A-Za-z0-9_.]+"))) {
      return sweep->Child("name").value().Error("name must be [A-Za-z0-9_.]+ (it goes into trial ids), got '" + s.name + "'");
    }
    s.label = s.key;
    PB_RETURN_IF_ERROR(sweep->Read("label", &s.label));
    PB_RETURN_IF_ERROR(sweep->Read("metrics", &s.metrics));
    PB_ASSIGN_OR_RETURN(ConfigNode values, sweep->Child("values"));
    PB_ASSIGN_OR_RETURN(auto items, values.Elements());
    if (items.empty()) return values.Error("list at least one value");
    s.numeric = true;
    std::set<std::string> seen;
    for (const auto& item : items) {
      if (!item.IsScalar()) return item.Error("sweep values must be scalars");
      PB_ASSIGN_OR_RETURN(std::string text, item.AsString());
      if (!seen.insert(text).second) return item.Error("value '" + text + "' listed twice");
      if (text.find('/') != std::string::npos) return item.Error("values may not contain '/' (it separates trial id parts)");
      double number = 0;
      if (ParseNumber(text, &number)) {
        s.numbers.push_back(number);
      } else {
        s.numeric = false;
      }
      s.values.push_back(text);
    }
    if (!s.numeric) s.numbers.clear();
    out.sweep = std::move(s);
  }
  if (protocol->Has("folds")) {
    PB_RETURN_IF_ERROR(protocol->Read("folds", &out.folds, 2, 1000));
  }
  if (protocol->Has("fold")) return protocol->Child("fold").value().Error("protocol.fold is set per variant by protocol.folds; do not write it");
  if (!out.sweep && out.folds == 0) return std::optional<ProtocolSpec>();
  return std::optional<ProtocolSpec>(std::move(out));
}

Result<std::vector<ProtocolVariant>> ExpandProtocol(const ExperimentSpec& spec, const ProtocolSpec& protocol) {
  std::vector<ProtocolVariant> variants;
  const int sweep_count = protocol.sweep ? static_cast<int>(protocol.sweep->values.size()) : 1;
  const int fold_count = protocol.folds > 0 ? protocol.folds : 1;
  std::vector<PathStep> steps;
  if (protocol.sweep) {
    PB_ASSIGN_OR_RETURN(steps, ParseKeyPath(protocol.sweep->key));
  }
  for (int s = 0; s < sweep_count; ++s) {
    for (int f = 0; f < fold_count; ++f) {
      ProtocolVariant v;
      PB_ASSIGN_OR_RETURN(v.spec, LoadExperimentSpec(spec.file, spec.size, spec.seed));
      YAML::Node root = v.spec.root.yaml();  // shares storage with v.spec.root
      YAML::Node prot = root["protocol"];
      if (protocol.sweep) {
        v.sweep_index = s;
        const std::string& text = protocol.sweep->values[s];
        // The variant's own value node (not a clone), so errors about it quote its line and column.
        YAML::Node value = prot["sweep"]["values"][s];
        const Status set = SetExisting(root, steps, value);
        if (!set.ok()) {
          return spec.root.Child("protocol").value().Child("sweep").value().Child("key").value().Error(
              "'" + protocol.sweep->key + "': " + set.message() + " in this experiment");
        }
        prot.remove("sweep");
        v.id_prefix += protocol.sweep->name + "=" + text + "/";
      }
      if (protocol.folds > 0) {
        v.fold = f;
        prot["fold"] = f;
        v.id_prefix += "fold=" + std::to_string(f) + "/";
      }
      if (prot.size() == 0) root.remove("protocol");
      variants.push_back(std::move(v));
    }
  }
  return variants;
}

}  // namespace perceptbench::experiments
