#include "reports/data_compare.h"

#include <map>
#include <set>

namespace perceptbench::reports {
namespace {

constexpr size_t kFilesNamed = 5;  // files listed in the line; the rest are counted

const nlohmann::json* DataOf(const nlohmann::json& provenance) {
  if (!provenance.is_object()) return nullptr;
  const auto it = provenance.find("data");
  if (it == provenance.end() || !it->is_object()) return nullptr;
  const auto hash = it->find("hash");
  if (hash == it->end() || !hash->is_string()) return nullptr;
  return &*it;
}

/// path -> "bytes:sha256" (or the error) of every file of a "data" member.
std::map<std::string, std::string> Digests(const nlohmann::json& data) {
  std::map<std::string, std::string> out;
  const auto files = data.find("files");
  if (files == data.end() || !files->is_array()) return out;
  for (const auto& f : *files) {
    if (!f.is_object() || !f.contains("path") || !f["path"].is_string()) continue;
    out[f["path"].get<std::string>()] = f.value("sha256", std::string()) + ":" + f.value("error", std::string()) +
                                        ":" + std::to_string(f.value("bytes", int64_t{-1}));
  }
  return out;
}

std::string Side(const nlohmann::json& data, size_t files) {
  return data["hash"].get<std::string>().substr(0, 12) + " (" + std::to_string(files) + " file" +
         (files == 1 ? "" : "s") + ")";
}

}  // namespace

std::string DataDifference(const nlohmann::json& base_provenance, const nlohmann::json& next_provenance) {
  const nlohmann::json* base = DataOf(base_provenance);
  const nlohmann::json* next = DataOf(next_provenance);
  if (base == nullptr || next == nullptr || (*base)["hash"] == (*next)["hash"]) return "";
  const auto b = Digests(*base), n = Digests(*next);
  std::set<std::string> paths;
  for (const auto& kv : b) paths.insert(kv.first);
  for (const auto& kv : n) paths.insert(kv.first);
  std::string differ;
  size_t count = 0;
  for (const std::string& p : paths) {
    const auto bi = b.find(p), ni = n.find(p);
    if (bi != b.end() && ni != n.end() && bi->second == ni->second) continue;
    const char* how = bi == b.end() ? " (new only)" : ni == n.end() ? " (base only)" : "";
    if (++count <= kFilesNamed) differ += (differ.empty() ? "" : ", ") + p + how;
  }
  if (count > kFilesNamed) differ += " and " + std::to_string(count - kFilesNamed) + " more";
  return "the two sides read different data: data hash " + Side(*base, b.size()) + " vs " + Side(*next, n.size()) +
         (differ.empty() ? "" : "; differ: " + differ);
}

}  // namespace perceptbench::reports
