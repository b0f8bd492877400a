// jumpsweep report: the paper's Tables III-VIII, engine values beside the paper's.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "engine/cli/args.h"
#include "engine/cli/commands.h"
#include "engine/common/output_file.h"
#include "engine/report/embedded.h"
#include "engine/report/html_page.h"
#include "engine/report/report.h"
#include "engine/report/validation_report.h"
#include "engine/store/store.h"
#include "engine/sweep/strict_json.h"


namespace jumpsweep::cli {
namespace {

struct ReportArgs {
  std::string table = "all";
  std::string db;
  std::string format = "md";
  std::string out_dir;
  // Empty: the copies built into the binary (engine/report/embedded.cmake).
  std::string paper_values;
  std::string sweeps_dir;  // table3.json ... table8.json: the tables' cells
  double drift_threshold = 0.02;  // validation tables: flag relative changes above this
  int runs_per_page = report::kRunsPerPage;  // html: "All runs" on pages of this many
  bool runs_per_page_given = false;
};

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// Every value under a table must be a number (the paper's) or an object of
// them; only "source" is text. A string where a number belongs would show
// as a missing paper value, silently.
void CheckPaperValueTypes(const nlohmann::json& j, const std::string& path,
                          const std::string& where) {
  for (const auto& [k, v] : j.items()) {
    const std::string at = where.empty() ? k : where + "." + k;
    if (where.empty() && k == "source") {
      if (!v.is_string()) throw UsageError("paper values '" + path + "': source must be a string");
      continue;
    }
    if (v.is_object()) {
      CheckPaperValueTypes(v, path, at);
    } else if (where.empty()) {
      throw UsageError("paper values '" + path + "': " + EchoKey(at) +
                       " must be an object of the table's values");
    } else if (!v.is_number()) {
      throw UsageError("paper values '" + path + "': " + EchoKey(at) +
                       " must be a number (the paper's value)");
    }
  }
}

nlohmann::json ReadPaperValues(const std::string& path) {
  if (path.empty()) {
    nlohmann::json j = nlohmann::json::parse(report::BuiltInPaperValues());
    if (!j.is_object()) throw std::runtime_error("the built-in paper values are not a JSON object");
    return j;
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw UsageError("cannot read paper values '" + path + "' (not a regular file)");
  }
  if (std::filesystem::file_size(path, ec) > (uintmax_t{16} << 20)) {
    throw UsageError("paper values '" + path + "' is larger than 16 MiB");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError("cannot read paper values '" + path + "'");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // The sweep files' strict reader: duplicate keys, NaN and deep nesting refused.
  std::vector<SpecIssue> issues;
  const std::optional<nlohmann::ordered_json> parsed = ParseStrictJson(text, path, &issues);
  if (!issues.empty()) {
    throw UsageError("paper values " + issues.front().key + ": " + issues.front().message);
  }
  nlohmann::json j(*parsed);
  if (!j.is_object()) throw UsageError("paper values '" + path + "' is not a JSON object");
  CheckPaperValueTypes(j, path, "");
  return j;
}

// `report validation3` ... (or `validation`: all of them): the rows of
// `jumpsweep validate` per paper table (engine/report/validation_report.h).
int RunValidationReport(const ReportArgs& a) {
  const std::vector<std::string>& names = report::ValidationTableNames();
  if (a.format != "md" && a.format != "csv") {
    throw UsageError("validation tables are md or csv, not '" + a.format + "'");
  }
  if (!(a.drift_threshold > 0) || !std::isfinite(a.drift_threshold)) {
    throw UsageError("--drift-threshold must be a positive number (a relative change, 0.02 = 2 %)");
  }
  const std::string path = DatabasePath(a.db);
  if (!std::filesystem::exists(path)) throw UsageError("no database at '" + path + "'");
  const store::Store store = store::Store::Open(path, /*read_only=*/true);
  const store::ReportReads reads(store);
  const std::vector<std::string> chosen = a.table == "validation" ? names : std::vector<std::string>{a.table};
  for (size_t i = 0; i < chosen.size(); ++i) {
    const std::string text =
        report::RenderValidationReport(reads, chosen[i], a.format, a.drift_threshold, a.sweeps_dir);
    if (a.out_dir.empty()) {
      std::cout << (i ? "\n" : "") << text;
      continue;
    }
    CreateOutputDirectory(a.out_dir, "the report");
    const std::filesystem::path file = std::filesystem::path(a.out_dir) / (chosen[i] + "." + a.format);
    WriteFileAtomically(file.string(), text, "report file");
    std::cout << "wrote " << file.string() << "\n";
  }
  return kExitOk;
}

// `report --format html --out DIR`: DIR/index.html and DIR/runs/*.html
// (engine/report/html_page.h), every table at once.
int RunHtmlReport(const ReportArgs& a) {
  if (a.out_dir.empty()) throw UsageError("--format html writes a folder: give --out DIR");
  if (a.table != "all") {
    throw UsageError("--format html writes every table (leave out '" + a.table + "')");
  }
  const nlohmann::json paper = ReadPaperValues(a.paper_values);
  const std::string path = DatabasePath(a.db);
  if (!std::filesystem::exists(path)) throw UsageError("no database at '" + path + "'");
  store::Store store = store::Store::Open(path, /*read_only=*/true);
  const report::HtmlReportStats stats =
      report::WriteHtmlReport(store, a.out_dir, paper, a.sweeps_dir, EngineVersion(), a.runs_per_page);
  std::cout << "wrote " << (std::filesystem::path(a.out_dir) / "index.html").string() << " and "
            << stats.runs << " run pages, " << stats.comparisons + 1 << " comparison pages ("
            << stats.bytes << " bytes)\n";
  return kExitOk;
}

// --out must name a folder (or nothing yet): a file there is bad input,
// found before the database is read.
void CheckOutDir(const std::string& dir) {
  std::error_code ec;
  if (!dir.empty() && std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec)) {
    throw UsageError("--out '" + dir + "' is not a directory");
  }
}

int RunReport(const ReportArgs& a) {
  CheckOutDir(a.out_dir);
  if (a.runs_per_page_given && a.format != "html") {
    throw UsageError("--runs-per-page is for --format html (the HTML report's \"All runs\" pages)");
  }
  if (a.table == "validation" || Contains(report::ValidationTableNames(), a.table)) {
    return RunValidationReport(a);
  }
  const std::vector<std::string>& tables = report::TableNames();
  if (a.table != "all" && !Contains(tables, a.table)) {
    throw UsageError("unknown table '" + a.table + "' (table3 ... table8, all, validation3 ... validation8 or validation)");
  }
  if (a.format == "html") return RunHtmlReport(a);
  if (!Contains(report::FormatNames(), a.format)) {
    throw UsageError("unknown --format '" + a.format + "' (md, csv, tex or html)");
  }
  const nlohmann::json paper = ReadPaperValues(a.paper_values);
  const std::string path = DatabasePath(a.db);
  if (!std::filesystem::exists(path)) throw UsageError("no database at '" + path + "'");
  const store::Store store = store::Store::Open(path, /*read_only=*/true);
  const store::ReportReads reads(store);

  const std::vector<std::string> chosen =
      a.table == "all" ? tables : std::vector<std::string>{a.table};
  if (a.out_dir.empty()) {
    for (size_t i = 0; i < chosen.size(); ++i) {
      std::cout << (i ? "\n" : "")
                << report::RenderReport(reads, chosen[i], a.format, paper, a.sweeps_dir,
                                        EngineVersion());
    }
    return kExitOk;
  }
  CreateOutputDirectory(a.out_dir, "the report");
  for (const auto& t : chosen) {
    const std::filesystem::path file = std::filesystem::path(a.out_dir) / (t + "." + a.format);
    WriteFileAtomically(
        file.string(),
        report::RenderReport(reads, t, a.format, paper, a.sweeps_dir, EngineVersion()),
        "report file");
    std::cout << "wrote " << file.string() << "\n";
  }
  return kExitOk;
}

}  // namespace

void AddReportCommand(CLI::App& app, CommandFn* run) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* cmd =
      app.add_subcommand("report", "The paper's Tables III-VIII: engine values beside the paper's");
  cmd->add_option("table", args->table,
                  "table3, table4, table5, table6, table7, table8 or all; validation3, validation4, "
                  "validation5, validation7, validation8 or validation")
      ->capture_default_str();
  cmd->add_option("--db", args->db, "Database file");
  cmd->add_option("--format", args->format, "md, csv, tex, or html (a browsable folder: needs --out)")->capture_default_str();
  cmd->add_option("--out", args->out_dir, "Write one file per table (table3.md, ...) into DIR; html: DIR/index.html and DIR/runs/");
  cmd->add_option("--drift-threshold", args->drift_threshold,
                  "Validation tables: flag a cell whose value moves by more than this (relative)")
      ->capture_default_str();
  cmd->add_option("--runs-per-page", args->runs_per_page,
                  "html: \"All runs\" in index.html up to this many runs, else on pages of this many "
                  "(all-runs/1.html, ...)")
      ->check(CLI::Range(1, 1000000))
      ->each([args](const std::string&) { args->runs_per_page_given = true; })
      ->capture_default_str();
  cmd->add_option("--paper-values", args->paper_values,
                  "The paper's values (JSON; default: reports/paper_values.json as built in)");
  cmd->add_option("--sweeps", args->sweeps_dir,
                  "Folder of the tables' sweep files (table3.json ... table8.json), which give "
                  "each table and its validation table their cells (default: sweeps/ as built in)");
  cmd->callback([args, run] { *run = [args] { return RunReport(*args); }; });
}

}  // namespace jumpsweep::cli
