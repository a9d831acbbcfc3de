// Gravity-gradient torque of a central (inverse-square) field on a rigid body
// (the form the orbital cases use: "Only spherical gravity gradient torques
// are computed", ORBITAL_CASES.md §1.9):
//   M_B = 3 GM / |r|^5  r_B x (J_B r_B)
// r_B: position of the CM from the Earth's centre in body axes [m]; J_B the
// inertia tensor about the CM [kg m^2]; result [N m], body axes, about the CM.
// (Hughes, Spacecraft Attitude Dynamics, 1986, §8.1, eq. 8.1-12.)
#pragma once
#include <cmath>

#include "core/math/types.hpp"

namespace sixdof {

inline Vector3 gravity_gradient_torque_B(const Vector3& r_EB_B, const Matrix3& inertia_B_kg_m2, double mu_m3_s2) {
  const double r2 = r_EB_B.squaredNorm();
  const double r5 = r2 * r2 * std::sqrt(r2);
  return 3.0 * mu_m3_s2 / r5 * r_EB_B.cross(inertia_B_kg_m2 * r_EB_B);
}

}  // namespace sixdof
