// The lane kernels: the derivative of the sphere and brick cases (1-10)
// evaluated for W lanes at once in structure-of-arrays form, in vector
// arithmetic. AtmosphericPack (atmospheric_pack_flight.hpp) drives them; the
// DAVE-ML aero program in between runs as a daveml::LaneProgram.
//
// The same physics as the scalar AtmosphericFlight (observe_environment,
// CoefficientAero::loads_from_outputs, rigid_body_derivative), in a form
// without branches per lane and with fewer transcendental functions:
//  - geodetic position by Bowring's iteration on (cos, sin) pairs normalised
//    with sqrt (the scalar path takes atan2 of the same ratios and sin/cos
//    of the result), three passes for every lane (the scalar path stops when
//    latitude moves less than 1e-15 rad, after two or three); the NED axes
//    from those pairs and from (x, y)/p; no angle is needed by the derivative;
//  - sin/cos of the angle of attack as w/|(u, w)|, u/|(u, w)|;
//  - US 1976 hydrostatic layers with libmvec's pow/exp.
// So a lane is not bit-identical to the scalar run: it agrees to rounding
// (tests/lanes/: 1e-12 relative, and for the tumbling brick, whose scalar
// run itself amplifies a 1-ulp change of its initial state, a bound derived
// from that amplification). Every operation is lane by lane and libmvec is
// called at the ISA's full width with padding, so a lane's bits do not
// depend on the pack's width or on the other lanes: a variant gets the same
// result in any pack of one ISA (what makes a batch store independent of
// how its variants were grouped, batch/lane_packs.hpp).
//
// ISA dispatch: the kernels are compiled three times (pack_kernel_sse2.cpp,
// _avx2.cpp, _avx512.cpp), each in its own namespace; kernels() picks the
// widest the CPU supports (__builtin_cpu_supports) unless told otherwise. No
// FMA contraction (-ffp-contract=off), and sqrt and division are correctly
// rounded in every ISA, so the three differ only through libmvec's pow/exp,
// whose SSE2, AVX2 and AVX-512 variants differ in the last bit for some
// arguments (measured: the histories of the three ISAs are not identical).
#pragma once
#include <string>
#include <vector>

namespace sixdof::lanes {

inline constexpr int kMaxLanes = 8;

enum class PackWind { None, Steady, LinearShear };  // WindModel::Kind, without Eigen in the kernels

// What the pack shares (one case: one Earth, gravitation, wind, atmosphere).
struct PackEnvironment {
  // Earth (core/earth/ellipsoid.hpp)
  double a_m = 0.0, f = 0.0, e2 = 0.0, b_m = 0.0, ep2 = 0.0, omega_rad_s = 0.0;
  // Gravitation (core/gravitation/gravitation.hpp)
  bool j2 = true;
  bool geocentric_radial = false;
  double mu_m3_s2 = 0.0, j2_coefficient = 0.0, r_ref_m = 0.0;
  // Wind (core/atmosphere/wind.hpp)
  PackWind wind = PackWind::None;
  double wind_N_m_s[3] = {0.0, 0.0, 0.0};
  double wind_east_at_msl_m_s = 0.0, wind_east_per_m_1_s = 0.0;
  // Atmosphere: true when it is the US 1976 equations (either sea-level set)
  // and so computable here in -5..86 km; false (tables): the driver calls
  // Atmosphere::at per lane, as it does above 86 km and out of range.
  bool atmosphere_equations = false;
  double layer_H_m[7] = {}, layer_L_K_m[7] = {}, layer_T_K[7] = {}, layer_p_Pa[7] = {};
  double layer_exponent[7] = {};  // gmr / L of eq. 33a (0 for the isothermal layers)
  double gmr_K_m = 0.0, M0_kg_kmol = 0.0, Rstar_J_kmolK = 0.0, gamma = 0.0, R0_m = 0.0;
  double min_altitude_m = 0.0, max_altitude_m = 0.0;
};

// Per lane: mass properties (Monte-Carlo dispersions differ per lane).
struct PackVehicles {
  double mass_kg[kMaxLanes] = {};
  double J_B[9][kMaxLanes] = {};      // row-major inertia tensor [kg m^2]
  double J_inv_B[9][kMaxLanes] = {};
  double r_MrcToCm_B_m[3][kMaxLanes] = {};
};

// Between the kernel stages, per lane (SI; frames as in Observation).
struct PackScratch {
  double h_m[kMaxLanes];
  double R_BI[9][kMaxLanes], R_BN[9][kMaxLanes];  // row-major
  double v_EB_N[3][kMaxLanes], g_I[3][kMaxLanes];
  double density_kg_m3[kMaxLanes], speed_of_sound_m_s[kMaxLanes];
  double v_air_B[3][kMaxLanes], tas_m_s[kMaxLanes], mach[kMaxLanes], qbar_Pa[kMaxLanes], w_air_B[3][kMaxLanes];
  // The aero model's outputs in SI (CoefficientAero::AeroCoefficients)
  double cd[kMaxLanes], cl[kMaxLanes], cy[kMaxLanes], croll[kMaxLanes], cpitch[kMaxLanes], cyaw[kMaxLanes];
  double sref_m2[kMaxLanes], bspan_m[kMaxLanes], cbar_m[kMaxLanes];
};

// x and dxdt: W x 13 column-major (element (lane l, component k) at k*W + l),
// components as in eom/rigid_body.hpp.
struct KernelFunctions {
  // Everything up to the geometric height, gravitation, NED velocity, and
  // with atmosphere_equations the atmosphere of every lane in -5..86 km (the
  // driver fills the other lanes with Atmosphere::at, lane by lane, so a
  // lane's values never depend on the others').
  void (*environment)(const PackEnvironment&, double cos_wt, double sin_wt, const double* x, PackScratch&);
  void (*air_data)(const PackEnvironment&, const double* x, PackScratch&);
  // Loads from the coefficients, moment transfer, rigid-body equations.
  void (*derivative)(const PackVehicles&, const PackScratch&, const double* x, double* dxdt);
  // Unit quaternions after a step (normalize_attitude of every lane).
  void (*normalize_attitude)(double* x);
};

enum class LaneIsa { Sse2, Avx2, Avx512 };
const char* lane_isa_name(LaneIsa isa);
bool lane_isa_supported(LaneIsa isa);     // by this CPU
LaneIsa best_lane_isa();                  // the widest supported
std::vector<LaneIsa> supported_lane_isas();
// Throws std::invalid_argument for an unknown name ("sse2", "avx2", "avx512").
LaneIsa lane_isa_from_name(const std::string& name);
// W = 2, 4 or 8; isa must be supported (std::invalid_argument otherwise).
const KernelFunctions& kernels(LaneIsa isa, int lanes);

namespace isa_sse2 {
template <int W>
KernelFunctions make_kernels();
}
namespace isa_avx2 {
template <int W>
KernelFunctions make_kernels();
}
namespace isa_avx512 {
template <int W>
KernelFunctions make_kernels();
}

}  // namespace sixdof::lanes
