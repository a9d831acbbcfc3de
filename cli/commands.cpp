#include "cli/commands.hpp"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <tbb/parallel_for.h>

#include "batch/case_runner.hpp"
#include "batch/case_runs_store.hpp"
#ifdef SIXDOF_HAVE_MPI
#include "batch/mpi_batch.hpp"
#endif
#include "core/math/units.hpp"
#include "core/scenario/aircraft_flight.hpp"
#include "core/vehicle/daveml/model.hpp"
#include "core/scenario/initial_report.hpp"
#include "io/atomic_file.hpp"
#include "outputs/hdf5_store.hpp"
#include "outputs/initial_conditions_writer.hpp"
#include "outputs/nesc_csv_writer.hpp"
#include "reference/catalog.hpp"
#include "reference/comparison.hpp"
#include "reference/data_dir.hpp"
#include "reference/initial_state_reader.hpp"
#include "reference/nesc_csv.hpp"
#include "reference/orbital_checks.hpp"
#include "reference/tool_results.hpp"
#include "sweeps/variant_options.hpp"

namespace sixdof::cli {
namespace fs = std::filesystem;
RunSettings run_settings(const CommonOptions& opt) { return sweeps::run_settings(opt.grid, opt.stop_outside_tables); }

void refuse_unhonoured_options(const CommonOptions& opt, const std::vector<const Scenario*>& scenarios, bool all_cases) {
  for (const sweeps::GridAxis& axis : sweeps::kGridAxes) {
    if (!axis.run_option) continue;
    std::vector<std::string> unused_by;
    for (const Scenario* s : scenarios) {
      const std::string why = sweeps::unhonoured(*s, axis, opt.grid[axis.id]);
      if (why.empty()) continue;
      if (!all_cases) throw std::invalid_argument(std::string(axis.run_option) + " " + opt.grid[axis.id] + ": " + why);
      unused_by.push_back(s->id);
    }
    if (unused_by.size() == scenarios.size() && !scenarios.empty())
      throw std::invalid_argument(std::string(axis.run_option) + " " + opt.grid[axis.id] + ": no case uses it");
    if (!unused_by.empty() && !opt.quiet) {
      std::cerr << "note: " << axis.run_option << " " << opt.grid[axis.id] << " applies only to the cases that use it, not to";
      for (const std::string& id : unused_by) std::cerr << " " << id;
      std::cerr << "\n";
    }
  }
}

namespace {

std::vector<const Scenario*> select(const reference::Catalog& catalog, const std::vector<std::string>& ids) {
  std::vector<const Scenario*> out;
  for (const std::string& id : ids) {
    out.push_back(&catalog.find_runnable(id));
  }
  return out;
}

void make_out_dir(const fs::path& out) {
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) throw std::runtime_error(out.string() + ": cannot create output directory: " + ec.message());
}

// Writes OUT/<id>.csv, OUT/<id>.ic.toml and, for `run` (`case_h5`), OUT/<id>.h5;
// `check` keeps every case in OUT/check.h5 instead (one file, not one per
// case; docs/batch.md says where the .h5's attributes went). A failed run
// still writes what it recorded before failing, with its status, so nothing
// computed is lost. The initial conditions go into a side file (NESC-format
// readers do not accept comment lines) and into the .h5 as an attribute.
void write_outputs(const batch::CaseRun& run, const fs::path& out, const fs::path& data_dir, bool case_h5) {
  const Scenario& s = *run.scenario;
  write_nesc_csv(out / (s.id + ".csv"), run.result.history);
  std::pair<std::string, std::string> ic{"initial_conditions_toml", ""};
  try {
    const InitialStateReport report = initial_state_report(s, run.settings, data_dir);
    ic.second = initial_conditions_text(report, InitialConditionsFormat::Toml);
    write_initial_conditions_toml(out / (s.id + ".ic.toml"), report);
  } catch (const std::exception& e) {
    // A trim that fails or a model file that cannot be read fails the run the
    // same way (its status says so): record why, keep writing its results.
    ic = {"initial_conditions_error", e.what()};
  }
  if (!case_h5) return;
  write_time_history_h5(out / (s.id + ".h5"), run.result.history,
                                 {{"case_id", s.id},
                                  {"title", s.title},
                                  {"sixdof_version", SIXDOF_VERSION},
                                  {"run_settings", sweeps::describe(run.settings)},
                                  {"status", run.result.status},
                                  {"data_dir", data_dir.string()},
                                  {"scenario_file", s.file.string()},
                                  {"scenario_toml", s.source_text},
                                  ic});
}

std::vector<std::pair<std::string, TimeHistory>> load_sims(const fs::path& data_dir, const Scenario& s) {
  if (!s.nesc_folder) return {};
  return reference::load_reference_sims(data_dir, *s.nesc_folder);
}

struct Tally {
  int inside = 0, outside = 0, no_family = 0, no_reference = 0;
};

Tally tally(const std::vector<reference::CaseComparison>& cmp) {
  Tally t;
  for (const auto& c : cmp) {
    if (!c.has_reference) ++t.no_reference;
    for (const auto& sig : c.signals) {
      using V = reference::SignalComparison::Verdict;
      if (sig.verdict == V::Inside) ++t.inside;
      else if (sig.verdict == V::Outside) ++t.outside;
      else ++t.no_family;
    }
  }
  return t;
}

// Writes `file` through a temporary and a rename (io/atomic_file.hpp), so
// that a full disk or a kill never leaves a half-written summary.
template <class Write>
void write_atomically(const fs::path& file, Write write) {
  std::ostringstream o;
  write(o);
  io::write_file_atomically(file, o.str(), "summary");
}

void write_summary(const fs::path& file, const std::vector<reference::CaseComparison>& cmp) {
  write_atomically(file, [&](std::ostream& o) { reference::write_summary_csv(o, cmp); });
}

// The independent checks of every orbital case run (reference/orbital_checks.hpp),
// in parallel: each re-runs its case once or more.
std::vector<reference::CaseChecks> check_orbital_runs(const std::vector<batch::CaseRun>& runs,
                                                      const RunSettings& settings, const fs::path& data_dir) {
  std::vector<const batch::CaseRun*> orbital;
  for (const batch::CaseRun& run : runs)
    if (std::holds_alternative<Orbital>(run.scenario->kind)) orbital.push_back(&run);
  std::vector<reference::CaseChecks> checks(orbital.size());
  tbb::parallel_for(std::size_t{0}, orbital.size(), [&](std::size_t i) {
    checks[i] = reference::check_orbital_case(*orbital[i]->scenario, orbital[i]->result, settings, data_dir);
  });
  return checks;
}

int run_and_report(const CommonOptions& opt, const std::vector<const Scenario*>& scenarios,
                   const std::optional<fs::path>& out, bool compare, bool require_inside, bool all_cases) {
  const fs::path data_dir = reference::resolve_data_dir(opt.data_dir, SIXDOF_DEFAULT_DATA_DIR);
  const RunSettings settings = run_settings(opt);
  refuse_unhonoured_options(opt, scenarios, all_cases);
  if (out) make_out_dir(*out);
  const auto t0 = std::chrono::steady_clock::now();
  std::optional<std::vector<batch::CaseRun>> shared_runs;
#ifdef SIXDOF_HAVE_MPI
  std::optional<batch::mpi::Session> mpi;  // under mpirun the ranks share the cases; rank 0 writes and reports
  if (batch::mpi::launched()) mpi.emplace();
  if (mpi && mpi->size() > 1) {
    shared_runs = batch::mpi::run_cases(*mpi, scenarios, settings, data_dir);
    if (!shared_runs) return 0;
  }
#endif
  const std::vector<batch::CaseRun> runs =
      shared_runs ? std::move(*shared_runs) : batch::run_cases(scenarios, settings, data_dir);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  int failed = 0;
  // Bad input met after the runs (an unreadable reference file, an output
  // that cannot be written): reported per case, the other cases still
  // written and compared, exit 2 at the end.
  int input_errors = 0;
  auto report_error = [&](const std::exception& e) {
    ++input_errors;
    std::cerr << "sixdof: error: " << e.what() << "\n";
  };
  std::vector<reference::CaseComparison> cmp;
  for (const batch::CaseRun& run : runs) {
    if (!run.result.ok) {
      ++failed;
      std::cerr << "sixdof: case " << run.scenario->id << " failed: " << run.result.status << "\n";
    }
    if (out) {
      try {
        write_outputs(run, *out, data_dir, !compare);
      } catch (const std::exception& e) {
        report_error(e);
      }
    }
    if (!opt.quiet)
      std::cout << run.scenario->id << ": " << run.result.status << " (" << run.result.history.rows() << " records"
                << (out ? ", " + (*out / (run.scenario->id + ".csv")).string() : std::string()) << ")\n";
    if (compare) {
      try {
        cmp.push_back(reference::compare_case(run.scenario->id, run.result.history, load_sims(data_dir, *run.scenario)));
      } catch (const std::exception& e) {
        report_error(e);
      }
    }
  }
  std::cout << runs.size() << " case(s), " << sweeps::describe(settings) << ", " << std::fixed << std::setprecision(2)
              << wall_s << " s wall\n";
  if (!compare) return input_errors ? 2 : failed ? 1 : 0;

  // Orbital cases have no NESC time histories: their verdicts are the
  // independent checks, listed after the family table instead of "no reference".
  const std::vector<reference::CaseChecks> checks = check_orbital_runs(runs, settings, data_dir);
  std::vector<reference::CaseComparison> with_sims;
  for (const reference::CaseComparison& c : cmp)
    if (c.has_reference || std::none_of(checks.begin(), checks.end(), [&](const auto& k) { return k.case_id == c.case_id; }))
      with_sims.push_back(c);
  if (!opt.quiet) {
    reference::print_comparison_table(std::cout, with_sims);
    reference::print_independent_checks(std::cout, checks);
  }
  if (out) {
    try {
      // Every case of the check in one store of the batch layout (export, report, h5py).
      batch::write_case_runs_store(*out / "check.h5", runs,
                                   opt.grid, SIXDOF_VERSION,
                                   SIXDOF_GIT_REVISION, "# sixdof check: " + sweeps::describe(settings) + "\n");
    } catch (const std::exception& e) {
      report_error(e);
    }
    try {
      write_summary(*out / "summary.csv", cmp);
      if (!checks.empty())
        write_atomically(*out / "checks.csv",
                         [&](std::ostream& o) { reference::write_independent_checks_csv(o, checks); });
    } catch (const std::exception& e) {
      report_error(e);
    }
  }
  const Tally t = tally(with_sims);
  std::size_t checks_run = 0, checks_failed = 0, check_errors = 0;
  std::string failed_checks;
  for (const reference::CaseChecks& c : checks) {
    checks_run += c.checks.size();
    checks_failed += c.failed();
    if (!c.error.empty() || c.failed()) failed_checks += " " + c.case_id;
    if (!c.error.empty()) {
      ++check_errors;
      std::cerr << "sixdof: " << c.case_id << ": independent checks incomplete: " << c.error << "\n";
    }
  }
  std::cout << "signals inside the family: " << t.inside << ", outside: " << t.outside
            << ", without a family (single SIM or not recorded): " << t.no_family
            << "; cases without reference data: " << t.no_reference << "\n";
  if (!checks.empty())
    std::cout << "independent checks of " << checks.size() << " orbital case(s): " << checks_run - checks_failed
              << " pass, " << checks_failed << " fail" << (check_errors ? ", " + std::to_string(check_errors) + " incomplete" : "")
              << (failed_checks.empty() ? "" : " (" + failed_checks.substr(1) + ")") << "\n";
  if (input_errors) return 2;
  if (failed) return 1;
  return require_inside && (t.outside > 0 || checks_failed > 0 || check_errors > 0) ? 3 : 0;
}

}  // namespace

