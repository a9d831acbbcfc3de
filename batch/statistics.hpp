// The per-record-time statistics of a Monte-Carlo store (stats.csv): mean,
// sample standard deviation and the 1/50/99 percentiles (linear
// interpolation between order statistics, Hyndman & Fan type 7), exact.
#pragma once
#include <array>
#include <vector>

namespace sixdof::batch {

struct SampleStatistics {
  double mean = 0.0, std = 0.0;
  std::array<double, 3> p01_p50_p99{};
};

// x is reordered. Percentiles by selection: one pass bins the values between
// their minimum and maximum, the ranks wanted are found in the bins' counts,
// and only the values of those few bins are selected among (binning is
// monotone in IEEE arithmetic, so the order statistics are exact); with
// NaN or infinities, std::nth_element on the whole.
SampleStatistics sample_statistics(std::vector<double>& x);

}  // namespace sixdof::batch
