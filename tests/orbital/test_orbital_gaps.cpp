// Case-specific independent checks of the orbital cases that had none beyond
// running (issue 6, docs/orbital.md): 1 (planetary constants against the case
// definition and the published WGS-84 derived values), 3A (Jacobi integral in
// the rotating Earth frame), 4 and 7B (third-body energy budget with Battin's
// f(q) form of the perturbation; ERFA Sun/Moon against a low-precision
// almanac), 9D (angular-impulse and work balance of the pulses; its rotation
// is 9B's), 10B/10D (gravity-gradient torque against the derivative of
// MacCullagh's potential; rotational-energy budget).
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>

#include "orbital_test_support.hpp"

using namespace sixdof;
using namespace sixdof::orbital_test;

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kArcsec = kDeg / 3600.0;

// Case `id` over [0, duration_s] recorded every record_s, RK4 at step_s, with
// the definition edited by `edit`.
template <class Edit>
RunResult run_span(const std::string& id, double step_s, double duration_s, double record_s, Edit edit) {
  Scenario s = catalog().find(id);
  auto def = std::make_shared<OrbitalDefinition>(s.orbital());
  edit(*def);
  s.kind = Orbital{def};
  s.duration_s = duration_s;
  s.record_interval_s = record_s;
  RunSettings settings;
  settings.step_s = step_s;
  return simulate_orbital(s, settings, SIXDOF_TEST_DATA_DIR);
}
RunResult run_span(const std::string& id, double step_s, double duration_s, double record_s) {
  return run_span(id, step_s, duration_s, record_s, [](OrbitalDefinition&) {});
}

Vector3 r_at(const TimeHistory& h, std::size_t i) { return column3(h, "eiPosition_m_", i); }
Vector3 v_at(const TimeHistory& h, std::size_t i) { return column3(h, "eiVelocity_m_s_", i); }
Vector3 w_at(const TimeHistory& h, std::size_t i) {
  return column3(h, "bodyAngularRateWrtEi_rad_s_", i, "Roll", "Pitch", "Yaw");
}

// Inertial angular velocity of the Earth-fixed frame E, J2000 axes, from a
// central difference of R_EI (x_I = R_EI^T x_E for a point fixed in E, so
// [w_I x] = -R_EI^T dR_EI/dt). The 1 s half-width: truncation ~ w^2 d^2 / 6 ~
// 1e-9 relative of the spin, rounding ~ 1e-16 / 1 s; both far below the
// ~1e-11 rad/s precession-nutation rates this is used to resolve.
Vector3 earth_rate_I(const EarthOrientation& eo, double t) {
  const double d = 1.0;
  const Matrix3 W = -eo.R_EI(t).transpose() * (eo.R_EI(t + d) - eo.R_EI(t - d)) / (2.0 * d);
  return Vector3(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) / 2.0;
}

// Third-body perturbation in Battin's form (Battin, An Introduction to the
// Mathematics and Methods of Astrodynamics, 1999, §8.4): with s the body P
// from the Earth and d = s - r,
//   a = -GM_P / |d|^3 (r + f(q) s),  q = r.(r - 2 s) / s^2,
//   f(q) = q (3 + 3q + q^2) / (1 + (1 + q)^(3/2))   (= |d|^3/|s|^3 - 1)
// which avoids the cancellation of the direct difference the core uses
// (core/gravitation/third_body.cpp): an independent formulation.
Vector3 battin_third_body(const Vector3& r, const Vector3& s, double mu) {
  const double q = r.dot(r - 2.0 * s) / s.squaredNorm();
  const double f = q * (3.0 + 3.0 * q + q * q) / (1.0 + std::pow(1.0 + q, 1.5));
  const double d = (s - r).norm();
  return -mu / (d * d * d) * (r + f * s);
}

