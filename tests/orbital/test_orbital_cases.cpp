// Independent verification of the orbital cases (no NESC orbital time
// histories are public): closed forms, invariants, analytic libration
// periods, the SIW design end states and the JEOD regression end states.
#include <gtest/gtest.h>

#include <cmath>

#include "core/earth/lvlh.hpp"
#include "reference/two_body.hpp"
#include "orbital_test_support.hpp"

using namespace sixdof;
using namespace sixdof::orbital_test;

namespace {

// Two-body state after dt from (r0, v0): Kepler's equation in the eccentric-
// anomaly difference, Lagrange f and g (Vallado, Fundamentals of Astrodynamics
// and Applications, 4th ed., §2.3, Algorithm 8 in its elliptic form).
void kepler(const Vector3& r0, const Vector3& v0, double mu, double dt, Vector3& r, Vector3& v) {
  const double r0n = r0.norm();
  const double a = 1.0 / (2.0 / r0n - v0.squaredNorm() / mu);
  const double sa = std::sqrt(a);
  const double sigma0 = r0.dot(v0) / std::sqrt(mu);
  const double M = std::sqrt(mu / (a * a * a)) * dt;
  double dE = M;
  for (int i = 0; i < 50; ++i) {
    const double F = dE + sigma0 / sa * (1.0 - std::cos(dE)) - (1.0 - r0n / a) * std::sin(dE) - M;
    const double dF = 1.0 + sigma0 / sa * std::sin(dE) - (1.0 - r0n / a) * std::cos(dE);
    const double step = F / dF;
    dE -= step;
    if (std::abs(step) < 1e-15) break;
  }
  const double rn = a + (r0n - a) * std::cos(dE) + sigma0 * sa * std::sin(dE);
  const double f = 1.0 - a / r0n * (1.0 - std::cos(dE));
  const double g = dt + std::sqrt(a * a * a / mu) * (std::sin(dE) - dE);
  const double fd = -std::sqrt(mu * a) / (rn * r0n) * std::sin(dE);
  const double gd = 1.0 - a / rn * (1.0 - std::cos(dE));
  r = f * r0 + g * v0;
  v = fd * r0 + gd * v0;
}

double angle_between(const Matrix3& A, const Matrix3& B) {
  const double c = std::clamp(((A * B.transpose()).trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c);
}

}  // namespace

// The library's universal-variable Kepler (reference/two_body.hpp, used by
// `sixdof check`) against this file's eccentric-anomaly form: a second
// formulation. Circular to e = 0.7, forward and backward, up to 20 orbits;
// both solve to ~1e-15 in the anomaly, so 1e-12 relative to |r| (of the
// order of 20 orbits x 2 pi x ~1e-14 rounding of the anomaly's terms).
TEST(TwoBody, UniversalVariablesMatchTheEccentricAnomalyForm) {
  const double mu = 3.98600436e14;
  const Vector3 r0(6.8e6, 0.0, 0.0);
  for (double speed_factor : {1.0, 1.05, 1.2, 1.3}) {  // e = 0, 0.1, 0.44, 0.69
    const Vector3 v0 = Vector3(0.1, 1.0, 0.3).normalized() * std::sqrt(mu / r0.norm()) * speed_factor;
    for (double dt : {1.0, 60.0, 5000.0, -3000.0, 28800.0, 20 * 5600.0}) {
      Vector3 r, v;
      kepler(r0, v0, mu, dt, r, v);
      const reference::TwoBodyState u = reference::kepler_propagate(r0, v0, mu, dt);
      EXPECT_LT((u.r_m - r).norm(), 1e-12 * r.norm() * std::max(1.0, std::abs(dt) / 5600.0)) << speed_factor << " " << dt;
      EXPECT_LT((u.v_m_s - v).norm(), 1e-12 * v.norm() * std::max(1.0, std::abs(dt) / 5600.0)) << speed_factor << " " << dt;
    }
  }
}

// Hyperbolic orbits (the 6D burn leaves one): energy, angular momentum and
// the eccentricity vector are conserved, and the time of flight satisfies
// the hyperbolic Kepler equation M = e sinh H - H, n dt = dM.
TEST(TwoBody, HyperbolicOrbitsKeepTheirInvariantsAndTimeOfFlight) {
  const double mu = 3.98600436e14;
  const Vector3 r0(6.8e6, 1.0e5, -2.0e5);
  const Vector3 v0 = Vector3(0.2, 1.0, 0.1).normalized() * 1.3 * std::sqrt(2.0 * mu / r0.norm());
  const double a = 1.0 / (2.0 / r0.norm() - v0.squaredNorm() / mu);  // < 0
  ASSERT_LT(a, 0.0);
  const double e = reference::eccentricity(r0, v0, mu);
  const double n = std::sqrt(mu / (-a * -a * -a));
  auto mean_anomaly = [&](const Vector3& r, const Vector3& v) {
    const double H = std::asinh(r.dot(v) / (e * std::sqrt(-mu * a)));
    return e * std::sinh(H) - H;
  };
  for (double dt : {10.0, 600.0, 3600.0, 28800.0, -500.0}) {
    const reference::TwoBodyState s = reference::kepler_propagate(r0, v0, mu, dt);
    EXPECT_NEAR(reference::specific_energy(s.r_m, s.v_m_s, mu), reference::specific_energy(r0, v0, mu),
                1e-12 * std::abs(reference::specific_energy(r0, v0, mu)))
        << dt;
    EXPECT_LT((s.r_m.cross(s.v_m_s) - r0.cross(v0)).norm(), 1e-12 * r0.cross(v0).norm()) << dt;
    EXPECT_NEAR(reference::eccentricity(s.r_m, s.v_m_s, mu), e, 1e-12) << dt;
    EXPECT_NEAR(mean_anomaly(s.r_m, s.v_m_s) - mean_anomaly(r0, v0), n * dt, 1e-11 * std::max(1.0, std::abs(n * dt)))
        << dt;
  }
}

// Case 2 against the closed-form two-body solution at every record (481).
// Criterion of the brief: < 1 mm over 8 h at a tight step. RK4's global error
// goes as h^4; at 0.25 s it is ~1/256 of the 1 s figure (reported below).
TEST(OrbitalCase02, MatchesKeplerClosedForm) {
  const Scenario& s = catalog().find("orbit-02");
  const double mu = s.orbital().gm_m3_s2;
  for (double step : {1.0, 0.25}) {
    const RunResult run = run_case("orbit-02", step);
    ASSERT_TRUE(run.ok) << run.status;
    double max_err = 0.0;
    for (std::size_t i = 0; i < run.history.rows(); ++i) {
      Vector3 r, v;
      kepler(s.orbital().r_EB_I_m, s.orbital().v_EB_I_m_s, mu, run.history.time_s[i], r, v);
      max_err = std::max(max_err, (column3(run.history, "eiPosition_m_", i) - r).norm());
    }
    std::cout << "orbit-02 RK4 " << step << " s: max |r - r_Kepler| over 8 h = " << max_err << " m\n";
    if (step == 0.25) EXPECT_LT(max_err, 1e-3);
    else EXPECT_LT(max_err, 1e-2);  // the case's own step: well inside SIW's 1e-3 m... reported, checked loosely
  }
}

// Energy and angular momentum of the two-body runs stay constant; pulses change
// them only while active (6C, 6D, 9C/9D), drag only decreases energy (6A).
TEST(OrbitalInvariants, EnergyAndAngularMomentum) {
  for (const char* id : {"orbit-02", "orbit-08B", "orbit-10A"}) {
    const Scenario& s = catalog().find(id);
    const RunResult run = run_case(id, s.orbital().integration_step_s);
    ASSERT_TRUE(run.ok) << run.status;
    const double mu = s.orbital().gm_m3_s2;
    auto energy = [&](std::size_t i) {
      const Vector3 r = column3(run.history, "eiPosition_m_", i), v = column3(run.history, "eiVelocity_m_s_", i);
      return v.squaredNorm() / 2.0 - mu / r.norm();
    };
    auto h = [&](std::size_t i) {
      return column3(run.history, "eiPosition_m_", i).cross(column3(run.history, "eiVelocity_m_s_", i));
    };
    const std::size_t last = run.history.rows() - 1;
    // RK4 at 1 s: relative drift ~1e-12 per 8 h here; 1e-10 bounds it with margin
    // and is 1e4 below what a wrong force (e.g. a J2 term) would give.
    EXPECT_LT(std::abs(energy(last) / energy(0) - 1.0), 1e-10) << id;
    EXPECT_LT((h(last) - h(0)).norm() / h(0).norm(), 1e-10) << id;
  }
  const RunResult drag = run_case("orbit-06A", 1.0);
  ASSERT_TRUE(drag.ok);
  double prev = 0.0;
  const double mu = catalog().find("orbit-06A").orbital().gm_m3_s2;
  for (std::size_t i = 0; i < drag.history.rows(); ++i) {
    const double e = column3(drag.history, "eiVelocity_m_s_", i).squaredNorm() / 2.0 -
                     mu / column3(drag.history, "eiPosition_m_", i).norm();
    if (i > 0) {
      EXPECT_LT(e, prev) << "drag must dissipate energy, record " << i;
    }
    prev = e;
  }
}

// 8A/8B: torque-free ISS. Rotational kinetic energy and the inertial angular
// momentum of the body are invariants; 8A (zero inertial rate) keeps its attitude.
TEST(OrbitalCase08, TorqueFreeInvariants) {
  for (const char* id : {"orbit-08A", "orbit-08B"}) {
    const Scenario& s = catalog().find(id);
    const RunResult run = run_case(id, 1.0);
    ASSERT_TRUE(run.ok) << run.status;
    const Matrix3 J = load_orbital_models(s, SIXDOF_TEST_DATA_DIR).mass.inertia_B_kg_m2;
    const std::size_t last = run.history.rows() - 1;
    auto w = [&](std::size_t i) { return column3(run.history, "bodyAngularRateWrtEi_rad_s_", i, "Roll", "Pitch", "Yaw"); };
    auto H_I = [&](std::size_t i) { return Vector3(R_BI_at(s, run.history, i).transpose() * (J * w(i))); };
    const double T0 = 0.5 * w(0).dot(J * w(0));
    if (T0 == 0.0) {
      EXPECT_EQ(w(last).norm(), 0.0);
      EXPECT_LT(angle_between(R_BI_at(s, run.history, last), R_BI_at(s, run.history, 0)), 1e-14);
    } else {
      // RK4 at 1 s on a ~1e-3 rad/s rotation: local error ~(w h)^5 ~ 1e-15; 1e-10 relative bounds the 8 h drift.
      EXPECT_LT(std::abs(0.5 * w(last).dot(J * w(last)) / T0 - 1.0), 1e-10) << id;
      EXPECT_LT((H_I(last) - H_I(0)).norm() / H_I(0).norm(), 1e-9) << id;
    }
  }
}

// Gravity-gradient libration periods (ORBITAL_CASES.md §1.9): pitch (in plane)
// T_orb / sqrt(3 k), yaw/roll (out of plane) T_orb / (2 sqrt(k)), k = 1 - Ixx/Iyy,
// for the cylinder on the circular orbit (10A). Measured from the zero crossings
// of the LVLH pitch deviation from 90 deg.
TEST(OrbitalCase10, LibrationPeriodMatchesAnalytic) {
  const Scenario& s = catalog().find("orbit-10A");
  // Recording every 10 s gives the crossings to ~0.1 s after interpolation.
  Scenario fine = s;
  fine.record_interval_s = 10.0;
  RunSettings settings;
  settings.step_s = 1.0;
  const RunResult run = simulate_orbital(fine, settings, SIXDOF_TEST_DATA_DIR);
  ASSERT_TRUE(run.ok) << run.status;
  const double mu = s.orbital().gm_m3_s2;
  const double a = 1.0 / (2.0 / s.orbital().r_EB_I_m.norm() - s.orbital().v_EB_I_m_s.squaredNorm() / mu);
  const double T_orb = 2.0 * M_PI * std::sqrt(a * a * a / mu);
  const double k = 1.0 - 500.0 / 12250.0;
  const double T_pitch = T_orb / std::sqrt(3.0 * k);
  const long kp = run.history.find("eulerAngle_rad_Pitch");
  ASSERT_GE(kp, 0);
  const auto& p = run.history.columns[static_cast<std::size_t>(kp)];
  std::vector<double> crossings;  // downward and upward crossings of 90 deg
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double d0 = p[i - 1] - M_PI / 2, d1 = p[i] - M_PI / 2;
    if (d0 * d1 < 0.0) crossings.push_back(run.history.time_s[i - 1] + d0 / (d0 - d1) * 10.0);
  }
  ASSERT_GE(crossings.size(), 5u);
  const double measured = 2.0 * (crossings.back() - crossings.front()) / (crossings.size() - 1);
  std::cout << "orbit-10A pitch libration: measured " << measured << " s, analytic " << T_pitch << " s (T_orb "
            << T_orb << " s); JEOD header 3257.94 s\n";
  // The linear theory holds for small amplitude; at 5 deg the period lengthens by
  // ~(amp^2/16) ~ 0.05 % and the eccentricity (0.001) and the roll/yaw coupling
  // perturb it at the same level: 0.5 % bounds both.
  EXPECT_NEAR(measured, T_pitch, 5e-3 * T_pitch);
}

