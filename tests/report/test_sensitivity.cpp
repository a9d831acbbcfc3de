// Sensitivity measures against closed forms: a linear model (SRC^2 and S_i
// equal a_i^2 var_i / var Y) and the Ishigami function (closed-form
// first-order indices, strongly non-linear).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "sweeps/philox.hpp"
#include "sweeps/sensitivity.hpp"

namespace {

using sixdof::sweeps::analyse_sensitivity;
using sixdof::sweeps::Interval;
using sixdof::sweeps::SensitivityResult;

// Bootstrap standard error read back from a 95 % percentile interval.
double standard_error(const Interval& iv) { return (iv.high - iv.low) / (2.0 * 1.959964); }

// Statistical bound: 4 standard errors (a 4-sigma miss has probability
// 6e-5 for a normal estimator; the seeds are fixed, so the test is
// deterministic, but the bound is what the estimator promises).
void expect_near_truth(const Interval& iv, double truth, double extra_bias, const char* what) {
  ASSERT_TRUE(std::isfinite(iv.estimate)) << what;
  EXPECT_LE(iv.low, iv.estimate) << what;
  EXPECT_GE(iv.high, iv.estimate) << what;
  EXPECT_NEAR(iv.estimate, truth, 4.0 * standard_error(iv) + extra_bias) << what;
  // The interval must be informative, not merely wide: well under the 0..1 range.
  EXPECT_LT(iv.high - iv.low, 0.1) << what;
}

double sample_sd(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v) ss += (x - m) * (x - m);
  return std::sqrt(ss / static_cast<double>(v.size() - 1));
}

}  // namespace

TEST(Sensitivity, LinearModelMatchesClosedForm) {
  // Y = sum a_i X_i, X_i ~ N(0, sigma_i^2) independent; X4 has no effect.
  const std::vector<double> a{2.0, -1.0, 0.5, 0.0}, sigma{1.0, 2.0, 4.0, 3.0};
  const std::size_t n = 2000;
  std::vector<std::vector<double>> X(n, std::vector<double>(4));
  std::vector<double> y(n, 0.0);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < 4; ++i) {
      X[j][i] = sigma[i] * sixdof::sweeps::standard_normal(7, j, static_cast<std::uint32_t>(i), 0);
      y[j] += a[i] * X[j][i];
    }
  const SensitivityResult r = analyse_sensitivity(X, y);
  ASSERT_EQ(r.inputs.size(), 4u);
  // An exact linear response: the fit is exact up to rounding of sums over
  // n = 2000 terms (relative error ~ n * eps = 4.4e-13); 1e-10 leaves margin.
  EXPECT_NEAR(r.r2.estimate, 1.0, 1e-10);
  EXPECT_TRUE(r.linear());
  double var_y = 0.0;
  for (std::size_t i = 0; i < 4; ++i) var_y += a[i] * a[i] * sigma[i] * sigma[i];
  const double sd_y = sample_sd(y);
  for (std::size_t i = 0; i < 4; ++i) {
    std::vector<double> xi(n);
    for (std::size_t j = 0; j < n; ++j) xi[j] = X[j][i];
    // Sample identity of an exact fit: SRC_i = a_i s(X_i) / s(Y), same rounding bound.
    EXPECT_NEAR(r.inputs[i].src.estimate, a[i] * sample_sd(xi) / sd_y, 1e-10) << i;
    // Population value: the share a_i^2 sigma_i^2 / var Y, within sampling error.
    const double share = a[i] * a[i] * sigma[i] * sigma[i] / var_y;
    const Interval& s = r.inputs[i].src;
    const Interval sq{s.estimate * s.estimate, std::min(s.low * s.low, s.high * s.high),
                      std::max(s.low * s.low, s.high * s.high)};
    if (a[i] != 0.0) expect_near_truth(sq, share, 0.0, "SRC^2");
    // First-order index of a linear model equals the same share, less the
    // variance of a_i X_i left inside the bins: a_i^2 E[var(X_i | bin)] / var Y,
    // measured on this sample's own bins (the wide tail bins dominate it).
    const std::size_t bins = 44;  // floor(sqrt(2000))
    const std::vector<std::size_t> bin = sixdof::sweeps::equal_count_bins(xi, bins);
    std::vector<double> nb(bins, 0.0), sb(bins, 0.0), qb(bins, 0.0);
    for (std::size_t j = 0; j < n; ++j) {
      nb[bin[j]] += 1.0;
      sb[bin[j]] += xi[j];
      qb[bin[j]] += xi[j] * xi[j];
    }
    double within = 0.0;
    for (std::size_t k = 0; k < bins; ++k)
      if (nb[k] > 0) within += qb[k] - sb[k] * sb[k] / nb[k];
    const double bias = a[i] * a[i] * within / static_cast<double>(n) / var_y;
    expect_near_truth(r.inputs[i].first_order, share, bias, "S_i");
  }
}

