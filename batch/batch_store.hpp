// One HDF5 file per batch (docs/batch.md, "The store"):
//   /                         attributes: format, sixdof_version, git_revision,
//                             spec_name, spec_toml, master_seed (uint64),
//                             complete (0 or 1), store_id (uint64); kind
//                             ("check": the cases of one sixdof check, one
//                             variant each; absent for sweeps and MC)
//   /results/variants/        one entry per variant: case, one column per
//                             grid axis (sweeps/grid_axes.hpp: integrator,
//                             step_s, atmosphere, ..., inertia_rate_term),
//                             sample, row, status (enum
//                             pending/ok/failed), message (UTF-8);
//                             dispersed/<parameter> (the delta),
//                             nominal/<parameter> (what it is added to)
//   /results/cases/<id>/      time [T] and variant [n] (dimension scales),
//                             signals/<name> [n x T] with units, chunked by
//                             rows (all T of a few variants per chunk),
//                             shuffle + deflate, NaN where nothing was stored
//   /run                      attributes that depend on the machine: threads,
//                             wall_time_s, host, variants_run_this_time
//
// Writing (the protocol, docs/batch.md "Crash safety"):
//  - create() builds the layout, every variant pending and no signal data,
//    under "<store>.creating" and renames it into place: a half-created
//    store never has the store's name.
//  - While the batch runs the file is not written at all. Finished chunks
//    (rows_per_chunk variants of one case, all record times) are compressed
//    by the threads that computed them (encode_chunk) and appended by one
//    writer to the journal "<store>.journal" (chunk_journal.hpp), which holds
//    each chunk's data, statuses and messages in one checksummed record.
//  - finalize() builds the finished store under "<store>.assembling" with
//    H5Dwrite_chunk of the journal's compressed chunks (copied, never
//    decompressed), fsyncs it, renames it over the store and then removes
//    the journal.
// So a batch killed at any instant leaves a store that opens (the readers
// below read an unfinished store through its journal) and holds every
// variant its journal marks done, with its message; --resume runs the rest.
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "batch/store_types.hpp"
#include "core/recording/time_history.hpp"
#include "sweeps/variant.hpp"

namespace sixdof::batch {

// What the store needs to know of each variant to lay out the file: the
// variant itself (case, grid point, sample, deltas) and the nominal beside
// each delta. Read back, index is the variant's position.
using VariantRow = sweeps::Variant;

struct CaseLayout {
  std::string case_id;
  std::vector<std::string> signals, units;
  std::vector<double> time_s;
  // Stored record t is the history's record t x record_stride (a spec's
  // record_interval_s); signals not listed are not stored.
  std::size_t record_stride = 1;
};

struct StoreHeader {
  std::string sixdof_version, git_revision, spec_name, spec_toml;
  std::uint64_t master_seed = 0;
  std::vector<std::string> dispersion_parameters;
  std::string kind;  // "check" (case_runs_store.hpp); empty for sweeps and MC, and not written
};

// The rows of one case that are compressed and stored together.
struct StoreChunk {
  std::size_t block = 0;               // the case's position in the store
  std::uint64_t index = 0;             // the chunk's index in its case
  std::vector<std::size_t> variants;   // in row order
};

// One finished variant, as the store takes it.
struct VariantOutcome {
  const TimeHistory* history = nullptr;  // null or short: NaN where nothing was recorded
  VariantStatus status = VariantStatus::Failed;
  std::string message;
};

struct RunAttributes {
  int threads = 0;
  double wall_time_s = 0.0;
  std::string host;
  std::uint64_t variants_run_this_time = 0;
};

// Rows (variants) per chunk, all T record times each: at most 8 (one lane
// pack), fewer where 8 rows would exceed 1 MiB per signal chunk.
std::size_t rows_per_chunk(std::size_t record_times, std::size_t rows);

class BatchStore {
 public:
  // Creates the store (every variant pending) and an empty journal,
  // replacing what was there (the caller decides whether it may).
  static BatchStore create(const std::filesystem::path& file, const StoreHeader& header,
                           const std::vector<VariantRow>& variants, const std::vector<CaseLayout>& cases);
  // Opens an unfinished store to complete it; the spec must be the same text.
  static BatchStore open_for_resume(const std::filesystem::path& file, const std::string& spec_toml);
  // True if `file` is a finished (finalized) store.
  static bool is_complete(const std::filesystem::path& file);

  BatchStore(BatchStore&&) noexcept;
  BatchStore& operator=(BatchStore&&) noexcept;
  ~BatchStore();

