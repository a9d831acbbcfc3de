// MET 2.0 in the orbital flight (issue 6): the density/temperature outputs,
// MET-driven drag, the policy outside MET's 90-2500 km, and the JEOD end
// states of the MET cases whose definitions agree with ours (ORBITAL_CASES.md
// §6.1; 6B, 7C, 7D are withheld and Full has no plain JEOD run, so for the
// drag cases the checks are physical: energy budget against an independent
// integration of the drag power).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "core/atmosphere/met.hpp"
#include "core/gravitation/gravity_coefficients.hpp"
#include "core/scenario/run_loop.hpp"
#include "orbital_test_support.hpp"

using namespace sixdof;
using namespace sixdof::orbital_test;

namespace {

double column(const TimeHistory& h, const std::string& name, std::size_t row) {
  const long k = h.find(name);
  EXPECT_GE(k, 0) << name;
  return k < 0 ? std::nan("") : h.columns[static_cast<std::size_t>(k)][row];
}

// Geodetic latitude and height from ECEF on an ellipsoid (a, f): Bowring's
// iteration, written here independently of core/earth/ellipsoid.cpp.
void geodetic(const Vector3& p, double a, double f, double& lat, double& lon, double& h) {
  const double e2 = f * (2.0 - f);
  const double rho = std::hypot(p.x(), p.y());
  lon = std::atan2(p.y(), p.x());
  lat = std::atan2(p.z(), rho * (1.0 - e2));
  for (int i = 0; i < 20; ++i) {
    const double N = a / std::sqrt(1.0 - e2 * std::sin(lat) * std::sin(lat));
    h = rho / std::cos(lat) - N;
    lat = std::atan2(p.z(), rho * (1.0 - e2 * N / (N + h)));
  }
  const double N = a / std::sqrt(1.0 - e2 * std::sin(lat) * std::sin(lat));
  h = rho / std::cos(lat) - N;
}

// MET inputs built by hand from a recorded ECEF position at t seconds after
// 2007-11-20 00:00 UTC (the NESC epoch, MET.md §8 "NESC settings").
MetInputs nesc_met_inputs(const OrbitalDefinition& d, const Vector3& r_E, double t) {
  MetInputs in;
  geodetic(r_E, d.equatorial_radius_m, 1.0 / d.inverse_flattening, in.geodetic_latitude_rad, in.longitude_rad,
           in.altitude_m);
  const MetUtc u = met_utc_from_julian_date(2454424.5, t / 86400.0);
  in.year = u.year;
  in.day_of_year = u.day_of_year;
  in.utc_seconds = u.utc_seconds;
  in.f107_sfu = d.f107_sfu;
  in.f107_average_sfu = d.f107_average_sfu;
  in.ap = d.geomagnetic_ap;
  in.variant = MetVariant::Jeod;
  in.sun_source = MetSunSource::FromTime;
  return in;
}

RunResult run_short(const std::string& id, double duration_s) {
  Scenario s = catalog().find(id);
  s.duration_s = duration_s;
  RunSettings settings;
  settings.step_s = 1.0;
  return simulate_orbital(s, settings, SIXDOF_TEST_DATA_DIR);
}

}  // namespace