TEST(Sensitivity, IshigamiFirstOrderIndices) {
  // Y = sin X1 + a sin^2 X2 + b X3^4 sin X1, X_i ~ U(-pi, pi) (Ishigami and
  // Homma 1990). Closed forms: V = a^2/8 + b pi^4/5 + b^2 pi^8/18 + 1/2,
  // V1 = 1/2 (1 + b pi^4/5)^2, V2 = a^2/8, V3 = 0.
  const double a = 7.0, b = 0.1, pi = std::numbers::pi;
  const double V = a * a / 8.0 + b * std::pow(pi, 4) / 5.0 + b * b * std::pow(pi, 8) / 18.0 + 0.5;
  const double S1 = 0.5 * std::pow(1.0 + b * std::pow(pi, 4) / 5.0, 2) / V, S2 = a * a / 8.0 / V;
  const std::size_t n = 10000;
  std::vector<std::vector<double>> X(n, std::vector<double>(3));
  std::vector<double> y(n);
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < 3; ++i)
      X[j][i] = -pi + 2.0 * pi * sixdof::sweeps::uniform_pair(11, j, static_cast<std::uint32_t>(i), 0)[0];
    y[j] = std::sin(X[j][0]) + a * std::pow(std::sin(X[j][1]), 2) + b * std::pow(X[j][2], 4) * std::sin(X[j][0]);
  }
  const SensitivityResult r = analyse_sensitivity(X, y);
  // Discretisation bias, 100 bins of width h = 2 pi / 100: h^2 E[f_i'^2] / 12 / V
  // with f1 = (1 + b pi^4 / 5) sin x (E f1'^2 = 2 V1) and f2 = a sin^2 x
  // (E f2'^2 = a^2 / 2): 1e-4 and 5.8e-4.
  const double h = 2.0 * pi / 100.0;
  expect_near_truth(r.inputs[0].first_order, S1, h * h * 2.0 * 0.5 * std::pow(1.0 + b * std::pow(pi, 4) / 5.0, 2) / 12.0 / V, "S1");
  expect_near_truth(r.inputs[1].first_order, S2, h * h * a * a / 2.0 / 12.0 / V, "S2");
  expect_near_truth(r.inputs[2].first_order, 0.0, 0.0, "S3");
  // The linear model fails here (only sin X1's linear part is captured), so
  // the SRCs must not be read as shares.
  EXPECT_LT(r.r2.estimate, sixdof::sweeps::kLinearR2);
  EXPECT_FALSE(r.linear());
}

TEST(Sensitivity, DeterministicAndRejectsBadInput) {
  std::vector<std::vector<double>> X{{0.0}, {1.0}, {2.0}, {3.0}, {4.0}, {5.0}};
  std::vector<double> y{0.0, 1.0, 4.0, 9.0, 16.0, 25.0};
  const SensitivityResult a = analyse_sensitivity(X, y), b = analyse_sensitivity(X, y);
  EXPECT_EQ(a.inputs[0].first_order.low, b.inputs[0].first_order.low);
  EXPECT_EQ(a.r2.high, b.r2.high);
  // A constant output has nothing to apportion.
  const SensitivityResult c = analyse_sensitivity(X, std::vector<double>(6, 3.0));
  EXPECT_EQ(c.var_y, 0.0);
  EXPECT_TRUE(std::isnan(c.inputs[0].first_order.estimate));
  EXPECT_THROW(analyse_sensitivity({{1.0}, {2.0}}, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(analyse_sensitivity({{1.0}, {2.0, 3.0}, {4.0}}, {1.0, 2.0, 3.0}), std::invalid_argument);
  EXPECT_THROW(analyse_sensitivity({{1.0}, {NAN}, {4.0}}, {1.0, 2.0, 3.0}), std::invalid_argument);
}
