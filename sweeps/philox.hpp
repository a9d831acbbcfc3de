// Philox4x32-10 (Salmon, Moraes, Dror, Shaw, "Parallel random numbers: as easy
// as 1, 2, 3", SC'11): a counter-based generator. The random numbers of a
// Monte-Carlo sample are a pure function of (master seed, sample index,
// dispersion index, draw), so any sample can be re-run alone and thread count
// or order cannot change it.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>

#include <Random123/philox.h>

namespace sixdof::sweeps {

using PhiloxCounter = std::array<std::uint32_t, 4>;
using PhiloxKey = std::array<std::uint32_t, 2>;

// Random123's reference Philox4x32 with 10 rounds (Debian librandom123-dev),
// behind our std::array types: bit-identical to the SC'11 known answers
// (tests/batch/test_batch.cpp) and so to every Monte-Carlo sample drawn before.
inline PhiloxCounter philox4x32_10(PhiloxCounter c, PhiloxKey k) {
  using Philox = r123::Philox4x32_R<10>;
  const Philox::ctr_type counter = {{c[0], c[1], c[2], c[3]}};
  const Philox::key_type key = {{k[0], k[1]}};
  const Philox::ctr_type out = Philox()(counter, key);
  return {out[0], out[1], out[2], out[3]};
}

// Two independent uniform doubles in (0, 1) (53 random bits each, never 0 or 1)
// for (seed, sample, stream, draw).
inline std::array<double, 2> uniform_pair(std::uint64_t seed, std::uint64_t sample, std::uint32_t stream,
                                          std::uint32_t draw) {
  const PhiloxCounter out =
      philox4x32_10({static_cast<std::uint32_t>(sample), static_cast<std::uint32_t>(sample >> 32), stream, draw},
                    {static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32)});
  auto to_unit = [](std::uint32_t hi, std::uint32_t lo) {
    const std::uint64_t bits = ((static_cast<std::uint64_t>(hi) << 32) | lo) >> 11;  // 53 bits
    return (static_cast<double>(bits) + 0.5) * 0x1.0p-53;
  };
  return {to_unit(out[0], out[1]), to_unit(out[2], out[3])};
}

// One standard normal deviate by Box-Muller from one uniform pair.
inline double standard_normal(std::uint64_t seed, std::uint64_t sample, std::uint32_t stream, std::uint32_t draw) {
  const auto [u1, u2] = uniform_pair(seed, sample, stream, draw);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
}

}  // namespace sixdof::sweeps
