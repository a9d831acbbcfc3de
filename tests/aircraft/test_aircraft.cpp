// The F-16 assembly, the straight-and-level trim with its three definitions,
// the aircraft scenario reader and the timed inputs (issue 4). The check
// against the NESC family is tests/cases/test_check_cases.cpp; here: the trim
// against the SIMs' t0 values, closed-form pieces and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "core/math/units.hpp"
#include "core/scenario/aircraft_definition.hpp"
#include "core/scenario/aircraft_flight.hpp"
#include "core/scenario/run.hpp"
#include "core/trim/level_flight.hpp"
#include "reference/catalog.hpp"
#include "tests/support/catalog.hpp"

using namespace sixdof;
using namespace sixdof::units;

namespace {

using sixdof::test::catalog;

AircraftTrim trim_case(const std::string& id, TrimDefinition d,
                       GravityDirection g = GravityDirection::FullVector) {
  const Scenario& s = catalog().find(id);
  const AircraftModel model = load_aircraft_model(s, SIXDOF_TEST_DATA_DIR);
  RunSettings st;
  st.trim_definition = d;
  st.gravity_direction = g;
  return AircraftFlight(s, model, st).trim();
}

double deg(double rad) { return rad * kRadToDeg; }

const std::vector<double>& column(const TimeHistory& h, const std::string& name) {
  const long k = h.find(name);
  if (k < 0) throw std::runtime_error("no column " + name);
  return h.columns[static_cast<std::size_t>(k)];
}

// A copy of a catalog file with one text replacement, in its own directory
// (the id must match the file name).
std::filesystem::path edited_case(const std::string& id, const std::string& from, const std::string& to) {
  std::ifstream in(std::filesystem::path(SIXDOF_TEST_CASES_DIR) / (id + ".toml"));
  std::stringstream b;
  b << in.rdbuf();
  std::string text = b.str();
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  const auto dir = std::filesystem::temp_directory_path() /
                   ("sixdof_aircraft_" + std::to_string(std::hash<std::string>{}(from + to)));
  std::filesystem::create_directories(dir);
  const auto file = dir / (id + ".toml");
  std::ofstream(file) << text;
  return file;
}

}  // namespace

// CASES.md case 11: SIM 5 t0 pitch 2.6389261150480663 deg, rates
// (0.002533320382709163, -0.003939291659912435, -0.003138617072930523) deg/s.
TEST(AircraftTrim, Case11HoldLocalLevelMatchesSim5) {
  const AircraftTrim t = trim_case("atmos-11", TrimDefinition::HoldLocalLevel);
  ASSERT_TRUE(t.converged);
  // The acceptance: within 0.001 deg of SIM 5.
  EXPECT_NEAR(deg(t.pitch_rad), 2.6389261150480663, 1e-3);
  // The rates follow from the attitude alone (Earth + transport rate); a pitch
  // difference of 1.2e-5 deg turns them by ~2e-7 of their size: 1e-9 deg/s.
  EXPECT_NEAR(deg(t.w_IB_B.x()), 0.002533320382709163, 1e-9);
  EXPECT_NEAR(deg(t.w_IB_B.y()), -0.003939291659912435, 1e-9);
  EXPECT_NEAR(deg(t.w_IB_B.z()), -0.003138617072930523, 1e-9);
  // The trimmed residuals are within the solver's tolerances.
  EXPECT_LE(std::abs(t.residual.dv_B_m_s2.x()), t.tolerance.x());
  EXPECT_LE(std::abs(t.residual.dv_B_m_s2.z()), t.tolerance.y());
  EXPECT_LE(std::abs(t.residual.dw_B_rad_s2.y()), t.tolerance.z());
  // Plausibility against README-F16 Table 11 (its constant-g example): stick
  // 12.96 % aft, throttle 13.90 %, tail -3.241 deg; a J2 Earth moves them by < 1 %.
  EXPECT_NEAR(t.long_stick_frac, 0.1296, 0.002);
  EXPECT_NEAR(t.throttle_frac, 0.1390, 0.002);
  EXPECT_NEAR(deg(t.elevator_rad), -3.241, 0.02);
  EXPECT_NEAR(t.tas_m_s, 565.685424949238 * kFtToM, 1e-9);
}

