// The shards of a batch store run under MPI (batch/mpi_batch.hpp): rank R > 0
// fills "<dir>/<stem>.rank<R>.h5" next to the store "<dir>/<stem>.h5"; rank 0
// writes the store itself and, at the end, absorbs the shards into it. A
// shard left by a rank that died is absorbed by the next --resume, with or
// without MPI, so its finished variants are never run again.
#pragma once
#include <filesystem>
#include <vector>

namespace sixdof::batch {

class BatchStore;

std::filesystem::path shard_path(const std::filesystem::path& store_file, int rank);
// The shard files present for a store, in rank order.
std::vector<std::filesystem::path> find_shards(const std::filesystem::path& store_file);
// Copies the finished variants of every shard into the (open, unfinished)
// store, then deletes the shards. Returns how many variants it copied.
std::size_t absorb_shards(BatchStore& store, const std::filesystem::path& store_file);
// Deletes stale shards (a new batch into the same file must not absorb them).
void remove_shards(const std::filesystem::path& store_file);

}  // namespace sixdof::batch
