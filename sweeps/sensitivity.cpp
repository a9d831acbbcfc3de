#include "sweeps/sensitivity.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "sweeps/philox.hpp"

namespace sixdof::sweeps {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double percentile_of(std::vector<double> v, double p) {
  // Linear interpolation between order statistics (Hyndman & Fan type 7, as
  // the Monte-Carlo statistics); NaN draws (a degenerate resample) are dropped.
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const double h = (static_cast<double>(v.size()) - 1.0) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace

std::vector<std::size_t> equal_count_bins(const std::vector<double>& x, std::size_t bins) {
  const std::size_t n = x.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  std::vector<std::size_t> bin(n);
  std::size_t first_rank_of_value = 0;
  for (std::size_t r = 0; r < n; ++r) {
    if (r > 0 && x[order[r]] != x[order[r - 1]]) first_rank_of_value = r;
    bin[order[r]] = first_rank_of_value * bins / n;  // ties take the bin of their first rank
  }
  return bin;
}

PointEstimates sensitivity_estimates(const std::vector<std::vector<double>>& X, const std::vector<double>& y,
                                     const std::vector<std::vector<std::size_t>>& bin_of_sample,
                                     std::size_t bins, const std::vector<double>& weights) {
  const std::size_t n = y.size();
  const std::size_t p = bin_of_sample.size();
  PointEstimates out{kNaN, std::vector<double>(p, kNaN), std::vector<double>(p, kNaN)};
  double wsum = 0.0, ysum = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    wsum += weights[j];
    ysum += weights[j] * y[j];
  }
  const double ymean = ysum / wsum;
  double sst = 0.0;
  for (std::size_t j = 0; j < n; ++j) sst += weights[j] * (y[j] - ymean) * (y[j] - ymean);
  if (!(sst > 0.0)) return out;

  // Inputs that vary in this (re)sample take part in the regression.
  std::vector<double> xmean(p, 0.0), xsd(p, 0.0);
  std::vector<std::size_t> used;
  for (std::size_t i = 0; i < p; ++i) {
    for (std::size_t j = 0; j < n; ++j) xmean[i] += weights[j] * X[j][i];
    xmean[i] /= wsum;
    double ss = 0.0;
    for (std::size_t j = 0; j < n; ++j) ss += weights[j] * (X[j][i] - xmean[i]) * (X[j][i] - xmean[i]);
    xsd[i] = std::sqrt(ss / wsum);
    if (xsd[i] > 0.0) used.push_back(i);
  }
  const double ysd = std::sqrt(sst / wsum);
  const auto q = static_cast<Eigen::Index>(used.size());
  if (q > 0 && wsum > static_cast<double>(q) + 1.0) {
    // Normal equations on standardised columns: (Z' W Z) beta = Z' W u, so
    // beta are the SRCs directly. q is small (the dispersed inputs).
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(q, q);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(q);
    Eigen::VectorXd z(q);
    for (std::size_t j = 0; j < n; ++j) {
      if (weights[j] == 0.0) continue;
      for (Eigen::Index a = 0; a < q; ++a) z[a] = (X[j][used[a]] - xmean[used[a]]) / xsd[used[a]];
      const double u = (y[j] - ymean) / ysd;
      A.noalias() += weights[j] * z * z.transpose();
      b.noalias() += weights[j] * u * z;
    }
    const Eigen::VectorXd beta = A.ldlt().solve(b);
    double ssres = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      if (weights[j] == 0.0) continue;
      double fit = 0.0;
      for (Eigen::Index a = 0; a < q; ++a) fit += beta[a] * (X[j][used[a]] - xmean[used[a]]) / xsd[used[a]];
      const double r = (y[j] - ymean) / ysd - fit;
      ssres += weights[j] * r * r;
    }
    out.r2 = 1.0 - ssres / wsum;  // the standardised response has weighted mean square 1
    for (Eigen::Index a = 0; a < q; ++a) out.src[used[a]] = beta[a];
  }

  std::vector<double> nb(bins), sb(bins);
  for (std::size_t i : used) {
    std::fill(nb.begin(), nb.end(), 0.0);
    std::fill(sb.begin(), sb.end(), 0.0);
    for (std::size_t j = 0; j < n; ++j) {
      nb[bin_of_sample[i][j]] += weights[j];
      sb[bin_of_sample[i][j]] += weights[j] * y[j];
    }
    double ssb = 0.0;
    std::size_t occupied = 0;
    for (std::size_t k = 0; k < bins; ++k)
      if (nb[k] > 0.0) {
        ++occupied;
        const double d = sb[k] / nb[k] - ymean;
        ssb += nb[k] * d * d;
      }
    if (occupied < 2 || wsum <= static_cast<double>(occupied)) continue;
    const double ssw = sst - ssb;  // total = between + within
    out.first_order[i] = (ssb - static_cast<double>(occupied - 1) * ssw / (wsum - static_cast<double>(occupied))) / sst;
  }
  return out;
}