// 5A/5B/5C at t = 0: the recorded airDensity/ambientTemperature equal (a) a
// direct met2() call with inputs built here from the recorded ECEF position
// (1e-12 relative: the same function, inputs through an independent geodetic
// conversion; Bowring vs the core's to < 1e-9 m in height -> < 1e-13 in rho),
// and (b) the NESC-epoch values MET.md §9.4 derived for the elliptic t0
// (434.991 km), to half a unit of their last printed digit plus 2.3e-8
// relative for the mm rounding of the ECEF position MET.md used. (b) checks
// the whole chain J2000 -> GAST -> ECEF -> geodetic -> MET and that each case
// file's activity level reaches MET (the three differ by a factor of 38).
TEST(OrbitalMet, EpochDensityMatchesDirectMet2AndMetMd) {
  struct Expect { const char* id; double rho, rho_half_unit, T; };
  const Expect cases[] = {{"orbit-05A", 1.90038e-13, 0.5e-18, 669.2048},
                          {"orbit-05B", 1.61567e-12, 0.5e-17, 978.0265},
                          {"orbit-05C", 7.22409e-12, 0.5e-17, 1457.4601}};
  for (const Expect& e : cases) {
    const Scenario& s = catalog().find(e.id);
    ASSERT_TRUE(s.runnable) << e.id;
    const RunResult run = run_short(e.id, 60.0);
    ASSERT_TRUE(run.ok) << run.status;
    const TimeHistory& h = run.history;
    const double rho = column(h, "airDensity_kg_m3", 0), T = column(h, "ambientTemperature_dgK", 0);
    const MetState direct = met2(nesc_met_inputs(s.orbital(), column3(h, "gePosition_m_", 0), 0.0));
    std::cout << e.id << " t=0: rho " << rho << " kg/m3 (direct met2 " << direct.density_kg_m3 << ", MET.md "
              << e.rho << "), T " << T << " K (MET.md " << e.T << ")\n";
    EXPECT_NEAR(rho / direct.density_kg_m3, 1.0, 1e-12) << e.id;
    EXPECT_NEAR(T / direct.temperature_K, 1.0, 1e-12) << e.id;
    EXPECT_NEAR(rho, e.rho, e.rho_half_unit + 2.3e-8 * e.rho) << e.id;
    EXPECT_NEAR(T, e.T, 0.5e-4 + 1e-8 * e.T) << e.id;
    // The SIW density criterion between simulations is 1e-13 kg/m3 (§3.1 table).
  }
}

// MET-driven drag (6B: 1 kg sphere, CD 0.02, 1 m2, mean activity, co-rotating
// air). (1) The specific orbital energy decreases at every record. (2) Its
// total loss over 8 h equals the drag power integrated independently from the
// 481 records: P = -1/2 rho CD S / m |v_rel| (v_rel . v), rho from a direct
// met2() call, v_rel = v - w x r with w along the Earth's axis of date,
// Simpson's rule on the 60 s records (error ~ (k n h)^4/180 ~ 1e-5 for the
// first harmonics of the orbital frequency n). 2e-3 relative bounds that and
// excludes each wiring error: spherical instead of geodetic altitude (~24 %),
// no co-rotation (~ 2 w r cos i / v ~ 7 %), a wrong CD or area.
// (3) With drag off the energy is conserved to RK4's accuracy at 1 s (1e-10
// relative, as OrbitalInvariants), so the loss (~1e-6) is drag alone.
TEST(OrbitalMet, DragDecayMatchesIntegratedDragPower) {
  const Scenario& s = catalog().find("orbit-06B");
  ASSERT_TRUE(s.runnable);
  const OrbitalDefinition& d = s.orbital();
  const double mu = d.gm_m3_s2;
  const RunResult on = run_case("orbit-06B", 1.0);
  ASSERT_TRUE(on.ok) << on.status;
  const RunResult off = run_variant("orbit-06B", 1.0, [](OrbitalDefinition& x) { x.drag = false; });
  ASSERT_TRUE(off.ok) << off.status;
  const TimeHistory& h = on.history;
  auto energy = [&](const TimeHistory& hh, std::size_t i) {
    return column3(hh, "eiVelocity_m_s_", i).squaredNorm() / 2.0 - mu / column3(hh, "eiPosition_m_", i).norm();
  };
  const OrbitalModels models = load_orbital_models(s, SIXDOF_TEST_DATA_DIR);
  const OrbitalFlight flight(d, models);
  const double k = 0.5 * d.drag_cd * d.drag_area_m2 / models.mass.mass_kg;
  std::vector<double> P(h.rows());
  for (std::size_t i = 0; i < h.rows(); ++i) {
    if (i > 0) {
      EXPECT_LT(energy(h, i), energy(h, i - 1)) << "record " << i;
    }
    const double t = h.time_s[i];
    const Vector3 r = column3(h, "eiPosition_m_", i), v = column3(h, "eiVelocity_m_s_", i);
    const Vector3 axis_I = flight.earth_orientation().at(t).R_EI.row(2).transpose();
    const Vector3 v_rel = v - (d.earth_rotation_rate_rad_s * axis_I).cross(r);
    const double rho = met2(nesc_met_inputs(d, column3(h, "gePosition_m_", i), t)).density_kg_m3;
    EXPECT_NEAR(column(h, "airDensity_kg_m3", i) / rho, 1.0, 1e-12);
    P[i] = -k * rho * v_rel.norm() * v_rel.dot(v);
  }
  ASSERT_EQ(h.rows() % 2, 1u);
  double dE_power = 0.0;
  const double dt = h.time_s[1] - h.time_s[0];
  for (std::size_t i = 0; i + 2 < h.rows(); i += 2) dE_power += dt / 3.0 * (P[i] + 4.0 * P[i + 1] + P[i + 2]);
  const std::size_t last = h.rows() - 1;
  const double dE = energy(h, last) - energy(h, 0);
  const double dE_off = energy(off.history, last) - energy(off.history, 0);
  const double dr = (column3(h, "eiPosition_m_", last) - column3(off.history, "eiPosition_m_", last)).norm();
  std::cout << "orbit-06B 8 h: dE " << dE << " J/kg (drag power integrated " << dE_power << ", rel. diff "
            << dE / dE_power - 1.0 << "); drag off dE " << dE_off << " J/kg (rel. " << dE_off / energy(h, 0)
            << "); drag moves the end position by " << dr << " m\n";
  EXPECT_NEAR(dE / dE_power, 1.0, 2e-3);
  EXPECT_LT(std::abs(dE_off / energy(off.history, 0)), 1e-10);
  EXPECT_GT(std::abs(dE), 1e3 * std::abs(dE_off));
}

