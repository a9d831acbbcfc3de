// Wind: velocity of the air mass relative to the Earth, in local NED (m/s),
// as a function of geometric altitude. NESC case 7 (steady) and case 8
// (east component linear in altitude).
#pragma once
#include "core/math/types.hpp"

namespace sixdof {

struct WindModel {
  enum class Kind { None, Steady, LinearShear };
  Kind kind = Kind::None;
  Vector3 steady_N_m_s = Vector3::Zero();  // Steady: constant NED vector (direction blown toward)
  double east_at_msl_m_s = 0.0;            // LinearShear: east = east_at_msl + east_per_m * h
  double east_per_m_1_s = 0.0;

  Vector3 velocity_N(double h_m) const {
    switch (kind) {
      case Kind::Steady: return steady_N_m_s;
      case Kind::LinearShear: return {0.0, east_at_msl_m_s + east_per_m_1_s * h_m, 0.0};
      case Kind::None: break;
    }
    return Vector3::Zero();
  }
};

}  // namespace sixdof
