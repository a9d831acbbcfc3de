// The sixdof subcommands, separate from main.cpp so that only main.cpp pays
// for CLI11's headers. Each returns the process exit code.
#pragma once
#include <array>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sweeps/grid_axes.hpp"

namespace sixdof::reference {
class Catalog;
}

namespace sixdof::cli {

// A command line that names no valid command (exit 2, "sixdof: error: ...").
struct UsageError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct CommonOptions {
  std::optional<std::string> data_dir;   // --data
  std::optional<std::string> cases_dir;  // --cases
  // --integrator, --step, --atmosphere, ...: the grid axes that have a run
  // option (sweeps/grid_axes.hpp); the others stay at their defaults.
  sweeps::GridPoint grid;
  bool stop_outside_tables = false;  // RunSettings::stop_outside_tables
  bool quiet = false;
};

// The scenario catalog: --cases, then $SIXDOF_CASES, then reference/cases.
std::filesystem::path cases_dir(const CommonOptions& opt);
reference::Catalog load_catalog(const CommonOptions& opt);

int cmd_cases(const CommonOptions& opt);
// Runs every checkData staticShot of a DAVE-ML file; 0 if all pass, 1 otherwise.
int cmd_daveml_check(const std::string& file, bool quiet);
// Trims an aircraft case with each of the three trim definitions (or only the
// one given with --trim-definition) and prints the solution and residuals.
int cmd_trim(const CommonOptions& opt, const std::string& id, bool only_selected_definition);
// The implementation choices of --integrator, --step, --atmosphere, ...
// (sweeps::run_settings of the options' grid point).
RunSettings run_settings(const CommonOptions& opt);
// A run option that changes nothing for a case named on the command line is
// refused (std::invalid_argument naming the option, the case and why), as a
// spec's grid value is. With all_cases (--all) it applies to the cases that
// use it, and a note names the others.
void refuse_unhonoured_options(const CommonOptions& opt, const std::vector<const Scenario*>& scenarios, bool all_cases);

// ic_file: start the one case from the [initial_state] of this file (sixdof ic).
int cmd_run(const CommonOptions& opt, const std::vector<std::string>& ids, const std::string& out_dir,
            const std::optional<std::string>& ic_file = std::nullopt);
// The initial state of a case (or of one variant of a spec) in every frame,
// with the constants; format "table", "toml" or "json"; to stdout or `out_file`.
struct IcCommandOptions {
  std::string case_id;
  std::optional<std::string> spec_file;
  std::optional<long> sample;
  std::optional<std::size_t> variant;
  std::string format = "table";
  std::optional<std::string> out_file;
};
int cmd_ic(const CommonOptions& opt, const IcCommandOptions& ic);
// Every given case (or every runnable one with `all`): compared with the NESC
// SIMs, the orbital ones with their independent checks (reference/orbital_checks.hpp).
int cmd_check(const CommonOptions& opt, const std::vector<std::string>& ids, bool all, const std::string& out_dir,
              bool require_inside);
int cmd_compare(const CommonOptions& opt, std::vector<std::string> ids, bool all,
                const std::optional<std::string>& results_dir, const std::optional<std::string>& out_dir);

// sweep and mc: a spec file, or the grid from options.
struct BatchCommandOptions {
  std::string command;                 // "sweep" | "mc"
  std::optional<std::string> spec_file;
  std::string out;
  int threads = 0;
  bool resume = false;
  bool force = false;
  bool no_lanes = false;               // every variant on the scalar path (benchmarking, testing)
  std::optional<long> sample;
  std::vector<std::string> cases;
  // --integrators, --steps, ...: the values of each grid axis (empty: the default)
  std::array<std::vector<std::string>, sweeps::kGridAxisCount> grid;
  std::string option_text;             // the options as given, stored with the results
};
int cmd_batch(const CommonOptions& opt, const BatchCommandOptions& b);
int cmd_export(const std::string& store, std::size_t variant, const std::string& out);
// Attributes every SIM's deviation from sixdof's baseline to implementation
// choices; writes OUT/explain.csv and OUT/explain.h5 (docs/explain.md).
int cmd_explain(const CommonOptions& opt, const std::vector<std::string>& ids, bool all, const std::string& out_dir);
// sensitivity: variance shares of a Monte-Carlo store (docs/report.md).
struct SensitivityCommandOptions {
  std::string store;
  std::vector<double> times;         // empty: 1/4, 1/2, 3/4 and the end of each record
  std::vector<std::string> signals;  // empty: every signal
  std::optional<std::string> out;    // default <store>.sensitivity.csv
  std::size_t resamples = 200;       // bootstrap resamples
  bool quiet = false;
};
int cmd_sensitivity(const SensitivityCommandOptions& s);
// report: OUT/index.html from check directories, batch stores, explain tables.
struct ReportCommandOptions {
  std::vector<std::string> inputs;
  std::string out_dir;
  std::vector<std::string> signals;  // empty: the default selection (docs/report.md)
  std::size_t resamples = 200;
};
int cmd_report(const CommonOptions& opt, const ReportCommandOptions& r);
// The standard performance workloads; --mc10k adds the 10,000-sample Monte-Carlo.
int cmd_bench_store(const CommonOptions& opt, bool json);
int cmd_bench(const CommonOptions& opt, bool json, bool with_mc10k);

}  // namespace sixdof::cli