// Sum of the Sun and Moon perturbations of case definition d at record i.
Vector3 third_body_at(const OrbitalDefinition& d, const OrbitalFlight& flight, const Ephemeris& eph, double t,
                      const Vector3& r) {
  const JulianDate tdb = flight.earth_orientation().time().tdb(t);
  Vector3 a = Vector3::Zero();
  if (d.sun_gravity) a += battin_third_body(r, eph.r_ES_I(tdb), d.sun_gm_m3_s2);
  if (d.moon_gravity) a += battin_third_body(r, eph.r_EM_I(tdb), d.moon_gm_m3_s2);
  return a;
}

// Ecliptic (J2000) to equatorial J2000: rotation about x by the J2000
// obliquity 23.43929111 deg.
Vector3 equatorial_from_ecliptic(double lon, double lat, double dist) {
  const double eps = 23.43929111 * kDeg;
  const Vector3 e(dist * std::cos(lat) * std::cos(lon), dist * std::cos(lat) * std::sin(lon), dist * std::sin(lat));
  return Vector3(e.x(), std::cos(eps) * e.y() - std::sin(eps) * e.z(), std::sin(eps) * e.y() + std::cos(eps) * e.z());
}

// Low-precision Sun and Moon, mean ecliptic and equinox J2000 (Montenbruck &
// Gill, Satellite Orbits, 2000, §3.3.2, eqs. 3.43-3.49); T in Julian
// centuries of TT from J2000.
Vector3 almanac_sun_I(double T) {
  const double M = (357.5256 + 35999.049 * T) * kDeg;
  const double lon = (282.9400) * kDeg + M + (6892.0 * std::sin(M) + 72.0 * std::sin(2.0 * M)) * kArcsec;
  const double dist = (149.619 - 2.499 * std::cos(M) - 0.021 * std::cos(2.0 * M)) * 1e9;
  return equatorial_from_ecliptic(lon, 0.0, dist);
}
Vector3 almanac_moon_I(double T) {
  const double L0 = (218.31617 + 481267.88088 * T - 1.3972 * T) * kDeg;
  const double l = (134.96292 + 477198.86753 * T) * kDeg, lp = (357.52543 + 35999.04944 * T) * kDeg;
  const double F = (93.27283 + 483202.01873 * T) * kDeg, D = (297.85027 + 445267.11135 * T) * kDeg;
  const double lon =
      L0 + kArcsec * (22640 * std::sin(l) + 769 * std::sin(2 * l) - 4586 * std::sin(l - 2 * D) +
                      2370 * std::sin(2 * D) - 668 * std::sin(lp) - 412 * std::sin(2 * F) -
                      212 * std::sin(2 * l - 2 * D) - 206 * std::sin(l + lp - 2 * D) + 192 * std::sin(l + 2 * D) -
                      165 * std::sin(lp - 2 * D) + 148 * std::sin(l - lp) - 125 * std::sin(D) -
                      110 * std::sin(l + lp) - 55 * std::sin(2 * F - 2 * D));
  const double lat =
      kArcsec * (18520 * std::sin(F + lon - L0 + kArcsec * (412 * std::sin(2 * F) + 541 * std::sin(lp))) -
                 526 * std::sin(F - 2 * D) + 44 * std::sin(l + F - 2 * D) - 31 * std::sin(-l + F - 2 * D) -
                 25 * std::sin(-2 * l + F) - 23 * std::sin(lp + F - 2 * D) + 21 * std::sin(-l + F) +
                 11 * std::sin(-lp + F - 2 * D));
  const double dist = 1e3 * (385000 - 20905 * std::cos(l) - 3699 * std::cos(2 * D - l) - 2956 * std::cos(2 * D) -
                             570 * std::cos(2 * l) + 246 * std::cos(2 * l - 2 * D) - 205 * std::cos(lp - 2 * D) -
                             171 * std::cos(l + 2 * D) - 152 * std::cos(l + lp - 2 * D));
  return equatorial_from_ecliptic(lon, lat, dist);
}

}  // namespace

