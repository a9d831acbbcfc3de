// One variant of a batch: a case at one grid point, and a Monte-Carlo
// sample's deltas. The spec expands into these (variant_spec.hpp), and the
// store's variant table holds them (batch/batch_store.hpp).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "sweeps/grid_axes.hpp"

namespace sixdof::sweeps {

// One variant of a spec, and the store's row of it (batch_store.hpp).
struct Variant {
  std::size_t index = 0;
  std::string case_id;
  GridPoint grid;
  long sample = -1;              // -1: not a Monte-Carlo sample
  std::vector<double> deltas;    // one per spec dispersion (0 when sample < 0)
  std::vector<double> nominals;  // the store's: the value each delta is added to (NaN: none)
};

}  // namespace sixdof::sweeps
