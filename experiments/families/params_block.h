// A params struct read from one map node of an experiment file (the node's whole subtree is the
// struct's, through its VisitFields codec, datasets/core/params_codec.h). Shared by the sequence
// families (sequence_odometry, p10_rgbd_mcl); include it from .cpp files only (it pulls in JSON).
#pragma once

#include <nlohmann/json.hpp>

#include <optional>

#include "datasets/core/params_codec.h"
#include "datasets/core/status.h"
#include "experiments/spec/config_node.h"

namespace perceptbench::experiments {

/// Fills *out from `node` (absent: *out unchanged; keys absent from the node take the struct's defaults). A
/// bad field is an error at the node naming the field (params::FromJson's message starts with it).
template <class P>
Status ReadParamsBlock(const std::optional<ConfigNode>& node, P* out) {
  if (!node) return Status::Ok();
  if (!node->IsMap()) return node->Error("expected a map of params");
  node->AcceptSubtree();
  Result<P> p = params::FromJson<P>(nlohmann::json::parse(node->ToJsonText()));
  if (!p.ok()) return node->Error(p.status().message());
  *out = std::move(*p);
  return Status::Ok();
}

/// As ReadParamsBlock, but keys absent from the node keep *out's values (a family's own defaults);
/// then out->Validate(). Errors at the node, naming the field.
template <class P>
Status UpdateParamsBlock(const std::optional<ConfigNode>& node, P* out) {
  if (!node) return Status::Ok();
  if (!node->IsMap()) return node->Error("expected a map of params");
  node->AcceptSubtree();
  P updated = *out;
  if (Status s = params::UpdateFromJson(nlohmann::json::parse(node->ToJsonText()), &updated); !s.ok()) {
    return node->Error(s.message());
  }
  if (Status s = updated.Validate(); !s.ok()) return node->Error(s.message());
  *out = std::move(updated);
  return Status::Ok();
}

}  // namespace perceptbench::experiments
