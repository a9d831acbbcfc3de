#include "batch/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace sixdof::batch {
namespace {

constexpr double kPercentiles[3] = {0.01, 0.50, 0.99};

// The ranks type 7 interpolates between, for n values: lo and lo + 1.
std::array<std::size_t, 6> ranks_wanted(std::size_t n) {
  std::array<std::size_t, 6> r{};
  for (int i = 0; i < 3; ++i) {
    const auto lo = static_cast<std::size_t>(std::floor((static_cast<double>(n) - 1.0) * kPercentiles[i]));
    r[2 * i] = lo;
    r[2 * i + 1] = std::min(lo + 1, n - 1);
  }
  return r;
}

std::array<double, 3> interpolate(const std::array<double, 6>& at_rank, std::size_t n) {
  std::array<double, 3> p{};
  for (int i = 0; i < 3; ++i) {
    const double h = (static_cast<double>(n) - 1.0) * kPercentiles[i];
    p[i] = at_rank[2 * i] + (h - std::floor(h)) * (at_rank[2 * i + 1] - at_rank[2 * i]);
  }
  return p;
}

// The value of each wanted rank, by std::nth_element (any input).
std::array<double, 6> by_nth_element(std::vector<double>& x, const std::array<std::size_t, 6>& ranks) {
  std::array<double, 6> v{};
  for (int i = 0; i < 6; ++i) {
    std::nth_element(x.begin(), x.begin() + static_cast<long>(ranks[i]), x.end());
    v[i] = x[ranks[i]];
  }
  return v;
}

}  // namespace

SampleStatistics sample_statistics(std::vector<double>& x) {
  SampleStatistics s;
  const std::size_t n = x.size();
  if (n == 0) {
    s.mean = s.std = std::numeric_limits<double>::quiet_NaN();
    s.p01_p50_p99.fill(std::numeric_limits<double>::quiet_NaN());
    return s;
  }
  double sum = 0.0, lo = x[0], hi = x[0];
  bool finite = true;
  for (double v : x) {
    sum += v;
    finite = finite && std::isfinite(v);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  s.mean = sum / static_cast<double>(n);
  double ss = 0.0;
  for (double v : x) ss += (v - s.mean) * (v - s.mean);
  s.std = n > 1 ? std::sqrt(ss / (static_cast<double>(n) - 1.0)) : 0.0;
  const std::array<std::size_t, 6> ranks = ranks_wanted(n);
  if (!finite || !(hi - lo < std::numeric_limits<double>::infinity())) {
    s.p01_p50_p99 = interpolate(by_nth_element(x, ranks), n);
    return s;
  }
  if (lo == hi) {
    s.p01_p50_p99.fill(lo);
    return s;
  }
  // Bins: b(v) = floor((v - lo) * scale), non-decreasing in v because IEEE
  // subtraction and multiplication by a positive constant are monotone; so
  // every value of a lower bin is <= every value of a higher one.
  constexpr std::size_t kBins = 1024;
  const double scale = static_cast<double>(kBins) / (hi - lo);
  if (!std::isfinite(scale)) {  // a range so small (subnormal) that the bins do not resolve it
    s.p01_p50_p99 = interpolate(by_nth_element(x, ranks), n);
    return s;
  }
  auto bin = [&](double v) { return std::min(kBins - 1, static_cast<std::size_t>((v - lo) * scale)); };
  std::array<std::uint32_t, kBins> count{};
  for (double v : x) ++count[bin(v)];
  // The bin of each wanted rank, and the rank of that bin's first value.
  // (The ranks are not in order for n < 3: each is looked up from the start.)
  std::array<std::size_t, 6> bin_of{}, first_rank{};
  for (int i = 0; i < 6; ++i) {
    std::size_t b = 0, below = 0;
    while (below + count[b] <= ranks[i]) below += count[b++];
    bin_of[i] = b;
    first_rank[i] = below;
  }
  std::array<double, 6> at_rank{};
  std::vector<double> members;
  std::size_t members_bin = kBins;  // the bin whose values `members` holds
  for (int i = 0; i < 6; ++i) {
    if (bin_of[i] != members_bin) {
      members.clear();
      for (double v : x)
        if (bin(v) == bin_of[i]) members.push_back(v);
      members_bin = bin_of[i];
    }
    const std::size_t k = ranks[i] - first_rank[i];
    std::nth_element(members.begin(), members.begin() + static_cast<long>(k), members.end());
    at_rank[i] = members[k];
  }
  s.p01_p50_p99 = interpolate(at_rank, n);
  return s;
}

}  // namespace sixdof::batch
