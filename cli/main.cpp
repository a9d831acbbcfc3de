// sixdof command line: parses arguments and dispatches to cli/commands.cpp.
#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/commands.hpp"

int main(int argc, char** argv) {
  using namespace sixdof::cli;
  CLI::App app{"sixdof: reproduce the NASA NESC 6-DOF check cases, compare with the published SIMs"};
  app.require_subcommand(1);
  app.set_version_flag("--version", SIXDOF_VERSION);
  CommonOptions opt;
  auto add_common = [&](CLI::App* sub, bool with_run_settings) {
    sub->add_option("--data", opt.data_dir, "NESC data directory (default: $SIXDOF_DATA, then ../shared/nesc)");
    sub->add_option("--cases", opt.cases_dir, "scenario catalog directory (default: $SIXDOF_CASES, then reference/cases)");
    sub->add_flag("-q,--quiet", opt.quiet, "print only errors and the final summary");
    if (!with_run_settings) return;
    sub->add_option("--integrator", opt.integrator, "euler | rk2 | rk4 | dp54")->capture_default_str();
    sub->add_option("--step", opt.step_s, "integration step [s] (initial step for dp54)")->capture_default_str();
    sub->add_option("--atmosphere", opt.atmosphere, "equations | table-<step>m, e.g. table-1000m")->capture_default_str();
    sub->add_option("--gravity-direction", opt.gravity_direction, "full | geocentric")->capture_default_str();
  };

  auto* cases = app.add_subcommand("cases", "list the case ids, whether each runs, and what it verifies\n  example: sixdof cases");
  add_common(cases, false);

  std::vector<std::string> run_ids;
  std::string run_out;
  auto* run = app.add_subcommand("run", "run cases, write OUT/<case-id>.csv (NESC columns) and OUT/<case-id>.h5\n"
                                        "  example: sixdof run atmos-09 atmos-10 -o out");
  run->add_option("cases", run_ids, "case ids (see 'sixdof cases')")->required();
  run->add_option("-o,--out", run_out, "output directory")->required();
  add_common(run, true);

  std::string check_out;
  bool check_all = false, require_inside = false;
  auto* check = app.add_subcommand("check", "run every runnable case, compare with the NESC SIMs, write OUT/ and OUT/summary.csv\n"
                                            "  example: sixdof check --all -o out");
  check->add_flag("--all", check_all, "every runnable case")->required();
  check->add_option("-o,--out", check_out, "output directory")->required();
  check->add_flag("--require-inside", require_inside, "exit 3 if any compared signal is outside the family");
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
                      "compare these NESC-format CSVs (DIR/<case-id>.csv, e.g. another tool's) instead of running sixdof");
  compare->add_option("-o,--out", cmp_out, "write OUT/summary.csv");
  add_common(compare, true);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (*cases) return cmd_cases(opt);
    if (*run) return cmd_run(opt, run_ids, run_out);
    if (*check) return cmd_check(opt, check_out, require_inside);
    if (*compare) return cmd_compare(opt, cmp_ids, cmp_all, cmp_results, cmp_out);
  } catch (const std::exception& e) {
    std::cerr << "sixdof: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
