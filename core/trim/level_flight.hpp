// Straight-and-level trim over the rotating Earth (atmospheric cases, where
// ECI and ECEF coincide at t = 0).
//
// level_flight_state builds the 13-state at t = 0 from a geodetic position,
// an Earth-relative NED velocity, 3-2-1 Euler angles and one of the three
// body-rate definitions of trim_definition.hpp.
//
// level_flight_residual measures how far a state is from equilibrium: the
// derivative, taken in body axes, of the Earth-relative velocity resolved in
// body axes,
//   dv_B = R_BI (a_rel_I - w_EB_I x v_rel_I),
//   a_rel_I = a_EB_I - 2 w_IE x v_rel_I - w_IE x (w_IE x r_EB_I),
//   v_rel_I = v_EB_I - w_IE x r_EB_I,
// and the body angular acceleration w_IB_B'. With HoldLocalLevel (w_EB = the
// transport rate) dv_B = 0 is exactly "the NED velocity does not change": the
// aircraft flies level at constant speed and heading. With the other two
// definitions the body turns differently from the local level frame and
// dv_B = 0 is the equilibrium those tools' trims imposed in body axes.
//
// solve_newton3: Newton's method with a central-difference Jacobian and step
// halving, for three unknowns and three residuals.
#pragma once
#include <functional>
#include <limits>

#include "core/earth/ellipsoid.hpp"
#include "core/eom/rigid_body.hpp"
#include "core/math/rotations.hpp"
#include "core/trim/trim_definition.hpp"

namespace sixdof {

// Rotation rate of the local NED frame relative to the Earth (transport rate),
// NED components, for Earth-relative velocity v_EB_N at height h.
Vector3 transport_rate_N(const EarthModel& earth, const Geodetic& position, const Vector3& v_EB_N);

// Inertial body rate the definition prescribes for the attitude R_BN.
Vector3 trim_body_rate_IB_B(const EarthModel& earth, const Geodetic& position, const Vector3& v_EB_N,
                            const Matrix3& R_BN, TrimDefinition definition);

State13 level_flight_state(const EarthModel& earth, const Geodetic& position, const Vector3& v_EB_N,
                           const EulerAngles& attitude_BN, TrimDefinition definition);

struct LevelFlightResidual {
  Vector3 dv_B_m_s2 = Vector3::Zero();    // (u', v', w') of the Earth-relative velocity
  Vector3 dw_B_rad_s2 = Vector3::Zero();  // (p', q', r') of w_IB_B
};
// x and its derivative at t = 0.
LevelFlightResidual level_flight_residual(const EarthModel& earth, const State13& x, const State13& xdot);

struct NewtonResult {
  Vector3 x = Vector3::Zero();
  Vector3 residual = Vector3::Zero();
  int iterations = 0;
  bool converged = false;
};
// Solves f(x) = 0 until |f_i| <= tolerance_i for every i, keeping x inside
// [lower, upper] (each Newton step is clipped to the box: a control that a
// model clamps has no derivative beyond its limit, where an unclipped step
// would stall). fd_step: the central-difference step per unknown.
NewtonResult solve_newton3(const std::function<Vector3(const Vector3&)>& f, Vector3 x0, const Vector3& fd_step,
                           const Vector3& tolerance, int max_iterations = 50,
                           const Vector3& lower = Vector3::Constant(-std::numeric_limits<double>::infinity()),
                           const Vector3& upper = Vector3::Constant(std::numeric_limits<double>::infinity()));

}  // namespace sixdof
