// Test helpers for batch stores.
#pragma once
#include <cstddef>
#include <filesystem>

#include "batch/batch_store.hpp"

namespace sixdof::test {

// How many variants of the store (finished or not) are stored, ok or failed.
inline std::size_t stored_variants(const std::filesystem::path& store) {
  std::size_t n = 0;
  for (const auto& v : batch::read_variants(store)) n += v.status != batch::VariantStatus::Pending;
  return n;
}

}  // namespace sixdof::test
