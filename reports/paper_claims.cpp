#include "reports/paper_claims.h"

#include <algorithm>
#include <filesystem>

#include "reports/csv_writer.h"
#include "reports/file_io.h"
#include "reports/text_format.h"

namespace perceptbench::reports {
namespace {

std::string NumberOrEmpty(const std::optional<double>& v) { return v ? FormatNumber(*v) : std::string(); }

constexpr const char* kClaimsDir = "claims";
constexpr const char* kTableSuffix = "_claims";

}  // namespace

std::string PaperKeyOf(const std::string& experiment_id) { return experiment_id.substr(0, experiment_id.find('_')); }

std::map<std::string, Table> PaperClaimTables(const std::vector<ExperimentReport>& reports) {
  std::vector<const ExperimentReport*> sorted;
  for (const ExperimentReport& r : reports) {
    if (!r.claims.empty()) sorted.push_back(&r);
  }
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const ExperimentReport* a, const ExperimentReport* b) { return a->id < b->id; });
  std::map<std::string, Table> tables;
  for (const ExperimentReport* r : sorted) {
    const std::string paper = PaperKeyOf(r->id);
    Table& t = tables[paper];
    if (t.id.empty()) {
      t.id = paper + kTableSuffix;
      t.title = paper + ": every claim of its experiments, with our verdict";
      t.columns = {"experiment", "size",     "claim",          "statement",     "verdict",
                   "evidence",   "deciding_value", "interval_low", "interval_high", "unit"};
    }
    for (const Claim& c : r->claims) {
      t.rows.push_back({r->id, RunSizeOf(*r), c.id, c.statement, ToString(c.verdict), c.evidence,
                        NumberOrEmpty(c.deciding_value), NumberOrEmpty(c.interval_low),
                        NumberOrEmpty(c.interval_high), c.unit});
    }
  }
  return tables;
}

Status WritePaperClaimTables(const std::string& out_root, const std::vector<ExperimentReport>& reports) {
  namespace fs = std::filesystem;
  const std::map<std::string, Table> tables = PaperClaimTables(reports);
  const fs::path dir = fs::path(out_root) / kClaimsDir;
  std::error_code ec;
  if (fs::is_directory(dir, ec)) {
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
      const std::string name = e.path().filename().string();
      const std::string suffix = std::string(kTableSuffix) + ".csv";
      if (name.size() <= suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
      if (tables.count(name.substr(0, name.size() - suffix.size()))) continue;
      fs::remove(e.path(), ec);
    }
  }
  if (tables.empty()) return Status::Ok();
  fs::create_directories(dir, ec);
  if (ec) return IoError("cannot create " + dir.string() + ": " + ec.message());
  for (const auto& [paper, table] : tables) {
    PB_ASSIGN_OR_RETURN(std::string text, FormatTableCsv(table));
    PB_RETURN_IF_ERROR(AtomicWriteText((dir / (table.id + ".csv")).string(), text));
  }
  return Status::Ok();
}

}  // namespace perceptbench::reports