// SIM 2 trimmed with zero inertial body rate (its t0 rates are 0) and used a
// geocentric gravity direction: 2.643330876 deg. The issue asks "near"; the
// definitions' own spread is SIM 2 - SIM 5 = 0.0044 deg, so 0.001 deg separates them.
TEST(AircraftTrim, Case11ZeroInertialRateIsNearSim2) {
  for (GravityDirection g : {GravityDirection::GeocentricRadial, GravityDirection::FullVector}) {
    const AircraftTrim t = trim_case("atmos-11", TrimDefinition::ZeroInertialRate, g);
    ASSERT_TRUE(t.converged);
    EXPECT_EQ(t.w_IB_B, Vector3::Zero());
    EXPECT_NEAR(deg(t.pitch_rad), 2.643330876, 1e-3);
  }
}

// SIM 4 t0 rates (0.00250011334537, -0.00394714404607, -0.0023443260021) deg/s:
// roll and yaw are the Earth rate alone; its pitch rate adds a curvature term
// 0.5 % larger than the transport rate (a different radius), not reproduced.
TEST(AircraftTrim, Case11FollowCurvatureHasSim4RollAndYawRates) {
  const AircraftTrim t = trim_case("atmos-11", TrimDefinition::FollowEarthCurvaturePitch);
  ASSERT_TRUE(t.converged);
  EXPECT_NEAR(deg(t.w_IB_B.x()), 0.00250011334537, 1e-8);  // SIM 4 prints 12 digits; pitch differs by 2e-4 deg
  EXPECT_NEAR(deg(t.w_IB_B.z()), -0.0023443260021, 1e-8);
  EXPECT_NEAR(deg(t.w_IB_B.y()), -0.00394714404607, 1e-5);
  EXPECT_NEAR(deg(t.pitch_rad), 2.63872639635, 1e-3);
}

// Case 12 (Mach 2, 30013 ft, the prop model's Mach clamped to its table's 1.0)
// trims in afterburner. The first Newton step from the subsonic guess
// overshoots beyond throttle 1, where the control law's clamp leaves no
// derivative: the bounded solver must come back. SIM 5: -0.7415762204654732 deg.
TEST(AircraftTrim, Case12TrimsInAfterburner) {
  const AircraftTrim t = trim_case("atmos-12", TrimDefinition::HoldLocalLevel);
  ASSERT_TRUE(t.converged);
  EXPECT_GT(t.power_lever_frac, 0.5);  // above MIL
  EXPECT_LT(t.throttle_frac, 1.0);
  EXPECT_NEAR(deg(t.pitch_rad), -0.7415762204654732, 1e-3);
}

// A trim that cannot be reached is a run status, not a crash: case 12 at
// 3000 ft/s needs more than full afterburner.
TEST(AircraftTrim, UnreachableTrimIsARunStatus) {
  const Scenario s = reference::load_scenario(
      edited_case("atmos-12", "true_airspeed_ft_s = 2000.0", "true_airspeed_ft_s = 3000.0"));
  const RunResult r = run_scenario(s, RunSettings{}, SIXDOF_TEST_DATA_DIR);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.status.find("did not converge"), std::string::npos) << r.status;
}

TEST(LevelFlight, TransportRateEastwardAtEquatorIsVOverRadius) {
  const EarthModel e = wgs84_rotating();
  const Geodetic p{0.0, 0.0, 3000.0};
  const Vector3 w = transport_rate_N(e, p, Vector3(0.0, 200.0, 0.0));
  EXPECT_NEAR(w.x(), 200.0 / (e.a_m + 3000.0), 1e-18);
  EXPECT_EQ(w.y(), 0.0);
  EXPECT_NEAR(w.z(), 0.0, 1e-20);
}

// An unpowered, unforced body in the hold-local-level state: the residual of
// a state whose derivative is exactly the required one is zero. Closed form:
// with the body fixed in NED and zero Earth-relative velocity, the inertial
// acceleration needed is the centripetal -w x (w x r), nothing else.
TEST(LevelFlight, ResidualIsZeroForTheRequiredAcceleration) {
  const EarthModel e = wgs84_rotating();
  const Geodetic p{0.6, -1.3, 3000.0};
  const State13 x = level_flight_state(e, p, Vector3::Zero(), EulerAngles{0.1, 0.05, 0.7}, TrimDefinition::HoldLocalLevel);
  State13 xdot = State13::Zero();
  const Vector3 w = e.omega_IE_E();
  xdot.segment<3>(3) = w.cross(w.cross(StateView::r_EB_I(x)));
  const LevelFlightResidual r = level_flight_residual(e, x, xdot);
  EXPECT_LT(r.dv_B_m_s2.norm(), 1e-15);
  // Hold-local-level at rest on the Earth: the body rate is the Earth rate.
  const Matrix3 R_IB = StateView::q_IB(x).toRotationMatrix();
  EXPECT_LT((R_IB * StateView::w_IB_B(x) - w).norm(), 1e-18);
}