// Case 1 ("Earth Modeling Parameters", JEOD RUN_1): every logged constant,
// at the first and the last record, equals (a) the case-definition values of
// ORBITAL_CASES.md §1.3, typed here from that table (GM, radii, rotation rate,
// Sun/Moon GM: exact, decimal literals parsed both sides), and (b) for the
// derived ones the published WGS-84 values (NIMA TR8350.2, 3rd ed., Table 3.3:
// b = 6356752.3142 m, e^2 = 6.69437999014e-3, e = 8.1819190842622e-2), to half
// a unit of their last printed digit (e: one unit; the exact sqrt(f (2 - f))
// is 8.18191908426214957e-2, which the table prints rounded up). The SIW asks for the constants at the
// start and the end of the run: they must be bitwise the same.
TEST(OrbitalCase01, LoggedConstantsMatchTheDefinition) {
  const RunResult run = run_case("orbit-01", 1.0);
  ASSERT_TRUE(run.ok) << run.status;
  const TimeHistory& h = run.history;
  ASSERT_GE(h.rows(), 2u);
  struct Expect { const char* name; double value, tol; };
  const Expect ex[] = {{"gm_m3_s2", 3.98600436e14, 0.0},
                       {"equatorial_radius_m", 6378137.0, 0.0},
                       {"inverse_flattening", 298.257223563, 0.0},
                       {"flattening", 1.0 / 298.257223563, 0.0},
                       {"earth_rotation_rate_rad_s", 7.292115146706388e-5, 0.0},
                       {"gravity_radius_m", 6378137.0, 0.0},
                       {"sun_gm_m3_s2", 1.32712440e20, 0.0},
                       {"moon_gm_m3_s2", 4902.801076e9, 1e-16 * 4902.801076e9},  // product of two literals
                       {"polar_radius_m", 6356752.3142, 0.5e-4},
                       {"eccentricity_squared", 6.69437999014e-3, 0.5e-14},
                       {"eccentricity", 8.1819190842622e-2, 1e-15}};
  const std::size_t last = h.rows() - 1;
  for (const Expect& e : ex) {
    const long k = h.find(e.name);
    ASSERT_GE(k, 0) << e.name;
    const auto& c = h.columns[static_cast<std::size_t>(k)];
    std::cout << "orbit-01 " << e.name << " = " << std::setprecision(16) << c[0] << std::setprecision(6) << "\n";
    EXPECT_NEAR(c[0], e.value, e.tol) << e.name;
    EXPECT_EQ(c[0], c[last]) << e.name;
  }
  // The trajectory is case 2's: the recorded GM is the one that moved it
  // (vis-viva semi-major axis from the recorded state with the logged GM).
  const long ka = h.find("semiMajorAxis_m");
  ASSERT_GE(ka, 0);
  const double a = 1.0 / (2.0 / r_at(h, last).norm() - v_at(h, last).squaredNorm() / 3.98600436e14);
  EXPECT_NEAR(h.columns[static_cast<std::size_t>(ka)][last], a, 1e-6);
}