// The drag cases 7D and Full decay (over 2 h): lower semi-major axis than
// the same run without drag. Full (ISS, CD 2, 1400 m2, 400 t) has
// a ballistic coefficient 143 kg/m2 vs the sphere's 50, so it loses less
// specific energy than 7D (same field and third bodies): ratio ~ 50/143.
TEST(OrbitalMet, DragCasesRunAndDecay) {
  // 2 h instead of 8 (test time); the full 8 h runs of 7C, 7D and Full are
  // Nesc/CheckCase.RunsAndIsInsideTheFamily (tests/cases).
  double loss[3] = {0, 0, 0}, shift[3] = {0, 0, 0};
  const char* ids[3] = {"orbit-07C", "orbit-07D", "orbit-full"};
  for (int c = 1; c < 3; ++c) {
    Scenario s = catalog().find(ids[c]);
    ASSERT_TRUE(s.runnable) << ids[c];
    s.duration_s = 7200.0;
    RunSettings settings;
    settings.step_s = 1.0;
    const RunResult on = simulate_orbital(s, settings, SIXDOF_TEST_DATA_DIR);
    ASSERT_TRUE(on.ok) << on.status;
    auto def_off = std::make_shared<OrbitalDefinition>(s.orbital());
    def_off->drag = false;
    s.kind = Orbital{def_off};
    const RunResult off = simulate_orbital(s, settings, SIXDOF_TEST_DATA_DIR);
    ASSERT_TRUE(off.ok) << off.status;
    const std::size_t last = on.history.rows() - 1;
    ASSERT_EQ(on.history.time_s[last], 7200.0);
    // With harmonics and third bodies the Keplerian energy is not an invariant;
    // compare the semi-major axes at the end instead.
    const double a_on = column(on.history, "semiMajorAxis_m", last), a_off = column(off.history, "semiMajorAxis_m", last);
    loss[c] = a_off - a_on;
    const double dr = (column3(on.history, "eiPosition_m_", last) - column3(off.history, "eiPosition_m_", last)).norm();
    shift[c] = dr;
    std::cout << ids[c] << ": drag lowers a by " << loss[c] << " m and moves the end position by " << dr << " m\n";
    EXPECT_GT(loss[c], 0.0) << ids[c];
    for (std::size_t i = 0; i <= last; ++i) EXPECT_TRUE(std::isfinite(column(on.history, "airDensity_kg_m3", i)));
  }
  const double bc_ratio = (0.02 * 1.0 / 1.0) / (2.0 * 1400.0 / 400000.0);  // (CD S/m) sphere / ISS = 2.857
  std::cout << "7D / Full: end-position shift ratio " << shift[1] / shift[2] << ", osculating-a loss ratio "
            << loss[1] / loss[2] << " (CD S / m ratio " << bc_ratio << ")\n";
  // Same orbit, field and density; to first order the drag displacement is
  // proportional to CD S / m (the ISS's GG-torque attitude motion does not
  // enter ballistic drag). Second-order terms are ~ (shift / r) and the field
  // gradient along the shifted path (~ J2 ~ 1e-3): 1 % bounds them. The
  // osculating a is not compared: its J2 short-period part (~10 km) shifted
  // by the along-track displacement contaminates the ~10-60 m loss.
  EXPECT_NEAR(shift[1] / shift[2], bc_ratio, 0.01 * bc_ratio);
}