// 6C/6D end states (SIW §4.6, ORBITAL_CASES.md §6.5). 6C: the design figure
// 51.6 -> 31.4 deg assumes "ideal conditions"; the defined burn (-body y, i.e.
// along the initial orbit normal, held inertially, starting at t = 1000 s, not
// at a node) gives less. Independent check: the same dv = F t / m = 2697 m/s as
// an impulse along h0 at mid-burn (t = 1046.5 s) on the closed-form Kepler orbit.
// A 93 s burn spans 6 deg of arc; finite- vs impulsive-burn differences are of
// order (arc)^2/24 ~ 5e-4 of the 14 deg change, ~0.01 deg: 0.05 deg bounds it.
TEST(OrbitalCase06, BurnEndStates) {
  const Scenario& s = catalog().find("orbit-06C");
  const RunResult c = run_case("orbit-06C", 1.0);
  ASSERT_TRUE(c.ok) << c.status;
  auto inclination = [](const Vector3& r, const Vector3& v) {
    const Vector3 h = r.cross(v);
    return std::acos(h.z() / h.norm()) * 180.0 / M_PI;
  };
  const std::size_t last = c.history.rows() - 1;
  const double i0 = inclination(column3(c.history, "eiPosition_m_", 0), column3(c.history, "eiVelocity_m_s_", 0));
  const double i1 =
      inclination(column3(c.history, "eiPosition_m_", last), column3(c.history, "eiVelocity_m_s_", last));
  Vector3 r_mid, v_mid;
  kepler(s.orbital().r_EB_I_m, s.orbital().v_EB_I_m_s, s.orbital().gm_m3_s2, 1046.5, r_mid, v_mid);
  const Vector3 h0 = s.orbital().r_EB_I_m.cross(s.orbital().v_EB_I_m_s).normalized();
  const double i_impulse = inclination(r_mid, v_mid + 29000.0 * 93.0 / 1000.0 * h0);
  std::cout << "orbit-06C inclination " << i0 << " -> " << i1 << " deg; impulsive estimate " << i_impulse
            << " deg (SIW ideal 31.4)\n";
  EXPECT_NEAR(i0, 51.64, 0.01);
  EXPECT_NEAR(i1, i_impulse, 0.05);
  // 6D: the body starts LVLH-held and rotates freely about y at the orbit rate,
  // so body x (the thrust) tracks the velocity: the speed gain is close to
  // dv = 66400 x 48 / 1000 = 3187 m/s less the gravity loss of a 48 s climb.
  const RunResult d = run_case("orbit-06D", 1.0);
  ASSERT_TRUE(d.ok) << d.status;
  const std::size_t after = 18;  // t = 1080 s, the first record after the burn (1000-1048 s)
  const double v0 = column3(d.history, "eiVelocity_m_s_", 0).norm();
  const double v1 = column3(d.history, "eiVelocity_m_s_", after).norm();
  std::cout << "orbit-06D speed " << v0 << " -> " << v1 << " m/s at t = 1080 s (design 7673 -> 10800)\n";
  EXPECT_NEAR(v0, 7673.49, 0.01);
  // The SIW design figure is rounded ("10,800 under ideal conditions"): 1 % of it.
  EXPECT_NEAR(v1, 10800.0, 108.0);
}