// 3A (GEM-T1 4x4, no third bodies). The field is stationary in the
// Earth-fixed frame E, so for a frame spinning uniformly at w0 the Jacobi
// integral C = 1/2 |v|^2 - U(R_EI r) - w0 . (r x v) (inertial r, v; the
// energy in the rotating frame, Hill/Jacobi) is conserved. The case's E does
// not spin uniformly: precession, nutation and the equation of the equinoxes
// add ~1e-11 rad/s to its rotation vector w(t). Exactly (derivation in
// docs/orbital.md): dC/dt = (w(t) - w0) . (r x g), g the Earth's field; the
// test integrates that correction independently (Simpson on the records,
// w(t) from central differences of R_EI) and reports its bound
// int |w - w0| |r x g| dt. What remains is RK4's error at 1 s
// (OrbitalInvariants: < 1e-12 relative in energy over 8 h; 1e-11 |C| bounds
// it: 3e-4 J/kg). The measured correction, 1.5e-3 J/kg, is 5x that bound, so
// the check resolves the precession-nutation term itself; a field evaluated in
// a frame off by 1e-6 rad in longitude (tesseral potential ~60 J/kg x m x
// 1e-6) or held inertially (~10 J/kg over 8 h) fails by far.
TEST(OrbitalCase03A, JacobiIntegralInTheRotatingEarthFrame) {
  const Scenario& s = catalog().find("orbit-03A");
  const OrbitalDefinition& d = s.orbital();
  const RunResult run = run_span("orbit-03A", 1.0, 28800.0, 60.0);
  ASSERT_TRUE(run.ok) << run.status;
  const TimeHistory& h = run.history;
  const OrbitalModels models = load_orbital_models(s, SIXDOF_TEST_DATA_DIR);
  const OrbitalFlight flight(d, models);
  const EarthOrientation& eo = flight.earth_orientation();
  const Vector3 w0 = earth_rate_I(eo, 0.0);
  std::vector<double> corr(h.rows()), bound(h.rows());
  std::vector<double> C(h.rows());
  for (std::size_t i = 0; i < h.rows(); ++i) {
    const double t = h.time_s[i];
    const Vector3 r = r_at(h, i), v = v_at(h, i), g = column3(h, "eiGravitation_m_s2_", i);
    const double U = models.harmonics->potential_E(eo.R_EI(t) * r);
    C[i] = 0.5 * v.squaredNorm() - U - w0.dot(r.cross(v));
    const Vector3 dw = earth_rate_I(eo, t) - w0;
    corr[i] = dw.dot(r.cross(g));
    bound[i] = dw.norm() * r.cross(g).norm();
  }
  const std::size_t last = h.rows() - 1;
  const double dt = h.time_s[1] - h.time_s[0];
  const double dC = C[last] - C[0], dC_pred = simpson(corr, dt, 0, last), B = simpson(bound, dt, 0, last);
  double max_dw = 0.0;
  for (std::size_t i = 0; i < h.rows(); ++i) max_dw = std::max(max_dw, (earth_rate_I(eo, h.time_s[i]) - w0).norm());
  std::cout << "orbit-03A Jacobi C " << C[0] << " J/kg: 8 h change " << dC << " J/kg, predicted from the"
            << " non-uniform rotation " << dC_pred << " (bound " << B << ", max |w - w0| " << max_dw
            << " rad/s); residual " << dC - dC_pred << " J/kg (" << (dC - dC_pred) / std::abs(C[0]) << " of C)\n";
  EXPECT_LT(std::abs(dC - dC_pred), 1e-11 * std::abs(C[0]));
  EXPECT_LT(std::abs(dC), B + 1e-11 * std::abs(C[0]));
}

// ERFA's Sun and Moon (eraEpv00, eraMoon98: the ephemeris of cases 4, 7x,
// Full) against the low-precision almanac of Montenbruck & Gill §3.3.2 at the
// epoch and 8 h later. The almanac's own error sets the bound: Sun, the
// omitted planetary terms (< 20") and the Earth-Moon barycentre offset (6.4")
// -> 0.01 deg, plus the almanac's fixed perihelion (it advances mean longitude
// and anomaly at the same 35999.049 deg/cy, the J2000-referred longitude of
// perihelion moves 0.3236 deg/cy: 0.0255 deg at T = 0.079), distance to its 1e6 km x 3-decimal rounding and the barycentre
// offset -> 1e-4 relative; Moon, the omitted ELP terms (< 0.03 deg in
// longitude, ~100 km in distance; M&G quote "several arcminutes") -> 0.1 deg
// and 500 km. A wrong time scale (a day off moves the Moon 13 deg), unit (au),
// frame (ecliptic vs equatorial: 23 deg) or sign fails by far.
TEST(OrbitalThirdBody, ErfaSunMoonMatchAlmanac) {
  const OrbitalDefinition& d = catalog().find("orbit-04").orbital();
  const OrbitalModels models = load_orbital_models(catalog().find("orbit-04"), SIXDOF_TEST_DATA_DIR);
  ASSERT_TRUE(models.ephemeris);
  const OrbitalFlight flight(d, models);
  for (double t : {0.0, 28800.0}) {
    const JulianDate tt = flight.earth_orientation().time().tt(t);
    const double T = tt.days_since(2451545.0) / 36525.0;
    const Vector3 sun = models.ephemeris->r_ES_I(tt), moon = models.ephemeris->r_EM_I(tt);
    const Vector3 sun_a = almanac_sun_I(T), moon_a = almanac_moon_I(T);
    const double sun_ang = std::acos(std::min(1.0, sun.normalized().dot(sun_a.normalized()))) / kDeg;
    const double moon_ang = std::acos(std::min(1.0, moon.normalized().dot(moon_a.normalized()))) / kDeg;
    std::cout << "t = " << t << " s: Sun ERFA vs almanac " << sun_ang << " deg, distance "
              << sun.norm() / sun_a.norm() - 1.0 << " rel.; Moon " << moon_ang << " deg, distance "
              << (moon.norm() - moon_a.norm()) / 1e3 << " km\n";
    EXPECT_LT(sun_ang, 0.01 + 0.3236 * std::abs(T));
    EXPECT_LT(std::abs(sun.norm() / sun_a.norm() - 1.0), 1e-4);
    EXPECT_LT(moon_ang, 0.1);
    EXPECT_LT(std::abs(moon.norm() - moon_a.norm()), 500e3);
  }
}

