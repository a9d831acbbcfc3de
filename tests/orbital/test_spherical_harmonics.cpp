// GEM-T1 spherical harmonics against independent formulations: finite
// differences of the potential computed from a separate Legendre recursion,
// and the (2,0) truncation against the J2 model. Plus the coefficient reader's
// errors.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/gravitation/gravitation.hpp"
#include "core/gravitation/gravity_coefficients.hpp"
#include "core/gravitation/spherical_harmonics.hpp"

using namespace sixdof;

namespace {

const char* kFile = SIXDOF_TEST_DATA_DIR "/models/gravity/sphericalHarmonicGravityCoeffs_GEMT1_NESC_Table74.txt";
constexpr double kMu = 3.98600436e14, kR = 6378137.0;  // GEM-T1 (ORBITAL_CASES.md §8a)

// Potential from fully normalised associated Legendre functions of sin(phi) by
// the standard forward column recursion (Holmes & Featherstone 2002, eqs.
// 11-13, without their scaling) and explicit cos/sin(m lambda): a formulation
// that shares nothing with Cunningham's V/W recursion.
double potential_legendre(const GravityCoefficients& g, const Vector3& r) {
  const double rn = r.norm();
  const double t = r.z() / rn, u = std::sqrt(1.0 - t * t);
  const double lon = std::atan2(r.y(), r.x());
  const int N = g.max_degree();
  std::vector<std::vector<double>> P(N + 1, std::vector<double>(N + 1, 0.0));
  P[0][0] = 1.0;
  for (int m = 1; m <= N; ++m) P[m][m] = u * std::sqrt((2.0 * m + 1.0) / (2.0 * m)) * P[m - 1][m - 1] * (m == 1 ? std::sqrt(2.0) : 1.0);
  for (int m = 0; m <= N; ++m)
    for (int n = m + 1; n <= N; ++n) {
      const double a = std::sqrt((2.0 * n - 1.0) * (2.0 * n + 1.0) / ((n - m) * (n + m)));
      const double b = std::sqrt((2.0 * n + 1.0) * (n + m - 1.0) * (n - m - 1.0) / ((n - m) * (n + m) * (2.0 * n - 3.0)));
      P[n][m] = a * t * P[n - 1][m] - (n - m >= 2 ? b * P[n - 2][m] : 0.0);
    }
  double sum = 0.0;
  for (int n = 0; n <= N; ++n) {
    double sn = 0.0;
    for (int m = 0; m <= n; ++m) sn += P[n][m] * (g.C(n, m) * std::cos(m * lon) + g.S(n, m) * std::sin(m * lon));
    sum += std::pow(kR / rn, n) * sn;
  }
  return kMu / rn * sum;
}

}  // namespace

TEST(SphericalHarmonics, AccelerationIsTheGradientOfAnIndependentPotential) {
  const GravityCoefficients g = read_gravity_coefficients(kFile, 8, kMu, kR);
  const SphericalHarmonicGravity field(g);
  // Points at ISS altitude at several latitudes, one near the pole.
  for (const Vector3& r : {Vector3(-4292653.41, 955168.47, 5139356.57), Vector3(6778137.0, 10.0, -20.0),
                           Vector3(1.0e6, -3.0e6, -5.9e6), Vector3(1000.0, 2000.0, 6.75e6)}) {
    // The two potentials agree to rounding (1e-15 relative of ~6e7 m^2/s^2).
    EXPECT_NEAR(field.potential_E(r), potential_legendre(g, r), 1e-13 * field.potential_E(r));
    // Fourth-order central differences, h = 50 m: truncation h^4/30 |U^(5)| ~
    // 1e-16 m/s^2 and rounding ~ eps U / h ~ 3e-10 m/s^2, i.e. ~3e-11 of |g|:
    // 1e-9 relative (the brief's figure) holds with margin.
    const double h = 50.0;
    Vector3 fd;
    for (int i = 0; i < 3; ++i) {
      Vector3 e = Vector3::Zero();
      e[i] = h;
      fd[i] = (-potential_legendre(g, r + 2 * e) + 8 * potential_legendre(g, r + e) - 8 * potential_legendre(g, r - e) +
               potential_legendre(g, r - 2 * e)) / (12 * h);
    }
    const Vector3 a = field.acceleration_E(r);
    EXPECT_LT((a - fd).norm() / a.norm(), 1e-9) << "r = " << r.transpose() << "\n" << (a - fd).transpose();
    // The non-central part alone (~1e-2 m/s^2) to 1e-6 of itself: the same
    // absolute figure, so the harmonics themselves are checked, not just GM/r^2.
    const Vector3 pert = a - inverse_square_acceleration(r, kMu);
    const Vector3 pert_fd = fd - inverse_square_acceleration(r, kMu);
    EXPECT_LT((pert - pert_fd).norm() / pert.norm(), 1e-6);
  }
}

TEST(SphericalHarmonics, DegreeTwoZonalTruncationEqualsJ2Model) {
  const GravityCoefficients full = read_gravity_coefficients(kFile, 2, kMu, kR);
  GravityCoefficients zonal(2, kMu, kR);
  zonal.set(2, 0, full.C(2, 0), 0.0);
  const SphericalHarmonicGravity field(zonal);
  const double j2 = -full.C(2, 0) * std::sqrt(5.0);  // un-normalised J2 = 1.0826e-3
  EXPECT_NEAR(j2, 1.0826258e-3, 1e-9);
  for (const Vector3& r : {Vector3(-4292653.41, 955168.47, 5139356.57), Vector3(7.0e6, 0.0, 0.0),
                           Vector3(0.0, 10.0, 6.9e6), Vector3(3.0e6, 4.0e6, -4.0e6)}) {
    const Vector3 a = field.acceleration_E(r), b = j2_acceleration(r, kMu, j2, kR);
    // Same field, two closed forms: agreement to a few ulps of |g| (1e-14 relative).
    EXPECT_LT((a - b).norm() / b.norm(), 1e-14) << r.transpose();
  }
}

TEST(GravityCoefficientFile, MalformedInputNamesFileAndLine) {
  const std::string path = ::testing::TempDir() + "/bad_gravity.txt";
  {
    std::ofstream out(path);
    out << "# test\nDegree\tOrder\tC\tS\n2\t0\t-4.8E-04\t0\n2\t1\tabc\t0\n";
  }
  try {
    read_gravity_coefficients(path, 2, kMu, kR);
    FAIL() << "expected GravityFileError";
  } catch (const GravityFileError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":4:"), std::string::npos) << e.what();
  }
  {
    std::ofstream out(path);
    out << "Degree Order C S\n2 0 -4.8E-04 0\n2 1 0 0\n";  // (2,2) missing
  }
  EXPECT_THROW(read_gravity_coefficients(path, 2, kMu, kR), GravityFileError);
  EXPECT_THROW(read_gravity_coefficients("/nonexistent/gravity.txt", 2, kMu, kR), GravityFileError);
}
