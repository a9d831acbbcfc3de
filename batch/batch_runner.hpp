// Runs a variant spec as one batch into one store (batch_store.hpp): oneTBB
// over the store's chunks (a few variants of one case each, run in lane
// packs where they can and compressed by the thread that ran them; results
// independent of the thread count and order), one writer thread appending
// them to the journal through a bounded queue (memory bounded by the queue,
// not by the sample count), a progress display of every phase, --resume,
// and the CSV summaries at the end.
#pragma once
#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "core/lanes/atmospheric_pack.hpp"
#include "sweeps/variant_spec.hpp"

namespace sixdof::reference {
class Catalog;
}

namespace sixdof::batch {

class BatchStore;
class StoreReader;
class Progress;

// Shares a batch among processes (batch/mpi_batch.hpp: MPI ranks). Without
// one, this process runs every pending variant.
class BatchPartition {
 public:
  virtual ~BatchPartition() = default;
  // Calls run_chunk(position) in parallel (oneTBB) for this process's share
  // of the batch; `pending` is the store's pending chunks (BatchStore::chunks()).
  virtual void run(BatchStore& store, const std::vector<std::size_t>& pending,
                   const std::function<void(std::size_t)>& run_chunk) = 0;
  // After this process's results are stored. The coordinator gathers the
  // others' results into its store, updates the counts and returns true (it
  // finalizes); the others close their store and return false.
  virtual bool finish(std::optional<BatchStore>& store, std::size_t& done, std::size_t& failed) = 0;
};

struct BatchOptions {
  int threads = 0;              // 0: all cores
  bool quiet = false;
  bool resume = false;          // complete an interrupted store instead of starting over
  bool force = false;           // replace an existing store of another spec (or an unfinished one)
  std::optional<long> sample;   // run only this Monte-Carlo sample (all grid points)
  // Lane-pack width for eligible variants (batch/lane_packs.hpp); 1: every
  // variant alone on the scalar path (--no-lanes), which agrees with the
  // lane store to the lane contract (1e-12), not bit for bit.
  int lanes = lanes::default_lanes();
  std::string sixdof_version = "?";
  std::string git_revision = "?";
  BatchPartition* partition = nullptr;  // under MPI (batch/mpi_batch.hpp)
  // Set (by another thread) to stop: no further chunk starts, the running
  // ones are stored, and run_batch throws BatchCancelled. The store is then
  // what a kill leaves (resumable), only without waiting for a kill. The CLI
  // needs none (Ctrl-C kills it, the journal survives); the Python module
  // sets it on KeyboardInterrupt, which must not kill the interpreter.
  const std::atomic<bool>* cancel = nullptr;
};

// run_batch stopped through BatchOptions::cancel; what() names the store and
// how many variants it holds.
struct BatchCancelled : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// `sweep` runs a spec without [monte_carlo], `mc` one with samples > 0:
// std::invalid_argument naming the command otherwise.
void require_batch_kind(const sweeps::VariantSpec& spec, const std::string& command);

struct BatchReport {
  std::size_t variants = 0, ran = 0, ok = 0, failed = 0;
  std::size_t in_lane_packs = 0;  // of those run, how many ran in lane packs
  std::size_t ran_by_other_ranks = 0;  // of `ran`, under MPI (batch/mpi_batch.hpp)
  double wall_s = 0.0;  // the whole run, every phase
  // The phases: running and storing the variants (journal), statistics and
  // summaries, assembling the finished store.
  double variants_s = 0.0, summaries_s = 0.0, assembly_s = 0.0;
  std::filesystem::path store, summary_csv, stats_csv;
};

BatchReport run_batch(const sweeps::VariantSpec& spec, const reference::Catalog& catalog,
                      const std::filesystem::path& data_dir, const std::filesystem::path& store_file,
                      const BatchOptions& options);

// The CSV summaries of a finished store: per variant the final state and the
// deviation from the NESC family (when the case has reference data); for
// Monte-Carlo stores, per grid point, signal and record time the mean,
// standard deviation and 1/50/99 percentiles over the successful samples.
// The text of each, from a store finished or not, in parallel over signals;
// `progress` (may be null) shows the phase.
std::string variant_summary_csv(const StoreReader& store, const std::filesystem::path& data_dir,
                                const reference::Catalog& catalog, Progress* progress);
std::string monte_carlo_statistics_csv(const StoreReader& store, Progress* progress);
void write_variant_summary(const std::filesystem::path& store, const std::filesystem::path& data_dir,
                           const reference::Catalog& catalog, const std::filesystem::path& csv);
void write_monte_carlo_statistics(const std::filesystem::path& store, const std::filesystem::path& csv);

}  // namespace sixdof::batch
