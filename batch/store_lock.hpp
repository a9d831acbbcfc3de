// One writer per store: "<store>.lock" held with flock(2) for as long as a
// batch writes the store (its journal, summaries and shards included). A
// second writer, with or without --resume, is refused before it touches
// anything, with the process that holds the store. The kernel drops the
// lock when its holder dies, so a killed batch never leaves a stale lock.
#pragma once
#include <filesystem>

namespace sixdof::batch {

class StoreLock {
 public:
  // Throws StoreError "<store>: in use by another sixdof process (pid N)".
  explicit StoreLock(const std::filesystem::path& store_file);
  StoreLock(const StoreLock&) = delete;
  StoreLock& operator=(const StoreLock&) = delete;
  ~StoreLock();

 private:
  std::filesystem::path file_;
  int fd_ = -1;
};

}  // namespace sixdof::batch
