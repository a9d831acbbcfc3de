// Batches across machines: sweep, mc and check under mpirun (or srun).
// Built only when CMake finds MPI (SIXDOF_HAVE_MPI); docs/batch.md,
// "Running under MPI".
//
// Work sharing: rank 0 is the dispenser. It holds the list of pending
// chunks of the store (batch_store.hpp: a few variants of one case each, the
// unit that is stored) and answers each request of a rank with the next few
// (at most the rank's thread count, and at most 1/(2 x ranks) of what is
// left, so the last pieces are small: dynamic load balancing for variants
// that differ a lot in cost). Within a rank oneTBB threads take the chunks
// one by one and run their variants in lane packs where they can, as a
// single process does; rank 0 computes too.
//
// Output of a batch: rank 0 writes the store itself; rank R > 0 writes its
// shard "<stem>.rank<R>.h5" (batch/shards.hpp), an empty store of the same
// batch whose journal receives the chunks rank R computes. At the end rank 0
// absorbs the shards by copying their journal records (compressed chunks,
// never decompressed) into its journal and assembles the store, so the
// result is one ordinary store (export, --resume, summaries unchanged), bit
// for bit the single-process one. If a rank dies, mpirun stops the job; the
// store and the shards hold every chunk stored before, and --resume (with or
// without mpirun) absorbs the shards and runs the rest.
//
// check / run / compare: the cases are shared out the same way and their
// results sent to rank 0, which writes every output as a single process
// would (43 cases are small).
//
// Results never depend on the rank count: a variant is a pure function of
// (spec, index) and lands in its own row.
#pragma once
#include <filesystem>
#include <optional>
#include <vector>

#include "batch/batch_runner.hpp"
#include "batch/case_runner.hpp"

namespace sixdof::batch::mpi {

// True when an MPI launcher (mpirun / mpiexec / srun) started this process:
// its environment variables are set. A plain run never initialises MPI.
bool launched();

// MPI_Init_thread (serialized: rank 0's dispenser thread and the oneTBB
// threads that request work call MPI, never two at once) and, at the end,
// MPI_Finalize after an idle (sleeping, not spinning) barrier.
class Session {
 public:
  Session();
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0, size_ = 1;
};

// run_batch (batch_runner.hpp) over every rank. Returns the report on rank
// 0, nothing on the others. Any error on any rank is printed and stops the
// whole job (MPI_Abort, exit code 2); what was stored stays stored.
//
// Test hook (the fault test): with SIXDOF_TEST_KILL_RANK1_AFTER=K rank 0
// only dispenses, and rank 1 takes K chunks, stores them, closes its shard
// and dies with SIGKILL.
std::optional<BatchReport> run_batch(const Session& session, const sweeps::VariantSpec& spec,
                                     const reference::Catalog& catalog, const std::filesystem::path& data_dir,
                                     const std::filesystem::path& store_file, const BatchOptions& options);

// run_cases (case_runner.hpp) over every rank: on rank 0 every run, in the
// order given; nothing on the others.
std::optional<std::vector<CaseRun>> run_cases(const Session& session, const std::vector<const Scenario*>& scenarios,
                                              const RunSettings& settings, const std::filesystem::path& data_dir);

}  // namespace sixdof::batch::mpi
