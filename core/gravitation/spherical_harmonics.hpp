// Spherical-harmonic gravitation (degree and order n x m), Earth-fixed frame.
//
// Potential U = GM/R sum_{n,m} (C_nm V_nm + S_nm W_nm), with Cunningham's
// recursion for the solid harmonics V_nm + i W_nm = (R/r)^(n+1) P_nm(sin phi)
// e^(i m lambda), and the acceleration as the closed combination of the
// degree-(n+1) terms (Cunningham 1970; Montenbruck & Gill, Satellite Orbits,
// 2000, §3.2.4, eqs. 3.29-3.33). Both need only x, y, z, r (no
// trigonometric functions, no singularity at the poles). The recursion runs on
// un-normalised coefficients, converted once at construction: for the degrees
// used here (<= kMaxDegree) the factors stay well inside double range and the
// recursion is stable (the V_nm grow like (2n-1)!!, cancelled exactly by the
// normalisation of the coefficient).
//
// Input r_EB_E [m], output [m/s^2] in the same frame (no centrifugal term).
// The (0,0) term is included: the result is the whole field, GM/r^2 included.
#pragma once
#include <vector>

#include "core/gravitation/gravity_coefficients.hpp"
#include "core/math/types.hpp"

namespace sixdof {

class SphericalHarmonicGravity {
 public:
  static constexpr int kMaxDegree = 36;

  explicit SphericalHarmonicGravity(const GravityCoefficients& normalised);

  Vector3 acceleration_E(const Vector3& r_EB_E) const;
  double potential_E(const Vector3& r_EB_E) const;  // U [m^2/s^2], positive, U -> GM/r far away
  int degree() const { return n_max_; }

 private:
  int n_max_;
  double mu_, r_ref_;
  std::vector<double> c_, s_;  // un-normalised, GravityCoefficients::index layout
};

}  // namespace sixdof
