// Rotation helpers. Conventions (docs/notation.md):
//   R_AB maps components in frame B to frame A: x_A = R_AB * x_B.
//   q_AB is the unit quaternion of the same rotation (Eigen, Hamilton, w first).
//   Euler angles are the aerospace 3-2-1 (yaw psi, pitch theta, roll phi)
//   sequence taking frame N (local NED) to body B: R_BN = R1(phi) R2(theta) R3(psi).
#pragma once
#include <algorithm>
#include <cmath>

#include "core/math/types.hpp"

namespace sixdof {

struct EulerAngles {
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
};

// R_BN for a 3-2-1 sequence (passive rotation, frame N to frame B).
inline Matrix3 dcm_from_euler321(const EulerAngles& e) {
  const double cf = std::cos(e.roll_rad), sf = std::sin(e.roll_rad);
  const double ct = std::cos(e.pitch_rad), st = std::sin(e.pitch_rad);
  const double cp = std::cos(e.yaw_rad), sp = std::sin(e.yaw_rad);
  Matrix3 R;
  R << ct * cp, ct * sp, -st,
       sf * st * cp - cf * sp, sf * st * sp + cf * cp, sf * ct,
       cf * st * cp + sf * sp, cf * st * sp - sf * cp, cf * ct;
  return R;
}

// Inverse of dcm_from_euler321 for R_BN. Pitch is clamped into [-pi/2, pi/2]
// against round-off in R(0,2) slightly beyond +-1.
inline EulerAngles euler321_from_dcm(const Matrix3& R_BN) {
  EulerAngles e;
  const double s = std::clamp(-R_BN(0, 2), -1.0, 1.0);
  e.pitch_rad = std::asin(s);
  e.roll_rad = std::atan2(R_BN(1, 2), R_BN(2, 2));
  e.yaw_rad = std::atan2(R_BN(0, 1), R_BN(0, 0));
  return e;
}

// Frame rotation about z by angle (passive): x_A = Rz(angle) x_B with A rotated
// by +angle about z relative to B. Used for R_EI = Rz(omega t).
inline Matrix3 rotation_z_passive(double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  Matrix3 R;
  R << c, s, 0.0,
      -s, c, 0.0,
      0.0, 0.0, 1.0;
  return R;
}

inline Matrix3 skew(const Vector3& v) {
  Matrix3 S;
  S << 0.0, -v.z(), v.y(),
       v.z(), 0.0, -v.x(),
      -v.y(), v.x(), 0.0;
  return S;
}

}  // namespace sixdof
