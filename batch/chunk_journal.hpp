// The journal of a running batch, "<store>.journal": the only place a
// result lives until the batch ends (batch_store.hpp). Append-only; one
// record per stored chunk holds the chunk's variants (index, status,
// message) and the compressed chunk of every signal (chunk_codec.hpp), with
// CRC-32s over the header and the payload. A record counts only when it is
// whole and both checksums match, so a kill (or power loss) at any instant
// leaves a journal whose whole records are exactly the chunks stored before:
// the status, message and data of a variant are written together or not at
// all. Records are independent of each other, so none needs an fsync for
// the others to stay valid. Native little-endian: a journal is a temporary
// of the machine that writes it.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "batch/store_types.hpp"

namespace sixdof::batch {

struct JournalVariant {
  std::uint64_t index = 0;
  VariantStatus status = VariantStatus::Pending;
  std::string message;
};

struct ChunkRecord {
  std::uint32_t block = 0;  // the case's position in the store
  std::uint64_t chunk = 0;  // the chunk's index in that case
  std::vector<JournalVariant> variants;                      // in row order
  std::vector<std::vector<unsigned char>> signal_chunks;     // compressed, the store's signal order
};

// The record's bytes, checksums included (safe to call from any thread).
std::vector<unsigned char> encode_record(const ChunkRecord& record);

// Where a whole record is, what it holds, and where each signal's
// compressed chunk lies in the file (so one signal is read alone).
struct RecordRef {
  std::uint32_t block = 0;
  std::uint64_t chunk = 0;
  std::uint64_t offset = 0, size = 0;
  std::vector<JournalVariant> variants;
  std::vector<std::uint64_t> signal_offset, signal_size;
};

class Journal {
 public:
  // A new, empty journal of the store with this identity (truncates).
  static Journal create(const std::filesystem::path& file, std::uint64_t store_id);
  // Every whole record; for appending, a torn tail is cut off first. A
  // journal of another store (identity) is a StoreError naming it.
  static Journal open(const std::filesystem::path& file, std::uint64_t store_id, bool for_append);

  Journal(Journal&&) noexcept;
  Journal& operator=(Journal&&) noexcept;
  ~Journal();

  const std::filesystem::path& file() const { return file_; }
  const std::vector<RecordRef>& records() const { return records_; }
  ChunkRecord read(const RecordRef& ref) const;
  std::vector<unsigned char> read_raw(const RecordRef& ref) const;
  // Signal k's compressed chunk (checked when the journal was opened).
  std::vector<unsigned char> read_signal(const RecordRef& ref, std::size_t k) const;
  // Appends one encoded record (write(2) until whole); a failure (disk
  // full) is a StoreError with the OS reason, and the record does not count.
  void append(const std::vector<unsigned char>& encoded);
  // fdatasync: the records so far survive a power loss too.
  void sync();

 private:
  Journal(std::filesystem::path file, int fd) : file_(std::move(file)), fd_(fd) {}
  std::filesystem::path file_;
  int fd_ = -1;
  std::uint64_t end_ = 0;
  std::vector<RecordRef> records_;
};

}  // namespace sixdof::batch
