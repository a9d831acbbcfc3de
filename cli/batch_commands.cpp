// sixdof sweep / mc / export: batches of variants into one HDF5 store.
#include <filesystem>
#include <iostream>
#include <sstream>

#include "batch/batch_runner.hpp"
#include "batch/batch_store.hpp"
#ifdef SIXDOF_HAVE_MPI
#include "batch/mpi_batch.hpp"
#endif
#include "cli/commands.hpp"
#include "outputs/nesc_csv_writer.hpp"
#include "reference/catalog.hpp"
#include "reference/data_dir.hpp"

namespace sixdof::cli {
namespace fs = std::filesystem;


int cmd_batch(const CommonOptions& opt, const BatchCommandOptions& b) {
  const reference::Catalog catalog = load_catalog(opt);
  const fs::path data_dir = reference::resolve_data_dir(opt.data_dir, SIXDOF_DEFAULT_DATA_DIR);
  sweeps::VariantSpec spec;
  if (b.spec_file) {
    spec = sweeps::read_variant_spec(*b.spec_file, catalog, data_dir);
  } else {
    // The same choices from the command line; the text stored (and compared
    // on --resume) is the option list itself.
    if (b.cases.empty()) throw std::invalid_argument("give a spec file or --case");
    spec.name = "command-line";
    spec.cases = b.cases;
    if (spec.cases.size() == 1 && spec.cases[0] == "all") {
      spec.cases.clear();
      for (const Scenario* s : catalog.runnable()) spec.cases.push_back(s->id);
    }
    for (const sweeps::GridAxis& axis : sweeps::kGridAxes) {
      const auto& given = b.grid[static_cast<std::size_t>(axis.id)];
      if (given.empty()) continue;
      std::vector<std::string>& values = spec.values(axis.id);
      values.clear();
      for (const std::string& v : given) values.push_back(sweeps::canonical_value(axis, v));
    }
    std::ostringstream text;
    text << "# sixdof " << b.command << " from command-line options\n" << b.option_text << "\n";
    spec.source_text = text.str();
    sweeps::validate(spec, catalog, data_dir);
  }
  batch::require_batch_kind(spec, b.command);
  batch::BatchOptions options;
  options.threads = b.threads;
  options.quiet = opt.quiet;
  options.resume = b.resume;
  options.force = b.force;
  if (b.no_lanes) options.lanes = 1;
  options.sample = b.sample;
  options.sixdof_version = SIXDOF_VERSION;
  options.git_revision = SIXDOF_GIT_REVISION;
  std::optional<batch::BatchReport> report;
#ifdef SIXDOF_HAVE_MPI
  std::optional<batch::mpi::Session> mpi;  // under mpirun the ranks share the batch; rank 0 reports
  if (batch::mpi::launched()) mpi.emplace();
  if (mpi && mpi->size() > 1) {
    report = batch::mpi::run_batch(*mpi, spec, catalog, data_dir, b.out, options);
    if (!report) return 0;
  }
#endif
  if (!report) report = batch::run_batch(spec, catalog, data_dir, b.out, options);
  const batch::BatchReport& r = *report;
  std::cout << r.variants << " variants (" << r.ran << " run now), " << r.ok << " ok, " << r.failed << " failed, "
            << r.wall_s << " s wall";
  if (r.ran) std::cout << " (variants " << r.variants_s << " s, statistics and summaries " << r.summaries_s
                       << " s, store assembly " << r.assembly_s << " s)";
  std::cout << ", " << r.in_lane_packs << " in lane packs";
  if (r.ran_by_other_ranks) std::cout << ", " << r.ran_by_other_ranks << " of them on the other MPI ranks";
  std::cout << "\n  store    " << r.store.string() << "\n  summary  " << r.summary_csv.string()
            << "\n";
  if (!r.stats_csv.empty()) std::cout << "  stats    " << r.stats_csv.string() << "\n";
  return r.failed ? 1 : 0;
}

int cmd_export(const std::string& store, std::size_t variant, const std::string& out) {
  const TimeHistory h = batch::read_variant_history(store, variant);
  write_nesc_csv(out, h);
  std::cout << "variant " << variant << " of " << store << ": " << h.rows() << " records -> " << out << "\n";
  return 0;
}

}  // namespace sixdof::cli
