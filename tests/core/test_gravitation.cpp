// Gravitation: closed-form magnitudes, limits, and the J2 acceleration against
// a finite-difference gradient of its own potential (an independent formulation).
#include <gtest/gtest.h>

#include <cmath>

#include "core/gravitation/gravitation.hpp"

using namespace sixdof;

namespace {
constexpr double kMu = 3.986004418e14, kJ2 = 1.08262982e-3, kA = 6378137.0;

double j2_potential(const Vector3& r) {
  const double rn = r.norm(), s = r.z() / rn;
  return kMu / rn * (1.0 - kJ2 * (kA / rn) * (kA / rn) * (3.0 * s * s - 1.0) / 2.0);
}
}  // namespace

TEST(Gravitation, InverseSquareMagnitude) {
  const Vector3 g = inverse_square_acceleration(Vector3(kA, 0, 0), kMu);
  EXPECT_DOUBLE_EQ(g.x(), -kMu / (kA * kA));
  EXPECT_EQ(g.y(), 0.0);
}

TEST(Gravitation, J2ClosedFormOnAxes) {
  // Equator: mu/a^2 (1 + 3/2 J2); pole (r on z): mu/r^2 (1 - 3 J2 (a/r)^2).
  const Vector3 ge = j2_acceleration(Vector3(kA, 0, 0), kMu, kJ2, kA);
  EXPECT_NEAR(ge.x(), -kMu / (kA * kA) * (1.0 + 1.5 * kJ2), 1e-12);
  const double b = 6356752.314245;
  const Vector3 gp = j2_acceleration(Vector3(0, 0, b), kMu, kJ2, kA);
  EXPECT_NEAR(gp.z(), -kMu / (b * b) * (1.0 - 3.0 * kJ2 * (kA / b) * (kA / b)), 1e-12);
  EXPECT_EQ(gp.x(), 0.0);
}

TEST(Gravitation, J2ReducesToInverseSquare) {
  const Vector3 r(4.1e6, -3.3e6, 3.9e6);
  EXPECT_EQ(j2_acceleration(r, kMu, 0.0, kA), inverse_square_acceleration(r, kMu));
  // Far away the J2 term falls as (a/r)^2 relative to the central term.
  const Vector3 far = r * 1000.0;
  const double rel = (j2_acceleration(far, kMu, kJ2, kA) - inverse_square_acceleration(far, kMu)).norm() /
                     inverse_square_acceleration(far, kMu).norm();
  EXPECT_LT(rel, 3.0 * kJ2 * std::pow(kA / far.norm(), 2));
}

TEST(Gravitation, J2IsGradientOfPotential) {
  // Central differences with step d: truncation ~ g''' d^2/6 (g''' ~ 60 mu/r^5,
  // 4e-15 m/s^2 at d = 100 m), round-off ~ eps U / d (U ~ 6e7 m^2/s^2, 1.4e-10 m/s^2
  // at d = 100 m): about 1.5e-11 relative, so the 1e-9 bound leaves margin.
  for (const Vector3& r : {Vector3(6.4e6, 1.0e5, 2.0e5), Vector3(1.0e6, -2.0e6, 6.0e6), Vector3(-4.0e6, 4.0e6, -3.0e6)}) {
    const double d = 100.0;
    Vector3 grad;
    for (int k = 0; k < 3; ++k) {
      Vector3 p = r, m = r;
      p[k] += d;
      m[k] -= d;
      grad[k] = (j2_potential(p) - j2_potential(m)) / (2.0 * d);
    }
    const Vector3 g = j2_acceleration(r, kMu, kJ2, kA);
    EXPECT_LT((g - grad).norm() / g.norm(), 1e-9);
  }
}

TEST(Gravitation, DirectionVariants) {
  GravityField full, radial;
  radial.direction = GravityDirection::GeocentricRadial;
  const Vector3 r(4.5e6, 0.0, 4.5e6);  // 45 deg geocentric latitude: J2 deflects the vector most
  const Vector3 gf = full.acceleration_E(r), gr = radial.acceleration_E(r);
  EXPECT_NEAR(gf.norm(), gr.norm(), 1e-12);
  EXPECT_NEAR(gr.normalized().dot(r.normalized()), -1.0, 1e-15);
  // The full J2 vector is tilted from the radius by about 3/2 J2 (a/r)^2 sin(2 phi) ~ 1.6e-3 rad here.
  const double tilt = std::acos(-gf.normalized().dot(r.normalized()));
  EXPECT_GT(tilt, 1e-3);
  EXPECT_LT(tilt, 3e-3);
}