TEST(LevelFlight, NewtonSolvesANonlinearSystem) {
  auto f = [](const Vector3& u) {
    return Vector3(u.x() * u.x() - 2.0, std::sin(u.y()) - 0.5, u.z() + u.x() * u.y());
  };
  const NewtonResult r = solve_newton3(f, Vector3(1.0, 0.3, 0.0), Vector3::Constant(1e-7), Vector3::Constant(1e-13));
  ASSERT_TRUE(r.converged);
  EXPECT_NEAR(r.x.x(), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(r.x.y(), std::asin(0.5), 1e-12);
}

TEST(LevelFlight, DefinitionNamesRoundTrip) {
  for (TrimDefinition d : {TrimDefinition::ZeroInertialRate, TrimDefinition::FollowEarthCurvaturePitch,
                           TrimDefinition::HoldLocalLevel})
    EXPECT_EQ(trim_definition_from_name(trim_definition_name(d)), d);
  EXPECT_THROW(trim_definition_from_name("level"), std::invalid_argument);
}

// The F-16 mass properties for the 25 % MAC input: DXCG = 0.01 cbar (35 - 25) = 1.132 ft.
TEST(AircraftModel, CentreOfMassInputMovesTheCm) {
  const Scenario& s = catalog().find("atmos-11");
  const AircraftModel m = load_aircraft_model(s, SIXDOF_TEST_DATA_DIR);
  EXPECT_NEAR(m.mass().r_MrcToCm_B_m.x(), 1.132 * kFtToM, 1e-12);
  EXPECT_NEAR(m.mass().mass_kg, 637.1595 * kSlugToKg, 1e-9);
}

// Closed loop, physics sanity (no reference data for 13.3): the F16_control
// heading mode turns 15 deg right and holds it; the altitude mode climbs 100 ft.
TEST(AircraftRun, HeadingAndAltitudeStepsAreFollowed) {
  {
    const Scenario& s = catalog().find("atmos-13p3");
    const RunResult r = run_scenario(s, RunSettings{}, SIXDOF_TEST_DATA_DIR);
    ASSERT_TRUE(r.ok) << r.status;
    const auto& yaw = column(r.history, "eulerAngle_deg_Yaw");
    EXPECT_NEAR(yaw.front(), 45.0, 1e-6);
    EXPECT_NEAR(yaw.back(), 60.0, 0.5);  // Type-0 autopilot: a small steady offset (README-F16)
  }
  {
    const Scenario& s = catalog().find("atmos-13p1");
    const RunResult r = run_scenario(s, RunSettings{}, SIXDOF_TEST_DATA_DIR);
    ASSERT_TRUE(r.ok) << r.status;
    const auto& h = column(r.history, "altitudeMsl_ft");
    EXPECT_NEAR(h[50], 10013.0, 0.05);  // held until the step at 5 s
    EXPECT_NEAR(h.back(), 10113.0, 5.0);
  }
}

// The not-yet-runnable F-16 cases (one signal each outside the family, see
// their not_runnable_reason) still run to the end.
TEST(AircraftRun, EveryF16CaseRunsToTheEnd) {
  for (const char* id : {"atmos-11", "atmos-13p2", "atmos-13p4"}) {
    const Scenario& s = catalog().find(id);
    const RunResult r = run_scenario(s, RunSettings{}, SIXDOF_TEST_DATA_DIR);
    ASSERT_TRUE(r.ok) << id << ": " << r.status;
    EXPECT_EQ(r.history.rows(), static_cast<std::size_t>(std::lround(s.duration_s / s.record_interval_s)) + 1) << id;
  }
}

TEST(AircraftScenario, UnknownKeysAndEventsAreErrorsNamingTheFile) {
  auto expect_error = [](const std::filesystem::path& f, const std::string& what) {
    try {
      reference::load_scenario(f);
      ADD_FAILURE() << "no error for " << what;
    } catch (const reference::ScenarioError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(f.string()), std::string::npos) << m;
      EXPECT_NE(m.find(what), std::string::npos) << m;
    }
  };
  expect_error(edited_case("atmos-12", "heading_deg = 45.0", "heading_deg = 45.0\nheadng = 1.0"), "unknown key 'headng'");
  expect_error(edited_case("atmos-13p3", "what = \"true_base_course_command_step\"", "what = \"course_step\""),
               "unknown event kind");
  expect_error(edited_case("atmos-12", "sideslip_deg = 0.0", "sideslip_deg = 1.0"), "trim.sideslip_deg");
  expect_error(edited_case("atmos-15", "select_circumnavigator = 1", "select_circumnavigator = 2"),
               "select_circumnavigator");
}