// Outside MET's 90-2500 km (docs/orbital.md): output-only cases record NaN
// there (never 0 and never an extrapolation), finite values everywhere else;
// a drag case stops with a MetRangeError naming the altitude.
TEST(OrbitalMet, OutsideMetRangePolicy) {
  for (const char* id : {"orbit-06C", "orbit-06D"}) {
    const RunResult run = run_case(id, 1.0);
    ASSERT_TRUE(run.ok) << run.status;
    std::size_t above = 0;
    double h_max = 0.0;
    for (std::size_t i = 0; i < run.history.rows(); ++i) {
      const double alt = column(run.history, "altitudeMsl_m", i);
      const double rho = column(run.history, "airDensity_kg_m3", i), T = column(run.history, "ambientTemperature_dgK", i);
      h_max = std::max(h_max, alt);
      const bool inside = alt >= 90e3 && alt <= 2500e3;
      if (!inside) ++above;
      EXPECT_EQ(std::isnan(rho), !inside) << id << " record " << i << " h " << alt;
      EXPECT_EQ(std::isnan(T), !inside) << id << " record " << i;
      if (inside) {
        EXPECT_GT(rho, 0.0);
      }
    }
    std::cout << id << ": max geodetic altitude " << h_max / 1e3 << " km, " << above << " of "
              << run.history.rows() << " records outside MET's range (NaN)\n";
    if (std::string(id) == "orbit-06D") {
      EXPECT_GT(above, 400u);
    }
  }
  // 6B pushed to 10.8 km/s: drag cannot be evaluated above 2500 km.
  Scenario s = catalog().find("orbit-06B");
  s.duration_s = 3600.0;
  auto d = std::make_shared<OrbitalDefinition>(s.orbital());
  d->v_EB_I_m_s *= 10800.0 / d->v_EB_I_m_s.norm();
  s.kind = Orbital{d};
  RunSettings settings;
  settings.step_s = 1.0;
  const RunResult r = simulate_orbital(s, settings, SIXDOF_TEST_DATA_DIR);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.status.find("outside MET"), std::string::npos) << r.status;
}

