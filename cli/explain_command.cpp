// sixdof explain: attribution of every SIM's deviation from sixdof's baseline
// to implementation choices (sweeps/explain.hpp, docs/explain.md). Writes
// OUT/explain.csv after every case (so an interrupted --all keeps what it
// did) and OUT/explain.h5 at the end.
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cli/commands.hpp"
#include "io/atomic_file.hpp"
#include "outputs/hdf5_store.hpp"
#include "reference/catalog.hpp"
#include "reference/data_dir.hpp"
#include "reference/nesc_csv.hpp"
#include "sweeps/explain.hpp"

namespace sixdof::cli {
namespace fs = std::filesystem;
namespace {

void write_csv(const fs::path& file, const std::vector<sweeps::CaseExplanation>& cases) {
  std::ostringstream o;
  sweeps::write_explain_csv(o, cases);
  io::write_file_atomically(file, o.str(), "explain");
}

H5Column text(const std::string& name, std::vector<std::string> v) {
  H5Column c;
  c.name = name;
  c.is_text = true;
  c.text = std::move(v);
  return c;
}

H5Column numbers(const std::string& name, std::vector<double> v, const std::string& units = "") {
  H5Column c;
  c.name = name;
  c.numbers = std::move(v);
  c.units = units;
  return c;
}

// /table: one row per (case, SIM, signal) as in the CSV plus the columns
// the CSV leaves out; /cases: one row per case; /series/<case>/<sim>/<signal>:
// time_s, deviation (SIM - baseline) and explained (the chosen combination's
// change), for plots. Layout in docs/explain.md.
void write_h5(const fs::path& file, const std::vector<sweeps::CaseExplanation>& cases) {
  std::vector<std::string> c_case, c_sim, c_signal, c_unit, c_words, c_keys;
  std::vector<double> c_fraction, c_residual, c_rms, c_floor, c_significant, c_named;
  std::vector<std::string> k_case, k_note, k_baseline, k_choices;
  std::vector<double> k_explained, k_runs, k_wall;
  std::vector<H5Group> groups;
  for (const auto& c : cases) {
    k_case.push_back(c.case_id);
    k_note.push_back(c.note);
    k_baseline.push_back(c.baseline);
    std::string all;
    for (const auto& w : c.choice_words) all += (all.empty() ? "" : "\n") + w;
    k_choices.push_back(all);
    k_explained.push_back(c.explained ? 1.0 : 0.0);
    k_runs.push_back(static_cast<double>(c.runs));
    k_wall.push_back(c.wall_s);
    for (const auto& s : c.sims) {
      c_case.push_back(c.case_id);
      c_sim.push_back(s.sim);
      c_signal.push_back("all");
      c_unit.push_back("");
      c_words.push_back(s.summary);
      c_keys.push_back("");
      c_fraction.push_back(s.fraction_explained);
      c_residual.push_back(s.residual);
      c_rms.push_back(std::numeric_limits<double>::quiet_NaN());
      c_floor.push_back(std::numeric_limits<double>::quiet_NaN());
      c_significant.push_back(static_cast<double>(s.significant_signals));
      c_named.push_back(std::numeric_limits<double>::quiet_NaN());
      for (const auto& e : s.signals) {
        c_case.push_back(c.case_id);
        c_sim.push_back(s.sim);
        c_signal.push_back(e.signal);
        c_unit.push_back(e.unit);
        c_words.push_back(e.explanation);
        std::string keys;
        for (std::size_t k : e.choice) keys += (keys.empty() ? "" : " ") + std::to_string(k);
        c_keys.push_back(keys);
        c_fraction.push_back(e.fraction_explained);
        c_residual.push_back(e.residual);
        c_rms.push_back(e.rms_deviation);
        c_floor.push_back(e.noise_floor);
        c_significant.push_back(e.significant ? 1.0 : 0.0);
        c_named.push_back(e.named ? 1.0 : 0.0);
        groups.push_back({"series/" + c.case_id + "/" + s.sim + "/" + e.signal,
                          {numbers("time_s", e.time_s, "s"), numbers("deviation", e.deviation, e.unit),
                           numbers("explained", e.explained, e.unit)}});
      }
    }
  }
  std::vector<H5Group> all;
  all.push_back({"table",
                 {text("case", c_case), text("sim", c_sim), text("signal", c_signal), text("unit", c_unit),
                  text("explanation", c_words), text("choices", c_keys),
                  numbers("fraction_explained", c_fraction), numbers("residual", c_residual),
                  numbers("rms_deviation", c_rms), numbers("noise_floor", c_floor),
                  numbers("significant", c_significant), numbers("named", c_named)}});
  all.push_back({"cases",
                 {text("case", k_case), text("note", k_note), text("baseline", k_baseline), text("candidates", k_choices),
                  numbers("explained", k_explained), numbers("runs", k_runs), numbers("wall", k_wall, "s")}});
  for (auto& g : groups) all.push_back(std::move(g));
  write_groups_h5(file, {{"sixdof_version", SIXDOF_VERSION}, {"format", "sixdof explain 1 (docs/explain.md)"}}, all);
}

}  // namespace

int cmd_explain(const CommonOptions& opt, const std::vector<std::string>& ids, bool all, const std::string& out_dir) {
  if (all == !ids.empty()) throw std::invalid_argument("explain: give case ids or --all (not both)");
  const reference::Catalog catalog = load_catalog(opt);
  const fs::path data_dir = reference::resolve_data_dir(opt.data_dir, SIXDOF_DEFAULT_DATA_DIR);
  std::vector<const Scenario*> scenarios;
  if (all)
    for (const Scenario& s : catalog.all()) scenarios.push_back(&s);
  else
    for (const std::string& id : ids) scenarios.push_back(&catalog.find(id));
  const fs::path out(out_dir);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) throw std::runtime_error(out.string() + ": cannot create output directory");