SensitivityResult analyse_sensitivity(const std::vector<std::vector<double>>& X, const std::vector<double>& y,
                                      const SensitivityOptions& options) {
  const std::size_t n = y.size();
  if (n < 3) throw std::invalid_argument("sensitivity: needs at least 3 samples, got " + std::to_string(n));
  if (X.size() != n) throw std::invalid_argument("sensitivity: " + std::to_string(X.size()) + " input rows for " +
                                                 std::to_string(n) + " outputs");
  const std::size_t p = X.front().size();
  for (std::size_t j = 0; j < n; ++j) {
    if (X[j].size() != p) throw std::invalid_argument("sensitivity: input row " + std::to_string(j) + " has " +
                                                      std::to_string(X[j].size()) + " values, row 0 has " +
                                                      std::to_string(p));
    for (double v : X[j])
      if (!std::isfinite(v)) throw std::invalid_argument("sensitivity: non-finite input in row " + std::to_string(j));
    if (!std::isfinite(y[j])) throw std::invalid_argument("sensitivity: non-finite output in row " + std::to_string(j));
  }
  const std::size_t bins = std::max<std::size_t>(2, static_cast<std::size_t>(std::floor(std::sqrt(double(n)))));
  std::vector<std::vector<std::size_t>> bin_of_sample(p);
  for (std::size_t i = 0; i < p; ++i) {
    std::vector<double> col(n);
    for (std::size_t j = 0; j < n; ++j) col[j] = X[j][i];
    bin_of_sample[i] = equal_count_bins(col, bins);
  }

  SensitivityResult res;
  res.samples = n;
  res.mean_y = std::accumulate(y.begin(), y.end(), 0.0) / double(n);
  for (double v : y) res.var_y += (v - res.mean_y) * (v - res.mean_y);
  res.var_y /= double(n - 1);
  const PointEstimates point = sensitivity_estimates(X, y, bin_of_sample, bins, std::vector<double>(n, 1.0));

  // Bootstrap: resample n of the n samples with replacement (as weights);
  // the bins stay those of the sample so a resample costs O(n p).
  const std::size_t R = options.bootstrap_resamples;
  std::vector<double> r2s(R);
  std::vector<std::vector<double>> srcs(p, std::vector<double>(R)), firsts(p, std::vector<double>(R));
  std::vector<double> w(n);
  for (std::size_t r = 0; r < R; ++r) {
    std::fill(w.begin(), w.end(), 0.0);
    for (std::size_t k = 0; k < n; k += 2) {
      const auto u = uniform_pair(options.seed, r, 0, static_cast<std::uint32_t>(k / 2));
      w[std::min(n - 1, static_cast<std::size_t>(u[0] * double(n)))] += 1.0;
      if (k + 1 < n) w[std::min(n - 1, static_cast<std::size_t>(u[1] * double(n)))] += 1.0;
    }
    const PointEstimates e = sensitivity_estimates(X, y, bin_of_sample, bins, w);
    r2s[r] = e.r2;
    for (std::size_t i = 0; i < p; ++i) {
      srcs[i][r] = e.src[i];
      firsts[i][r] = e.first_order[i];
    }
  }
  // Percentile interval re-centred on the estimate: shifted by the bootstrap
  // bias (mean of the resampled estimates minus the estimate). A resample
  // repeats about 37 % of the samples, which the binned estimator's bias
  // correction (made for distinct samples) does not expect; uncentred, the
  // interval of an input without effect would sit above the estimate
  // (by about 0.6 (B - 1)/n).
  auto interval = [&](double est, const std::vector<double>& draws) {
    if (std::isnan(est)) return Interval{kNaN, kNaN, kNaN};
    double sum = 0.0;
    std::size_t m = 0;
    for (double d : draws)
      if (!std::isnan(d)) {
        sum += d;
        ++m;
      }
    if (m == 0) return Interval{est, kNaN, kNaN};
    const double bias = sum / static_cast<double>(m) - est;
    return Interval{est, percentile_of(draws, 0.025) - bias, percentile_of(draws, 0.975) - bias};
  };
  res.r2 = interval(point.r2, r2s);
  res.inputs.resize(p);
  for (std::size_t i = 0; i < p; ++i) {
    res.inputs[i].src = interval(point.src[i], srcs[i]);
    res.inputs[i].first_order = interval(point.first_order[i], firsts[i]);
  }
  return res;
}

}  // namespace sixdof::sweeps