namespace {

// Runs a case at step h with its field replaced: the coefficients of `file`
// (the case's own file when empty) with the given GM and reference radius,
// and, if jeod_c21, JEOD's GEM-T1 C21/S21 (ORBITAL_CASES.md §1.4, §4.12:
// -1.7e-10 / 1.19e-9, IERS-adjusted; the NESC table has 0/0).
RunResult run_with_field(const std::string& id, double step_s, std::filesystem::path file, double gm, double r_ref,
                         bool jeod_c21) {
  const Scenario& s = catalog().find(id);
  const OrbitalDefinition& d = s.orbital();
  OrbitalModels models = load_orbital_models(s, SIXDOF_TEST_DATA_DIR);
  if (file.empty()) file = std::filesystem::path(SIXDOF_TEST_DATA_DIR) / "models" / d.gravity_field_file;
  GravityCoefficients g = read_gravity_coefficients(file, d.gravity_degree, gm, r_ref);
  if (jeod_c21) g.set(2, 1, -1.70e-10, 1.19e-9);
  models.harmonics = std::make_shared<const SphericalHarmonicGravity>(g);
  OrbitalFlight flight(d, models);
  LoopSettings loop;
  loop.step_s = step_s;
  return run_flight(flight, s.duration_s, s.record_interval_s, loop, flight.make_history());
}

// GGM02C (Tapley et al. 2005; GM 3.986004415e14, R 6378136.3 m) truncated to
// degree 8, in the Table-74 format, if staged in the data directory (it is
// not part of the NESC set: JEOD's earth_GGM02C.cc or ICGEM's GGM02C.gfc),
// or where the environment variable SIXDOF_GGM02C_FILE points.
std::filesystem::path ggm02c_file() {
  const char* env = std::getenv("SIXDOF_GGM02C_FILE");
  return env ? std::filesystem::path(env) : std::filesystem::path(SIXDOF_TEST_DATA_DIR) / "models/gravity/GGM02C_deg8.txt";
}
constexpr double kGgm02cGm = 3.986004415e14, kGgm02cRadius_m = 6378136.3;

struct EndDiff { double dr, dv, dw, dth; };
EndDiff end_diff(const Scenario& s, const TimeHistory& h, const JeodRow& j) {
  const std::size_t last = h.rows() - 1;
  EXPECT_EQ(h.time_s[last], 28800.0);
  const Vector3 e = column3(h, "eulerAngleWrtEi_rad_", last, "Roll", "Pitch", "Yaw");
  const Matrix3 R = dcm_from_euler(s.orbital().output_euler_sequence, EulerAngles{e.x(), e.y(), e.z()});
  // Rotation angle between the two attitudes from |R - T|_F = 2 sqrt(2) sin(theta/2)
  // (acos of the trace loses everything below ~1e-8 rad).
  const double theta = 2.0 * std::asin(std::min(1.0, (R - j.T_BI).norm() / (2.0 * std::sqrt(2.0))));
  return {(column3(h, "eiPosition_m_", last) - j.r).norm(), (column3(h, "eiVelocity_m_s_", last) - j.v).norm(),
          (column3(h, "bodyAngularRateWrtEi_rad_s_", last, "Roll", "Pitch", "Yaw") - j.w).norm(), theta};
}

}  // namespace

