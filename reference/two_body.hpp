// The two-body problem in closed form: the reference the orbital checks
// (reference/orbital_checks.hpp) and the tests compare propagated orbits with.
// Independent of core/gravitation and core/integrators by construction.
#pragma once
#include "core/math/types.hpp"

namespace sixdof::reference {

struct TwoBodyState {
  Vector3 r_m, v_m_s;  // same inertial frame as the start
};

// State after dt_s from (r0, v0) about a point mass gm_m3_s2, any conic:
// Kepler's equation in the universal anomaly with Stumpff functions, then
// Lagrange f and g (Vallado, Fundamentals of Astrodynamics and Applications,
// 4th ed., §2.3, Algorithm 8). Newton iteration to 4e-16 relative.
TwoBodyState kepler_propagate(const Vector3& r0_m, const Vector3& v0_m_s, double gm_m3_s2, double dt_s);

// Specific orbital energy v^2/2 - GM/r [J/kg].
double specific_energy(const Vector3& r_m, const Vector3& v_m_s, double gm_m3_s2);

// Eccentricity |e|, e = ((v^2 - GM/r) r - (r.v) v) / GM.
double eccentricity(const Vector3& r_m, const Vector3& v_m_s, double gm_m3_s2);

// Inclination of the orbit plane to the frame's x-y plane [rad].
double inclination_rad(const Vector3& r_m, const Vector3& v_m_s);

}  // namespace sixdof::reference
