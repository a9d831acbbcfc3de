// Runs a variant spec as one batch into one store (batch_store.hpp):
// oneTBB over variants (one workspace per task, results independent of the
// thread count and order), one writer thread fed by a bounded queue, a
// progress display, --resume, and the CSV summaries at the end.
#pragma once
#include <filesystem>
#include <optional>
#include <string>

#include "core/lanes/atmospheric_pack.hpp"
#include "sweeps/variant_spec.hpp"

namespace sixdof::reference {
class Catalog;
}

namespace sixdof::batch {

struct BatchOptions {
  int threads = 0;              // 0: all cores
  bool quiet = false;
  bool resume = false;          // complete an interrupted store instead of starting over
  std::optional<long> sample;   // run only this Monte-Carlo sample (all grid points)
  // Lane-pack width for eligible variants (batch/lane_packs.hpp); 1: every
  // variant alone on the scalar path (--no-lanes). The store is the same.
  int lanes = lanes::kDefaultLanes;
  std::string sixdof_version = "?";
  std::string git_revision = "?";
};

struct BatchReport {
  std::size_t variants = 0, ran = 0, ok = 0, failed = 0;
  std::size_t in_lane_packs = 0;  // of those run, how many ran in lane packs
  double wall_s = 0.0;
  std::filesystem::path store, summary_csv, stats_csv;
};

BatchReport run_batch(const sweeps::VariantSpec& spec, const reference::Catalog& catalog,
                      const std::filesystem::path& data_dir, const std::filesystem::path& store_file,
                      const BatchOptions& options);

// The CSV summaries of a finished store: per variant the final state and the
// deviation from the NESC family (when the case has reference data); for
// Monte-Carlo stores, per grid point, signal and record time the mean,
// standard deviation and 1/50/99 percentiles over the successful samples.
void write_variant_summary(const std::filesystem::path& store, const std::filesystem::path& data_dir,
                           const reference::Catalog& catalog, const std::filesystem::path& csv);
void write_monte_carlo_statistics(const std::filesystem::path& store, const std::filesystem::path& csv);

}  // namespace sixdof::batch
