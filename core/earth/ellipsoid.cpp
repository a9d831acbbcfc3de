#include "core/earth/ellipsoid.hpp"

#include <cmath>

namespace sixdof {

EarthModel wgs84_rotating() { return {"WGS-84 rotating", 6378137.0, 1.0 / 298.257223563, 7.292115e-5}; }
// The round-Earth cases use inverse-square gravity; J2 is kept at its WGS-84
// value but only matters if a variant selects J2 on the sphere.
EarthModel round_rotating() { return {"round rotating", 6371007.1809, 0.0, 7.292115e-5}; }
EarthModel round_nonrotating() { return {"round non-rotating", 6371007.1809, 0.0, 0.0}; }

double prime_vertical_radius_m(const EarthModel& earth, double lat_rad) {
  const double s = std::sin(lat_rad);
  return earth.a_m / std::sqrt(1.0 - earth.e2() * s * s);
}

double meridian_radius_m(const EarthModel& earth, double lat_rad) {
  const double s = std::sin(lat_rad);
  const double w2 = 1.0 - earth.e2() * s * s;
  return earth.a_m * (1.0 - earth.e2()) / (w2 * std::sqrt(w2));
}

Vector3 ecef_from_geodetic(const EarthModel& earth, const Geodetic& g) {
  const double n = prime_vertical_radius_m(earth, g.lat_rad);
  const double cl = std::cos(g.lat_rad);
  return {(n + g.h_m) * cl * std::cos(g.lon_rad), (n + g.h_m) * cl * std::sin(g.lon_rad),
          (n * (1.0 - earth.e2()) + g.h_m) * std::sin(g.lat_rad)};
}

Geodetic geodetic_from_ecef(const EarthModel& earth, const Vector3& r) {
  const double a = earth.a_m, b = earth.b_m(), e2 = earth.e2();
  const double ep2 = e2 / (1.0 - e2);  // second eccentricity squared
  const double p = std::hypot(r.x(), r.y());
  Geodetic g;
  g.lon_rad = std::atan2(r.y(), r.x());
  // Bowring (1976): iterate on the parametric latitude u. Each pass gains
  // roughly three orders of magnitude; the loop ends when latitude stops moving.
  double u = std::atan2(a * r.z(), b * p);
  double lat = 0.0;
  for (int i = 0; i < 10; ++i) {
    const double su = std::sin(u), cu = std::cos(u);
    const double lat_new = std::atan2(r.z() + ep2 * b * su * su * su, p - e2 * a * cu * cu * cu);
    const bool converged = i > 0 && std::abs(lat_new - lat) < 1e-15;
    lat = lat_new;
    if (converged) break;
    u = std::atan2((1.0 - earth.f) * std::sin(lat), std::cos(lat));
  }
  g.lat_rad = lat;
  // Height along the normal; this form stays accurate at the poles (p -> 0).
  const double sl = std::sin(lat), cl = std::cos(lat);
  g.h_m = p * cl + r.z() * sl - a * std::sqrt(1.0 - e2 * sl * sl);
  return g;
}

Matrix3 dcm_ned_from_ecef(double lat_rad, double lon_rad) {
  const double sl = std::sin(lat_rad), cl = std::cos(lat_rad);
  const double so = std::sin(lon_rad), co = std::cos(lon_rad);
  Matrix3 R;
  R << -sl * co, -sl * so, cl,
       -so, co, 0.0,
       -cl * co, -cl * so, -sl;
  return R;
}

}  // namespace sixdof
