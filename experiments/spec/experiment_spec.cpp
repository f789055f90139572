#include "experiments/spec/experiment_spec.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <regex>

#include "datasets/core/atomic_file.h"
#include "datasets/core/bounded_read.h"
#include "datasets/core/sha256.h"

namespace perceptbench::experiments {
namespace {

// Deep-merges `overrides` into `base`; every overridden key must already exist in base. `path` starts
// with the block's name ("quick", "default") for messages.
Status MergeOverrides(YAML::Node base, const YAML::Node& overrides, const std::string& path, const std::string& file) {
  for (const auto& kv : overrides) {
    const std::string key = kv.first.Scalar();
    const std::string p = path + "." + key;
    YAML::Node target = base[key];
    if (!target) {
      return InvalidInput(file + ":" + std::to_string(kv.first.Mark().line + 1) + ":" +
                          std::to_string(kv.first.Mark().column + 1) + ": " + p +
                          ": overrides a key the experiment does not have");
    }
    if (target.IsMap() && kv.second.IsMap()) {
      PB_RETURN_IF_ERROR(MergeOverrides(target, kv.second, p, file));
    } else {
      base[key] = kv.second;
    }
  }
  return Status::Ok();
}

// Canonical text of what the trials depend on: JSON with sorted keys (nlohmann's object is a
// std::map), so whitespace, comments and key order do not change the hash; without the keys only the
// report reads (the paper's published values, titles, notes, regression tolerances), so that
// correcting a published number or a note keeps the finished trials of a run resumable.
std::string TrialConfigText(const ConfigNode& root) {
  nlohmann::json j = nlohmann::json::parse(root.ToJsonText());
  for (const char* key :
       {"paper", "title", "stand_in_note", "tolerances", "timing_noise_ratio", "head_to_head", "suite"}) {
    j.erase(key);
  }
  return j.dump();
}

Status ReadClaimSide(const ConfigNode& item, const std::string& key, ClaimSide* side) {
  PB_ASSIGN_OR_RETURN(ConfigNode node, item.Child(key));
  PB_RETURN_IF_ERROR(node.Read("name", &side->name));
  PB_ASSIGN_OR_RETURN(ConfigNode successes, node.Child("successes"));
  PB_ASSIGN_OR_RETURN(side->successes_metric, successes.AsString());
  PB_ASSIGN_OR_RETURN(ConfigNode n, node.Child("n"));
  PB_ASSIGN_OR_RETURN(side->n_metric, n.AsString());
  if (side->name.empty()) side->name = side->successes_metric;
  return Status::Ok();
}

// The `id` of list entry `item`: snake_case and not among the ids of the entries before it
// (`what`: "claim", "table" in messages).
template <class Entry>
Result<std::string> ReadEntryId(const ConfigNode& item, const std::string& what, const std::vector<Entry>& before) {
  PB_ASSIGN_OR_RETURN(ConfigNode id, item.Child("id"));
  PB_ASSIGN_OR_RETURN(std::string text, id.AsString());
  if (!std::regex_match(text, std::regex("[a-z0-9][a-z0-9_]*"))) return id.Error(what + " id must be snake_case");
  for (const auto& other : before) {
    if (other.id == text) return id.Error("duplicate " + what + " id '" + text + "'");
  }
  return text;
}

Result<std::vector<PaperClaim>> ReadClaims(const ConfigNode& claims) {
  std::vector<PaperClaim> out;
  PB_ASSIGN_OR_RETURN(auto items, claims.Elements());
  for (const auto& item : items) {
    PaperClaim c;
    PB_ASSIGN_OR_RETURN(c.id, ReadEntryId(item, "claim", out));
    PB_ASSIGN_OR_RETURN(ConfigNode statement, item.Child("statement"));
    PB_ASSIGN_OR_RETURN(c.statement, statement.AsString());
    PB_RETURN_IF_ERROR(ReadClaimSide(item, "higher", &c.higher));
    PB_RETURN_IF_ERROR(ReadClaimSide(item, "than", &c.than));
    c.node = item;
    out.push_back(std::move(c));
  }
  return out;
}

Result<PaperTableColumn> ReadPaperTableColumn(const ConfigNode& item) {
  PaperTableColumn c;
  PB_ASSIGN_OR_RETURN(ConfigNode key, item.Child("key"));
  PB_ASSIGN_OR_RETURN(c.key, key.AsString());
  PB_RETURN_IF_ERROR(item.Read("header", &c.header));
  if (c.header.empty()) c.header = c.key;
  PB_ASSIGN_OR_RETURN(ConfigNode values, item.Child("values"));
  PB_ASSIGN_OR_RETURN(c.values, values.AsDoubleList());
  c.node = item;
  return c;
}

// paper.tables: [{id, title?, columns: [{key, header?, values: [..]}]}].
Result<std::vector<PaperTable>> ReadPaperTables(const ConfigNode& tables) {
  std::vector<PaperTable> out;
  PB_ASSIGN_OR_RETURN(auto items, tables.Elements());
  for (const auto& item : items) {
    PaperTable t;
    PB_ASSIGN_OR_RETURN(t.id, ReadEntryId(item, "table", out));
    PB_RETURN_IF_ERROR(item.Read("title", &t.title));
    PB_ASSIGN_OR_RETURN(ConfigNode columns, item.Child("columns"));
    PB_ASSIGN_OR_RETURN(auto column_items, columns.Elements());
    if (column_items.empty()) return columns.Error("list at least one column");
    for (const auto& c : column_items) {
      PB_ASSIGN_OR_RETURN(PaperTableColumn column, ReadPaperTableColumn(c));
      t.columns.push_back(std::move(column));
    }
    t.node = item;
    out.push_back(std::move(t));
  }
  return out;
}

// why: {kind: bug_fixed | protocol | stand_in | open, text: "..."}; an unknown kind is an error at the kind.
Result<GapWhy> ReadGapWhy(const ConfigNode& node) {
  GapWhy why;
  PB_ASSIGN_OR_RETURN(ConfigNode kind, node.Child("kind"));
  PB_ASSIGN_OR_RETURN(why.kind, kind.AsString());
  std::string kinds;
  bool known = false;
  for (const char* k : kGapWhyKinds) {
    known = known || why.kind == k;
    kinds += (kinds.empty() ? "" : ", ") + std::string(k);
  }
  if (!known) return kind.Error("unknown why kind '" + why.kind + "'; expected one of " + kinds);
  PB_ASSIGN_OR_RETURN(ConfigNode text, node.Child("text"));
  PB_ASSIGN_OR_RETURN(why.text, text.AsString());
  if (why.text.empty()) return text.Error("say why in a line");
  return why;
}

// paper.published: [{quantity, value (null where the paper gives none), unit, metric, note, why}].
Result<std::vector<PublishedValue>> ReadPublished(const ConfigNode& published) {
  std::vector<PublishedValue> out;
  PB_ASSIGN_OR_RETURN(auto items, published.Elements());
  for (const auto& item : items) {
    PublishedValue v;
    PB_ASSIGN_OR_RETURN(ConfigNode quantity, item.Child("quantity"));
    PB_ASSIGN_OR_RETURN(v.quantity, quantity.AsString());
    if (auto value = item.OptionalChild("value")) {
      if (!value->yaml().IsNull()) {
        PB_ASSIGN_OR_RETURN(double d, value->AsDouble());
        v.value = d;
      }
    }
    PB_RETURN_IF_ERROR(item.Read("unit", &v.unit));
    PB_RETURN_IF_ERROR(item.Read("metric", &v.metric));
    PB_RETURN_IF_ERROR(item.Read("note", &v.note));
    if (auto why = item.OptionalChild("why")) {
      PB_ASSIGN_OR_RETURN(v.why, ReadGapWhy(*why));
    }
    out.push_back(std::move(v));
  }
  return out;
}

// paper.curves: [{name, figure, x: [..], y: [..]}], x and y of one length.
Result<std::vector<PublishedCurve>> ReadCurves(const ConfigNode& curves) {
  std::vector<PublishedCurve> out;
  PB_ASSIGN_OR_RETURN(auto items, curves.Elements());
  for (const auto& item : items) {
    PublishedCurve c;
    PB_ASSIGN_OR_RETURN(ConfigNode name, item.Child("name"));
    PB_ASSIGN_OR_RETURN(c.name, name.AsString());
    PB_ASSIGN_OR_RETURN(ConfigNode figure, item.Child("figure"));
    PB_ASSIGN_OR_RETURN(c.figure, figure.AsString());
    PB_ASSIGN_OR_RETURN(ConfigNode x, item.Child("x"));
    PB_ASSIGN_OR_RETURN(c.x, x.AsDoubleList());
    PB_ASSIGN_OR_RETURN(ConfigNode y, item.Child("y"));
    PB_ASSIGN_OR_RETURN(c.y, y.AsDoubleList());
    if (c.x.size() != c.y.size()) return y.Error("x and y differ in length");
    c.node = item;
    out.push_back(std::move(c));
  }
  return out;
}

// head_to_head: {correct?, errors?, class?, methods?}; at least one of correct and errors, no name twice.
Result<HeadToHeadSpec> ReadHeadToHead(const ConfigNode& node) {
  HeadToHeadSpec h;
  h.node = node;
  if (!node.IsMap()) return node.Error("expected a mapping {correct, errors, class, methods}");
  PB_RETURN_IF_ERROR(node.Read("correct", &h.correct));
  PB_RETURN_IF_ERROR(node.Read("errors", &h.errors));
  PB_RETURN_IF_ERROR(node.Read("class", &h.class_label));
  PB_RETURN_IF_ERROR(node.Read("methods", &h.methods));
  if (h.correct.empty() && h.errors.empty()) return node.Error("name a `correct` field, `errors` fields or both");
  auto has_duplicate = [](std::vector<std::string> v) {
    std::sort(v.begin(), v.end());
    return std::adjacent_find(v.begin(), v.end()) != v.end();
  };
  if (has_duplicate(h.errors)) return node.Child("errors").value().Error("a field is listed twice");
  if (has_duplicate(h.methods)) return node.Child("methods").value().Error("a method is listed twice");
  if (node.Has("methods") && h.methods.size() < 2) {
    return node.Child("methods").value().Error("list at least two methods to compare");
  }
  return h;
}

// The document of `text` at `size`: the file without its override blocks, with the size's block merged
// over it. Every block is merged into a probe whatever the size, so a stale override is an error at any
// size. Loaded from the text each time, since YAML::Clone drops the line/column marks errors quote.
Result<YAML::Node> ResolveSize(const std::string& text, const ConfigNode& loaded, RunSize size,
                               const std::string& path) {
  constexpr const char* kBlocks[] = {"quick", "default"};
  auto without_blocks = [&]() {
    YAML::Node doc = YAML::Load(text);
    for (const char* block : kBlocks) {
      if (doc[block]) doc.remove(block);
    }
    return doc;
  };
  YAML::Node doc = without_blocks();
  const YAML::Node all = YAML::Load(text);
  for (const char* block : kBlocks) {
    if (!all[block]) continue;
    if (!all[block].IsMap()) return loaded.Child(block).value().Error("expected a mapping of overrides");
    YAML::Node probe = without_blocks();
    PB_RETURN_IF_ERROR(MergeOverrides(probe, all[block], block, path));
    if (ToString(size) == std::string(block)) doc = probe;
  }
  return doc;
}

}  // namespace

const char* ToString(RunSize size) {
  switch (size) {
    case RunSize::kQuick: return "quick";
    case RunSize::kDefault: return "default";
    case RunSize::kFull: return "full";
  }
  return "full";
}

std::optional<RunSize> ParseRunSize(const std::string& text) {
  for (RunSize size : kAllRunSizes) {
    if (text == ToString(size)) return size;
  }
  return std::nullopt;
}

const char* ToString(Suite suite) { return suite == Suite::kNightly ? "nightly" : "default"; }

std::optional<Suite> ParseSuite(const std::string& text) {
  for (Suite suite : {Suite::kDefault, Suite::kNightly}) {
    if (text == ToString(suite)) return suite;
  }
  return std::nullopt;
}

Result<ExperimentSpec> LoadExperimentSpec(const std::string& path, RunSize size, std::optional<uint64_t> seed_override) {
  // Loaded once to check structure (syntax, duplicate keys, size), then resolved at `size`.
  PB_ASSIGN_OR_RETURN(std::string text, ReadFileAtMost(path, ConfigLimits{}.max_file_bytes));
  PB_ASSIGN_OR_RETURN(ConfigNode loaded, ConfigNode::LoadString(text, path));
  PB_ASSIGN_OR_RETURN(YAML::Node doc, ResolveSize(text, loaded, size, path));
  PB_ASSIGN_OR_RETURN(ConfigNode root, ConfigNode::FromYaml(doc, path));

  ExperimentSpec spec;
  spec.file = path;
  spec.root = root;
  spec.size = size;
  PB_ASSIGN_OR_RETURN(ConfigNode id, root.Child("id"));
  PB_ASSIGN_OR_RETURN(spec.id, id.AsString());
  if (!std::regex_match(spec.id, std::regex("[a-z0-9][a-z0-9_]*"))) {
    return id.Error("id must be snake_case ([a-z0-9_]+), got '" + spec.id + "'");
  }
  constexpr size_t kMaxIdLength = 100;  // it names the output folder (file names stop at 255 bytes)
  if (spec.id.size() > kMaxIdLength) {
    return id.Error("id is " + std::to_string(spec.id.size()) + " characters long, over the limit of " +
                    std::to_string(kMaxIdLength));
  }
  PB_ASSIGN_OR_RETURN(ConfigNode title, root.Child("title"));
  PB_ASSIGN_OR_RETURN(spec.title, title.AsString());
  PB_ASSIGN_OR_RETURN(ConfigNode task, root.Child("task"));
  PB_ASSIGN_OR_RETURN(spec.task, task.AsString());

  PB_ASSIGN_OR_RETURN(ConfigNode paper, root.Child("paper"));
  PB_ASSIGN_OR_RETURN(ConfigNode citation, paper.Child("citation"));
  PB_ASSIGN_OR_RETURN(spec.citation, citation.AsString());
  PB_RETURN_IF_ERROR(paper.Read("source", &spec.source));
  if (auto table = paper.OptionalChild("table")) table->AcceptSubtree();  // free-form: the paper's own layout
  if (auto published = paper.OptionalChild("published")) {
    PB_ASSIGN_OR_RETURN(spec.published, ReadPublished(*published));
  }
  if (auto curves = paper.OptionalChild("curves")) {
    PB_ASSIGN_OR_RETURN(spec.published_curves, ReadCurves(*curves));
  }
  if (auto claims = paper.OptionalChild("claims")) {
    PB_ASSIGN_OR_RETURN(spec.claims, ReadClaims(*claims));
  }
  if (auto tables = paper.OptionalChild("tables")) {
    PB_ASSIGN_OR_RETURN(spec.paper_tables, ReadPaperTables(*tables));
  }
  if (auto head_to_head = root.OptionalChild("head_to_head")) {
    PB_ASSIGN_OR_RETURN(spec.head_to_head, ReadHeadToHead(*head_to_head));
  }
  PB_RETURN_IF_ERROR(root.Read("stand_in_note", &spec.stand_in_note));
  if (auto suite = root.OptionalChild("suite")) {
    PB_ASSIGN_OR_RETURN(std::string name, suite->AsString());
    const auto parsed = ParseSuite(name);
    if (!parsed) return suite->Error("suite must be default or nightly, got '" + name + "'");
    spec.suite = *parsed;
  }
  long long seed = 1;
  PB_RETURN_IF_ERROR(root.Read("seed", &seed));
  if (seed < 0) return root.Child("seed").value().Error("seed must be >= 0");
  spec.seed = seed_override ? *seed_override : static_cast<uint64_t>(seed);
  PB_RETURN_IF_ERROR(root.Read("repeats", &spec.repeats, 1, 1000));
  PB_RETURN_IF_ERROR(root.Read("timing_noise_ratio", &spec.timing_noise_ratio, 1.0, 100.0));
  if (auto tolerances = root.OptionalChild("tolerances")) {
    PB_ASSIGN_OR_RETURN(auto entries, tolerances->Entries());
    for (const auto& [metric, node] : entries) {
      PB_ASSIGN_OR_RETURN(double t, node.AsDouble(0.0));
      spec.tolerances[metric] = t;
    }
  }
  spec.config_hash = Sha256Builder().Add(TrialConfigText(root)).Add(static_cast<long long>(spec.seed)).Hex();
  return spec;
}

Result<PublishedMatrix> ReadPublishedMatrix(const ConfigNode& node, size_t rows, size_t cols) {
  PB_ASSIGN_OR_RETURN(auto items, node.Elements());
  if (rows && items.size() != rows) return node.Error("expected " + std::to_string(rows) + " rows");
  PublishedMatrix m;
  for (const auto& item : items) {
    PB_ASSIGN_OR_RETURN(auto cells, item.Elements());
    std::vector<std::optional<double>> row;
    for (const auto& cell : cells) {
      if (cell.yaml().IsNull() || (cell.IsScalar() && cell.yaml().Scalar() == "x")) {
        cell.AcceptSubtree();
        row.push_back(std::nullopt);
      } else {
        PB_ASSIGN_OR_RETURN(double v, cell.AsDouble());
        row.push_back(v);
      }
    }
    if (cols && row.size() != cols) return item.Error("expected " + std::to_string(cols) + " values");
    m.push_back(std::move(row));
  }
  return m;
}

Result<std::map<std::string, double>> ReadPublishedByName(const ConfigNode& node,
                                                          const std::vector<std::string>& names,
                                                          const std::string& what, double min, double max) {
  PB_ASSIGN_OR_RETURN(auto entries, node.Entries());
  std::map<std::string, double> out;
  for (const auto& [key, value] : entries) {
    if (std::find(names.begin(), names.end(), key) == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      return value.Error("unknown " + what + "; expected one of " + list);
    }
    PB_ASSIGN_OR_RETURN(double v, value.AsDouble(min, max));
    out[key] = v;
  }
  return out;
}

}  // namespace perceptbench::experiments