std::filesystem::path cases_dir(const CommonOptions& opt) {
  return reference::resolve_cases_dir(opt.cases_dir, SIXDOF_CASES_DIR);
}

reference::Catalog load_catalog(const CommonOptions& opt) { return reference::Catalog::load(cases_dir(opt)); }

int cmd_cases(const CommonOptions& opt) {
  const reference::Catalog catalog = load_catalog(opt);
  for (const Scenario& s : catalog.all()) {
    std::cout << std::left << std::setw(12) << s.id << std::setw(13) << (s.runnable ? "runnable" : "not yet")
              << s.title << "\n";
    if (!opt.quiet) {
      std::cout << std::setw(25) << "" << "verifies: " << s.verifies << "\n";
      if (!s.runnable) std::cout << std::setw(25) << "" << "why not yet: " << s.not_runnable_reason << "\n";
    }
  }
  return 0;
}

int cmd_daveml_check(const std::string& file, bool quiet) {
  const daveml::Model model = daveml::Model::load(file);
  const std::vector<daveml::Model::ShotResult> results = model.run_check_data();
  std::size_t failed = 0;
  for (const auto& r : results) {
    if (!r.pass) ++failed;
    if (quiet && r.pass) continue;
    std::cout << (r.pass ? "pass  " : "FAIL  ") << std::left << std::setw(28) << r.shot << " " << std::setw(34)
              << (r.internal_value ? r.signal + " (internal)" : r.signal) << std::right << std::setprecision(12)
              << " expected " << std::setw(20) << r.expected << " actual " << std::setw(20) << r.actual
              << " |diff| " << std::setprecision(3) << std::abs(r.actual - r.expected) << " tol " << r.tolerance
              << "\n";
  }
  std::cout << file << ": " << model.static_shot_count() << " staticShot(s), " << results.size() << " check(s), "
            << failed << " failed\n";
  return failed ? 1 : 0;
}

