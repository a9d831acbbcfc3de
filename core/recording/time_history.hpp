// A recorded set of signals sampled on one time grid: the common currency
// between the recorder (core), the writers (outputs) and the comparison
// (reference). Column names are NESC / S-119 names with their unit suffix
// (e.g. "altitudeMsl_ft"); units are stored separately for HDF5 attributes.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace sixdof {

struct TimeHistory {
  std::vector<std::string> names;   // signal names, one per column
  std::vector<std::string> units;   // unit string per column (e.g. "ft", "deg_s")
  std::vector<double> time_s;       // sample times
  std::vector<std::vector<double>> columns;  // columns[k][i] = signal k at time_s[i]

  std::size_t rows() const { return time_s.size(); }
  // Index of a column by exact name, or -1.
  long find(const std::string& name) const {
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == name) return static_cast<long>(k);
    return -1;
  }
};

}  // namespace sixdof