// JEOD end states of the MET / torque cases whose definitions agree with ours
// (ORBITAL_CASES.md §6.1, §4).
//  5C (MET max activity, drag off: two-body, elliptic, ISS torque-free) and
//  9B (circular two-body, ISS, 10 N m roll torque 1000-2000 s): inverse
//  square with JEOD's GM 3.986004415e14 (§6.2). The closed form reproduces
//  JEOD's two-body states to 14 um (§6.2); RK4 at 0.25 s adds < 1e-6 m. 1 mm
//  as in OrbitalJeod.TwoBodyEndStates. Attitude: both integrate the same Euler
//  equations from the same start; RK4 at 0.25 s vs JEOD's 0.03125 s on a
//  1e-3 rad/s rotation differ by ~(w h)^4 w t ~ 1e-13 rad; the torque edges
//  fall on both step grids. 1e-6 rad bounds it with room for the quaternion
//  renormalisation differences.
//  3B (8x8, circular, ISS) and 7A (4x4 + Sun + Moon, elliptic, sphere):
//  JEOD's regression rows are GGM02C runs, not GEM-T1 (issue 6,
//  docs/orbital.md "JEOD 3B / 7A"): with GGM02C (its GM 3.986004415e14 -- the
//  GM all JEOD spherical rows fit, §6.2 -- and R 6378136.3 m) truncated to
//  8x8 / 4x4 the residual falls from 6.62 / 0.76 m (GEM-T1, the case
//  definition) to 0.17 / 0.08 m. Every other candidate was run as a variant
//  and is small: RK4 step (1 -> 0.5 -> 0.25 s) 2e-5 m, JEOD's 60 s P/N
//  refresh 5e-5 m, TAI-UTC 33 s 7e-5 m, UT1 = UTC 0.36 / 0.18 m (but our GAST
//  equals JEOD's logged one to 2e-10 rad, EarthOrientation.*), C21/S21 1.7 m;
//  a pseudo-Earth-fixed field (GAST only, no P/N) 1060 m.
//  The GEM-T1 comparison therefore measures the GEM-T1 - GGM02C field
//  difference: bound = that difference's measured effect (6.62 - 0.17 /
//  0.76 - 0.08 m, GGM02C swapped in) + the GGM02C comparison's bound (0.3 m,
//  below): 6.8 m (3B), 1.0 m (7A). The GEM-T1 run is deterministic, so
//  anything in our model that moves it by more than ~0.2 m fails here.
//  With the GGM02C table staged (ggm02c_file()) the direct comparison runs too:
//  0.3 m = the measured 0.17 m x 2, of which ERFA vs DE405 (7A: Moon <~ 10"
//  -> ~6 cm), P/N refresh, step and time-scale digits explain < 0.07 m; the
//  rest (mostly along-track, equivalent to 3 mm of semi-major axis) is open.
TEST(OrbitalJeod, MetAndTorqueCaseEndStates) {
  const auto jeod = jeod_rows(28800.0);
  for (const char* id : {"5C", "9B"}) {
    const std::string case_id = std::string("orbit-0") + id;
    const Scenario& s = catalog().find(case_id);
    const RunResult run = run_variant(case_id, 0.5, [](OrbitalDefinition& d) { d.gm_m3_s2 = kJeodSphericalGm; });
    ASSERT_TRUE(run.ok) << run.status;
    const EndDiff e = end_diff(s, run.history, jeod.at(id));
    std::cout << case_id << " vs JEOD at 28800 s: |dr| " << e.dr << " m, |dv| " << e.dv << " m/s, |dw| " << e.dw
              << " rad/s, attitude " << e.dth << " rad\n";
    EXPECT_LT(e.dr, 1e-3) << case_id;
    EXPECT_LT(e.dv, 1e-6) << case_id;
    EXPECT_LT(e.dw, 1e-9) << case_id;
    EXPECT_LT(e.dth, 1e-6) << case_id;
  }
  struct Field { const char* id; double bound_m; };
  for (const Field& f : {Field{"3B", 6.8}, Field{"7A", 1.0}}) {
    const std::string case_id = std::string("orbit-0") + f.id;
    const Scenario& s = catalog().find(case_id);
    const RunResult nesc = run_case(case_id, 1.0);
    ASSERT_TRUE(nesc.ok) << nesc.status;
    const EndDiff n = end_diff(s, nesc.history, jeod.at(f.id));
    const RunResult c21 = run_with_field(case_id, 1.0, {}, s.orbital().gm_m3_s2, s.orbital().equatorial_radius_m, true);
    ASSERT_TRUE(c21.ok) << c21.status;
    const EndDiff e = end_diff(s, c21.history, jeod.at(f.id));
    std::cout << case_id << " (GEM-T1, NESC C21=S21=0) vs JEOD at 28800 s: |dr| " << n.dr << " m, |dv| " << n.dv
              << " m/s, |dw| " << n.dw << " rad/s, attitude " << n.dth << " rad; with JEOD's C21/S21: |dr| " << e.dr
              << " m\n";
    EXPECT_LT(n.dr, f.bound_m) << case_id;
    EXPECT_LT(n.dv, f.bound_m * 1.2e-3) << case_id;  // n ~ 1.1e-3 /s
    EXPECT_LT(n.dth, 1e-6) << case_id;               // torque-free (3B) / isotropic (7A): orbit-independent
    if (!std::filesystem::exists(ggm02c_file())) {
      std::cout << "  (" << ggm02c_file() << " not staged: the GGM02C comparison is not run)\n";
      continue;
    }
    const RunResult ggm = run_with_field(case_id, 1.0, ggm02c_file(), kGgm02cGm, kGgm02cRadius_m, false);
    ASSERT_TRUE(ggm.ok) << ggm.status;
    const EndDiff g = end_diff(s, ggm.history, jeod.at(f.id));
    std::cout << case_id << " (GGM02C) vs JEOD at 28800 s: |dr| " << g.dr << " m, |dv| " << g.dv << " m/s\n";
    EXPECT_LT(g.dr, 0.3) << case_id;
    EXPECT_LT(g.dv, 0.3 * 1.2e-3) << case_id;
  }
}
