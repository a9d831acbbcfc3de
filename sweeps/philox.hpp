// Philox4x32-10 (Salmon, Moraes, Dror, Shaw, "Parallel random numbers: as easy
// as 1, 2, 3", SC'11): a counter-based generator. The random numbers of a
// Monte-Carlo sample are a pure function of (master seed, sample index,
// dispersion index, draw), so any sample can be re-run alone and thread count
// or order cannot change it.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>

namespace sixdof::sweeps {

using PhiloxCounter = std::array<std::uint32_t, 4>;
using PhiloxKey = std::array<std::uint32_t, 2>;

inline PhiloxCounter philox4x32_10(PhiloxCounter c, PhiloxKey k) {
  constexpr std::uint32_t kM0 = 0xD2511F53u, kM1 = 0xCD9E8D57u;  // multipliers
  constexpr std::uint32_t kW0 = 0x9E3779B9u, kW1 = 0xBB67AE85u;  // Weyl key increments
  for (int round = 0; round < 10; ++round) {
    const std::uint64_t p0 = static_cast<std::uint64_t>(kM0) * c[0];
    const std::uint64_t p1 = static_cast<std::uint64_t>(kM1) * c[2];
    c = {static_cast<std::uint32_t>(p1 >> 32) ^ c[1] ^ k[0], static_cast<std::uint32_t>(p1),
         static_cast<std::uint32_t>(p0 >> 32) ^ c[3] ^ k[1], static_cast<std::uint32_t>(p0)};
    k[0] += kW0;
    k[1] += kW1;
  }
  return c;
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