// 4 (inverse square + Sun + Moon) and 7B (GEM-T1 8x8 + Sun + Moon): the
// recorded perturbation (eiAccel - eiGravitation, no drag or pulses) equals
// Battin's form at every record, and the orbital energy budget closes:
//   4:  d/dt (1/2 v^2 - GM/r) = a_3b . v
//   7B: d/dt C = a_3b . (v - w0 x r) + (w - w0) . (r x g)   (C as for 3A)
// integrated independently over 2 h (Simpson on 20 s records: the integrand's highest
// significant frequency ~2n gives (2 n h)^4 / 180 ~ 2e-8 relative; reported).
// Bound: RK4's energy error at 1 s (< 1e-12 relative over 8 h measured on
// two-body runs), 1e-11 |E| plus the Simpson estimate |S_h - S_2h| / 15 x 10.
// A wrong GM of the third body, a missing indirect term (a ~ GM_P / s^2:
// 6e-3 m/s2 for the Sun, 40x the tide), a wrong time scale or sign moves the
// budget by orders of magnitude more.
TEST(OrbitalThirdBody, EnergyBudgetMatchesIntegratedThirdBodyPower) {
  for (const char* id : {"orbit-04", "orbit-07B"}) {
    const Scenario& s = catalog().find(id);
    const OrbitalDefinition& d = s.orbital();
    ASSERT_TRUE(d.sun_gravity && d.moon_gravity) << id;
    // 2 h (1.3 orbits) instead of 8: the budget holds over any span, and the
    // two ERFA series at every derivative call dominate the test time.
    const RunResult run = run_span(id, 1.0, 7200.0, 20.0);
    ASSERT_TRUE(run.ok) << run.status;
    const TimeHistory& h = run.history;
    const OrbitalModels models = load_orbital_models(s, SIXDOF_TEST_DATA_DIR);
    const OrbitalFlight flight(d, models);
    const EarthOrientation& eo = flight.earth_orientation();
    const Vector3 w0 = models.harmonics ? earth_rate_I(eo, 0.0) : Vector3::Zero();
    std::vector<double> C(h.rows()), P(h.rows());
    double max_a_err = 0.0, max_a = 0.0;
    for (std::size_t i = 0; i < h.rows(); ++i) {
      const double t = h.time_s[i];
      const Vector3 r = r_at(h, i), v = v_at(h, i), g = column3(h, "eiGravitation_m_s2_", i);
      const Vector3 a3 = third_body_at(d, flight, *models.ephemeris, t, r);
      const Vector3 a3_rec = column3(h, "eiAccel_m_s2_", i) - g;
      max_a_err = std::max(max_a_err, (a3_rec - a3).norm());
      max_a = std::max(max_a, a3.norm());
      const double U = models.harmonics ? models.harmonics->potential_E(eo.R_EI(t) * r) : d.gm_m3_s2 / r.norm();
      C[i] = 0.5 * v.squaredNorm() - U - w0.dot(r.cross(v));
      P[i] = a3.dot(v - w0.cross(r));
      if (models.harmonics) P[i] += (earth_rate_I(eo, t) - w0).dot(r.cross(g));
    }
    const std::size_t last = h.rows() - 1;
    const double dt = h.time_s[1] - h.time_s[0];
    ASSERT_EQ(last % 4, 0u);
    const double W = simpson(P, dt, 0, last);
    std::vector<double> P2;
    for (std::size_t i = 0; i <= last; i += 2) P2.push_back(P[i]);
    const double simpson_err = std::abs(W - simpson(P2, 2.0 * dt, 0, P2.size() - 1)) / 15.0;
    const double dC = C[last] - C[0];
    double max_P = 0.0;
    for (double p : P) max_P = std::max(max_P, std::abs(p));
    std::cout << id << ": max |a_3b| " << max_a << " m/s2, recorded vs Battin max " << max_a_err
              << " m/s2; 2 h energy change " << dC << " J/kg, integrated third-body power " << W << " (residual "
              << dC - W << ", Simpson estimate " << simpson_err << ", max |P| " << max_P << " W/kg)\n";
    // Subtracting two recorded components of ~8.7 m/s2 leaves ~4 ulp (8e-15 m/s2) per axis.
    EXPECT_LT(max_a_err, 8.0 * std::numeric_limits<double>::epsilon() * 9.0 * std::sqrt(3.0)) << id;
    EXPECT_LT(std::abs(dC - W), 1e-11 * std::abs(C[0]) + 10.0 * simpson_err) << id;
    EXPECT_GT(max_P * 7200.0, 1e3 * (1e-11 * std::abs(C[0]))) << id;  // the budget is not trivially small
  }
}