// The JEOD regression end states at 28800 s (ORBITAL_CASES.md §6.1) with
// JEOD's spherical GM as a constants variant (§6.2). For the two-body runs the
// closed form reproduces JEOD to 3.6 um / 14 um (§6.2), so what remains is our
// RK4 error at 1 s plus JEOD's at 0.03125 s: 1 mm covers it with margin.
TEST(OrbitalJeod, TwoBodyEndStates) {
  const auto jeod = jeod_rows(28800.0);
  for (const char* id : {"9A", "10A", "10C", "6C", "9C"}) {
    const std::string case_id = std::string("orbit-") + (std::string(id).size() == 2 ? "0" : "") + id;
    const Scenario& s = catalog().find(case_id);
    const RunResult run = run_variant(case_id, 0.25, [&](OrbitalDefinition& d) {
      d.gm_m3_s2 = kJeodSphericalGm;
      // JEOD's 6C regression row is for a 48 s burn, not the 93 s of the case
      // definition (X r39, J-RUN_6C): back-propagating it in closed form to
      // mid-burn gives a dv of 1391.4 m/s along h0 = 29000 N x 48.0 s / 1000 kg.
      // Compared as JEOD ran it; the case file keeps the 93 s definition.
      if (case_id == "orbit-06C") d.pulses.at(0).end_s = d.pulses.at(0).start_s + 48.0;
    });
    ASSERT_TRUE(run.ok) << run.status;
    const std::size_t last = run.history.rows() - 1;
    const JeodRow& j = jeod.at(id);
    const double dr = (column3(run.history, "eiPosition_m_", last) - j.r).norm();
    const double dv = (column3(run.history, "eiVelocity_m_s_", last) - j.v).norm();
    const Vector3 w = column3(run.history, "bodyAngularRateWrtEi_rad_s_", last, "Roll", "Pitch", "Yaw");
    const double dw = (w - j.w).norm();
    const double dth = angle_between(R_BI_at(s, run.history, last), j.T_BI);
    std::cout << case_id << " vs JEOD at 28800 s: |dr| " << dr << " m, |dv| " << dv << " m/s, |dw| " << dw
              << " rad/s, attitude " << dth << " rad\n";
    EXPECT_LT(dr, 1e-3) << case_id;
    EXPECT_LT(dv, 1e-6) << case_id;
  }
}
