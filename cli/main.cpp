// sixdof command line: parses arguments and dispatches to cli/commands.cpp.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdlib>
#include <iostream>

#include "cli/commands.hpp"
#include "reference/nearest_name.hpp"
#include "sweeps/grid_axes.hpp"

namespace {

std::string join(const std::vector<std::string>& words, const char* separator) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : separator) + w;
  return out;
}

bool is_number(const std::string& s) {
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return !s.empty() && end && *end == '\0';
}

// A grid axis's value checked while the command line is parsed, so that a bad
// one is a usage error like any other.
CLI::Validator grid_value_validator(const sixdof::sweeps::GridAxis& axis) {
  return CLI::Validator(
      [&axis](std::string& value) -> std::string {
        try {
          axis.check(value);
          return {};
        } catch (const std::exception& e) {
          return e.what();
        }
      },
      "", "");
}

// A usage error as one "sixdof: error:" line that names the bad command or
// option with the nearest valid one, exit 2 (docs/cli.md). CLI11's own
// messages say neither which subcommand nor what was meant.
int usage_error(const CLI::App& app, const CLI::ParseError& e, int argc, char** argv) {
  std::vector<std::string> commands;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    commands.push_back(sub->get_name());
  int first = 1;
  while (first < argc && argv[first][0] == '-') ++first;
  std::string message;
  if (first >= argc) {
    message = std::string(e.what()) + "; commands: " + join(commands, ", ") + " (sixdof --help)";
  } else if (const std::string word = argv[first];
             std::find(commands.begin(), commands.end(), word) == commands.end()) {
    message = "unknown command '" + word + "'" + sixdof::reference::did_you_mean(word, commands) +
              "; commands: " + join(commands, ", ");
  } else {
    const CLI::App* sub = app.get_subcommand(word);
    for (int i = first + 1; i < argc && message.empty(); ++i) {
      const std::string arg = argv[i];
      if (arg.size() < 2 || arg[0] != '-' || arg == "--" || is_number(arg)) continue;
      const std::string name = arg.substr(0, arg.find('='));
      if (sub->get_option_no_throw(name) || name == "-h" || name == "--help") continue;
      std::vector<std::string> options;
      for (const CLI::Option* o : sub->get_options()) {
        for (const std::string& l : o->get_lnames()) options.push_back("--" + l);
        for (const std::string& s : o->get_snames()) options.push_back("-" + s);
      }
      message = word + ": unknown option '" + name + "'" + sixdof::reference::did_you_mean(name, options) +
                " (sixdof " + word + " --help)";
    }
    if (message.empty()) message = word + ": " + e.what() + " (sixdof " + word + " --help)";
  }
  std::cerr << "sixdof: error: " << message << "\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sixdof::cli;
  CLI::App app{"sixdof: reproduce the NASA NESC 6-DOF check cases, compare with the published SIMs"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("sixdof ") + SIXDOF_VERSION + " (git " + SIXDOF_GIT_REVISION + ")");
  CommonOptions opt;
  auto add_common = [&](CLI::App* sub, bool with_run_settings) {
    sub->add_option("--data", opt.data_dir, "NESC data directory (default: $SIXDOF_DATA, then ../shared/nesc)");
    sub->add_option("--cases", opt.cases_dir, "scenario catalog directory (default: $SIXDOF_CASES, then reference/cases)");
    sub->add_flag("-q,--quiet", opt.quiet, "print only errors and the final summary");
    if (!with_run_settings) return;
    // One option per grid axis that has a run option, from the axis table;
    // a bad value is a usage error naming the option.
    for (const sixdof::sweeps::GridAxis& axis : sixdof::sweeps::kGridAxes)
      if (axis.run_option)
        sub->add_option(axis.run_option, opt.grid[axis.id], std::string(axis.words) + ": " + axis.accepted())
            ->capture_default_str()
            ->check(grid_value_validator(axis));
    sub->add_flag("--stop-outside-tables", opt.stop_outside_tables,
                  "fail a case when a DAVE-ML table input leaves its breakpoints (default: hold the end value)");
  };

  auto* cases = app.add_subcommand("cases", "list the case ids, whether each runs, and what it verifies\n  example: sixdof cases");
  add_common(cases, false);

  std::vector<std::string> run_ids;
  std::string run_out;
  std::optional<std::string> run_ic;
  auto* run = app.add_subcommand("run", "run cases, write OUT/<case-id>.csv (NESC columns) and OUT/<case-id>.h5\n"
                                        "  example: sixdof run atmos-09 atmos-10 -o out");
  run->add_option("cases", run_ids, "case ids (see 'sixdof cases')")->required();
  run->add_option("-o,--out", run_out, "output directory")->required();
  run->add_option("--ic", run_ic, "start the (one) case from the [initial_state] of this file (written by 'sixdof ic --format toml'"
                                  " and by every run as OUT/<case-id>.ic.toml)");
  add_common(run, true);

  IcCommandOptions ic_opt;
  auto* ic = app.add_subcommand("ic", "a case's initial state in every frame (geodetic, ECEF, ECI, NED, body), with every\n"
                                      "  constant that enters, in SI and English units with S-119 names\n"
                                      "  examples: sixdof ic atmos-11\n"
                                      "            sixdof ic atmos-09 --spec sweeps/examples/atmos-09-mc.toml --sample 17 --format toml");
  ic->add_option("case", ic_opt.case_id, "case id")->required();
  ic->add_option("--format", ic_opt.format, "table | toml | json")->capture_default_str();
  ic->add_option("--spec", ic_opt.spec_file, "a variant spec: the initial state of one of its variants");
  ic->add_option("--sample", ic_opt.sample, "with --spec: Monte-Carlo sample K of the case (first grid point)");
  ic->add_option("--variant", ic_opt.variant, "with --spec: variant index (as in the store's summary.csv)");
  ic->add_option("-o,--out", ic_opt.out_file, "write to this file instead of standard output");
  add_common(ic, true);

  std::string check_out;
  std::vector<std::string> check_ids;
  bool check_all = false, require_inside = false;
  auto* check = app.add_subcommand("check", "run cases, compare with the NESC SIMs (orbital cases: with their independent checks),\n"
                                            "  write OUT/<case-id>.csv, OUT/summary.csv and OUT/checks.csv\n"
                                            "  examples: sixdof check --all -o out\n"
                                            "            sixdof check orbit-02 atmos-09 -o out");
  check->add_option("cases", check_ids, "case ids (see 'sixdof cases')");
  check->add_flag("--all", check_all, "every runnable case");
  check->add_option("-o,--out", check_out, "output directory")->required();
  check->add_flag("--require-inside", require_inside,
                  "exit 3 if any compared signal is outside the family or any independent check fails");
  add_common(check, true);

  std::vector<std::string> cmp_ids;
  bool cmp_all = false;
  std::optional<std::string> cmp_results, cmp_out;
  auto* compare = app.add_subcommand("compare", "per case and signal: max deviation from each SIM and the family verdict\n"
                                                "  examples: sixdof compare atmos-01 atmos-09\n"
                                                "            sixdof compare --all --results my_tool_csvs/ -o report/");
  compare->add_option("cases", cmp_ids, "case ids");
  compare->add_flag("--all", cmp_all, "every runnable case");
  compare->add_option("--results", cmp_results,
                      "compare another tool's NESC-format CSVs in DIR (<case-id>.csv or Atmos_02*.csv / Orbit_07C*.csv, any\n"
                      "  case; SI or English units; docs/comparison.md §9) instead of running sixdof");
  compare->add_option("-o,--out", cmp_out, "write OUT/summary.csv");
  add_common(compare, true);

  std::string dml_file;
  auto* dml_check = app.add_subcommand("daveml-check", "run every checkData staticShot of a DAVE-ML file against its tolerance\n"
                                                      "  example: sixdof daveml-check F16_aero.dml");
  dml_check->add_option("file", dml_file, "DAVE-ML (.dml) file")->required();
  dml_check->add_flag("-q,--quiet", opt.quiet, "print only failures and the summary");

  std::string trim_id;
  auto* trim = app.add_subcommand("trim", "trim an aircraft case (all three straight-and-level definitions unless\n"
                                          "  --trim-definition is given) and print pitch, controls, rates and residuals\n"
                                          "  example: sixdof trim atmos-11");
  trim->add_option("case", trim_id, "case id of an aircraft case (atmos-11 .. atmos-16)")->required();
  add_common(trim, true);

  BatchCommandOptions sweep_opt, mc_opt;
  auto add_batch = [&](const char* name, const char* help, BatchCommandOptions& b) {
    b.command = name;
    auto* sub = app.add_subcommand(name, help);
    sub->add_option("spec", b.spec_file, "variant spec (TOML, docs/batch.md)");
    sub->add_option("-o,--out", b.out, "the batch store (HDF5); summaries go next to it")->required();
    sub->add_option("--threads", b.threads, "worker threads (default: all cores)");
    sub->add_flag("--resume", b.resume, "finish an interrupted store (only pending variants run); on a finished one, regenerate missing summaries");
    sub->add_flag("--force", b.force, "replace an existing store of another spec, or an unfinished one (starting over)");
    sub->add_flag("--no-lanes", b.no_lanes, "run every variant alone on the scalar path (agrees with the lane path to 1e-12; for benchmarks and checks)");
    sub->add_option("--case", b.cases, "case ids (or 'all'), instead of a spec file");
    for (const sixdof::sweeps::GridAxis& axis : sixdof::sweeps::kGridAxes)
      sub->add_option(axis.batch_option, b.grid[static_cast<std::size_t>(axis.id)],
                      std::string("grid: ") + axis.words + " (" + axis.accepted() + ")")
          ->delimiter(',')
          ->check(grid_value_validator(axis));
    sub->add_option("--data", opt.data_dir, "NESC data directory");
    sub->add_option("--cases", opt.cases_dir, "scenario catalog directory");
    sub->add_flag("-q,--quiet", opt.quiet, "no progress display");
    return sub;
  };
  auto* sweep = add_batch("sweep", "run a grid of implementation choices into one store\n"
                                   "  examples: sixdof sweep sweeps/examples/atmos-09-integrators.toml -o sweep.h5\n"
                                   "            sixdof sweep --case atmos-09 --integrators rk4,euler --steps 0.01,0.001 -o s.h5",
                          sweep_opt);
  auto* mc = add_batch("mc", "run a Monte-Carlo spec into one store, with statistics\n"
                             "  example: sixdof mc sweeps/examples/atmos-09-mc.toml -o mc.h5",
                       mc_opt);
  long mc_sample = -1;
  mc->add_option("--sample", mc_sample, "re-run only sample K (same numbers as in the full run)");
  std::string export_store, export_out;
  std::size_t export_variant = 0;
  auto* exp = app.add_subcommand("export", "write one variant of a store as a NESC-format CSV\n"
                                           "  example: sixdof export mc.h5 --variant 17 -o sample17.csv");
  exp->add_option("store", export_store, "batch store")->required();
  exp->add_option("--variant", export_variant, "variant index (see the .summary.csv)")->required();
  exp->add_option("-o,--out", export_out, "CSV file")->required();

  bool bench_json = false, bench_mc10k = false;
  auto* bench = app.add_subcommand("bench", "measure steps per second of the standard workloads (docs/performance.md)\n"
                                            "  example: sixdof bench --json");
  bench->add_flag("--json", bench_json, "print JSON");
  bench->add_flag("--mc10k", bench_mc10k, "also the 10,000-sample Monte-Carlo of case 9 (about a minute)");
  bool bench_store = false;
  bench->add_flag("--store", bench_store,
                  "only the store benchmark: the case 9 Monte-Carlo at 1,000 and 10,000 samples, lane steps alone "
                  "against end to end by phase, peak memory, bytes on disk");
  add_common(bench, false);

  std::vector<std::string> explain_ids;
  bool explain_all = false;
  std::string explain_out;
  auto* explain = app.add_subcommand("explain", "attribute each SIM's deviation from sixdof to implementation choices\n"
                                                "  (atmosphere tables and constants, gravity direction, constants, lag, integrator, trim,\n"
                                                "  control-law timing):\n"
                                                "  OUT/explain.csv and OUT/explain.h5 (docs/explain.md)\n"
                                                "  examples: sixdof explain atmos-09 atmos-11 -o out\n"
                                                "            sixdof explain --all -o out");
  explain->add_option("cases", explain_ids, "case ids");
  explain->add_flag("--all", explain_all, "every case (those without two tools' data are listed as skipped)");
  explain->add_option("-o,--out", explain_out, "output directory")->required();
  add_common(explain, false);
  SensitivityCommandOptions sens_opt;
  auto* sens = app.add_subcommand("sensitivity", "share of variance of each output due to each dispersed input of a Monte-Carlo store\n"
                                                 "  example: sixdof sensitivity mc.h5 --times 10,20,30");
  sens->add_option("store", sens_opt.store, "finished Monte-Carlo store (sixdof mc)")->required();
  sens->add_option("--times", sens_opt.times, "record times [s] (default: 1/4, 1/2, 3/4 and the end)")->delimiter(',');
  sens->add_option("--signals", sens_opt.signals, "signals (default: all)")->delimiter(',');
  sens->add_option("-o,--out", sens_opt.out, "CSV (default: <store>.sensitivity.csv)");
  sens->add_option("--resamples", sens_opt.resamples, "bootstrap resamples for the intervals")->capture_default_str();
  sens->add_flag("-q,--quiet", sens_opt.quiet, "no table");
  ReportCommandOptions report_opt;
  auto* report = app.add_subcommand("report", "self-contained HTML report (OUT/index.html) of check outputs, batch stores, explain tables\n"
                                              "  example: sixdof report out/ mc.h5 explain/ -o report/");
  report->add_option("inputs", report_opt.inputs, "check or run -o directories, batch stores (.h5), explain directories or CSVs, checks.csv")->required();
  report->add_option("-o,--out", report_opt.out_dir, "output directory")->required();
  report->add_option("--signals", report_opt.signals, "signals to plot (default: docs/report.md)")->delimiter(',');
  report->add_option("--resamples", report_opt.resamples, "bootstrap resamples for the sensitivity bars")->capture_default_str();
  add_common(report, false);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    return usage_error(app, e, argc, argv);
  }
  try {
    if (*cases) return cmd_cases(opt);
    if (*dml_check) return cmd_daveml_check(dml_file, opt.quiet);
    if (*trim) return cmd_trim(opt, trim_id, trim->count("--trim-definition") > 0);
    if (*run) return cmd_run(opt, run_ids, run_out, run_ic);
    if (*ic) return cmd_ic(opt, ic_opt);
    if (*check) return cmd_check(opt, check_ids, check_all, check_out, require_inside);
    if (*sweep || *mc) {
      BatchCommandOptions& b = *sweep ? sweep_opt : mc_opt;
      if (*mc && mc_sample >= 0) b.sample = mc_sample;
      for (int i = 1; i < argc; ++i) b.option_text += std::string(i > 1 ? " " : "") + argv[i];
      return cmd_batch(opt, b);
    }
    if (*exp) return cmd_export(export_store, export_variant, export_out);
    if (*bench) return bench_store ? cmd_bench_store(opt, bench_json) : cmd_bench(opt, bench_json, bench_mc10k);
    if (*explain) return cmd_explain(opt, explain_ids, explain_all, explain_out);
    if (*sens) return cmd_sensitivity(sens_opt);
    if (*report) return cmd_report(opt, report_opt);
    if (*compare) return cmd_compare(opt, cmp_ids, cmp_all, cmp_results, cmp_out);
  } catch (const std::exception& e) {
    std::cerr << "sixdof: error: " << e.what() << "\n";
    // Without the at-exit handlers: HDF5 1.10 crashes in its own at-exit
    // close of a file whose close failed (disk full, docs/reliability.md).
    // Every store is flushed where it matters and survives SIGKILL by design.
    std::cout.flush();
    std::cerr.flush();
    std::_Exit(2);
  }
  return 0;
}