  const auto t0 = std::chrono::steady_clock::now();
  std::vector<sweeps::CaseExplanation> results;
  int failed = 0;
  for (const Scenario* s : scenarios) {
    sweeps::CaseExplanation e;
    if (s->category == "orbital") {  // the NESC orbital set's data, not the flight kind
      e = sweeps::skipped_case(s->id, "orbital: only one tool's end states (JEOD regression runs), no SIM time histories: no inter-tool difference to explain");
    } else if (!s->runnable) {
      e = sweeps::skipped_case(s->id, "not runnable: " + s->not_runnable_reason);
    } else {
      // Case 17's SIM 04/05 exist only as sampled windows: they are used.
      const auto sims =
          s->nesc_folder ? reference::load_reference_sims(data_dir, *s->nesc_folder, true)
                         : std::vector<std::pair<std::string, TimeHistory>>{};
      if (sims.empty()) {
        e = sweeps::skipped_case(s->id, "no reference data");
      } else {
        try {
          e = sweeps::explain_case(*s, sims, data_dir);
        } catch (const std::exception& ex) {
          ++failed;
          e = sweeps::skipped_case(s->id, std::string("failed: ") + ex.what());
          std::cerr << "sixdof: case " << s->id << ": " << ex.what() << "\n";
        }
        if (!e.explained && e.note.rfind("baseline run failed", 0) == 0) ++failed;
      }
    }
    if (!opt.quiet) {
      std::cout << e.case_id << ": ";
      if (!e.explained)
        std::cout << "skipped (" << e.note << ")\n";
      else {
        std::cout << e.sims.size() << " SIM(s), " << e.runs << " runs, " << std::fixed << std::setprecision(2)
                  << e.wall_s << " s\n";
        std::cout.unsetf(std::ios::floatfield);
        for (const auto& sim : e.sims)
          std::cout << "  SIM " << sim.sim << ": " << sim.summary << " [" << std::setprecision(3)
                    << 100.0 * std::max(0.0, sim.fraction_explained) << " % of the normalised RMS explained]\n";
      }
    }
    results.push_back(std::move(e));
    write_csv(out / "explain.csv", results);
  }
  write_h5(out / "explain.h5", results);
  std::cout << results.size() << " case(s), " << std::fixed << std::setprecision(1)
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s wall; "
              << (out / "explain.csv").string() << ", " << (out / "explain.h5").string() << "\n";
  return failed ? 1 : 0;
}

}  // namespace sixdof::cli
