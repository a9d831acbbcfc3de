// Rigid-body 6-DOF equations of motion in an inertial frame I.
// State (13): r_EB_I [m], v_EB_I [m/s] (inertial velocity), q_IB (unit
// quaternion body->inertial; w, x, y, z), w_IB_B [rad/s] (body rate w.r.t.
// inertial space, body axes). Mass and inertia constant over a step.
//   r' = v
//   v' = g_I + F_I / m
//   q' = 1/2 q (x) [0, w]
//   J w' = M_B - w x (J w)              (Euler's equations about the CM)
// The quaternion is renormalised after each integrator step (a projection
// onto the unit sphere; see integrators/), never inside the derivative.
#pragma once
#include <Eigen/Dense>

#include "core/math/types.hpp"

namespace sixdof {

using State13 = Eigen::Matrix<double, 13, 1>;

struct StateView {
  static Vector3 r_EB_I(const State13& x) { return x.segment<3>(0); }
  static Vector3 v_EB_I(const State13& x) { return x.segment<3>(3); }
  static Quaternion q_IB(const State13& x) { return Quaternion(x(6), x(7), x(8), x(9)); }
  static Vector3 w_IB_B(const State13& x) { return x.segment<3>(10); }
};

State13 pack_state(const Vector3& r_EB_I, const Vector3& v_EB_I, const Quaternion& q_IB, const Vector3& w_IB_B);

// Time derivative of the state. a_I = total specific force + gravitation, inertial.
State13 rigid_body_derivative(const State13& x, const Vector3& a_EB_I, const Vector3& moment_Cm_B_Nm,
                              const Matrix3& inertia_B_kg_m2, const Matrix3& inertia_inv_B);

// Projection after a step: unit quaternion with non-negative scalar part is not
// enforced (sign continuity matters more than uniqueness for the integrator).
inline void normalize_attitude(State13& x) { x.segment<4>(6).normalize(); }

}  // namespace sixdof
