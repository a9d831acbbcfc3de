// The stats.csv statistics (batch/statistics.hpp) against the definition:
// a full sort and type-7 interpolation, the mean and the sample standard
// deviation summed in the given order; bit for bit, over the shapes a
// Monte-Carlo gives (spread, clustered with outliers, ties, constant, tiny
// and large counts, NaN).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "batch/statistics.hpp"

using namespace sixdof::batch;

namespace {

SampleStatistics by_definition(std::vector<double> x) {
  SampleStatistics s;
  const double n = static_cast<double>(x.size());
  double sum = 0.0;
  for (double v : x) sum += v;
  s.mean = sum / n;
  double ss = 0.0;
  for (double v : x) ss += (v - s.mean) * (v - s.mean);
  s.std = x.size() > 1 ? std::sqrt(ss / (n - 1.0)) : 0.0;
  std::sort(x.begin(), x.end());
  const double ps[3] = {0.01, 0.5, 0.99};
  for (int i = 0; i < 3; ++i) {
    const double h = (n - 1.0) * ps[i];
    const auto lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, x.size() - 1);
    s.p01_p50_p99[i] = x[lo] + (h - static_cast<double>(lo)) * (x[hi] - x[lo]);
  }
  return s;
}

bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST(SampleStatistics, EqualsSortAndInterpolateBitForBit) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal(3.0e4, 25.0);
  std::vector<std::vector<double>> sets;
  for (std::size_t n : {1ul, 2ul, 3ul, 7ul, 100ul, 101ul, 1000ul, 10000ul}) {
    std::vector<double> spread(n), clustered(n), ties(n), constant(n, -2.5);
    for (std::size_t i = 0; i < n; ++i) {
      spread[i] = normal(rng);
      clustered[i] = i % 97 == 0 ? 1e12 * (i % 2 ? 1 : -1) : 1.0 + 1e-9 * normal(rng);  // one far outlier per 97
      ties[i] = std::floor(normal(rng) / 10.0);
    }
    for (auto* v : {&spread, &clustered, &ties, &constant}) sets.push_back(*v);
  }
  // A range of a few subnormals: too small for the bins to resolve.
  sets.push_back({4.9e-324, 0.0, 9.9e-324, 4.9e-324, 1.5e-323});
  for (std::vector<double>& x : sets) {
    SCOPED_TRACE(x.size());
    const SampleStatistics want = by_definition(x);
    std::vector<double> work = x;
    const SampleStatistics got = sample_statistics(work);
    EXPECT_TRUE(same(got.mean, want.mean));
    EXPECT_TRUE(same(got.std, want.std));
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(same(got.p01_p50_p99[i], want.p01_p50_p99[i])) << i;
  }
}

TEST(SampleStatistics, NonFiniteValuesTakeTheGeneralPath) {
  std::vector<double> x{1.0, 2.0, std::numeric_limits<double>::infinity(), 0.5};
  const SampleStatistics s = sample_statistics(x);
  EXPECT_TRUE(std::isinf(s.mean));
  EXPECT_EQ(s.p01_p50_p99[1], 1.5);  // ranks 1 and 2 of {0.5, 1, 2, inf}
  std::vector<double> none;
  EXPECT_TRUE(std::isnan(sample_statistics(none).mean));
}
