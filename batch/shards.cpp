#include "batch/shards.hpp"

#include <algorithm>
#include <string>

#include "batch/batch_store.hpp"

namespace sixdof::batch {
namespace fs = std::filesystem;
namespace {

// The rank of a shard file name "<stem>.rank<R>.h5", or -1.
long rank_of(const fs::path& store_file, const fs::path& candidate) {
  const std::string prefix = store_file.stem().string() + ".rank", name = candidate.filename().string();
  if (name.size() <= prefix.size() + 3 || name.compare(0, prefix.size(), prefix) != 0 ||
      name.compare(name.size() - 3, 3, ".h5") != 0)
    return -1;
  const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - 3);
  if (digits.empty() || digits.size() > 9 || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return -1;
  return std::stol(digits);
}

}  // namespace

fs::path shard_path(const fs::path& store_file, int rank) {
  return store_file.parent_path() / (store_file.stem().string() + ".rank" + std::to_string(rank) + ".h5");
}

std::vector<fs::path> find_shards(const fs::path& store_file) {
  std::vector<std::pair<long, fs::path>> found;
  const fs::path dir = store_file.parent_path().empty() ? fs::path(".") : store_file.parent_path();
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
    if (const long r = rank_of(store_file, e.path()); r >= 0 && e.is_regular_file()) found.emplace_back(r, e.path());
  std::sort(found.begin(), found.end());
  std::vector<fs::path> out;
  for (auto& [r, p] : found) out.push_back(store_file.parent_path() / p.filename());
  return out;
}

namespace {
// A shard is a store and its journal.
void remove_shard(const fs::path& shard) {
  fs::remove(journal_path(shard));
  fs::remove(shard);
}
}  // namespace

std::size_t absorb_shards(BatchStore& store, const fs::path& store_file) {
  std::size_t n = 0;
  for (const fs::path& shard : find_shards(store_file)) {
    n += store.absorb(shard);
    remove_shard(shard);  // after absorb() has appended its records to the store's journal
  }
  return n;
}

void remove_shards(const fs::path& store_file) {
  for (const fs::path& shard : find_shards(store_file)) remove_shard(shard);
}

}  // namespace sixdof::batch
