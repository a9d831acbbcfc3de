// Sensitivity of a finished Monte-Carlo store (`sixdof sensitivity`, the
// report's bars; docs/report.md): per case, grid point, signal and record
// time, the share of the signal's variance due to each dispersed input,
// from the deltas the store records for every sample. The estimators are
// sweeps/sensitivity.hpp; this file reads the store and writes the table.
#pragma once
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "batch/batch_store.hpp"
#include "sweeps/sensitivity.hpp"

namespace sixdof::sweeps {

// The grid point of a variant as one readable key (the axes off their
// defaults): samples with the same key are one Monte-Carlo population.
std::string grid_label(const batch::VariantRow& r);

struct StoreSensitivityRow {
  std::string case_id, grid, signal, unit;
  double time_s = 0.0;
  SensitivityResult result;
  // The spread exceeds the resolution floor of docs/comparison.md (1e-9 of
  // the magnitude + 1e-12): below it the "variance" is rounding noise (e.g.
  // a northward velocity of 1e-14 ft/s) and is not apportioned.
  bool resolved = false;
  bool apportioned() const { return resolved && result.var_y > 0; }
};

struct StoreSensitivity {
  std::vector<std::string> parameters;  // the dispersed inputs, in the store's order
  std::vector<StoreSensitivityRow> rows;
};

// `times` empty: 1/4, 1/2, 3/4 and all of each record (end_only: the last
// record only); `signals` empty: every signal. Throws std::invalid_argument
// for a missing file, a store without dispersed inputs, a time outside a
// record or an unknown signal.
StoreSensitivity store_sensitivity(const std::filesystem::path& store, const std::vector<double>& times,
                                   const std::vector<std::string>& signals, std::size_t resamples,
                                   bool end_only = false);

// STORE.sensitivity.csv (docs/report.md): one row per (case, grid, signal,
// time, dispersed input), round-trip numbers.
void write_sensitivity_csv(const std::filesystem::path& file, const StoreSensitivity& s);

// SRC_i^2 and its interval from SRC_i's (the square of an interval that
// straddles 0 starts at 0).
struct Share {
  double value, low, high;
};
Share squared_src(const InputSensitivity& in);

}  // namespace sixdof::sweeps
