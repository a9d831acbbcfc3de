#include "core/lanes/pack_kernel.hpp"

#include <stdexcept>

namespace sixdof::lanes {

const char* lane_isa_name(LaneIsa isa) {
  switch (isa) {
    case LaneIsa::Sse2: return "sse2";
    case LaneIsa::Avx2: return "avx2";
    case LaneIsa::Avx512: return "avx512";
  }
  return "?";
}

bool lane_isa_supported(LaneIsa isa) {
  __builtin_cpu_init();
  switch (isa) {
    case LaneIsa::Sse2: return true;  // the x86-64 baseline
    case LaneIsa::Avx2: return __builtin_cpu_supports("avx2");
    // pack_kernel_avx512.cpp is built with -mavx512f -mavx512dq -mavx512vl (and AVX2 below it).
    case LaneIsa::Avx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
             __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx2");
  }
  return false;
}

std::vector<LaneIsa> supported_lane_isas() {
  std::vector<LaneIsa> out;
  for (LaneIsa isa : {LaneIsa::Sse2, LaneIsa::Avx2, LaneIsa::Avx512})
    if (lane_isa_supported(isa)) out.push_back(isa);
  return out;
}

LaneIsa best_lane_isa() {
  static const LaneIsa best = supported_lane_isas().back();
  return best;
}

LaneIsa lane_isa_from_name(const std::string& name) {
  for (LaneIsa isa : {LaneIsa::Sse2, LaneIsa::Avx2, LaneIsa::Avx512})
    if (name == lane_isa_name(isa)) return isa;
  throw std::invalid_argument("unknown lane instruction set '" + name + "' (expected sse2, avx2 or avx512)");
}

const KernelFunctions& kernels(LaneIsa isa, int lanes) {
  if (!lane_isa_supported(isa))
    throw std::invalid_argument(std::string("lane kernels: this CPU does not support ") + lane_isa_name(isa));
  const int w = lanes == 2 ? 0 : lanes == 4 ? 1 : lanes == 8 ? 2 : -1;
  if (w < 0) throw std::invalid_argument("lane kernels: width " + std::to_string(lanes) + " (expected 2, 4 or 8)");
  // Each table is built on first use only: make_kernels is itself compiled
  // for its ISA and must not run on a CPU without it.
  switch (isa) {
    case LaneIsa::Sse2: {
      static const KernelFunctions t[3] = {isa_sse2::make_kernels<2>(), isa_sse2::make_kernels<4>(),
                                           isa_sse2::make_kernels<8>()};
      return t[w];
    }
    case LaneIsa::Avx2: {
      static const KernelFunctions t[3] = {isa_avx2::make_kernels<2>(), isa_avx2::make_kernels<4>(),
                                           isa_avx2::make_kernels<8>()};
      return t[w];
    }
    case LaneIsa::Avx512: break;
  }
  static const KernelFunctions t[3] = {isa_avx512::make_kernels<2>(), isa_avx512::make_kernels<4>(),
                                       isa_avx512::make_kernels<8>()};
  return t[w];
}

}  // namespace sixdof::lanes
