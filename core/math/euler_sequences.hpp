// Tait-Bryan Euler sequences beyond the 3-2-1 of rotations.hpp, for the
// orbital cases (attitude w.r.t. LVLH and J2000, ORBITAL_CASES.md §1.8).
// Passive elementary rotations R1, R2, R3 (x_new = R x_old):
//   R1(a) = [[1,0,0],[0,c,s],[0,-s,c]], R2(a) = [[c,0,-s],[0,1,0],[s,0,c]],
//   R3(a) = [[c,s,0],[-s,c,0],[0,0,1]].
// A sequence "i-j-k" rotates first about axis i, then j, then k:
//   3-2-1 (yaw, pitch, roll):   R_BA = R1(roll) R2(pitch) R3(yaw)
//   1-2-3 (roll, pitch, yaw):   R_BA = R3(yaw) R2(pitch) R1(roll)   (JEOD Roll_Pitch_Yaw)
//   2-3-1 (pitch, yaw, roll):   R_BA = R1(roll) R3(yaw) R2(pitch)   (JEOD Pitch_Yaw_Roll)
// Angles are always given as (roll about x, pitch about y, yaw about z).
// Extraction puts the middle angle in [-pi/2, pi/2].
#pragma once
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/math/rotations.hpp"

namespace sixdof {

enum class EulerSequence { Yaw321, Roll123, Pitch231 };

inline EulerSequence euler_sequence_from_name(const std::string& s) {
  if (s == "3-2-1") return EulerSequence::Yaw321;
  if (s == "1-2-3") return EulerSequence::Roll123;
  if (s == "2-3-1") return EulerSequence::Pitch231;
  throw std::invalid_argument("Euler sequence '" + s + "': expected \"3-2-1\", \"1-2-3\" or \"2-3-1\"");
}

inline const char* euler_sequence_name(EulerSequence s) {
  switch (s) {
    case EulerSequence::Yaw321: return "3-2-1";
    case EulerSequence::Roll123: return "1-2-3";
    case EulerSequence::Pitch231: return "2-3-1";
  }
  return "?";
}

inline Matrix3 elementary_rotation(int axis, double a) {
  const double c = std::cos(a), s = std::sin(a);
  Matrix3 R;
  switch (axis) {
    case 1: R << 1, 0, 0, 0, c, s, 0, -s, c; break;
    case 2: R << c, 0, -s, 0, 1, 0, s, 0, c; break;
    default: R << c, s, 0, -s, c, 0, 0, 0, 1; break;
  }
  return R;
}

inline Matrix3 dcm_from_euler(EulerSequence seq, const EulerAngles& e) {
  switch (seq) {
    case EulerSequence::Yaw321: return dcm_from_euler321(e);
    case EulerSequence::Roll123:
      return elementary_rotation(3, e.yaw_rad) * elementary_rotation(2, e.pitch_rad) * elementary_rotation(1, e.roll_rad);
    case EulerSequence::Pitch231:
      return elementary_rotation(1, e.roll_rad) * elementary_rotation(3, e.yaw_rad) * elementary_rotation(2, e.pitch_rad);
  }
  throw std::logic_error("unknown Euler sequence");
}

inline EulerAngles euler_from_dcm(EulerSequence seq, const Matrix3& M) {
  EulerAngles e;
  switch (seq) {
    case EulerSequence::Yaw321: return euler321_from_dcm(M);
    case EulerSequence::Roll123:  // M(2,0) = sin(pitch)
      e.pitch_rad = std::asin(std::clamp(M(2, 0), -1.0, 1.0));
      e.roll_rad = std::atan2(-M(2, 1), M(2, 2));
      e.yaw_rad = std::atan2(-M(1, 0), M(0, 0));
      return e;
    case EulerSequence::Pitch231:  // M(0,1) = sin(yaw)
      e.yaw_rad = std::asin(std::clamp(M(0, 1), -1.0, 1.0));
      e.pitch_rad = std::atan2(-M(0, 2), M(0, 0));
      e.roll_rad = std::atan2(-M(2, 1), M(1, 1));
      return e;
  }
  throw std::logic_error("unknown Euler sequence");
}

}  // namespace sixdof
