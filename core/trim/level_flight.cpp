#include "core/trim/level_flight.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/scenario/choice_names.hpp"

namespace sixdof {

std::string_view trim_definition_name(TrimDefinition d) {
  switch (d) {
    case TrimDefinition::ZeroInertialRate: return "zero-inertial-rate";
    case TrimDefinition::FollowEarthCurvaturePitch: return "follow-earth-curvature-pitch";
    case TrimDefinition::HoldLocalLevel: return "hold-local-level";
  }
  return "?";
}

std::string trim_definition_names() { return choice_names(kTrimDefinitions, trim_definition_name); }

TrimDefinition trim_definition_from_name(std::string_view name) {
  for (TrimDefinition d : kTrimDefinitions)
    if (name == trim_definition_name(d)) return d;
  throw std::invalid_argument("trim definition '" + std::string(name) + "': expected " + trim_definition_names());
}

Vector3 transport_rate_N(const EarthModel& earth, const Geodetic& p, const Vector3& v_EB_N) {
  const double rn = prime_vertical_radius_m(earth, p.lat_rad) + p.h_m;
  const double rm = meridian_radius_m(earth, p.lat_rad) + p.h_m;
  return Vector3(v_EB_N.y() / rn, -v_EB_N.x() / rm, -v_EB_N.y() * std::tan(p.lat_rad) / rn);
}

Vector3 trim_body_rate_IB_B(const EarthModel& earth, const Geodetic& p, const Vector3& v_EB_N, const Matrix3& R_BN,
                            TrimDefinition definition) {
  const Matrix3 R_NE = dcm_ned_from_ecef(p.lat_rad, p.lon_rad);
  const Vector3 w_IE_B = R_BN * R_NE * earth.omega_IE_E();
  const Vector3 w_EN_B = R_BN * transport_rate_N(earth, p, v_EB_N);
  switch (definition) {
    case TrimDefinition::ZeroInertialRate: return Vector3::Zero();
    case TrimDefinition::FollowEarthCurvaturePitch: return w_IE_B + Vector3(0.0, w_EN_B.y(), 0.0);
    case TrimDefinition::HoldLocalLevel: return w_IE_B + w_EN_B;
  }
  return Vector3::Zero();
}

State13 level_flight_state(const EarthModel& earth, const Geodetic& p, const Vector3& v_EB_N,
                           const EulerAngles& attitude_BN, TrimDefinition definition) {
  // ECI and ECEF coincide at t = 0 (CASES.md §0 r15).
  const Vector3 r_E = ecef_from_geodetic(earth, p);
  const Matrix3 R_NE = dcm_ned_from_ecef(p.lat_rad, p.lon_rad);
  const Vector3 v_I = R_NE.transpose() * v_EB_N + earth.omega_IE_E().cross(r_E);
  const Matrix3 R_BN = dcm_from_euler321(attitude_BN);
  const Quaternion q_IB(Matrix3((R_BN * R_NE).transpose()));
  return pack_state(r_E, v_I, q_IB.normalized(), trim_body_rate_IB_B(earth, p, v_EB_N, R_BN, definition));
}

LevelFlightResidual level_flight_residual(const EarthModel& earth, const State13& x, const State13& xdot) {
  const Vector3 w_IE = earth.omega_IE_E();  // I = E at t = 0
  const Vector3 r = StateView::r_EB_I(x);
  const Vector3 v_rel = StateView::v_EB_I(x) - w_IE.cross(r);
  const Vector3 a_I = xdot.segment<3>(3);
  const Vector3 a_rel = a_I - 2.0 * w_IE.cross(v_rel) - w_IE.cross(w_IE.cross(r));
  const Matrix3 R_IB = StateView::q_IB(x).normalized().toRotationMatrix();
  const Vector3 w_EB_I = R_IB * StateView::w_IB_B(x) - w_IE;
  LevelFlightResidual res;
  res.dv_B_m_s2 = R_IB.transpose() * (a_rel - w_EB_I.cross(v_rel));
  res.dw_B_rad_s2 = xdot.segment<3>(10);
  return res;
}

NewtonResult solve_newton3(const std::function<Vector3(const Vector3&)>& f, Vector3 x, const Vector3& fd_step,
                           const Vector3& tolerance, int max_iterations, const Vector3& lower, const Vector3& upper) {
  auto clip = [&](const Vector3& v) { return Vector3(v.cwiseMax(lower).cwiseMin(upper)); };
  x = clip(x);
  NewtonResult out;
  Vector3 fx = f(x);
  auto done = [&](const Vector3& r) { return (r.array().abs() <= tolerance.array()).all(); };
  // Residual size relative to the tolerances, so that the components of
  // different units weigh alike in the step-halving test.
  auto size = [&](const Vector3& r) { return (r.array() / tolerance.array()).matrix().norm(); };
  for (int it = 0; it < max_iterations && !done(fx); ++it) {
    Matrix3 J;
    for (int j = 0; j < 3; ++j) {
      Vector3 xp = x, xm = x;
      xp[j] += fd_step[j];
      xm[j] -= fd_step[j];
      J.col(j) = (f(xp) - f(xm)) / (2.0 * fd_step[j]);
    }
    const Vector3 dx = J.fullPivLu().solve(-fx);
    if (!dx.allFinite()) break;
    double lambda = 1.0;
    Vector3 x_new = clip(x + dx), f_new = f(x_new);
    while (size(f_new) >= size(fx) && lambda > 1.0 / 1024.0) {
      lambda *= 0.5;
      x_new = clip(x + lambda * dx);
      f_new = f(x_new);
    }
    x = x_new;
    fx = f_new;
    out.iterations = it + 1;
  }
  out.x = x;
  out.residual = fx;
  out.converged = done(fx);
  return out;
}

}  // namespace sixdof