int cmd_trim(const CommonOptions& opt, const std::string& id, bool only_selected_definition) {
  using namespace units;
  const reference::Catalog catalog = load_catalog(opt);
  const Scenario& s = catalog.find(id);  // trimming needs the definition, not runnable = true
  if (!trims_at_start(s.kind)) throw std::invalid_argument("case " + id + " has no [trim]: not an aircraft case");
  const fs::path data_dir = reference::resolve_data_dir(opt.data_dir, SIXDOF_DEFAULT_DATA_DIR);
  RunSettings settings = run_settings(opt);
  const AircraftModel model = load_aircraft_model(s, data_dir);
  std::vector<TrimDefinition> defs{TrimDefinition::ZeroInertialRate, TrimDefinition::FollowEarthCurvaturePitch,
                                   TrimDefinition::HoldLocalLevel};
  if (only_selected_definition) defs = {settings.trim_definition};
  std::cout << id << ": wings-level unaccelerated flight, " << sweeps::describe(settings) << "\n";
  for (TrimDefinition d : defs) {
    settings.trim_definition = d;
    const AircraftFlight flight(s, model, settings);
    const AircraftTrim& tr = flight.trim();
    std::cout << std::fixed << "\n  definition " << trim_definition_name(d) << " (" << tr.iterations
              << " Newton iterations)\n"
              << std::setprecision(10) << "    pitch          " << tr.pitch_rad * kRadToDeg << " deg\n"
              << "    alpha          " << tr.alpha_rad * kRadToDeg << " deg\n"
              << "    throttle trim  " << tr.throttle_frac << " (trimmedPilotControl_throttle)\n"
              << "    long stick     " << tr.long_stick_frac << " (trimmedPilotControl_long, + aft)\n"
              << "    elevator       " << tr.elevator_rad * kRadToDeg << " deg (+ TED)\n"
              << "    power lever    " << tr.power_lever_frac * 100.0 << " %\n"
              << std::setprecision(6) << "    TAS " << tr.tas_m_s / kKnotToMPerS << " kt, EAS "
              << tr.eas_m_s / kKnotToMPerS << " kt, Mach " << tr.mach << "\n"
              << std::setprecision(12) << "    w_IB_B         [" << tr.w_IB_B.x() * kRadToDeg << ", "
              << tr.w_IB_B.y() * kRadToDeg << ", " << tr.w_IB_B.z() * kRadToDeg << "] deg/s\n"
              << std::scientific << std::setprecision(3) << "    residual dv_B  [" << tr.residual.dv_B_m_s2.x() << ", "
              << tr.residual.dv_B_m_s2.y() << ", " << tr.residual.dv_B_m_s2.z() << "] m/s^2\n"
              << "    residual dw_B  [" << tr.residual.dw_B_rad_s2.x() << ", " << tr.residual.dw_B_rad_s2.y() << ", "
              << tr.residual.dw_B_rad_s2.z() << "] rad/s^2\n"
              << "    tolerance (u', w', q') [" << tr.tolerance.x() << ", " << tr.tolerance.y() << ", "
              << tr.tolerance.z() << "]; v', p', r' are not trimmed (wings level, no sideslip)\n"
              << std::defaultfloat;
  }
  return 0;
}

