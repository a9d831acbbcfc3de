// One HDF5 file per batch (docs/batch.md):
//   /                         attributes: format, sixdof_version, git_revision,
//                             spec_name, spec_toml, master_seed, complete
//   /results/variants/        one entry per variant: case, integrator, step_s,
//                             atmosphere, gravity_direction, constants,
//                             recording_lag_frames, sample, row, status,
//                             message; dispersed/<parameter> (the delta)
//   /results/cases/<id>/      time [T], variant [n] (variant index of each row),
//                             signals/<name> [n x T] with a units attribute
//   /run                      attributes that depend on the machine: threads,
//                             wall time, host (never under /results)
// Status: 0 pending, 1 ok, 2 failed (message says why).
//
// Crash safety: while a batch runs, every dataset is allocated at creation
// and uncompressed, so writing results never changes the file's metadata;
// a variant's status is written only after its data has been flushed. A
// batch killed at any moment leaves a file that opens, in which every
// variant marked done is complete. finalize() writes the compressed store
// (shuffle + deflate) as an in-memory image and renames it over the file.
#pragma once
#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/recording/time_history.hpp"

namespace sixdof::batch {

struct StoreError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class VariantStatus : std::int32_t { Pending = 0, Ok = 1, Failed = 2 };
const char* to_string(VariantStatus s);

// What the store needs to know of each variant to lay out the file.
struct VariantRow {
  std::string case_id;
  std::string integrator;
  double step_s = 0.0;
  std::string atmosphere;
  std::string gravity_direction;
  std::string constants;
  std::int32_t recording_lag_frames = 0;
  std::int64_t sample = -1;
  std::vector<double> deltas;  // one per dispersion parameter
};

struct CaseLayout {
  std::string case_id;
  std::vector<std::string> signals, units;
  std::vector<double> time_s;
};

struct StoreHeader {
  std::string sixdof_version, git_revision, spec_name, spec_toml;
  std::uint64_t master_seed = 0;
  std::vector<std::string> dispersion_parameters;
};

class BatchStore {
 public:
  // Creates (truncates) the store with every dataset allocated.
  static BatchStore create(const std::filesystem::path& file, const StoreHeader& header,
                           const std::vector<VariantRow>& variants, const std::vector<CaseLayout>& cases);
  // Opens an unfinished store to complete it; the spec must be the same text.
  static BatchStore open_for_resume(const std::filesystem::path& file, const std::string& spec_toml);
  // True if `file` is a finished (finalized) store.
  static bool is_complete(const std::filesystem::path& file);

  BatchStore(BatchStore&&) noexcept;
  BatchStore& operator=(BatchStore&&) noexcept;
  ~BatchStore();

  std::vector<VariantStatus> statuses() const;
  // Writes the variant's recorded rows (rows missing at the end stay NaN).
  void write_data(std::size_t variant, const TimeHistory& history);
  // Makes everything written so far durable (H5Fflush).
  void flush();
  void write_status(std::size_t variant, VariantStatus status, const std::string& message);
  // Closes the in-progress file and replaces it by the compressed store with
  // the given /run attributes. The store object is unusable afterwards.
  void finalize(const std::vector<std::pair<std::string, std::string>>& run_attributes);

  // Shards (batch/shards.hpp): an empty store of the same batch (same
  // header, variants and case layouts, every variant pending) that another
  // process fills; absorb() copies into this store the variants finished in
  // such a shard and pending here (data, flush, then statuses, flush) and
  // returns how many. A shard of another batch (different spec text or
  // shape) is a StoreError naming it.
  BatchStore create_shard(const std::filesystem::path& shard);
  std::size_t absorb(const std::filesystem::path& shard);

  struct Impl;

 private:
  explicit BatchStore(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Reading a store (finished or not).
struct StoredVariant {
  VariantRow row;
  VariantStatus status = VariantStatus::Pending;
  std::string message;
};
std::vector<StoredVariant> read_variants(const std::filesystem::path& file);
std::vector<std::string> read_dispersion_parameters(const std::filesystem::path& file);
// The recorded history of one variant, as a TimeHistory (NaN rows kept).
TimeHistory read_variant_history(const std::filesystem::path& file, std::size_t variant);
// Every signal of one case: [rows x T] values, for statistics.
struct CaseData {
  CaseLayout layout;
  std::vector<std::int64_t> variant_of_row;
  std::vector<std::vector<double>> values;  // values[signal][row * T + k]
};
CaseData read_case_data(const std::filesystem::path& file, const std::string& case_id);
std::vector<std::string> read_case_ids(const std::filesystem::path& file);
// Byte-for-byte equality of every dataset and attribute under /results.
bool results_equal(const std::filesystem::path& a, const std::filesystem::path& b, std::string* difference = nullptr);

}  // namespace sixdof::batch
