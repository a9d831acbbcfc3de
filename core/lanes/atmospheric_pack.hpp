// Lane-batched propagation of the sphere and brick cases (1-10): a pack of W
// variants of one case (dispersed initial conditions, aero and inertia
// constants) advanced in lockstep by one fixed-step integrator.
//
// Layout: the pack state is structure-of-arrays, an Eigen W x 13 matrix whose
// column k holds state component k (r_EB_I, v_EB_I, q_IB, w_IB_B as in
// eom/rigid_body.hpp) of every lane, contiguous. The integrators of
// integrators/steppers.hpp run on it unchanged: their stage arithmetic is
// coefficient-wise, so it is vectorised across the lanes. The derivative is
// evaluated for the whole pack by the lane kernels (pack_kernel.hpp: ECI ->
// ECEF, geodetic position, gravitation, US 1976, air data, loads, rigid-body
// equations in vector arithmetic, compiled per ISA and chosen at run time)
// and one daveml::LaneProgram pass for the aero model. Recording observes
// each lane with the scalar AtmosphericFlight.
//
// Equality: not bit for bit (pack_kernel.hpp says where the formulas'
// rounding differs); every lane agrees with simulate() of its variant alone
// to 1e-12 relative (the tumbling brick: within a bound from its own
// sensitivity to a 1-ulp change), tested for cases 1-10, the fixed-step
// integrators and every ISA the CPU has (tests/lanes/).
#pragma once
#include <cstddef>
#include <span>
#include <vector>

#include "core/lanes/pack_kernel.hpp"
#include "core/scenario/simulation.hpp"

namespace sixdof::lanes {

// Pack widths simulate_pack runs (others run lane by lane on the scalar path).
bool supported_width(std::size_t lanes);
// The width batches use by default, the fastest measured for the CPU's best
// lane ISA (docs/performance.md): 8 with AVX-512 (one register), else 4.
int default_lanes();

// A variant may join a pack: a sphere/brick case (no aircraft, orbital or
// rocket definition), an explicit fixed-step integrator (euler, rk2, rk3, rk4,
// abm4) and no recording lag. Adaptive integrators stay scalar.
bool lane_eligible(const Scenario& scenario, const RunSettings& settings);
// Two eligible variants may share a pack: the same case and time grid, the
// same Earth, gravitation and wind, and the same aero model file (their
// compiled programs are then checked equal).
bool lane_compatible(const Scenario& a, const Scenario& b);

// Runs the pack (scenarios[l] with vehicles[l], one settings for all, the
// step already resolved: settings.step_from_scenario is ignored) and returns
// one RunResult per lane, within the contract above of simulate(*scenarios[l],
// *vehicles[l], settings) and bit-identical to simulate_alone of the lane.
// If any lane fails, or the width is not supported, every lane is run again
// with simulate_alone, so each gets its own status and partial history.
// Throws what simulate() throws for bad settings. isa: the lane kernels'
// instruction set (default: the widest this CPU has).
std::vector<RunResult> simulate_pack(std::span<const Scenario* const> scenarios,
                                     std::span<const Vehicle* const> vehicles, const RunSettings& settings,
                                     LaneIsa isa = best_lane_isa());

// One variant through the lane kernels (a pack of two copies of it): the
// bits it gets in any pack of the same ISA, for the variants of a batch that
// run alone (batch/lane_packs.hpp), so that the grouping does not change the
// store.
RunResult simulate_alone(const Scenario& scenario, const Vehicle& vehicle, const RunSettings& settings,
                         LaneIsa isa = best_lane_isa());

// Evaluates the pack's derivative n times at the lanes' initial states (at
// time t_s: the Earth's rotation angle) and returns the last result (for the benchmark: the cost of one lane-batched
// derivative evaluation). Width must be supported.
std::vector<State13> pack_derivatives(std::span<const Scenario* const> scenarios,
                                      std::span<const Vehicle* const> vehicles, const RunSettings& settings,
                                      long n, LaneIsa isa = best_lane_isa(), double t_s = 0.0);

}  // namespace sixdof::lanes