// 9D (ISS, LVLH-held start, 10 N m body-x torque and 10 N body-x force
// through the CM, 1000-2000 s). (1) A force through the CM cannot turn the
// body: the rotation equals 9B's (same torque, no force; JEOD-verified in
// OrbitalJeod.MetAndTorqueCaseEndStates) bit for bit at every record over
// 8 h (identical arithmetic). (2) Angular-impulse balance: the inertial
// angular momentum H_I = R_BI^T J w is constant outside the pulse, and across
// it changes by int R_BI^T tau_B dt (Simpson on 20 s records; w h = 0.02
// gives ~1e-9 relative); a pulse edge one 1 s step late changes it by 1e-3
// relative. (3) Work balance: the specific energy changes by
// int (R_BI^T F_B / m) . v dt over the pulse, constant outside it (RK4 at 1 s:
// 1e-10 |E| as OrbitalInvariants).
TEST(OrbitalCase09D, PulseImpulseAndWorkBalance) {
  const Scenario& s = catalog().find("orbit-09D");
  const OrbitalDefinition& d = s.orbital();
  const RunResult run = run_span("orbit-09D", 1.0, 28800.0, 20.0);
  ASSERT_TRUE(run.ok) << run.status;
  const RunResult b = run_span("orbit-09B", 1.0, 28800.0, 20.0);
  ASSERT_TRUE(b.ok) << b.status;
  const TimeHistory& h = run.history;
  double max_dw = 0.0, max_dR = 0.0;
  for (std::size_t i = 0; i < h.rows(); ++i) {
    max_dw = std::max(max_dw, (w_at(h, i) - w_at(b.history, i)).norm());
    max_dR = std::max(max_dR, (R_BI_at(s, h, i) - R_BI_at(s, b.history, i)).norm());
  }
  EXPECT_EQ(max_dw, 0.0);
  EXPECT_EQ(max_dR, 0.0);

  const MassProperties mass = load_orbital_models(s, SIXDOF_TEST_DATA_DIR).mass;
  const Matrix3 J = mass.inertia_B_kg_m2;
  const double m = mass.mass_kg;
  Vector3 tau_B = Vector3::Zero(), F_B = Vector3::Zero();
  for (const BodyPulse& p : d.pulses) (p.kind == BodyPulse::Kind::Torque ? tau_B : F_B) = p.vector_B;
  ASSERT_GT(tau_B.norm(), 0.0);
  ASSERT_GT(F_B.norm(), 0.0);
  const double dt = h.time_s[1] - h.time_s[0];
  const std::size_t i_on = static_cast<std::size_t>(1000.0 / dt), i_off = static_cast<std::size_t>(2000.0 / dt);
  ASSERT_EQ(h.time_s[i_on], 1000.0);
  ASSERT_EQ(h.time_s[i_off], 2000.0);
  std::vector<double> tx(h.rows()), ty(h.rows()), tz(h.rows()), P(h.rows()), E(h.rows());
  std::vector<Vector3> H(h.rows());
  for (std::size_t i = 0; i < h.rows(); ++i) {
    const Matrix3 R_IB = R_BI_at(s, h, i).transpose();
    H[i] = R_IB * (J * w_at(h, i));
    const Vector3 tau_I = R_IB * tau_B;
    tx[i] = tau_I.x();
    ty[i] = tau_I.y();
    tz[i] = tau_I.z();
    P[i] = (R_IB * F_B / m).dot(v_at(h, i));
    E[i] = 0.5 * v_at(h, i).squaredNorm() - d.gm_m3_s2 / r_at(h, i).norm();
  }
  const Vector3 impulse(simpson(tx, dt, i_on, i_off), simpson(ty, dt, i_on, i_off), simpson(tz, dt, i_on, i_off));
  const Vector3 dH = H[i_off] - H[i_on];
  const double W = simpson(P, dt, i_on, i_off), dE = E[i_off] - E[i_on];
  double drift_H = 0.0, drift_E = 0.0;
  for (std::size_t i = 0; i < h.rows(); ++i) {
    if (i <= i_on) drift_H = std::max(drift_H, (H[i] - H[0]).norm()), drift_E = std::max(drift_E, std::abs(E[i] - E[0]));
    if (i >= i_off)
      drift_H = std::max(drift_H, (H[i] - H[i_off]).norm()), drift_E = std::max(drift_E, std::abs(E[i] - E[i_off]));
  }
  std::cout << "orbit-09D: |H| " << H[0].norm() << " N m s; pulse dH " << dH.transpose() << " vs int tau_I dt "
            << impulse.transpose() << " (|diff| " << (dH - impulse).norm() << "); drift outside " << drift_H
            << " N m s; dE " << dE << " J/kg vs work " << W << " (diff " << dE - W << ", drift outside " << drift_E
            << ")\n";
  // RK4 at 1 s on w ~ 1e-3 rad/s: |H| drift ~1e-12 relative (OrbitalCase08: 1e-9 asserted); Simpson 1e-9 of |impulse|.
  EXPECT_LT((dH - impulse).norm(), 1e-9 * H[0].norm() + 1e-7 * impulse.norm());
  EXPECT_LT(drift_H, 1e-9 * H[0].norm());
  EXPECT_LT(std::abs(dE - W), 1e-10 * std::abs(E[0]));
  EXPECT_LT(drift_E, 1e-10 * std::abs(E[0]));
  EXPECT_GT(std::abs(W), 1e4 * 1e-10 * std::abs(E[0]));
}

