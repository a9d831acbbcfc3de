// Lane-batched propagation of the sphere and brick cases (1-10): a pack of W
// variants of one case (dispersed initial conditions, aero and inertia
// constants) advanced in lockstep by one fixed-step integrator.
//
// Layout: the pack state is structure-of-arrays, an Eigen W x 13 matrix whose
// column k holds state component k (r_EB_I, v_EB_I, q_IB, w_IB_B as in
// eom/rigid_body.hpp) of every lane, contiguous. The integrators of
// integrators/steppers.hpp run on it unchanged: their stage arithmetic is
// coefficient-wise, so it is vectorised across the lanes. The aero DAVE-ML
// program is evaluated for the whole pack at once (daveml::LaneProgram, one
// interpreter pass for W lanes). The environment (ECI -> ECEF, geodetic
// position, gravitation, US 1976, air data) and the rigid-body equations run
// per lane through the same functions as the scalar AtmosphericFlight.
//
// Equality: every lane is bit-identical to simulate() of its variant alone
// (same operations in the same order on every value; the build does not
// contract a*b+c into FMA, -ffp-contract=off). Tested for cases 1-10 and the
// fixed-step integrators (tests/lanes/).
#pragma once
#include <cstddef>
#include <span>
#include <vector>

#include "core/scenario/simulation.hpp"

namespace sixdof::lanes {

// Pack widths simulate_pack runs (others run lane by lane on the scalar path).
inline constexpr int kDefaultLanes = 4;
bool supported_width(std::size_t lanes);

// A variant may join a pack: a sphere/brick case (no aircraft, orbital or
// rocket definition), an explicit fixed-step integrator (euler, rk2, rk3, rk4,
// abm4) and no recording lag. Adaptive integrators stay scalar.
bool lane_eligible(const Scenario& scenario, const RunSettings& settings);
// Two eligible variants may share a pack: the same case and time grid and the
// same aero model file (their compiled programs are then checked equal).
bool lane_compatible(const Scenario& a, const Scenario& b);

// Runs the pack (scenarios[l] with vehicles[l], one settings for all, the
// step already resolved: settings.step_from_scenario is ignored) and returns
// one RunResult per lane, equal to simulate(*scenarios[l], *vehicles[l],
// settings). If any lane fails, or the width is not supported, every lane is
// run again alone on the scalar path, so statuses and partial histories are
// exactly the scalar ones. Throws what simulate() throws for bad settings.
std::vector<RunResult> simulate_pack(std::span<const Scenario* const> scenarios,
                                     std::span<const Vehicle* const> vehicles, const RunSettings& settings);

// Evaluates the pack's derivative n times at the lanes' initial states and
// returns the last result (for the benchmark: the cost of one lane-batched
// derivative evaluation). Width must be supported.
std::vector<State13> pack_derivatives(std::span<const Scenario* const> scenarios,
                                      std::span<const Vehicle* const> vehicles, const RunSettings& settings,
                                      long n);

}  // namespace sixdof::lanes
