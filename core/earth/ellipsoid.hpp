// Earth shape and rotation: WGS-84 rotating, round rotating, round
// non-rotating (NESC check cases 1-10). Geodetic <-> ECEF, local NED frame.
// SI units, radians. Frames: E = Earth-centred Earth-fixed, N = local NED at
// the geodetic position, I = Earth-centred inertial (coincides with E at t=0
// for the atmospheric cases, CASES.md §0 r15).
#pragma once
#include <string>

#include "core/math/types.hpp"

namespace sixdof {

struct Geodetic {
  double lat_rad = 0.0;  // geodetic latitude
  double lon_rad = 0.0;
  double h_m = 0.0;      // height above the ellipsoid
};

struct EarthModel {
  std::string name;
  double a_m;               // equatorial radius
  double f;                 // flattening (0 for a sphere)
  double omega_rad_s;       // rotation rate about +z (0 = non-rotating)
  double mu_m3_s2 = 3.986004418e14;  // GM, WGS-84 (with atmosphere)
  double j2 = 1.08262982e-3;         // NESC workbook r11 (CASES.md §0); reference radius a_m
  double e2() const { return f * (2.0 - f); }
  double b_m() const { return a_m * (1.0 - f); }
  Vector3 omega_IE_E() const { return Vector3(0.0, 0.0, omega_rad_s); }
};

// WGS-84 (NIMA TR8350.2): a = 6378137 m, 1/f = 298.257223563,
// omega = 7.292115e-5 rad/s (the value the NESC SIMs used, CASES.md §0).
EarthModel wgs84_rotating();
// Round Earth with the radius the NESC SIMs used in cases 4 and 5,
// R = 6371007.1809 m (CASES.md §0), rotating at the WGS-84 rate or not.
EarthModel round_rotating();
EarthModel round_nonrotating();

Vector3 ecef_from_geodetic(const EarthModel& earth, const Geodetic& g);
// Exact to well below 1e-6 m for any point outside a small ball around the
// centre, including the poles and the equatorial plane (Bowring's iteration on
// the parametric latitude, iterated to convergence; tested in
// tests/core/test_earth.cpp).
Geodetic geodetic_from_ecef(const EarthModel& earth, const Vector3& r_EB_E);

// R_NE: ECEF components -> local North-East-Down components at (lat, lon).
Matrix3 dcm_ned_from_ecef(double lat_rad, double lon_rad);

// Meridian (M) and prime-vertical (N) radii of curvature at latitude lat.
double meridian_radius_m(const EarthModel& earth, double lat_rad);
double prime_vertical_radius_m(const EarthModel& earth, double lat_rad);

}  // namespace sixdof