// 10B, 10D (cylinder, GG torque; circular / elliptic; LVLH-held + 0.01 deg/s
// pitch). (1) The initial body rate is the definition's: LVLH rate + 0.01
// deg/s about body y (ORBITAL_CASES.md §3.1, J-RUN_10B), to rounding.
// (2) The GG torque of the flight at every recorded state equals minus the
// derivative of MacCullagh's potential V = -GM m / r - GM / (2 r^3)
// (tr J - 3 r_B^T J r_B / r^2) with respect to a small body rotation,
// central differences at 1e-4 rad (truncation ~1e-8, rounding ~1e-16 V / 1e-4
// ~ 1e-12 of tau): 1e-6 relative. (3) The rotational energy changes as the
// torque's power: T(t) - T(0) = int w . tau dt (Simpson on 20 s records; the
// libration and 2n frequencies: error estimated as |S_h - S_2h| / 15, x 10),
// within RK4 at 1 s (1e-10 of T, as OrbitalCase08).
TEST(OrbitalCase10, GravityGradientTorqueAndRotationalEnergyBudget) {
  for (const char* id : {"orbit-10B", "orbit-10D"}) {
    const Scenario& s = catalog().find(id);
    const OrbitalDefinition& d = s.orbital();
    const RunResult run = run_span(id, 1.0, 28800.0, 20.0);
    ASSERT_TRUE(run.ok) << run.status;
    const TimeHistory& h = run.history;
    const OrbitalModels models = load_orbital_models(s, SIXDOF_TEST_DATA_DIR);
    const OrbitalFlight flight(d, models);
    const Matrix3 J = models.mass.inertia_B_kg_m2;
    const double mu = d.gm_m3_s2;

    const Vector3 r0 = r_at(h, 0), v0 = v_at(h, 0);
    const Vector3 w_rel0 = w_at(h, 0) - R_BI_at(s, h, 0) * (r0.cross(v0) / r0.squaredNorm());
    EXPECT_LT((w_rel0 - Vector3(0.0, 0.01 * kDeg, 0.0)).norm(), 1e-15) << id;

    auto V = [&](const Vector3& r_B) {
      const double r = r_B.norm();
      return -mu / (2.0 * r * r * r) * (J.trace() - 3.0 * r_B.dot(J * r_B) / (r * r));
    };
    std::vector<double> P(h.rows()), T(h.rows());
    double max_rel = 0.0;
    for (std::size_t i = 0; i < h.rows(); ++i) {
      const Matrix3 R_BI = R_BI_at(s, h, i);
      const Vector3 r_B = R_BI * r_at(h, i);
      Vector3 tau_fd;
      const double dth = 1e-4;
      for (int k = 0; k < 3; ++k) {
        // A body rotation by +dth about body axis k turns r_B by -dth about k.
        const Matrix3 Rp = Eigen::AngleAxisd(-dth, Vector3::Unit(k)).toRotationMatrix();
        tau_fd[k] = -(V(Rp * r_B) - V(Rp.transpose() * r_B)) / (2.0 * dth);
      }
      const Quaternion q_IB(R_BI.transpose());
      const OrbitalObservation o = flight.observe(h.time_s[i], pack_state(r_at(h, i), v_at(h, i), q_IB, w_at(h, i)));
      max_rel = std::max(max_rel, (o.gg_torque_B_Nm - tau_fd).norm() / tau_fd.norm());
      P[i] = w_at(h, i).dot(tau_fd);
      T[i] = 0.5 * w_at(h, i).dot(J * w_at(h, i));
    }
    const std::size_t last = h.rows() - 1;
    const double dt = h.time_s[1] - h.time_s[0];
    const double W = simpson(P, dt, 0, last), dT = T[last] - T[0];
    std::vector<double> P2;
    for (std::size_t i = 0; i <= last; i += 2) P2.push_back(P[i]);
    const double simpson_err = std::abs(W - simpson(P2, 2.0 * dt, 0, P2.size() - 1)) / 15.0;
    double max_exchange = 0.0;
    for (double x : T) max_exchange = std::max(max_exchange, std::abs(x - T[0]));
    std::cout << id << ": GG torque vs MacCullagh derivative max rel. diff " << max_rel << "; T_rot " << T[0]
              << " J, 8 h change " << dT << " J vs int w.tau dt " << W << " (diff " << dT - W
              << ", Simpson estimate " << simpson_err << "), max exchange " << max_exchange << " J\n";
    EXPECT_LT(max_rel, 1e-6) << id;
    EXPECT_LT(std::abs(dT - W), 1e-10 * T[0] + 10.0 * simpson_err) << id;
    EXPECT_GT(max_exchange, 1e3 * (1e-10 * T[0] + 10.0 * simpson_err)) << id;
  }
}
