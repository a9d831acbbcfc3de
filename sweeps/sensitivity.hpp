// Variance-based sensitivity of one output to the dispersed inputs of a
// Monte-Carlo sample (docs/report.md, "Sensitivity"). Works from a given
// sample (no special design such as Saltelli's): X[j][i] is input i of
// sample j, y[j] the output of sample j.
//
// Two measures, both with bootstrap percentile confidence intervals:
// - standardised regression coefficients SRC_i = b_i * s(X_i) / s(Y) of the
//   least-squares fit Y = b0 + sum b_i X_i, with its R^2. When the response
//   is near linear (R^2 >= kLinearR2) SRC_i^2 is the share of var(Y) due to
//   X_i and the SRC_i^2 sum to R^2.
// - first-order indices S_i = var(E[Y|X_i]) / var(Y) by the bias-corrected
//   correlation ratio: X_i is cut into B equal-count bins
//   (B = floor(sqrt(n)), at least 2), and
//       S_i = (SSB - (B - 1) * SSW / (n - B)) / SST
//   (SSB, SSW, SST: between-bin, within-bin and total sums of squares of Y),
//   i.e. Kelley's epsilon^2. The correction removes the positive bias
//   (B - 1)/(n - 1) * (1 - S_i) of the plain ratio SSB/SST; it can come out
//   slightly negative for an input without effect. Valid for any response
//   shape; bias from the variation of E[Y|X_i] inside a bin is of order
//   h^2 E[(dE[Y|X_i]/dX_i)^2] / 12 / var(Y) for bin width h.
// Units: the indices are dimensionless; the inputs and output may carry any
// unit (the measures are invariant to affine rescaling of each).
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sixdof::sweeps {

// R^2 from which SRC^2 are read as variance shares (a common rule of thumb,
// e.g. Saltelli et al., Global Sensitivity Analysis: The Primer, 2008).
constexpr double kLinearR2 = 0.7;

struct Interval {
  double estimate, low, high;  // 2.5 and 97.5 % bootstrap percentiles, re-centred on the estimate
};

struct InputSensitivity {
  Interval src;          // standardised regression coefficient (signed)
  Interval first_order;  // S_i (bias-corrected correlation ratio)
};

struct SensitivityResult {
  std::size_t samples = 0;
  double mean_y = 0.0, var_y = 0.0;  // sample mean and variance (n - 1) of Y
  Interval r2{};                     // of the linear fit
  std::vector<InputSensitivity> inputs;  // one per input column; NaN for a constant input
  bool linear() const { return r2.estimate >= kLinearR2; }
};

struct SensitivityOptions {
  std::size_t bootstrap_resamples = 200;
  std::uint64_t seed = 20150918;  // bootstrap resampling (Philox): same input, same intervals
};

// X: n rows of p inputs; y: n outputs. Requires n >= 3 and every row of X
// with p values; throws std::invalid_argument otherwise. A Y without
// variance gives var_y = 0 and NaN measures (nothing to apportion).
SensitivityResult analyse_sensitivity(const std::vector<std::vector<double>>& X, const std::vector<double>& y,
                                      const SensitivityOptions& options = {});

// The measures without intervals (used by the bootstrap; exposed for tests).
// weights[j] = how often sample j is drawn (all 1 for the sample itself).
struct PointEstimates {
  double r2;
  std::vector<double> src, first_order;
};
PointEstimates sensitivity_estimates(const std::vector<std::vector<double>>& X, const std::vector<double>& y,
                                     const std::vector<std::vector<std::size_t>>& bin_of_sample,
                                     std::size_t bins, const std::vector<double>& weights);

// Equal-count bins of one input column (ties stay in one bin): the bin index
// of every sample, values in [0, bins).
std::vector<std::size_t> equal_count_bins(const std::vector<double>& x, std::size_t bins);

}  // namespace sixdof::sweeps
