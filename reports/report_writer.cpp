#include "reports/report_writer.h"

#include <algorithm>
#include <filesystem>

#include "reports/csv_writer.h"
#include "reports/file_io.h"
#include "reports/html_writer.h"

namespace perceptbench::reports {

Result<WrittenReport> WriteExperimentReport(const std::string& out_dir, const ExperimentReport& report,
                                            const WriteOptions& options) {
  // Everything is formatted (and so validated) before the first byte is written.
  PB_ASSIGN_OR_RETURN(std::string csv, FormatResultsCsv(report.rows));
  PB_RETURN_IF_ERROR(ValidateReportParts(report));
  std::vector<std::pair<std::string, std::string>> tables;
  for (const Table& t : report.tables) {
    PB_ASSIGN_OR_RETURN(std::string text, FormatTableCsv(t));
    tables.emplace_back(out_dir + "/tables/" + t.id + ".csv", std::move(text));
  }
  WrittenReport written;
  written.results_sha256 = Sha256HexOf(csv);
  PB_ASSIGN_OR_RETURN(std::string summary, FormatSummaryJson(report, written.results_sha256));
  std::string html;
  if (options.write_html) {
    PB_ASSIGN_OR_RETURN(html, RenderReportHtml(report, written.results_sha256));
  }
  auto write = [&](const std::string& path, const std::string& text) -> Status {
    PB_RETURN_IF_ERROR(AtomicWriteText(path, text));
    written.files.push_back(path);
    return Status::Ok();
  };
  PB_RETURN_IF_ERROR(write(out_dir + "/results.csv", csv));
  for (const auto& [path, text] : tables) PB_RETURN_IF_ERROR(write(path, text));
  if (options.write_html) PB_RETURN_IF_ERROR(write(out_dir + "/report.html", html));
  PB_RETURN_IF_ERROR(write(out_dir + "/summary.json", summary));
  return written;
}

Result<ExperimentReport> ReadExperimentDir(const std::string& dir, const ReadOptions& options) {
  ResultsCsvInfo info;
  PB_ASSIGN_OR_RETURN(ExperimentReport report, ReadSummaryJson(dir + "/summary.json", &info));
  if (!options.read_rows) return report;
  const std::string csv_path = dir + "/results.csv";
  PB_ASSIGN_OR_RETURN(std::string csv, ReadText(csv_path));
  if (options.verify_hash) {
    const std::string sha = Sha256HexOf(csv);
    if (sha != info.sha256) {
      return InvalidInput(csv_path + ": sha256 " + sha + " does not match summary.json's " + info.sha256 +
                          " (the folder mixes outputs of different runs)");
    }
  }
  PB_ASSIGN_OR_RETURN(report.rows, ParseResultsCsv(csv, csv_path, &info.columns));
  if (options.verify_hash && static_cast<int>(report.rows.size()) != info.rows) {
    return InvalidInput(csv_path + ": " + std::to_string(report.rows.size()) + " rows, summary.json says " +
                        std::to_string(info.rows));
  }
  return report;
}

Result<std::vector<std::string>> FindExperimentDirs(const std::string& root) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(root, ec)) return NotFound(root + ": no such directory");
  if (fs::exists(fs::path(root) / "summary.json", ec)) return std::vector<std::string>{root};
  std::vector<std::string> dirs;
  for (const auto& entry : fs::directory_iterator(root, ec)) {
    if (entry.is_directory(ec) && fs::exists(entry.path() / "summary.json", ec)) {
      dirs.push_back(entry.path().string());
    }
  }
  if (ec) return IoError(root + ": cannot list: " + ec.message());
  if (dirs.empty()) return NotFound(root + ": no summary.json in it or its sub-folders");
  std::sort(dirs.begin(), dirs.end());
  return dirs;
}

Result<std::vector<ExperimentReport>> ReadExperimentTree(const std::string& root, const ReadOptions& options) {
  PB_ASSIGN_OR_RETURN(std::vector<std::string> dirs, FindExperimentDirs(root));
  std::vector<ExperimentReport> reports;
  for (const std::string& d : dirs) {
    PB_ASSIGN_OR_RETURN(ExperimentReport r, ReadExperimentDir(d, options));
    reports.push_back(std::move(r));
  }
  return reports;
}

}  // namespace perceptbench::reports
