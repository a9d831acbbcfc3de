// The local-vertical local-horizontal frame L of the orbital cases
// (ORBITAL_CASES.md §1.8, JEOD LVLH): z_L = -r_hat (nadir), y_L = -h_hat
// (negative orbit normal, h = r x v), x_L = y_L x z_L (along the velocity for
// a circular orbit). R_LI maps J2000 components to LVLH components.
#pragma once
#include "core/math/types.hpp"

namespace sixdof {

inline Matrix3 dcm_lvlh_from_inertial(const Vector3& r_EB_I, const Vector3& v_EB_I) {
  const Vector3 z = -r_EB_I.normalized();
  const Vector3 y = -r_EB_I.cross(v_EB_I).normalized();
  const Vector3 x = y.cross(z);
  Matrix3 R_LI;
  R_LI.row(0) = x.transpose();
  R_LI.row(1) = y.transpose();
  R_LI.row(2) = z.transpose();
  return R_LI;
}

// Inertial angular velocity of L, J2000 components, for a trajectory with no
// acceleration out of the orbit plane (the initial instant of every case):
// w_IL = h / r^2.
inline Vector3 lvlh_rate_I(const Vector3& r_EB_I, const Vector3& v_EB_I) {
  return r_EB_I.cross(v_EB_I) / r_EB_I.squaredNorm();
}

}  // namespace sixdof