  const std::filesystem::path& file() const;
  std::vector<VariantStatus> statuses() const;
  // Every chunk of the store, case by case in row order.
  const std::vector<StoreChunk>& chunks() const;
  // The chunks none of whose variants is stored yet (positions in chunks()).
  std::vector<std::size_t> pending_chunks() const;

  // The compressed journal record of chunk `chunk` (one outcome per variant,
  // in its order). Thread-safe and touches no file: the worker threads call it.
  std::vector<unsigned char> encode_chunk(std::size_t chunk, const std::vector<VariantOutcome>& outcomes) const;
  // Appends an encoded chunk to the journal; its variants are then done.
  void commit_chunk(std::size_t chunk, const std::vector<unsigned char>& encoded);
  void store_chunk(std::size_t chunk, const std::vector<VariantOutcome>& outcomes) {
    commit_chunk(chunk, encode_chunk(chunk, outcomes));
  }

  // Builds the finished store from the journal (see above). `progress` is
  // called with (chunks written, chunks) as it goes. `run` is called once
  // the chunks are written and synced, for the /run attributes: a caller
  // that runs finalize() in a thread of its own overlaps the writing with
  // its other work (the statistics) and answers when that is done. The
  // store object is unusable afterwards.
  void finalize(const std::function<RunAttributes()>& run,
                const std::function<void(std::size_t, std::size_t)>& progress = {});
  void finalize(const RunAttributes& run) {
    finalize([&] { return run; });
  }

  // Shards (batch/shards.hpp): an empty store of the same batch (same
  // header, variants and case layouts, every variant pending) that another
  // process fills; absorb() appends to this store's journal the chunks
  // finished in such a shard and pending here (the records copied as they
  // are) and returns how many variants they hold. A shard of another batch
  // (different spec text or shape) is a StoreError naming it.
  BatchStore create_shard(const std::filesystem::path& shard) const;
  std::size_t absorb(const std::filesystem::path& shard);

  struct Impl;

 private:
  explicit BatchStore(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// "<store>.journal"
std::filesystem::path journal_path(const std::filesystem::path& store_file);

// Reading a store (finished or not).
struct StoredVariant {
  VariantRow row;
  VariantStatus status = VariantStatus::Pending;
  std::string message;
};
// One case's layout and which variant each row holds.
struct CaseRows {
  CaseLayout layout;
  std::vector<std::int64_t> variant_of_row;
};

// A store opened for reading, finished or not (an unfinished one is read
// through its journal). Chunks are decoded by the calling thread: one
// reader serves many threads at once (statistics run in parallel over
// signals).
class StoreReader {
 public:
  explicit StoreReader(const std::filesystem::path& file);
  StoreReader(StoreReader&&) noexcept;
  ~StoreReader();
  bool complete() const;
  const std::string& spec_toml() const;
  std::vector<StoredVariant> variants() const;
  std::vector<std::string> dispersion_parameters() const;
  std::vector<std::string> case_ids() const;
  CaseRows case_rows(const std::string& case_id) const;
  // One signal of one case: [rows x T] values, row-major.
  std::vector<double> signal(const std::string& case_id, const std::string& signal) const;
  // Record times [t0, t1) of one signal, time-major: [(t1 - t0) x rows]
  // (what per-time statistics read; memory independent of T).
  std::vector<double> signal_columns(const std::string& case_id, const std::string& signal, std::size_t t0,
                                     std::size_t t1) const;
  // Record time k of each listed signal: [signal][row].
  std::vector<std::vector<double>> column(const std::string& case_id, const std::vector<std::string>& signals,
                                          std::size_t k) const;
  // The recorded history of one variant, up to its last record (NaN rows
  // before it kept). A variant not yet run is a StoreError ("variant K has
  // not run").
  TimeHistory history(std::size_t variant) const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

// One-call forms of the reader.
std::vector<StoredVariant> read_variants(const std::filesystem::path& file);
std::vector<std::string> read_dispersion_parameters(const std::filesystem::path& file);
TimeHistory read_variant_history(const std::filesystem::path& file, std::size_t variant);
std::vector<std::string> read_case_ids(const std::filesystem::path& file);
// Every signal of one case: [rows x T] values.
struct CaseData {
  CaseLayout layout;
  std::vector<std::int64_t> variant_of_row;
  std::vector<std::vector<double>> values;  // values[signal][row * T + k]
};
CaseData read_case_data(const std::filesystem::path& file, const std::string& case_id);
// Equality of every value under /results of two finished stores (numbers bit
// for bit, strings as text; an unfinished store differs from everything).
bool results_equal(const std::filesystem::path& a, const std::filesystem::path& b, std::string* difference = nullptr);

}  // namespace sixdof::batch
