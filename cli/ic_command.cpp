// sixdof ic: a case's initial state in every frame, with its constants.
#include <filesystem>
#include <iostream>

#include "cli/commands.hpp"
#include "core/scenario/initial_report.hpp"
#include "outputs/initial_conditions_writer.hpp"
#include "outputs/nesc_csv_writer.hpp"
#include "reference/catalog.hpp"
#include "reference/data_dir.hpp"
#include "sweeps/variant_spec.hpp"

namespace sixdof::cli {
namespace fs = std::filesystem;

int cmd_ic(const CommonOptions& opt, const IcCommandOptions& ic) {
  const InitialConditionsFormat format = initial_conditions_format_from_name(ic.format);
  const reference::Catalog catalog = load_catalog(opt);
  const fs::path data_dir = reference::resolve_data_dir(opt.data_dir, SIXDOF_DEFAULT_DATA_DIR);
  const Scenario& nominal = catalog.find_runnable(ic.case_id);
  if ((ic.sample || ic.variant) && !ic.spec_file)
    throw std::invalid_argument("--sample and --variant select a variant of a spec: give --spec FILE");

  Scenario scenario = nominal;
  RunSettings settings = run_settings(opt);
  refuse_unhonoured_options(opt, {&nominal}, false);
  if (ic.spec_file) {
    // The variant exactly as a batch of this spec runs it (same draws).
    const sweeps::VariantSpec spec = sweeps::read_variant_spec(*ic.spec_file, catalog, data_dir);
    const sweeps::Variant chosen = sweeps::select_variant(spec, *ic.spec_file, ic.case_id, ic.sample, ic.variant);
    std::tie(scenario, settings) = sweeps::materialize(spec, chosen, catalog.find(chosen.case_id), data_dir);
    // An initial-state file that `run --ic` would not reproduce the sample from is not written.
    const std::vector<std::string> beyond = sweeps::beyond_initial_state(spec, chosen);
    if (!beyond.empty()) {
      std::string names;
      for (const std::string& n : beyond) names += (names.empty() ? "" : ", ") + n;
      const std::string why = *ic.spec_file + ": variant " + std::to_string(chosen.index) + " also changes " + names +
                              ", which an initial-state file does not carry; replay it with 'sixdof mc " +
                              *ic.spec_file + " --sample " + std::to_string(chosen.sample) + "'";
      if (ic.out_file) throw std::invalid_argument(why + " (no file written)");
      std::cerr << "sixdof: note: " << why << "\n";
    }
  }
  const InitialStateReport report = initial_state_report(scenario, settings, data_dir);
  const std::string text = initial_conditions_text(report, format);
  if (!ic.out_file) {
    std::cout << text;
    return 0;
  }
  io::write_file_atomically(*ic.out_file, text.data(), text.size(), "sixdof ic");
  if (!opt.quiet) std::cerr << ic.case_id << ": initial conditions -> " << *ic.out_file << "\n";
  return 0;
}

}  // namespace sixdof::cli
