#include "reference/two_body.hpp"

#include <cmath>
#include <stdexcept>

namespace sixdof::reference {

namespace {

// Stumpff functions c2(psi) = (1 - cos sqrt(psi)) / psi and
// c3(psi) = (sqrt(psi) - sin sqrt(psi)) / sqrt(psi)^3, continued to psi < 0
// with cosh and sinh; near 0 by their series (the closed forms cancel).
double stumpff_c2(double psi) {
  if (psi > 1e-4) return (1.0 - std::cos(std::sqrt(psi))) / psi;
  if (psi < -1e-4) return (1.0 - std::cosh(std::sqrt(-psi))) / psi;
  return 0.5 - psi / 24.0 + psi * psi / 720.0 - psi * psi * psi / 40320.0;
}
double stumpff_c3(double psi) {
  if (psi > 1e-4) {
    const double s = std::sqrt(psi);
    return (s - std::sin(s)) / (s * s * s);
  }
  if (psi < -1e-4) {
    const double s = std::sqrt(-psi);
    return (std::sinh(s) - s) / (s * s * s);
  }
  return 1.0 / 6.0 - psi / 120.0 + psi * psi / 5040.0 - psi * psi * psi / 362880.0;
}

}  // namespace

TwoBodyState kepler_propagate(const Vector3& r0_m, const Vector3& v0_m_s, double gm_m3_s2, double dt_s) {
  if (dt_s == 0.0) return {r0_m, v0_m_s};
  const double r0 = r0_m.norm();
  const double sqrt_mu = std::sqrt(gm_m3_s2);
  const double alpha = 2.0 / r0 - v0_m_s.squaredNorm() / gm_m3_s2;  // 1/a; < 0 hyperbolic
  const double rv = r0_m.dot(v0_m_s) / sqrt_mu;
  double chi = 0.0;  // the universal anomaly
  if (alpha > 1e-12 / r0) {
    chi = sqrt_mu * dt_s * alpha;
  } else if (alpha < -1e-12 / r0) {
    const double a = 1.0 / alpha;
    const double sign = dt_s > 0.0 ? 1.0 : -1.0;
    chi = sign * std::sqrt(-a) *
          std::log(-2.0 * gm_m3_s2 * alpha * dt_s /
                   (r0_m.dot(v0_m_s) + sign * std::sqrt(-gm_m3_s2 * a) * (1.0 - r0 * alpha)));
  } else {  // near-parabolic: the first-order guess; Newton converges from it
    chi = sqrt_mu * dt_s / r0;
  }
  double r = r0, c2 = 0.5, c3 = 1.0 / 6.0, psi = 0.0;
  for (int i = 0; i < 100; ++i) {
    psi = chi * chi * alpha;
    c2 = stumpff_c2(psi);
    c3 = stumpff_c3(psi);
    r = chi * chi * c2 + rv * chi * (1.0 - psi * c3) + r0 * (1.0 - psi * c2);
    const double step = (sqrt_mu * dt_s - chi * chi * chi * c3 - rv * chi * chi * c2 - r0 * chi * (1.0 - psi * c3)) / r;
    chi += step;
    if (std::abs(step) <= 4e-16 * std::abs(chi)) break;
  }
  psi = chi * chi * alpha;
  c2 = stumpff_c2(psi);
  c3 = stumpff_c3(psi);
  r = chi * chi * c2 + rv * chi * (1.0 - psi * c3) + r0 * (1.0 - psi * c2);
  const double f = 1.0 - chi * chi / r0 * c2;
  const double g = dt_s - chi * chi * chi / sqrt_mu * c3;
  const double f_dot = sqrt_mu / (r * r0) * chi * (psi * c3 - 1.0);
  const double g_dot = 1.0 - chi * chi / r * c2;
  return {f * r0_m + g * v0_m_s, f_dot * r0_m + g_dot * v0_m_s};
}

double specific_energy(const Vector3& r_m, const Vector3& v_m_s, double gm_m3_s2) {
  return 0.5 * v_m_s.squaredNorm() - gm_m3_s2 / r_m.norm();
}

double eccentricity(const Vector3& r_m, const Vector3& v_m_s, double gm_m3_s2) {
  return ((v_m_s.squaredNorm() - gm_m3_s2 / r_m.norm()) * r_m - r_m.dot(v_m_s) * v_m_s).norm() / gm_m3_s2;
}

double inclination_rad(const Vector3& r_m, const Vector3& v_m_s) {
  const Vector3 h = r_m.cross(v_m_s);
  return std::acos(h.z() / h.norm());
}

}  // namespace sixdof::reference