int cmd_run(const CommonOptions& opt, const std::vector<std::string>& ids, const std::string& out_dir,
            const std::optional<std::string>& ic_file) {
  const reference::Catalog catalog = load_catalog(opt);
  if (!ic_file) return run_and_report(opt, select(catalog, ids), fs::path(out_dir), false, false, false);
  // Start from the exact state of an initial-conditions file (sixdof ic).
  if (ids.size() != 1) throw std::invalid_argument("--ic applies to one case; " + std::to_string(ids.size()) + " given");
  Scenario s = *select(catalog, ids).front();
  s.given_initial = reference::read_initial_state_file(*ic_file, s);
  return run_and_report(opt, {&s}, fs::path(out_dir), false, false, false);
}

int cmd_check(const CommonOptions& opt, const std::vector<std::string>& ids, bool all, const std::string& out_dir,
              bool require_inside) {
  if (all == !ids.empty()) throw UsageError("check: give case ids or --all (not both)");
  const reference::Catalog catalog = load_catalog(opt);
  return run_and_report(opt, all ? catalog.runnable() : select(catalog, ids), fs::path(out_dir), true, require_inside,
                        all);
}

int cmd_compare(const CommonOptions& opt, std::vector<std::string> ids, bool all,
                const std::optional<std::string>& results_dir, const std::optional<std::string>& out_dir) {
  const reference::Catalog catalog = load_catalog(opt);
  if (all == !ids.empty()) throw UsageError("compare: give case ids or --all (not both)");
  std::vector<const Scenario*> scenarios;
  if (all) {
    scenarios = catalog.runnable();
  } else {
    for (const std::string& id : ids) scenarios.push_back(&catalog.find(id));
  }
  if (!results_dir) {
    return run_and_report(opt, all ? scenarios : select(catalog, ids),
                          out_dir ? std::optional<fs::path>(*out_dir) : std::nullopt, true, false, all);
  }
  // Another tool's NESC-format results as it writes them (reference/tool_results.hpp):
  // found by case naming, converted into the family's units, unusable columns listed.
  const fs::path data_dir = reference::resolve_data_dir(opt.data_dir, SIXDOF_DEFAULT_DATA_DIR);
  const fs::path dir(*results_dir);
  std::vector<std::string> case_ids;
  for (const Scenario* s : scenarios) case_ids.push_back(s->id);
  const std::vector<reference::CaseResultsFiles> found = reference::find_results_files(dir, case_ids);
  std::vector<reference::CaseComparison> cmp;
  std::vector<reference::ToolResults> read;
  int input_errors = 0;  // a malformed or ambiguous results file: reported, the others still compared, exit 2
  auto report_error = [&](const std::exception& e) {
    ++input_errors;
    std::cerr << "sixdof: error: " << e.what() << "\n";
  };
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const Scenario& s = *scenarios[i];
    const reference::CaseResultsFiles& f = found[i];
    if (f.files.empty()) {
      std::cerr << "sixdof: " << dir.string() << ": no results file for case " << s.id << " ("
                << reference::results_file_names(s.id) << "), skipped\n";
      continue;
    }
    try {
      if (f.files.size() > 1) throw std::runtime_error(reference::ambiguity_message(dir, f));
      const auto sims = load_sims(data_dir, s);
      reference::ToolResults r = reference::read_tool_results(s.id, f.files.front(), sims);
      for (const reference::ColumnUse& u : r.unused())
        std::cerr << "sixdof: " << r.file.string() << ": column '" << u.column << "' not used: " << u.reason << "\n";
      if (!opt.quiet) std::cout << s.id << ": " << reference::describe(r) << "\n";
      cmp.push_back(reference::compare_case(s.id, r.history, sims));
      read.push_back(std::move(r));
    } catch (const std::exception& e) {
      report_error(e);
    }
  }
  if (!opt.quiet) reference::print_comparison_table(std::cout, cmp);
  if (out_dir) {
    make_out_dir(*out_dir);
    try {
      write_summary(fs::path(*out_dir) / "summary.csv", cmp);
      std::ostringstream columns;
      reference::write_results_columns_csv(columns, read);
      const std::string text = columns.str();
      io::write_file_atomically(fs::path(*out_dir) / "results_columns.csv", text.data(), text.size(),
                                    "compare --results");
    } catch (const std::exception& e) {
      report_error(e);
    }
  }
  const Tally t = tally(cmp);
  std::cout << "signals inside the family: " << t.inside << ", outside: " << t.outside << "\n";
  return input_errors ? 2 : 0;
}

}  // namespace sixdof::cli
