#include "core/gravitation/spherical_harmonics.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace sixdof {
namespace {

constexpr int kN = SphericalHarmonicGravity::kMaxDegree + 2;  // V, W needed to degree n_max + 1
using Table = std::array<std::array<double, kN>, kN>;

// Cunningham's recursion (Montenbruck & Gill eqs. 3.29-3.31) for V_nm, W_nm,
// 0 <= m <= n <= n_top.
void solid_harmonics(const Vector3& r, double r_ref, int n_top, Table& V, Table& W) {
  const double r2 = r.squaredNorm();
  const double rho = r_ref * r_ref / r2;
  const double x0 = r.x() * r_ref / r2, y0 = r.y() * r_ref / r2, z0 = r.z() * r_ref / r2;
  V[0][0] = r_ref / std::sqrt(r2);
  W[0][0] = 0.0;
  for (int m = 0; m <= n_top; ++m) {
    if (m > 0) {  // sectorial
      const double k = 2.0 * m - 1.0;
      V[m][m] = k * (x0 * V[m - 1][m - 1] - y0 * W[m - 1][m - 1]);
      W[m][m] = k * (x0 * W[m - 1][m - 1] + y0 * V[m - 1][m - 1]);
    }
    if (m + 1 <= n_top) {
      const double k = 2.0 * m + 1.0;
      V[m + 1][m] = k * z0 * V[m][m];
      W[m + 1][m] = k * z0 * W[m][m];
    }
    for (int n = m + 2; n <= n_top; ++n) {
      const double a = (2.0 * n - 1.0) / (n - m), b = (n + m - 1.0) / (n - m);
      V[n][m] = a * z0 * V[n - 1][m] - b * rho * V[n - 2][m];
      W[n][m] = a * z0 * W[n - 1][m] - b * rho * W[n - 2][m];
    }
  }
}

double factorial_ratio(int a, int b) {  // a! / b!
  double f = 1.0;
  if (a >= b)
    for (int k = b + 1; k <= a; ++k) f *= k;
  else
    for (int k = a + 1; k <= b; ++k) f /= k;
  return f;
}

}  // namespace

SphericalHarmonicGravity::SphericalHarmonicGravity(const GravityCoefficients& g)
    : n_max_(g.max_degree()), mu_(g.mu_m3_s2()), r_ref_(g.r_ref_m()) {
  if (n_max_ > kMaxDegree) throw std::invalid_argument("spherical harmonics: degree above kMaxDegree");
  if (!(mu_ > 0.0) || !(r_ref_ > 0.0)) throw std::invalid_argument("spherical harmonics: GM and R must be positive");
  const std::size_t size = static_cast<std::size_t>(GravityCoefficients::index(n_max_, n_max_) + 1);
  c_.assign(size, 0.0);
  s_.assign(size, 0.0);
  for (int n = 0; n <= n_max_; ++n)
    for (int m = 0; m <= n; ++m) {
      // N_nm = sqrt((2 - delta_m0)(2n + 1)(n - m)!/(n + m)!): C_nm = N_nm Cbar_nm.
      const double norm = std::sqrt((m == 0 ? 1.0 : 2.0) * (2.0 * n + 1.0) * factorial_ratio(n - m, n + m));
      const auto k = static_cast<std::size_t>(GravityCoefficients::index(n, m));
      c_[k] = norm * g.C(n, m);
      s_[k] = norm * g.S(n, m);
    }
}

Vector3 SphericalHarmonicGravity::acceleration_E(const Vector3& r) const {
  Table V, W;
  solid_harmonics(r, r_ref_, n_max_ + 1, V, W);
  double ax = 0.0, ay = 0.0, az = 0.0;
  // Sum from the highest degree down: the small terms first.
  for (int n = n_max_; n >= 0; --n) {
    for (int m = n; m >= 0; --m) {
      const auto k = static_cast<std::size_t>(GravityCoefficients::index(n, m));
      const double C = c_[k], S = s_[k];
      if (C == 0.0 && S == 0.0) continue;
      if (m == 0) {
        ax -= C * V[n + 1][1];
        ay -= C * W[n + 1][1];
      } else {
        const double f = factorial_ratio(n - m + 2, n - m);  // (n-m+2)(n-m+1)
        ax += 0.5 * ((-C * V[n + 1][m + 1] - S * W[n + 1][m + 1]) + f * (C * V[n + 1][m - 1] + S * W[n + 1][m - 1]));
        ay += 0.5 * ((-C * W[n + 1][m + 1] + S * V[n + 1][m + 1]) + f * (-C * W[n + 1][m - 1] + S * V[n + 1][m - 1]));
      }
      az += (n - m + 1.0) * (-C * V[n + 1][m] - S * W[n + 1][m]);
    }
  }
  const double k = mu_ / (r_ref_ * r_ref_);
  return Vector3(k * ax, k * ay, k * az);
}

double SphericalHarmonicGravity::potential_E(const Vector3& r) const {
  Table V, W;
  solid_harmonics(r, r_ref_, n_max_, V, W);
  double u = 0.0;
  for (int n = n_max_; n >= 0; --n)
    for (int m = n; m >= 0; --m) {
      const auto k = static_cast<std::size_t>(GravityCoefficients::index(n, m));
      u += c_[k] * V[n][m] + s_[k] * W[n][m];
    }
  return mu_ / r_ref_ * u;
}

}  // namespace sixdof
