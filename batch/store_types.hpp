// Types every part of the batch store shares (batch_store.hpp, chunk_journal.hpp).
#pragma once
#include <cstdint>
#include <stdexcept>

namespace sixdof::batch {

// Every store failure: the message names the file and the problem.
struct StoreError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Stored as an HDF5 enum (pending, ok, failed) of these values.
enum class VariantStatus : std::int8_t { Pending = 0, Ok = 1, Failed = 2 };
const char* to_string(VariantStatus s);

}  // namespace sixdof::batch
